// One GL context: its state, its texture objects and display lists, the primitive being
// assembled, and the driver that owns its board; the current context of the calling thread.
#pragma once

#include <GL/gl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/driver.hpp"
#include "gl/state.hpp"

namespace tailor::gl {

struct display_list {
  std::vector<list_command> commands;
};

struct context {
  context(GLenum format, int depth_bits, std::unique_ptr<driver> d) : format(format), depth_bits(depth_bits), board(std::move(d)) {}

  GLenum format;  // OSMESA_RGBA, ...
  int depth_bits;
  std::unique_ptr<driver> board;
  gl_state s;

  // The buffer made current (OSMesaMakeCurrent), rows bottom first unless y_up is false.
  void* buffer = nullptr;
  int width = 0, height = 0;
  int row_length = 0;  // in pixels; 0: the width
  bool y_up = true;
  bool ever_current = false;
  std::vector<std::uint16_t> depth_copy;  // OSMesaGetDepthBuffer's, rows from the bottom

  // Texture objects; name 0 is the default texture of each target.
  std::map<GLuint, texture_object> textures;
  GLuint next_texture_name = 1;

  // Display lists.
  std::map<GLuint, display_list> lists;
  GLuint next_list_name = 1;
  GLuint compiling = 0;  // the list being compiled, 0 for none
  bool execute_while_compiling = false;
  display_list compiled;
  int call_depth = 0;
  GLuint list_base = 0;

  // The primitive between glBegin and glEnd.
  bool in_begin = false;
  GLenum primitive = 0;
  std::vector<pipeline_vertex> vertices;
  // What lighting needs of the state that cannot change between glBegin and glEnd: the
  // enabled lights and the normal matrix, taken at glBegin.
  std::vector<host::light_source> primitive_lights;
  glm::dmat3 primitive_normal_matrix{1};
  // The vertex pipeline's working polygons (gl/pipeline.cpp), kept so that a triangle on its
  // way to the driver allocates nothing: the polygon in clip space, its window points (x, y
  // up, depth, clip w), and one triangle's window vertices.
  struct pipeline_scratch {
    std::vector<pipeline_vertex> polygon;
    std::vector<glm::dvec4> window;
    std::vector<host::window_vertex> triangle;
  } scratch;

  // Selection (GL_SELECT), done on the host.
  std::vector<GLuint> name_stack;
  GLuint* select_buffer = nullptr;
  GLsizei select_size = 0;
  std::size_t select_written = 0;
  GLint select_hits = 0;
  bool select_hit = false, select_overflow = false;
  double select_min_z = 1, select_max_z = 0;

  once_warnings warnings;

  // Runs a command now, or records it into the list being compiled (and runs it too in
  // GL_COMPILE_AND_EXECUTE mode), as GL does for the commands a list can hold.
  template <class F>
  void run(F&& f) {
    if (compiling != 0) {
      compiled.commands.emplace_back(f);
      if (!execute_while_compiling) return;
    }
    f(*this);
  }

  // Sets the GL error (the first since the last glGetError wins, as GL keeps it).
  void error(GLenum e) {
    if (s.error == GL_NO_ERROR) s.error = e;
  }
  // Prints one warning per kind to stderr ("tailor gl: ...").
  void warn_once(const std::string& what) { warnings.warn(what); }

  texture_object& bound_texture(GLenum target) {
    return textures[target == GL_TEXTURE_1D ? s.bound_1d : s.bound_2d];
  }
};

// The calling thread's current context, or null.
context* current();
void make_current(context* c);

// The current context for an API call; null (and the call is ignored) if there is none.
// Calls between glBegin and glEnd other than the vertex commands set GL_INVALID_OPERATION.
context* outside_begin();

}  // namespace tailor::gl
