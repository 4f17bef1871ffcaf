// `--question new-multiplicity`: can two robots that start at different
// locations come to share one?  The introduction's ASYNC example for dp09
// (a robot of the stack of 2 and one of the stack of 3 meet).  Robots are
// labelled, so "started apart" is a property of the labels: the question
// needs no history in the state, and a finite path answers it.
#include "engine/search/question.hpp"

namespace ascat {

namespace {

class NewMultiplicityQuestion final : public PathQuestion {
public:
  std::string name() const override { return "new-multiplicity"; }
  std::string description() const override {
    return "can two robots that start at different locations come to share one (a new multiplicity point)?";
  }

  Explorer::Goal goal(const Configuration& start) const override {
    return [start](const Configuration& c, const ExpandedAction& a) {
      // Only the acting robot changes, so a meeting new in the successor
      // involves it (an older one would have stopped the search when it
      // was made: every stored state but the start is made by an expanded
      // action, and the start has none, its robots being grouped by it).
      const std::size_t k = static_cast<std::size_t>(robot_of(a.action.step));
      for (const GeneratedOutcome& o : a.action.outcomes) {
        for (std::size_t i = 0; i < c.size(); ++i) {
          if (i != k && start[i].l != start[k].l && c[i].l == o.robot.l) return true;
        }
      }
      return false;
    };
  }
};

}  // namespace

std::unique_ptr<Question> make_new_multiplicity_question() { return std::make_unique<NewMultiplicityQuestion>(); }

}  // namespace ascat
