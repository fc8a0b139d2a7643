// rle-gen: this project's own generator, with tailor-gen's options over this project's blocks.
#include "gen/main.hpp"
#include "rle_encoder.hpp"

int main(int argc, char** argv) {
  hls::registry blocks;
  blocks.add({"rle_encoder",
              "run-length encoder on valid/ready streams: bytes in, (byte, count, last) runs out",
              "rle_encoder.hpp",
              {{"max_count", "longest run", 255, {}, 2, 255}},
              [](const hls::param_values& p) { return hls::trace<rle::encoder>(static_cast<int>(p.at("max_count"))); },
              {}});
  return tailor::gen::main(argc, argv, blocks, {.name = "rle-gen", .about = "emit Verilog of the RLE example's blocks"});
}
