// tailor-gv-reference: renders gv scenes through the floating-point reference
// (docs/gv-model.md) and writes their frames as PNGs, with each frame's counts; with --csim
// also through the gv configuration's C-sim, with each frame's PSNR against the reference.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "host/gv_to_fixed.hpp"
#include "host/scene.hpp"
#include "reference/gv_reference.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tailor-gv-reference: the geometric-visualisation reference renderer"};
  std::vector<std::string> scenes;
  std::string out_dir = "out/gv";
  std::vector<int> frames;
  int width = 512, height = 384;
  bool csim = false;
  app.add_option("scenes", scenes, "gv scene files (docs/scene.md); none: the built-in gv_plot");
  app.add_option("-o,--out", out_dir, "output folder: <out>/<scene>/frame_NNN.png (default: out/gv)");
  app.add_option("-f,--frame", frames, "frames to render (default: all)");
  app.add_option("--width", width, "frame width (default: 512)")->check(CLI::Range(1, 8192));
  app.add_option("--height", height, "frame height (default: 384)")->check(CLI::Range(1, 8192));
  app.add_flag("--csim", csim,
               "also render through the gv configuration's C-sim (512x384 RGB555): csim_NNN.png and each frame's PSNR");
  CLI11_PARSE(app, argc, argv);
  using C = tailor::raster::gv_config;
  if (csim && (width != C::width || height != C::height)) {
    std::cerr << fmt::format("tailor-gv-reference: --csim renders the gv configuration's {}x{} frames, not {}x{}\n", C::width,
                             C::height, width, height);
    return 1;
  }
  try {
    std::vector<tailor::host::scene> list;
    if (scenes.empty()) list.push_back(tailor::host::builtin_gv_plot());
    for (const auto& f : scenes) list.push_back(tailor::host::load_scene(f));
    for (const auto& s : list) {
      if (s.pipeline != tailor::host::pipeline_kind::gv) {
        std::cerr << "tailor-gv-reference: " << s.file << " is an ir scene (it needs 'pipeline gv'); tailor-ir renders it\n";
        return 1;
      }
      const auto dir = std::filesystem::path(out_dir) / s.name;
      std::filesystem::create_directories(dir);
      std::vector<int> todo = frames;
      if (todo.empty())
        for (int f = 0; f < s.frames; ++f) todo.push_back(f);
      std::cout << fmt::format("{}: {} triangles, {} frames\n", s.name, s.triangles(), s.frames);
      const auto textures = csim ? tailor::host::place_gv_textures(s) : tailor::host::gv_texture_placement{};
      tailor::raster::colour_csim<C> sim;
      for (const int f : todo) {
        if (f < 0 || f >= s.frames) {
          std::cerr << fmt::format("tailor-gv-reference: {} has frames 0..{}, not {}\n", s.name, s.frames - 1, f);
          return 1;
        }
        const auto r = tailor::reference::render_gv(s, f, width, height);
        const auto png = dir / fmt::format("frame_{:03}.png", f);
        tailor::host::write_png_rgb(png.string(), r.image);
        std::cout << fmt::format("  frame {:3}: {} drawn, {} back-facing, {} clipped, {} fragments, {} pixels covered -> {}\n", f,
                                 r.stats.drawn, r.stats.back_facing, r.stats.clipped, r.stats.fragments, r.stats.covered,
                                 png.string());
        if (csim) {
          const auto window = tailor::host::project_lit(s, tailor::host::light_gv_frame(s, f, width, height), width, height, 256);
          tailor::host::gv_quantise_stats q;
          const auto job = tailor::host::to_fixed_gv(s, window, textures, q);
          std::vector<std::uint32_t> words;
          const auto n = sim.render(job, words);
          const auto image = tailor::host::image_of_frame<C>(words);
          const auto csim_png = dir / fmt::format("csim_{:03}.png", f);
          tailor::host::write_png_rgb(csim_png.string(), image);
          std::cout << fmt::format("             C-sim: {} triangles, {} fragments, {} written; PSNR {:.2f} dB -> {}\n",
                                   job.triangles.size(), n.fragments, n.passed, tailor::host::psnr(image, r.image),
                                   csim_png.string());
        }
      }
    }
  } catch (const tailor::host::scene_error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tailor-gv-reference: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
