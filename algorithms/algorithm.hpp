#pragma once
/// \file algorithm.hpp
/// The robot side: an algorithm maps a view to an exact outcome distribution
/// (docs/model.md).  Algorithms are oblivious: nothing but the view is input.

#include "algorithms/distribution.hpp"
#include "algorithms/model.hpp"
#include "algorithms/view.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ascat {

/// How far to enumerate an infinite distribution.
struct Expansion {
  std::size_t max_outcomes = 32;  ///< outcomes listed at most; the rest is residual mass
};

/// Name and parameters that rebuild an algorithm, spelt as on the command
/// line (and in a certificate's `algorithm` object).
struct AlgorithmSpec {
  std::string name;
  std::map<std::string, std::string> params;  ///< e.g. {"u", "alternating"}
  int robots = 0;                              ///< n, for algorithms that know it (cdpim10)
};

/// What an algorithm needs from the model, and the model it is written for.
struct Requirements {
  std::vector<int> dimensions;                      ///< dimensions it runs in
  Vision vision = Vision::blind;                    ///< locations: it needs vision
  Multiplicity multiplicity = Multiplicity::none;   ///< weak_local: it needs the bit
  Model defaults;                                   ///< its own setting (paper)
};

class Algorithm {
public:
  virtual ~Algorithm() = default;

  /// Name and parameters, as accepted by make_algorithm().
  virtual AlgorithmSpec spec() const = 0;
  virtual Requirements requirements() const = 0;

  /// The scheduler-resolved alternatives for `view`: one distribution for
  /// most algorithms; several where the paper lets the scheduler pick
  /// (dp09's "arbitrary point of the Voronoi cell").  Each distribution's
  /// destinations are in the robot's local frame.
  /// Precondition: `view` matches a model that check_model() accepted.
  virtual std::vector<Distribution> alternatives(const View& view, const Expansion& e) const = 0;

  /// Scheduler-resolved choices beyond alternatives(), for algorithms whose
  /// paper version lets the scheduler pick any point of a region (dp09: "an
  /// arbitrary point of its Voronoi cell"): one distribution for each
  /// suggested local point that lies in the region, built exactly as the
  /// algorithm builds its own candidates.  Empty for other algorithms.  The
  /// explorer suggests the points of interest; the certificate checker the
  /// listed destinations, so that both accept exactly the same choices.
  virtual std::vector<Distribution> suggested_alternatives(const View& view,
                                                           const std::vector<Point>& points) const {
    return {};
  }
  /// True when suggested_alternatives() can return anything (so that the
  /// explorer computes suggestions only for such algorithms).
  virtual bool takes_suggestions() const { return false; }

  /// True when, for this view, the outcome distribution in global
  /// coordinates does not depend on the frame (the algorithm commutes with
  /// every similarity here).  The explorer then proposes the identity frame
  /// only, since every other frame yields the same successors.  False by
  /// default, which is always sound.
  virtual bool frame_invariant(const View& view) const { return false; }

  /// True when some view yields an infinite distribution (truncated to
  /// Expansion::max_outcomes, with residual mass).
  virtual bool infinite() const { return false; }

  /// The single distribution of an algorithm without scheduler choices.
  Distribution distribution(const View& view, const Expansion& e = {}) const;
};

/// Throws InputError when `model` lacks a sensor the algorithm needs or has
/// a dimension it does not run in.  More sensors than needed are fine.
void check_model(const Algorithm& a, const Model& model);

/// Builds an algorithm by name.  Throws InputError for an unknown name or a
/// malformed or unknown parameter, naming it.
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmSpec& spec);

/// One catalogue line per algorithm, for `ascat algorithms`.
struct CatalogueEntry {
  std::string name;
  std::string paper;
  std::string sensors;
  std::string dimensions;
  std::string parameters;
};
const std::vector<CatalogueEntry>& algorithm_catalogue();

}  // namespace ascat
