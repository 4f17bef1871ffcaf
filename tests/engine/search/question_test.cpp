// The question registry, and a question added exactly as docs/extending.md
// ("Adding a question") says: "gathering", can every robot end up at one
// location?  Its definition below is the whole of the recipe's new file;
// the registration line is the one the recipe adds to the registry.
#include "engine/search/question.hpp"

#include "engine/io/start.hpp"
#include "engine/search/search.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace ascat {

// --- The recipe's engine/search/question_gathering.cpp.

namespace {

class GatheringQuestion final : public PathQuestion {
public:
  std::string name() const override { return "gathering"; }
  std::string description() const override { return "can every robot end up at one location?"; }

  void check_start(const Configuration& start) const override {
    if (gathered(start)) throw InputError("--question gathering needs robots at two locations at least, e.g. --start line");
  }

  Explorer::Goal goal(const Configuration& start) const override {
    return [](const Configuration& c, const ExpandedAction& a) {
      for (const GeneratedOutcome& o : a.action.outcomes) {
        if (gathered(successor(c, a.action, o))) return true;
      }
      return false;
    };
  }

private:
  static bool gathered(const Configuration& c) {
    for (const Robot& r : c) {
      if (r.l != c.front().l) return false;
    }
    return true;
  }
};

// In the question's own file the factory is in namespace ascat, where the
// registry declares it; here it stays local to the test.
std::unique_ptr<Question> make_gathering_question() { return std::make_unique<GatheringQuestion>(); }

// --- Tests.

TEST(QuestionRegistry, TheBuiltInQuestionsInTheirOrder) {
  const QuestionRegistry& r = questions();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"scatter", "safe-zone", "new-multiplicity"}));
  EXPECT_EQ(r.names_text(), "scatter, safe-zone or new-multiplicity");
  EXPECT_EQ(r.find("gathering"), nullptr);
  ASSERT_NE(r.find("scatter"), nullptr);
  EXPECT_FALSE(r.find("scatter")->path_question());
  EXPECT_TRUE(r.find("safe-zone")->path_question());
  EXPECT_TRUE(r.find("new-multiplicity")->path_question());
  EXPECT_EQ(r.find("safe-zone")->description(), "can the APART start configuration reach a shared location?");
}

TEST(QuestionRegistry, ANameIsRegisteredOnce) {
  QuestionRegistry r;
  r.add(make_gathering_question());
  EXPECT_THROW(r.add(make_gathering_question()), std::logic_error);
  EXPECT_EQ(r.names_text(), "gathering");
}

TEST(QuestionRegistry, SafeZoneNeedsAnApartStart) {
  Rng rng(1);
  const Model m;
  EXPECT_THROW(questions().find("safe-zone")->check_start(make_start("together", 3, m, rng)), InputError);
  EXPECT_NO_THROW(questions().find("safe-zone")->check_start(make_start("line", 3, m, rng)));
}

/// The search `ascat search --question gathering` would run.
SearchOutcome gather(const Question& q, const AlgorithmSpec& spec, const Model& model) {
  const std::unique_ptr<Algorithm> a = make_algorithm(spec);
  SearchRequest r;
  r.question = &q;
  r.algorithm = a.get();
  r.model = model;
  Rng rng(1);
  r.start = make_start("line", spec.robots, model, rng);
  r.start_spec = "line";
  q.check_start(r.start);
  r.strategy = Strategy::fewest_robots;
  r.progress = false;
  return run_search_request(r);
}

TEST(AddingAQuestion, GatheringRunsAsTheRecipeRegistersIt) {
  QuestionRegistry registry = questions();
  registry.add(make_gathering_question());  // the recipe's registration line
  const Question* q = registry.find("gathering");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(registry.names_text(), "scatter, safe-zone, new-multiplicity or gathering");
  EXPECT_TRUE(q->path_question());

  // Theorem 10's table robot without multiplicity detection: two robots on
  // the line meet (with two robots, meeting is gathering), and the path
  // says how.
  const AlgorithmSpec table{"table", {{"outcomes", "1/2:0,0;1/2:1,0"}}, 2};
  Model blind = make_algorithm(table)->requirements().defaults;
  blind.multiplicity = Multiplicity::none;
  const SearchOutcome met = gather(*q, table, blind);
  EXPECT_EQ(met.verdict, Verdict::counterexample);
  ASSERT_TRUE(met.findings.path.is_array());
  EXPECT_GE(met.findings.path.size(), 1u);
  std::ostringstream text;
  const std::string none;
  q->report_text(QuestionReport{met.findings, met.stop, none, none}, ReportPlace::details, text);
  EXPECT_EQ(text.str().rfind("path (", 0), 0u) << text.str();

  // Algorithm 1 never lets two robots of the line meet, so three never
  // gather: every set of robots is searched, and the answer is complete.
  const AlgorithmSpec alg1{"alg1", {{"u", "alternating"}}, 3};
  const SearchOutcome never = gather(*q, alg1, make_algorithm(alg1)->requirements().defaults);
  EXPECT_EQ(never.verdict, Verdict::none_complete);
  EXPECT_EQ(never.strategy.searches, 7u);
}

}  // namespace
}  // namespace ascat
