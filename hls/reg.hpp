// A register: reads as its current value, loads `next` at the clock edge, `init` at reset.
//
//   hls::reg<uint<8>> count{this, "count", 0_c};
//   count.next = hls::wrap<uint<8>>(count + 1_c);
//
// `next` starts each cycle equal to the current value (hold), and assignments to it inside
// when() are conditional, so the last assignment taken wins.
#pragma once

#include "hls/block.hpp"
#include "hls/builder.hpp"

namespace hls {

template <class T>
class reg : public T, public member_base {
 public:
  using value_type = T;
  using init_type = rebind_t<T, value_domain>;

  reg(block_base* owner, std::string name, const init_type& init = init_type{})
      : name_(std::move(name)), init_bits_(leaf_bits(init)) {
    owner->add_member(this);
    if constexpr (std::is_same_v<domain_of_t<T>, value_domain>) {
      T::operator=(init);
      next = init;
    }
    q_leaves_ = leaves_of(static_cast<T&>(*this));
    next_leaves_ = leaves_of(next);
  }
  reg(const reg&) = delete;
  reg& operator=(const reg&) = delete;  // assign to `next`

  T next{};

  const std::string& name() const { return name_; }

  bool commit(bool reset) override {
    if constexpr (std::is_same_v<domain_of_t<T>, value_domain>) {
      if (reset) {
        for (std::size_t i = 0; i < q_leaves_.size(); ++i) q_leaves_[i].access->poke(init_bits_[i]);
        next = static_cast<const T&>(*this);
        return true;
      }
      if (same_bits(next, static_cast<const T&>(*this))) return false;
      T::operator=(next);
      return true;
    }
    return false;
  }

  void begin_pass() override {
    if constexpr (std::is_same_v<domain_of_t<T>, value_domain>) next = static_cast<const T&>(*this);
  }

  void bind(net::builder& b) override {
    first_reg_ = static_cast<int>(b.mod().regs.size());
    for (std::size_t i = 0; i < q_leaves_.size(); ++i) {
      auto& l = q_leaves_[i];
      net::reg r;
      r.name = name_ + l.suffix;
      r.width = l.access->width();
      r.is_signed = l.access->is_signed();
      r.frac = l.frac;
      r.init = init_bits_[i];
      r.has_reset = true;
      const int index = static_cast<int>(b.mod().regs.size());
      r.q = b.source(net::op::reg, r.width, r.is_signed, index, 0, r.name);
      b.mod().regs.push_back(r);
      l.access->set_node(r.q);
      next_leaves_[i].access->set_node(r.q);
    }
  }
  void record(net::builder& b) override {
    for (std::size_t i = 0; i < next_leaves_.size(); ++i) {
      b.mod().regs[static_cast<std::size_t>(first_reg_) + i].next = next_leaves_[i].access->node();
    }
  }

 private:
  std::string name_;
  std::vector<u128> init_bits_;
  std::vector<leaf_entry> q_leaves_;
  std::vector<leaf_entry> next_leaves_;
  int first_reg_ = 0;
};

}  // namespace hls
