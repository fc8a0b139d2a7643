// tailor-gen: the generator command over every block of the project.
#include "tools/catalogue.hpp"
#include "tools/generator.hpp"

int main(int argc, char** argv) {
  hls::registry catalogue;
  tailor::register_all_blocks(catalogue);
  return tailor::run_generator(argc, argv, catalogue);
}
