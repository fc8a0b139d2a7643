// GL entry points of lighting: lights, the light model, materials and colour material.
#include <GL/gl.h>

#include <array>

#include "gl/api.hpp"
#include "gl/pipeline.hpp"

using tailor::gl::context;

namespace {

using values = std::array<double, 4>;

int value_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_SPOT_DIRECTION: return 3;
    default: return 1;
  }
}

template <class T>
values read(GLenum pname, const T* p, bool integer_colour) {
  values v{0, 0, 0, 0};
  const int n = value_count(pname);
  for (int k = 0; k < n; ++k) v[k] = integer_colour && n == 4 && pname != GL_POSITION ? p[k] / 2147483647.0 : double(p[k]);
  return v;
}

glm::dvec4 vec(const values& v) { return {v[0], v[1], v[2], v[3]}; }

void light(context& c, GLenum which, GLenum pname, const values& v) {
  if (which < GL_LIGHT0 || which >= GL_LIGHT0 + tailor::host::max_lights) return c.error(GL_INVALID_ENUM);
  auto& l = c.s.lights[which - GL_LIGHT0];
  const auto& mv = c.s.modelview.top();
  switch (pname) {
    case GL_AMBIENT: l.ambient = vec(v); break;
    case GL_DIFFUSE: l.diffuse = vec(v); break;
    case GL_SPECULAR: l.specular = vec(v); break;
    case GL_POSITION: l.position = mv * vec(v); break;  // in eye space, as GL keeps it
    case GL_SPOT_DIRECTION: l.spot_direction = glm::dmat3(mv) * glm::dvec3(v[0], v[1], v[2]); break;
    case GL_SPOT_EXPONENT:
      if (v[0] < 0 || v[0] > 128) return c.error(GL_INVALID_VALUE);
      l.spot_exponent = v[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((v[0] < 0 || v[0] > 90) && v[0] != 180) return c.error(GL_INVALID_VALUE);
      l.spot_cutoff = v[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (v[0] < 0) return c.error(GL_INVALID_VALUE);
      (pname == GL_CONSTANT_ATTENUATION ? l.constant : pname == GL_LINEAR_ATTENUATION ? l.linear : l.quadratic) = v[0];
      break;
    default: c.error(GL_INVALID_ENUM);
  }
}

void light_model(context& c, GLenum pname, const values& v) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: c.s.light_model_ambient = vec(v); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: c.s.local_viewer = v[0] != 0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: c.s.two_sided = v[0] != 0; break;
    default: c.error(GL_INVALID_ENUM);
  }
}

void material(context& c, GLenum face, GLenum pname, const values& v) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.error(GL_INVALID_ENUM);
  for (int f = 0; f < 2; ++f) {
    if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
    auto& m = c.s.material[static_cast<std::size_t>(f)];
    switch (pname) {
      case GL_AMBIENT: m.ambient = vec(v); break;
      case GL_DIFFUSE: m.diffuse = vec(v); break;
      case GL_SPECULAR: m.specular = vec(v); break;
      case GL_EMISSION: m.emission = vec(v); break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = vec(v); break;
      case GL_SHININESS:
        if (v[0] < 0 || v[0] > 128) return c.error(GL_INVALID_VALUE);
        m.shininess = v[0];
        break;
      case GL_COLOR_INDEXES: break;
      default: return c.error(GL_INVALID_ENUM);
    }
  }
}

}  // namespace

namespace tailor::gl {

void apply_colour_material(context& c) {
  auto& s = c.s;
  if (!s.enabled.colour_material) return;
  for (int face = 0; face < 2; ++face) {
    if ((face == 0 && s.colour_material_face == GL_BACK) || (face == 1 && s.colour_material_face == GL_FRONT)) continue;
    auto& m = s.material[static_cast<std::size_t>(face)];
    switch (s.colour_material_mode) {
      case GL_AMBIENT: m.ambient = s.colour; break;
      case GL_DIFFUSE: m.diffuse = s.colour; break;
      case GL_SPECULAR: m.specular = s.colour; break;
      case GL_EMISSION: m.emission = s.colour; break;
      default: m.ambient = m.diffuse = s.colour; break;
    }
  }
}

}  // namespace tailor::gl

namespace {
// The scalar forms take only single-valued names: a vector name would read past `param`.
bool scalar_name(GLenum pname) {
  if (value_count(pname) == 1) return true;
  if (auto* c = tailor::gl::current()) c->error(GL_INVALID_ENUM);
  return false;
}

}  // namespace

extern "C" {

void GLAPIENTRY glLightfv(GLenum which, GLenum pname, const GLfloat* params) {
  const auto v = read(pname, params, false);
  TAILOR_GL_LISTED(light(c, which, pname, v));
}
void GLAPIENTRY glLightiv(GLenum which, GLenum pname, const GLint* params) {
  const auto v = read(pname, params, true);
  TAILOR_GL_LISTED(light(c, which, pname, v));
}
void GLAPIENTRY glLightf(GLenum which, GLenum pname, GLfloat param) {
  if (scalar_name(pname)) glLightfv(which, pname, &param);
}
void GLAPIENTRY glLighti(GLenum which, GLenum pname, GLint param) { glLightf(which, pname, static_cast<GLfloat>(param)); }

void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  const auto v = read(pname, params, false);
  TAILOR_GL_LISTED(light_model(c, pname, v));
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  const auto v = read(pname, params, true);
  TAILOR_GL_LISTED(light_model(c, pname, v));
}
void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  if (scalar_name(pname)) glLightModelfv(pname, &param);
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  const GLfloat f = static_cast<GLfloat>(param);
  if (scalar_name(pname)) glLightModelfv(pname, &f);
}

void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  const auto v = read(pname, params, false);
  TAILOR_GL_LISTED_ANYWHERE(material(c, face, pname, v));
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  const auto v = read(pname, params, true);
  TAILOR_GL_LISTED_ANYWHERE(material(c, face, pname, v));
}
void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  if (scalar_name(pname)) glMaterialfv(face, pname, &param);
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) { glMaterialf(face, pname, static_cast<GLfloat>(param)); }

void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  TAILOR_GL_LISTED({
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.error(GL_INVALID_ENUM);
    if (mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR && mode != GL_EMISSION && mode != GL_AMBIENT_AND_DIFFUSE)
      return c.error(GL_INVALID_ENUM);
    c.s.colour_material_face = face;
    c.s.colour_material_mode = mode;
    tailor::gl::apply_colour_material(c);
  });
}

}  // extern "C"
