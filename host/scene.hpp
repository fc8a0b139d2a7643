// A scene for the infrared pipeline: camera path, atmosphere, materials, textures, heat
// sources and objects, as read from the text format in docs/scene.md.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tailor::host {

// A malformed scene: the message names the file and line.
struct scene_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct texture {
  std::string name;
  int width = 0, height = 0;    // powers of two, at most 256
  std::vector<std::uint8_t> texels;  // row-major, 0..255 (scales the base radiance by (t+1)/256)
};

struct material {
  std::string name;
  double emissivity = 0.9;    // 0..1
  double temperature = 290;   // kelvin
  int texture = -1;           // index into scene::textures, -1 for none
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
};

// A mesh in world space with one material.
struct mesh {
  std::string name;
  int material = 0;
  std::vector<vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  long long degenerate_faces = 0;      // faces of its OBJ file with no area: skipped at load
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

}  // namespace tailor::host
