// JSON spelling of exact values: round trips and errors naming the field.
#include "engine/json_io.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>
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
  expect_input_error([&] { read_json_file(temp_path("missing.json")); }, "cannot read file");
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

}  // namespace
}  // namespace ascat
