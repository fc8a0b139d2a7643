// GL entry points of display lists (kept on the host: docs/gl.md), user clip planes, and
// selection (GL_SELECT, on the host) with its name stack; feedback is refused.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "gl/api.hpp"

using tailor::gl::context;

namespace {

constexpr int max_list_nesting = 64;
constexpr std::size_t max_name_stack = 64;

void call_list(context& c, GLuint list) {
  const auto it = c.lists.find(list);
  if (it == c.lists.end()) return;  // GL: an undefined list does nothing
  if (c.call_depth >= max_list_nesting) return;
  ++c.call_depth;
  // A copy: a list may redefine lists as it runs (glNewList is not compiled, but glDeleteLists
  // from another list's call is the caller's to avoid; the copy keeps us safe either way).
  const auto commands = it->second.commands;
  for (const auto& command : commands) command(c);
  --c.call_depth;
}

// A hit record: names, then min and max depth scaled to 2^32 - 1 (GL 1.1, 5.2).
void write_hit(context& c) {
  if (!c.select_hit) return;
  const std::size_t needed = 3 + c.name_stack.size();
  if (c.select_written + needed > static_cast<std::size_t>(c.select_size)) {
    c.select_overflow = true;
  } else {
    GLuint* out = c.select_buffer + c.select_written;
    out[0] = static_cast<GLuint>(c.name_stack.size());
    out[1] = static_cast<GLuint>(std::lround(std::clamp(c.select_min_z, 0.0, 1.0) * 4294967295.0));
    out[2] = static_cast<GLuint>(std::lround(std::clamp(c.select_max_z, 0.0, 1.0) * 4294967295.0));
    std::copy(c.name_stack.begin(), c.name_stack.end(), out + 3);
    c.select_written += needed;
  }
  ++c.select_hits;
  c.select_hit = false;
  c.select_min_z = 1;
  c.select_max_z = 0;
}

}  // namespace

extern "C" {

GLuint GLAPIENTRY glGenLists(GLsizei range) {
  TAILOR_GL_CONTEXT(0);
  if (range < 0) {
    c->error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  // The first run of `range` free names.
  GLuint first = 1;
  for (;;) {
    GLuint k = 0;
    while (k < static_cast<GLuint>(range) && !c->lists.count(first + k)) ++k;
    if (k == static_cast<GLuint>(range)) break;
    first += k + 1;
  }
  for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) c->lists[first + k];
  return first;
}

void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  TAILOR_GL_CONTEXT();
  if (list == 0) return c->error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c->error(GL_INVALID_ENUM);
  if (c->compiling != 0) return c->error(GL_INVALID_OPERATION);
  c->compiling = list;
  c->execute_while_compiling = mode == GL_COMPILE_AND_EXECUTE;
  c->compiled.commands.clear();
}

void GLAPIENTRY glEndList(void) {
  TAILOR_GL_CONTEXT();
  if (c->compiling == 0) return c->error(GL_INVALID_OPERATION);
  c->lists[c->compiling] = std::move(c->compiled);
  c->compiled = {};
  c->compiling = 0;
}

void GLAPIENTRY glCallList(GLuint list) {
  auto* current = tailor::gl::current();
  if (current == nullptr) return;
  current->run([=](context& c) { call_list(c, list); });
}

void GLAPIENTRY glListBase(GLuint base) { TAILOR_GL_LISTED(c.list_base = base); }

void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  TAILOR_GL_CONTEXT();
  if (n < 0) return c->error(GL_INVALID_VALUE);
  std::vector<GLuint> names;
  for (GLsizei i = 0; i < n; ++i) {
    switch (type) {
      case GL_BYTE: names.push_back(static_cast<GLuint>(static_cast<const GLbyte*>(lists)[i])); break;
      case GL_UNSIGNED_BYTE: names.push_back(static_cast<const GLubyte*>(lists)[i]); break;
      case GL_SHORT: names.push_back(static_cast<GLuint>(static_cast<const GLshort*>(lists)[i])); break;
      case GL_UNSIGNED_SHORT: names.push_back(static_cast<const GLushort*>(lists)[i]); break;
      case GL_INT: names.push_back(static_cast<GLuint>(static_cast<const GLint*>(lists)[i])); break;
      case GL_UNSIGNED_INT: names.push_back(static_cast<const GLuint*>(lists)[i]); break;
      case GL_FLOAT: names.push_back(static_cast<GLuint>(static_cast<const GLfloat*>(lists)[i])); break;
      default: return c->error(GL_INVALID_ENUM);
    }
  }
  c->run([names](context& k) {
    for (const GLuint name : names) call_list(k, k.list_base + name);
  });
}

void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  TAILOR_GL_CONTEXT();
  if (range < 0) return c->error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < range; ++k) c->lists.erase(list + static_cast<GLuint>(k));
}

GLboolean GLAPIENTRY glIsList(GLuint list) {
  TAILOR_GL_CONTEXT(GL_FALSE);
  return c->lists.count(list) != 0;
}

void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  const glm::dvec4 e(equation[0], equation[1], equation[2], equation[3]);
  TAILOR_GL_LISTED({
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) return c.error(GL_INVALID_ENUM);
    // Kept in eye space: the plane times the inverse of the modelview matrix (GL 1.1, 2.11).
    c.s.clip_planes[plane - GL_CLIP_PLANE0] = e * glm::inverse(c.s.modelview.top());
  });
}

void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  TAILOR_GL_CONTEXT();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) return c->error(GL_INVALID_ENUM);
  const auto& p = c->s.clip_planes[plane - GL_CLIP_PLANE0];
  for (int k = 0; k < 4; ++k) equation[k] = p[k];
}

void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  TAILOR_GL_CONTEXT();
  if (size < 0) return c->error(GL_INVALID_VALUE);
  if (c->s.render_mode == GL_SELECT) return c->error(GL_INVALID_OPERATION);
  c->select_buffer = buffer;
  c->select_size = size;
}

void GLAPIENTRY glFeedbackBuffer(GLsizei, GLenum, GLfloat*) {
  TAILOR_GL_CONTEXT();
  c->warn_once("feedback (glFeedbackBuffer, GL_FEEDBACK) is not offered: GL_INVALID_OPERATION (docs/gl.md)");
  c->error(GL_INVALID_OPERATION);
}

GLint GLAPIENTRY glRenderMode(GLenum mode) {
  TAILOR_GL_CONTEXT(0);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    c->error(GL_INVALID_ENUM);
    return 0;
  }
  if (mode == GL_FEEDBACK) {
    c->warn_once("feedback (glFeedbackBuffer, GL_FEEDBACK) is not offered: GL_INVALID_OPERATION (docs/gl.md)");
    c->error(GL_INVALID_OPERATION);
    return 0;
  }
  if (mode == GL_SELECT && c->select_buffer == nullptr) {
    c->error(GL_INVALID_OPERATION);
    return 0;
  }
  GLint result = 0;
  if (c->s.render_mode == GL_SELECT) {
    write_hit(*c);
    result = c->select_overflow ? -1 : c->select_hits;
  }
  c->s.render_mode = mode;
  c->select_written = 0;
  c->select_hits = 0;
  c->select_overflow = false;
  c->select_hit = false;
  c->select_min_z = 1;
  c->select_max_z = 0;
  c->name_stack.clear();
  return result;
}

void GLAPIENTRY glInitNames(void) {
  TAILOR_GL_LISTED(if (c.s.render_mode == GL_SELECT) write_hit(c); c.name_stack.clear());
}
void GLAPIENTRY glPushName(GLuint name) {
  TAILOR_GL_LISTED({
    if (c.s.render_mode != GL_SELECT) return;
    write_hit(c);
    if (c.name_stack.size() >= max_name_stack) return c.error(GL_STACK_OVERFLOW);
    c.name_stack.push_back(name);
  });
}
void GLAPIENTRY glPopName(void) {
  TAILOR_GL_LISTED({
    if (c.s.render_mode != GL_SELECT) return;
    write_hit(c);
    if (c.name_stack.empty()) return c.error(GL_STACK_UNDERFLOW);
    c.name_stack.pop_back();
  });
}
void GLAPIENTRY glLoadName(GLuint name) {
  TAILOR_GL_LISTED({
    if (c.s.render_mode != GL_SELECT) return;
    if (c.name_stack.empty()) return c.error(GL_INVALID_OPERATION);
    write_hit(c);
    c.name_stack.back() = name;
  });
}

}  // extern "C"
