// `ascat verify` as a user runs it: VALID / exit 0, INVALID: reason / exit 1,
// malformed or unreadable file / exit 2, Ctrl-C / exit 130; golden cases of
// hostile input files; and a sample of the systematic certificate mutants
// (tests/support/certificate_mutants.hpp), whose exit status must match the
// checker's verdict in-process.
#include "engine/certificate/certificate_check.hpp"
#include "engine/io/json_io.hpp"
#include "tests/support/certificate_mutants.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ascat::test::data_path;

std::string slurp(const fs::path& p) { return ascat::test::file_text(p.string()); }

// A hand-derived valid certificate, tests/data/table-stop-halfway.json
// (certificate T of tests/engine/certificate/certificate_check_test.cpp): the table
// algorithm {1/2: stay, 1/2: local 1} on the line.  with_probability()
// replaces the probability of the second outcome of the first compute.
std::string with_probability(const std::string& p) {
  ascat::Json doc = ascat::test::data_json("table-stop-halfway.json");
  doc["strategy"][0]["actions"][0]["outcomes"][1]["probability"] = p;
  return doc.dump(2);
}

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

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


// -- hostile input files (golden) ------------------------------------------------

std::string alg1_certificate() { return ascat::test::data_file("alg1-alternating-3.json"); }

/// The alg1 certificate with its first `"key": value` member replaced.
std::string with_member(const std::string& key, const std::string& value) {
  std::string s = alg1_certificate();
  const std::string k = "\"" + key + "\": ";
  const std::size_t at = s.find(k);
  const std::size_t end = s.find_first_of(",\n}", at + k.size());
  return s.substr(0, at + k.size()) + value + s.substr(end);
}

TEST_F(VerifyCli, CertificateFromSearchIsValid) {
  const Result r = verify("'" + data_path("alg1-alternating-3.json") + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "VALID\n");
}

TEST_F(VerifyCli, DeepNestingExitsTwoNamingTheFileAndTheDepth) {
  const fs::path p = write("deep.json", std::string(100000, '[') + std::string(100000, ']'));
  const Result r = verify("'" + p.string() + "'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("certificate '" + p.string() + "': nesting deeper than 64 levels"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
}

TEST_F(VerifyCli, RobotCountBeyond32BitsExitsTwo) {
  // 4294967299 = 2^32 + 3: read as an int it would be 3, the right count.
  const Result r = verify("'" + write("robots.json", with_member("robots", "4294967299")).string() + "'");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("model.robots: 4294967299 is out of range (expected an integer from 1 to 1000)"),
            std::string::npos)
      << r.err;
  const Result f = verify("'" + write("robots-float.json", with_member("robots", "3.0")).string() + "'");
  EXPECT_EQ(f.status, 2) << f.out << f.err;
  EXPECT_NE(f.err.find("model.robots: expected an integer from 1 to 1000, got 3.0"), std::string::npos) << f.err;
}

TEST_F(VerifyCli, NumberBeyondADoubleExitsTwoWithAShortMessage) {
  const Result r = verify("'" + write("big.json", with_member("min_move", "1e400")).string() + "'");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("number '1e400' near byte"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is out of range"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
  const std::string digits(100000, '9');
  const Result d = verify("'" + write("digits.json", with_member("min_move", digits + "e99999")).string() + "'");
  EXPECT_EQ(d.status, 2) << d.err.substr(0, 300);
  EXPECT_NE(d.err.find("(100006 chars)"), std::string::npos) << d.err.substr(0, 300);
  EXPECT_LT(d.err.size(), 300u) << d.err.substr(0, 300);
}

TEST_F(VerifyCli, LongValuesAreEchoedCut) {
  const std::string digits(100000, '1');
  const Result r = verify("'" + write("long.json", with_member("min_move", "\"" + digits + "/x\"")).string() + "'");
  EXPECT_EQ(r.status, 2) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("model.min_move: malformed rational '1111111111"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("\u2026(100002 chars)"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 300u) << r.err.substr(0, 300);
}

TEST_F(VerifyCli, RepeatedKeyExitsTwo) {
  std::string s = alg1_certificate();
  s.insert(s.find("\"robots\": 3"), "\"robots\": 2, ");
  const Result r = verify("'" + write("repeat.json", s).string() + "'");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("key 'robots' appears twice in the object at model"), std::string::npos) << r.err;
}

TEST_F(VerifyCli, DirectoryOrFifoIsRefusedWithoutBlocking) {
  const Result d = verify("'" + dir_.string() + "'");
  EXPECT_EQ(d.status, 2) << d.err;
  EXPECT_NE(d.err.find("certificate '" + dir_.string() + "': is a directory"), std::string::npos) << d.err;
  // A FIFO without a writer: opening it for reading would wait for ever.
  const fs::path fifo = dir_ / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result f = verify("'" + fifo.string() + "'");
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("certificate '" + fifo.string() + "': is not a regular file"), std::string::npos) << f.err;
}

// -- Ctrl-C ---------------------------------------------------------------------

/// Whether process `pid` catches SIGINT (its handler is installed), read
/// from the SigCgt mask of /proc/PID/status.
bool catches_sigint(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (SIGINT - 1)) & 1u;
    }
  }
  return false;
}

TEST_F(VerifyCli, CtrlCStopsWithStatus130) {
  // A certificate whose check takes seconds: a prefix of 200 000 computes
  // that draw "stay", by robot 0, idle at the start of
  // tests/data/table-no-shared-location.json.  Its end does not matter: the
  // run is interrupted.
  ascat::Json doc = ascat::test::data_json("table-no-shared-location.json");
  const ascat::Json step{{"kind", "compute"},
                         {"robot", 0},
                         {"frame", ascat::Json{{"z", "1,0"}, {"mirror", false}}},
                         {"outcome", ascat::Json{{"probability", "1/2"}, {"destination", "0,0"}}}};
  doc["prefix"] = ascat::Json::array();
  for (int i = 0; i < 200000; ++i) doc["prefix"].push_back(step);
  const fs::path cert = write("long.json", doc.dump());
  const fs::path err = dir_ / "ctrl-c.stderr";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (std::freopen(err.c_str(), "w", stderr) == nullptr || std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(126);
    ::execl(ASCAT_BINARY, ASCAT_BINARY, "verify", cert.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Send Ctrl-C once the handler is installed (before, it would kill the
  // process outright).
  int status = 0;
  bool exited = false;
  while (!catches_sigint(pid)) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    ::usleep(1000);
  }
  ASSERT_FALSE(exited) << "verify ended before it could be interrupted";
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by a signal";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(slurp(err), "ascat verify: interrupted\n");
}

// -- certificate mutants through the binary --------------------------------------

TEST_F(VerifyCli, MutantExitStatusMatchesTheChecker) {
  const std::vector<ascat::test::Mutant> all = ascat::test::certificate_mutants(alg1_certificate());
  // About forty mutants, spread over the whole list (tree mutants of every
  // part of the document, then the text mutants).
  std::size_t run = 0;
  for (std::size_t i = 0; i < all.size(); i += all.size() / 40 + 1) {
    const ascat::test::Mutant& m = all[i];
    int expected = 0;
    try {
      expected = ascat::check_certificate(ascat::certificate_from_json(ascat::parse_json(m.text, "mutant"))).valid ? 0 : 1;
    } catch (const ascat::InputError&) {
      expected = 2;
    }
    const Result r = verify("'" + write("mutant.json", m.text).string() + "'");
    EXPECT_EQ(r.status, expected) << m.name << ": " << r.out << r.err.substr(0, 300);
    if (expected == 1) {
      EXPECT_EQ(r.out.rfind("INVALID: ", 0), 0u) << m.name;
    }
    if (expected == 2) {
      EXPECT_EQ(r.err.rfind("ascat verify: error: ", 0), 0u) << m.name << ": " << r.err.substr(0, 300);
    }
    ++run;
  }
  EXPECT_GE(run, 35u);
}

}  // namespace
