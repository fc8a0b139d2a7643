// The infrared job: every view of every frame, compared, measured and written out.
#include "apps/ir/ir_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "Vraster_ir_adapter.hpp"
#include "apps/ir/frame_record.hpp"
#include "Vraster_ir_serial_adapter.hpp"
#include "host/image.hpp"
#include "host/to_fixed.hpp"
#include "raster/tops.hpp"
#include "reference/reference.hpp"
#include "tb/cosim.hpp"
#include "tb/raster_run.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::ir {

namespace {

using C = raster::ir_config;
using V = hls::value_domain;

host::grey_image image_of(const std::vector<std::uint16_t>& px) { return {C::width, C::height, px}; }

// One top (parallel or serial setup): its design and views, built once.
struct device {
  hls::net::design design;
  tb::port_names ports;
  int reset = 0;
  std::function<std::unique_ptr<tb::view>()> cycle_model, rtl;
};

template <bool Serial, class Adapter>
device make_device() {
  device d;
  d.design = raster::trace_raster_top<C, Serial>();
  d.ports = tb::port_names::of(d.design);
  d.reset = tb::reset_to_fill_pipelines(d.design);
  d.cycle_model = [] { return std::make_unique<tb::value_view>(raster::make_raster_top_model<C, Serial>()); };
  d.rtl = [] { return std::make_unique<tb::rtl_view<Adapter>>(); };
  return d;
}

double mean(const std::vector<double>& v) { return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

}  // namespace

scene_report run_scene(const host::scene& s, const job_options& o, const std::function<void(const std::string&)>& progress) {
  namespace fs = std::filesystem;
  scene_report report;
  report.name = s.name;
  report.timed = o.cycle_model || o.rtl;
  report.scene_triangles = static_cast<long long>(s.triangles());
  report.degenerate_faces = s.degenerate_faces();
  const fs::path frames_dir = fs::path(o.out_dir) / "frames";
  if (o.write_frames) fs::create_directories(frames_dir);
  const auto textures = host::place_textures(s);
  const device dev = o.serial_setup ? make_device<true, Vraster_ir_serial_adapter>() : make_device<false, Vraster_ir_adapter>();
  const int count = o.frame_count < 0 ? s.frames - o.first_frame : std::min(o.frame_count, s.frames - o.first_frame);
  for (int i = 0; i < count; ++i) {
    const int f = o.first_frame + i;
    frame_report fr;
    fr.frame = f;
    const auto geometry = host::project_frame(s, f);
    host::quantise_stats q;
    const auto job = host::to_fixed(s, geometry, textures, q);
    fr.geometry = {{"input", geometry.stats.input},           {"back_facing", geometry.stats.back_facing},
                   {"off_screen", geometry.stats.off_screen}, {"near_clipped", geometry.stats.near_clipped},
                   {"guard_clipped", geometry.stats.guard_clipped},
                   {"degenerate", geometry.stats.degenerate + q.degenerate},
                   {"over_limit", geometry.stats.over_limit}, {"to_setup", static_cast<long long>(job.triangles.size())}};

    // The untimed C-sim, the sensor stage, the reference.
    raster::csim<C> sim;
    std::vector<std::uint16_t> frame;
    const auto counts = sim.render(job, frame);
    const auto sensor = raster::csim<C>::sensor(frame, s.sensor_seed, f);
    const auto reference = reference::render(s, geometry, C::width, C::height);
    fr.psnr = host::psnr(image_of(frame), reference);
    fr.frame_hash = frame_hash(frame);
    fr.triangles = counts.triangles;
    fr.spans = counts.spans;
    fr.spans_dropped = counts.spans_dropped;
    fr.visible_spans = counts.visible_spans;
    fr.pixels = counts.pixels;
    fr.textured_pixels = counts.textured_pixels;
    fr.db_peak = counts.db_peak;
    fr.texture_words = static_cast<long long>(job.texture_words.size());

    auto check = [&](const char* what, const tb::run_result& r) {
      if (!r.finished || r.frame != frame) {
        fr.views_match = false;
        fr.mismatches.push_back(what);
      }
    };
    const auto hardware = tb::prepare(job, tb::partition::all_hardware);
    fr.words_to_board_hardware = hardware.command_words;
    // The frame's cycle figures, from the first timed view that ran (the others must agree).
    auto take_timing = [&](const std::string& what, const tb::run_result& r) {
      fr.cycles = static_cast<long long>(r.cycles);
      fr.dma_cycles = r.dma_cycles;
      for (const auto& [k, v] : r.status) {
        if (k == "build_cycles") fr.build_cycles = static_cast<long long>(v);
        else if (k == "fill_cycles") fr.fill_cycles = static_cast<long long>(v);
        else if (k.find("_busy") != std::string::npos || k.find("_stalled") != std::string::npos ||
                 k.find("_idle") != std::string::npos)
          fr.stage_cycles[k] = static_cast<long long>(v);
      }
      if (r.status.count("spans") && static_cast<long long>(r.status.at("spans")) != counts.spans) {
        fr.views_match = false;
        fr.mismatches.push_back(what + " span count");
      }
    };
    if (o.cycle_model) {
      auto view = dev.cycle_model();
      const auto r = tb::run_frame(*view, dev.ports, hardware, dev.reset);
      check("cycle model", r);
      take_timing("cycle model", r);
    }
    if (o.rtl) {
      auto view = dev.rtl();
      const auto r = tb::run_frame(*view, dev.ports, hardware, dev.reset);
      check("Verilated RTL", r);
      if (o.cycle_model && static_cast<long long>(r.cycles) != fr.cycles) {
        fr.views_match = false;
        fr.mismatches.push_back("Verilated RTL cycle count");
      }
      if (!o.cycle_model) take_timing("Verilated RTL", r);
    }
    if (o.netlist_every > 0 && i % o.netlist_every == 0) {
      tb::netlist_view view(dev.design);
      check("netlist", tb::run_frame(view, dev.ports, hardware, dev.reset));
    }
    if (o.host_partition) {
      const auto host_side = tb::prepare(job, tb::partition::fill_only);
      fr.words_to_board_host = host_side.command_words;
      if (o.cycle_model) {
        auto view = dev.cycle_model();
        check("cycle model, host partition", tb::run_frame(*view, dev.ports, host_side, dev.reset));
      }
      if (o.rtl) {
        auto view = dev.rtl();
        check("Verilated RTL, host partition", tb::run_frame(*view, dev.ports, host_side, dev.reset));
      }
    }
    if (o.write_frames) {
      // 14-bit counts in the top bits of 16-bit PNGs: value = png >> 2.
      host::write_png16((frames_dir / fmt::format("frame_{:03}.png", f)).string(), image_of(frame), 4);
      host::write_png16((frames_dir / fmt::format("sensor_{:03}.png", f)).string(), image_of(sensor), 4);
      host::write_png16((frames_dir / fmt::format("reference_{:03}.png", f)).string(), reference, 4);
    }
    progress(fmt::format("frame {:3}/{}: {}, {:3} triangles, {:4} spans, PSNR {:.2f} dB, {}", i + 1, count,
                         report.timed ? fmt::format("{:5} cycles", fr.cycles) : std::string("untimed"), fr.triangles, fr.spans, fr.psnr,
                         fr.views_match ? "every view equal" : "VIEWS DIFFER: " + fmt::format("{}", fmt::join(fr.mismatches, ", "))));
    report.frames.push_back(std::move(fr));
  }
  return report;
}

nlohmann::json scene_report::to_json(const job_options& o) const {
  using nlohmann::json;
  auto stat = [&](auto field) {
    std::vector<double> v;
    for (const auto& f : frames) v.push_back(static_cast<double>(field(f)));
    const double lo = v.empty() ? 0 : *std::min_element(v.begin(), v.end());
    const double hi = v.empty() ? 0 : *std::max_element(v.begin(), v.end());
    return json{{"mean", mean(v)}, {"min", lo}, {"max", hi}, {"total", std::accumulate(v.begin(), v.end(), 0.0)}};
  };
  // Without a timed view there are no cycles: null, not zeros that would read as measured.
  auto timed_only = [&](const json& figure) { return timed ? figure : json(nullptr); };
  json j;
  j["name"] = name;
  j["frames"] = frames.size();
  j["load"] = {{"triangles", scene_triangles}, {"degenerate_faces", degenerate_faces}};
  const auto cycles = stat([](const frame_report& f) { return f.cycles; });
  j["cycles_per_frame"] = timed_only(cycles);
  j["fps_at_clock"] = timed_only({{"clock_mhz", o.clock_mhz},
                       {"mean", cycles["mean"].get<double>() > 0 ? o.clock_mhz * 1e6 / cycles["mean"].get<double>() : 0},
                       {"worst", cycles["max"].get<double>() > 0 ? o.clock_mhz * 1e6 / cycles["max"].get<double>() : 0}});
  j["phase_cycles"] = timed_only({{"build", stat([](const frame_report& f) { return f.build_cycles; })},
                                  {"fill", stat([](const frame_report& f) { return f.fill_cycles; })}});
  json stages = json::object();
  for (const char* st : {"fetch", "setup", "walk", "insert", "fill"}) {
    json one;
    for (const char* kind : {"busy", "stalled", "idle"}) {
      const std::string key = std::string(st) + "_" + kind;
      one[kind] = stat([&](const frame_report& f) { return f.stage_cycles.count(key) ? f.stage_cycles.at(key) : 0; })["mean"];
    }
    stages[st] = one;
  }
  j["cycles_per_stage_mean"] = timed_only(stages);
  j["triangles"] = stat([](const frame_report& f) { return f.triangles; });
  j["spans"] = stat([](const frame_report& f) { return f.spans; });
  j["visible_spans"] = stat([](const frame_report& f) { return f.visible_spans; });
  j["pixels_filled"] = stat([](const frame_report& f) { return f.pixels; });
  j["textured_pixels"] = stat([](const frame_report& f) { return f.textured_pixels; });
  j["span_db_peak_occupancy"] = stat([](const frame_report& f) { return f.db_peak; })["max"];
  j["spans_dropped"] = stat([](const frame_report& f) { return f.spans_dropped; })["total"];
  j["psnr_db"] = {{"min", stat([](const frame_report& f) { return f.psnr; })["min"]},
                  {"mean", stat([](const frame_report& f) { return f.psnr; })["mean"]}};
  json views = json::array({"untimed C-sim"});
  if (o.cycle_model) views.push_back("cycle model");
  if (o.rtl) views.push_back("Verilated RTL");
  if (o.netlist_every > 0) views.push_back(fmt::format("netlist interpreter (one frame in {})", o.netlist_every));
  j["views"] = views;
  j["partitions"] = o.host_partition ? json::array({"all in hardware", "setup and span insertion on the host"})
                                     : json::array({"all in hardware"});
  j["all_views_matched"] = std::all_of(frames.begin(), frames.end(), [](const frame_report& f) { return f.views_match; });
  j["to_board_words_per_frame"] = {
      {"all_in_hardware", stat([](const frame_report& f) { return f.words_to_board_hardware; })["mean"]},
      {"host_setup_and_insertion", stat([](const frame_report& f) { return f.words_to_board_host; })["mean"]},
      {"textures_once", frames.empty() ? 0 : frames.front().texture_words}};
  j["dma_cycles_per_frame_at_33mhz"] = timed_only(stat([](const frame_report& f) { return f.dma_cycles; })["mean"]);
  json geometry = json::object();
  for (const auto& f : frames)
    for (const auto& [k, v] : f.geometry.items()) geometry[k] = geometry.value(k, 0LL) + v.get<long long>();
  j["geometry_totals"] = geometry;
  json per = json::array();
  for (const auto& f : frames) {
    per.push_back({{"frame", f.frame}, {"cycles", timed_only(f.cycles)}, {"build_cycles", timed_only(f.build_cycles)},
                   {"fill_cycles", timed_only(f.fill_cycles)},
                   {"triangles", f.triangles}, {"spans", f.spans}, {"visible_spans", f.visible_spans},
                   {"textured_pixels", f.textured_pixels}, {"span_db_peak", f.db_peak}, {"spans_dropped", f.spans_dropped},
                   {"psnr_db", f.psnr}, {"frame_hash", f.frame_hash}, {"views_match", f.views_match}, {"mismatches", f.mismatches},
                   {"geometry", f.geometry}});
  }
  j["per_frame"] = per;
  return j;
}

std::string scene_report::summary(const job_options& o) const {
  const auto j = to_json(o);
  std::string s = fmt::format("scene {}: {} frames, setup {}\n", name, frames.size(), o.serial_setup ? "serial" : "parallel");
  s += fmt::format("  loaded             {} triangles, {} degenerate faces of OBJ files skipped\n", scene_triangles,
                   degenerate_faces);
  if (!timed) {
    s += "  cycles             not measured: no timed view ran (the cycle model and the RTL were skipped)\n";
  } else {
    s += fmt::format("  cycles per frame   mean {:.0f}, min {:.0f}, max {:.0f}  ({:.0f} fps at {:.0f} MHz, worst frame {:.0f} fps)\n",
                     j["cycles_per_frame"]["mean"].get<double>(), j["cycles_per_frame"]["min"].get<double>(),
                     j["cycles_per_frame"]["max"].get<double>(), j["fps_at_clock"]["mean"].get<double>(), o.clock_mhz,
                     j["fps_at_clock"]["worst"].get<double>());
    s += fmt::format("  phases             build {:.0f}, fill {:.0f} cycles (means)\n", j["phase_cycles"]["build"]["mean"].get<double>(),
                     j["phase_cycles"]["fill"]["mean"].get<double>());
    s += "  stages (mean cycles: busy / stalled / idle)\n";
    for (const auto& [st, v] : j["cycles_per_stage_mean"].items()) {
      s += fmt::format("    {:<7} {:7.0f} / {:7.0f} / {:7.0f}\n", st, v["busy"].get<double>(), v["stalled"].get<double>(),
                       v["idle"].get<double>());
    }
  }
  s += fmt::format("  triangles {:.0f}, spans {:.0f}, visible spans {:.0f}, textured pixels {:.0f} (means per frame)\n",
                   j["triangles"]["mean"].get<double>(), j["spans"]["mean"].get<double>(),
                   j["visible_spans"]["mean"].get<double>(), j["textured_pixels"]["mean"].get<double>());
  s += fmt::format("  span database      peak {:.0f} entries of {} a line, {:.0f} spans dropped\n",
                   j["span_db_peak_occupancy"].get<double>(), C::db_entries, j["spans_dropped"].get<double>());
  s += fmt::format("  PSNR vs reference  min {:.2f} dB, mean {:.2f} dB\n", j["psnr_db"]["min"].get<double>(),
                   j["psnr_db"]["mean"].get<double>());
  s += fmt::format("  to the board       {:.0f} words a frame all in hardware, {:.0f} with setup and insertion on the host\n",
                   j["to_board_words_per_frame"]["all_in_hardware"].get<double>(),
                   j["to_board_words_per_frame"]["host_setup_and_insertion"].get<double>());
  s += fmt::format("  views              {}: {}\n", fmt::join(j["views"].get<std::vector<std::string>>(), ", "),
                   j["all_views_matched"].get<bool>() ? "every frame bit-identical in every view and partition"
                                                      : "SOME FRAMES DIFFER (see per_frame.mismatches)");
  return s;
}

}  // namespace tailor::ir
