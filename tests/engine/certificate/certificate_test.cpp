// The certificate as a typed value (engine/certificate/certificate.hpp): every
// certificate the tests hold is read and written back byte for byte; reading
// gives the values the document spells; the informational fields are kept
// as written; and every malformed field is refused with the message that
// `ascat verify` prints, naming the field by its path.
#include "engine/certificate/certificate.hpp"

#include "tests/support/input_error.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>

namespace ascat {
namespace {

namespace fs = std::filesystem;

/// The fixtures of tests/data/ and the certificates of the golden corpus
/// (tests/golden/*/files/witness.json), sorted.
std::vector<std::string> certificate_files() {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(test::data_path(""))) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(ASCAT_SOURCE_DIR) / "tests" / "golden")) {
    const fs::path witness = e.path() / "files" / "witness.json";
    if (fs::exists(witness)) files.push_back(witness.string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Json hand_built() { return test::data_json("table-hand-built.json"); }

/// The message certificate_from_json() throws for `doc`.
std::string read_error(const Json& doc) {
  return test::input_error([&] { certificate_from_json(doc); });
}

TEST(Certificate, EveryCertificateIsWrittenBackByteForByte) {
  const std::vector<std::string> files = certificate_files();
  EXPECT_GE(files.size(), 10u);
  for (const std::string& f : files) {
    const std::string text = test::file_text(f);
    const Certificate c = certificate_from_json(parse_json(text, f));
    EXPECT_EQ(certificate_to_json(c).dump(2) + "\n", text) << f;
  }
}

TEST(Certificate, ReadingGivesTheValuesTheDocumentSpells) {
  const Certificate c = certificate_from_json(hand_built());
  EXPECT_EQ(c.robots, 2);
  EXPECT_EQ(c.model.dimension, 1);
  EXPECT_EQ(c.model.multiplicity, Multiplicity::none);
  EXPECT_EQ(c.algorithm.name, "table");
  EXPECT_EQ(c.algorithm.params.at("outcomes"), "1/2:0,0;1/2:1,0");
  EXPECT_EQ(c.algorithm.robots, 2);
  EXPECT_EQ(c.initial, (Configuration{{Point(3, 0), Point(3, 0)}, {Point(3, 0), Point(3, 0)}}));

  ASSERT_EQ(c.prefix.size(), 2u);
  const auto& compute = std::get<PrefixCompute>(c.prefix[0]);
  EXPECT_EQ(compute.step.robot, 1);
  EXPECT_EQ(compute.step.frame, (Frame{Point(2, 0), Handedness::direct}));
  EXPECT_EQ(compute.outcome.probability, Rational(1, 2));
  EXPECT_EQ(compute.outcome.destination, Point(1, 0));
  EXPECT_EQ(compute.outcome.coins, Json(1));
  const auto& move = std::get<MoveStep>(c.prefix[1]);
  EXPECT_EQ(move.robot, 1);
  EXPECT_EQ(move.to, Point(5, 0));
  EXPECT_EQ(move.interrupt, Interrupt::no);
  EXPECT_EQ(c.entry.state, 0u);
  EXPECT_EQ(c.entry.map, (Similarity{Point(Rational(1, 2), 0), Point(Rational(-3, 2), 0), Handedness::direct}));

  ASSERT_EQ(c.states.size(), 5u);
  EXPECT_EQ(c.states[3].id, 3u);
  EXPECT_EQ(c.states[3].robots[1], (Robot{Point(0, 0), Point(-1, 0)}));
  ASSERT_EQ(c.strategy.size(), 5u);
  const auto& two = std::get<ComputeAction>(c.strategy[2].actions[1]);
  EXPECT_EQ(two.step.robot, 1);
  ASSERT_EQ(two.outcomes.size(), 2u);
  EXPECT_EQ(two.outcomes[1].next.state, 3u);
  EXPECT_TRUE(two.outcomes[1].coins.is_null());  // absent
  const auto& three = std::get<MoveAction>(c.strategy[3].actions[0]);
  EXPECT_EQ(three.step.to, Point(-1, 0));
  EXPECT_EQ(three.next.map, (Similarity{Point(-1, 0), Point(0, 0), Handedness::mirrored}));
  EXPECT_EQ(c.stats, (Json{{"built", "by hand"}}));
}

TEST(Certificate, InformationalFieldsAreKeptAsWrittenAndUnknownFieldsIgnored) {
  Json doc = hand_built();
  doc["prefix"][0]["outcome"]["coins"] = "many";
  doc["strategy"][0]["actions"][0]["outcomes"][0]["coins"] = 2.5;
  doc.erase("stats");
  doc["x-unknown"] = Json::array({1, "2"});
  doc["states"][0]["x-unknown"] = true;
  const Json back = certificate_to_json(certificate_from_json(doc));
  EXPECT_EQ(back["prefix"][0]["outcome"]["coins"], "many");
  EXPECT_EQ(back["strategy"][0]["actions"][0]["outcomes"][0]["coins"], 2.5);
  EXPECT_FALSE(back["strategy"][2]["actions"][0]["outcomes"][0].contains("coins"));
  EXPECT_FALSE(back.contains("stats"));
  EXPECT_FALSE(back.contains("x-unknown"));
  EXPECT_FALSE(back["states"][0].contains("x-unknown"));
}

TEST(Certificate, ValuesAreWrittenInTheirCanonicalSpelling) {
  Json doc = hand_built();
  doc["entry"]["map"]["a"] = "2/4,0/7";
  doc["model"]["min_move"] = "-0";
  const Certificate c = certificate_from_json(doc);
  const Json back = certificate_to_json(c);
  EXPECT_EQ(back["entry"]["map"]["a"], "1/2,0");
  EXPECT_EQ(back["model"]["min_move"], "0");
  // What is written reads back as the same certificate.
  EXPECT_EQ(certificate_to_json(certificate_from_json(back)), back);
}

TEST(Certificate, PrefixStepsAreReadAlone) {
  const Json doc = hand_built();
  const PrefixStep s = prefix_step_from_json(doc["prefix"][1], 2, "prefix[1]");
  EXPECT_EQ(std::get<MoveStep>(s).to, Point(5, 0));
  try {
    prefix_step_from_json(doc["prefix"][1], 1, "path[1]");
    ADD_FAILURE() << "robot 1 of 1 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "path[1].robot: 1 is out of range (expected an integer from 0 to 0)");
  }
}

TEST(Certificate, AnInterruptStopsTheRead) {
  std::atomic<bool> flag{true};
  EXPECT_THROW(certificate_from_json(hand_built(), &flag), Interrupted);
  flag = false;
  EXPECT_NO_THROW(certificate_from_json(hand_built(), &flag));
}

// -- malformed documents: the message names the field ------------------------------

struct Malformed {
  const char* pointer;  ///< the JSON pointer of the changed value
  Json value;           ///< its new value; a discarded value erases it
  const char* message;  ///< the whole message
};

/// A discarded value: the case erases the member.
Json erased() { return Json(Json::value_t::discarded); }

void expect_messages(const std::vector<Malformed>& cases) {
  for (const Malformed& c : cases) {
    Json doc = hand_built();
    const Json::json_pointer at(c.pointer);
    if (c.value.is_discarded()) {
      doc[at.parent_pointer()].erase(at.back());
    } else {
      doc[at] = c.value;
    }
    EXPECT_EQ(read_error(doc), c.message) << c.pointer << " = " << c.value.dump();
  }
}

TEST(Certificate, MalformedDocumentsAndTheirParts) {
  EXPECT_EQ(read_error(Json::array()), "certificate: expected a JSON object, got an array");
  expect_messages({
      {"/format", erased(), "certificate: missing field 'format'"},
      {"/format", "ascat-witness/2", "format: expected \"ascat-witness/1\", got \"ascat-witness/2\""},
      {"/model", "x", "model: missing field 'dimension'"},
      {"/model/vision", "yes", "model.vision: expected true or false, got \"yes\""},
      {"/model/min_move", "-1", "model.min_move: must be >= 0"},
      {"/algorithm", 3, "algorithm: expected an object, got 3"},
      {"/algorithm/name", 1, "algorithm.name: expected a string, got 1"},
      {"/algorithm/params", erased(), "algorithm: missing field 'params'"},
      {"/algorithm/params", Json::array(), "algorithm.params: expected an object of strings, got an array"},
      {"/algorithm/params/outcomes", 1, "algorithm.params.outcomes: expected a string, got 1"},
      {"/model/robots", 3, "initial: 2 robots, but model.robots is 3"},
      {"/initial", Json::object(), "initial: expected a non-empty array of robots"},
      {"/initial/0", "0,0", "initial[0]: missing field 'l'"},
      {"/entry", erased(), "certificate: missing field 'entry'"},
      {"/entry", Json::array(), "entry: expected an object, got an array"},
      {"/entry/map/a", "0,0", "entry.map.a: a similarity needs a != 0"},
      {"/stats", 7, "(no InputError)"},
  });
}

TEST(Certificate, MalformedPrefixSteps) {
  expect_messages({
      {"/prefix", Json::object(), "certificate.prefix: expected an array, got an object"},
      {"/prefix/0", 7, "prefix[0]: expected an object, got 7"},
      {"/prefix/0/kind", "jump", "prefix[0].kind: unknown kind 'jump' (expected \"compute\" or \"move\")"},
      {"/prefix/0/kind", 1, "prefix[0].kind: expected \"compute\" or \"move\", got 1"},
      {"/prefix/0/frame", erased(), "prefix[0]: missing field 'frame'"},
      {"/prefix/0/outcome", erased(), "prefix[0]: missing field 'outcome'"},
      {"/prefix/0/outcome", "x", "prefix[0].outcome: expected an object, got \"x\""},
      {"/prefix/0/outcome/probability", "1/0", "prefix[0].outcome.probability: rational '1/0' has a zero denominator"},
      {"/prefix/0/outcome/destination", erased(), "prefix[0].outcome: missing field 'destination'"},
      {"/prefix/1/interrupt", "no", "prefix[1].interrupt: expected true or false, got \"no\""},
      {"/prefix/1/to", 5, "prefix[1].to: expected a point string \"x,y\", got 5"},
  });
}

TEST(Certificate, MalformedStatesAndActions) {
  expect_messages({
      {"/states", 0, "certificate.states: expected an array, got 0"},
      {"/states/0", "s", "states[0]: expected an object, got \"s\""},
      {"/states/0/id", "zero", "states[0].id: expected an integer from 0 to 9007199254740991, got \"zero\""},
      {"/states/2/robots/1/l", "0;0", "states[2].robots[1].l: malformed point '0;0' (expected x,y)"},
      {"/states/0/robots", Json::array({Json{{"l", "0,0"}, {"d", "0,0"}}}), "states[0].robots: 1 robots, but model.robots is 2"},
      {"/strategy/0/actions", Json::object(), "strategy[0].actions: expected an array, got an object"},
      {"/strategy/1/actions/0/kind", "jump", "strategy[1].actions[0].kind: unknown kind 'jump' (expected \"compute\" or \"move\")"},
      {"/strategy/1/actions/0/interrupt", erased(), "strategy[1].actions[0]: missing field 'interrupt'"},
      {"/strategy/1/actions/0/next/map/mirror", erased(), "strategy[1].actions[0].next.map: missing field 'mirror'"},
      {"/strategy/0/actions/0/frame/mirror", 0, "strategy[0].actions[0].frame.mirror: expected true or false, got 0"},
      {"/strategy/0/actions/0/outcomes", Json::object(), "strategy[0].actions[0].outcomes: expected an array, got an object"},
      {"/strategy/0/actions/0/outcomes/1", 5, "strategy[0].actions[0].outcomes[1]: expected an object, got 5"},
      {"/strategy/0/actions/0/outcomes/1/probability", "1/0",
       "strategy[0].actions[0].outcomes[1].probability: rational '1/0' has a zero denominator"},
      {"/strategy/0/actions/0/outcomes/1/next", erased(), "strategy[0].actions[0].outcomes[1]: missing field 'next'"},
  });
}

TEST(Certificate, IntegerFieldsAreRangeCheckedNeverTruncated) {
  expect_messages({
      {"/model/robots", std::uint64_t{4294967298}, "model.robots: 4294967298 is out of range (expected an integer from 1 to 1000)"},
      {"/model/robots", 2.0, "model.robots: expected an integer from 1 to 1000, got 2.0"},
      {"/model/robots", "2", "model.robots: expected an integer from 1 to 1000, got \"2\""},
      {"/model/robots", -2, "model.robots: -2 is out of range (expected an integer from 1 to 1000)"},
      {"/model/robots", 1001, "model.robots: 1001 is out of range (expected an integer from 1 to 1000)"},
      {"/model/dimension", std::uint64_t{4294967297}, "model.dimension: 4294967297 is out of range (expected an integer from 1 to 2)"},
      {"/model/dimension", 1.0, "model.dimension: expected an integer from 1 to 2, got 1.0"},
      {"/states/0/id", -1, "states[0].id: -1 is out of range (expected an integer from 0 to 9007199254740991)"},
      {"/states/0/id", std::uint64_t{1} << 53, "states[0].id: 9007199254740992 is out of range (expected an integer from 0 to 9007199254740991)"},
      {"/states/0/id", 0.0, "states[0].id: expected an integer from 0 to 9007199254740991, got 0.0"},
      {"/entry/state", -1, "entry.state: -1 is out of range (expected an integer from 0 to 9007199254740991)"},
      {"/strategy/1/state", true, "strategy[1].state: expected an integer from 0 to 9007199254740991, got true"},
      {"/strategy/1/actions/0/next/state", UINT64_MAX,
       "strategy[1].actions[0].next.state: 18446744073709551615 is out of range (expected an integer from 0 to 9007199254740991)"},
      {"/strategy/0/actions/0/outcomes/1/next/state", nullptr,
       "strategy[0].actions[0].outcomes[1].next.state: expected an integer from 0 to 9007199254740991, got null"},
      {"/strategy/0/actions/0/robot", 2, "strategy[0].actions[0].robot: 2 is out of range (expected an integer from 0 to 1)"},
      {"/strategy/0/actions/0/robot", -1, "strategy[0].actions[0].robot: -1 is out of range (expected an integer from 0 to 1)"},
      {"/strategy/0/actions/0/robot", std::uint64_t{4294967296},
       "strategy[0].actions[0].robot: 4294967296 is out of range (expected an integer from 0 to 1)"},
      {"/strategy/0/actions/0/robot", 0.5, "strategy[0].actions[0].robot: expected an integer from 0 to 1, got 0.5"},
      {"/prefix/1/robot", 2, "prefix[1].robot: 2 is out of range (expected an integer from 0 to 1)"},
  });
}

TEST(Certificate, LongValuesAreCutInMessages) {
  Json doc = hand_built();
  doc["strategy"][1]["actions"][0]["to"] = std::string(100000, '3') + ";0";
  const std::string m = read_error(doc);
  EXPECT_EQ(m.rfind("strategy[1].actions[0].to: malformed point '3333", 0), 0u) << m.substr(0, 200);
  EXPECT_NE(m.find("(100002 chars)"), std::string::npos) << m.substr(0, 200);
  EXPECT_LT(m.size(), 200u) << m.substr(0, 300);
  doc = hand_built();
  doc["algorithm"]["params"][std::string(1000, 'k')] = 1;
  const std::string k = read_error(doc);
  EXPECT_EQ(k.rfind("algorithm.params.kkkk", 0), 0u) << k.substr(0, 200);
  EXPECT_LT(k.size(), 200u) << k.substr(0, 300);
}

}  // namespace
}  // namespace ascat
