// Fuzz harness: INI `--config` files, through what every subcommand runs:
// parse_command() with the options `--config FILE` (cli/common_options.hpp),
// then resolve_setup(), which reads the algorithm, its parameters (u
// sequences, outcome tables, ...), the model and `--start`.  The input is
// written to a private temporary file first, so that the whole path is
// exercised, reading included.  Properties checked:
//  - every rejection is an InputError with a short one-line message;
//  - an accepted setup is sane: an algorithm, 1 to 1000 robots, dimension 1
//    or 2, min-move >= 0, max-outcomes >= 1.
// A --start naming a file (a '/' or ".json") is not resolved: the file
// would be one of this machine's.  Inputs over 16 KiB are skipped.
#include "cli/common_options.hpp"
#include "tests/fuzz/harness.hpp"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

using namespace ascat;

namespace {

const std::string& temp_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/ascat-fuzz-config-" +
           std::to_string(::getpid()) + ".ini";
  }();
  return path;
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_path().c_str()); }
} remove_at_exit;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  {
    std::ofstream out(temp_path(), std::ios::binary | std::ios::trunc);
    out << fuzz::text_of(data, size);
    out.close();
    FUZZ_CHECK(out.good(), "cannot write the temporary file %s", temp_path().c_str());
  }
  namespace po = boost::program_options;
  po::options_description d("fuzz");
  cli::add_algorithm_options(d);
  cli::add_model_options(d);
  d.add_options()("start", po::value<std::string>(), "start configuration");
  po::variables_map vm;
  try {
    if (!cli::parse_command("fuzz", d, {"--config", temp_path()}, vm)) return 0;
    if (vm.count("start")) {
      const std::string start = vm["start"].as<std::string>();
      if (start.find('/') != std::string::npos || start.find(".json") != std::string::npos) return 0;
    }
    const cli::Setup s = cli::resolve_setup(vm);
    FUZZ_CHECK(s.algorithm != nullptr, "a setup without an algorithm");
    FUZZ_CHECK(s.robots >= 1 && s.robots <= 1000, "a setup with %d robots", s.robots);
    FUZZ_CHECK(s.model.dimension == 1 || s.model.dimension == 2, "dimension %d", s.model.dimension);
    FUZZ_CHECK(s.model.min_move >= 0, "a negative min-move");
    FUZZ_CHECK(s.expansion.max_outcomes >= 1, "max-outcomes 0");
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
  }
  return 0;
}
