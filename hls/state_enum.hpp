// Named states of a state machine: an enum in the source, localparams in the Verilog.
//
//   struct uart_rx : hls::block<D> {
//     HLS_STATES(phase, idle, start, data, stop);          // inside the block's class
//     hls::reg<uint<2>> state{this, "state", phase::idle};
//     ... hls::when(state == phase::idle, ...); state.next = phase::start;
//
// An enumerator converts to any unsigned integer wide enough for all of them (checked at
// compile time); traced, it is a constant named after the enumerator, which the emitter
// declares as `localparam [1:0] IDLE = 2'd0;` and prints by name.
#pragma once

#include <string>
#include <string_view>
#include <type_traits>

namespace hls {

namespace detail {
// The enumerators as written in the macro, "idle, start, data, stop".
struct state_list {
  std::string_view text;

  constexpr int count() const {
    int n = 1;
    for (char c : text) n += c == ',';
    return n;
  }
  constexpr bool has_initialisers() const { return text.find('=') != std::string_view::npos; }
  // The i-th enumerator, without spaces.
  constexpr std::string_view name(int i) const {
    std::size_t start = 0;
    for (int k = 0; k < i; ++k) start = text.find(',', start) + 1;
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    while (start < end && text[start] == ' ') ++start;
    while (end > start && text[end - 1] == ' ') --end;
    return text.substr(start, end - start);
  }
};

constexpr int bits_for_states(int count) {
  int bits = 1;
  while ((1 << bits) < count) ++bits;
  return bits;
}
}  // namespace detail

// An enum declared with HLS_STATES (its enumerators' names are known).
template <class E>
concept state_enum = std::is_enum_v<E> && requires(E e) {
  { hls_states(e) } -> std::same_as<detail::state_list>;
};

// Bits that hold every state of E.
template <state_enum E>
constexpr int state_bits() {
  constexpr detail::state_list list = hls_states(E{});
  static_assert(!list.has_initialisers(), "hls: HLS_STATES enumerators take no values: they are 0, 1, 2, ...");
  return detail::bits_for_states(list.count());
}

// Whether an integer of W bits (signed or not) holds every state of E.
template <int W, bool S, state_enum E>
constexpr bool holds_states() {
  return W - (S ? 1 : 0) >= state_bits<E>();
}

template <state_enum E>
std::string state_name(E e) {
  return std::string(hls_states(e).name(static_cast<int>(e)));
}

}  // namespace hls

// Inside a class: the enum, and a hidden friend that gives its enumerators' names by ADL.
#define HLS_STATES(Name, ...)                                                                 \
  enum class Name : int { __VA_ARGS__ };                                                      \
  friend constexpr ::hls::detail::state_list hls_states(Name) { return {#__VA_ARGS__}; }     \
  static_assert(true, "")
