#pragma once
/// \file successor_generator.hpp
/// The part of the explorer that knows the model: for a state, the
/// scheduler's proposed actions and, for each, chance's outcomes with their
/// successor configurations (Storm's "next-state generator").  It knows
/// nothing of state ids or of the search.

#include "algorithms/algorithm.hpp"
#include "geometry/configuration.hpp"
#include "model/step.hpp"
#include "schedulers/proposals.hpp"

#include <vector>

namespace ascat {

struct GeneratedOutcome {
  Rational probability;
  Point destination;  ///< local (computes); the stop (moves)
  Rational coins{0};
  Robot robot;  ///< the acting robot after the step; the other robots are unchanged
};

/// One scheduler action: a Look-Compute with a frame (and, for algorithms
/// with scheduler-resolved choices, an alternative), or a Move.
struct GeneratedAction {
  Step step;
  std::size_t alternative = 0;
  std::vector<GeneratedOutcome> outcomes;
  Rational residual{0};  ///< mass cut off by Expansion::max_outcomes (an escape)
};

/// The successor configuration of `c` by the outcome `o` of its action `a`.
Configuration successor(const Configuration& c, const GeneratedAction& a, const GeneratedOutcome& o);

class SuccessorGenerator {
public:
  SuccessorGenerator(const Model& m, const Algorithm& a, ProposalOptions p, Expansion e)
      : model_(m), algorithm_(a), proposals_(std::move(p)), expansion_(e) {}

  /// Every proposed action of every robot of `c`, robots in label order,
  /// computes before moves of the same robot (only one applies: a robot is
  /// idle or moving).  Deterministic.  Every step is legal (asserted).
  /// Polls the installed StopSignal (algorithms/distribution.hpp) per frame
  /// and per outcome, and admits its large allocations through it.
  std::vector<GeneratedAction> actions(const Configuration& c) const;

  const Model& model() const { return model_; }
  const Algorithm& algorithm() const { return algorithm_; }
  const ProposalOptions& proposals() const { return proposals_; }
  const Expansion& expansion() const { return expansion_; }

private:
  Model model_;
  const Algorithm& algorithm_;
  ProposalOptions proposals_;
  Expansion expansion_;
};

}  // namespace ascat
