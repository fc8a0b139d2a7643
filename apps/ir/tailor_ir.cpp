// tailor-ir: the infrared configuration's main program (docs/ir-model.md); tailor-render
// --config ir is the same program.
#include "apps/ir/ir_main.hpp"

int main(int argc, char** argv) { return tailor::ir::ir_main(argc, argv); }
