// The built-in questions of `ascat search --question`, in the order of its
// help and messages.  Each question's own file (engine/question_<name>.cpp)
// defines its factory; registering a question is declaring that factory
// here and adding what it makes (docs/extending.md, "Adding a question").
#include "engine/question.hpp"

namespace ascat {

std::unique_ptr<Question> make_scatter_question();
std::unique_ptr<Question> make_safe_zone_question();
std::unique_ptr<Question> make_new_multiplicity_question();

const QuestionRegistry& questions() {
  static const QuestionRegistry registry = [] {
    QuestionRegistry r;
    r.add(make_scatter_question());
    r.add(make_safe_zone_question());
    r.add(make_new_multiplicity_question());
    return r;
  }();
  return registry;
}

}  // namespace ascat
