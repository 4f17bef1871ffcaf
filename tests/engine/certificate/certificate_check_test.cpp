// The certificate checker on hand-built certificates (tests/data/): one
// valid certificate derived by hand (table algorithm on the line), and
// mutated copies, each rejected for its own reason; and every systematic
// mutant (tests/support/certificate_mutants.hpp) of a certificate that
// `ascat search` wrote (tests/data/alg1-alternating-3.json).  Reading, with
// its messages for malformed fields, is tested in certificate_test.cpp.
#include "engine/certificate/certificate_check.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"
#include "tests/support/certificate_mutants.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <set>

namespace ascat {
namespace {

using test::data_file;

// ---------------------------------------------------------------------------
// Certificate V, tests/data/table-hand-built.json: table algorithm
// {1/2: stay, 1/2: local 1}, the line, blind, no multiplicity, rigid,
// min_move 0, two robots.
//
//   S0 = [0 | 1]            r0 computes, frame z = 1:
//                             0 -> S0 (id);  1 -> [0->1 | 1] = S1 (id)
//   S1 = [0->1 | 1]         r0 moves to 1: [1 | 1] --(w - 1)--> S2
//   S2 = [0 | 0]            r0 computes, z = 1:  0 -> S2;  1 -> [0->1 | 0] = S4
//                           r1 computes, z = -1: 0 -> S2;  1 -> [0 | 0->-1] = S3
//   S3 = [0 | 0->-1]        r1 moves to -1: [0 | -1] --(-conj w)--> S0
//   S4 = [0->1 | 0]         r0 moves to 1: [1 | 0] --(-w + 1)--> S0
//
// Prefix from [3 | 3]: r1 computes with z = 2 and draws local 1 (d = 5),
// moves to 5; (w - 3)/2 sends [3 | 5] onto S0.
Json valid() { return test::data_json("table-hand-built.json"); }

// Certificate T (same algorithm and model), tests/data/table-stop-halfway.json
// (which tests/cli/verify_cli_test.cpp uses too): a non-reaching move in a
// loop of scale 1.
//   T0 = [0 | 0]        r0 computes, z = 2: 0 -> T0; 1 -> [0->2 | 0] = T1
//   T1 = [0->2 | 0]     r0 moves to 1 (stops half-way): T2
//   T2 = [1->2 | 0]     r0 moves to 2: T3
//   T3 = [2 | 0]        r1 computes, z = 2: 0 -> T3; 1 -> [2 | 0->2] = T4
//   T4 = [2 | 0->2]     r1 moves to 2: [2 | 2] --(w - 2)--> T0
Json stop_halfway() { return test::data_json("table-stop-halfway.json"); }

// Certificate Q, tests/data/alg1-not-strongly-connected.json: alg1 with
// u = alternating in the plane (blind, weak local, rigid).  r0 at a shared
// location draws (1,0) w.p. 2/3 or (0,1) w.p. 1/3; the second is turned back
// by the map w -> -i w.  Then r0 walks away and both robots, alone, stay for
// ever: this part is not strongly connected (alternating u needs more
// robots), which is the reason a correct listing of the distribution gets.
Json alg1() { return test::data_json("alg1-not-strongly-connected.json"); }

/// Reads and checks a document, as `ascat verify` does.
CheckResult check(const Json& doc, const CheckOptions& options = {}) {
  return check_certificate(certificate_from_json(doc), options);
}

// Json paths into the certificates above.
Json& action(Json& doc, std::size_t state, std::size_t a) { return doc["strategy"][state]["actions"][a]; }

::testing::AssertionResult rejected_with(const CheckResult& r, const std::string& part) {
  if (r.valid) return ::testing::AssertionFailure() << "accepted, expected a reason containing '" << part << "'";
  if (r.reason.find(part) == std::string::npos) {
    return ::testing::AssertionFailure() << "reason '" << r.reason << "' does not contain '" << part << "'";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult accepted(const CheckResult& r) {
  if (r.valid) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "rejected: " << r.reason;
}

std::string input_error(const Json& doc) {
  return test::input_error([&] { check(doc); });
}

// ---------------------------------------------------------------------------

TEST(CertificateCheck, HandBuiltTableCertificateIsValid) {
  const CheckResult r = check(valid());
  EXPECT_TRUE(accepted(r));
  EXPECT_EQ(r.states, 5u);
  EXPECT_EQ(r.actions, 6u);
  ASSERT_TRUE(r.loop_scale2.has_value());
  EXPECT_EQ(*r.loop_scale2, 1);
  EXPECT_FALSE(r.notes.empty());
}

TEST(CertificateCheck, TheDocumentedExampleIsTheFixtureAndIsValid) {
  const std::string docs = test::file_text(std::string(ASCAT_SOURCE_DIR) + "/docs/certificates.md");
  const std::string marker = "<!-- example certificate: tests/data/table-move-prefix.json -->\n```json\n";
  const std::size_t at = docs.find(marker);
  ASSERT_NE(at, std::string::npos) << "docs/certificates.md has no example";
  const std::size_t begin = at + marker.size();
  const Json example = Json::parse(docs.substr(begin, docs.find("```", begin) - begin));
  EXPECT_EQ(example, test::data_json("table-move-prefix.json"));
  EXPECT_TRUE(accepted(check(example)));
}

TEST(CertificateCheck, ValidAlsoWithPositiveMinMoveWhenEveryMoveReachesItsDestination) {
  Json doc = valid();
  doc["model"]["min_move"] = "1";
  // The prefix move 3 -> 5 and every listed move reach their destination.
  EXPECT_TRUE(accepted(check(doc)));
}

TEST(CertificateCheck, AlteredProbabilitySummingToOneDiffersFromTheAlgorithm) {
  Json doc = valid();
  action(doc, 0, 0)["outcomes"][0]["probability"] = "1/3";
  action(doc, 0, 0)["outcomes"][1]["probability"] = "2/3";
  const CheckResult r = check(doc);
  EXPECT_TRUE(rejected_with(r, "state 0, action 0 (compute, robot 0): outcomes differ from the algorithm's distribution"));
}

TEST(CertificateCheck, AlteredProbabilityNotSummingToOne) {
  Json doc = valid();
  action(doc, 2, 1)["outcomes"][1]["probability"] = "1/3";
  EXPECT_TRUE(rejected_with(check(doc), "state 2, action 1 (compute, robot 1): outcome probabilities sum to 5/6"));
}

TEST(CertificateCheck, AlteredDestinationDiffersFromTheAlgorithm) {
  Json doc = valid();
  action(doc, 0, 0)["outcomes"][1]["destination"] = "2,0";
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): outcomes differ"));
}

TEST(CertificateCheck, UnmergedDestinationsAreRejected) {
  Json doc = valid();
  action(doc, 0, 0)["outcomes"][1]["destination"] = "0,0";
  action(doc, 0, 0)["outcomes"][1]["next"]["state"] = 0;
  EXPECT_TRUE(rejected_with(check(doc), "have the same destination 0,0"));
}

TEST(CertificateCheck, AlteredMapIsRejected) {
  Json doc = valid();
  action(doc, 1, 0)["next"]["map"]["b"] = "-2,0";
  EXPECT_TRUE(rejected_with(check(doc),
                            "state 1, action 0 (move, robot 0): map does not send the successor onto state 2"));
}

TEST(CertificateCheck, AlteredOutcomeMapIsRejected) {
  Json doc = valid();
  // Mirroring is the identity on the line, but a scale of 2 is not.
  action(doc, 2, 1)["outcomes"][1]["next"]["map"]["a"] = "2,0";
  EXPECT_TRUE(rejected_with(check(doc),
                            "state 2, action 1 (compute, robot 1), outcome 1: map does not send the successor onto state 3"));
}

TEST(CertificateCheck, AlteredEntryMapIsRejected) {
  Json doc = valid();
  doc["entry"]["map"]["b"] = "-3,0";
  EXPECT_TRUE(rejected_with(check(doc), "entry: entry.map does not send the successor onto state 0"));
}

TEST(CertificateCheck, StopOutsideTheSegmentIsRejected) {
  Json doc = valid();
  action(doc, 1, 0)["to"] = "3/2,0";
  EXPECT_TRUE(rejected_with(check(doc), "state 1, action 0 (move, robot 0): robot 0 stops at 3/2,0, outside"));
}

TEST(CertificateCheck, InterruptInARigidModelIsRejected) {
  Json doc = valid();
  action(doc, 1, 0)["interrupt"] = true;
  EXPECT_TRUE(rejected_with(check(doc), "state 1, action 0 (move, robot 0): robot 0 is interrupted, but moves are rigid"));
}

TEST(CertificateCheck, ComputeWhileMovingIsRejected) {
  Json doc = valid();
  Json extra = action(doc, 0, 0);  // r0 computes in S1, where it is moving
  doc["strategy"][1]["actions"].push_back(extra);
  EXPECT_TRUE(rejected_with(check(doc), "state 1, action 1 (compute, robot 0): robot 0 computes while moving"));
}

TEST(CertificateCheck, RobotWhoseComputeIsRemovedNeverComputes) {
  Json doc = valid();
  // Remove r1's only compute (state 2, action 1) and the state S3 it leads to.
  doc["strategy"][2]["actions"].erase(1);
  doc["strategy"].erase(3);
  doc["states"].erase(3);
  EXPECT_TRUE(rejected_with(check(doc), "robot 1 never computes"));
}

TEST(CertificateCheck, BrokenClosureIsRejected) {
  Json doc = valid();
  action(doc, 4, 0)["next"]["state"] = 7;
  EXPECT_TRUE(rejected_with(check(doc), "state 4, action 0 (move, robot 0): successor state 7 is not listed"));
}

TEST(CertificateCheck, NotStronglyConnectedIsRejected) {
  Json doc = valid();
  // A copy of S0 (id 5) that nothing enters.
  Json s5 = doc["states"][0];
  s5["id"] = 5;
  doc["states"].push_back(s5);
  Json e5 = doc["strategy"][0];
  e5["state"] = 5;
  e5["actions"][0]["outcomes"][0]["next"]["state"] = 5;
  doc["strategy"].push_back(e5);
  EXPECT_TRUE(rejected_with(check(doc), "not strongly connected"));
  EXPECT_TRUE(rejected_with(check(doc), "state 0 does not reach state 5"));
}

TEST(CertificateCheck, StateWithoutActionIsRejected) {
  Json doc = valid();
  doc["strategy"][4]["actions"] = Json::array();
  EXPECT_TRUE(rejected_with(check(doc), "state 4 has no action"));
}

TEST(CertificateCheck, DuplicateStateIdAndUnknownStrategyStateAreRejected) {
  Json doc = valid();
  doc["states"][4]["id"] = 3;
  EXPECT_TRUE(rejected_with(check(doc), "state id 3 is listed twice"));
  Json doc2 = valid();
  doc2["strategy"][4]["state"] = 9;
  EXPECT_TRUE(rejected_with(check(doc2), "strategy entry 4 refers to state 9, which is not listed"));
}

TEST(CertificateCheck, PrefixOutcomeWithWrongProbabilityIsRejected) {
  Json doc = valid();
  doc["prefix"][0]["outcome"]["probability"] = "1/3";
  EXPECT_TRUE(rejected_with(check(doc),
                            "prefix step 0 (compute, robot 1): outcome probability 1/3 differs from the algorithm's 1/2"));
}

TEST(CertificateCheck, PrefixOutcomeOfProbabilityZeroIsRejected) {
  Json doc = valid();
  doc["prefix"][0]["outcome"]["destination"] = "2,0";  // d = 7 instead of 5
  EXPECT_TRUE(rejected_with(check(doc), "prefix step 0 (compute, robot 1): destination 2,0 has probability 0"));
}

TEST(CertificateCheck, IllegalPrefixMoveIsRejected) {
  Json doc = valid();
  doc["prefix"][1]["to"] = "6,0";
  EXPECT_TRUE(rejected_with(check(doc), "prefix step 1 (move, robot 1): robot 1 stops at 6,0, outside"));
}

TEST(CertificateCheck, NoSharedLocationIsRejected) {
  // Robots at 0 and 1: r0 computes with z = -1 and walks to -1, r1 computes
  // with z = 1 and walks to 2; the maps rescale back.  Strongly connected
  // and fair, but nobody ever meets.
  // tests/data/table-no-shared-location.json.
  const Json doc = test::data_json("table-no-shared-location.json");
  EXPECT_TRUE(rejected_with(check(doc), "no state with a shared location"));
}

// -- the scale rule -----------------------------------------------------------

TEST(CertificateCheck, NonReachingMoveLongEnoughInConcreteUnitsIsValid) {
  Json doc = stop_halfway();
  EXPECT_TRUE(accepted(check(doc)));
  doc["model"]["min_move"] = "1";  // the half-way stop covers exactly 1
  EXPECT_TRUE(accepted(check(doc)));
  doc["entry"]["map"]["a"] = "1/2,0";  // concrete coordinates twice as large: 2 >= 1
  EXPECT_TRUE(accepted(check(doc)));
}

TEST(CertificateCheck, NonReachingMoveTooShortInConcreteUnitsIsRejected) {
  Json doc = stop_halfway();
  doc["model"]["min_move"] = "1";
  // [0 | 0] is the image of itself under w -> 2w: concretely the half-way
  // stop then covers only 1/2 < min_move.
  doc["entry"]["map"]["a"] = "2,0";
  EXPECT_TRUE(rejected_with(check(doc),
                            "state 1, action 0 (move, robot 0): robot 0 moves less than min_move 1 in concrete units"));
  // With min_move 0 the same certificate is fine.
  doc["model"]["min_move"] = "0";
  EXPECT_TRUE(accepted(check(doc)));
}

TEST(CertificateCheck, ShrinkingLoopIsValidOnlyWithoutMinMove) {
  Json doc = stop_halfway();
  // [2 | 2] is sent onto [0 | 0] by w -> 3w - 6 as well: the loop then
  // shrinks the concrete configuration by 3 at every turn.
  action(doc, 4, 0)["next"]["map"] = Json{{"a", "3,0"}, {"b", "-6,0"}, {"mirror", false}};
  const CheckResult r = check(doc);
  EXPECT_TRUE(accepted(r));
  ASSERT_TRUE(r.loop_scale2.has_value());
  EXPECT_EQ(*r.loop_scale2, 9);
  doc["model"]["min_move"] = "1/100";
  EXPECT_TRUE(rejected_with(check(doc), "loop scale factor ≠ 1 with min_move > 0"));
}

TEST(CertificateCheck, GrowingLoopIsReportedAndRejectedWithMinMove) {
  Json doc = stop_halfway();
  action(doc, 4, 0)["next"]["map"] = Json{{"a", "1/2,0"}, {"b", "-1,0"}, {"mirror", false}};
  const CheckResult r = check(doc);
  EXPECT_TRUE(accepted(r));
  ASSERT_TRUE(r.loop_scale2.has_value());
  EXPECT_EQ(*r.loop_scale2, Rational(1, 4));
  doc["model"]["min_move"] = "1";
  EXPECT_TRUE(rejected_with(check(doc), "loop scale factor ≠ 1 with min_move > 0"));
}

// -- malformed documents (the reader's are in certificate_test.cpp) ------------

TEST(CertificateCheck, UnknownAlgorithmOrParameterIsMalformed) {
  Json doc = valid();
  doc["algorithm"]["name"] = "nosuch";
  EXPECT_NE(input_error(doc).find("unknown algorithm 'nosuch'"), std::string::npos) << input_error(doc);

  doc = valid();
  doc["algorithm"]["params"]["speed"] = "3";
  EXPECT_NE(input_error(doc).find("speed"), std::string::npos) << input_error(doc);
}

TEST(CertificateCheck, AlgorithmOutsideItsModelIsInvalid) {
  Json doc = alg1();
  doc["model"]["multiplicity"] = "none";  // alg1 needs the weak local bit
  EXPECT_TRUE(rejected_with(check(doc), "algorithm: "));
}

// -- alg1 (b) ------------------------------------------------------------------

TEST(CertificateCheck, Alg1AlternatingWholeDistributionPassesPointOne) {
  // The distribution is right everywhere; the certificate fails later, at
  // strong connectivity (state 1 never returns to the shared location).
  EXPECT_TRUE(rejected_with(check(alg1()), "not strongly connected"));
}

TEST(CertificateCheck, Alg1AlternatingListingOnlyOneOutcomeIsRejected) {
  Json doc = alg1();
  action(doc, 0, 0)["outcomes"].erase(1);
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): outcome probabilities sum to 2/3"));
  action(doc, 0, 0)["outcomes"][0]["probability"] = "1";
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): outcomes differ"));
}

TEST(CertificateCheck, Alg1AlternatingSwappedProbabilitiesAreRejected) {
  Json doc = alg1();
  action(doc, 0, 0)["outcomes"][0]["probability"] = "1/3";
  action(doc, 0, 0)["outcomes"][1]["probability"] = "2/3";
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): outcomes differ"));
}

TEST(CertificateCheck, Alg1RobotAloneMustStay) {
  Json doc = alg1();
  // r0 alone at 1 in state 2: the algorithm stays; listing a move is wrong.
  action(doc, 2, 0)["outcomes"] = action(doc, 0, 0)["outcomes"];
  EXPECT_TRUE(rejected_with(check(doc), "state 2, action 0 (compute, robot 0): outcomes differ"));
}

TEST(CertificateCheck, InfiniteDistributionCanNeverBeListedWhole) {
  Json doc = alg1();
  doc["algorithm"]["params"]["u"] = "circle";
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): the algorithm's distribution for this view is infinite"));
}

TEST(CertificateCheck, PrefixStepOfAnInfiniteDistributionIsFoundFarOut) {
  // alg1 circle: u(100) = (5100/5101, 101/5101) with probability 2^-101.
  Json doc = alg1();
  doc["algorithm"]["params"]["u"] = "circle";
  const Point u100{Rational(5100, 5101), Rational(101, 5101)};
  const Rational p = power_of_two(-101);
  doc["prefix"] = Json::array({Json{{"kind", "compute"},
                                    {"robot", 0},
                                    {"frame", Json{{"z", "1,0"}, {"mirror", false}}},
                                    {"outcome", Json{{"probability", format_rational(p)},
                                                     {"destination", format_point(u100)}}}}});
  // [0 -> u100 | 0] onto state 1 = [0 -> 1 | 0]: w -> w / u100 = conj(u100) w.
  doc["entry"] = Json{{"state", 1}, {"map", Json{{"a", format_point(conj(u100))}, {"b", "0,0"}, {"mirror", false}}}};
  // The prefix passes; the first failure is the infinite distribution of state 0.
  EXPECT_TRUE(rejected_with(check(doc), "state 0, action 0 (compute, robot 0): the algorithm's distribution for this view is infinite"));

  Json wrong = doc;
  wrong["prefix"][0]["outcome"]["probability"] = format_rational(p * 2);
  EXPECT_TRUE(rejected_with(check(wrong), "prefix step 0 (compute, robot 0): outcome probability"));

  Json absent = doc;
  absent["prefix"][0]["outcome"]["destination"] = "3/5,4/5";  // on the circle, t = 1/2 is u(1)...
  absent["prefix"][0]["outcome"]["probability"] = "1/4";
  absent["entry"]["map"]["a"] = "3/5,-4/5";
  EXPECT_TRUE(rejected_with(check(absent), "state 0, action 0"));  // ... so it is found
  absent["prefix"][0]["outcome"]["destination"] = "4/5,3/5";  // t = 1/3 is u(2), probability 1/8
  absent["entry"]["map"]["a"] = "4/5,-3/5";
  EXPECT_TRUE(rejected_with(check(absent), "differs from the algorithm's 1/8"));
  absent["prefix"][0]["outcome"]["destination"] = "-1,0";  // not on the sequence at all
  absent["entry"]["map"]["a"] = "-1,0";
  EXPECT_TRUE(rejected_with(check(absent), "is not among the first 4096 outcomes"));
}


// -- integer fields ----------------------------------------------------------------

TEST(CertificateCheck, LargestStateIdsAreAccepted) {
  // The largest values in range are read as they are (the ranges of every
  // integer field: certificate_test.cpp).
  Json doc = valid();
  for (Json& s : doc["states"]) s["id"] = s["id"].get<std::int64_t>() + ((std::int64_t{1} << 53) - 5);
  for (Json& e : doc["strategy"]) {
    e["state"] = e["state"].get<std::int64_t>() + ((std::int64_t{1} << 53) - 5);
    for (Json& a : e["actions"]) {
      if (a.contains("next")) a["next"]["state"] = a["next"]["state"].get<std::int64_t>() + ((std::int64_t{1} << 53) - 5);
      if (a.contains("outcomes")) {
        for (Json& o : a["outcomes"]) o["next"]["state"] = o["next"]["state"].get<std::int64_t>() + ((std::int64_t{1} << 53) - 5);
      }
    }
  }
  doc["entry"]["state"] = (std::int64_t{1} << 53) - 5;
  EXPECT_TRUE(accepted(check(doc)));
}

TEST(CertificateCheck, LongValuesAreCutInReasons) {
  const std::string digits(100000, '3');
  Json doc = valid();
  action(doc, 1, 0)["to"] = digits + ",0";  // outside the segment
  const CheckResult r = check(doc);
  EXPECT_TRUE(rejected_with(r, "state 1, action 0 (move, robot 0): robot 0 stops at 3333"));
  EXPECT_LT(r.reason.size(), 300u) << r.reason;
  EXPECT_NE(r.reason.find("(100002 chars)"), std::string::npos) << r.reason;

  // A long listing is spelled by its first outcomes only.
  Json many = valid();
  Json outs = Json::array();
  for (int i = 0; i < 1000; ++i) {
    outs.push_back(Json{{"probability", "1/1000"},
                        {"destination", std::to_string(i) + ",0"},
                        {"next", action(many, 0, 0)["outcomes"][0]["next"]}});
  }
  action(many, 0, 0)["outcomes"] = outs;
  const CheckResult rm = check(many);
  EXPECT_TRUE(rejected_with(rm, "outcomes differ from the algorithm's distribution"));
  EXPECT_TRUE(rejected_with(rm, "(1000 outcomes)"));
  EXPECT_LT(rm.reason.size(), 500u) << rm.reason;
}

TEST(CertificateCheck, InterruptFlagStopsTheCheck) {
  std::atomic<bool> flag{true};
  CheckOptions o;
  o.interrupt = &flag;
  EXPECT_THROW(check(valid(), o), Interrupted);
  flag = false;
  EXPECT_TRUE(accepted(check(valid(), o)));
}

// -- systematic mutants -----------------------------------------------------------

enum class Verdict { valid, invalid, bad_input };

struct Judged {
  Verdict verdict;
  std::string message;  // the reason or the InputError
};

Judged judge(const std::string& text) {
  try {
    const CheckResult r = check(parse_json(text, "certificate 'mutant.json'"));
    return {r.valid ? Verdict::valid : Verdict::invalid, r.reason};
  } catch (const InputError& e) {
    return {Verdict::bad_input, e.what()};
  }
}

bool one_line(const std::string& m) {
  for (char c : m) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) return false;
  }
  return true;
}

TEST(CertificateMutants, SearchCertificateIsValidAsWritten) {
  const std::string text = data_file("alg1-alternating-3.json");
  const Judged j = judge(text);
  EXPECT_EQ(j.verdict, Verdict::valid) << j.message;
}

// Mutants that change the meaning and are still true certificates: the
// checker must accept them.  Each is a fact about its fixture.
const std::set<std::pair<std::string, std::string>>& true_variants() {
  static const std::set<std::pair<std::string, std::string>> v = {
      // alg1 and the table algorithm are blind: robots that also see run the
      // same game, since their algorithm ignores what they see.
      {"alg1-alternating-3.json", "/model/vision: flipped"},
      {"table-stop-halfway.json", "/model/vision: flipped"},
      // Every coordinate is real: the same run exists in the plane, where
      // the table algorithm draws the same outcomes.
      {"table-stop-halfway.json", "/model/dimension: +1"},
      // min_move 0 -> 1: every move reaches its destination except the
      // half-way stop T1 -> T2, which covers exactly 1 (entry scale 1).
      {"table-stop-halfway.json", "/model/min_move: digit 0 +1"},
  };
  return v;
}

TEST(CertificateMutants, EveryMutantIsRejectedOrEquivalent) {
  for (const char* file : {"alg1-alternating-3.json", "table-stop-halfway.json"}) {
    const std::string text = data_file(file);
    const Json original = Json::parse(text);
    const std::vector<test::Mutant> mutants = test::certificate_mutants(text);
    std::size_t counts[3] = {0, 0, 0};
    std::set<std::pair<std::string, std::string>> variants_seen;
    for (const test::Mutant& m : mutants) {
      const Judged j = judge(m.text);
      ++counts[static_cast<int>(j.verdict)];
      // ASCAT_MUTANT_LOG=1 lists every mutant with its verdict.
      if (std::getenv("ASCAT_MUTANT_LOG") != nullptr) {
        std::cout << file << "\t" << "VIB"[static_cast<int>(j.verdict)] << "\t" << m.name << "\t"
                  << j.message.substr(0, 160) << "\n";
      }
      EXPECT_TRUE(one_line(j.message)) << file << ", " << m.name << ": " << j.message.substr(0, 300);
      EXPECT_LE(j.message.size(), 600u) << file << ", " << m.name << ": " << j.message.substr(0, 300);
      const bool variant = true_variants().count({file, m.name}) > 0;
      if (variant) variants_seen.insert({file, m.name});
      if (m.equivalent || variant) {
        EXPECT_EQ(j.verdict, Verdict::valid) << file << ", " << m.name << " is a true certificate: " << j.message;
      }
      if (j.verdict != Verdict::valid || variant) continue;
      // Accepted: the mutant must say the same as the original.
      EXPECT_TRUE(test::equivalent_certificates(original, Json::parse(m.text), m.pointer))
          << file << ", " << m.name << " is accepted but changes the certificate";
    }
    for (const auto& v : true_variants()) {
      if (v.first == file) {
        EXPECT_TRUE(variants_seen.count(v)) << "no mutant " << v.second;
      }
    }
    // The mutants reach every verdict, in numbers (so that a broken
    // generator cannot pass silently).
    EXPECT_GT(mutants.size(), 500u) << file;
    EXPECT_GT(counts[static_cast<int>(Verdict::bad_input)], 300u) << file;
    EXPECT_GT(counts[static_cast<int>(Verdict::invalid)], 50u) << file;
    EXPECT_GT(counts[static_cast<int>(Verdict::valid)], 20u) << file;
    std::cout << file << ": " << mutants.size() << " mutants: " << counts[0] << " valid (equivalent), " << counts[1]
              << " invalid, " << counts[2] << " bad input\n";
  }
}

}  // namespace
}  // namespace ascat
