// GL entry points of vertex arrays: the pointers and their client state, glArrayElement,
// glDrawArrays, glDrawElements and glInterleavedArrays.
#include <GL/gl.h>

#include <cstring>

#include "gl/api.hpp"

using tailor::gl::array_pointer;
using tailor::gl::context;

namespace {

int type_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

// Component k of element i; integer colours are normalised as glColor normalises them.
double component(const array_pointer& a, GLint i, int k, bool normalised) {
  const int size = type_size(a.type);
  const std::size_t stride = a.stride != 0 ? static_cast<std::size_t>(a.stride) : static_cast<std::size_t>(size) * a.size;
  const auto* p = static_cast<const std::uint8_t*>(a.pointer) + stride * static_cast<std::size_t>(i) + static_cast<std::size_t>(k) * size;
  auto read = [&](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (a.type) {
    case GL_BYTE: return normalised ? (2.0 * read(GLbyte{}) + 1) / 255 : read(GLbyte{});
    case GL_UNSIGNED_BYTE: return normalised ? read(GLubyte{}) / 255.0 : read(GLubyte{});
    case GL_SHORT: return normalised ? (2.0 * read(GLshort{}) + 1) / 65535 : read(GLshort{});
    case GL_UNSIGNED_SHORT: return normalised ? read(GLushort{}) / 65535.0 : read(GLushort{});
    case GL_INT: return normalised ? (2.0 * read(GLint{}) + 1) / 4294967295.0 : read(GLint{});
    case GL_UNSIGNED_INT: return normalised ? read(GLuint{}) / 4294967295.0 : read(GLuint{});
    case GL_FLOAT: return read(GLfloat{});
    default: return read(GLdouble{});
  }
}

glm::dvec4 element(const array_pointer& a, GLint i, bool normalised, glm::dvec4 v) {
  for (int k = 0; k < a.size; ++k) v[k] = component(a, i, k, normalised);
  return v;
}

// Element i of the enabled arrays, as the immediate-mode commands (so that a display list
// being compiled takes the values now, as GL has it).
void array_element(context& c, GLint i) {
  const auto& a = c.s.arrays;
  if (a.normal.enabled) {
    const auto n = element(a.normal, i, true, {0, 0, 1, 0});
    glNormal3d(n.x, n.y, n.z);
  }
  if (a.colour.enabled) {
    const auto k = element(a.colour, i, true, {0, 0, 0, 1});
    glColor4d(k.r, k.g, k.b, k.a);
  }
  if (a.texcoord.enabled) {
    const auto t = element(a.texcoord, i, false, {0, 0, 0, 1});
    glTexCoord4d(t.x, t.y, t.z, t.w);
  }
  if (a.vertex.enabled) {
    const auto v = element(a.vertex, i, false, {0, 0, 0, 1});
    glVertex4d(v.x, v.y, v.z, v.w);
  }
}

array_pointer* client_array(context& c, GLenum array) {
  auto& a = c.s.arrays;
  switch (array) {
    case GL_VERTEX_ARRAY: return &a.vertex;
    case GL_NORMAL_ARRAY: return &a.normal;
    case GL_COLOR_ARRAY: return &a.colour;
    case GL_TEXTURE_COORD_ARRAY: return &a.texcoord;
    default: return nullptr;
  }
}

void set_pointer(array_pointer& a, context& c, GLint size, GLenum type, GLsizei stride, const GLvoid* pointer, int min_size, int max_size) {
  if (size < min_size || size > max_size || stride < 0) return c.error(GL_INVALID_VALUE);
  if (type_size(type) == 0) return c.error(GL_INVALID_ENUM);
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
}

}  // namespace

extern "C" {

void GLAPIENTRY glEnableClientState(GLenum array) {
  TAILOR_GL_CONTEXT();
  if (auto* a = client_array(*c, array)) a->enabled = true;
  else c->error(GL_INVALID_ENUM);
}
void GLAPIENTRY glDisableClientState(GLenum array) {
  TAILOR_GL_CONTEXT();
  if (auto* a = client_array(*c, array)) a->enabled = false;
  else c->error(GL_INVALID_ENUM);
}

void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  TAILOR_GL_CONTEXT();
  set_pointer(c->s.arrays.vertex, *c, size, type, stride, ptr, 2, 4);
}
void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  TAILOR_GL_CONTEXT();
  set_pointer(c->s.arrays.normal, *c, 3, type, stride, ptr, 3, 3);
}
void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  TAILOR_GL_CONTEXT();
  set_pointer(c->s.arrays.colour, *c, size, type, stride, ptr, 3, 4);
}
void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  TAILOR_GL_CONTEXT();
  set_pointer(c->s.arrays.texcoord, *c, size, type, stride, ptr, 1, 4);
}

void GLAPIENTRY glArrayElement(GLint i) {
  auto* c = tailor::gl::current();
  if (c == nullptr) return;
  array_element(*c, i);
}

void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  TAILOR_GL_CONTEXT();
  if (count < 0) return c->error(GL_INVALID_VALUE);
  if (mode > GL_POLYGON) return c->error(GL_INVALID_ENUM);
  glBegin(mode);
  for (GLint i = 0; i < count; ++i) array_element(*c, first + i);
  glEnd();
}

void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  TAILOR_GL_CONTEXT();
  if (count < 0) return c->error(GL_INVALID_VALUE);
  if (mode > GL_POLYGON || (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)) return c->error(GL_INVALID_ENUM);
  glBegin(mode);
  for (GLsizei k = 0; k < count; ++k) {
    GLint i = 0;
    if (type == GL_UNSIGNED_BYTE) i = static_cast<const GLubyte*>(indices)[k];
    else if (type == GL_UNSIGNED_SHORT) i = static_cast<const GLushort*>(indices)[k];
    else i = static_cast<GLint>(static_cast<const GLuint*>(indices)[k]);
    array_element(*c, i);
  }
  glEnd();
}

void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  TAILOR_GL_CONTEXT();
  // Per format: texcoord size, colour size (and whether unsigned bytes), normal, vertex size.
  struct layout {
    GLenum format;
    int t, k;
    bool k_ubyte;
    bool n;
    int v;
  };
  static const layout layouts[] = {
      {GL_V2F, 0, 0, false, false, 2},         {GL_V3F, 0, 0, false, false, 3},
      {GL_C4UB_V2F, 0, 4, true, false, 2},     {GL_C4UB_V3F, 0, 4, true, false, 3},
      {GL_C3F_V3F, 0, 3, false, false, 3},     {GL_N3F_V3F, 0, 0, false, true, 3},
      {GL_C4F_N3F_V3F, 0, 4, false, true, 3},  {GL_T2F_V3F, 2, 0, false, false, 3},
      {GL_T4F_V4F, 4, 0, false, false, 4},     {GL_T2F_C4UB_V3F, 2, 4, true, false, 3},
      {GL_T2F_C3F_V3F, 2, 3, false, false, 3}, {GL_T2F_N3F_V3F, 2, 0, false, true, 3},
      {GL_T2F_C4F_N3F_V3F, 2, 4, false, true, 3}, {GL_T4F_C4F_N3F_V4F, 4, 4, false, true, 4}};
  const layout* l = nullptr;
  for (const auto& x : layouts) {
    if (x.format == format) l = &x;
  }
  if (l == nullptr) return c->error(GL_INVALID_ENUM);
  if (stride < 0) return c->error(GL_INVALID_VALUE);
  const int f = sizeof(GLfloat);
  const int colour_bytes = l->k_ubyte ? 4 : l->k * f;
  const int total = l->t * f + colour_bytes + (l->n ? 3 * f : 0) + l->v * f;
  const GLsizei s = stride != 0 ? stride : total;
  const auto* base = static_cast<const std::uint8_t*>(pointer);
  auto& a = c->s.arrays;
  int offset = 0;
  a.texcoord.enabled = l->t > 0;
  if (l->t > 0) a.texcoord = {true, l->t, GL_FLOAT, s, base + offset}, offset += l->t * f;
  a.colour.enabled = l->k > 0;
  if (l->k > 0) a.colour = {true, l->k, static_cast<GLenum>(l->k_ubyte ? GL_UNSIGNED_BYTE : GL_FLOAT), s, base + offset}, offset += colour_bytes;
  a.normal.enabled = l->n;
  if (l->n) a.normal = {true, 3, GL_FLOAT, s, base + offset}, offset += 3 * f;
  a.vertex = {true, l->v, GL_FLOAT, s, base + offset};
}

}  // extern "C"
