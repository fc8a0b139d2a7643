// The OSMesa llvmpipe renderer: one off-screen context, the scene's textures as GL objects,
// each frame's window triangles as client vertex arrays drawn in their order.
#include "reference/osmesa_renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace tailor::reference {

namespace {

// Interleaved, so that a triangle's three vertices are written once, in one place.
struct gl_vertex {
  float position[4];  // clip space
  float colour[3];
  float texcoord[4];  // s, t (0..1 over the texture), r, q
};

using texture_key = std::tuple<int, host::texture_wrap, host::texture_filter>;

void check_gl(const char* where) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format("osmesa_renderer: GL error {:#06x} in {}", e, where));
  }
}

std::string gl_string(GLenum name) {
  const auto* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

struct osmesa_renderer::state {
  glm::dvec3 background{0};
  std::vector<glm::dvec2> texture_sizes;  // in texels, by scene texture index
  int width = 0, height = 0;
  gl_perspective perspective = gl_perspective::by_w;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, bottom row first
  std::string renderer, version;
  std::map<texture_key, GLuint> textures;
  // Kept from frame to frame, so that a frame allocates nothing once they have grown.
  std::vector<gl_vertex> vertices;
  struct batch {
    GLuint texture;  // 0: untextured
    GLint first;
    GLsizei count;
  };
  std::vector<batch> batches;

  void make_current() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("osmesa_renderer: OSMesaMakeCurrent failed");
  }
};

osmesa_renderer::osmesa_renderer(const host::scene& s, int width, int height, gl_perspective perspective)
    : state_(std::make_unique<state>()) {
  if (width < 1 || height < 1) throw std::invalid_argument("osmesa_renderer: the frame needs a width and a height");
  auto& st = *state_;
  st.background = s.background;
  for (const auto& t : s.textures) st.texture_sizes.emplace_back(t.width, t.height);
  st.width = width;
  st.height = height;
  st.perspective = perspective;
  st.buffer.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  // One thread whatever the caller's environment says: the comparison is one core's work.
  setenv("LP_NUM_THREADS", "1", 1);
  st.context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  if (!st.context) throw std::runtime_error("osmesa_renderer: OSMesaCreateContextExt made no context (is libOSMesa installed?)");
  try {
    st.make_current();
    st.renderer = gl_string(GL_RENDERER);
    st.version = gl_string(GL_VERSION);
    if (st.renderer.find("llvmpipe") == std::string::npos) {
      throw std::runtime_error("osmesa_renderer: OSMesa renders with '" + st.renderer +
                               "', not llvmpipe (is GALLIUM_DRIVER set?); the comparison is against llvmpipe");
    }
    glViewport(0, 0, width, height);
    // The vertices arrive in clip space: no transform.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);    // the colours are lit on the host
    glDisable(GL_CULL_FACE);   // project_lit() has culled the back faces
    glDisable(GL_DITHER);      // the model rounds to nearest
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthRange(0, 1);
    glClearDepth(1);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // A texture object for each texture, wrap and filter that a material uses (GL 1.1 keeps
    // wrap and filter in the object), uploaded here and not in a frame.
    for (const auto& m : s.materials) {
      if (m.texture < 0) continue;
      const texture_key key{m.texture, m.wrap, m.filter};
      if (st.textures.count(key)) continue;
      const auto& t = s.textures.at(static_cast<std::size_t>(m.texture));
      if (t.rgba.size() != 4 * static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height)) {
        throw std::invalid_argument("osmesa_renderer: texture '" + t.name + "' has no RGBA texels (an ir texture?)");
      }
      GLuint id = 0;
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      const GLint wrap = m.wrap == host::texture_wrap::clamp ? GL_CLAMP_TO_EDGE : m.wrap == host::texture_wrap::border ? GL_CLAMP : GL_REPEAT;
      const GLint filter = m.filter == host::texture_filter::bilinear ? GL_LINEAR : GL_NEAREST;
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
      // No mipmaps: the model samples the base level however far a texture is minified.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
      // Row 0 is the image's top row, at t = 0, as texel row 0 of the model.
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
      st.textures.emplace(key, id);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    check_gl("setting up the context");
  } catch (...) {
    OSMesaDestroyContext(st.context);
    throw;
  }
}

// The context's texture objects go with it.
osmesa_renderer::~osmesa_renderer() { OSMesaDestroyContext(state_->context); }

void osmesa_renderer::draw(const host::window_frame& frame) {
  auto& st = *state_;
  st.make_current();
  st.vertices.resize(3 * frame.triangles.size());
  st.batches.clear();
  const double to_ndc_x = 2.0 / st.width, to_ndc_y = 2.0 / st.height;
  const bool by_w = st.perspective == gl_perspective::by_w;
  texture_key last_key{-2, {}, {}};
  GLuint last_texture = 0;
  std::size_t n = 0;
  for (const auto& t : frame.triangles) {
    // Consecutive triangles with one texture state are one draw; the order is kept, so that
    // ties in depth go to the first drawn, as in the C-sim.
    const texture_key key{t.texture, t.wrap, t.filter};
    if (key != last_key) {
      last_key = key;
      last_texture = 0;
      if (t.texture >= 0) {
        const auto it = st.textures.find(key);
        if (it == st.textures.end()) throw std::invalid_argument("osmesa_renderer: a triangle's texture is no material's");
        last_texture = it->second;
      }
      st.batches.push_back({last_texture, static_cast<GLint>(n), 0});
    }
    const glm::dvec2 size = t.texture >= 0 ? st.texture_sizes[static_cast<std::size_t>(t.texture)] : glm::dvec2(1);
    for (const auto& v : t.v) {
      auto& o = st.vertices[n++];
      // Window z = 1 - q: affine on screen and nearer is less, the C-sim's depth.
      const double x = v.x * to_ndc_x - 1, y = 1 - v.y * to_ndc_y, z = 1 - 2 * v.q;
      const double w = by_w ? 1 / v.q : 1;
      o.position[0] = static_cast<float>(x * w);
      o.position[1] = static_cast<float>(y * w);
      o.position[2] = static_cast<float>(z * w);
      o.position[3] = static_cast<float>(w);
      for (int k = 0; k < 3; ++k) o.colour[k] = static_cast<float>(v.colour[k]);
      // uv_q is in texels times q; GL's coordinates are 0..1 across the texture.
      const double sq = v.uv_q.x / size.x, tq = v.uv_q.y / size.y;
      if (by_w) {
        o.texcoord[0] = static_cast<float>(sq / v.q);
        o.texcoord[1] = static_cast<float>(tq / v.q);
        o.texcoord[3] = 1;
      } else {
        o.texcoord[0] = static_cast<float>(sq);
        o.texcoord[1] = static_cast<float>(tq);
        o.texcoord[3] = static_cast<float>(v.q);
      }
      o.texcoord[2] = 0;
    }
    st.batches.back().count += 3;
  }
  const auto& bg = st.background;
  glClearColor(static_cast<float>(bg.r), static_cast<float>(bg.g), static_cast<float>(bg.b), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!st.vertices.empty()) {
    constexpr GLsizei stride = sizeof(gl_vertex);
    glVertexPointer(4, GL_FLOAT, stride, st.vertices.data()->position);
    glColorPointer(3, GL_FLOAT, stride, st.vertices.data()->colour);
    glTexCoordPointer(4, GL_FLOAT, stride, st.vertices.data()->texcoord);
  }
  for (const auto& b : st.batches) {
    if (b.texture) {
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, b.texture);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    glDrawArrays(GL_TRIANGLES, b.first, b.count);
  }
  glFinish();
  check_gl("drawing a frame");
}

host::rgb_image osmesa_renderer::image() const {
  const auto& st = *state_;
  host::rgb_image img{st.width, st.height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(st.width) * st.height)};
  for (int y = 0; y < st.height; ++y) {
    // OSMesa's row 0 is the bottom one (OSMESA_Y_UP): the image's row y is GL's height-1-y.
    const auto* row = &st.buffer[4 * static_cast<std::size_t>(st.height - 1 - y) * st.width];
    for (int x = 0; x < st.width; ++x) {
      auto* out = img.at(x, y);
      for (int k = 0; k < 3; ++k) out[k] = row[4 * x + k];
    }
  }
  return img;
}

const std::string& osmesa_renderer::renderer() const { return state_->renderer; }
const std::string& osmesa_renderer::version() const { return state_->version; }

}  // namespace tailor::reference
