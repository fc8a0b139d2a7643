// The state GL's queries read: capabilities by enum and glGet's values by name.
#pragma once

#include <vector>

#include "gl/context.hpp"

namespace tailor::gl {

// The flag glEnable(cap) sets, or null for a capability outside the subset.
bool* capability(gl_state& s, GLenum cap);

// glGet's values for `pname`; `colour` is set for colour values (converted to integers as GL
// converts colours). False for a name outside the subset (GL_INVALID_ENUM).
bool state_values(context& c, GLenum pname, std::vector<double>& values, bool& colour);

}  // namespace tailor::gl
