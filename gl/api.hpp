// What the GL entry points share: finding the current context, recording commands into a
// display list, and keeping C++ exceptions inside the library.
#pragma once

#include <exception>

#include "gl/context.hpp"

namespace tailor::gl {

// Runs f, and turns an exception (the board refused a frame, memory ran out) into a message
// and GL_OUT_OF_MEMORY: nothing may unwind into the caller's C code.
template <class F>
void guarded(context& c, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    c.warn_once(e.what());
    c.error(GL_OUT_OF_MEMORY);
  }
}

}  // namespace tailor::gl

// The current context as `c`, or return (with `result`) when there is none or when called
// between glBegin and glEnd (GL_INVALID_OPERATION).
#define TAILOR_GL_CONTEXT(...)                       \
  auto* c = ::tailor::gl::outside_begin();           \
  if (c == nullptr) return __VA_ARGS__

// A command that a display list holds: run now, or recorded (body sees `c`, a context&).
// Outside glBegin/glEnd only.
#define TAILOR_GL_LISTED(...)                                                          \
  do {                                                                                 \
    auto* current_ = ::tailor::gl::current();                                          \
    if (current_ == nullptr) return;                                                   \
    current_->run([=](::tailor::gl::context& c) {                                      \
      if (c.in_begin) {                                                                \
        c.error(GL_INVALID_OPERATION);                                                 \
        return;                                                                        \
      }                                                                                \
      ::tailor::gl::guarded(c, [&] { __VA_ARGS__; });                                  \
    });                                                                                \
  } while (0)

// The same for the commands GL allows between glBegin and glEnd too.
#define TAILOR_GL_LISTED_ANYWHERE(...)                                                 \
  do {                                                                                 \
    auto* current_ = ::tailor::gl::current();                                          \
    if (current_ == nullptr) return;                                                   \
    current_->run([=](::tailor::gl::context& c) { ::tailor::gl::guarded(c, [&] { __VA_ARGS__; }); }); \
  } while (0)
