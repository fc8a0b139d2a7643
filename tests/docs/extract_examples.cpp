// Writes the examples of a Markdown file that follow a `<!-- doc-test -->` line to
// <dir>/example_<n>.cpp or .sh, one per fenced block, and prints their paths.
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: extract_examples <file.md> <out dir>\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "extract_examples: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::string line, lang, block;
  bool marked = false, inside = false;
  int count = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!inside) {
      if (line.find("<!-- doc-test -->") != std::string::npos) {
        marked = true;
      } else if (marked && line.rfind("```", 0) == 0) {
        lang = line.substr(3);
        if (lang != "cpp" && lang != "sh") {
          std::cerr << argv[1] << ":" << number << ": doc-test block must be cpp or sh\n";
          return 1;
        }
        inside = true;
        marked = false;
        block.clear();
      }
    } else if (line.rfind("```", 0) == 0) {
      const std::string path = std::string(argv[2]) + "/example_" + std::to_string(++count) + "." + lang;
      std::ofstream(path) << block;
      std::cout << path << "\n";
      inside = false;
    } else {
      block += line + "\n";
    }
  }
  if (count == 0) {
    std::cerr << argv[1] << ": no doc-test examples\n";
    return 1;
  }
  return 0;
}
