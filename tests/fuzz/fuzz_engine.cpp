// A small coverage-guided fuzzing engine with libFuzzer's interface and flags, for targets
// built with GCC under AddressSanitizer and UndefinedBehaviorSanitizer: a deterministic
// mutation loop over a seed corpus, keeping the inputs that reach new edges (coverage.cpp).
//
// libFuzzer itself needs clang's -fsanitize=fuzzer, and clang 14 does not compile the
// rasteriser's headers (capturing structured bindings, raster/serial_fill_unit.hpp); its
// runtime rejects GCC's trace-pc coverage. The targets keep libFuzzer's entry point, so
// they link with -fsanitize=fuzzer unchanged once the sources compile with clang.
//
//   fuzz_<target> [-runs=N] [-seed=S] [-max_len=B] [-timeout=SEC] [-artifact_prefix=P]
//                 [-corpus_out=DIR] [-print_new=1] [SEED_DIR_OR_FILE...]
//
// The seeds (built in, then the files) run first, then N mutated inputs. A finding (a
// sanitizer report, a signal, an abort, an escaped exception, tailor::fuzz::fail, a timeout)
// saves the input as P crash-<hash> and exits non-zero.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#if __has_include(<sanitizer/common_interface_defs.h>)
#include <sanitizer/common_interface_defs.h>
#define TAILOR_FUZZ_DEATH_CALLBACK 1
#endif

#include "tests/fuzz/coverage.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace fs = std::filesystem;

namespace tailor::fuzz {

namespace {

// ---- the input being run, for the handlers that save it ----
const std::string* current = nullptr;
std::string artifact_prefix = "./";
const char* current_kind = "crash";
std::map<std::string, long long, std::less<>> outcomes;

// Async-signal-safe: FNV-1a of the input names the artifact; only open/write/close.
void save_current(const char* kind) {
  static bool saved = false;
  if (saved || current == nullptr) return;
  saved = true;
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : *current) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char path[4096];
  std::size_t n = 0;
  auto put = [&](const char* s) {
    while (*s && n + 1 < sizeof path) path[n++] = *s++;
  };
  put(artifact_prefix.c_str());
  put(kind);
  put("-");
  for (int i = 60; i >= 0; i -= 4) path[n++] = "0123456789abcdef"[(h >> i) & 15];
  path[n] = 0;
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    std::size_t off = 0;
    while (off < current->size()) {
      const auto w = ::write(fd, current->data() + off, current->size() - off);
      if (w <= 0) break;
      off += static_cast<std::size_t>(w);
    }
    ::close(fd);
  }
  auto say = [](const char* s) { [[maybe_unused]] auto r = ::write(2, s, std::strlen(s)); };
  say("\nfuzz: FINDING (");
  say(kind);
  say("): the input is saved as ");
  say(path);
  say("\n");
}

void on_signal(int sig) {
  save_current(sig == SIGALRM ? "timeout" : current_kind);
  if (sig == SIGALRM) {
    static const char m[] = "fuzz: the input ran past -timeout\n";
    [[maybe_unused]] auto r = ::write(2, m, sizeof m - 1);
    ::_exit(70);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

#ifdef TAILOR_FUZZ_DEATH_CALLBACK
void on_sanitizer_death() { save_current("crash"); }
#endif

// ---- deterministic choices ----
struct rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool one_in(std::size_t n) { return below(n) == 0; }
};

bool is_text(const std::string& s) {
  if (s.empty()) return false;
  const auto printable = std::count_if(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= 32 && u < 127) || c == '\n' || c == '\t' || c == '\r';
  });
  return printable * 10 >= static_cast<long>(s.size()) * 9;
}

// Numbers at the edges of the formats' ranges and of the machine's.
const std::array<const char*, 26> interesting_numbers{
    "0",     "-0",    "1",          "-1",          "2",     "3",          "0.5",         "-0.5",   "255",
    "256",   "65535", "65536",      "2147483647",  "2147483648", "-2147483649", "4294967296", "1e6",
    "1e9",   "1e308", "-1e308",     "1e-308",      "1e400", "nan",       "inf",         "99999999999999999999", "-7"};

class mutator {
 public:
  mutator(std::uint64_t seed, std::size_t max_len) : r_{seed}, max_len_(max_len) {}

  void learn(const std::string& seed) {
    if (!is_text(seed)) return;
    std::istringstream in(seed);
    for (std::string t; in >> t;) {
      if (t.size() <= 32 && dictionary_.size() < 2000) dictionary_.insert(t);
    }
    words_.assign(dictionary_.begin(), dictionary_.end());
  }

  std::string mutate(const std::string& parent, const std::vector<std::string>& corpus) {
    std::string s = parent;
    // Text formats reject most inputs with two changes or more: fewer stacked changes keep
    // more of them parsing, so that what comes after the parser is reached too.
    const std::size_t stack = 1 + r_.below(is_text(parent) ? 2 : 4);
    for (std::size_t i = 0; i < stack; ++i) one(s, corpus);
    if (s.size() > max_len_) s.resize(max_len_);
    return s;
  }

 private:
  void one(std::string& s, const std::vector<std::string>& corpus) {
    const bool text = is_text(s);
    switch (r_.below(text ? 12 : 8)) {
      case 0:  // flip a bit
        if (!s.empty()) s[r_.below(s.size())] ^= static_cast<char>(1 << r_.below(8));
        break;
      case 1: {  // a byte at an edge, or any
        static const unsigned char edges[] = {0, 1, 0x7f, 0x80, 0xff, '\n', ' ', '0', '9', '-', '.', 'e'};
        if (!s.empty()) s[r_.below(s.size())] = static_cast<char>(r_.one_in(2) ? edges[r_.below(sizeof edges)] : r_.below(256));
        break;
      }
      case 2:  // erase a range
        if (!s.empty()) {
          const std::size_t at = r_.below(s.size());
          s.erase(at, 1 + r_.below(std::min<std::size_t>(16, s.size() - at)));
        }
        break;
      case 3: {  // insert random bytes
        std::string b(1 + r_.below(8), '\0');
        for (auto& c : b) c = static_cast<char>(r_.below(256));
        s.insert(r_.below(s.size() + 1), b);
        break;
      }
      case 4:  // copy a range elsewhere
        if (!s.empty()) {
          const std::size_t from = r_.below(s.size()), len = 1 + r_.below(std::min<std::size_t>(64, s.size() - from));
          s.insert(r_.below(s.size() + 1), s.substr(from, len));
        }
        break;
      case 5: {  // splice with another input
        const std::string& o = corpus[r_.below(corpus.size())];
        const std::size_t cut = r_.below(s.size() + 1), from = r_.below(o.size() + 1);
        s = s.substr(0, cut) + o.substr(from);
        break;
      }
      case 6:  // a 16-bit little-endian value at an edge (the link's words and counts)
        if (s.size() >= 2) {
          static const std::uint16_t v[] = {0, 1, 2, 0x3fff, 0x4000, 0x7fff, 0x8000, 0xffff, 0xfffe, 16383, 16384};
          const std::size_t at = r_.below(s.size() - 1);
          const auto x = v[r_.below(std::size(v))];
          s[at] = static_cast<char>(x & 0xff);
          s[at + 1] = static_cast<char>(x >> 8);
        }
        break;
      case 7:  // a byte of the input repeated
        if (!s.empty()) s.insert(r_.below(s.size() + 1), 1 + r_.below(32), s[r_.below(s.size())]);
        break;
      case 8:  // a word of the seeds
        if (!words_.empty()) s.insert(r_.below(s.size() + 1), " " + words_[r_.below(words_.size())] + " ");
        break;
      case 9:  // a number at an edge in place of one of the input's
        replace_number(s);
        break;
      case 10:  // a line duplicated, dropped or taken from another input
      case 11:
        line_op(s, corpus);
        break;
    }
  }

  void replace_number(std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> numbers;
    for (std::size_t i = 0; i < s.size();) {
      const auto is_num = [&](char c) { return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e'; };
      if (!is_num(s[i])) { ++i; continue; }
      std::size_t j = i;
      bool digit = false;
      while (j < s.size() && is_num(s[j])) digit |= s[j] >= '0' && s[j] <= '9', ++j;
      if (digit) numbers.emplace_back(i, j - i);
      i = j;
    }
    // An edge of a range, a small integer, or a small decimal (valid for most options).
    const std::size_t kind = r_.below(3);
    const std::string value = kind == 0   ? interesting_numbers[r_.below(interesting_numbers.size())]
                              : kind == 1 ? std::to_string(static_cast<long long>(r_.below(201)) - 100)
                                          : fmt::format("{:.3g}", static_cast<double>(r_.below(20001)) / 100.0 - 100.0);
    if (numbers.empty()) {
      s.insert(r_.below(s.size() + 1), " " + value + " ");
      return;
    }
    const auto [at, len] = numbers[r_.below(numbers.size())];
    s.replace(at, len, value);
  }

  void line_op(std::string& s, const std::vector<std::string>& corpus) {
    auto lines_of = [](const std::string& t) {
      std::vector<std::string> out;
      std::size_t i = 0;
      while (i <= t.size()) {
        const auto e = t.find('\n', i);
        if (e == std::string::npos) {
          if (i < t.size()) out.push_back(t.substr(i));
          break;
        }
        out.push_back(t.substr(i, e - i + 1));
        i = e + 1;
      }
      return out;
    };
    auto lines = lines_of(s);
    const auto other = lines_of(corpus[r_.below(corpus.size())]);
    const std::size_t at = r_.below(lines.size() + 1);
    switch (r_.below(3)) {
      case 0:
        if (!lines.empty()) lines.insert(lines.begin() + static_cast<long>(at % lines.size()), lines[at % lines.size()]);
        break;
      case 1:
        if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(at % lines.size()));
        break;
      default:
        if (!other.empty()) lines.insert(lines.begin() + static_cast<long>(at), other[r_.below(other.size())]);
        break;
    }
    s.clear();
    for (auto& l : lines) s += l.empty() || l.back() == '\n' ? l : l + "\n";
  }

  rng r_;
  std::size_t max_len_;
  std::set<std::string> dictionary_;
  std::vector<std::string> words_;
};

// AFL's hit-count classes: an edge taken 1, 2, 3, 4-7, 8-15, 16-31, 32-127 or 128+ times.
std::uint8_t hit_class(std::uint8_t n) {
  if (n == 0) return 0;
  if (n <= 3) return static_cast<std::uint8_t>(1u << (n - 1));
  if (n <= 7) return 8;
  if (n <= 15) return 16;
  if (n <= 31) return 32;
  if (n <= 127) return 64;
  return 128;
}

struct options {
  long long runs = 1000;
  std::uint64_t seed = 1;
  std::size_t max_len = 4096;
  int timeout = 20;
  std::string corpus_out;
  bool print_new = false;
  std::vector<std::string> inputs;
};

options parse(int argc, char** argv) {
  options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> const char* {
      const std::string f = std::string("-") + flag + "=";
      return a.rfind(f, 0) == 0 ? a.c_str() + f.size() : nullptr;
    };
    if (auto v = value("runs")) o.runs = std::stoll(v);
    else if (auto v2 = value("seed")) o.seed = std::stoull(v2);
    else if (auto v3 = value("max_len")) o.max_len = std::stoull(v3);
    else if (auto v4 = value("timeout")) o.timeout = std::stoi(v4);
    else if (auto v5 = value("artifact_prefix")) artifact_prefix = v5;
    else if (auto v6 = value("corpus_out")) o.corpus_out = v6;
    else if (auto v7 = value("print_new")) o.print_new = std::string(v7) != "0";
    else if (a.rfind("-", 0) == 0) throw std::invalid_argument("unknown flag " + a);
    else o.inputs.push_back(a);
  }
  return o;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shown(const std::string& s, std::size_t max = 160) {
  std::string out;
  for (const char c : s.substr(0, max)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (u >= 32 && u < 127) out += c;
    else out += fmt::format("\\x{:02x}", u);
  }
  return s.size() > max ? out + "..." : out;
}

}  // namespace

void note(std::string_view outcome) {
  auto it = outcomes.find(outcome);
  if (it == outcomes.end()) outcomes.emplace(std::string(outcome), 1);
  else ++it->second;
}

void fail(const std::string& message) {
  fmt::print(stderr, "\nfuzz: property broken: {}\n", message);
  current_kind = "property";
  std::abort();
}

}  // namespace tailor::fuzz

// UBSan's runtime is a library of its own beside ASan's and does not call ASan's death
// callback: it aborts instead, and the SIGABRT handler saves the input. The environment's
// UBSAN_OPTIONS still adds to these.
extern "C" const char* __ubsan_default_options() { return "abort_on_error=1:print_stacktrace=1"; }

int main(int argc, char** argv) {
  using namespace tailor::fuzz;
  using clock = std::chrono::steady_clock;
  options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "fuzz: {}\n", e.what());
    return 2;
  }
  const std::string name = fs::path(argv[0]).filename().string();
  ::signal(SIGABRT, on_signal);
  ::signal(SIGALRM, on_signal);
  ::signal(SIGFPE, on_signal);
#ifdef TAILOR_FUZZ_DEATH_CALLBACK
  __sanitizer_set_death_callback(on_sanitizer_death);
#endif

  std::vector<std::string> corpus;
  for (auto& s : builtin_seeds()) corpus.push_back(std::move(s));
  const std::size_t builtin = corpus.size();
  for (const auto& in : o.inputs) {
    if (fs::is_directory(in)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(in))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) corpus.push_back(read_file(f));
    } else {
      corpus.push_back(read_file(in));
    }
  }
  if (corpus.empty()) corpus.emplace_back();
  for (auto& s : corpus)
    if (s.size() > o.max_len) s.resize(o.max_len);

  std::vector<std::uint8_t> seen(edge_map_size, 0);
  long long edges = 0, executed = 0;
  double slowest = 0;
  std::string slowest_input;
  // Runs one input; true when it reached an edge, or an edge's hit class, not seen before.
  auto run = [&](const std::string& input) {
    current = &input;
    reset_edges();
    const auto t0 = clock::now();
    ::alarm(static_cast<unsigned>(o.timeout));
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    } catch (const std::exception& e) {
      fmt::print(stderr, "\nfuzz: an exception escaped the target: {}\n", e.what());
      save_current("exception");
      std::exit(1);
    } catch (...) {
      fmt::print(stderr, "\nfuzz: an exception of unknown type escaped the target\n");
      save_current("exception");
      std::exit(1);
    }
    ::alarm(0);
    const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
    if (seconds > slowest) slowest = seconds, slowest_input = input;
    ++executed;
    bool fresh = false;
    for (std::size_t i = 0; i < edge_map_size; ++i) {
      const std::uint8_t c = hit_class(edge_counts[i]);
      if (c & ~seen[i]) {
        if (seen[i] == 0) ++edges;
        seen[i] |= c;
        fresh = true;
      }
    }
    current = nullptr;
    return fresh;
  };

  mutator m(o.seed, o.max_len);
  for (const auto& s : corpus) m.learn(s);
  const auto start = clock::now();
  fmt::print(stderr, "{}: {} seeds ({} built in), then {} mutated inputs (seed {}, at most {} bytes)\n", name,
             corpus.size(), builtin, o.runs, o.seed, o.max_len);
  for (const auto& s : corpus) run(s);
  const std::size_t seed_count = corpus.size();
  fmt::print(stderr, "{}: seeds reach {} edges\n", name, edges);
  if (!o.corpus_out.empty()) fs::create_directories(o.corpus_out);
  rng pick{o.seed ^ 0x5eed};
  long long added = 0;
  for (long long i = 1; i <= o.runs; ++i) {
    // Half the parents are seeds: most inputs kept for new edges are rejected ones (each
    // error path is new code), and a well-formed parent is what reaches past the parser.
    const std::size_t parent = pick.one_in(2) ? pick.below(seed_count) : pick.below(corpus.size());
    const std::string child = m.mutate(corpus[parent], corpus);
    if (run(child)) {
      ++added;
      corpus.push_back(child);
      if (o.print_new) fmt::print(stderr, "#{} NEW edges {} corpus {}: {}\n", i, edges, corpus.size(), shown(child, 100));
      if (!o.corpus_out.empty()) {
        std::ofstream(fs::path(o.corpus_out) / fmt::format("{}-{:06}", name, corpus.size()), std::ios::binary) << child;
      }
    }
    if ((i & (i - 1)) == 0 && i >= 256) {
      const double t = std::chrono::duration<double>(clock::now() - start).count();
      fmt::print(stderr, "#{} edges {} corpus {} ({:.0f} inputs/s)\n", i, edges, corpus.size(), executed / t);
    }
  }
  const double t = std::chrono::duration<double>(clock::now() - start).count();
  fmt::print("{}: {} inputs ({} seeds, {} mutated) in {:.1f} s, {:.0f} inputs/s; {} edges; {} inputs kept for new edges\n",
             name, executed, executed - o.runs, o.runs, t, executed / std::max(t, 1e-9), edges, added);
  // An input may note several outcomes (one per stage it reached): shares of all inputs.
  for (const auto& [k, n] : outcomes) fmt::print("  {:>8}  {:5.1f}%  {}\n", n, 100.0 * n / std::max(executed, 1LL), k);
  fmt::print("  slowest input {:.3f} s: {}\n", slowest, shown(slowest_input, 80));
  fmt::print("{}: no finding\n", name);
  return 0;
}
