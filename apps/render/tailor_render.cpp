// tailor-render: the one main program for every registered configuration. `--config NAME`
// picks one (`--list` lists them); without it, the pipeline statement of the first scene
// file given picks it (the built-in infrared fly-by when none is). The arguments that follow
// are the configuration's own (tailor-render --config gv --help), so tailor-ir and tailor-gv
// are this program under one name each.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "apps/render/configurations.hpp"
#include "host/scene.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: tailor-render [--config NAME] [the configuration's options and scenes ...]\n"
         "       tailor-render --list\n"
         "configurations:\n";
  for (const auto& c : tailor::render::configurations()) {
    out << "  " << c.name << "  " << c.purpose << (c.program.empty() ? "" : " (also " + c.program + ")") << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  using tailor::render::configurations;
  std::vector<char*> rest{argv[0]};
  std::string name;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      usage(std::cout);
      return 0;
    }
    if (a == "--config" || a.rfind("--config=", 0) == 0) {
      if (a == "--config") {
        if (i + 1 >= argc) {
          std::cerr << "tailor-render: --config needs a configuration's name\n";
          usage(std::cerr);
          return 2;
        }
        name = argv[++i];
      } else {
        name = a.substr(std::strlen("--config="));
      }
      continue;
    }
    rest.push_back(argv[i]);
  }
  if (name.empty()) {
    // The first argument naming a scene file decides.
    for (std::size_t i = 1; i < rest.size() && name.empty(); ++i) {
      const std::string a = rest[i];
      if (a.size() > 6 && a.compare(a.size() - 6, 6, ".scene") == 0) {
        try {
          const auto kind = tailor::host::load_scene(a).pipeline;
          for (const auto& c : configurations()) {
            if (c.pipeline == kind && name.empty()) name = c.name;  // the first registered for the pipeline
          }
        } catch (const std::exception& e) {
          std::cerr << "tailor-render: " << e.what() << "\n";
          return 2;
        }
      }
    }
    if (name.empty()) name = configurations().front().name;
  }
  for (const auto& c : configurations()) {
    if (c.name == name) {
      rest.push_back(nullptr);
      return c.main(static_cast<int>(rest.size()) - 1, rest.data());
    }
  }
  std::cerr << "tailor-render: no configuration named '" << name << "'\n";
  usage(std::cerr);
  return 2;
}
