// The built-in questions of `ascat search --question`, those of
// questions.def in its order.  Each question's own file
// (engine/search/question_NAME.cpp) defines its factory; the list names it
// once (docs/extending.md, "Adding a question").
#include "engine/search/question.hpp"

namespace ascat {

#define ASCAT_QUESTION(name) std::unique_ptr<Question> make_##name##_question();
#include "engine/search/questions.def"
#undef ASCAT_QUESTION

const QuestionRegistry& questions() {
  static const QuestionRegistry registry = [] {
    QuestionRegistry r;
#define ASCAT_QUESTION(name) r.add(make_##name##_question());
#include "engine/search/questions.def"
#undef ASCAT_QUESTION
    return r;
  }();
  return registry;
}

}  // namespace ascat
