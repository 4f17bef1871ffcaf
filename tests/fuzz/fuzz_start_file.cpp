// Fuzz harness: start configuration files, through what `--start FILE`
// runs: make_start() on a file path (engine/io/start.hpp), which reads the file
// with read_configuration_file() (engine/io/json_io.hpp) and checks it against
// the model, once in the plane and once on the line.  The input is written
// to a private temporary file first, so that the whole path is exercised,
// reading included.  Properties checked:
//  - every rejection is an InputError with a short one-line message;
//  - an accepted configuration has at least one robot, fits the model of
//    the line when it was accepted there (every y is 0), and survives
//    to_json / configuration_from_json unchanged.
// Inputs over 16 KiB are skipped (their work only grows with their size).
#include "engine/io/json_io.hpp"
#include "engine/io/start.hpp"
#include "tests/fuzz/harness.hpp"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

using namespace ascat;

namespace {

const std::string& temp_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/ascat-fuzz-start-" +
                    std::to_string(::getpid()) + ".json";
    return p;
  }();
  return path;
}

void write_input(const std::string& text) {
  std::ofstream out(temp_path(), std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  FUZZ_CHECK(out.good(), "cannot write the temporary file %s", temp_path().c_str());
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_path().c_str()); }
} remove_at_exit;

void check_accepted(const Configuration& c, int dimension) {
  FUZZ_CHECK(!c.empty(), "an accepted start file without robots");
  for (const Robot& r : c) {
    if (dimension == 1) FUZZ_CHECK(r.l.y == 0 && r.d.y == 0, "a robot off the line accepted in dimension 1");
  }
  Configuration back;
  try {
    back = configuration_from_json(to_json(c), "again");
  } catch (const InputError& e) {
    FUZZ_CHECK(false, "an accepted configuration does not read back: %s", e.what());
  }
  FUZZ_CHECK(back == c, "an accepted configuration changes through JSON");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  write_input(fuzz::text_of(data, size));
  for (int dimension : {2, 1}) {
    Model model;
    model.dimension = dimension;
    Rng rng(1);
    try {
      check_accepted(make_start(temp_path(), 0, model, rng), dimension);
    } catch (const InputError& e) {
      fuzz::check_rejection(e);
    }
  }
  return 0;
}
