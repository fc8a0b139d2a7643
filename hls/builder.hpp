// Records traced operations into a module: hash-consing, constant folding, the condition stack
// of when(), name scopes, and operand balancing inside pipelines.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hls/netlist.hpp"

namespace hls::net {

// Thrown for misuse that only shows while tracing (the message names the object).
struct trace_error : std::logic_error {
  using std::logic_error::logic_error;
};

class builder {
 public:
  explicit builder(module& m);
  ~builder();
  builder(const builder&) = delete;
  builder& operator=(const builder&) = delete;

  // The innermost builder of this thread; current() throws when there is none.
  static builder& current();
  // Inline: hls::scope asks it for every scope, also in the value domain, where a datapath
  // function the C-sim calls per pixel must pay nothing for its names.
  static builder* active() { return innermost_; }
  // Condition depth of the active builder, 0 when none (objects born outside tracing).
  static int active_depth();

  module& mod() { return m_; }
  const node& at(std::uint32_t id) const { return m_.nodes[id]; }
  int serial() const { return serial_; }

  std::uint32_t constant(int width, bool is_signed, u128 bits);
  // A constant with a name of its own (a state of a state machine): printed by that name.
  std::uint32_t named_constant(int width, bool is_signed, u128 bits, const std::string& name);
  // An operator node; operands must already follow the netlist invariants.
  std::uint32_t make(op kind, int width, bool is_signed, std::vector<std::uint32_t> in, int param = 0);
  // A source node (never shared): inputs, register outputs, memory data, instance outputs.
  std::uint32_t source(op kind, int width, bool is_signed, int param, int param2, std::string name);

  // Helpers that keep the invariants.
  std::uint32_t resize(std::uint32_t x, int width, bool is_signed);
  std::uint32_t mux(std::uint32_t sel, std::uint32_t a, std::uint32_t b, int width, bool is_signed);
  std::uint32_t logic_and(std::uint32_t a, std::uint32_t b);
  std::uint32_t logic_not(std::uint32_t a);

  // when(): the condition stack. An assignment to an object born at depth d, made at a
  // deeper depth, is guarded by the conjunction of the conditions pushed since d.
  int depth() const { return static_cast<int>(conditions_.size()); }
  void push_condition(std::uint32_t c) { conditions_.push_back(c); }
  void pop_condition() { conditions_.pop_back(); }
  std::uint32_t condition_since(int depth);

  // Pipelines: nodes made inside a body carry its stage; an operand from an earlier
  // stage is delayed through pipeline registers named p<stage>_<name>.
  void begin_pipeline(int id, std::uint32_t enable);
  // A pipeline id of its own for each pipeline of the module, handed out as they bind
  // (before any body runs, so that a body tells another pipeline's nodes from its own).
  int new_pipeline_id() { return next_pipeline_id_++; }
  void next_stage();
  int end_pipeline();
  bool in_pipeline() const { return pipe_.active; }
  // Condition depth at which the open pipeline body started; objects born below it are
  // outside the body and must not be assigned in it.
  int pipeline_barrier() const { return pipe_.barrier; }
  int pipeline_stage() const { return pipe_.stage; }
  // Back to an earlier stage of the open body, for the next of several independent lanes
  // (pipeline::lanes); a node made there must not read a later stage's (make() refuses).
  void rewind_stage(int stage);
  std::uint32_t delay_to_stage(std::uint32_t x, int stage);
  // Stage of x as seen from the open pipeline (nodes from outside are stage 0).
  int stage_of(std::uint32_t x) const;

  // Names.
  void push_scope(const std::string& s) { scopes_.push_back(s); }
  void pop_scope() { scopes_.pop_back(); }
  std::string scoped(const std::string& name) const;
  void set_name(std::uint32_t id, const std::string& name);
  // The source reads node `id` as a fixed-point value with `frac` fraction bits.
  void note_fraction(std::uint32_t id, int frac);

 private:
  std::uint32_t intern(node n);
  std::uint32_t simplify(const node& n);  // none when no simplification applies
  std::uint32_t narrow_masked(const node& n);  // a part of x & constant as the AND of parts
  std::string key_of(const node& n) const;

  // initial-exec: a shared library that holds the C-sim (libOSMesa.so.8) would otherwise ask
  // __tls_get_addr for it at every hls::scope, 3% of a GL program's time. The library is
  // loaded with the program, or dlopen'ed into the static TLS space glibc keeps for that.
  [[gnu::tls_model("initial-exec")]] static inline thread_local builder* innermost_ = nullptr;

  module& m_;
  int serial_;
  builder* outer_;
  std::unordered_map<std::string, std::uint32_t> table_;
  std::vector<std::uint32_t> conditions_;
  std::vector<std::string> scopes_;
  int next_pipeline_id_ = 0;
  struct pipeline_frame {
    bool active = false;
    int id = -1;
    int stage = 0;
    int barrier = 0;
    std::uint32_t enable = none;
    std::map<std::pair<std::uint32_t, int>, std::uint32_t> delays;
  } pipe_;
};

}  // namespace hls::net
