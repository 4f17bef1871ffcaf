// The driver that the normal (g++) build links to each fuzz harness instead
// of libFuzzer: it feeds LLVMFuzzerTestOneInput every seed file of the
// directories and files given, then a fixed number of deterministic
// mutations of them (bit flips, byte edits, duplicated, deleted or spliced
// ranges, long digit runs), so that the test suite exercises every harness
// without clang.  The real coverage-guided fuzzing is `make fuzz`.
//
//   fuzz_<harness> [--mutations N] [--seed S] [--crash-dir DIR] PATH...
//
// A harness reports a finding by aborting (an uncaught exception, a failed
// property, a sanitizer report).  Before dying, the driver names the input
// and, for a mutation, writes it to DIR/<harness>-crash-<k> so that it can be
// replayed: `fuzz_<harness> DIR/<harness>-crash-<k>`.  Exit status 0 when
// every input passed, 2 for bad usage or no seed input at all (never a
// silent pass).

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));
// Present when the driver runs under AddressSanitizer (GCC and clang): called
// before a sanitizer ends the process.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace {

namespace fs = std::filesystem;

// What is running now, for the death report (set before each input).
std::string g_label;         // "seed corpus/x/a.txt" or "mutation 17 of corpus/x/a.txt"
std::string g_crash_path;    // where a mutated input is saved; empty for a seed file
std::vector<uint8_t> g_input;
bool g_reported = false;

void write_all(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t w = ::write(fd, c, n);
    if (w <= 0) return;
    c += w;
    n -= static_cast<size_t>(w);
  }
}

// Async-signal-safe enough: only write(2) and open(2) on prepared strings.
void report_death() {
  if (g_reported) return;
  g_reported = true;
  const char head[] = "\nfuzz replay: FINDING while running ";
  write_all(2, head, sizeof head - 1);
  write_all(2, g_label.data(), g_label.size());
  if (!g_crash_path.empty()) {
    const int fd = ::open(g_crash_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      write_all(fd, g_input.data(), g_input.size());
      ::close(fd);
      const char saved[] = "\nfuzz replay: input saved to ";
      write_all(2, saved, sizeof saved - 1);
      write_all(2, g_crash_path.data(), g_crash_path.size());
    }
  }
  write_all(2, "\n", 1);
}

void on_signal(int sig) {
  report_death();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void on_terminate() {
  report_death();
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      std::fprintf(stderr, "fuzz replay: uncaught exception: %s\n", x.what());
    } catch (...) {
      std::fprintf(stderr, "fuzz replay: uncaught exception of unknown type\n");
    }
  }
  std::abort();
}

bool read_file(const fs::path& p, std::vector<uint8_t>& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

// A deterministic generator (std::mt19937_64 is specified exactly; the
// standard distributions are not, so they are not used).
struct Gen {
  std::mt19937_64 e;
  explicit Gen(uint64_t seed) : e(seed) {}
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(e() % n); }
};

// Bytes that matter to the grammars fuzzed here.
const char kSpecial[] = "0123456789-/,.:;=[]{}\"\\ \n\t#+eE";

void mutate_once(std::vector<uint8_t>& d, const std::vector<std::vector<uint8_t>>& seeds, Gen& g) {
  switch (g.below(8)) {
    case 0:  // flip one bit
      if (!d.empty()) d[g.below(d.size())] ^= static_cast<uint8_t>(1u << g.below(8));
      break;
    case 1:  // overwrite one byte with a special one
      if (!d.empty()) d[g.below(d.size())] = static_cast<uint8_t>(kSpecial[g.below(sizeof kSpecial - 1)]);
      break;
    case 2:  // insert a special byte
      d.insert(d.begin() + static_cast<std::ptrdiff_t>(g.below(d.size() + 1)),
               static_cast<uint8_t>(kSpecial[g.below(sizeof kSpecial - 1)]));
      break;
    case 3: {  // delete a range
      if (d.empty()) break;
      const size_t at = g.below(d.size());
      const size_t n = 1 + g.below(std::min<size_t>(16, d.size() - at));
      d.erase(d.begin() + static_cast<std::ptrdiff_t>(at), d.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 4: {  // duplicate a range
      if (d.empty()) break;
      const size_t at = g.below(d.size());
      const size_t n = 1 + g.below(std::min<size_t>(64, d.size() - at));
      const std::vector<uint8_t> piece(d.begin() + static_cast<std::ptrdiff_t>(at),
                                       d.begin() + static_cast<std::ptrdiff_t>(at + n));
      d.insert(d.begin() + static_cast<std::ptrdiff_t>(g.below(d.size() + 1)), piece.begin(), piece.end());
      break;
    }
    case 5: {  // splice in a range of another seed
      const std::vector<uint8_t>& o = seeds[g.below(seeds.size())];
      if (o.empty()) break;
      const size_t at = g.below(o.size());
      const size_t n = 1 + g.below(std::min<size_t>(64, o.size() - at));
      d.insert(d.begin() + static_cast<std::ptrdiff_t>(g.below(d.size() + 1)),
               o.begin() + static_cast<std::ptrdiff_t>(at), o.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 6: {  // a long run of digits (huge numerators, denominators, counts)
      const size_t n = 1 + g.below(2) * 40 + g.below(40);
      std::vector<uint8_t> run(n);
      for (uint8_t& c : run) c = static_cast<uint8_t>('0' + g.below(10));
      d.insert(d.begin() + static_cast<std::ptrdiff_t>(g.below(d.size() + 1)), run.begin(), run.end());
      break;
    }
    default:  // truncate
      if (!d.empty()) d.resize(g.below(d.size()));
      break;
  }
}

// Runs one input from a heap buffer of exactly its size (as libFuzzer does),
// so that AddressSanitizer sees a read past its end.
void run_one() {
  std::unique_ptr<uint8_t[]> buf(new uint8_t[g_input.size() + (g_input.empty() ? 1 : 0)]);
  std::copy(g_input.begin(), g_input.end(), buf.get());
  LLVMFuzzerTestOneInput(buf.get(), g_input.size());
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--mutations N] [--seed S] [--crash-dir DIR] PATH...\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);
  const std::string harness = fs::path(argv[0]).filename().string();
  long mutations = 0;
  uint64_t seed = 1;
  fs::path crash_dir = ".";
  std::vector<fs::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--mutations" || a == "--seed" || a == "--crash-dir") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--crash-dir") {
        crash_dir = v;
        continue;
      }
      char* end = nullptr;
      const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0') return usage(argv[0]);
      if (a == "--mutations") mutations = static_cast<long>(n); else seed = n;
    } else if (a.rfind("-", 0) == 0) {
      return usage(argv[0]);
    } else {
      paths.emplace_back(a);
    }
  }
  if (paths.empty()) return usage(argv[0]);

  // Seed inputs: files given, and the regular files of directories given
  // (sorted, so that mutation k is the same on every machine).
  std::vector<fs::path> files;
  for (const fs::path& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> here;
      for (const fs::directory_entry& e : fs::directory_iterator(p, ec)) {
        if (e.is_regular_file()) here.push_back(e.path());
      }
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "%s: no such file or directory: %s\n", harness.c_str(), p.c_str());
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "%s: no seed input in the paths given\n", harness.c_str());
    return 2;
  }

  std::set_terminate(on_terminate);
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, on_signal);
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(report_death);

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<uint8_t>> seeds;
  for (const fs::path& f : files) {
    std::vector<uint8_t> d;
    if (!read_file(f, d)) {
      std::fprintf(stderr, "%s: cannot read %s\n", harness.c_str(), f.c_str());
      return 2;
    }
    g_label = "seed " + f.string();
    g_crash_path.clear();
    g_input = d;
    run_one();
    seeds.push_back(std::move(d));
  }

  Gen g(seed);
  for (long k = 0; k < mutations; ++k) {
    const size_t from = g.below(seeds.size());
    std::vector<uint8_t> d = seeds[from];
    const size_t edits = 1 + g.below(4);
    for (size_t e = 0; e < edits; ++e) mutate_once(d, seeds, g);
    g_label = "mutation " + std::to_string(k) + " (seed " + std::to_string(seed) + ") of " + files[from].string();
    g_crash_path = (crash_dir / (harness + "-crash-" + std::to_string(k))).string();
    g_input = std::move(d);
    run_one();
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu seed inputs and %ld mutations (seed %llu) passed in %.2f s\n", harness.c_str(),
              files.size(), mutations, static_cast<unsigned long long>(seed), secs);
  return 0;
}
