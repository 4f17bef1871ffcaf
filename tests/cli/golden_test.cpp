// The golden corpus (tests/golden/cases.txt): searches, certificates, verify
// and simulate outputs that must stay byte-identical.  A refactoring of the
// engine is checked against it; a change of behaviour that is meant records
// the corpus anew (ASCAT_GOLDEN_RECORD=1) and shows up in `git diff`.
#include "tests/support/subprocess.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using OrderedJson = nlohmann::ordered_json;
using namespace ascat::testing;

const fs::path kGolden = fs::path(ASCAT_SOURCE_DIR) / "tests" / "golden";

struct Case {
  std::string name;
  std::string arguments;
  /// Output files whose expected content is a file of the repository
  /// (a fixture of tests/data/), kept once: written file -> source path.
  std::vector<std::pair<std::string, std::string>> shared;
};

// gtest prints a parameter of a failed test: its name says which case.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<Case> load_cases() {
  std::ifstream in(kGolden / "cases.txt");
  std::vector<Case> cases;
  for (std::string line; std::getline(in, line);) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto bar = line.find('|');
    if (bar == std::string::npos) throw std::runtime_error("tests/golden/cases.txt: no '|' in: " + line);
    const auto bar2 = line.find('|', bar + 1);
    Case c{trim(line.substr(0, bar)), trim(line.substr(bar + 1, bar2 == std::string::npos ? bar2 : bar2 - bar - 1)), {}};
    if (bar2 != std::string::npos) {
      for (const std::string& w : words(line.substr(bar2 + 1))) {
        const auto eq = w.find('=');
        if (eq == std::string::npos) throw std::runtime_error("tests/golden/cases.txt: expected FILE=PATH, not " + w);
        c.shared.emplace_back(w.substr(0, eq), w.substr(eq + 1));
      }
    }
    cases.push_back(c);
  }
  return cases;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

/// The output without what measures this run (seconds, memory, threads) rather
/// than what it computed.  A JSON report loses those fields; a text report
/// has its `seconds:` line and the strategy's total seconds blanked.
std::string comparable(const std::string& out) {
  // Ordered: the report's key order is part of its bytes.
  const OrderedJson j = OrderedJson::parse(out, nullptr, false);
  if (j.is_object()) {
    OrderedJson k = j;
    for (const char* f : {"seconds", "seconds_all_runs", "peak_memory_bytes", "threads"}) k.erase(f);
    if (k.contains("strategy") && k["strategy"].is_object()) k["strategy"].erase("seconds_all_searches");
    return k.dump(2) + "\n";
  }
  std::string t = std::regex_replace(out, std::regex("(^|\n)seconds: [^\n]*"), "$1seconds: (not compared)");
  return std::regex_replace(t, std::regex("[0-9.]+ s in all"), "(not compared) s in all");
}

void write_file(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

/// The files under `dir`, by their path relative to it, sorted, and the
/// shared ones of `c` (which are not under the expected directory).
std::vector<std::string> files_under(const fs::path& dir, const Case& c) {
  std::vector<std::string> v;
  if (fs::exists(dir)) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.is_regular_file()) v.push_back(fs::relative(e.path(), dir).string());
    }
  }
  for (const auto& [file, source] : c.shared) {
    if (std::find(v.begin(), v.end(), file) == v.end()) v.push_back(file);
  }
  std::sort(v.begin(), v.end());
  return v;
}

/// Where the expected content of the output file `f` of case `c` is.
fs::path expected_file(const Case& c, const std::string& f) {
  for (const auto& [file, source] : c.shared) {
    if (file == f) return fs::path(ASCAT_SOURCE_DIR) / source;
  }
  return kGolden / c.name / "files" / f;
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, OutputsAreUnchanged) {
  const Case& c = GetParam();
  const fs::path dir = temp_dir() / ("golden-" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string args = replace_all(c.arguments, "{dir}", dir.string());
  args = replace_all(args, "{src}", ASCAT_SOURCE_DIR);
  const RunResult r = run_ascat(words(args), RunOptions{300});
  ASSERT_GE(r.status, 0) << c.name << ": killed or timed out\n" << r.err;

  const std::string status = std::to_string(r.status) + "\n";
  // The report names the files it wrote: their directory is this run's.
  const std::string out = comparable(replace_all(r.out, dir.string(), "{dir}"));
  const fs::path expected = kGolden / c.name;
  if (std::getenv("ASCAT_GOLDEN_RECORD") != nullptr) {
    fs::remove_all(expected);
    write_file(expected / "status", status);
    write_file(expected / "stdout", out);
    if (r.status != 0) write_file(expected / "stderr", r.err);
    for (const std::string& f : files_under(dir, c)) {
      // A shared file is a fixture of its own; it is compared, never rewritten.
      if (expected_file(c, f).string().rfind(expected.string(), 0) == 0) write_file(expected_file(c, f), slurp((dir / f).string()));
    }
    return;
  }
  ASSERT_TRUE(fs::exists(expected / "status")) << "no golden outputs for " << c.name
                                               << " (record them: ASCAT_GOLDEN_RECORD=1)";
  EXPECT_EQ(status, slurp((expected / "status").string())) << r.err;
  EXPECT_EQ(out, slurp((expected / "stdout").string()));
  if (r.status != 0) {
    EXPECT_EQ(r.err, slurp((expected / "stderr").string()));
  }
  const std::vector<std::string> written = files_under(dir, c);
  EXPECT_EQ(written, files_under(expected / "files", c));
  for (const std::string& f : written) {
    EXPECT_EQ(slurp((dir / f).string()), slurp(expected_file(c, f).string())) << "file " << f;
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Golden, ::testing::ValuesIn(load_cases()), case_name);

}  // namespace
