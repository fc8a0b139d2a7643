// tailor-gv: the geometric-visualisation configuration's main program (docs/gv-model.md);
// tailor-render --config gv is the same program.
#include "apps/gv/gv_main.hpp"

int main(int argc, char** argv) { return tailor::gv::gv_main(argc, argv); }
