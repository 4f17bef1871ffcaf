#pragma once
/// \file algorithm.hpp
/// The robot side: an algorithm maps a view to an exact outcome distribution
/// (docs/model.md).  Algorithms are oblivious: nothing but the view is input.

#include "algorithms/distribution.hpp"
#include "model/model.hpp"
#include "model/view.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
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
  /// Seconds one answer (alternatives()) may take, for algorithms that call
  /// out to a user's code (a Python rule); 0: no limit.  A run option, not
  /// part of what rebuilds the algorithm: certificates do not hold it.
  double call_timeout = 0;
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

  /// True when, for this view and every rational s > 0, the view s v (every
  /// occupied location multiplied by s) has alternatives(s v) equal to
  /// alternatives(v) with every destination multiplied by s -- the same
  /// alternatives, outcomes, probabilities and coins, in the same order --
  /// and frame_invariant(s v) == frame_invariant(v).  A successor generator
  /// may then ask the algorithm once per shape of view instead of once per
  /// size (the integer path caches views up to scale).  False by default,
  /// which is always sound.
  virtual bool scales_with_view(const View& view) const { return false; }

  /// What suggested_alternatives() does, when another arithmetic may
  /// reproduce it without calling it.
  enum class SuggestionRule {
    opaque,        ///< only suggested_alternatives() knows
    /// Nothing when the view's bit says the robot is alone; otherwise, for
    /// each distinct suggested point c, in Point's order, with c != 0 (and
    /// c real when view.dimension == 1) and |c|^2 < |c - q|^2 for every
    /// other occupied location q (the open Voronoi cell), the distribution
    /// {1/2: the origin, 1/2: c}, one coin each (listed in that order).
    voronoi_coin,
  };
  virtual SuggestionRule suggestion_rule() const { return SuggestionRule::opaque; }

  /// True when some view yields an infinite distribution (truncated to
  /// Expansion::max_outcomes, with residual mass).
  virtual bool infinite() const { return false; }

  /// The single distribution of an algorithm without scheduler choices.
  Distribution distribution(const View& view, const Expansion& e = {}) const;
};

/// Throws InputError when `model` lacks a sensor the algorithm needs or has
/// a dimension it does not run in.  More sensors than needed are fine.
void check_model(const Algorithm& a, const Model& model);

/// One parameter an algorithm takes, declared in its AlgorithmEntry.  It is
/// spelt `--name VALUE` on the command line of `search` and `simulate`
/// (`name = VALUE` in a `--config` file) and `"name": "VALUE"` in a
/// certificate's `algorithm.params`.
struct Parameter {
  /// Lower-case letters, digits and '-', starting with a letter, and not
  /// already an option of `search` or `simulate`: "u".
  std::string name;
  /// The values it takes, as the help shows them:
  /// "circle|alternating|periodic:x,y;x,y;...".  Empty: the choices joined
  /// by '|' (one of the two is needed).
  std::string values;
  /// When not empty, the only values accepted: make_algorithm() refuses any
  /// other.  Empty: any text, which the factory parses (and refuses).
  std::vector<std::string> choices;
  /// The value taken when the parameter is not given; none: it must be.
  std::optional<std::string> default_value;
  /// What it is, a few words that read well before the values: "u sequence"
  /// (not empty).
  std::string help;
};

/// The values of `p` as the help shows them (Parameter::values, or the
/// choices joined by '|').
std::string shown_values(const Parameter& p);

/// Builds the algorithm from a checked spec: its `params` hold exactly the
/// declared parameters, each one given or defaulted, every value among the
/// choices when the parameter has any.  Throws InputError for a value it
/// cannot parse, naming the option (`--name`).
using AlgorithmFactory = std::function<std::unique_ptr<Algorithm>(const AlgorithmSpec&)>;

/// An algorithm as the catalogue knows it: what `ascat algorithms` prints,
/// what the command line offers, and how to build it.
struct AlgorithmEntry {
  std::string name;        ///< as --algorithm and a certificate spell it: "alg1"
  std::string paper;       ///< one line: where it comes from and what it does
  std::string sensors;     ///< what it needs and uses: "blind + weak-local"
  std::string dimensions;  ///< where it runs: "2 (1 with real u)"
  std::vector<Parameter> parameters;
  AlgorithmFactory make;
};

/// Checks `spec.params` against `entry.parameters` and builds the algorithm
/// through `entry.make` (spec.name is not looked at: the entry names the
/// algorithm).  Throws InputError, naming the parameter, for a parameter
/// the entry does not declare, a value outside its choices, or a parameter
/// without default that is not given; the factory's own InputError for a
/// value it cannot parse passes through.  Cost: that of the factory.
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmEntry& entry, const AlgorithmSpec& spec);

/// The same, for the entry find_algorithm(spec.name).  Throws InputError
/// for an unknown name, listing the known ones.
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmSpec& spec);

/// Adds `entry` to the catalogue, after the built-in algorithms and those
/// registered before: make_algorithm() then builds it and
/// algorithm_catalogue() lists it.  Throws std::invalid_argument (a
/// programming error, not a user's) for an entry without a name, with the
/// name of an algorithm already in the catalogue, without a factory, with
/// a malformed or repeated parameter name, a parameter without help or
/// values, or a default outside its parameter's choices.  Thread-safe.
void register_algorithm(AlgorithmEntry entry);

/// The checks of register_algorithm() but the uniqueness of the name, for
/// an entry that a source builds at run time (a plug-in's): throws
/// std::invalid_argument naming what is wrong.  Cost: O(parameters^2).
void check_algorithm_entry(const AlgorithmEntry& entry);

/// Every algorithm, for `ascat algorithms` and the command-line options:
/// the built-in ones in the order of algorithms/registry.cpp, then the
/// registered ones in the order of registration.  Thread-safe.
std::vector<AlgorithmEntry> algorithm_catalogue();

/// Algorithms that live outside the catalogue, named `PREFIX:REST`: a rule
/// in a Python file (`python:FILE:CLASS`), a plug-in library
/// (`plugin:FILE`).  make_algorithm() asks the source of the prefix for the
/// entry of such a name, so that the command line, a certificate and
/// `ascat verify` spell them as they spell the built-in ones.
struct AlgorithmSource {
  std::string prefix;  ///< lower-case letters: "python"
  std::string usage;   ///< how a name is spelt, for messages: "python:FILE:CLASS"
  /// The entry named `prefix:rest` (AlgorithmEntry::name is that whole
  /// name).  Throws InputError, naming the input, when `rest` names
  /// nothing it can load.  May load files: sources cache what they load.
  std::function<AlgorithmEntry(const std::string& rest)> resolve;
};

/// Adds `source`, replacing a source registered before with the same
/// prefix (a program that embeds Python installs its own).  Throws
/// std::invalid_argument for an empty or malformed prefix, a missing
/// resolver, or the prefix of a catalogue name.  Thread-safe.
void register_algorithm_source(AlgorithmSource source);

/// The registered sources, in the order of their prefixes.  Thread-safe.
std::vector<AlgorithmSource> algorithm_sources();

/// The entry of the algorithm named `name`: from the catalogue, or from the
/// source of its prefix.  Throws InputError for an unknown name (listing
/// the catalogue's names and the sources' spellings) and passes on the
/// source's.  Cost: a copy of the catalogue, plus the source's resolve().
AlgorithmEntry find_algorithm(const std::string& name);

}  // namespace ascat
