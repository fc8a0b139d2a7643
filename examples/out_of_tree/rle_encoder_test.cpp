// The encoder's values in the cycle model: runs, the count limit, packet ends, back-pressure.
#include <cstdio>
#include <string>
#include <vector>

#include "rle_encoder.hpp"

namespace {

struct decoded {
  int value, count;
  bool last;
  bool operator==(const decoded&) const = default;
};

// Sends `bytes` as one packet (the last byte with last set) into an encoder, taking its output
// only in cycles where `accept(cycle)` is true, and returns the runs it emitted.
template <class Accept>
std::vector<decoded> encode(const std::string& bytes, int max_count, Accept accept) {
  rle::encoder<hls::value_domain> e(max_count);
  std::vector<decoded> runs;
  std::size_t sent = 0;
  for (int reset = 0; reset < 2; ++reset) e.commit(true);
  for (int cycle = 0; cycle < 10 * static_cast<int>(bytes.size()) + 20; ++cycle) {
    const bool offer = sent < bytes.size();
    e.in.valid = hls::uint<1>(offer);
    e.in.data.byte = hls::uint<8>(offer ? static_cast<unsigned char>(bytes[sent]) : 0);
    e.in.data.last = hls::uint<1>(offer && sent + 1 == bytes.size());
    e.out.ready = hls::uint<1>(accept(cycle));
    e.tick();
    if (static_cast<bool>(e.in.fire())) ++sent;
    if (static_cast<bool>(e.out.fire())) {
      runs.push_back({static_cast<int>(e.out.data.byte.to_uint64()), static_cast<int>(e.out.data.count.to_uint64()),
                      e.out.data.last.to_uint64() == 1});
    }
    e.commit();
  }
  if (sent != bytes.size()) runs.push_back({-1, static_cast<int>(sent), false});  // not every byte was taken
  return runs;
}

int failures = 0;

void expect(const std::vector<decoded>& got, const std::vector<decoded>& want, const char* what) {
  if (got == want) return;
  ++failures;
  std::printf("FAIL %s:\n  got ", what);
  for (const auto& r : got) std::printf(" (%d x%d%s)", r.value, r.count, r.last ? " last" : "");
  std::printf("\n  want");
  for (const auto& r : want) std::printf(" (%d x%d%s)", r.value, r.count, r.last ? " last" : "");
  std::printf("\n");
}

}  // namespace

int main() {
  const auto always = [](int) { return true; };
  expect(encode("aaab", 255, always), {{'a', 3, false}, {'b', 1, true}}, "runs of a packet");
  expect(encode("z", 255, always), {{'z', 1, true}}, "a one-byte packet");
  expect(encode(std::string(7, 'x'), 3, always), {{'x', 3, false}, {'x', 3, false}, {'x', 1, true}},
         "runs split at max_count");
  expect(encode("aabbbc", 255, [](int cycle) { return cycle % 4 == 3; }),
         {{'a', 2, false}, {'b', 3, false}, {'c', 1, true}}, "back-pressure loses and repeats nothing");
  try {
    rle::encoder<hls::value_domain> bad(1);
    ++failures;
    std::printf("FAIL: max_count 1 was accepted\n");
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find("max_count must be in 2..255, got 1") == std::string::npos) ++failures;
  }
  std::printf("%s\n", failures ? "rle_encoder_test: FAILED" : "rle_encoder_test: all passed");
  return failures ? 1 : 0;
}
