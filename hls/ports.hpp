// Block ports: in<T>, out<T> (T a number, array, tuple or HLS_FIELDS struct), and valid/ready
// streams built from them.
//
// A port is a T, so it reads like any value. Outputs read zero in a cycle that does not
// assign them, in every view; so do a child's inputs that its parent leaves undriven.
#pragma once

#include <cstddef>
#include <type_traits>

#include "hls/block.hpp"
#include "hls/builder.hpp"

namespace hls {

namespace detail {

template <class T>
class port : public T, public member_base {
 public:
  port(block_base* owner, std::string name, bool output) : owner_(owner), name_(std::move(name)), output_(output) {
    if constexpr (is_value && bytes_are_bits) {
      if (zero_is_default()) {
        owner->add_port_bytes({reinterpret_cast<std::byte*>(static_cast<T*>(this)), reinterpret_cast<std::byte*>(&state_.seen),
                               reinterpret_cast<std::byte*>(&state_.guess), reinterpret_cast<std::byte*>(&state_.written),
                               &state_.flags, sizeof(T)},
                              output);
      } else {
        add_as_member(owner, output);
      }
    } else {
      add_as_member(owner, output);
    }
    leaves_ = leaves_of(static_cast<T&>(*this));
    for (auto& l : leaves_) owner->add_port_leaf({name_ + l.suffix, l.format, output_, l.access.get()});
  }
  port(const port&) = delete;
  port& operator=(const port&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<leaf_entry>& leaves() const { return leaves_; }

  // Value domain. A child's inputs read zero until its parent assigns them in a cycle; what
  // the child last ran on is the next cycle's guess. Outputs keep the cycle's values until
  // the block next runs.
  bool commit(bool) override {
    if constexpr (is_value) {
      if (!output_ && owner_->is_child()) {
        state_.flags = {};
        T::operator=(T{});
      }
    }
    return false;
  }
  void restart_input() override {
    if constexpr (is_value) {
      state_.guess = value();
      state_.flags.restart();
      T::operator=(T{});
    }
  }
  void begin_pass() override {
    if constexpr (is_value) {
      if (output_) T::operator=(T{});
    }
  }
  void clear_output() override {
    if constexpr (is_value) T::operator=(T{});
  }
  // A child's input that its parent has assigned (whole) before the child's tick() holds its
  // value; one it has not, or has only written a field of, or assigned again after the child
  // ran in the last pass, shows the guess (block_base::run), and gets the parent's writes
  // back afterwards.
  bool enter(bool first_pass, bool guess) override {
    if constexpr (is_value) {
      state_.on_guess = guess && state_.flags.shows_guess();
      if (state_.on_guess) {
        state_.written = value();
        T::operator=(first_pass ? state_.seen : state_.guess);
      }
      const bool same = same_bits(state_.seen, value());
      state_.seen = value();
      return same;
    } else {
      return true;
    }
  }
  void leave() override {
    if constexpr (is_value) {
      if (state_.on_guess) T::operator=(state_.written);
      state_.on_guess = false;
    }
  }
  bool input_unchanged() const override {
    if constexpr (is_value) return same_bits(state_.seen, value());
    else return true;
  }
  void save_output() override {
    if constexpr (is_value) state_.seen = value();
  }
  bool output_as_saved() const override {
    if constexpr (is_value) return same_bits(state_.seen, value());
    else return true;
  }
  void bind(net::builder& b) override {
    for (auto& l : leaves_) {
      if (output_) {
        l.access->clear();
      } else {
        const std::string n = name_ + l.suffix;
        const auto id = b.source(net::op::input, l.access->width(), l.access->is_signed(), 0, 0, n);
        b.mod().inputs.push_back({n, l.access->width(), l.access->is_signed(), l.format, id});
        l.access->set_node(id);
      }
    }
  }
  void record(net::builder& b) override {
    if (!output_) return;
    for (auto& l : leaves_) {
      b.mod().outputs.push_back(
          {name_ + l.suffix, l.access->width(), l.access->is_signed(), l.format, l.access->node()});
    }
  }

 protected:
  void assign(const T& v) {
    T::operator=(v);
    if constexpr (is_value) {
      state_.flags.assign(owner_->ran_in_pass());
    }
  }

 private:
  static constexpr bool is_value = std::is_same_v<domain_of_t<T>, value_domain>;
  static constexpr bool bytes_are_bits = std::is_trivially_copyable_v<T> && std::has_unique_object_representations_v<T> &&
                                        sizeof(T) % 8 == 0;
  static bool zero_is_default() {
    const T zero{};
    const auto* b = reinterpret_cast<const std::byte*>(&zero);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      if (b[i] != std::byte{0}) return false;
    }
    return true;
  }
  void add_as_member(block_base* owner, bool output) {
    owner->add_member(this);
    if (output) owner->add_output_port(this);
    else owner->add_input_port(this);
  }
  const T& value() const { return static_cast<const T&>(*this); }
  // Value domain. A child's input: what its behaviour() saw last, which is also the guess for
  // a cycle's first pass (a cycle ends only when every child saw its final inputs), its final
  // value in the parent's last pass (the guess for another pass), and the parent's writes
  // while the child runs on the guess. An output: its value when saved.
  struct input_state {
    T seen{}, guess{}, written{};
    input_flags flags;
    bool on_guess = false;
  };
  struct no_state {};
  block_base* owner_;
  std::string name_;
  bool output_;
  std::vector<leaf_entry> leaves_;
  std::conditional_t<is_value, input_state, no_state> state_{};
};

}  // namespace detail

template <class T>
class in : public detail::port<T> {
 public:
  in(block_base* owner, std::string name) : detail::port<T>(owner, std::move(name), false) {}
  // Port to port (a parent wiring one child's output into another's input) copies the value.
  in& operator=(const in& other) {
    this->assign(static_cast<const T&>(other));
    return *this;
  }
  in& operator=(const T& v) {
    this->assign(v);
    return *this;
  }
  template <class X>
    requires(!std::is_same_v<std::remove_cvref_t<X>, T>)
  in& operator=(const X& x) {
    this->assign(T(x));
    return *this;
  }
};

template <class T>
class out : public detail::port<T> {
 public:
  out(block_base* owner, std::string name) : detail::port<T>(owner, std::move(name), true) {}
  // Port to port (a parent wiring one child's output into another's input) copies the value.
  out& operator=(const out& other) {
    this->assign(static_cast<const T&>(other));
    return *this;
  }
  out& operator=(const T& v) {
    this->assign(v);
    return *this;
  }
  template <class X>
    requires(!std::is_same_v<std::remove_cvref_t<X>, T>)
  out& operator=(const X& x) {
    this->assign(T(x));
    return *this;
  }
};

// A stream into the block: <name>_valid and <name>_data in, <name>_ready out.
template <class T>
struct stream_in {
  using D = domain_of_t<T>;
  stream_in(block_base* owner, const std::string& name)
      : valid(owner, name + "_valid"), data(owner, name + "_data"), ready(owner, name + "_ready") {}
  in<uint<1, D>> valid;
  in<T> data;
  out<uint<1, D>> ready;
  uint<1, D> fire() const { return valid & ready; }
};

// A stream out of the block: <name>_valid and <name>_data out, <name>_ready in.
template <class T>
struct stream_out {
  using D = domain_of_t<T>;
  stream_out(block_base* owner, const std::string& name)
      : valid(owner, name + "_valid"), data(owner, name + "_data"), ready(owner, name + "_ready") {}
  out<uint<1, D>> valid;
  out<T> data;
  in<uint<1, D>> ready;
  uint<1, D> fire() const { return valid & ready; }
};

}  // namespace hls
