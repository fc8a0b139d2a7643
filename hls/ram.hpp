// Synchronous-read RAMs in the forms Yosys maps to iCE40 block RAM and SPRAM.
//
//   hls::ram<uint<16>, 512> mem{this, "mem"};          // block RAM, one read and one write port
//   mem.read(addr);              // q() holds mem[addr] from the next cycle on
//   mem.write(addr, data);       // at the clock edge
//   mem.access(addr, read_enable, write_enable, data);  // both, with explicit enables
//
// Block RAM: a read and a write per cycle; the read-during-write rule is a parameter:
// read_first, write_first, or undefined (emitted with (* no_rw_check *); the value domain
// throws hls::rule_violation if it happens). SPRAM: one port, a read or a write per cycle
// (both is a violation); q() keeps its value across writes. An address beyond the depth
// is a violation. Contents are not reset; q() is valid in the cycle after a read.
// The word may be a composite (array, tuple, HLS_FIELDS struct): it is emitted as one
// memory per leaf, sharing the address and enable ports.
#pragma once

#include <fmt/format.h>

#include "hls/block.hpp"
#include "hls/builder.hpp"

namespace hls {

constexpr int clog2(long long n) {
  int b = 0;
  while ((1LL << b) < n) ++b;
  return b;
}

using net::memory_kind;
using net::read_during_write;

template <class T, int Depth>
class ram : public member_base {
  static_assert(Depth >= 2, "hls::ram: depth must be at least 2");
  using D = domain_of_t<T>;

 public:
  static constexpr int depth = Depth;
  static constexpr int addr_width = clog2(Depth);
  using addr_type = uint<addr_width, D>;
  using word_type = T;
  using value_word = rebind_t<T, value_domain>;

  ram(block_base* owner, std::string name, memory_kind kind = memory_kind::block_ram,
      read_during_write rdw = read_during_write::read_first)
      : owner_(owner), name_(std::move(name)), kind_(kind), rdw_(rdw) {
    owner->add_member(this);
    if constexpr (std::is_same_v<D, value_domain>) words_.assign(Depth, value_word{});
  }
  ram(const ram&) = delete;

  void read(const addr_type& a) {
    raddr_ = a;
    ren_ = uint<1, value_domain>::from_raw(1);
  }
  void write(const addr_type& a, const T& d) {
    waddr_ = a;
    wdata_ = d;
    wen_ = uint<1, value_domain>::from_raw(1);
  }
  // Both ports at once with explicit enables, called outside when(): the address and data
  // then reach the memory without the enable muxes that read()/write() imply (an SPRAM's
  // address is a long route on iCE40; this keeps the logic in front of it one level deep).
  void access(const addr_type& a, const uint<1, D>& read_enable, const uint<1, D>& write_enable, const T& d) {
    raddr_ = a;
    waddr_ = a;
    wdata_ = d;
    ren_ = read_enable;
    wen_ = write_enable;
  }
  const T& q() const { return q_; }

  // Initial contents (a ROM, a texture): loaded in the value domain, emitted in the traced one.
  void set_contents(const std::vector<value_word>& words) {
    if (words.size() > static_cast<std::size_t>(Depth)) {
      throw std::invalid_argument(fmt::format("hls::ram '{}': {} initial words exceed the depth {}", name_,
                                              words.size(), Depth));
    }
    initial_ = words;
    if constexpr (std::is_same_v<D, value_domain>) {
      std::copy(words.begin(), words.end(), words_.begin());
      owner_->disturb();
    }
  }

  // Value domain: direct access for harnesses and checks.
  const value_word& word(std::size_t i) const { return words_.at(i); }
  void poke_word(std::size_t i, const value_word& w) {
    words_.at(i) = w;
    owner_->disturb();
  }

  const std::string& name() const { return name_; }
  memory_kind kind() const { return kind_; }

  bool commit(bool) override {
    bool changed = false;
    if constexpr (std::is_same_v<D, value_domain>) {
      const bool ren = static_cast<bool>(ren_), wen = static_cast<bool>(wen_);
      const auto ra = static_cast<std::size_t>(raddr_.to_uint64());
      const auto wa = static_cast<std::size_t>(waddr_.to_uint64());
      if (ren && ra >= static_cast<std::size_t>(Depth)) violation(fmt::format("read of address {}", ra));
      if (wen && wa >= static_cast<std::size_t>(Depth)) violation(fmt::format("write of address {}", wa));
      // Whether a word or the read data changes (the state the behaviour reads).
      auto read = [&](const value_word& q) {
        changed = changed || !same_bits(q_, q);
        q_ = q;
      };
      auto write = [&] {
        changed = changed || !same_bits(words_[wa], value_word(wdata_));
        words_[wa] = wdata_;
      };
      if (kind_ == memory_kind::spram) {
        if (ren && wen) violation("read and write in the same cycle on a single-port SPRAM");
        if (wen) write();
        else if (ren) read(words_[ra]);
      } else {
        const bool same = ren && wen && ra == wa;
        if (same && rdw_ == read_during_write::undefined) {
          violation(fmt::format("read and write of address {} in the same cycle (undefined for this RAM)", ra));
        }
        if (ren) read((same && rdw_ == read_during_write::write_first) ? value_word(wdata_) : words_[ra]);
        if (wen) write();
      }
      begin_pass();
    }
    return changed;
  }
  void begin_pass() override {
    if constexpr (std::is_same_v<D, value_domain>) {
      raddr_ = {};
      waddr_ = {};
      wdata_ = {};
      ren_ = {};
      wen_ = {};
    }
  }

  void bind(net::builder& b) override {
    first_memory_ = static_cast<int>(b.mod().memories.size());
    auto q_leaves = leaves_of(q_);
    std::vector<std::vector<u128>> init(q_leaves.size());
    for (const auto& w : initial_) {
      const auto bits = leaf_bits(w);
      for (std::size_t i = 0; i < bits.size(); ++i) init[i].push_back(bits[i]);
    }
    for (std::size_t i = 0; i < q_leaves.size(); ++i) {
      net::memory m;
      m.name = name_ + q_leaves[i].suffix;
      m.width = q_leaves[i].access->width();
      m.is_signed = q_leaves[i].access->is_signed();
      m.depth = Depth;
      m.addr_width = addr_width;
      m.kind = kind_;
      m.rdw = rdw_;
      m.init = init[i];
      const int index = static_cast<int>(b.mod().memories.size());
      m.rdata = b.source(net::op::mem_rdata, m.width, m.is_signed, index, 0, m.name + "_q");
      b.mod().memories.push_back(m);
      if constexpr (std::is_same_v<D, traced_domain>) q_leaves[i].access->set_node(m.rdata);
    }
    if constexpr (std::is_same_v<D, traced_domain>) {
      for (auto* x : {&raddr_, &waddr_}) {
        x->reset_to_zero();
        x->rebirth();
      }
      for (auto& l : leaves_of(wdata_)) l.access->clear();
      for (auto* x : {&ren_, &wen_}) {
        x->reset_to_zero();
        x->rebirth();
      }
    }
  }
  void record(net::builder& b) override {
    if constexpr (std::is_same_v<D, traced_domain>) {
      auto w_leaves = leaves_of(wdata_);
      for (std::size_t i = 0; i < w_leaves.size(); ++i) {
        auto& m = b.mod().memories[static_cast<std::size_t>(first_memory_) + i];
        m.raddr = raddr_.node();
        m.ren = ren_.node();
        m.waddr = waddr_.node();
        m.wdata = w_leaves[i].access->node();
        m.wen = wen_.node();
      }
    }
  }

 private:
  [[noreturn]] void violation(const std::string& what) const {
    throw rule_violation(fmt::format("hls::ram '{}' ({} words): {}", name_, Depth, what));
  }

  block_base* owner_;
  std::string name_;
  memory_kind kind_;
  read_during_write rdw_;
  addr_type raddr_{}, waddr_{};
  uint<1, D> ren_{}, wen_{};
  T wdata_{};
  T q_{};
  std::vector<value_word> words_;
  std::vector<value_word> initial_;
  int first_memory_ = 0;
};

}  // namespace hls
