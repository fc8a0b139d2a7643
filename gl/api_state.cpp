// GL entry points for state, queries and the framebuffer: enables, glGet, errors and strings,
// viewport and scissor, clears and masks, depth, shading and culling, read-back and flushes.
#include <GL/gl.h>

#include <cmath>
#include <cstring>
#include <string>

#include "gl/api.hpp"
#include "gl/framebuffer.hpp"
#include "gl/pipeline.hpp"
#include "gl/queries.hpp"

using tailor::gl::context;

namespace {

bool is_depth_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

void set_capability(context& c, GLenum cap, bool on) {
  bool* flag = tailor::gl::capability(c.s, cap);
  if (flag == nullptr) {
    c.error(GL_INVALID_ENUM);
    return;
  }
  *flag = on;
  // GL: enabling colour material applies the current colour at once.
  if (cap == GL_COLOR_MATERIAL && on) tailor::gl::apply_colour_material(c);
}

template <class T, class Convert>
void get(GLenum pname, T* out, Convert&& convert) {
  TAILOR_GL_CONTEXT();
  std::vector<double> values;
  bool colour = false;
  if (!tailor::gl::state_values(*c, pname, values, colour)) {
    c->error(GL_INVALID_ENUM);
    return;
  }
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = convert(values[i], colour);
}

}  // namespace

extern "C" {

void GLAPIENTRY glEnable(GLenum cap) { TAILOR_GL_LISTED(set_capability(c, cap, true)); }
void GLAPIENTRY glDisable(GLenum cap) { TAILOR_GL_LISTED(set_capability(c, cap, false)); }

GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  TAILOR_GL_CONTEXT(GL_FALSE);
  if (const bool* flag = tailor::gl::capability(c->s, cap)) return *flag;
  if (cap == GL_VERTEX_ARRAY) return c->s.arrays.vertex.enabled;
  if (cap == GL_NORMAL_ARRAY) return c->s.arrays.normal.enabled;
  if (cap == GL_COLOR_ARRAY) return c->s.arrays.colour.enabled;
  if (cap == GL_TEXTURE_COORD_ARRAY) return c->s.arrays.texcoord.enabled;
  c->error(GL_INVALID_ENUM);
  return GL_FALSE;
}

GLenum GLAPIENTRY glGetError(void) {
  TAILOR_GL_CONTEXT(GL_INVALID_OPERATION);
  const GLenum e = c->s.error;
  c->s.error = GL_NO_ERROR;
  return e;
}

const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  TAILOR_GL_CONTEXT(nullptr);
  static thread_local std::string renderer;
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("Tailor");
    case GL_RENDERER:
      renderer = std::string("Tailor ") + c->board->configuration().name + " (" + c->board->view() + ")";
      return reinterpret_cast<const GLubyte*>(renderer.c_str());
    case GL_VERSION: return reinterpret_cast<const GLubyte*>("1.1 Tailor");
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte*>("");
    default: c->error(GL_INVALID_ENUM); return nullptr;
  }
}

void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  get(pname, params, [](double v, bool colour) {
    return colour ? static_cast<GLint>(std::lround(std::clamp(v, -1.0, 1.0) * 2147483647.0)) : static_cast<GLint>(std::lround(v));
  });
}
void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  get(pname, params, [](double v, bool) { return static_cast<GLfloat>(v); });
}
void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  get(pname, params, [](double v, bool) { return v; });
}
void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  get(pname, params, [](double v, bool) { return static_cast<GLboolean>(v != 0); });
}

void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  TAILOR_GL_LISTED(if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE); c.s.viewport = {x, y, width, height});
}

void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  TAILOR_GL_LISTED(if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE); c.s.scissor = {x, y, width, height});
}

void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  TAILOR_GL_LISTED(c.s.clear_colour = glm::clamp(glm::dvec4(r, g, b, a), glm::dvec4(0), glm::dvec4(1)));
}

void GLAPIENTRY glClearDepth(GLclampd depth) { TAILOR_GL_LISTED(c.s.clear_depth = std::clamp(depth, 0.0, 1.0)); }

void GLAPIENTRY glClear(GLbitfield mask) {
  TAILOR_GL_LISTED({
    if (mask & ~(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) return c.error(GL_INVALID_VALUE);
    if (c.s.render_mode != GL_RENDER) return;
    const auto& sc = c.s.scissor;
    if (c.s.enabled.scissor_test && (sc[0] > 0 || sc[1] > 0 || sc[0] + sc[2] < c.width || sc[1] + sc[3] < c.height)) {
      c.warn_once("glClear with a scissor box smaller than the window: the whole window is cleared");
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && c.s.clear_depth != 1) c.warn_once("glClearDepth other than 1: the depth buffer clears to 1");
    const bool colour = (mask & GL_COLOR_BUFFER_BIT) != 0, depth = (mask & GL_DEPTH_BUFFER_BIT) != 0;
    if (!colour && !depth) return;
    const auto& k = c.s.clear_colour;
    c.board->clear(colour, {std::clamp<double>(k.r, 0, 1), std::clamp<double>(k.g, 0, 1), std::clamp<double>(k.b, 0, 1)}, depth);
  });
}

void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  TAILOR_GL_LISTED(c.s.colour_mask = {r != 0, g != 0, b != 0, a != 0});
}
void GLAPIENTRY glDepthMask(GLboolean flag) { TAILOR_GL_LISTED(c.s.depth_mask = flag != 0); }
void GLAPIENTRY glDepthFunc(GLenum func) {
  TAILOR_GL_LISTED(if (!is_depth_func(func)) return c.error(GL_INVALID_ENUM); c.s.depth_func = func);
}
void GLAPIENTRY glDepthRange(GLclampd near_value, GLclampd far_value) {
  TAILOR_GL_LISTED(c.s.depth_near = std::clamp(near_value, 0.0, 1.0); c.s.depth_far = std::clamp(far_value, 0.0, 1.0));
}

void GLAPIENTRY glShadeModel(GLenum mode) {
  TAILOR_GL_LISTED(if (mode != GL_FLAT && mode != GL_SMOOTH) return c.error(GL_INVALID_ENUM); c.s.shade_model = mode);
}
void GLAPIENTRY glFrontFace(GLenum mode) {
  TAILOR_GL_LISTED(if (mode != GL_CW && mode != GL_CCW) return c.error(GL_INVALID_ENUM); c.s.front_face = mode);
}
void GLAPIENTRY glCullFace(GLenum mode) {
  TAILOR_GL_LISTED(if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return c.error(GL_INVALID_ENUM);
                   c.s.cull_face = mode);
}
void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  TAILOR_GL_LISTED({
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.error(GL_INVALID_ENUM);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return c.error(GL_INVALID_ENUM);
    if (face != GL_BACK) c.s.polygon_mode_front = mode;
    if (face != GL_FRONT) c.s.polygon_mode_back = mode;
    if (mode != GL_FILL) c.warn_once("glPolygonMode GL_POINT and GL_LINE: polygons are filled (docs/gl.md)");
  });
}
void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  TAILOR_GL_LISTED(if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return c.error(GL_INVALID_ENUM); (void)target);
}
void GLAPIENTRY glLineWidth(GLfloat width) {
  TAILOR_GL_LISTED(if (!(width > 0)) return c.error(GL_INVALID_VALUE); c.s.line_width = width);
}
void GLAPIENTRY glPointSize(GLfloat size) {
  TAILOR_GL_LISTED(if (!(size > 0)) return c.error(GL_INVALID_VALUE); c.s.point_size = size);
}
void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  TAILOR_GL_LISTED(c.s.polygon_offset_factor = factor; c.s.polygon_offset_units = units);
}

void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  TAILOR_GL_CONTEXT();
  auto& s = c->s;
  const bool alignment = pname == GL_PACK_ALIGNMENT || pname == GL_UNPACK_ALIGNMENT;
  if (alignment && param != 1 && param != 2 && param != 4 && param != 8) return c->error(GL_INVALID_VALUE);
  if (param < 0) return c->error(GL_INVALID_VALUE);
  switch (pname) {
    case GL_PACK_ALIGNMENT: s.pack_alignment = param; break;
    case GL_UNPACK_ALIGNMENT: s.unpack_alignment = param; break;
    case GL_PACK_ROW_LENGTH: s.pack_row_length = param; break;
    case GL_UNPACK_ROW_LENGTH: s.unpack_row_length = param; break;
    case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS:
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES:
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_LSB_FIRST:
      if (param != 0) c->warn_once("glPixelStore: skips, swaps and LSB-first are not offered; left at 0");
      break;
    default: c->error(GL_INVALID_ENUM);
  }
}
void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { glPixelStorei(pname, static_cast<GLint>(std::lround(param))); }

void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, GLvoid* pixels) {
  TAILOR_GL_CONTEXT();
  if (width < 0 || height < 0) return c->error(GL_INVALID_VALUE);
  if (format != GL_RGBA && format != GL_RGB && format != GL_BGRA && format != GL_DEPTH_COMPONENT) return c->error(GL_INVALID_ENUM);
  if (format == GL_DEPTH_COMPONENT ? (type != GL_UNSIGNED_SHORT && type != GL_FLOAT) : type != GL_UNSIGNED_BYTE) {
    c->warn_once("glReadPixels: RGBA, RGB or BGRA as GL_UNSIGNED_BYTE, or GL_DEPTH_COMPONENT as GL_UNSIGNED_SHORT or GL_FLOAT");
    return c->error(GL_INVALID_ENUM);
  }
  tailor::gl::guarded(*c, [&] {
    const int components = format == GL_RGB ? 3 : 4;
    const int size = format == GL_DEPTH_COMPONENT ? (type == GL_FLOAT ? 4 : 2) : components;
    const int row_pixels = c->s.pack_row_length > 0 ? c->s.pack_row_length : width;
    const int align = c->s.pack_alignment;
    const std::size_t row_bytes = (static_cast<std::size_t>(row_pixels) * size + align - 1) / align * align;
    auto* out = static_cast<std::uint8_t*>(pixels);
    if (format == GL_DEPTH_COMPONENT) tailor::gl::read_depth(*c);
    const auto& frame = c->board->frame();
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        const int px = x + i, py = y + j;
        std::uint8_t* o = out + j * row_bytes + static_cast<std::size_t>(i) * size;
        const bool inside = px >= 0 && py >= 0 && px < c->width && py < c->height;
        if (format == GL_DEPTH_COMPONENT) {
          const std::uint16_t d = inside ? c->depth_copy[static_cast<std::size_t>(py) * c->width + px] : 0xffff;
          if (type == GL_FLOAT) {
            const float f = d / 65535.0f;
            std::memcpy(o, &f, 4);
          } else {
            std::memcpy(o, &d, 2);
          }
          continue;
        }
        std::array<std::uint8_t, 3> p{0, 0, 0};
        if (inside) p = tailor::gl::window_pixel(*c, frame, px, py);
        if (format == GL_BGRA) std::swap(p[0], p[2]);
        o[0] = p[0], o[1] = p[1], o[2] = p[2];
        if (components == 4) o[3] = 255;
      }
    }
  });
}

void GLAPIENTRY glFinish(void) {
  TAILOR_GL_CONTEXT();
  tailor::gl::guarded(*c, [&] { tailor::gl::write_back(*c); });
}
void GLAPIENTRY glFlush(void) {
  TAILOR_GL_CONTEXT();
  tailor::gl::guarded(*c, [&] { tailor::gl::write_back(*c); });
}

// Blending, the alpha test and fog: kept as state (the queries answer them); drawing warns
// once that the configuration cannot apply them (gl/pipeline.cpp).
void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) { TAILOR_GL_LISTED(c.s.blend_src = sfactor; c.s.blend_dst = dfactor); }
void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  TAILOR_GL_LISTED(if (!is_depth_func(func)) return c.error(GL_INVALID_ENUM); c.s.alpha_func = func; c.s.alpha_ref = ref);
}

void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  TAILOR_GL_LISTED({
    switch (pname) {
      case GL_FOG_MODE: c.s.fog_mode = static_cast<GLenum>(param); break;
      case GL_FOG_DENSITY: c.s.fog_density = param; break;
      case GL_FOG_START: c.s.fog_start = param; break;
      case GL_FOG_END: c.s.fog_end = param; break;
      case GL_FOG_INDEX: break;
      default: c.error(GL_INVALID_ENUM);
    }
  });
}
void GLAPIENTRY glFogi(GLenum pname, GLint param) { glFogf(pname, static_cast<GLfloat>(param)); }
void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  if (pname == GL_FOG_COLOR) {
    const glm::dvec4 colour(params[0], params[1], params[2], params[3]);
    TAILOR_GL_LISTED(c.s.fog_colour = colour);
    return;
  }
  glFogf(pname, params[0]);
}
void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  if (pname == GL_FOG_COLOR) {
    const GLfloat f[4] = {params[0] / 2147483647.0f, params[1] / 2147483647.0f, params[2] / 2147483647.0f, params[3] / 2147483647.0f};
    glFogfv(pname, f);
    return;
  }
  glFogf(pname, static_cast<GLfloat>(params[0]));
}

}  // extern "C"

extern "C" long tailor_gl_outside_subset(const char* name) {
  if (auto* c = tailor::gl::current()) {
    c->warn_once(std::string(name) + " is outside Tailor's GL subset (docs/gl.md): ignored, GL_INVALID_OPERATION");
    c->error(GL_INVALID_OPERATION);
  }
  return 0;
}
