// The OSMesa interface of libOSMesa.so.8: contexts on Tailor's driver, the caller's buffer,
// and the frame read back into it (docs/gl.md).
#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "gl/context.hpp"
#include "gl/framebuffer.hpp"
#include "gl/proc_table.hpp"

namespace {

using tailor::gl::context;

std::string env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != 0 ? v : fallback;
}

bool supported_format(GLenum format) {
  return format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_RGB || format == OSMESA_RGB_565;
}

context* create(GLenum format, GLint depth_bits) {
  if (!supported_format(format)) {
    std::cerr << "tailor gl: OSMesaCreateContext: format " << format
              << " is not one of OSMESA_RGBA, OSMESA_BGRA, OSMESA_RGB, OSMESA_RGB_565\n";
    return nullptr;
  }
  try {
    const auto overlap = env("TAILOR_OVERLAP", "1");
    if (overlap != "0" && overlap != "1") throw std::invalid_argument("TAILOR_OVERLAP: '" + overlap + "' is not 0 or 1");
    auto link = tailor::gl::make_board_link(env("TAILOR_CONFIG", tailor::gl::gl_configurations().front()->name),
                                            env("TAILOR_VIEW", "csim"), overlap == "1");
    return new context(format, depth_bits, std::make_unique<tailor::gl::driver>(std::move(link), env("TAILOR_STATS", "")));
  } catch (const std::exception& e) {
    std::cerr << "tailor gl: OSMesaCreateContext: " << e.what() << "\n";
    return nullptr;
  }
}

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint, GLint, OSMesaContext) {
  return reinterpret_cast<OSMesaContext>(create(format, depthBits));
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return OSMesaCreateContextExt(format, 16, 8, 0, sharelist);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  int depth = 0, major = 1;
  for (int i = 0; attribList != nullptr && attribList[i] != 0; i += 2) {
    const int value = attribList[i + 1];
    switch (attribList[i]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(value); break;
      case OSMESA_DEPTH_BITS: depth = value; break;
      case OSMESA_STENCIL_BITS:
      case OSMESA_ACCUM_BITS: break;
      case OSMESA_PROFILE:
        if (value == OSMESA_CORE_PROFILE) {
          std::cerr << "tailor gl: OSMesaCreateContextAttribs: a core profile is not offered (GL 1.1 compatibility only)\n";
          return nullptr;
        }
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = value; break;
      case OSMESA_CONTEXT_MINOR_VERSION: break;
      default:
        std::cerr << "tailor gl: OSMesaCreateContextAttribs: unknown attribute " << attribList[i] << "\n";
        return nullptr;
    }
  }
  if (major > 1) {
    std::cerr << "tailor gl: OSMesaCreateContextAttribs: GL " << major << " asked for; Tailor offers GL 1.1\n";
    return nullptr;
  }
  return reinterpret_cast<OSMesaContext>(create(format, depth));
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  auto* c = reinterpret_cast<context*>(ctx);
  if (c == nullptr) return;
  tailor::gl::write_back(*c);
  if (tailor::gl::current() == c) tailor::gl::make_current(nullptr);
  delete c;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  auto* c = reinterpret_cast<context*>(ctx);
  if (auto* previous = tailor::gl::current(); previous != nullptr && previous != c) tailor::gl::write_back(*previous);
  if (c == nullptr) {
    tailor::gl::make_current(nullptr);
    return GL_TRUE;
  }
  const GLenum expected = c->format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
  if (buffer == nullptr || type != expected || width <= 0 || height <= 0) {
    std::cerr << "tailor gl: OSMesaMakeCurrent: a buffer of " << (c->format == OSMESA_RGB_565 ? "GL_UNSIGNED_SHORT_5_6_5" : "GL_UNSIGNED_BYTE")
              << " pixels and a positive size is needed\n";
    return GL_FALSE;
  }
  const auto& k = c->board->configuration();
  if (width > k.width || height > k.height) {
    std::cerr << "tailor gl: OSMesaMakeCurrent: " << width << "x" << height << " is larger than the " << k.name << " configuration's frame ("
              << k.width << "x" << k.height << ", OSMESA_MAX_WIDTH and OSMESA_MAX_HEIGHT)\n";
    return GL_FALSE;
  }
  c->buffer = buffer;
  c->width = width;
  c->height = height;
  if (!c->ever_current) {
    c->s.viewport = {0, 0, width, height};
    c->s.scissor = {0, 0, width, height};
    c->ever_current = true;
  }
  tailor::gl::make_current(c);
  return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return reinterpret_cast<OSMesaContext>(tailor::gl::current()); }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  auto* c = tailor::gl::current();
  if (c == nullptr) return;
  if (pname == OSMESA_ROW_LENGTH) {
    if (value < 0) return;
    c->row_length = value;
  } else if (pname == OSMESA_Y_UP) {
    c->y_up = value != 0;
  }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  auto* c = tailor::gl::current();
  switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; break;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; break;
    case OSMESA_FORMAT: *value = c ? static_cast<GLint>(c->format) : 0; break;
    case OSMESA_TYPE: *value = c ? (c->format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE) : 0; break;
    case OSMESA_ROW_LENGTH: *value = c ? c->row_length : 0; break;
    case OSMESA_Y_UP: *value = c ? c->y_up : 1; break;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: {
      // Without a context, of the configuration a new one would take.
      const tailor::gl::link_configuration* k = nullptr;
      try {
        k = c ? &c->board->configuration() : &tailor::gl::gl_configuration(env("TAILOR_CONFIG", tailor::gl::gl_configurations().front()->name));
      } catch (const std::exception& e) {
        std::cerr << "tailor gl: OSMesaGetIntegerv: " << e.what() << "\n";
        *value = 0;
        break;
      }
      *value = pname == OSMESA_MAX_WIDTH ? k->width : k->height;
      break;
    }
    default: std::cerr << "tailor gl: OSMesaGetIntegerv: unknown pname " << pname << "\n"; break;
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* bytesPerValue, void** buffer) {
  auto* c = reinterpret_cast<context*>(ctx);
  if (c == nullptr || c->depth_bits == 0) {
    *width = *height = *bytesPerValue = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  tailor::gl::read_depth(*c);
  *width = c->width;
  *height = c->height;
  *bytesPerValue = 2;
  *buffer = c->depth_copy.data();
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* format, void** buffer) {
  auto* c = reinterpret_cast<context*>(ctx);
  if (c == nullptr || c->buffer == nullptr) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  tailor::gl::write_back(*c);
  *width = c->width;
  *height = c->height;
  *format = static_cast<GLint>(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  return reinterpret_cast<OSMESAproc>(tailor::gl::proc_address(funcName));
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) {}

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char* filter, unsigned) {
  std::cerr << "tailor gl: OSMesaPostprocess: no post-processing filters (" << (filter ? filter : "") << ")\n";
}

}  // extern "C"
