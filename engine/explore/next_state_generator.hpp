#pragma once
/// \file next_state_generator.hpp
/// The one successor interface of the explorer, in the spirit of Storm's
/// NextStateGenerator::expand(state, stateToIdCallback): a stored state in,
/// its distinct actions out, each with the ids of its successors, which a
/// callback hands out.  The arithmetic is a filter written once: the
/// integer path (IntegerSuccessors, 64/128-bit) where it covers the setting
/// and every value fits, the exact path (SuccessorGenerator, GMP rationals)
/// for the whole state otherwise, and for the single successor whose value
/// does not fit.  Both list the same actions in the same order, and the
/// rule that keeps the first of equal actions is applied here, once, to
/// both.  The generator is immutable; its scratch lives in a Workspace that
/// the caller owns (one per worker).

#include "engine/explore/id_table.hpp"
#include "engine/explore/integer_successors.hpp"
#include "engine/explore/state_store.hpp"
#include "engine/explore/successor_generator.hpp"
#include "geometry/canonical_form.hpp"

#include <functional>
#include <map>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

/// How the search computes successors.  Both give the same graph, store
/// and statistics (a test compares them); `integer_first` is faster.
enum class ArithmeticPath {
  integer_first,  ///< IntegerSuccessors where it covers the setting and values fit; exact otherwise
  exact_only,     ///< the reference SuccessorGenerator (GMP rationals) for every state
};
ArithmeticPath parse_arithmetic_path(const std::string& s);  ///< "integer-first" | "exact"; throws InputError
std::string to_string(ArithmeticPath p);

/// The id of a canonical encoding, nothing when the caller drops it (a
/// limit); the caller may insert it (the store) or only look it up.
using IdOf = std::function<std::optional<StateId>(const std::string&)>;

/// An action of a state with its successors' ids (nothing when dropped) and
/// the maps that send each successor onto its canonical state.
struct ExpandedAction {
  GeneratedAction action;
  std::vector<std::optional<StateId>> targets;
  std::vector<Similarity> maps;  ///< filled by NextStateGenerator::expand_exact() with maps only
  /// With robot symmetry, `robots` entries per outcome (parallel to
  /// `targets`): the robot at position j of the outcome's successor sits at
  /// position positions[robots * i + j] of its target state (the identity
  /// for a dropped one).  Empty without symmetry.
  std::vector<std::uint16_t> positions;
  bool escape() const;
};

/// One distinct action of an expanded state, as the search records it.
struct ActionRecord {
  int robot = 0;
  bool compute = false;    ///< a Look-Compute (counts for fairness)
  bool truncated = false;  ///< its distribution was cut by Expansion::max_outcomes
  const std::optional<StateId>* targets = nullptr;  ///< one per outcome
  std::size_t count = 0;
  /// One per outcome, parallel to `targets`: the outcome's exact probability.
  const Rational* const* probabilities = nullptr;
  const Rational* residual = nullptr;  ///< the mass cut off by Expansion::max_outcomes (0 if none)
  const Rational* coins = nullptr;     ///< expected coins of the action: sum of probability x coins
  /// With robot symmetry: `robots` entries per outcome, as
  /// ExpandedAction::positions; nullptr without symmetry.
  const std::uint16_t* positions = nullptr;
  /// The action in GMP rationals when the exact path expanded the state
  /// (what a goal reads), nullptr on the integer path.
  const ExpandedAction* exact = nullptr;
  /// On the integer path: the ids of the probabilities, the residual and the
  /// coins in the value table of the workspace's integer generator, equal
  /// ids for equal values, and that table's number (Workspace::value_table),
  /// so that a consumer can map ids instead of comparing rationals.  0 (and
  /// no ids) on the exact path.
  std::uint64_t value_table = 0;
  const std::uint32_t* probability_ids = nullptr;
  std::uint32_t residual_id = 0, coins_id = 0;
};

/// A consumer's map from the ids of a workspace's value table
/// (ActionRecord::value_table) to its own value ids, emptied when the table
/// changes.
class ValueIdCache {
public:
  /// The consumer's id of value `id` of table `table`, computed by
  /// `make()` (from the value itself) when not cached.
  template <class Make>
  std::uint32_t get(std::uint64_t table, std::uint32_t id, Make make) {
    if (table != table_) {
      ids_.clear();
      table_ = table;
    }
    if (id >= ids_.size()) ids_.resize(id + 1, kNone);
    if (ids_[id] == kNone) ids_[id] = make();
    return ids_[id];
  }
  /// Forgets everything (the consumer's ids were rolled back).
  void clear() {
    ids_.clear();
    table_ = 0;
  }

private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint64_t table_ = 0;
  std::vector<std::uint32_t> ids_;
};

/// The scratch of one worker: buffers reused from state to state, the
/// integer path's cache of views, the memos of one state.  Not shared.
class Workspace {
public:
  Workspace() = default;
  /// Frees what the buffers and the integer path's view cache hold (a huge
  /// state's proposals may hold gigabytes that the analysis after a stop
  /// needs); the next expansion builds them again.  Keeps the counters.
  void release();
  /// States expanded by the integer path, and successors it had to compute
  /// in GMP rationals, since construction (for reports and checkpoints).
  std::size_t integer_states = 0;
  std::size_t exact_fallbacks = 0;

private:
  friend class NextStateGenerator;
  /// A successor of the current state already looked up: the acting robot
  /// and its new l, d over the parent's denominator times `mult`.
  struct Patch {
    int robot;
    IntegerOutcome outcome;
    std::optional<StateId> id;
    std::uint32_t permutation;  ///< local id (robot symmetry), see local_permutations
  };
  std::optional<IntegerSuccessors> fast;  ///< built on first use by an integer expansion
  IntegerActions actions;
  IntegerConfiguration parent, successor;
  std::string state_bytes, encoding;
  std::vector<std::optional<StateId>> targets;
  std::vector<const Rational*> probabilities;  ///< of the action being recorded
  std::vector<std::uint32_t> integer_ids;  ///< of the action being recorded (integer path)
  /// The number of the integer generator's value table: a new one each time
  /// `fast` is built, so ids of a released table are never mistaken for
  /// those of the next (ActionRecord::value_table).
  std::uint64_t value_table = 0;
  Rational coins;                              ///< of the action being recorded (exact path)
  std::vector<Patch> patches;
  IdTable patch_slots;
  /// The actions kept so far, each as [length, header, sorted (target,
  /// probability id) ...] in one pool, and a table over their offsets.
  std::vector<std::uint64_t> keys;
  IdTable key_slots;
  /// Probability ids of the exact path (the integer path has its own).
  std::map<Rational, std::uint32_t> probability_ids;
  /// Robot symmetry: the permutation of the last successor encoded, those
  /// of the action being recorded, the distinct permutations of this state
  /// (local ids, for the keys of equal actions) and the local ids of
  /// (probability, permutation) pairs that the keys hold.
  std::vector<std::uint16_t> position, positions, local_permutations;
  std::unordered_map<std::uint64_t, std::uint32_t> outcome_ids;
};

class NextStateGenerator {
public:
  /// `g` must outlive this object.  `max_coord_bits`: successors with larger
  /// canonical coordinates are dropped (no id).
  /// `symmetry`: states modulo the robots' permutations too; every target
  /// then comes with its permutation.
  NextStateGenerator(const SuccessorGenerator& g, Quotient q, std::size_t max_coord_bits, ArithmeticPath path,
                     RobotSymmetry symmetry = RobotSymmetry::none)
      : gen_(g), quotient_(q), max_coord_bits_(max_coord_bits), path_(path), symmetry_(symmetry),
        integer_(path == ArithmeticPath::integer_first &&
                 IntegerSuccessors::covers(g.model(), g.algorithm(), g.proposals())) {}

  /// Expands the stored state `bytes` (robots `robots`): every distinct
  /// action, the first of equal ones (same robot and kind, same outcomes
  /// onto the same states with the same probabilities, same residual), in
  /// the proposal order, goes to `sink`.  `id_of` may insert (the store
  /// grows while the state is expanded: `bytes` is copied first).
  /// `exact_needed` (a goal reads the actions) forces the exact path.
  /// Limits poll inside; a throw leaves the sink's records to roll back.
  /// Cost: O(actions x outcomes) lookups, plus each new view's distribution.
  void expand(std::string_view bytes, std::size_t robots, const IdOf& id_of, bool exact_needed, Workspace& w,
              const std::function<void(const ActionRecord&)>& sink) const;

  /// The distinct actions of `c` on the exact path, as expand() lists
  /// them, with their canonical maps when `with_maps` (certificates and
  /// paths need them; the search only needs the ids).
  std::vector<ExpandedAction> expand_exact(const Configuration& c, const IdOf& id_of, bool with_maps,
                                           Workspace& w) const;

  const SuccessorGenerator& generator() const { return gen_; }
  Quotient quotient() const { return quotient_; }
  RobotSymmetry symmetry() const { return symmetry_; }

private:
  bool expand_integer(const IntegerConfiguration& c, const IdOf& id_of, Workspace& w,
                      const std::function<void(const ActionRecord&)>& sink) const;
  std::optional<StateId> patch_id(const IntegerConfiguration& c, int robot, const IntegerOutcome& o,
                                  const IdOf& id_of, Workspace& w, std::uint32_t& permutation) const;
  std::optional<StateId> successor_id(const IntegerConfiguration& c, int k, const IntegerOutcome& o,
                                      const IdOf& id_of, Workspace& w, bool* exact) const;
  std::optional<StateId> exact_successor_id(Configuration c, int k, const Robot& r, const IdOf& id_of,
                                            Workspace& w) const;
  std::optional<StateId> successor_id(const Configuration& c, const std::optional<IntegerConfiguration>& ic, int k,
                                      const Robot& r, const IdOf& id_of, Workspace& w) const;

  /// The key entry of an outcome with probability id `probability`: that
  /// id without symmetry; with it, a local id of the pair (probability,
  /// w.position), so that equal actions onto the same classes with other
  /// permutations stay apart (they are different actions of the lift).
  std::uint32_t outcome_key(std::uint32_t probability, std::uint32_t permutation, Workspace& w) const;
  /// The local id of w.position among this state's permutations.
  std::uint32_t local_permutation(Workspace& w) const;
  /// `id`, with w.position the identity when it is nothing (a dropped
  /// successor has no target state, so its permutation is the identity in
  /// keys and records alike).
  std::optional<StateId> found(std::optional<StateId> id, Workspace& w) const;
  /// Starts a state's keys: clears the local permutation and pair ids.
  void reset_keys(Workspace& w) const;

  const SuccessorGenerator& gen_;
  Quotient quotient_;
  std::size_t max_coord_bits_;
  ArithmeticPath path_;
  RobotSymmetry symmetry_;
  bool integer_;  ///< the integer path covers this setting
};

}  // namespace ascat
