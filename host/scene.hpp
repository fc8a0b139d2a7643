// A scene for the infrared (ir) or geometric-visualisation (gv) pipeline: camera path,
// lights or atmosphere, materials, textures, heat sources and objects, as read from the text
// format in docs/scene.md.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/lighting.hpp"

namespace tailor::host {

// Which pipeline a scene is for: it decides which statements and options it may use.
enum class pipeline_kind { ir, gv };

// A malformed scene: the message names the file and line.
struct scene_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct texture {
  std::string name;
  int width = 0, height = 0;    // powers of two, at most 256 (ir) or 1024 (gv)
  std::vector<std::uint8_t> texels;  // ir: row-major, 0..255 (scales the base radiance by (t+1)/256)
  std::vector<std::uint8_t> rgba;    // gv: row-major, R G B A per texel, 0..255; empty in an ir scene
};

// How texel coordinates outside the texture are brought into it (GL_REPEAT, GL_CLAMP_TO_EDGE).
// clamp: to the edge texel; border: GL 1.1's GL_CLAMP, a linear sample within half a texel
// of the edge blending the border colour, black (GL programs only: a scene's clamp is to the edge).
enum class texture_wrap { repeat, clamp, border };
enum class texture_filter { nearest, bilinear };

struct material {
  std::string name;
  double emissivity = 0.9;    // ir: 0..1
  double temperature = 290;   // ir: kelvin
  int texture = -1;           // index into scene::textures, -1 for none
  light_material colour;      // gv: GL's material (docs/gv-model.md)
  texture_wrap wrap = texture_wrap::repeat;            // gv
  texture_filter filter = texture_filter::bilinear;    // gv
};

// A gv scene's directional light: light.direction is in world space, towards the light.
struct scene_light {
  std::string name;
  light_source light;
};

struct heat_source {
  std::string name;
  glm::dvec3 position{0};
  double radius = 1;    // metres: no heat beyond it
  double power = 4000;  // radiance counts added at the source, before emissivity
};

struct vertex {
  glm::dvec3 position{0};
  glm::dvec3 normal{0, 1, 0};
  glm::dvec2 uv{0};  // texel coordinates
  glm::dvec3 colour{1};  // gv, when the mesh has vertex_colours: replaces the material's ambient and diffuse
};

// A mesh in world space with one material.
struct mesh {
  std::string name;
  int material = 0;
  std::vector<vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  long long degenerate_faces = 0;      // faces of its OBJ file with no area: skipped at load
  bool vertex_colours = false;         // GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE (a colormap)
  std::size_t triangles() const { return indices.size() / 3; }
};

struct camera_key {
  double time = 0;  // frames
  glm::dvec3 position{0};
  glm::dvec3 target{0, 0, 1};
};

// Infrared radiance model (docs/ir-model.md): counts of the 14-bit sensor.
struct radiometry {
  double ambient_temperature = 280;  // K at which a black body reads `zero_counts`
  double zero_counts = 2000;
  double counts_per_kelvin = 120;
  glm::dvec3 sun_direction{0.3, 0.8, 0.5};  // towards the sun
  double sun_counts = 1500;                 // radiance added by full sun on a surface facing it
  double sky_counts = 1200;                 // the sky background
  double atmosphere_counts = 3000;          // path radiance that depth cueing blends towards
  double cue_distance = 40;                 // metres within which there is no attenuation
  double cue_far_transmittance = 0.35;      // transmittance at infinite distance
};

struct scene {
  std::string name = "scene";
  std::string file;  // where it was read from
  pipeline_kind pipeline = pipeline_kind::ir;
  int frames = 1;
  double fov_degrees = 50;
  double near_plane = 0.5, far_plane = 4000;
  std::vector<camera_key> path;
  radiometry radiance;
  std::vector<texture> textures;
  std::vector<material> materials;
  std::vector<heat_source> heat;
  std::vector<mesh> meshes;
  std::uint32_t sensor_seed = 1;
  // gv: up to max_lights directional lights, the global ambient, the colour of the clear.
  std::vector<scene_light> lights;
  light_model lighting;
  glm::dvec3 background{0};

  std::size_t triangles() const;
  long long degenerate_faces() const;  // over its meshes: skipped at load, counted in the report
  // Camera at a frame, interpolated along the path (Catmull-Rom through the keys).
  camera_key camera_at(double frame) const;
};

// Reads a scene file; relative paths (OBJ meshes, texture images) are relative to it.
scene load_scene(const std::string& path);
scene parse_scene(const std::string& text, const std::string& file_name, const std::string& base_dir);

// The built-in infrared benchmark: terrain, vehicles with hot engines, buildings, a 60-frame
// fly-by; its text is in scenes/ir_flyby.scene (so it also documents the format).
scene builtin_ir_flyby();
std::string builtin_ir_flyby_text();

// The built-in geometric-visualisation benchmark: a textured, colour-mapped height field of
// 16,200 triangles and a textured torus under one directional light; 60 frames in which the
// camera comes close (fill-limited frames) and goes away (setup-limited frames). Its text is
// in scenes/gv_plot.scene.
scene builtin_gv_plot();
std::string builtin_gv_plot_text();

}  // namespace tailor::host
