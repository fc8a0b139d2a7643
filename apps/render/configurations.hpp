// The registered configurations of the main program: each one's name, its pipeline, what it
// is, and its main (the job's own options). tailor-render picks one by name or by the scene.
#pragma once

#include <string>
#include <vector>

#include "host/scene.hpp"

namespace tailor::render {

struct registered_configuration {
  std::string name;                 // raster/config.hpp's preset name
  host::pipeline_kind pipeline;     // the scenes it renders (docs/scene.md, `pipeline`)
  std::string purpose;
  std::string program;              // the program's own name for it, if it has one
  int (*main)(int argc, char** argv);
};

const std::vector<registered_configuration>& configurations();

}  // namespace tailor::render
