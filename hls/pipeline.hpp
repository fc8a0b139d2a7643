// A pipelined datapath: a pure function cut into registered stages by stage() markers.
//
//   hls::pipeline<D> pipe{this, "mac", 2};        // declares two stages
//   auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
//     auto product = a * b;   p.stage();
//     auto sum = product + c; p.stage();           // c crosses two stages: delayed for you
//     return sum;
//   });
//   out.valid = r.valid; out.data = r.data; in.ready = r.ready;
//
// Everything the body reads is sampled when an item enters (stage 0); the result leaves
// `stages` cycles later. All stages advance together when `ready` (the input's ready) is
// high: when the last stage is empty or its output is taken. The value domain computes the
// body at entry and delays the result; the traced domain puts the registers where the
// stage() calls are and delays each operand that crosses stages (registers p<k>_<name>).
// A body must not assign block state (registers, outputs, memories).
#pragma once

#include <fmt/format.h>

#include <memory>

#include "hls/block.hpp"
#include "hls/builder.hpp"

namespace hls {

template <class R, class D>
struct pipeline_result {
  uint<1, D> valid;
  R data;
  uint<1, D> ready;
};

template <class D>
class pipeline : public member_base {
  using bit = uint<1, D>;

 public:
  pipeline(block_base* owner, std::string name, int stages) : owner_(owner), name_(std::move(name)), stages_(stages) {
    if (stages < 0) throw std::invalid_argument("hls::pipeline: negative stage count");
    owner->add_member(this);
    valid_.assign(static_cast<std::size_t>(stages), bit{});
  }
  pipeline(const pipeline&) = delete;

  int stages() const { return stages_; }

  // Whether any stage holds a valid item (for idle detection).
  bit occupied() const {
    bit any{};
    for (const auto& v : valid_) any = any | v;
    return any;
  }
  const std::string& name() const { return name_; }

  // Called by the body between stages.
  void stage() {
    ++counted_;
    if constexpr (std::is_same_v<D, traced_domain>) net::builder::current().next_stage();
  }

  // One lane's view of the body inside lanes(): its stage() cuts this lane only.
  class lane {
   public:
    void stage() {
      ++cuts_;
      if constexpr (std::is_same_v<D, traced_domain>) net::builder::current().next_stage();
    }
    int cuts() const { return cuts_; }

   private:
    int cuts_ = 0;
  };

  // Called by the body: body(i, lane) for i = 0 .. n - 1, n copies of one datapath side by
  // side (the lanes of a fill), each written for one item and cut by its own lane.stage().
  // Every lane starts at the body's current stage and must cut as often as lane 0; the body
  // goes on from the stage they reach. A lane reads only what was computed before lanes() and
  // its own values (tracing refuses another lane's value of a later stage).
  template <class F>
  void lanes(int n, F&& body) {
    int start = 0;
    if constexpr (std::is_same_v<D, traced_domain>) start = net::builder::current().pipeline_stage();
    int cuts = 0;
    for (int i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<D, traced_domain>) net::builder::current().rewind_stage(start);
      lane l;
      body(i, l);
      if (i == 0) cuts = l.cuts();
      if (l.cuts() != cuts) {
        throw std::logic_error(fmt::format("hls::pipeline '{}': lane {} has {} stage() calls, lane 0 {}", name_, i,
                                           l.cuts(), cuts));
      }
    }
    counted_ += cuts;
  }

  template <class F>
  auto run(const bit& in_valid, const bit& out_ready, F&& body) {
    using R = std::remove_cvref_t<decltype(body(*this))>;
    counted_ = 0;
    if constexpr (std::is_same_v<D, value_domain>) {
      const bool last_valid = stages_ > 0 && static_cast<bool>(valid_.back());
      const bool enable = !last_valid || static_cast<bool>(out_ready);
      R now = body(*this);
      check_stage_count();
      auto* line = delay_line<R>();
      pipeline_result<R, D> result{stages_ ? valid_.back() : in_valid, stages_ ? line->items.back() : now,
                                   bit::from_raw(enable ? 1 : 0)};
      line->pending = now;
      pending_valid_ = in_valid;
      enable_ = enable;
      ran_ = true;
      return result;
    } else {
      auto& b = net::builder::current();
      if (b.depth() != 0) throw net::trace_error("hls::pipeline '" + name_ + "': run() inside when()");
      const std::uint32_t last_valid = stages_ ? valid_.back().node() : b.constant(1, false, 0);
      const std::uint32_t enable = b.make(net::op::bit_or, 1, false, {b.logic_not(last_valid), out_ready.node()});
      b.set_name(enable, name_ + "_advance");
      b.push_condition(b.constant(1, false, 1));  // a barrier: assignments to outer objects are errors
      barrier_depth_ = b.depth();
      b.begin_pipeline(pipeline_id_, enable);
      R data = body(*this);
      check_stage_count();
      for_each_leaf(data, [&](auto& leaf, const std::string&, const std::string&) {
        leaf.set(b.delay_to_stage(leaf.node(), stages_));
      });
      b.end_pipeline();
      b.pop_condition();
      // The valid chain: p<k>_<name>_valid, reset to 0, advancing with the stages.
      std::uint32_t prev = in_valid.node();
      for (int k = 0; k < stages_; ++k) {
        auto& r = b.mod().regs[static_cast<std::size_t>(first_valid_reg_ + k)];
        r.next = prev;
        r.enable = enable;
        prev = r.q;
      }
      b.mod().pipelines.push_back({name_, stages_});
      pipeline_result<R, D> result{stages_ ? valid_.back() : in_valid, data, bit::from_node(enable)};
      return result;
    }
  }

  void begin_pass() override { ran_ = false; }

  bool commit(bool reset) override {
    if constexpr (std::is_same_v<D, value_domain>) {
      if (!ran_) {
        // A reset edge needs no evaluated cycle (a block is reset before its first tick()).
        if (reset) {
          std::fill(valid_.begin(), valid_.end(), bit{});
          return true;
        }
        // A cycle that reused the last one's results (no state changed then, the same
        // inputs now) would shift the same items again: nothing changes.
        if (owner_->skipped()) return false;
        throw std::logic_error("hls::pipeline '" + name_ + "': run() was not called in a cycle");
      }
      ran_ = false;
      bool changed = false;
      if (enable_) {
        if (line_) changed = line_->shift();
        for (std::size_t k = valid_.size(); k-- > 1;) {
          changed = changed || !same_bits(valid_[k], valid_[k - 1]);
          valid_[k] = valid_[k - 1];
        }
        if (!valid_.empty()) {
          changed = changed || !same_bits(valid_[0], pending_valid_);
          valid_[0] = pending_valid_;
        }
      }
      if (reset) {
        std::fill(valid_.begin(), valid_.end(), bit{});
        changed = true;
      }
      return changed;
    }
    return false;
  }

  void bind(net::builder& b) override {
    if constexpr (std::is_same_v<D, traced_domain>) {
      // Not the count of pipelines run so far (which is 0 for every pipeline at bind time):
      // with one id for all, a body would take another pipeline's registered result for a
      // node of its own stage and not delay it.
      pipeline_id_ = b.new_pipeline_id();
      first_valid_reg_ = static_cast<int>(b.mod().regs.size());
      for (int k = 0; k < stages_; ++k) {
        net::reg r;
        r.name = fmt::format("p{}_{}_valid", k + 1, name_);
        r.width = 1;
        r.has_reset = true;
        r.init = 0;
        r.stage = k + 1;
        const int index = static_cast<int>(b.mod().regs.size());
        r.q = b.source(net::op::reg, 1, false, index, 0, r.name);
        b.mod().regs.push_back(r);
        valid_[static_cast<std::size_t>(k)] = bit::from_node(r.q);
      }
    }
  }

 private:
  struct line_base {
    virtual ~line_base() = default;
    virtual bool shift() = 0;  // whether any stage's item changed
  };
  template <class R>
  struct line final : line_base {
    explicit line(int n) : items(static_cast<std::size_t>(n)) {}
    std::vector<R> items;
    R pending{};
    bool shift() override {
      if (items.empty()) return false;
      bool changed = false;
      for (std::size_t k = items.size(); k-- > 1;) {
        changed = changed || !same_bits(items[k], items[k - 1]);
        items[k] = items[k - 1];
      }
      changed = changed || !same_bits(items[0], pending);
      items[0] = pending;
      return changed;
    }
  };
  template <class R>
  line<R>* delay_line() {
    if (!line_) line_ = std::make_unique<line<R>>(stages_);
    auto* l = dynamic_cast<line<R>*>(line_.get());
    if (!l) throw std::logic_error("hls::pipeline '" + name_ + "': the body's result type changed");
    return l;
  }
  void check_stage_count() const {
    if (counted_ != stages_) {
      throw std::logic_error(fmt::format("hls::pipeline '{}': the body has {} stage() calls but {} stages were declared",
                                         name_, counted_, stages_));
    }
  }

  block_base* owner_;
  std::string name_;
  int stages_;
  int counted_ = 0;
  std::vector<bit> valid_;
  std::unique_ptr<line_base> line_;
  bit pending_valid_{};
  bool enable_ = true;
  bool ran_ = false;
  int pipeline_id_ = 0;
  int first_valid_reg_ = 0;
  int barrier_depth_ = 0;
};

}  // namespace hls
