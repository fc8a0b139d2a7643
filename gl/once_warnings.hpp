// Warnings of the GL front end ("tailor gl: ..."), each printed at most once for the life of
// the set that keeps them (a context's, the driver's, a board link's).
#pragma once

#include <iostream>
#include <set>
#include <string>

namespace tailor::gl {

class once_warnings {
 public:
  void warn(const std::string& what) {
    if (said_.insert(what).second) std::cerr << "tailor gl: " << what << "\n";
  }

 private:
  std::set<std::string> said_;
};

}  // namespace tailor::gl
