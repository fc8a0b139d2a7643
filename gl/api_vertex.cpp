// GL entry points of immediate mode: glBegin and glEnd, and glVertex, glColor, glNormal,
// glTexCoord in their common variants, and glRect.
#include <GL/gl.h>

#include <cmath>

#include "gl/api.hpp"
#include "gl/pipeline.hpp"

using tailor::gl::context;

namespace {

bool is_primitive(GLenum mode) { return mode <= GL_POLYGON; }

void vertex(context& c, const glm::dvec4& p) {
  if (!c.in_begin) return;  // GL leaves a vertex outside glBegin/glEnd undefined: ignored
  c.vertices.push_back(tailor::gl::process_vertex(c, p));
}

void colour(context& c, const glm::dvec4& k) {
  c.s.colour = k;
  tailor::gl::apply_colour_material(c);
}

// GL 1.1's conversion of integer colour and normal components to [-1, 1] or [0, 1].
double unit(GLbyte v) { return (2.0 * v + 1) / 255; }
double unit(GLshort v) { return (2.0 * v + 1) / 65535; }
double unit(GLint v) { return (2.0 * v + 1) / 4294967295.0; }
double unit(GLubyte v) { return v / 255.0; }
double unit(GLushort v) { return v / 65535.0; }
double unit(GLuint v) { return v / 4294967295.0; }
double unit(GLfloat v) { return v; }
double unit(GLdouble v) { return v; }

}  // namespace

extern "C" {

void GLAPIENTRY glBegin(GLenum mode) {
  auto* current = tailor::gl::current();
  if (current == nullptr) return;
  current->run([=](context& c) {
    if (c.in_begin) return c.error(GL_INVALID_OPERATION);
    if (!is_primitive(mode)) return c.error(GL_INVALID_ENUM);
    c.in_begin = true;
    c.primitive = mode;
    c.vertices.clear();
    tailor::gl::begin_primitive(c);
  });
}

void GLAPIENTRY glEnd(void) {
  auto* current = tailor::gl::current();
  if (current == nullptr) return;
  current->run([](context& c) {
    if (!c.in_begin) return c.error(GL_INVALID_OPERATION);
    c.in_begin = false;
    tailor::gl::guarded(c, [&] { tailor::gl::end_primitive(c); });
    c.vertices.clear();
  });
}

#define TAILOR_VERTEX(suffix, T)                                                                                          \
  void GLAPIENTRY glVertex2##suffix(T x, T y) { TAILOR_GL_LISTED_ANYWHERE(vertex(c, {double(x), double(y), 0, 1})); }     \
  void GLAPIENTRY glVertex3##suffix(T x, T y, T z) {                                                                      \
    TAILOR_GL_LISTED_ANYWHERE(vertex(c, {double(x), double(y), double(z), 1}));                                           \
  }                                                                                                                       \
  void GLAPIENTRY glVertex4##suffix(T x, T y, T z, T w) {                                                                 \
    TAILOR_GL_LISTED_ANYWHERE(vertex(c, {double(x), double(y), double(z), double(w)}));                                   \
  }                                                                                                                       \
  void GLAPIENTRY glVertex2##suffix##v(const T* v) { glVertex2##suffix(v[0], v[1]); }                                     \
  void GLAPIENTRY glVertex3##suffix##v(const T* v) { glVertex3##suffix(v[0], v[1], v[2]); }                               \
  void GLAPIENTRY glVertex4##suffix##v(const T* v) { glVertex4##suffix(v[0], v[1], v[2], v[3]); }                         \
  void GLAPIENTRY glTexCoord1##suffix(T s) { TAILOR_GL_LISTED_ANYWHERE(c.s.texcoord = {double(s), 0, 0, 1}); }             \
  void GLAPIENTRY glTexCoord2##suffix(T s, T t) { TAILOR_GL_LISTED_ANYWHERE(c.s.texcoord = {double(s), double(t), 0, 1}); } \
  void GLAPIENTRY glTexCoord3##suffix(T s, T t, T r) {                                                                    \
    TAILOR_GL_LISTED_ANYWHERE(c.s.texcoord = {double(s), double(t), double(r), 1});                                       \
  }                                                                                                                       \
  void GLAPIENTRY glTexCoord4##suffix(T s, T t, T r, T q) {                                                               \
    TAILOR_GL_LISTED_ANYWHERE(c.s.texcoord = {double(s), double(t), double(r), double(q)});                               \
  }                                                                                                                       \
  void GLAPIENTRY glTexCoord1##suffix##v(const T* v) { glTexCoord1##suffix(v[0]); }                                       \
  void GLAPIENTRY glTexCoord2##suffix##v(const T* v) { glTexCoord2##suffix(v[0], v[1]); }                                 \
  void GLAPIENTRY glTexCoord3##suffix##v(const T* v) { glTexCoord3##suffix(v[0], v[1], v[2]); }                           \
  void GLAPIENTRY glTexCoord4##suffix##v(const T* v) { glTexCoord4##suffix(v[0], v[1], v[2], v[3]); }                     \
  void GLAPIENTRY glRect##suffix(T x1, T y1, T x2, T y2) {                                                                \
    glBegin(GL_POLYGON);                                                                                                  \
    glVertex2##suffix(x1, y1);                                                                                            \
    glVertex2##suffix(x2, y1);                                                                                            \
    glVertex2##suffix(x2, y2);                                                                                            \
    glVertex2##suffix(x1, y2);                                                                                            \
    glEnd();                                                                                                              \
  }                                                                                                                       \
  void GLAPIENTRY glRect##suffix##v(const T* a, const T* b) { glRect##suffix(a[0], a[1], b[0], b[1]); }

TAILOR_VERTEX(s, GLshort)
TAILOR_VERTEX(i, GLint)
TAILOR_VERTEX(f, GLfloat)
TAILOR_VERTEX(d, GLdouble)

#define TAILOR_COLOUR(suffix, T)                                                                                       \
  void GLAPIENTRY glColor3##suffix(T r, T g, T b) { TAILOR_GL_LISTED_ANYWHERE(colour(c, {unit(r), unit(g), unit(b), 1})); } \
  void GLAPIENTRY glColor4##suffix(T r, T g, T b, T a) {                                                               \
    TAILOR_GL_LISTED_ANYWHERE(colour(c, {unit(r), unit(g), unit(b), unit(a)}));                                        \
  }                                                                                                                    \
  void GLAPIENTRY glColor3##suffix##v(const T* v) { glColor3##suffix(v[0], v[1], v[2]); }                              \
  void GLAPIENTRY glColor4##suffix##v(const T* v) { glColor4##suffix(v[0], v[1], v[2], v[3]); }

TAILOR_COLOUR(b, GLbyte)
TAILOR_COLOUR(s, GLshort)
TAILOR_COLOUR(i, GLint)
TAILOR_COLOUR(ub, GLubyte)
TAILOR_COLOUR(us, GLushort)
TAILOR_COLOUR(ui, GLuint)
TAILOR_COLOUR(f, GLfloat)
TAILOR_COLOUR(d, GLdouble)

#define TAILOR_NORMAL(suffix, T)                                                                                       \
  void GLAPIENTRY glNormal3##suffix(T x, T y, T z) { TAILOR_GL_LISTED_ANYWHERE(c.s.normal = {unit(x), unit(y), unit(z)}); } \
  void GLAPIENTRY glNormal3##suffix##v(const T* v) { glNormal3##suffix(v[0], v[1], v[2]); }

TAILOR_NORMAL(b, GLbyte)
TAILOR_NORMAL(s, GLshort)
TAILOR_NORMAL(i, GLint)
TAILOR_NORMAL(f, GLfloat)
TAILOR_NORMAL(d, GLdouble)

}  // extern "C"
