// The infrared configuration's main program, as a function: tailor-ir and tailor-render call it.
#pragma once

namespace tailor::ir {

int ir_main(int argc, char** argv);

}  // namespace tailor::ir
