// A rasteriser top's bank ports by index (bank_K_addr ... and bank_rdata_K), and one cycle's
// traffic between them and the board model: the read data in, the requests out.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "tb/board.hpp"
#include "tb/view.hpp"

namespace tailor::tb {

class bank_ports {
 public:
  // `input` and `output` give a port's index by name (and throw when there is none).
  bank_ports(const std::function<std::size_t(const std::string&)>& input, const std::function<std::size_t(const std::string&)>& output) {
    for (int k = 0; k < board::banks; ++k) {
      const std::string p = "bank_" + std::to_string(k);
      rdata_[static_cast<std::size_t>(k)] = input("bank_rdata_" + std::to_string(k));
      request_[static_cast<std::size_t>(k)] = {output(p + "_addr"), output(p + "_wdata"), output(p + "_byte_enable"),
                                               output(p + "_write"), output(p + "_read")};
    }
  }

  // The words the banks read last cycle, into the device's inputs.
  void give_read_data(view& device, const board& b) const {
    for (int k = 0; k < board::banks; ++k) device.set_input(rdata_[static_cast<std::size_t>(k)], b.read_data()[static_cast<std::size_t>(k)]);
  }

  // The device's settled requests of this cycle.
  std::array<bank_access, board::banks> requests(const view& device) const {
    std::array<bank_access, board::banks> access;
    for (int k = 0; k < board::banks; ++k) {
      const auto& r = request_[static_cast<std::size_t>(k)];
      auto& a = access[static_cast<std::size_t>(k)];
      a.addr = static_cast<std::uint32_t>(device.output(r.addr));
      a.wdata = static_cast<std::uint32_t>(device.output(r.wdata));
      a.byte_enable = static_cast<std::uint32_t>(device.output(r.byte_enable));
      a.write = device.output(r.write) != 0;
      a.read = device.output(r.read) != 0;
    }
    return access;
  }

 private:
  struct request_ports {
    std::size_t addr, wdata, byte_enable, write, read;
  };
  std::array<std::size_t, board::banks> rdata_{};
  std::array<request_ports, board::banks> request_{};
};

}  // namespace tailor::tb
