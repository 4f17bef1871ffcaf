// `ascat search --dot / --export-prism / --export-drn` as a user runs them:
// option errors (exit 2, one line naming the option, no file written, and
// before the search), the report's lines and JSON fields, the files read
// back against the report's counts, byte-identical files from run to run,
// a truncated export that says so, the exports of a resumed search, and
// Graphviz reading every drawing written (also the golden corpus's).
#include "tests/support/export_reader.hpp"
#include "tests/support/subprocess.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace ascat::testing;

// A counterexample whose good end component is small enough for dot to
// lay out at once (12 states; alg1's with 3 robots has 294 and takes dot
// minutes).
const std::string kPeriodic = "search --u periodic:1,0;2,0 --robots 2 --quiet";
const std::string kAlt2 = "search --u alternating --robots 2 --quiet";
const std::string kTruncated = "search --u periodic:1,0;-1/2,1;-1/2,-1 --robots 3 --max-states 50 --quiet";

/// Graphviz's `dot -Tsvg` reads the file without a complaint (the test
/// fails when dot is missing: scripts/install-deps.sh installs graphviz).
void expect_dot_accepts(const std::string& file) {
  ASSERT_EQ(std::system("command -v dot > /dev/null 2>&1"), 0) << "Graphviz's dot is missing (Debian package graphviz)";
  const std::string svg = file + ".svg", err = file + ".err";
  const std::string cmd = "dot -Tsvg '" + file + "' -o '" + svg + "' 2> '" + err + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << file << ": " << slurp(err);
  EXPECT_EQ(slurp(err), "") << file;
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos) << file;
  fs::remove(svg);
  fs::remove(err);
}

/// A fresh directory for one test's files.
std::string fresh_dir(const std::string& name) {
  const fs::path d = temp_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

/// The command fails as a user error: status 2, one line on stderr that
/// names `option`, nothing on stdout, and no file in `dir`.
void expect_input_error(const std::string& cmd, const std::string& option, const std::string& dir) {
  const RunResult r = run_ascat(cmd);
  EXPECT_EQ(r.status, 2) << show(cmd, r);
  EXPECT_EQ(lines(r.err), 1u) << show(cmd, r);
  EXPECT_NE(r.err.find(option), std::string::npos) << show(cmd, r);
  EXPECT_TRUE(r.out.empty()) << show(cmd, r);
  EXPECT_TRUE(fs::is_empty(dir)) << cmd;
}

TEST(ExportCli, OptionErrorsNameTheOptionAndWriteNothing) {
  const std::string d = fresh_dir("errors");
  expect_input_error(kAlt2 + " --dot-all", "--dot-all", d);
  expect_input_error(kAlt2 + " --dot-configurations --export-drn " + d + "/g.drn", "--dot-configurations", d);
  expect_input_error(kAlt2 + " --dot " + d + "/g.dot --dot-max 10", "--dot-max", d);
  expect_input_error(kAlt2 + " --dot " + d + "/g.dot --dot-all --dot-max 0", "--dot-max", d);
  expect_input_error("search --u alternating --robots 2 --question safe-zone --start line --dot " + d + "/g.dot",
                     "--dot", d);
  expect_input_error(kAlt2 + " --export-prism " + d + "/", "--export-prism", d);
  expect_input_error(kAlt2 + " --export-prism " + d + "/g --export-drn " + d + "/g.tra", "--export-drn", d);
  expect_input_error(kAlt2 + " --dot " + d + "/g.dot --export-drn " + d + "/g.dot", "--dot", d);
}

// A prefix in a directory that does not exist is refused before the
// search: a search of a million states would otherwise be lost.
TEST(ExportCli, AMissingDirectoryIsRefusedBeforeTheSearch) {
  const std::string d = fresh_dir("missing");
  const std::string cmd = "search --u periodic:1,0;-1/2,1;-1/2,-1 --robots 3 --max-states 20000000 --quiet --export-prism " +
                          d + "/no/such/dir/game --export-drn " + d + "/g.drn";
  const RunResult r = run_ascat(cmd, RunOptions{10});
  EXPECT_EQ(r.status, 2) << show(cmd, r);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--export-prism"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no/such/dir/game.tra"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 5.0);
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(ExportCli, WithoutAGoodEndComponentNoDrawingIsWrittenAndTheReportSaysWhy) {
  const std::string d = fresh_dir("nogood");
  const std::string dot = d + "/g.dot";
  RunResult r = run_ascat(kAlt2 + " --dot " + dot);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\ndot: " + dot + ": not written: no good end component among the "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dot));
  r = run_ascat(kAlt2 + " --json --dot " + dot);
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j.at("exports").at("dot").at("written"), false);
  EXPECT_NE(j.at("exports").at("dot").at("reason").get<std::string>().find("no good end component"), std::string::npos);
  EXPECT_FALSE(fs::exists(dot));
  // --dot-all draws the explored game whatever the analysis found.
  r = run_ascat(kAlt2 + " --dot " + dot + " --dot-all");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\ndot: " + dot + ": the explored game, 13 states"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dot));
  expect_dot_accepts(dot);
}

// The drawings of the golden corpus (tests/golden/export-*) are read by dot
// too: every DOT file a test writes is.
TEST(ExportCli, DotReadsTheGoldenDrawings) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ASCAT_SOURCE_DIR) / "tests" / "golden")) {
    if (e.path().filename().string().rfind("export-", 0) != 0 || !fs::exists(e.path() / "files")) continue;
    for (const auto& f : fs::directory_iterator(e.path() / "files")) {
      if (f.path().extension() != ".dot") continue;
      const fs::path copy = temp_dir() / (e.path().filename().string() + ".dot");
      fs::copy_file(f.path(), copy, fs::copy_options::overwrite_existing);
      expect_dot_accepts(copy.string());
      ++n;
    }
  }
  EXPECT_GE(n, 3u);
}

/// Runs `cmd` with every export into `dir`; returns the JSON report.
Json export_all(const std::string& cmd, const std::string& dir, const std::string& extra = "") {
  const std::string full = cmd + " --json --dot " + dir + "/g.dot --export-prism " + dir + "/g --export-drn " + dir +
                           "/g.drn" + extra;
  const RunResult r = run_ascat(full);
  EXPECT_EQ(r.status, 0) << show(full, r);
  return Json::parse(r.out);
}

/// The exported files read back agree with the report's counts.
void expect_files_match_report(const Json& e, const std::string& dir) {
  const ParsedMdp m = read_prism(slurp(dir + "/g.tra"), slurp(dir + "/g.sta"), slurp(dir + "/g.lab"));
  const ParsedMdp d = read_drn(slurp(dir + "/g.drn"));
  for (const ParsedMdp* p : {&m, &d}) {
    EXPECT_EQ(p->declared_states, e.at("prism").at("states").get<std::size_t>());
    EXPECT_EQ(p->choices(), e.at("prism").at("choices").get<std::size_t>());
    EXPECT_EQ(p->transitions(), e.at("prism").at("transitions").get<std::size_t>());
  }
  EXPECT_EQ(e.at("prism").at("files"),
            (Json{dir + "/g.tra", dir + "/g.sta", dir + "/g.lab", dir + "/g.props"}));
  EXPECT_EQ(e.at("drn").at("files"), Json{dir + "/g.drn"});
  EXPECT_EQ(e.at("drn").at("states"), e.at("prism").at("states"));
  EXPECT_EQ(m.labels.at("init"), std::set<std::size_t>{0});
  EXPECT_EQ(d.labels.at("init"), std::set<std::size_t>{0});
}

TEST(ExportCli, ACounterexampleIsExportedAndByteIdenticalFromRunToRun) {
  const std::string d1 = fresh_dir("table1"), d2 = fresh_dir("table2");
  const Json j = export_all(kPeriodic, d1, " --dot-configurations");
  EXPECT_EQ(j.at("verdict"), "counterexample");
  const Json& e = j.at("exports");
  EXPECT_EQ(e.at("dot").at("written"), true);
  EXPECT_EQ(e.at("dot").at("drawing"), "good-end-component");
  EXPECT_GT(e.at("dot").at("collision_states").get<int>(), 0);
  expect_files_match_report(e, d1);
  const std::string props = slurp(d1 + "/g.props");
  EXPECT_NE(props.find("Pmax=? [ (G F \"collision\") & (G F \"c0\") & (G F \"c1\") ]"), std::string::npos) << props;
  export_all(kPeriodic, d2, " --dot-configurations");
  for (const char* f : {"g.dot", "g.tra", "g.sta", "g.lab", "g.props", "g.drn"}) {
    const std::string a = slurp(d1 + "/" + f), b = slurp(d2 + "/" + f);
    EXPECT_FALSE(a.empty()) << f;
    // The files name no directory of the run: only the report does.
    EXPECT_EQ(a, b) << f;
  }
  expect_dot_accepts(d1 + "/g.dot");
  const RunResult r = run_ascat(kPeriodic + " --dot " + d1 + "/g.dot --export-prism " + d1 + "/g --export-drn " + d1 + "/g.drn");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\ndot: " + d1 + "/g.dot: the good end component, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nprism: " + d1 + "/g.tra, " + d1 + "/g.sta, " + d1 + "/g.lab, " + d1 + "/g.props: "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\ndrn: " + d1 + "/g.drn: "), std::string::npos) << r.out;
}

TEST(ExportCli, ATruncatedExportSaysSoEverywhere) {
  const std::string d = fresh_dir("truncated");
  const Json j = export_all(kTruncated, d, " --dot-all --dot-max 20");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  const Json& e = j.at("exports");
  EXPECT_EQ(e.at("prism").at("complete"), false);
  EXPECT_EQ(e.at("drn").at("complete"), false);
  EXPECT_GT(e.at("prism").at("unexplored_states").get<int>(), 0);
  EXPECT_EQ(e.at("dot").at("states"), 20);
  EXPECT_EQ(e.at("dot").at("states_beyond"), 30);
  expect_files_match_report(e, d);
  expect_dot_accepts(d + "/g.dot");
  EXPECT_NE(slurp(d + "/g.props").find("// TRUNCATED export"), std::string::npos);
  EXPECT_NE(slurp(d + "/g.props").find("| (F \"truncated\") ]"), std::string::npos);
  EXPECT_NE(slurp(d + "/g.drn").find("// TRUNCATED export"), std::string::npos);
  const ParsedMdp m = read_prism(slurp(d + "/g.tra"), slurp(d + "/g.sta"), slurp(d + "/g.lab"));
  EXPECT_FALSE(m.labels.at("truncated").empty());
  const RunResult r = run_ascat(kTruncated + " --export-drn " + d + "/g.drn");
  EXPECT_NE(r.out.find("\ndrn: " + d + "/g.drn: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", truncated ("), std::string::npos) << r.out;
}

// Output options are allowed when a search is resumed, as --witness is.
TEST(ExportCli, AResumedSearchExportsWhatItFinishes) {
  const std::string d = fresh_dir("resume");
  const std::string ck = d + "/ck";
  // The exports describe labelled robots: the search keeps them labelled.
  RunResult r = run_ascat(kAlt2 + " --symmetry none --checkpoint " + ck);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_ascat("search --resume " + ck + " --quiet --json --export-drn " + d + "/g.drn --dot " + d +
                "/g.dot --dot-all --dot-max 5");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j.at("exports").at("drn").at("complete"), true);
  EXPECT_EQ(j.at("exports").at("dot").at("states"), 5);
  EXPECT_TRUE(fs::exists(d + "/g.drn"));
  EXPECT_TRUE(fs::exists(d + "/g.dot"));
  expect_dot_accepts(d + "/g.dot");
}

}  // namespace
