// Start configurations: together, line, stacks, random, files.
#include "engine/io/start.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;

Robot idle(long x, long y) { return {pt(x, y), pt(x, y)}; }

Model line() {
  Model m;
  m.dimension = 1;
  return m;
}

Configuration start(const std::string& spec, int robots, const Model& m = Model{}, std::uint64_t seed = 1) {
  Rng rng(seed);
  return make_start(spec, robots, m, rng);
}

template <class F>
void expect_input_error(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error, expected one mentioning " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "ascat_start_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Start, Together) {
  EXPECT_EQ(start("together", 3), Configuration(3, idle(0, 0)));
  EXPECT_EQ(start("together", 1), Configuration(1, idle(0, 0)));
  expect_input_error([] { start("together", 0); }, "--robots");
}

TEST(Start, Line) {
  EXPECT_EQ(start("line", 3), (Configuration{idle(0, 0), idle(1, 0), idle(2, 0)}));
  EXPECT_EQ(start("line", 2, line()), (Configuration{idle(0, 0), idle(1, 0)}));
  expect_input_error([] { start("line", -1); }, "--robots");
}

TEST(Start, Stacks) {
  const Configuration expected = {idle(0, 0), idle(0, 0), idle(1, 0), idle(1, 0), idle(1, 0)};
  EXPECT_EQ(start("stacks:2,3", 5), expected);
  EXPECT_EQ(start("stacks:2,3", 0), expected);  // robots not given
  EXPECT_EQ(start("stacks:1,1,2", 4, line()), (Configuration{idle(0, 0), idle(1, 0), idle(2, 0), idle(2, 0)}));
  expect_input_error([] { start("stacks:2,3", 4); }, "has 5 robots, but --robots is 4");
  for (const char* bad : {"stacks:", "stacks:2,,3", "stacks:0", "stacks:a", "stacks:2,", "stacks:-1", "stacks:1234567",
                          "stacks:99999999999999999999999"}) {
    expect_input_error([&] { start(bad, 0); }, "malformed stack size");
  }
}

TEST(Start, OversizedStacksAreCountedBeforeBeingBuilt) {
  // Ten stacks of 999999: counted, not built, and blamed on --start.
  std::string big = "stacks:999999";
  for (int i = 0; i < 9; ++i) big += ",999999";
  expect_input_error([&] { start(big, 0); }, "has more than 1000 robots");
  expect_input_error([&] { start_robot_count(big); }, "--start stacks:999999");
  expect_input_error([] { start("stacks:600,401", 0); }, "has more than 1000 robots");
  EXPECT_EQ(start("stacks:600,400", 0).size(), 1000u);
  EXPECT_EQ(start_robot_count("stacks:2,3"), 5);
  EXPECT_EQ(start_robot_count("together"), std::nullopt);
  EXPECT_EQ(start_robot_count("random"), std::nullopt);
  expect_input_error([] { start("together", 1001); }, "--robots must be between 1 and 1000");
}

TEST(Start, Random) {
  // 6 robots: grid {0..3}^2.
  const Configuration a = start("random", 6, Model{}, 42), b = start("random", 6, Model{}, 42);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 6u);
  bool differs = false;
  for (std::uint64_t seed = 1; seed < 20 && !differs; ++seed) differs = start("random", 6, Model{}, seed) != a;
  EXPECT_TRUE(differs);
  for (const Robot& r : a) {
    EXPECT_TRUE(r.idle());
    EXPECT_GE(r.l.x, 0);
    EXPECT_LE(r.l.x, 3);
    EXPECT_GE(r.l.y, 0);
    EXPECT_LE(r.l.y, 3);
    EXPECT_EQ(r.l.x.get_den(), 1);
  }
  // On the line y = 0; with 2 robots the grid is {0, 1}.
  for (std::uint64_t seed = 1; seed < 10; ++seed) {
    for (const Robot& r : start("random", 2, line(), seed)) {
      EXPECT_TRUE(r.l.is_real());
      EXPECT_TRUE(r.l.x == 0 || r.l.x == 1);
    }
  }
  expect_input_error([] { start("random", 0); }, "--robots");
}

TEST(Start, File) {
  const std::string f = temp_file("ok.json", R"([{"l":"0,0","d":"0,0"},{"l":"1/2,0","d":"1/2,0"},{"l":"0,0","d":"3,0"}])");
  const Configuration c = start(f, 3);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].l, Point(Rational(1, 2), Rational(0)));
  EXPECT_EQ(c[2].d, pt(3, 0));
  EXPECT_EQ(start(f, 0), c);               // robots not given
  EXPECT_EQ(start(f, 3, line()), c);       // real: fits the line
  expect_input_error([&] { start(f, 4); }, "has 3 robots, but --robots is 4");

  const std::string plane = temp_file("plane.json", R"({"robots":[{"l":"0,1","d":"0,1"}]})");
  EXPECT_EQ(start(plane, 1), (Configuration{idle(0, 1)}));
  expect_input_error([&] { start(plane, 1, line()); }, "off the real axis");

  const std::string broken = temp_file("broken.json", "[{");
  expect_input_error([&] { start(broken, 0); }, "not valid JSON");
  const std::string missing = ::testing::TempDir() + "ascat_start_no_such_file.json";
  expect_input_error([&] { start(missing, 0); }, "--start file '" + missing + "': cannot be read");
  // A directory is reported as one, under the option's name.
  expect_input_error([] { start(::testing::TempDir(), 0); }, "': is a directory");
  const std::string field = temp_file("field.json", R"([{"l":"0,0"}])");
  expect_input_error([&] { start(field, 0); }, "missing field 'd'");
  for (const std::string& p : {f, plane, broken, field}) std::remove(p.c_str());
}

TEST(Start, UnknownSpelling) {
  expect_input_error([] { start("circle", 3); }, "unknown --start 'circle'");
  expect_input_error([] { start("", 3); }, "unknown --start");
}

}  // namespace
}  // namespace ascat
