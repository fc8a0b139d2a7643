// GL entry points of textures: objects, 1D and 2D images (RGBA, RGB, LUMINANCE as unsigned
// bytes), sub-images, parameters and the texture environment.
#include <GL/gl.h>

#include <cstring>

#include "gl/api.hpp"

using tailor::gl::context;
using tailor::gl::texture_object;

namespace {

bool power_of_two(GLsizei n) { return n > 0 && (n & (n - 1)) == 0; }

int components_of(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA: return 4;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_LUMINANCE:
    case GL_ALPHA:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_INTENSITY: return 1;
    default: return 0;
  }
}

// The base format an internal format names (GL 1.1's table 3.15), 0 if none.
GLenum base_format(GLint internal) {
  switch (internal) {
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16: return GL_LUMINANCE;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8: return GL_LUMINANCE_ALPHA;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16: return GL_RGB;
    case 4:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16: return GL_RGBA;
    case GL_ALPHA:
    case GL_ALPHA8: return GL_ALPHA;
    case GL_INTENSITY:
    case GL_INTENSITY8: return GL_INTENSITY;
    default: return 0;
  }
}

// Texel (x, y) of the caller's image as RGBA, with GL's unpack alignment and row length.
void unpack(context& c, GLenum format, int width, int height, const GLvoid* pixels, GLenum base, std::uint8_t* out, int out_stride,
            int x0, int y0) {
  const int n = components_of(format);
  const int row_pixels = c.s.unpack_row_length > 0 ? c.s.unpack_row_length : width;
  const int align = c.s.unpack_alignment;
  const std::size_t row_bytes = (static_cast<std::size_t>(row_pixels) * n + align - 1) / align * align;
  const auto* in = static_cast<const std::uint8_t*>(pixels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = in + y * row_bytes + static_cast<std::size_t>(x) * n;
      std::uint8_t r = 0, g = 0, b = 0, a = 255;
      switch (format) {
        case GL_RGBA: r = p[0], g = p[1], b = p[2], a = p[3]; break;
        case GL_BGRA: r = p[2], g = p[1], b = p[0], a = p[3]; break;
        case GL_RGB: r = p[0], g = p[1], b = p[2]; break;
        case GL_BGR: r = p[2], g = p[1], b = p[0]; break;
        case GL_LUMINANCE_ALPHA: r = g = b = p[0], a = p[1]; break;
        case GL_ALPHA: r = g = b = 255, a = p[0]; break;
        case GL_RED: r = p[0]; break;
        case GL_GREEN: g = p[0]; break;
        case GL_BLUE: b = p[0]; break;
        default: r = g = b = a = p[0]; break;  // luminance, intensity
      }
      // The internal format keeps what its base format has (luminance from red).
      if (base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY) g = b = r;
      if (base == GL_ALPHA) r = g = b = 255;
      std::uint8_t* o = out + (static_cast<std::size_t>(y0 + y) * out_stride + static_cast<std::size_t>(x0 + x)) * 4;
      o[0] = r, o[1] = g, o[2] = b, o[3] = a;
    }
  }
}

bool is_target(GLenum t) { return t == GL_TEXTURE_1D || t == GL_TEXTURE_2D; }

void tex_image(context& c, GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLint border, GLenum format,
               GLenum type, const GLvoid* pixels) {
  if (!is_target(target)) return c.error(GL_INVALID_ENUM);
  const GLenum base = base_format(internal);
  if (base == 0 || components_of(format) == 0) return c.error(GL_INVALID_ENUM);
  if (type != GL_UNSIGNED_BYTE) {
    c.warn_once("glTexImage: texels as GL_UNSIGNED_BYTE only");
    return c.error(GL_INVALID_ENUM);
  }
  if (level < 0 || border != 0 || !power_of_two(width) || !power_of_two(height) || width > 1024 || height > 1024) {
    return c.error(GL_INVALID_VALUE);
  }
  auto& t = c.bound_texture(target);
  t.target = target;
  if (t.levels.size() <= static_cast<std::size_t>(level)) t.levels.resize(static_cast<std::size_t>(level) + 1, false);
  t.levels[static_cast<std::size_t>(level)] = true;
  if (level == 0) {
    t.width = width;
    t.height = height;
    t.rgba.assign(static_cast<std::size_t>(width) * height * 4, 255);
    if (pixels != nullptr) unpack(c, format, width, height, pixels, base, t.rgba.data(), width, 0, 0);
    ++t.generation;
  }
  int top = 0;
  for (int s = std::max(t.width, t.height); s > 1; s /= 2) ++top;
  t.mipmap_complete = t.width > 0 && t.levels.size() > static_cast<std::size_t>(top) &&
                      std::all_of(t.levels.begin(), t.levels.begin() + top + 1, [](bool b) { return b; });
  if (level > 0) c.warn_once("mipmap levels above 0 are accepted; only level 0 is drawn (docs/gl.md)");
}

void tex_parameter(context& c, GLenum target, GLenum pname, GLenum v) {
  if (!is_target(target)) return c.error(GL_INVALID_ENUM);
  auto& t = c.bound_texture(target);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (v != GL_NEAREST && v != GL_LINEAR && v != GL_NEAREST_MIPMAP_NEAREST && v != GL_LINEAR_MIPMAP_NEAREST &&
          v != GL_NEAREST_MIPMAP_LINEAR && v != GL_LINEAR_MIPMAP_LINEAR)
        return c.error(GL_INVALID_ENUM);
      t.min_filter = v;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (v != GL_NEAREST && v != GL_LINEAR) return c.error(GL_INVALID_ENUM);
      t.mag_filter = v;
      break;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
      if (v != GL_REPEAT && v != GL_CLAMP && v != GL_CLAMP_TO_EDGE) return c.error(GL_INVALID_ENUM);
      (pname == GL_TEXTURE_WRAP_S ? t.wrap_s : t.wrap_t) = v;
      break;
    case GL_TEXTURE_PRIORITY:
    case GL_TEXTURE_BORDER_COLOR: break;
    default: c.error(GL_INVALID_ENUM);
  }
}

// GL_CLAMP's border colour is the default, (0, 0, 0, 0), always: another is not applied, with a warning.
template <class T>
void border_colour(const T* rgba) {
  TAILOR_GL_CONTEXT();
  if (rgba[0] != 0 || rgba[1] != 0 || rgba[2] != 0 || rgba[3] != 0) {
    c->warn_once("GL_TEXTURE_BORDER_COLOR: the border colour is (0, 0, 0, 0) always");
  }
}

}  // namespace

extern "C" {

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  TAILOR_GL_CONTEXT();
  if (n < 0) return c->error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    while (c->textures.count(c->next_texture_name)) ++c->next_texture_name;
    textures[i] = c->next_texture_name;
    c->textures[c->next_texture_name];  // the name is in use from now on
    ++c->next_texture_name;
  }
}

void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  TAILOR_GL_CONTEXT();
  if (n < 0) return c->error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = textures[i];
    if (name == 0 || !c->textures.count(name)) continue;
    tailor::gl::guarded(*c, [&] { c->board->forget_texture(name); });
    c->textures.erase(name);
    if (c->s.bound_1d == name) c->s.bound_1d = 0;
    if (c->s.bound_2d == name) c->s.bound_2d = 0;
  }
}

GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  TAILOR_GL_CONTEXT(GL_FALSE);
  const auto it = c->textures.find(texture);
  return texture != 0 && it != c->textures.end() && it->second.target != 0;
}

void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  TAILOR_GL_LISTED({
    if (!is_target(target)) return c.error(GL_INVALID_ENUM);
    auto& t = c.textures[texture];
    if (texture != 0 && t.target != 0 && t.target != target) return c.error(GL_INVALID_OPERATION);
    if (texture != 0) t.target = target;
    (target == GL_TEXTURE_1D ? c.s.bound_1d : c.s.bound_2d) = texture;
  });
}

void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLint border, GLenum format,
                             GLenum type, const GLvoid* pixels) {
  TAILOR_GL_CONTEXT();
  if (target != GL_TEXTURE_2D) return c->error(GL_INVALID_ENUM);
  tex_image(*c, target, level, internal, width, height, border, format, type, pixels);
}

void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  TAILOR_GL_CONTEXT();
  if (target != GL_TEXTURE_1D) return c->error(GL_INVALID_ENUM);
  tex_image(*c, target, level, internal, width, 1, border, format, type, pixels);
}

void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                const GLvoid* pixels) {
  TAILOR_GL_CONTEXT();
  if (target != GL_TEXTURE_2D || components_of(format) == 0 || type != GL_UNSIGNED_BYTE) return c->error(GL_INVALID_ENUM);
  auto& t = c->bound_texture(target);
  if (level != 0) return;  // levels above 0 are not drawn
  if (x < 0 || y < 0 || width < 0 || height < 0 || x + width > t.width || y + height > t.height) return c->error(GL_INVALID_VALUE);
  unpack(*c, format, width, height, pixels, GL_RGBA, t.rgba.data(), t.width, x, y);
  ++t.generation;
}

void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei width, GLenum format, GLenum type, const GLvoid* pixels) {
  TAILOR_GL_CONTEXT();
  if (target != GL_TEXTURE_1D || components_of(format) == 0 || type != GL_UNSIGNED_BYTE) return c->error(GL_INVALID_ENUM);
  auto& t = c->bound_texture(target);
  if (level != 0) return;
  if (x < 0 || width < 0 || x + width > t.width) return c->error(GL_INVALID_VALUE);
  unpack(*c, format, width, 1, pixels, GL_RGBA, t.rgba.data(), t.width, x, 0);
  ++t.generation;
}

void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  TAILOR_GL_LISTED(tex_parameter(c, target, pname, static_cast<GLenum>(param)));
}
void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) { glTexParameteri(target, pname, static_cast<GLint>(param)); }
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return border_colour(params);
  glTexParameteri(target, pname, params[0]);
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return border_colour(params);
  glTexParameterf(target, pname, params[0]);
}

void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  TAILOR_GL_LISTED({
    if (target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE) return c.error(GL_INVALID_ENUM);
    const auto mode = static_cast<GLenum>(param);
    if (mode != GL_MODULATE && mode != GL_REPLACE && mode != GL_DECAL && mode != GL_BLEND) return c.error(GL_INVALID_ENUM);
    c.s.tex_env_mode = mode;
  });
}
void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) { glTexEnvi(target, pname, static_cast<GLint>(param)); }
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (pname == GL_TEXTURE_ENV_COLOR) return;
  glTexEnvi(target, pname, params[0]);
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (pname == GL_TEXTURE_ENV_COLOR) {
    const glm::dvec4 k(params[0], params[1], params[2], params[3]);
    TAILOR_GL_LISTED(c.s.tex_env_colour = k);
    return;
  }
  glTexEnvf(target, pname, params[0]);
}
void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  TAILOR_GL_CONTEXT();
  if (target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE) return c->error(GL_INVALID_ENUM);
  *params = static_cast<GLint>(c->s.tex_env_mode);
}

}  // extern "C"
