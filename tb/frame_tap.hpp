// The frame a view of the rasteriser writes, read as its configuration's pixels: a view that passes everything on and keeps the frame banks' writes.
//
// run_frame() reads a frame back as grey14 (tb/raster_run.hpp); a configuration with other
// pixels wraps its view in a frame_tap, whose board of its own takes the same bank writes
// in the same cycles, and reads the frame from it with the fill's memory map (fill_unit.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/fill_unit.hpp"
#include "tb/board.hpp"
#include "tb/view.hpp"

namespace tailor::tb {

template <class C>
class frame_tap final : public view {
  using P = typename C::pixel_format;
  static constexpr int first_bank = C::spec.banks.frame;
  static constexpr int banks = raster::frame_banks<C>;

 public:
  // `outputs`: the top's output port names (port_names::of(design).outputs).
  frame_tap(view& inner, const std::vector<std::string>& outputs) : inner_(inner) {
    auto index = [&](const std::string& name) {
      for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (outputs[i] == name) return i;
      }
      throw std::logic_error("frame_tap: no output port " + name);
    };
    for (int k = 0; k < banks; ++k) {
      const std::string p = "bank_" + std::to_string(first_bank + k) + "_";
      ports_[static_cast<std::size_t>(k)] = {index(p + "addr"), index(p + "wdata"), index(p + "byte_enable"), index(p + "write")};
    }
    board_.give_all(bank_owner::fpga);
  }

  std::string name() const override { return inner_.name(); }
  void set_input(std::size_t i, u128 bits) override { inner_.set_input(i, bits); }
  void eval() override { inner_.eval(); }
  u128 output(std::size_t i) const override { return inner_.output(i); }
  void clock(bool reset) override {
    if (!reset) {
      std::array<bank_access, board::banks> access{};
      for (int k = 0; k < banks; ++k) {
        const auto& p = ports_[static_cast<std::size_t>(k)];
        auto& a = access[static_cast<std::size_t>(first_bank + k)];
        a.addr = static_cast<std::uint32_t>(inner_.output(p.addr));
        a.wdata = static_cast<std::uint32_t>(inner_.output(p.wdata));
        a.byte_enable = static_cast<std::uint32_t>(inner_.output(p.byte_enable));
        a.write = inner_.output(p.write) != 0;
      }
      board_.fpga_cycle(access);
    }
    inner_.clock(reset);
  }

  // The frame, row-major: each pixel as the bits of its slot (C-sim frames hold the same).
  std::vector<std::uint16_t> frame() {
    constexpr int groups = C::groups_per_line;
    constexpr int per_word = P::pixels_per_word;
    board_.give_all(bank_owner::host);
    std::vector<std::vector<std::uint32_t>> words;
    for (int k = 0; k < banks; ++k) words.push_back(board_.host_read(first_bank + k, 0, C::height * groups));
    board_.give_all(bank_owner::fpga);
    std::vector<std::uint16_t> out(static_cast<std::size_t>(C::width) * C::height);
    for (int y = 0; y < C::height; ++y) {
      for (int x = 0; x < C::width; ++x) {
        const int lane = x % C::lanes;
        const auto word = words[static_cast<std::size_t>(lane / per_word)][static_cast<std::size_t>(y * groups + x / C::lanes)];
        const auto slot = (word >> (P::slot_bits * (lane % per_word))) & ((1u << P::slot_bits) - 1);
        out[static_cast<std::size_t>(y) * C::width + x] = static_cast<std::uint16_t>(slot);
      }
    }
    return out;
  }
  const bank_counters& counters() const { return board_.counters(); }

 private:
  struct request_ports {
    std::size_t addr, wdata, byte_enable, write;
  };
  view& inner_;
  std::array<request_ports, banks> ports_{};
  board board_;
};

}  // namespace tailor::tb
