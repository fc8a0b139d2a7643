// The current context and the context's diagnostics.
#include "gl/context.hpp"

#include <iostream>

namespace tailor::gl {

namespace {
thread_local context* current_context = nullptr;
}

context* current() { return current_context; }
void make_current(context* c) { current_context = c; }

context* outside_begin() {
  context* c = current_context;
  if (c != nullptr && c->in_begin) {
    c->error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return c;
}


}  // namespace tailor::gl
