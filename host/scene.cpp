// The scene text format: a line-oriented parser with errors that name the file and line.
#include "host/scene.hpp"

#include <fmt/format.h>

#include <OpenImageIO/imageio.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "host/primitives.hpp"

namespace tailor::host {

namespace {

bool is_power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

constexpr double coordinate_limit = 1e6;

class line_parser {
 public:
  line_parser(std::vector<std::string> tokens, std::string where) : t_(std::move(tokens)), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& message) const { throw scene_error(where_ + ": " + message); }
  const std::string& where() const { return where_; }
  bool done() const { return i_ >= t_.size(); }
  const std::string& keyword() const { return t_[0]; }

  std::string word(const char* what) {
    if (done()) fail(fmt::format("'{}' needs {}", t_[0], what));
    return t_[i_++];
  }
  double number(const char* what) {
    const std::string s = word(what);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v)) {
      fail(fmt::format("'{}' expects a number for {}, got '{}'", t_[0], what, s));
    }
    return v;
  }
  double number_in(const char* what, double lo, double hi) {
    const double v = number(what);
    if (v < lo || v > hi) fail(fmt::format("{} must be in {}..{}, got {}", what, lo, hi, v));
    return v;
  }
  int integer_in(const char* what, int lo, int hi) {
    const double v = number(what);
    if (v != std::floor(v) || v < lo || v > hi) fail(fmt::format("{} must be an integer in {}..{}, got {}", what, lo, hi, v));
    return static_cast<int>(v);
  }
  // Positions, sizes and directions: within a million metres, so that the host's double
  // arithmetic (squared distances, products with scale) stays finite.
  glm::dvec3 vec3(const char* what) {
    glm::dvec3 v;
    v.x = number_in(what, -coordinate_limit, coordinate_limit);
    v.y = number_in(what, -coordinate_limit, coordinate_limit);
    v.z = number_in(what, -coordinate_limit, coordinate_limit);
    return v;
  }
  // A colour of a gv material, light or background: three numbers in 0..1 (GL's floats).
  glm::dvec3 rgb(const char* what) {
    glm::dvec3 v;
    v.r = number_in(what, 0, 1);
    v.g = number_in(what, 0, 1);
    v.b = number_in(what, 0, 1);
    return v;
  }
  // name value pairs after the fixed arguments: calls f(name) for each name.
  template <class F>
  void options(F&& f) {
    while (!done()) f(word("an option"));
  }

 private:
  std::vector<std::string> t_;
  std::string where_;
  std::size_t i_ = 1;
};

std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> t;
  std::istringstream in(line.substr(0, line.find('#')));
  for (std::string s; in >> s;) t.push_back(s);
  return t;
}

// Largest texture side of each pipeline.
int max_texture_side(pipeline_kind k) { return k == pipeline_kind::gv ? 1024 : 256; }

// ir: one 8-bit channel (the average of the colour channels); gv: 8-bit RGBA (grey images
// give R = G = B, images without alpha A = 255).
texture load_texture_file(const std::string& name, const std::string& path, const std::string& where, pipeline_kind kind) {
  // OpenImageIO premultiplies a PNG's colour by its alpha unless told not to; GL takes the
  // file's values as they are. (The ir load keeps its behaviour.)
  OIIO::ImageSpec config;
  if (kind == pipeline_kind::gv) config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, kind == pipeline_kind::gv ? &config : nullptr);
  if (!in) throw scene_error(fmt::format("{}: cannot read texture image {}: {}", where, path, OIIO::geterror()));
  const auto& spec = in->spec();
  const int side = max_texture_side(kind);
  if (!is_power_of_two(spec.width) || !is_power_of_two(spec.height) || spec.width > side || spec.height > side) {
    throw scene_error(fmt::format("{}: texture {} is {}x{}; sides must be powers of two up to {}", where, path,
                                  spec.width, spec.height, side));
  }
  if (kind == pipeline_kind::gv && (spec.nchannels < 1 || spec.nchannels > 4)) {
    throw scene_error(fmt::format("{}: texture {} has {} channels; it needs 1 to 4 (grey, grey and alpha, RGB, RGBA)", where,
                                  path, spec.nchannels));
  }
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) {
    throw scene_error(fmt::format("{}: cannot decode texture image {}: {}", where, path, in->geterror()));
  }
  texture t{name, spec.width, spec.height, {}, {}};
  if (kind == pipeline_kind::gv) {
    const auto n = static_cast<std::size_t>(spec.nchannels);
    for (std::size_t i = 0; i < pixels.size(); i += n) {
      const bool grey = n < 3;
      const std::uint8_t r = pixels[i], g = grey ? r : pixels[i + 1], b = grey ? r : pixels[i + 2];
      const std::uint8_t a = n == 2 ? pixels[i + 1] : n == 4 ? pixels[i + 3] : 255;
      for (const std::uint8_t c : {r, g, b, a}) t.rgba.push_back(c);
    }
    return t;
  }
  for (std::size_t i = 0; i < pixels.size(); i += static_cast<std::size_t>(spec.nchannels)) {
    int sum = 0;
    const int channels = std::min(spec.nchannels, 3);
    for (int c = 0; c < channels; ++c) sum += pixels[i + static_cast<std::size_t>(c)];
    t.texels.push_back(static_cast<std::uint8_t>(sum / channels));
  }
  return t;
}

}  // namespace

std::size_t scene::triangles() const {
  std::size_t n = 0;
  for (const auto& m : meshes) n += m.triangles();
  return n;
}

long long scene::degenerate_faces() const {
  long long n = 0;
  for (const auto& m : meshes) n += m.degenerate_faces;
  return n;
}

camera_key scene::camera_at(double frame) const {
  if (path.empty()) return {};
  if (path.size() == 1 || frame <= path.front().time) return path.front();
  if (frame >= path.back().time) return path.back();
  std::size_t k = 0;
  while (k + 2 < path.size() && frame > path[k + 1].time) ++k;
  const auto& p1 = path[k];
  const auto& p2 = path[k + 1];
  const auto& p0 = k > 0 ? path[k - 1] : p1;
  const auto& p3 = k + 2 < path.size() ? path[k + 2] : p2;
  const double t = (frame - p1.time) / (p2.time - p1.time);
  auto spline = [t](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    return 0.5 * ((2.0 * b) + (-a + c) * t + (2.0 * a - 5.0 * b + 4.0 * c - d) * t * t + (-a + 3.0 * b - 3.0 * c + d) * t * t * t);
  };
  return {frame, spline(p0.position, p1.position, p2.position, p3.position),
          spline(p0.target, p1.target, p2.target, p3.target)};
}

scene parse_scene(const std::string& text, const std::string& file_name, const std::string& base_dir) {
  scene s;
  s.file = file_name;
  std::map<std::string, int> texture_index, material_index;
  struct terrain_params {
    double size, height;
    int cells;
    std::uint32_t seed;
    placement place;
  };
  std::map<std::string, terrain_params> terrains;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool has_frames = false, past_pipeline = false;
  while (std::getline(in, line)) {
    ++number;
    auto tokens = tokens_of(line);
    if (tokens.empty()) continue;
    line_parser p(std::move(tokens), fmt::format("{}:{}", file_name, number));
    const std::string& k = p.keyword();
    auto resolve = [&](const std::string& f) { return std::filesystem::path(f).is_absolute() ? f : (std::filesystem::path(base_dir) / f).string(); };
    const bool gv = s.pipeline == pipeline_kind::gv;
    // Statements and options of one pipeline only: the other's would be silently meaningless.
    auto only = [&](pipeline_kind kind, const std::string& what) {
      if (s.pipeline == kind) return;
      if (kind == pipeline_kind::gv) p.fail(what + " is for the gv pipeline: the scene needs 'pipeline gv' before it");
      p.fail(what + " is for the ir pipeline, and this scene is gv");
    };
    if (k == "pipeline") {
      if (past_pipeline) p.fail("'pipeline' must come before every statement but 'scene', once");
      const std::string kind = p.word("ir or gv");
      if (kind == "ir") s.pipeline = pipeline_kind::ir;
      else if (kind == "gv") s.pipeline = pipeline_kind::gv;
      else p.fail("unknown pipeline '" + kind + "' (ir, gv)");
      if (!p.done()) p.fail("unexpected '" + p.word("") + "' after the pipeline");
      past_pipeline = true;
      continue;
    }
    if (k != "scene") past_pipeline = true;
    if (k == "scene") {
      s.name = p.word("a name");
    } else if (k == "frames") {
      s.frames = p.integer_in("frames", 1, 100000);
      has_frames = true;
    } else if (k == "camera") {
      p.options([&](const std::string& o) {
        if (o == "fov") s.fov_degrees = p.number_in("fov", 5, 170);
        else if (o == "near") s.near_plane = p.number_in("near", 1e-3, 1e6);
        else if (o == "far") s.far_plane = p.number_in("far", 1e-3, 1e9);
        else p.fail("unknown camera option '" + o + "' (fov, near, far)");
      });
      if (s.far_plane <= s.near_plane) p.fail("camera far must be beyond near");
    } else if (k == "key") {
      camera_key key;
      key.time = p.number_in("the key's frame", 0, 1e6);
      bool pos = false, target = false;
      p.options([&](const std::string& o) {
        if (o == "pos") key.position = p.vec3("a position"), pos = true;
        else if (o == "target") key.target = p.vec3("a target"), target = true;
        else p.fail("unknown key option '" + o + "' (pos, target)");
      });
      if (!pos || !target) p.fail("a key needs pos and target");
      if (!s.path.empty() && key.time <= s.path.back().time) p.fail("keys must be in increasing frame order");
      if (glm::length(key.target - key.position) < 1e-9) p.fail("a key's target must differ from its position");
      s.path.push_back(key);
    } else if (k == "radiance") {
      only(pipeline_kind::ir, "'radiance'");
      auto& r = s.radiance;
      p.options([&](const std::string& o) {
        if (o == "ambient") r.ambient_temperature = p.number_in("ambient", 1, 2000);
        else if (o == "zero") r.zero_counts = p.number_in("zero", 0, 16383);
        else if (o == "gain") r.counts_per_kelvin = p.number_in("gain", 0, 16383);
        else if (o == "sun") r.sun_direction = p.vec3("a sun direction");
        else if (o == "sun_counts") r.sun_counts = p.number_in("sun_counts", 0, 16383);
        else if (o == "sky") r.sky_counts = p.number_in("sky", 0, 16383);
        else if (o == "atmosphere") r.atmosphere_counts = p.number_in("atmosphere", 0, 16383);
        else if (o == "cue_distance") r.cue_distance = p.number_in("cue_distance", 1e-3, 1e9);
        else if (o == "cue_far") r.cue_far_transmittance = p.number_in("cue_far", 0, 1);
        else p.fail("unknown radiance option '" + o + "'");
      });
      if (glm::length(r.sun_direction) == 0) p.fail("the sun direction must not be zero");
      r.sun_direction = glm::normalize(r.sun_direction);
    } else if (k == "sensor") {
      only(pipeline_kind::ir, "'sensor'");
      p.options([&](const std::string& o) {
        if (o == "seed") s.sensor_seed = static_cast<std::uint32_t>(p.integer_in("seed", 0, 2147483647));
        else p.fail("unknown sensor option '" + o + "' (seed)");
      });
    } else if (k == "texture") {
      const std::string name = p.word("a name");
      if (texture_index.count(name)) p.fail("texture '" + name + "' is defined twice");
      const std::string kind = p.word("'file', 'checker' or 'grid'");
      texture t;
      if (kind == "file") {
        t = load_texture_file(name, resolve(p.word("a file name")), p.where(), s.pipeline);
      } else if (kind == "checker" || kind == "grid") {
        t.name = name;
        const int side = max_texture_side(s.pipeline);
        t.width = p.integer_in("width", 1, side);
        t.height = p.integer_in("height", 1, side);
        if (!is_power_of_two(t.width) || !is_power_of_two(t.height)) p.fail("texture sides must be powers of two");
        const int cell = p.integer_in("cell size", 1, side);
        const int line_width = kind == "grid" ? p.integer_in("line width", 1, cell) : 0;
        // A texel value: one number in an ir scene, R G B in a gv scene.
        auto texel = [&](const char* what) {
          std::array<std::uint8_t, 4> v{0, 0, 0, 255};
          for (int c = 0; c < (gv ? 3 : 1); ++c) v[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(p.integer_in(what, 0, 255));
          return v;
        };
        const auto lo = texel(kind == "grid" ? "background texel" : "low texel");
        const auto hi = texel(kind == "grid" ? "line texel" : "high texel");
        // Grid lines are centred on the cells' boundaries, so that a repeated grid is symmetric.
        auto on_line = [&](int x) { return (x + line_width / 2) % cell < line_width; };
        for (int y = 0; y < t.height; ++y) {
          for (int x = 0; x < t.width; ++x) {
            const bool high = kind == "grid" ? on_line(x) || on_line(y) : ((x / cell + y / cell) % 2) != 0;
            const auto& v = high ? hi : lo;
            if (gv) t.rgba.insert(t.rgba.end(), v.begin(), v.end());
            else t.texels.push_back(v[0]);
          }
        }
      } else {
        p.fail("unknown texture kind '" + kind + "' (file, checker, grid)");
      }
      if (!p.done()) p.fail("unexpected '" + p.word("") + "' after the texture");
      texture_index[name] = static_cast<int>(s.textures.size());
      s.textures.push_back(std::move(t));
    } else if (k == "material") {
      material m;
      m.name = p.word("a name");
      if (material_index.count(m.name)) p.fail("material '" + m.name + "' is defined twice");
      p.options([&](const std::string& o) {
        if (o == "texture") {
          const std::string t = p.word("a texture name");
          if (!texture_index.count(t)) p.fail("unknown texture '" + t + "'");
          m.texture = texture_index[t];
        } else if (o == "emissivity" || o == "temperature") {
          only(pipeline_kind::ir, "material option '" + o + "'");
          if (o == "emissivity") m.emissivity = p.number_in("emissivity", 0, 1);
          else m.temperature = p.number_in("temperature", 1, 5000);
        } else if (o == "ambient" || o == "diffuse" || o == "specular" || o == "emission" || o == "shininess" ||
                   o == "wrap" || o == "filter") {
          only(pipeline_kind::gv, "material option '" + o + "'");
          if (o == "ambient") m.colour.ambient = p.rgb("an ambient colour");
          else if (o == "diffuse") m.colour.diffuse = p.rgb("a diffuse colour");
          else if (o == "specular") m.colour.specular = p.rgb("a specular colour");
          else if (o == "emission") m.colour.emission = p.rgb("an emission colour");
          else if (o == "shininess") m.colour.shininess = p.number_in("shininess", 0, 128);
          else if (o == "wrap") {
            const std::string w = p.word("repeat or clamp");
            if (w == "repeat") m.wrap = texture_wrap::repeat;
            else if (w == "clamp") m.wrap = texture_wrap::clamp;
            else p.fail("unknown wrap '" + w + "' (repeat, clamp)");
          } else {
            const std::string f = p.word("nearest or bilinear");
            if (f == "nearest") m.filter = texture_filter::nearest;
            else if (f == "bilinear") m.filter = texture_filter::bilinear;
            else p.fail("unknown filter '" + f + "' (nearest, bilinear)");
          }
        } else if (gv) {
          p.fail("unknown material option '" + o + "' (ambient, diffuse, specular, emission, shininess, texture, wrap, filter)");
        } else {
          p.fail("unknown material option '" + o + "' (emissivity, temperature, texture)");
        }
      });
      material_index[m.name] = static_cast<int>(s.materials.size());
      s.materials.push_back(m);
    } else if (k == "light") {
      only(pipeline_kind::gv, "'light'");
      scene_light l;
      l.name = p.word("a name");
      for (const auto& other : s.lights)
        if (other.name == l.name) p.fail("light '" + l.name + "' is defined twice");
      if (s.lights.size() >= static_cast<std::size_t>(max_lights)) p.fail(fmt::format("a scene has at most {} lights", max_lights));
      bool direction = false;
      p.options([&](const std::string& o) {
        if (o == "direction") l.light.direction = p.vec3("a direction"), direction = true;
        else if (o == "ambient") l.light.ambient = p.rgb("an ambient colour");
        else if (o == "diffuse") l.light.diffuse = p.rgb("a diffuse colour");
        else if (o == "specular") l.light.specular = p.rgb("a specular colour");
        else p.fail("unknown light option '" + o + "' (direction, ambient, diffuse, specular)");
      });
      if (!direction) p.fail("a light needs 'direction x y z'");
      if (glm::length(l.light.direction) == 0) p.fail("a light's direction must not be zero");
      l.light.direction = glm::normalize(l.light.direction);
      s.lights.push_back(l);
    } else if (k == "light_model") {
      only(pipeline_kind::gv, "'light_model'");
      p.options([&](const std::string& o) {
        if (o == "ambient") s.lighting.ambient = p.rgb("an ambient colour");
        else p.fail("unknown light_model option '" + o + "' (ambient)");
      });
    } else if (k == "background") {
      only(pipeline_kind::gv, "'background'");
      s.background = p.rgb("a background colour");
      if (!p.done()) p.fail("unexpected '" + p.word("") + "' after the background colour");
    } else if (k == "heat") {
      only(pipeline_kind::ir, "'heat'");
      heat_source h;
      h.name = p.word("a name");
      bool at = false;
      p.options([&](const std::string& o) {
        if (o == "at") h.position = p.vec3("a position"), at = true;
        else if (o == "on") {
          const std::string g = p.word("a terrain object name");
          if (!terrains.count(g)) p.fail("'on " + g + "': no terrain object of that name before this line");
          const auto& t = terrains[g];
          h.position.y += terrain_height(t.size, t.cells, t.height, t.seed, t.place, h.position.x, h.position.z);
        }
        else if (o == "radius") h.radius = p.number_in("radius", 1e-3, 1e6);
        else if (o == "power") h.power = p.number_in("power", 0, 65535);
        else p.fail("unknown heat option '" + o + "' (at, radius, power)");
      });
      if (!at) p.fail("a heat source needs 'at x y z'");
      s.heat.push_back(h);
    } else if (k == "object") {
      const std::string name = p.word("a name");
      const std::string kind = p.word("a primitive");
      placement place;
      std::string material_name;
      glm::dvec3 size{1};
      const bool plot = kind == "heightfield" || kind == "torus";  // texture coordinates from 'repeat'
      double radius = 1, height = 1, terrain_size = kind == "heightfield" ? 10 : 100, tube = 0.25, tilt = 0;
      int segments = kind == "torus" ? 32 : 8, cells = kind == "heightfield" ? 32 : 8, sides = 16;
      glm::dvec2 repeat{1};
      plot_function function = plot_function::sinc;
      colour_map map = colour_map::none;
      std::uint32_t seed = 1;
      std::string file, ground;
      p.options([&](const std::string& o) {
        if (o == "texels_per_metre" && plot) p.fail("a " + kind + "'s texture coordinates come from 'repeat', not texels_per_metre");
        else if (o == "at") place.at = p.vec3("a position");
        else if (o == "rotate") place.rotate_degrees = p.number("an angle in degrees");
        else if (o == "scale") place.scale = p.number_in("scale", 1e-6, 1e6);
        else if (o == "texels_per_metre") place.texels_per_metre = p.number_in("texels_per_metre", 0, 1e6);
        else if (o == "material") material_name = p.word("a material name");
        else if (o == "size" && (kind == "terrain" || kind == "heightfield")) terrain_size = p.number_in("size", 1e-3, 1e6);
        else if (o == "size") size = p.vec3("a size"), size = glm::max(size, glm::dvec3(0));
        else if (o == "radius") radius = p.number_in("radius", 1e-6, 1e6);
        else if (o == "height") height = p.number_in("height", 0, 1e6);
        else if (o == "segments") segments = p.integer_in("segments", 3, 256);
        else if (o == "cells") cells = p.integer_in("cells", 1, kind == "heightfield" ? 256 : 64);
        else if (o == "tube") tube = p.number_in("tube", 1e-6, 1e6);
        else if (o == "sides") sides = p.integer_in("sides", 3, 256);
        else if (o == "tilt") tilt = p.number_in("tilt", -360, 360);
        else if (o == "repeat" && plot) {
          repeat.x = p.number_in("repeat", 0, 1e4);
          repeat.y = p.number_in("repeat", 0, 1e4);
        } else if (o == "function") {
          const std::string f = p.word("a function");
          if (f == "sinc") function = plot_function::sinc;
          else if (f == "peaks") function = plot_function::peaks;
          else p.fail("unknown function '" + f + "' (sinc, peaks)");
        } else if (o == "colormap") {
          const std::string c = p.word("a colour map");
          if (c == "none") map = colour_map::none;
          else if (c == "jet") map = colour_map::jet;
          else if (c == "viridis") map = colour_map::viridis;
          else p.fail("unknown colormap '" + c + "' (none, jet, viridis)");
        }
        else if (o == "seed") seed = static_cast<std::uint32_t>(p.integer_in("seed", 0, 2147483647));
        else if (o == "file") file = p.word("a file name");
        else if (o == "on") {
          ground = p.word("a terrain object name");
          if (!terrains.count(ground)) p.fail("'on " + ground + "': no terrain object of that name before this line");
        }
        else p.fail("unknown object option '" + o + "'");
      });
      if (material_name.empty()) p.fail("object '" + name + "' needs a material");
      if (!material_index.count(material_name)) p.fail("unknown material '" + material_name + "'");
      if (kind == "torus" && !(tube < radius)) p.fail(fmt::format("a torus's tube ({}) must be thinner than its radius ({})", tube, radius));
      // 'repeat' counts whole textures: the span in texels needs the material's texture size.
      const int tex = s.materials[static_cast<std::size_t>(material_index[material_name])].texture;
      const glm::dvec2 texture_size = tex >= 0 ? glm::dvec2(s.textures[static_cast<std::size_t>(tex)].width, s.textures[static_cast<std::size_t>(tex)].height) : glm::dvec2(1);
      if (!ground.empty()) {
        // `at x y z on T`: y is the height of the object's base above terrain T.
        const auto& t = terrains[ground];
        const double lift = kind == "box" || kind == "pyramid" ? size.y * place.scale / 2
                            : kind == "cylinder"                 ? height * place.scale / 2
                            : kind == "torus" ? (radius * std::fabs(std::sin(glm::radians(tilt))) + tube) * place.scale
                                                                 : 0;
        place.at.y += terrain_height(t.size, t.cells, t.height, t.seed, t.place, place.at.x, place.at.z) + lift;
      }
      mesh m;
      if (kind == "box") m = make_box(size, place);
      else if (kind == "cylinder") m = make_cylinder(radius, height, segments, place);
      else if (kind == "pyramid") m = make_pyramid(size, place);
      else if (kind == "terrain") {
        m = make_terrain(terrain_size, cells, height, seed, place);
        terrains[name] = {terrain_size, height, cells, seed, place};
      }
      else if (kind == "heightfield") m = make_heightfield(terrain_size, cells, height, function, map, repeat * texture_size, place);
      else if (kind == "torus") m = make_torus(radius, tube, segments, sides, tilt, repeat * texture_size, place);
      else if (kind == "obj") {
        if (file.empty()) p.fail("an obj object needs 'file <name>'");
        m = load_obj(resolve(file), place, p.where());
      } else p.fail("unknown primitive '" + kind + "' (box, cylinder, pyramid, terrain, heightfield, torus, obj)");
      m.name = name;
      m.material = material_index[material_name];
      s.meshes.push_back(std::move(m));
    } else {
      p.fail("unknown keyword '" + k + "'");
    }
  }
  const std::string where = file_name;
  if (s.path.empty()) throw scene_error(where + ": the scene has no camera key");
  if (s.meshes.empty()) throw scene_error(where + ": the scene has no object");
  if (!has_frames) s.frames = static_cast<int>(std::floor(s.path.back().time)) + 1;
  return s;
}

scene builtin_ir_flyby() { return parse_scene(builtin_ir_flyby_text(), "scenes/ir_flyby.scene (built in)", "."); }

scene builtin_gv_plot() { return parse_scene(builtin_gv_plot_text(), "scenes/gv_plot.scene (built in)", "."); }

scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw scene_error(path + ": cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace tailor::host
