#pragma once
/// \file proposals.hpp
/// The adversary's proposals: the finite set of frames and stops the
/// explorer offers the scheduler in a state (docs/explorer.md, "The adversary's proposals").  Every
/// proposal is a legal scheduler move, so a counterexample found with them
/// is a real one; finding none is bounded evidence only.

#include "algorithms/algorithm.hpp"
#include "geometry/configuration.hpp"
#include "model/step.hpp"

#include <string>
#include <vector>

namespace ascat {

enum class ProposalSet {
  basic,     ///< fixed, for comparisons: identity and coincidence frames; stops at points of interest
  extended,  ///< basic plus quarter turns, mirrors, scales, path crossings, fractions
};
ProposalSet parse_proposal_set(const std::string& s);  ///< throws InputError
std::string to_string(ProposalSet p);

struct ProposalOptions {
  ProposalSet set = ProposalSet::extended;
  std::vector<Rational> scales;                  ///< extended: extra frames z*s
  std::vector<Rational> fractions;  ///< extended: stops at l + f (d - l), 0 < f < 1
  /// Robots the scheduler may activate (empty: all).  Only sound for
  /// reachability questions, where a finite path needs no fairness.
  std::vector<int> active;
};

/// Points of interest of a configuration: every l_i and d_i, sorted and
/// duplicate-free (extended: also the crossings of two robots' paths).
std::vector<Point> points_of_interest(const Configuration& c, ProposalSet set);

/// Frames proposed for the idle robot `k`.  basic: the identity and, for each
/// point of interest t != p and each distinct non-zero destination u of the
/// algorithm's distributions under the identity frame, z = (t - p)/u
/// (direct) and z = (t - p)/conj(u) (mirrored; on the line only the direct
/// one, as both coincide).  extended adds to every frame its quarter turns
/// (the half turn on the line), its mirror image and its scales.  The list
/// is duplicate-free and in a deterministic order.  When the algorithm says
/// the view is frame-invariant, the identity alone (every frame gives the
/// same successors).  Precondition: k idle.
std::vector<Frame> propose_frames(const Configuration& c, const Model& m, const Algorithm& a, int k,
                                  const ProposalOptions& o, const Expansion& e);

/// Moves proposed for the moving robot `k`: stops at d and at every point of
/// interest in ]l, d[ (extended: crossings and fractions too); in flexible
/// models every stop before d also with an interrupt.  Only legal moves
/// (min-move) are returned.  Precondition: k moving.
std::vector<MoveStep> propose_moves(const Configuration& c, const Model& m, int k, const ProposalOptions& o);

}  // namespace ascat
