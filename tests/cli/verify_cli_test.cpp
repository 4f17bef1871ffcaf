// `ascat verify` as a user runs it: VALID / exit 0, INVALID: reason / exit 1,
// malformed or unreadable file / exit 2.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// A hand-derived valid certificate (tests/engine/certificate_check_test.cpp,
// certificate T): the table algorithm {1/2: stay, 1/2: local 1} on the line.
const char* const kValid = R"({
  "format": "ascat-witness/1",
  "model": {"dimension": 1, "robots": 2, "vision": false, "multiplicity": "none",
            "moves": "rigid", "min_move": "0"},
  "algorithm": {"name": "table", "params": {"outcomes": "1/2:0,0;1/2:1,0"}},
  "initial": [{"l": "0,0", "d": "0,0"}, {"l": "0,0", "d": "0,0"}],
  "prefix": [],
  "entry": {"state": 0, "map": {"a": "1,0", "b": "0,0", "mirror": false}},
  "states": [
    {"id": 0, "robots": [{"l": "0,0", "d": "0,0"}, {"l": "0,0", "d": "0,0"}]},
    {"id": 1, "robots": [{"l": "0,0", "d": "2,0"}, {"l": "0,0", "d": "0,0"}]},
    {"id": 2, "robots": [{"l": "1,0", "d": "2,0"}, {"l": "0,0", "d": "0,0"}]},
    {"id": 3, "robots": [{"l": "2,0", "d": "2,0"}, {"l": "0,0", "d": "0,0"}]},
    {"id": 4, "robots": [{"l": "2,0", "d": "2,0"}, {"l": "0,0", "d": "2,0"}]}
  ],
  "strategy": [
    {"state": 0, "actions": [
      {"kind": "compute", "robot": 0, "frame": {"z": "2,0", "mirror": false}, "outcomes": [
        {"probability": "1/2", "destination": "0,0",
         "next": {"state": 0, "map": {"a": "1,0", "b": "0,0", "mirror": false}}},
        {"probability": "PROBABILITY", "destination": "1,0",
         "next": {"state": 1, "map": {"a": "1,0", "b": "0,0", "mirror": false}}}]}]},
    {"state": 1, "actions": [
      {"kind": "move", "robot": 0, "to": "1,0", "interrupt": false,
       "next": {"state": 2, "map": {"a": "1,0", "b": "0,0", "mirror": false}}}]},
    {"state": 2, "actions": [
      {"kind": "move", "robot": 0, "to": "2,0", "interrupt": false,
       "next": {"state": 3, "map": {"a": "1,0", "b": "0,0", "mirror": false}}}]},
    {"state": 3, "actions": [
      {"kind": "compute", "robot": 1, "frame": {"z": "2,0", "mirror": false}, "outcomes": [
        {"probability": "1/2", "destination": "0,0",
         "next": {"state": 3, "map": {"a": "1,0", "b": "0,0", "mirror": false}}},
        {"probability": "1/2", "destination": "1,0",
         "next": {"state": 4, "map": {"a": "1,0", "b": "0,0", "mirror": false}}}]}]},
    {"state": 4, "actions": [
      {"kind": "move", "robot": 1, "to": "2,0", "interrupt": false,
       "next": {"state": 0, "map": {"a": "1,0", "b": "-2,0", "mirror": false}}}]}
  ]
})";

std::string with_probability(const std::string& p) {
  std::string s = kValid;
  s.replace(s.find("PROBABILITY"), 11, p);
  return s;
}

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class VerifyCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ascat-verify-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  Result verify(const std::string& args) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("'") + ASCAT_BINARY + "' verify " + args + " >'" + out.string() + "' 2>'" +
                            err.string() + "'";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  fs::path dir_;
};

TEST_F(VerifyCli, ValidCertificatePrintsValid) {
  const Result r = verify("'" + write("valid.json", with_probability("1/2")).string() + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "VALID\n");
}

TEST_F(VerifyCli, VerboseAddsNotes) {
  const Result r = verify("--verbose '" + write("valid.json", with_probability("1/2")).string() + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("VALID\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("note: every loop keeps the concrete scale"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, InvalidCertificateExitsOneWithTheReason) {
  const Result r = verify("'" + write("invalid.json", with_probability("1/3")).string() + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("INVALID: state 0, action 0 (compute, robot 0): outcome probabilities sum to 5/6", 0), 0u)
      << r.out;
}

TEST_F(VerifyCli, MalformedCertificateExitsTwo) {
  const Result r = verify("'" + write("malformed.json", with_probability("1/0")).string() + "'");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("strategy[0].actions[0].outcomes[1].probability"), std::string::npos) << r.err;
}

TEST_F(VerifyCli, UnreadableOrNonJsonFileExitsTwo) {
  EXPECT_EQ(verify("'" + (dir_ / "absent.json").string() + "'").status, 2);
  EXPECT_EQ(verify("'" + write("garbage.json", "{ not json").string() + "'").status, 2);
  EXPECT_EQ(verify("").status, 2);
}

TEST_F(VerifyCli, HelpNamesTheOperand) {
  const Result r = verify("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: ascat verify [options] FILE"), std::string::npos) << r.out;
}

}  // namespace
