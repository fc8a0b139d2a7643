// Source names for traced values, and name scopes; both are no-ops in the value domain.
//
//   auto sum = hls::name(a + b, "sum");     // emitted as `wire ... sum = ...`
//   hls::scope s{"setup"};                  // names inside read setup_<name>
#pragma once

#include <string>

#include "hls/builder.hpp"
#include "hls/leaves.hpp"

namespace hls {

template <class T>
T name(T x, const std::string& n) {
  if constexpr (std::is_same_v<domain_of_t<T>, traced_domain>) {
    auto& b = net::builder::current();
    for_each_leaf(x, [&](auto& leaf, const std::string& suffix, const std::string&) {
      b.set_name(leaf.node(), n + suffix);
    });
  }
  return x;
}

class scope {
 public:
  explicit scope(const std::string& s) : b_(net::builder::active()) {
    if (b_) b_->push_scope(s);
  }
  ~scope() {
    if (b_) b_->pop_scope();
  }
  scope(const scope&) = delete;
  scope& operator=(const scope&) = delete;

 private:
  net::builder* b_;
};

}  // namespace hls
