// GL entry points for the matrix stacks: mode, load, multiply, push, pop, translate, rotate,
// scale, frustum and ortho.
#include <GL/gl.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/api.hpp"

using tailor::gl::context;

namespace {

tailor::gl::matrix_stack& stack(context& c) {
  switch (c.s.matrix_mode) {
    case GL_PROJECTION: return c.s.projection;
    case GL_TEXTURE: return c.s.texture;
    default: return c.s.modelview;
  }
}

void multiply(context& c, const glm::dmat4& m) { stack(c).top() = stack(c).top() * m; }

template <class T>
glm::dmat4 matrix_of(const T* m) {
  glm::dmat4 out;
  for (int k = 0; k < 16; ++k) out[k / 4][k % 4] = m[k];
  return out;
}

}  // namespace

extern "C" {

void GLAPIENTRY glMatrixMode(GLenum mode) {
  TAILOR_GL_LISTED(if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return c.error(GL_INVALID_ENUM);
                   c.s.matrix_mode = mode);
}
void GLAPIENTRY glLoadIdentity(void) { TAILOR_GL_LISTED(stack(c).top() = glm::dmat4(1)); }
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  const auto x = matrix_of(m);
  TAILOR_GL_LISTED(stack(c).top() = x);
}
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  const auto x = matrix_of(m);
  TAILOR_GL_LISTED(stack(c).top() = x);
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  const auto x = matrix_of(m);
  TAILOR_GL_LISTED(multiply(c, x));
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  const auto x = matrix_of(m);
  TAILOR_GL_LISTED(multiply(c, x));
}
void GLAPIENTRY glPushMatrix(void) {
  TAILOR_GL_LISTED({
    auto& st = stack(c);
    if (st.m.size() >= st.limit) return c.error(GL_STACK_OVERFLOW);
    st.m.push_back(st.top());
  });
}
void GLAPIENTRY glPopMatrix(void) {
  TAILOR_GL_LISTED({
    auto& st = stack(c);
    if (st.m.size() <= 1) return c.error(GL_STACK_UNDERFLOW);
    st.m.pop_back();
  });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  TAILOR_GL_LISTED(multiply(c, glm::translate(glm::dmat4(1), glm::dvec3(x, y, z))));
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { glTranslated(x, y, z); }
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) { TAILOR_GL_LISTED(multiply(c, glm::scale(glm::dmat4(1), glm::dvec3(x, y, z)))); }
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { glScaled(x, y, z); }
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  TAILOR_GL_LISTED({
    const glm::dvec3 axis(x, y, z);
    if (glm::length(axis) == 0) return;
    multiply(c, glm::rotate(glm::dmat4(1), glm::radians(angle), glm::normalize(axis)));
  });
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { glRotated(angle, x, y, z); }
void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  TAILOR_GL_LISTED({
    if (n <= 0 || f <= 0 || l == r || b == t || n == f) return c.error(GL_INVALID_VALUE);
    multiply(c, glm::frustum(l, r, b, t, n, f));
  });
}
void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  TAILOR_GL_LISTED({
    if (l == r || b == t || n == f) return c.error(GL_INVALID_VALUE);
    glm::dmat4 m(1);
    m[0][0] = 2 / (r - l);
    m[1][1] = 2 / (t - b);
    m[2][2] = -2 / (f - n);
    m[3][0] = -(r + l) / (r - l);
    m[3][1] = -(t + b) / (t - b);
    m[3][2] = -(f + n) / (f - n);
    multiply(c, m);
  });
}

}  // extern "C"
