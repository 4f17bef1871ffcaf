// JSON spelling of exact values: round trips and errors naming the field.
#include "engine/io/json_io.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "ascat_json_io_" + std::to_string(::getpid()) + "_" + name;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

template <class F>
void expect_input_error(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error, expected one naming " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(JsonIo, Spelling) {
  EXPECT_EQ(to_json(q(-3, 4)).dump(), "\"-3/4\"");
  EXPECT_EQ(to_json(Point(q(1, 2), q(5))).dump(), "\"1/2,5\"");
  EXPECT_EQ(to_json(Robot{pt(0, 0), pt(1, 0)}).dump(), R"({"l":"0,0","d":"1,0"})");
  EXPECT_EQ(to_json(Frame{pt(0, 2), Handedness::mirrored}).dump(), R"({"z":"0,2","mirror":true})");
  EXPECT_EQ(to_json(Similarity{pt(1, 1), pt(0, -1), Handedness::direct}).dump(),
            R"({"a":"1,1","b":"0,-1","mirror":false})");
  Model m;
  m.dimension = 1;
  m.vision = Vision::locations;
  m.moves = Moves::flexible;
  m.min_move = q(1, 10);
  EXPECT_EQ(model_to_json(m, 4).dump(),
            R"({"dimension":1,"robots":4,"vision":true,"multiplicity":"weak-local","moves":"flexible","min_move":"1/10"})");
}

TEST(JsonIo, RoundTrips) {
  const Rational r(mpz_class("-123456789012345678901234567891"), mpz_class("7"));
  EXPECT_EQ(rational_from_json(to_json(r), "r"), r);
  const Point p(q(-1, 3), q(22, 7));
  EXPECT_EQ(point_from_json(to_json(p), "p"), p);
  const Configuration c = {{pt(0, 0), pt(1, 0)}, {Point(q(1, 2), q(-1, 2)), Point(q(1, 2), q(-1, 2))}};
  EXPECT_EQ(configuration_from_json(to_json(c), "c"), c);
  for (Handedness h : {Handedness::direct, Handedness::mirrored}) {
    const Similarity s{Point(q(3, 5), q(-4, 5)), pt(2, 7), h};
    EXPECT_EQ(similarity_from_json(to_json(s), "s"), s);
    const Frame f{pt(-2, 1), h};
    EXPECT_EQ(frame_from_json(to_json(f), "f"), f);
  }
  Model m;
  m.dimension = 1;
  m.vision = Vision::locations;
  m.multiplicity = Multiplicity::none;
  m.moves = Moves::flexible;
  m.min_move = q(3, 8);
  int robots = 0;
  const Model back = model_from_json(model_to_json(m, 6), robots, "model");
  EXPECT_EQ(robots, 6);
  EXPECT_EQ(back.dimension, 1);
  EXPECT_EQ(back.vision, Vision::locations);
  EXPECT_EQ(back.multiplicity, Multiplicity::none);
  EXPECT_EQ(back.moves, Moves::flexible);
  EXPECT_EQ(back.min_move, q(3, 8));
  // Through text.
  EXPECT_EQ(configuration_from_json(Json::parse(to_json(c).dump()), "c"), c);
}

TEST(JsonIo, MalformedValuesNameTheField) {
  expect_input_error([] { rational_from_json(Json(3), "model.min_move"); }, "model.min_move");
  expect_input_error([] { rational_from_json(Json("1/0"), "model.min_move"); }, "model.min_move");
  expect_input_error([] { rational_from_json(Json("1/0"), "x"); }, "'1/0'");
  expect_input_error([] { point_from_json(Json("1;2"), "states[3].l"); }, "states[3].l");
  expect_input_error([] { point_from_json(Json::array({1, 2}), "where"); }, "where");
  expect_input_error([] { robot_from_json(Json::parse(R"({"l":"0,0"})"), "initial[1]"); }, "initial[1]: missing field 'd'");
  expect_input_error([] { robot_from_json(Json::parse(R"({"l":"0,0","d":"x"})"), "initial[1]"); }, "initial[1].d");
  expect_input_error([] { robot_from_json(Json("0,0"), "initial[0]"); }, "missing field 'l'");
  expect_input_error([] { configuration_from_json(Json::array(), "initial"); }, "initial");
  expect_input_error([] { configuration_from_json(Json::object(), "initial"); }, "non-empty array");
  expect_input_error([] { configuration_from_json(Json::parse(R"([{"l":"0,0","d":"0,0"},{"l":"1,0"}])"), "initial"); },
                     "initial[1]");
  expect_input_error([] { similarity_from_json(Json::parse(R"({"a":"0,0","b":"1,1","mirror":false})"), "map"); },
                     "map.a");
  expect_input_error([] { similarity_from_json(Json::parse(R"({"a":"1,0","b":"1,1"})"), "map"); },
                     "missing field 'mirror'");
  expect_input_error([] { similarity_from_json(Json::parse(R"({"a":"1,0","b":"1,1","mirror":1})"), "map"); },
                     "map.mirror");
  expect_input_error([] { frame_from_json(Json::parse(R"({"z":"1,0","mirror":"no"})"), "frame"); }, "frame.mirror");
  expect_input_error([] { frame_from_json(Json::parse(R"({"mirror":false})"), "frame"); }, "missing field 'z'");
}

TEST(JsonIo, FieldsOfObjects) {
  const Json j = Json::parse(R"({"a":1})");
  EXPECT_EQ(field(j, "a", "x"), Json(1));
  EXPECT_EQ(&object_from_json(j, "x"), &j);
  expect_input_error([&] { field(j, "b", "x"); }, "x: missing field 'b'");
  expect_input_error([] { field(Json(3), "b", "x"); }, "x: missing field 'b'");
  expect_input_error([] { object_from_json(Json(3), "entry"); }, "entry: expected an object, got 3");
  expect_input_error([] { object_from_json(Json(std::string(100, 'q')), "entry"); }, "(100 chars)");
}

TEST(JsonIo, MalformedModel) {
  const Json good = model_to_json(Model{}, 3);
  auto with = [&](const char* key, Json value) {
    Json j = good;
    j[key] = std::move(value);
    return j;
  };
  auto without = [&](const char* key) {
    Json j = good;
    j.erase(key);
    return j;
  };
  int n = 0;
  expect_input_error([&] { model_from_json(with("dimension", 3), n, "model"); }, "model.dimension");
  expect_input_error([&] { model_from_json(with("dimension", "2"), n, "model"); }, "model.dimension");
  expect_input_error([&] { model_from_json(with("robots", 0), n, "model"); }, "model.robots");
  expect_input_error([&] { model_from_json(with("vision", "yes"), n, "model"); }, "model.vision");
  expect_input_error([&] { model_from_json(with("multiplicity", "strong"), n, "model"); }, "strong");
  expect_input_error([&] { model_from_json(with("moves", "jumpy"), n, "model"); }, "jumpy");
  expect_input_error([&] { model_from_json(with("moves", 1), n, "model"); }, "model");
  expect_input_error([&] { model_from_json(with("min_move", "-1/2"), n, "model"); }, "model.min_move");
  expect_input_error([&] { model_from_json(with("min_move", "abc"), n, "model"); }, "model.min_move");
  for (const char* key : {"dimension", "robots", "vision", "multiplicity", "moves", "min_move"}) {
    expect_input_error([&] { model_from_json(without(key), n, "model"); }, std::string("missing field '") + key + "'");
  }
}

TEST(JsonIo, Files) {
  const std::string array = temp_path("array.json"), cert = temp_path("cert.json"), obj = temp_path("obj.json"),
                    none = temp_path("none.json"), broken = temp_path("broken.json");
  write(array, R"([{"l":"0,0","d":"0,0"},{"l":"1/2,0","d":"1,0"}])");
  write(cert, R"({"format":"x","initial":[{"l":"2,2","d":"2,2"}]})");
  write(obj, R"({"robots":[{"l":"3,0","d":"3,0"},{"l":"3,0","d":"3,0"}]})");
  write(none, R"({"states":[]})");
  write(broken, R"([{"l":"0,0",)");
  const Configuration a = read_configuration_file(array);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].l, Point(q(1, 2), q(0)));
  EXPECT_EQ(a[1].d, pt(1, 0));
  EXPECT_EQ(read_configuration_file(cert), (Configuration{{pt(2, 2), pt(2, 2)}}));
  EXPECT_EQ(read_configuration_file(obj).size(), 2u);
  expect_input_error([&] { read_configuration_file(none); }, none);
  expect_input_error([&] { read_configuration_file(broken); }, "not valid JSON");
  expect_input_error([&] { read_json_file(temp_path("missing.json")); }, "cannot be read");
  for (const std::string& f : {array, cert, obj, none, broken}) std::remove(f.c_str());
}

TEST(JsonIo, WriteFileAtomically) {
  const std::string path = temp_path("out.txt");
  write_file_atomically(path, "hello\n");
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s, "hello\n");
  EXPECT_FALSE(std::ifstream(path + ".tmp-ascat").good());
  write_file_atomically(path, "again");
  std::ifstream in2(path);
  std::string t((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_EQ(t, "again");
  std::remove(path.c_str());
  expect_input_error([] { write_file_atomically("/nonexistent-dir-ascat/x.txt", "x"); }, "cannot write");
}


// -- parse_json: the bounded reader ------------------------------------------------

std::string message_of(const std::string& text) {
  try {
    parse_json(text, "certificate 'c.json'");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ParseJson, BuildsWhatNlohmannBuilds) {
  for (const char* text : {R"({"b": 1, "a": [true, null, -3, 18446744073709551615, 2.5, "x\u00e9"], "c": {}})",
                           R"([[], {}, [[1]], {"k": {"k": []}}])", "\"s\"", "0", "-0", "1e300", " [1, 2] "}) {
    const Json ours = parse_json(text, "t");
    const Json theirs = Json::parse(text);
    EXPECT_EQ(ours, theirs) << text;
    EXPECT_EQ(ours.dump(), theirs.dump()) << text;  // also the key order and the number types
  }
}

TEST(ParseJson, BoundsTheDepth) {
  const auto nested = [](std::size_t n) { return std::string(n, '[') + std::string(n, ']'); };
  EXPECT_NO_THROW(parse_json(nested(kMaxJsonDepth), "t"));
  EXPECT_NE(message_of(nested(kMaxJsonDepth + 1)).find("certificate 'c.json': nesting deeper than 64 levels"),
            std::string::npos)
      << message_of(nested(kMaxJsonDepth + 1));
  // Far deeper than any stack: refused before anything recursive runs.
  const std::string m = message_of(nested(100000));
  EXPECT_NE(m.find("nesting deeper than 64 levels of arrays and objects (at [0][0][0]"), std::string::npos) << m;
  EXPECT_LT(m.size(), 200u) << m;
  EXPECT_NE(message_of(std::string(100000, '[')).find("nesting deeper than 64 levels"), std::string::npos);
  EXPECT_NE(message_of("{\"a\": {\"b\": " + nested(70) + "}}").find("(at a.b[0][0]"), std::string::npos)
      << message_of("{\"a\": {\"b\": " + nested(70) + "}}");
}

TEST(ParseJson, RefusesRepeatedKeys) {
  EXPECT_NE(message_of(R"({"model": {"robots": 3, "robots": 4}})")
                .find("certificate 'c.json': key 'robots' appears twice in the object at model"),
            std::string::npos)
      << message_of(R"({"model": {"robots": 3, "robots": 4}})");
  EXPECT_NE(message_of(R"({"a": 1, "a": 1})").find("appears twice in the object at the top level"), std::string::npos);
  EXPECT_NE(message_of(R"({"s": [{"x": 1}, {"y": 1, "y": 2}]})").find("at s[1]"), std::string::npos)
      << message_of(R"({"s": [{"x": 1}, {"y": 1, "y": 2}]})");
  // The same key in different objects is fine; so are many keys in one.
  EXPECT_NO_THROW(parse_json(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}]})", "t"));
  std::string many = "{";
  for (int i = 0; i < 20000; ++i) many += (i ? ",\"" : "\"") + std::to_string(i) + "\": " + std::to_string(i);
  EXPECT_EQ(parse_json(many + "}", "t").size(), 20000u);
  EXPECT_NE(message_of(many + ", \"19999\": 0}").find("key '19999' appears twice"), std::string::npos);
}

TEST(ParseJson, NumbersBeyondADoubleAreBadInput) {
  for (const char* n : {"1e400", "-1e400", "1E+999"}) {
    const std::string m = message_of(std::string("{\"min_move\": ") + n + "}");
    EXPECT_NE(m.find(std::string("certificate 'c.json': number '") + n + "' near byte"), std::string::npos) << m;
    EXPECT_NE(m.find("is out of range (beyond a double"), std::string::npos) << m;
  }
  const std::string digits(100000, '9');
  const std::string m = message_of("[" + digits + "e400]");
  EXPECT_NE(m.find("(100004 chars)"), std::string::npos) << m.substr(0, 300);
  EXPECT_LT(m.size(), 250u) << m.substr(0, 300);
  // Tiny numbers underflow to 0, which is a double: accepted.
  EXPECT_NO_THROW(parse_json("[1e-400]", "t"));
}

TEST(ParseJson, SyntaxErrorsQuoteTheInputCut) {
  EXPECT_NE(message_of("{ not json").find("certificate 'c.json' is not valid JSON (parse error at line 1, column 4"),
            std::string::npos)
      << message_of("{ not json");
  // A string with a bad escape at its end: the whole string is the token.
  const std::string m = message_of("[\"" + std::string(100000, 'x') + "\\q\"]");
  EXPECT_NE(m.find("last read: '\"xxxxxxxx"), std::string::npos) << m.substr(0, 300);
  EXPECT_NE(m.find("(100003 chars)"), std::string::npos) << m.substr(0, 300);
  EXPECT_LT(m.size(), 300u) << m.substr(0, 300);
  for (const std::string& bad : {std::string(""), std::string("[1] 2"), std::string("[1,]"), std::string("{\"a\" 1}"),
                                 std::string("/* c */ 1"), std::string("\"\xff\""), std::string("[\"a\nb\"]")}) {
    const std::string e = message_of(bad);
    EXPECT_NE(e.find("is not valid JSON"), std::string::npos) << bad << ": " << e;
    for (char c : e) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "control character in: " << e;
  }
}

TEST(ParseJson, PollsTheInterruptFlag) {
  std::string big = "[";
  for (int i = 0; i < 100000; ++i) big += (i ? ",0" : "0");
  big += "]";
  std::atomic<bool> flag{true};
  EXPECT_THROW(parse_json(big, "t", &flag), Interrupted);
  flag = false;
  EXPECT_EQ(parse_json(big, "t", &flag).size(), 100000u);
  // A short document may end before the first poll.
  flag = true;
  EXPECT_NO_THROW(parse_json("[1, 2]", "t", &flag));
}

TEST(JsonIo, IntegerFromJsonChecksTheRangeWithoutTruncating) {
  EXPECT_EQ(integer_from_json(Json(7), "x", 0, 10), 7);
  EXPECT_EQ(integer_from_json(Json(-7), "x", -10, 10), -7);
  EXPECT_EQ(integer_from_json(Json(INT64_MIN), "x", INT64_MIN, INT64_MAX), INT64_MIN);
  EXPECT_EQ(integer_from_json(Json(std::uint64_t{INT64_MAX}), "x", 0, INT64_MAX), INT64_MAX);
  expect_input_error([] { integer_from_json(Json(std::uint64_t{4294967299}), "model.robots", 1, 1000); },
                     "model.robots: 4294967299 is out of range (expected an integer from 1 to 1000)");
  expect_input_error([] { integer_from_json(Json(UINT64_MAX), "n", 0, INT64_MAX); }, "n: 18446744073709551615 is out of range");
  expect_input_error([] { integer_from_json(Json(0), "n", 1, 5); }, "n: 0 is out of range");
  expect_input_error([] { integer_from_json(Json(-1), "n", 0, 5); }, "n: -1 is out of range");
  expect_input_error([] { integer_from_json(Json(2.0), "n", 0, 5); }, "n: expected an integer from 0 to 5, got 2.0");
  expect_input_error([] { integer_from_json(Json("2"), "n", 0, 5); }, "got \"2\"");
  expect_input_error([] { integer_from_json(Json(true), "n", 0, 5); }, "got true");
  expect_input_error([] { integer_from_json(Json::array(), "n", 0, 5); }, "got an array");
  expect_input_error([] { integer_from_json(Json(std::string(1000, 'x')), "n", 0, 5); }, "(1000 chars)");
}

TEST(JsonIo, ModelIntegersAreNeverTruncated) {
  const Json good = model_to_json(Model{}, 3);
  int n = 0;
  Json j = good;
  j["robots"] = std::uint64_t{4294967299};  // 3 in 32 bits
  expect_input_error([&] { model_from_json(j, n, "model"); }, "model.robots: 4294967299 is out of range");
  j = good;
  j["dimension"] = std::uint64_t{4294967298};  // 2 in 32 bits
  expect_input_error([&] { model_from_json(j, n, "model"); }, "model.dimension: 4294967298 is out of range");
  j = good;
  j["robots"] = 3.0;
  expect_input_error([&] { model_from_json(j, n, "model"); }, "model.robots: expected an integer from 1 to 1000, got 3.0");
  j = good;
  j["robots"] = 1000;
  EXPECT_NO_THROW(model_from_json(j, n, "model"));
  EXPECT_EQ(n, 1000);
  j["robots"] = 1001;
  expect_input_error([&] { model_from_json(j, n, "model"); }, "model.robots: 1001 is out of range");
}

TEST(JsonIo, ReadJsonFileRefusesDirectoriesAndFifosWithoutBlocking) {
  const std::string dir = temp_path("dir");
  ASSERT_EQ(::mkdir(dir.c_str(), 0700), 0);
  expect_input_error([&] { read_json_file(dir, "certificate"); }, "certificate '" + dir + "': is a directory");
  const std::string fifo = temp_path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_input_error([&] { read_json_file(fifo, "certificate"); }, "certificate '" + fifo + "': is not a regular file");
  expect_input_error([&] { read_configuration_file(fifo); }, "--start file '" + fifo + "': is not a regular file");
  ::rmdir(dir.c_str());
  std::remove(fifo.c_str());
  const std::string deep = temp_path("deep.json");
  write(deep, std::string(100000, '[') + std::string(100000, ']'));
  expect_input_error([&] { read_configuration_file(deep); }, "--start file '" + deep + "': nesting deeper than 64 levels");
  std::remove(deep.c_str());
}

}  // namespace
}  // namespace ascat
