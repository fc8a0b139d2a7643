// tailor-gen: the generator command over every block of the project.
#include "gen/main.hpp"
#include "tools/catalogue.hpp"

int main(int argc, char** argv) {
  hls::registry catalogue;
  tailor::register_all_blocks(catalogue);
  return tailor::gen::main(argc, argv, catalogue);
}
