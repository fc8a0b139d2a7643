// The geometric-visualisation configurations' main program, as a function: tailor-gv and
// tailor-render call it.
#pragma once

namespace tailor::gv {

int gv_main(int argc, char** argv);
// The same program on the gv32 configuration (8 bits a channel, 24-bit depth).
int gv32_main(int argc, char** argv);

}  // namespace tailor::gv
