// `--question safe-zone`: from an APART start, can a shared location be
// reached?  A finite path answers it: the goal is an action with an outcome
// whose successor has two robots at one location.
#include "engine/search/question.hpp"

#include "geometry/errors.hpp"

namespace ascat {

namespace {

class SafeZoneQuestion final : public PathQuestion {
public:
  std::string name() const override { return "safe-zone"; }
  std::string description() const override { return "can the APART start configuration reach a shared location?"; }

  void check_start(const Configuration& start) const override {
    if (!is_apart(start)) {
      throw InputError("--question safe-zone needs an APART start (all robots idle at distinct locations), e.g. --start line");
    }
  }

  Explorer::Goal goal(const Configuration& start) const override {
    return [](const Configuration& c, const ExpandedAction& a) {
      for (const GeneratedOutcome& o : a.action.outcomes) {
        if (has_collision(successor(c, a.action, o))) return true;
      }
      return false;
    };
  }
};

}  // namespace

std::unique_ptr<Question> make_safe_zone_question() { return std::make_unique<SafeZoneQuestion>(); }

}  // namespace ascat
