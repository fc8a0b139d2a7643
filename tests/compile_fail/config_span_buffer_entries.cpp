// Must not compile: a span buffer without its span database (no entries a line).
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] { auto k = r::ir_spec; k.db_entries = 0; return k; }();
int main() { return r::configured<bad>::width; }
