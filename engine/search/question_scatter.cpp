// `--question scatter`: can the scheduler keep two robots sharing a location
// infinitely often, fairly, with positive probability?  It can iff a
// reachable end component holds a state with a shared location and a
// Look-Compute of every robot (engine/analysis/good_end_component.hpp); the answer
// needs fairness, so every robot acts, and a yes comes with a certificate.
#include "engine/search/question.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/analysis/good_end_component.hpp"
#include "geometry/text_io.hpp"

#include <stdexcept>

namespace ascat {

namespace {

class ScatterQuestion final : public Question {
public:
  std::string name() const override { return "scatter"; }
  std::string description() const override {
    return "can the scheduler keep two robots sharing a location infinitely often, fairly, with positive "
           "probability?";
  }
  bool path_question() const override { return false; }
  // Collisions are label-free and fairness is checked robot by robot in
  // the lift (is_good_component() with symmetric_fairness()), and the
  // certificate is written lifted to labelled robots.
  bool robot_symmetric() const override { return true; }

  // An end component of the partial graph is one of the whole game (its
  // actions' outcomes are all explored), so a good one found while
  // exploring answers the question at once.
  Explorer::Probe probe(std::size_t threads) const override {
    return [threads](const GameGraph& partial) {
      return good_end_component(partial, end_components(partial, EndComponentOptions{threads})).has_value();
    };
  }

  void analyse(const AnalysisInput& in, Findings& found) const override {
    const Explorer& ex = in.explorer;
    const ExplorationStats& st = ex.stats();
    const GameGraph& g = ex.graph();
    // A probe that stopped the search has found a good end component: the
    // answer stands even if a limit stops the analysis of the whole graph.
    found.counterexample = st.stop == StopReason::goal;
    found.phase = "analysis";
    const EndComponents ec = end_components(g, EndComponentOptions{in.threads});
    found.end_components = ec.components.size();
    for (std::size_t i = 0; i < found.end_components; ++i) found.good_end_components += is_good_component(g, ec, i);
    found.analysed = true;
    const std::optional<std::size_t> c = good_end_component(g, ec);
    found.counterexample = c.has_value();
    if (!c) return;
    found.phase = "certificate";
    const Json wstats{{"states", st.states}, {"transitions", st.transitions}, {"complete", st.complete()}};
    found.witness = make_witness(ex, ec, *c, in.start, in.model, in.algorithm, wstats);
    if (sgn(in.model.min_move) > 0 && !found.witness->scale_consistent) {
      // Cannot happen with the translation quotient (the only one allowed
      // with min-move > 0); never report a shrinking loop as a
      // counterexample for delta > 0.
      throw std::logic_error("a certificate with a shrinking loop under min-move > 0");
    }
  }

  void report_json(const QuestionReport& r, ReportPlace place, Json& j) const override {
    const Findings& f = r.findings;
    if (place == ReportPlace::analysis) j["analysed"] = f.analysed;
    if (place == ReportPlace::answer && f.witness) {
      const Witness& w = *f.witness;
      j["witness"] = Json{{"states", w.states}, {"actions", w.actions}, {"prefix_steps", w.prefix_steps},
                          {"minimised", w.minimised}, {"loop_scale_squared", to_json(w.loop_scale2)}};
    }
  }

  void report_text(const QuestionReport& r, ReportPlace place, std::ostream& out) const override {
    const Findings& f = r.findings;
    if (place == ReportPlace::analysis && f.analysed) {
      out << "end components: " << f.end_components << " (good: " << f.good_end_components << ")\n";
    } else if (place == ReportPlace::analysis) {
      out << "end components: not analysed (stopped: " << to_string(r.stop)
          << (r.stopped_in == "search" ? " during the search" : " during the analysis") << ")\n";
    } else if (place == ReportPlace::answer && f.witness) {
      const Witness& w = *f.witness;
      out << "witness: " << (r.witness_file.empty() ? std::string("(not written)") : r.witness_file) << ": "
          << w.states << " states, " << w.actions << " actions, prefix " << w.prefix_steps << " steps, "
          << (w.minimised ? "minimised" : "whole end component") << ", loop scale^2 " << format_rational(w.loop_scale2)
          << "\n";
    } else if (place == ReportPlace::answer && f.counterexample) {
      out << "witness: not written (stopped: " << to_string(r.stop) << " before the certificate was complete)\n";
    }
  }
};

}  // namespace

std::unique_ptr<Question> make_scatter_question() { return std::make_unique<ScatterQuestion>(); }

}  // namespace ascat
