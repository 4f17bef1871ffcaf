#pragma once
/// \file question.hpp
/// The questions `ascat search` answers about the game it explores.  A
/// question says what the explorer looks for (a goal action for a question a
/// finite path answers, a probe of the partial graph for one that needs
/// fairness), what the analysis after the exploration finds, whether the
/// answer is a counterexample, and what it adds to the report.  The search
/// itself (engine/search/search.hpp) knows no question by name.
///
/// Adding a question: one file, engine/search/question_NAME.cpp, that defines
/// the question and its factory, and its line in engine/search/questions.def
/// (docs/extending.md, "Adding a question").

#include "engine/certificate/witness_writer.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/json_io.hpp"

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ascat {

/// What the analysis after the exploration found.  A limit reached inside
/// the analysis throws out of it and leaves what was found before.
struct Findings {
  bool counterexample = false;  ///< the question's answer is yes
  /// The phase running (then the last one run), which labels a limit
  /// reached in it: "analysis" (end components), "certificate" or "path".
  std::string phase = "analysis";
  bool analysed = false;  ///< the end-component analysis ran to its end
  std::size_t end_components = 0, good_end_components = 0;
  std::optional<Witness> witness;  ///< the certificate, when one was written
  Json path;                       ///< the replayed path's steps; null when none was
  Json initial;                    ///< the concrete start the path is replayed from; null when no path was
};

/// What a question's analysis reads: the last search and what it searched.
struct AnalysisInput {
  const Explorer& explorer;
  const Configuration& start;
  const Model& model;
  const Algorithm& algorithm;
  const Explorer::Goal& goal;  ///< the question's goal for this start (null for none)
  std::size_t threads = 1;     ///< of the end-component analysis (EndComponentOptions::threads)
};

/// Where a question's additions go in the report.  The order of the report
/// is fixed (scripts read it), so each addition has its place.
enum class ReportPlace {
  analysis,  ///< JSON: before `end_components`; text: after the `states:` line
  answer,    ///< JSON: after `arithmetic`; text: after the `arithmetic:` line
  details,   ///< text only: after the `checkpoint:` line, before the notes
};

/// What a question's report reads.
struct QuestionReport {
  const Findings& findings;
  StopReason stop;               ///< the limit that stopped the run, else the search's stop
  const std::string& stopped_in; ///< "search", "analysis", "certificate", "path"; empty when nothing stopped it
  const std::string& witness_file;  ///< where the certificate goes; empty when nowhere
};

class Question {
public:
  virtual ~Question() = default;
  /// The value of `--question` (lower case, words joined by '-').
  virtual std::string name() const = 0;
  /// The question in one sentence: the report's `question:` line.
  virtual std::string description() const = 0;
  /// True when a finite path answers it: a path in which only some robots
  /// act is an execution of them all, so the search may activate only some
  /// (--active, --strategy) and no certificate is written (the path is
  /// printed).  False when the answer needs fairness: every robot acts.
  virtual bool path_question() const = 0;
  /// Throws InputError (naming --question and --start) when the question
  /// cannot be asked of `start`.  Default: it can.
  virtual void check_start(const Configuration& start) const {}
  /// The explorer's goal for `start` (Explorer::explore): the search stops
  /// at the first expanded action for which it holds.  Default: none.
  virtual Explorer::Goal goal(const Configuration& start) const { return nullptr; }
  /// The explorer's probe of the partial graph (Explorer::explore), its
  /// analysis on `threads` threads.  Default: none.
  virtual Explorer::Probe probe(std::size_t threads) const { return nullptr; }
  /// Whether the question is unchanged by permuting the robots (it never
  /// names a robot, and needs every robot active), so that the search may
  /// take states modulo the robots' permutations (RobotSymmetry::robots)
  /// and the analysis follow the robots through the permutations.
  virtual bool robot_symmetric() const { return false; }
  /// Analyses the last search after its exploration, filling `found` as it
  /// goes (`found.phase` first).  Runs under the search's monitor: polls the
  /// installed StopSignal, and a limit reached throws LimitReached out of it.
  /// Cost: the question's; at most linear in the graph for the built-in ones.
  virtual void analyse(const AnalysisInput& in, Findings& found) const = 0;
  /// Adds the question's fields to the JSON report at `place`.  Default:
  /// none.
  virtual void report_json(const QuestionReport& r, ReportPlace place, Json& j) const {}
  /// Writes the question's lines of the text report at `place`, each ending
  /// in a newline.  Default: none.
  virtual void report_text(const QuestionReport& r, ReportPlace place, std::ostream& out) const {}
};

/// The base of the questions that a finite path answers: the question only
/// gives its name, its description and its goal (and check_start() when
/// needed); the analysis replays the path to the goal action in concrete
/// coordinates (engine/certificate/concrete_path.hpp), and the report prints it.
class PathQuestion : public Question {
public:
  bool path_question() const final { return true; }
  /// The counterexample when the search stopped at the goal, and its path:
  /// the goal action is the last state's (phase "path").  Cost: one
  /// breadth-first search of the graph and the replay of the path.
  void analyse(const AnalysisInput& in, Findings& found) const override;
  /// JSON `initial` (the concrete start configuration) then `path` (answer):
  /// together they replay on their own (`ascat render`).
  void report_json(const QuestionReport& r, ReportPlace place, Json& j) const override;
  /// The path's steps (details), or why it was not replayed (answer).
  void report_text(const QuestionReport& r, ReportPlace place, std::ostream& out) const override;
};

/// The questions by name, in the order of registration (the order of the
/// help and of the messages).
class QuestionRegistry {
public:
  /// Registers `q`.  Precondition: no question of that name is registered.
  void add(std::unique_ptr<const Question> q);
  /// The question named `name`, or nullptr.
  const Question* find(const std::string& name) const;
  /// The names, in the order of registration.
  std::vector<std::string> names() const;
  /// The names as a message lists them: "a, b or c".
  std::string names_text() const;

private:
  std::vector<std::shared_ptr<const Question>> questions_;
};

/// The registry of the built-in questions (engine/search/question_registry.cpp),
/// built once.  A copy may be extended with add() (tests do).
const QuestionRegistry& questions();

}  // namespace ascat
