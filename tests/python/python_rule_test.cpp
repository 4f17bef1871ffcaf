// The `python` algorithm source in an embedded interpreter: what a rule's
// class declares becomes the entry, the answers are exact and asked once
// per distinct view (from several threads too), malformed answers are
// AlgorithmFailures naming the view, and a changed file is refused.
#include "python/python_rule.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace ascat {
namespace {

namespace fs = std::filesystem;

/// A rule file in a fresh folder of its own.
std::string rule_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ascat-python-rule-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kCounting = R"(
from fractions import Fraction
calls = []
class Half:
    """half a unit to the right, or stay"""
    dimension = [1, 2]
    vision = True
    multiplicity = False
    parameters = {"step": "1/2"}
    def __init__(self, step):
        self.step = Fraction(step)
    def distribution(self, view):
        calls.append(len(view.occupied))
        return [(Fraction(1, 2), (self.step, 0)), (Fraction(1, 2), (0, 0), 1)]
class Count:
    dimension = 1
    vision = False
    def distribution(self, view):
        return [(Fraction(1), (len(calls), 0))]
)";

View line_view(std::vector<Point> occupied) { return View{1, std::nullopt, std::move(occupied)}; }

/// The message of the E that `f` throws; a test failure (and "") when it
/// throws none.
template <class E, class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing was thrown";
  return "";
}

/// Whether `text` holds `part`.
bool holds(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class PythonRule : public ::testing::Test {
protected:
  static void SetUpTestSuite() { python::register_python_source(python::Interpreter::embedded); }
};

TEST_F(PythonRule, TheClassDeclaresTheEntry) {
  const std::string file = rule_file("counting.py", kCounting);
  const AlgorithmEntry e = find_algorithm("python:" + file + ":Half");
  EXPECT_EQ(e.name, "python:" + file + ":Half");
  EXPECT_EQ(e.paper, "half a unit to the right, or stay");
  EXPECT_EQ(e.sensors, "vision");
  EXPECT_EQ(e.dimensions, "1, 2");
  ASSERT_EQ(e.parameters.size(), 2u);
  EXPECT_EQ(e.parameters[0].name, "step");
  EXPECT_EQ(e.parameters[0].default_value, std::optional<std::string>("1/2"));
  EXPECT_EQ(e.parameters[1].name, "file-sha256");
  EXPECT_EQ(e.parameters[1].default_value->size(), 64u);
  const auto a = make_algorithm(AlgorithmSpec{e.name, {{"step", "2/3"}}, 3});
  EXPECT_EQ(a->requirements().defaults.dimension, 1);
  EXPECT_EQ(a->requirements().vision, Vision::locations);
  // The spec that rebuilds it (a certificate's) holds the file's digest.
  EXPECT_EQ(a->spec().params.at("file-sha256"), *e.parameters[1].default_value);
  EXPECT_EQ(a->spec().params.at("step"), "2/3");
}

TEST_F(PythonRule, AnswersAreExactAndAskedOncePerView) {
  const std::string file = rule_file("counting.py", kCounting);
  const auto half = make_algorithm(AlgorithmSpec{"python:" + file + ":Half", {{"step", "2/3"}}, 3});
  const auto count = make_algorithm(AlgorithmSpec{"python:" + file + ":Count", {}, 3});
  const View v2 = line_view({Point{}, Point(Rational(1), Rational(0))});
  const View v3 = line_view({Point(Rational(-1), Rational(0)), Point{}, Point(Rational(1), Rational(0))});
  const Distribution d = half->distribution(v2);
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, Point(Rational(2, 3), Rational(0)));
  EXPECT_EQ(d.outcomes[0].probability, Rational(1, 2));
  EXPECT_EQ(d.outcomes[1].coins, Rational(1));
  // Eight threads ask for two views a hundred times each: Python is asked
  // twice (the first view was asked above).
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 100; ++i) half->distribution(i % 2 ? v2 : v3);
    });
  }
  for (std::thread& t : threads) t.join();
  const Distribution calls = count->distribution(line_view({Point{}}));
  EXPECT_EQ(calls.outcomes[0].destination, Point(Rational(2), Rational(0)));
}

TEST_F(PythonRule, AMalformedAnswerIsAnAlgorithmFailureNamingTheView) {
  const std::string file = rule_file("bad.py", R"(
from fractions import Fraction
class Bad:
    dimension = 2
    vision = False
    multiplicity = True
    def distribution(self, view):
        if view.others_here:
            return [(Fraction(1, 2), (0, 0)), (Fraction(1, 4), (1, 0))]
        raise KeyError('lonely')
)");
  const auto bad = make_algorithm(AlgorithmSpec{"python:" + file + ":Bad", {}, 2});
  {
    const std::string m = message_of<AlgorithmFailure>([&] { bad->distribution(View{2, true, std::nullopt}); });
    EXPECT_TRUE(holds(m, "on view (dimension 2, others here: yes)")) << m;
    EXPECT_TRUE(holds(m, "sum to 3/4, not 1")) << m;
  }
  {
    const std::string m = message_of<AlgorithmFailure>([&] { bad->distribution(View{2, false, std::nullopt}); });
    EXPECT_TRUE(holds(m, "raised KeyError: 'lonely'")) << m;
  }
}

TEST_F(PythonRule, AnInfiniteRuleDeclaresItsResidualMass) {
  const std::string file = rule_file("geometric.py", R"(
from fractions import Fraction
class Geometric:
    """hop 2^-i with probability 2^-i, the first max_outcomes of them"""
    dimension = 1
    vision = False
    multiplicity = True
    infinite = True
    def distribution(self, view):
        if not view.others_here:
            return [(Fraction(1), 0)]
        n = view.max_outcomes
        return {"outcomes": [(Fraction(1, 2 ** i), Fraction(1, 2 ** i)) for i in range(1, n + 1)],
                "residual": Fraction(1, 2 ** n)}
class Finite:
    dimension = 1
    vision = False
    multiplicity = True
    def distribution(self, view):
        return {"outcomes": [(Fraction(1, 2), 0)], "residual": Fraction(1, 2)}
)");
  const auto geometric = make_algorithm(AlgorithmSpec{"python:" + file + ":Geometric", {}, 2});
  EXPECT_TRUE(geometric->infinite());
  const Distribution d = geometric->distribution(View{1, true, std::nullopt}, Expansion{5});
  ASSERT_EQ(d.outcomes.size(), 5u);
  EXPECT_EQ(d.residual, Rational(1, 32));
  EXPECT_EQ(d.outcomes[4].destination, Point(Rational(1, 32), Rational(0)));
  // Another --max-outcomes is another answer, not the cached one.
  EXPECT_EQ(geometric->distribution(View{1, true, std::nullopt}, Expansion{3}).outcomes.size(), 3u);
  const auto finite = make_algorithm(AlgorithmSpec{"python:" + file + ":Finite", {}, 2});
  {
    const std::string m = message_of<AlgorithmFailure>([&] { finite->distribution(View{1, true, std::nullopt}); });
    EXPECT_TRUE(holds(m, "needs `infinite = True`")) << m;
  }
}

TEST_F(PythonRule, BadFilesAndClassesAreInputErrors) {
  const std::string file = rule_file("classes.py", R"(
class NoDimension:
    def distribution(self, view): return []
class NoMethod:
    dimension = 2
)");
  EXPECT_THROW(find_algorithm("python:" + file), InputError);
  EXPECT_THROW(find_algorithm("python:/no/such/file.py:X"), InputError);
  EXPECT_THROW(find_algorithm("python:" + file + ":Missing"), InputError);
  EXPECT_THROW(find_algorithm("python:" + file + ":NoDimension"), InputError);
  EXPECT_THROW(find_algorithm("python:" + file + ":NoMethod"), InputError);
  const std::string broken = rule_file("broken.py", "def broken(:\n");
  {
    const std::string m = message_of<InputError>([&] { find_algorithm("python:" + broken + ":X"); });
    EXPECT_TRUE(holds(m, "SyntaxError")) << m;
  }
}

TEST_F(PythonRule, AChangedFileIsRefused) {
  const std::string file = rule_file("changing.py", kCounting);
  const AlgorithmEntry before = find_algorithm("python:" + file + ":Half");
  const std::string sha = *before.parameters.back().default_value;
  std::ofstream(file, std::ios::app) << "# an edit\n";
  {
    const std::string m = message_of<InputError>(
        [&] { make_algorithm(AlgorithmSpec{"python:" + file + ":Half", {{"file-sha256", sha}}, 3}); });
    EXPECT_TRUE(holds(m, "has changed")) << m;
  }
  // Without a recorded digest the file is taken as it is now.
  EXPECT_NE(make_algorithm(AlgorithmSpec{"python:" + file + ":Half", {}, 3})->spec().params.at("file-sha256"), sha);
}

}  // namespace
}  // namespace ascat
