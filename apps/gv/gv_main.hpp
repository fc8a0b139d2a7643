// The geometric-visualisation configuration's main program, as a function: tailor-gv and
// tailor-render call it.
#pragma once

namespace tailor::gv {

int gv_main(int argc, char** argv);

}  // namespace tailor::gv
