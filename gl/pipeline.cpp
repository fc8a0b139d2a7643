// The host's vertex pipeline: transform and lighting, assembly, clipping, the divide and the
// viewport, flat shading, culling and texture selection, into the driver's window triangles.
#include "gl/pipeline.hpp"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>


namespace tailor::gl {

namespace {

host::light_material material_of(const material_state& m) {
  return {glm::dvec3(m.ambient), glm::dvec3(m.diffuse), glm::dvec3(m.specular), glm::dvec3(m.emission), m.shininess};
}

std::vector<host::light_source> enabled_lights(const gl_state& s) {
  std::vector<host::light_source> out;
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    if (!s.enabled.light[i]) continue;
    const auto& l = s.lights[i];
    host::light_source h;
    h.ambient = glm::dvec3(l.ambient);
    h.diffuse = glm::dvec3(l.diffuse);
    h.specular = glm::dvec3(l.specular);
    if (l.position.w != 0) {
      h.positional = true;
      h.position = glm::dvec3(l.position) / l.position.w;
    } else {
      h.direction = glm::dvec3(l.position);
    }
    h.constant_attenuation = l.constant;
    h.linear_attenuation = l.linear;
    h.quadratic_attenuation = l.quadratic;
    h.spot_direction = l.spot_direction;
    h.spot_exponent = l.spot_exponent;
    h.spot_cutoff = l.spot_cutoff;
    out.push_back(h);
  }
  return out;
}

// Clip space: near and far (-w <= z <= w), a guard band of eight times the view volume in x
// and y (so that the divide stays finite), and the enabled user planes in eye space.
constexpr double guard = 8;

template <class F>
void for_each_plane(const gl_state& s, F&& f) {
  f([](const pipeline_vertex& v) { return v.clip.z + v.clip.w; });
  f([](const pipeline_vertex& v) { return v.clip.w - v.clip.z; });
  f([](const pipeline_vertex& v) { return guard * v.clip.w - v.clip.x; });
  f([](const pipeline_vertex& v) { return guard * v.clip.w + v.clip.x; });
  f([](const pipeline_vertex& v) { return guard * v.clip.w - v.clip.y; });
  f([](const pipeline_vertex& v) { return guard * v.clip.w + v.clip.y; });
  for (std::size_t k = 0; k < s.clip_planes.size(); ++k) {
    if (!s.enabled.clip_plane[k]) continue;
    const glm::dvec4 p = s.clip_planes[k];
    f([p](const pipeline_vertex& v) { return glm::dot(p, v.eye); });
  }
}

// A clip-space position in the window: x, y (y up), depth in [0, 1], and the clip w.
using window_point = glm::dvec4;

window_point to_window(const gl_state& s, const glm::dvec4& clip) {
  const double inv_w = 1 / clip.w;
  const auto& vp = s.viewport;
  return {vp[0] + (clip.x * inv_w + 1) * 0.5 * vp[2], vp[1] + (clip.y * inv_w + 1) * 0.5 * vp[3],
          s.depth_near + (s.depth_far - s.depth_near) * (clip.z * inv_w + 1) * 0.5, clip.w};
}

// The near plane's w in the projection (glFrustum's n): q = near / w is 1 there.
double near_w(const gl_state& s) {
  const auto& p = s.projection.top();
  const double n = p[3][2] / (p[2][2] - 1);
  return std::isfinite(n) && n > 0 ? n : 1;
}

const texture_object* active_texture(context& c) {
  auto usable = [](const texture_object& t) {
    const bool mipmapped = t.min_filter != GL_NEAREST && t.min_filter != GL_LINEAR;
    return t.complete() && (!mipmapped || t.mipmap_complete);
  };
  if (c.s.enabled.texture_2d) {
    const auto& t = c.textures[c.s.bound_2d];
    return t.target == GL_TEXTURE_2D && usable(t) ? &t : nullptr;
  }
  if (c.s.enabled.texture_1d) {
    const auto& t = c.textures[c.s.bound_1d];
    return t.target == GL_TEXTURE_1D && usable(t) ? &t : nullptr;
  }
  return nullptr;
}

// GL_CLAMP is GL 1.1's clamp with the border colour; GL_CLAMP_TO_EDGE clamps to the edge texel.
host::texture_wrap wrap_of(GLenum w) {
  return w == GL_REPEAT ? host::texture_wrap::repeat : w == GL_CLAMP ? host::texture_wrap::border : host::texture_wrap::clamp;
}
host::texture_filter filter_of(GLenum f) {
  return f == GL_NEAREST || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ? host::texture_filter::nearest
                                                                                              : host::texture_filter::bilinear;
}

depth_state depth_of(const gl_state& s) {
  if (!s.enabled.depth_test) return {raster::depth_func::always, false};
  return {raster::depth_func_from_gl(s.depth_func), s.depth_mask};
}

void warn_unsupported_fragment_state(context& c) {
  const auto& e = c.s.enabled;
  const std::string the = std::string("the ") + c.board->configuration().name + " configuration";
  if (e.blend) c.warn_once("blending: " + the + "'s fill does not read the frame; drawn opaque");
  if (e.alpha_test) c.warn_once("the alpha test: " + the + " has no alpha; every fragment passes");
  if (e.fog) {
    c.warn_once("fog: " + the + (c.board->configuration().grey ? "'s depth cue is linear in near/w, which GL's fog is not" : " has no depth cueing") +
                "; drawn without fog");
  }
  if (e.stencil_test) c.warn_once("the stencil test: " + the + " has no stencil buffer; ignored");
  if (e.polygon_offset_fill) c.warn_once("polygon offset: not applied (docs/gl.md)");
  if (!(c.s.colour_mask[0] && c.s.colour_mask[1] && c.s.colour_mask[2])) c.warn_once("glColorMask: " + the + "'s fill writes every channel");
}

// The pipeline interpolates colour linearly in the window; GL (and llvmpipe) interpolate it
// perspective-correct. An edge whose ends differ in w by a ratio rho and in colour by dc is
// off by at most dc (sqrt(rho) - 1) / (sqrt(rho) + 1) in between; the driver halves such edges
// (in clip space, where the midpoint is the perspective-correct one) until that is below a
// quarter of an RGB555 step. The test is the edge's alone, so two triangles that share an
// edge split it alike and the mesh stays watertight.
constexpr double colour_error_limit = 2.0 / 255;

constexpr int max_subdivision = 10;

bool split_edge(const pipeline_vertex& a, const pipeline_vertex& b) {
  const double lo = std::min(a.clip.w, b.clip.w), hi = std::max(a.clip.w, b.clip.w);
  if (!(lo > 0) || hi <= lo * (1 + 1e-9)) return false;
  const double dc = std::max(glm::length(glm::dvec3(a.front - b.front)), glm::length(glm::dvec3(a.back - b.back)));
  const double r = std::sqrt(hi / lo);
  return dc * (r - 1) / (r + 1) > colour_error_limit;
}

// The midpoint in a canonical order, so that both triangles of an edge get the same bits.
pipeline_vertex midpoint(const pipeline_vertex& a, const pipeline_vertex& b) {
  const auto key = [](const pipeline_vertex& v) { return std::tuple(v.clip.x, v.clip.y, v.clip.z, v.clip.w); };
  return key(a) < key(b) ? lerp_vertex(a, b, 0.5) : lerp_vertex(b, a, 0.5);
}

template <class Emit>
void subdivide(const pipeline_vertex& a, const pipeline_vertex& b, const pipeline_vertex& d, int depth, Emit&& emit) {
  const bool sab = depth < max_subdivision && split_edge(a, b);
  const bool sbd = depth < max_subdivision && split_edge(b, d);
  const bool sda = depth < max_subdivision && split_edge(d, a);
  const int splits = sab + sbd + sda;
  if (splits == 0) return emit(a, b, d);
  ++depth;
  if (splits == 3) {
    const auto ab = midpoint(a, b), bd = midpoint(b, d), da = midpoint(d, a);
    subdivide(a, ab, da, depth, emit);
    subdivide(ab, b, bd, depth, emit);
    subdivide(da, bd, d, depth, emit);
    subdivide(ab, bd, da, depth, emit);
    return;
  }
  // Rotate so that the first split edge is (p, q): edges p-q, q-r, r-p.
  const pipeline_vertex *p = &a, *q = &b, *r = &d;
  bool s0 = sab, s1 = sbd, s2 = sda;
  while (!s0 || (splits == 2 && !s1)) {
    std::tie(p, q, r) = std::tuple(q, r, p);
    std::tie(s0, s1, s2) = std::tuple(s1, s2, s0);
  }
  const auto pq = midpoint(*p, *q);
  if (splits == 1) {
    subdivide(*p, pq, *r, depth, emit);
    subdivide(pq, *q, *r, depth, emit);
    return;
  }
  const auto qr = midpoint(*q, *r);  // two splits: p-q and q-r
  subdivide(*p, pq, qr, depth, emit);
  subdivide(pq, *q, qr, depth, emit);
  subdivide(*p, qr, *r, depth, emit);
}

struct polygon_setup {
  const texture_object* texture = nullptr;
  GLuint texture_name = 0;
  bool texel_colour = false, back_colour = false, affine = false;
  double colour_scale = 1;  // the link's (link_configuration::colour_scale)
  depth_state depth;
  double near = 1;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // the window or the scissor box, frame rows (y down)
};

// One triangle in clip space (w > 0) to the driver: the divide, the viewport, q, the colour
// and texel coordinates, the cut to the window, and the fan.
void send_triangle(context& c, const polygon_setup& p, const std::array<const pipeline_vertex*, 3>& tri) {
  const auto& s = c.s;
  auto& out = c.scratch.triangle;
  out.clear();
  for (const pipeline_vertex* v : tri) {
    const auto w = to_window(s, v->clip);
    host::window_vertex o;
    o.x = w.x;
    o.y = c.height - w.y;
    // q: near / w with the depth test in perspective (the hardware's depth is 1 - q, in the
    // same order as GL's window z); with an affine projection, 1 - z, GL's depth itself.
    if (p.depth.func != raster::depth_func::always && p.affine) {
      o.q = std::clamp(1 - w.z, p.texture != nullptr ? 1.0 / 256 : 0.0, 1.0);
    } else {
      o.q = p.affine ? 1.0 : std::min(1.0, p.near / w.w);
    }
    const glm::dvec4 colour = p.back_colour ? v->back : v->front;
    o.colour = (p.texel_colour ? glm::dvec3(1) : glm::clamp(glm::dvec3(colour), glm::dvec3(0), glm::dvec3(1))) * p.colour_scale;
    if (p.texture != nullptr) {
      const double tq = v->tex.w != 0 ? v->tex.w : 1;
      const double t = p.texture->target == GL_TEXTURE_1D ? 0.5 : v->tex.y / tq * p.texture->height;
      o.uv_q = glm::dvec2(v->tex.x / tq * p.texture->width, t) * o.q;
    }
    out.push_back(o);
  }
  const bool inside = std::all_of(out.begin(), out.end(), [&](const host::window_vertex& v) {
    return v.x >= p.x0 && v.x <= p.x1 && v.y >= p.y0 && v.y <= p.y1;
  });
  if (!inside) {
    out = host::clip_polygon(out, [&](const host::window_vertex& v) { return v.x - p.x0; });
    out = host::clip_polygon(out, [&](const host::window_vertex& v) { return p.x1 - v.x; });
    out = host::clip_polygon(out, [&](const host::window_vertex& v) { return v.y - p.y0; });
    out = host::clip_polygon(out, [&](const host::window_vertex& v) { return p.y1 - v.y; });
    if (out.size() < 3) return;
  }

  host::window_triangle t;
  if (p.texture != nullptr) {
    t.texture = 0;
    t.wrap = wrap_of(p.texture->wrap_s);
    t.wrap_v = p.texture->target == GL_TEXTURE_1D ? host::texture_wrap::clamp : wrap_of(p.texture->wrap_t);
    // Magnified or minified: texels a pixel over the triangle (without mipmaps, one level).
    double texels = 0, pixels = 0;
    for (std::size_t i = 1; i + 1 < out.size(); ++i) {
      const auto uv = [&](std::size_t j) { return out[j].uv_q / out[j].q; };
      const glm::dvec2 a = uv(i) - uv(0), b = uv(i + 1) - uv(0);
      texels += std::abs(a.x * b.y - a.y * b.x);
      pixels += std::abs((out[i].x - out[0].x) * (out[i + 1].y - out[0].y) - (out[i + 1].x - out[0].x) * (out[i].y - out[0].y));
    }
    t.filter = filter_of(texels > pixels ? p.texture->min_filter : p.texture->mag_filter);
  }
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    t.v[0] = out[0];
    t.v[1] = out[i];
    t.v[2] = out[i + 1];
    // The pipeline takes counter-clockwise triangles (positive area with y down).
    const double a = -((t.v[1].x - t.v[0].x) * (t.v[2].y - t.v[0].y) - (t.v[2].x - t.v[0].x) * (t.v[1].y - t.v[0].y));
    if (a == 0) continue;
    if (a < 0) std::swap(t.v[1], t.v[2]);
    c.board->draw(t, p.texture, p.texture_name, p.depth);
  }
}

// The polygon in c.scratch.polygon (clip space) to the driver's window triangles: flat colour,
// clipping, facing and culling, selection, then each triangle of its fan subdivided where
// colour needs it.
void rasterise_polygon(context& c, const pipeline_vertex* flat) {
  auto& s = c.s;
  auto& poly = c.scratch.polygon;
  if (flat != nullptr) {
    const auto front = flat->front, back = flat->back;
    for (auto& v : poly) v.front = front, v.back = back;
  }
  // Most polygons lie inside every plane: the clipper (and its copies) only for the others.
  for_each_plane(s, [&](auto&& plane) {
    if (poly.size() < 3) return;
    if (std::all_of(poly.begin(), poly.end(), [&](const pipeline_vertex& v) { return plane(v) >= 0; })) return;
    poly = host::clip_polygon(poly, plane);
  });
  if (poly.size() < 3) return;
  auto& win = c.scratch.window;
  win.clear();
  for (const auto& v : poly) win.push_back(to_window(s, v.clip));
  double area = 0;  // twice the area, y up: positive counter-clockwise
  for (std::size_t k = 1; k + 1 < win.size(); ++k) {
    area += (win[k].x - win[0].x) * (win[k + 1].y - win[0].y) - (win[k + 1].x - win[0].x) * (win[k].y - win[0].y);
  }
  if (!(area != 0)) return;
  const bool front = (area > 0) == (s.front_face == GL_CCW);
  if (s.enabled.cull_face && (s.cull_face == GL_FRONT_AND_BACK || (front ? s.cull_face == GL_FRONT : s.cull_face == GL_BACK))) return;

  if (s.render_mode == GL_SELECT) {
    c.select_hit = true;
    for (const auto& w : win) c.select_min_z = std::min(c.select_min_z, w.z), c.select_max_z = std::max(c.select_max_z, w.z);
    return;
  }
  if (s.render_mode != GL_RENDER) return;
  warn_unsupported_fragment_state(c);

  polygon_setup p;
  p.texture = active_texture(c);
  p.colour_scale = c.board->configuration().colour_scale;
  const GLenum env = s.tex_env_mode;
  if (p.texture != nullptr) {
    if (env == GL_BLEND) c.warn_once("GL_TEXTURE_ENV_MODE GL_BLEND: drawn as GL_MODULATE");
    p.texture_name = p.texture->target == GL_TEXTURE_1D ? s.bound_1d : s.bound_2d;
  }
  p.texel_colour = p.texture != nullptr && (env == GL_REPLACE || env == GL_DECAL);
  p.back_colour = s.enabled.lighting && s.two_sided && !front;
  p.depth = depth_of(s);
  p.affine = std::all_of(win.begin(), win.end(), [&](const window_point& w) { return w.w == win[0].w; });
  p.near = near_w(s);
  // The window with a margin (the cut falls where no pixel is read back), or the scissor box.
  const auto& k = c.board->configuration();
  p.x0 = -16, p.x1 = std::min(c.width, k.width) + 16.0, p.y0 = -16, p.y1 = std::min(c.height, k.height) + 16.0;
  if (s.enabled.scissor_test) {
    p.x0 = std::max(p.x0, double(s.scissor[0]));
    p.x1 = std::min(p.x1, double(s.scissor[0] + s.scissor[2]));
    p.y0 = std::max(p.y0, double(c.height - (s.scissor[1] + s.scissor[3])));
    p.y1 = std::min(p.y1, double(c.height - s.scissor[1]));
  }
  // Colour that does not reach the frame (REPLACE, DECAL) needs no subdivision.
  const bool colour_matters = !p.texel_colour && !p.affine;
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    if (!colour_matters) {
      send_triangle(c, p, {&poly[0], &poly[i], &poly[i + 1]});
      continue;
    }
    subdivide(poly[0], poly[i], poly[i + 1], 0, [&](const pipeline_vertex& a, const pipeline_vertex& b, const pipeline_vertex& d) {
      send_triangle(c, p, {&a, &b, &d});
    });
  }
}

}  // namespace

void begin_primitive(context& c) {
  if (!c.s.enabled.lighting) return;
  c.primitive_lights = enabled_lights(c.s);
  c.primitive_normal_matrix = glm::inverseTranspose(glm::dmat3(c.s.modelview.top()));
}

pipeline_vertex process_vertex(context& c, const glm::dvec4& object) {
  const auto& s = c.s;
  pipeline_vertex v;
  v.eye = s.modelview.top() * object;
  v.clip = s.projection.top() * v.eye;
  v.tex = s.texture.top() * s.texcoord;
  if (!s.enabled.lighting) {
    v.front = v.back = s.colour;
    return v;
  }
  const glm::dvec3 normal = c.primitive_normal_matrix * s.normal;
  const glm::dvec3 eye = v.eye.w != 0 ? glm::dvec3(v.eye) / v.eye.w : glm::dvec3(v.eye);
  const auto& lights = c.primitive_lights;
  const host::light_model model{glm::dvec3(s.light_model_ambient), s.local_viewer};
  const bool normalise = s.enabled.normalize || s.enabled.rescale_normal;
  const auto lit = [&](int face, const glm::dvec3& n) {
    const auto& m = s.material[static_cast<std::size_t>(face)];
    return glm::dvec4(host::light_vertex_at(material_of(m), model, lights, n, eye, normalise), std::clamp(m.diffuse.a, 0.0, 1.0));
  };
  v.front = lit(0, normal);
  v.back = s.two_sided ? lit(1, -normal) : v.front;
  return v;
}

void draw_triangle(context& c, const pipeline_vertex& a, const pipeline_vertex& b, const pipeline_vertex& d,
                   const pipeline_vertex& provoking) {
  c.scratch.polygon.assign({a, b, d});
  rasterise_polygon(c, c.s.shade_model == GL_FLAT ? &provoking : nullptr);
}

namespace {

// A primitive drawn in the window as a quadrilateral of window points (y up), made of two of
// the rasteriser's triangles: wide points and lines (docs/gl.md).
void draw_window_quad(context& c, const pipeline_vertex& from, const pipeline_vertex& to, const std::array<glm::dvec2, 4>& corners,
                      const std::array<int, 4>& end) {
  // Each corner is an end vertex moved in the window: its clip position rebuilt from the
  // moved window x and y at the end's w and depth, so that the rest of the pipeline (the
  // divide, q, depth, clipping to the window) treats it as any vertex.
  const auto& s = c.s;
  auto& quad = c.scratch.polygon;
  quad.clear();
  for (int k = 0; k < 4; ++k) {
    pipeline_vertex v = end[static_cast<std::size_t>(k)] == 0 ? from : to;
    const double w = v.clip.w;
    const auto& vp = s.viewport;
    v.clip.x = ((corners[static_cast<std::size_t>(k)].x - vp[0]) / (0.5 * vp[2]) - 1) * w;
    v.clip.y = ((corners[static_cast<std::size_t>(k)].y - vp[1]) / (0.5 * vp[3]) - 1) * w;
    quad.push_back(v);
  }
  rasterise_polygon(c, c.s.shade_model == GL_FLAT ? &to : nullptr);
}

template <class V>
bool inside_all_planes(const gl_state& s, const V& v) {
  bool in = true;
  for_each_plane(s, [&](auto&& plane) { in = in && plane(v) >= 0; });
  return in;
}

}  // namespace

void draw_point(context& c, const pipeline_vertex& a) {
  if (!inside_all_planes(c.s, a)) return;
  const auto w = to_window(c.s, a.clip);
  const double size = std::max(1.0, std::round(c.s.point_size));
  // GL's aliased point: a square of side `size`, centred on the pixel centre nearest the point
  // (odd sizes) or the pixel corner nearest it (even sizes).
  const bool odd = static_cast<long long>(size) % 2 == 1;
  const double cx = odd ? std::floor(w.x) + 0.5 : std::floor(w.x + 0.5), cy = odd ? std::floor(w.y) + 0.5 : std::floor(w.y + 0.5);
  const double h = size / 2;
  draw_window_quad(c, a, a, {glm::dvec2{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}}, {0, 0, 0, 0});
}

void draw_line(context& c, const pipeline_vertex& a0, const pipeline_vertex& b0) {
  // Clip the segment against every plane.
  pipeline_vertex a = a0, b = b0;
  bool visible = true;
  for_each_plane(c.s, [&](auto&& plane) {
    if (!visible) return;
    const double fa = plane(a), fb = plane(b);
    if (fa < 0 && fb < 0) visible = false;
    else if (fa < 0) a = lerp_vertex(a, b, fa / (fa - fb));
    else if (fb < 0) b = lerp_vertex(a, b, fa / (fa - fb));
  });
  if (!visible) return;
  const auto wa = to_window(c.s, a.clip), wb = to_window(c.s, b.clip);
  const double width = std::max(1.0, std::round(c.s.line_width));
  // GL's aliased wide line: the segment swept along the minor axis by the width.
  const bool x_major = std::abs(wb.x - wa.x) >= std::abs(wb.y - wa.y);
  const glm::dvec2 off = x_major ? glm::dvec2(0, width / 2) : glm::dvec2(width / 2, 0);
  const glm::dvec2 pa(wa.x, wa.y), pb(wb.x, wb.y);
  draw_window_quad(c, a, b, {pa - off, pb - off, pb + off, pa + off}, {0, 1, 1, 0});
}

void end_primitive(context& c) {
  const auto& v = c.vertices;
  const std::size_t n = v.size();
  switch (c.primitive) {
    case GL_POINTS:
      for (const auto& p : v) draw_point(c, p);
      break;
    case GL_LINES:
      for (std::size_t i = 0; i + 1 < n; i += 2) draw_line(c, v[i], v[i + 1]);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (std::size_t i = 0; i + 1 < n; ++i) draw_line(c, v[i], v[i + 1]);
      if (c.primitive == GL_LINE_LOOP && n > 2) draw_line(c, v[n - 1], v[0]);
      break;
    case GL_TRIANGLES:
      for (std::size_t i = 0; i + 2 < n; i += 3) draw_triangle(c, v[i], v[i + 1], v[i + 2], v[i + 2]);
      break;
    case GL_TRIANGLE_STRIP:
      for (std::size_t i = 2; i < n; ++i) {
        if (i % 2 == 0) draw_triangle(c, v[i - 2], v[i - 1], v[i], v[i]);
        else draw_triangle(c, v[i - 1], v[i - 2], v[i], v[i]);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (std::size_t i = 2; i < n; ++i) draw_triangle(c, v[0], v[i - 1], v[i], v[i]);
      break;
    case GL_QUADS:
      // Two triangles a quad, split as llvmpipe splits it (docs/gl-rules.md): along the
      // diagonal from its first vertex to its third when the quad lies in the view volume, and
      // from its second to its fourth when it must be clipped. A flat quad takes its last
      // vertex's colour.
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        const bool inside = std::all_of(&v[i], &v[i] + 4, [](const pipeline_vertex& p) {
          return std::abs(p.clip.x) <= p.clip.w && std::abs(p.clip.y) <= p.clip.w && std::abs(p.clip.z) <= p.clip.w;
        });
        if (inside) {
          draw_triangle(c, v[i], v[i + 1], v[i + 2], v[i + 3]);
          draw_triangle(c, v[i], v[i + 2], v[i + 3], v[i + 3]);
        } else {
          draw_triangle(c, v[i], v[i + 1], v[i + 3], v[i + 3]);
          draw_triangle(c, v[i + 1], v[i + 2], v[i + 3], v[i + 3]);
        }
      }
      break;
    case GL_QUAD_STRIP:
      // Quad k is vertices 2k, 2k+1, 2k+3, 2k+2 in turn; its flat colour is vertex 2k+3's.
      for (std::size_t i = 0; i + 3 < n; i += 2) {
        draw_triangle(c, v[i], v[i + 1], v[i + 3], v[i + 3]);
        draw_triangle(c, v[i], v[i + 3], v[i + 2], v[i + 3]);
      }
      break;
    case GL_POLYGON:
      // A fan from the first vertex, whose colour a flat polygon takes.
      for (std::size_t i = 2; i < n; ++i) draw_triangle(c, v[0], v[i - 1], v[i], v[0]);
      break;
    default:
      break;
  }
}

}  // namespace tailor::gl
