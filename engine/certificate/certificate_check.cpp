// The certificate checker (docs/certificates.md, "What a valid certificate establishes").  It
// works on a Certificate that certificate_from_json() (engine/certificate/certificate.hpp)
// has read completely, so that any malformed field has thrown InputError
// (exit 2) before a semantic verdict is reached; the seven points and the
// scale rule are checked in a fixed order, and the first failure is the
// reason (exit 1).
//
// Order of the semantic checks (the first failure wins):
//   the algorithm runs in the model; configurations fit the model;
//   state ids unique, strategy entries refer to listed states (once each),
//   every state has an action;
//   prefix steps one by one (legality, point 7), entry.state listed, entry.map (point 2);
//   every action of every state in document order: legality and exact
//   distribution (point 1), successor listed (point 3), next.map (point 2);
//   one strongly connected graph (point 4); a shared location (point 5);
//   every robot computes (point 6); the scale rule (min_move > 0).
#include "engine/certificate/certificate_check.hpp"

#include "algorithms/algorithm.hpp"
#include "engine/analysis/strong_components.hpp"
#include "geometry/errors.hpp"
#include "geometry/rational_sqrt.hpp"
#include "geometry/text_io.hpp"
#include "model/model_rules.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <set>

namespace ascat {

namespace {

/// Polls the interrupt flag: a relaxed load per call, which costs nothing
/// next to the exact arithmetic between two calls.
void poll(const CheckOptions& o) {
  if (o.interrupt != nullptr && o.interrupt->load(std::memory_order_relaxed)) throw Interrupted();
}

/// "state 2, action 1 (compute, robot 1)" or "prefix step 0 (move, robot 1)".
std::string step_label(const std::string& what, bool compute, int robot) {
  return what + " (" + (compute ? "compute" : "move") + ", robot " + std::to_string(robot) + ")";
}

// ---------------------------------------------------------------------------
// Spelling for reasons.  A reason quotes certificate values, which may have
// thousands of digits, and whole distributions, which may have thousands of
// outcomes: both are cut (excerpt(), and the first few outcomes), so that a
// reason stays one readable line.

std::string shown(const Rational& q) { return excerpt(format_rational(q)); }
std::string shown(const Point& p) { return excerpt(format_point(p), 60); }

constexpr std::size_t kSpelledOutcomes = 4;

template <class Outcomes, class Probability, class Destination>
std::string spell_outcomes(const Outcomes& os, Probability probability, Destination destination) {
  std::string s = "{";
  for (std::size_t i = 0; i < os.size() && i < kSpelledOutcomes; ++i) {
    s += (i ? "; " : "") + shown(probability(os[i])) + ": " + shown(destination(os[i]));
  }
  if (os.size() > kSpelledOutcomes) s += "; \u2026 (" + std::to_string(os.size()) + " outcomes)";
  return s;
}

std::string spell(const Distribution& d) {
  std::string s = spell_outcomes(
      d.outcomes, [](const Outcome& o) -> const Rational& { return o.probability; },
      [](const Outcome& o) -> const Point& { return o.destination; });
  if (sgn(d.residual) != 0) s += std::string(d.outcomes.empty() ? "" : "; ") + "residual " + shown(d.residual);
  return s + "}";
}

std::string spell(const std::vector<ListedOutcome>& os) {
  return spell_outcomes(
             os, [](const ListedOutcome& o) -> const Rational& { return o.probability; },
             [](const ListedOutcome& o) -> const Point& { return o.destination; }) +
         "}";
}

std::string spell(const Robot& r) { return "l = " + shown(r.l) + ", d = " + shown(r.d); }

/// "3" or "3/2", plus the exact square root when it is rational.
std::string spell_scale2(const Rational& s2) {
  std::string s = shown(s2);
  const Rational r = sqrt_lower_bound(s2);
  if (r * r == s2) s += " (scale factor " + shown(r) + ")";
  return s;
}

// ---------------------------------------------------------------------------
// The checks.

/// Thrown inside the checker to stop at the first semantic failure.
struct Invalid {
  std::string reason;
};

[[noreturn]] void fail(const std::string& reason) { throw Invalid{reason}; }

struct Edge {
  std::size_t from = 0;
  std::size_t to = 0;
  Rational scale2;
  std::string label;  // "state 2, action 0 (compute, robot 1), outcome 1"
};

class Checker {
public:
  Checker(const Certificate& c, const CheckOptions& o) : d_(c), opt_(o) {}

  CheckResult run() {
    CheckResult r;
    r.states = d_.states.size();
    for (const StrategyEntry& e : d_.strategy) r.actions += e.actions.size();
    // Unknown algorithms and parameters are malformed documents: make_algorithm
    // throws InputError, which propagates.
    alg_ = make_algorithm(d_.algorithm);
    try {
      check_algorithm_and_configurations();
      check_index();
      check_prefix_and_entry();
      check_actions();
      check_strongly_connected();
      check_collision();
      check_every_robot_computes();
      check_scale(r);
    } catch (const Invalid& inv) {
      r.valid = false;
      r.reason = inv.reason;
      r.notes = notes_;
      return r;
    }
    r.valid = true;
    notes_.insert(notes_.begin(), std::to_string(r.states) + " states, " + std::to_string(r.actions) +
                                      " actions, " + std::to_string(edges_.size()) + " transitions");
    r.notes = notes_;
    return r;
  }

private:
  // -- the algorithm and the configurations fit the model ------------------
  void check_algorithm_and_configurations() {
    try {
      check_model(*alg_, d_.model);
    } catch (const InputError& e) {
      fail(std::string("algorithm: ") + e.what());
    }
    if (auto e = check_configuration(d_.initial, d_.model)) fail("initial: " + *e);
    for (const ListedState& s : d_.states) {
      poll(opt_);
      if (auto e = check_configuration(s.robots, d_.model)) fail("state " + std::to_string(s.id) + ": " + *e);
    }
  }

  // -- ids, strategy entries ------------------------------------------------
  void check_index() {
    if (d_.states.empty()) fail("no state is listed");
    for (std::size_t i = 0; i < d_.states.size(); ++i) {
      if (!index_.emplace(d_.states[i].id, i).second) {
        fail("state id " + std::to_string(d_.states[i].id) + " is listed twice");
      }
    }
    entries_.assign(d_.states.size(), nullptr);
    for (std::size_t i = 0; i < d_.strategy.size(); ++i) {
      const StrategyEntry& e = d_.strategy[i];
      const auto it = index_.find(e.state);
      if (it == index_.end()) {
        fail("strategy entry " + std::to_string(i) + " refers to state " + std::to_string(e.state) +
             ", which is not listed");
      }
      if (entries_[it->second] != nullptr) {
        fail("state " + std::to_string(e.state) + " has two strategy entries");
      }
      entries_[it->second] = &e;
    }
    for (std::size_t i = 0; i < d_.states.size(); ++i) {
      if (entries_[i] == nullptr || entries_[i]->actions.empty()) {
        fail("state " + std::to_string(d_.states[i].id) + " has no action");
      }
    }
  }

  // -- successor onto listed state (points 2 and 3) -------------------------
  /// Index of the state `n` names, after checking that `n.map` sends
  /// `successor` exactly onto it.
  std::size_t check_next(const Configuration& successor, const StateRef& n, const std::string& label,
                         const char* what = "map") {
    const auto it = index_.find(n.state);
    if (it == index_.end()) {
      fail(label + ": successor state " + std::to_string(n.state) + " is not listed (the set is not closed)");
    }
    const Configuration& target = d_.states[it->second].robots;
    for (std::size_t k = 0; k < successor.size(); ++k) {
      const Robot image{n.map.apply(successor[k].l), n.map.apply(successor[k].d)};
      if (image != target[k]) {
        fail(label + ": " + what + " does not send the successor onto state " + std::to_string(n.state) +
             " (robot " + std::to_string(k) + ": successor " + spell(successor[k]) + ", image " + spell(image) +
             ", listed " + spell(target[k]) + ")");
      }
    }
    return it->second;
  }

  // -- prefix (points 1 and 7) and entry (point 2) --------------------------
  void check_prefix_and_entry() {
    Configuration c = d_.initial;
    for (std::size_t i = 0; i < d_.prefix.size(); ++i) {
      poll(opt_);
      if (const auto* pc = std::get_if<PrefixCompute>(&d_.prefix[i])) {
        const LookCompute& lc = pc->step;
        const std::string label = step_label("prefix step " + std::to_string(i), true, lc.robot);
        if (auto e = check_look_compute(c, d_.model, lc)) fail(label + ": " + *e);
        if (auto e = check_destination(d_.model, pc->outcome.destination)) fail(label + ": " + *e);
        if (sgn(pc->outcome.probability) <= 0) {
          fail(label + ": outcome probability " + shown(pc->outcome.probability) + " is not positive");
        }
        check_prefix_outcome(view_of(c, d_.model, lc.robot, lc.frame), pc->outcome, label);
        apply_look_compute(c, lc, pc->outcome.destination);
      } else {
        const MoveStep& ms = std::get<MoveStep>(d_.prefix[i]);
        const std::string label = step_label("prefix step " + std::to_string(i), false, ms.robot);
        // Prefix steps are concrete: min_move applies as it stands.
        if (auto e = check_move(c, d_.model, ms)) fail(label + ": " + *e);
        apply_move(c, ms);
      }
    }
    entry_ = check_next(c, d_.entry, "entry", "entry.map");
  }

  /// Point 7: the outcome is one of the algorithm's, with its probability.
  void check_prefix_outcome(const View& view, const DrawnOutcome& s, const std::string& label) {
    std::vector<std::size_t> rounds;
    for (std::size_t n : {std::size_t{64}, std::size_t{512}}) {
      if (n < opt_.max_prefix_outcomes) rounds.push_back(n);
    }
    rounds.push_back(std::max<std::size_t>(opt_.max_prefix_outcomes, 1));
    std::optional<Rational> other;  // the algorithm's probability when it differs
    bool truncated = false;
    bool inexact = false;
    for (std::size_t n : rounds) {
      other.reset();
      truncated = false;
      std::vector<Distribution> alts = alg_->alternatives(view, Expansion{n});
      for (Distribution& d : alg_->suggested_alternatives(view, {s.destination})) alts.push_back(std::move(d));
      for (const Distribution& a : alts) {
        truncated = truncated || sgn(a.residual) != 0;
        for (const Outcome& o : a.outcomes) {
          if (o.destination != s.destination) continue;
          if (!a.exact) {
            inexact = true;
          } else if (o.probability == s.probability) {
            return;
          } else {
            other = o.probability;
          }
        }
      }
      if (!truncated) break;
    }
    if (inexact) {
      fail(label + ": the algorithm's distribution is a rational approximation (simulation only), it "
                   "cannot be certified");
    }
    const std::string dest = "destination " + shown(s.destination);
    if (other) {
      fail(label + ": outcome probability " + shown(s.probability) + " differs from the algorithm's " +
           shown(*other) + " for " + dest +
           (truncated ? " (after " + std::to_string(rounds.back()) + " outcomes of an infinite distribution)" : ""));
    }
    if (truncated) {
      fail(label + ": " + dest + " is not among the first " + std::to_string(rounds.back()) +
           " outcomes of the algorithm's distribution (not of positive probability as far as checked)");
    }
    fail(label + ": " + dest + " has probability 0 in the algorithm's distribution for this view");
  }

  // -- listed actions (points 1, 2, 3) --------------------------------------
  void check_actions() {
    // Moves of listed states are checked against min_move by the scale rule
    // (their coordinates are canonical, not concrete); everything else here.
    Model no_delta = d_.model;
    no_delta.min_move = 0;
    for (std::size_t si = 0; si < d_.states.size(); ++si) {
      const ListedState& st = d_.states[si];
      const std::vector<ListedAction>& actions = entries_[si]->actions;
      for (std::size_t ai = 0; ai < actions.size(); ++ai) {
        poll(opt_);
        const std::string what = "state " + std::to_string(st.id) + ", action " + std::to_string(ai);
        if (const auto* ca = std::get_if<ComputeAction>(&actions[ai])) {
          check_compute_successors(si, *ca, step_label(what, true, ca->step.robot));
        } else {
          const MoveAction& ma = std::get<MoveAction>(actions[ai]);
          const std::string label = step_label(what, false, ma.step.robot);
          if (auto e = check_move(st.robots, no_delta, ma.step)) fail(label + ": " + *e);
          Configuration succ = st.robots;
          apply_move(succ, ma.step);
          add_edge(si, check_next(succ, ma.next, label), ma.next.map, label);
          moves_.push_back({si, &ma.step, label});
        }
        graph_.end_action();
      }
      graph_.end_vertex();
    }
  }

  /// A compute of listed state `si`: point 1, then every outcome's successor
  /// (points 2 and 3).
  void check_compute_successors(std::size_t si, const ComputeAction& a, const std::string& label) {
    const Configuration& c = d_.states[si].robots;
    check_compute(c, a, label);
    computes_.insert(a.step.robot);
    for (std::size_t oi = 0; oi < a.outcomes.size(); ++oi) {
      poll(opt_);
      Configuration succ = c;
      apply_look_compute(succ, a.step, a.outcomes[oi].destination);
      const std::string ol = label + ", outcome " + std::to_string(oi);
      add_edge(si, check_next(succ, a.outcomes[oi].next, ol), a.outcomes[oi].next.map, ol);
    }
  }

  /// A transition of the listed graph, as the current action's next target.
  void add_edge(std::size_t from, std::size_t to, const Similarity& map, const std::string& label) {
    graph_.add_target(static_cast<std::uint32_t>(to));
    edges_.push_back({from, to, map.scale2(), label});
  }

  /// Point 1 for a compute: legal, and the outcomes are exactly one of the
  /// algorithm's (finite, exact) distributions for the view.
  void check_compute(const Configuration& c, const ComputeAction& a, const std::string& label) {
    if (auto e = check_look_compute(c, d_.model, a.step)) fail(label + ": " + *e);
    const std::vector<std::size_t> order = check_listing(a, label);
    match_distribution(view_of(c, d_.model, a.step.robot, a.step.frame), a, order, label);
  }

  /// What a listing must be whatever the algorithm: outcomes with positive
  /// probabilities summing to 1 and distinct destinations that fit the
  /// model.  Returns the outcome indices sorted by destination (ties by
  /// index): equal destinations become neighbours, and matching a
  /// distribution is a lookup in a sorted list, so that a compute with n
  /// outcomes costs O(n log n) comparisons, not n^2.
  std::vector<std::size_t> check_listing(const ComputeAction& a, const std::string& label) {
    if (a.outcomes.empty()) fail(label + ": lists no outcome");
    const std::size_t n = a.outcomes.size();
    Rational sum(0);
    for (std::size_t i = 0; i < n; ++i) {
      const ListedOutcome& o = a.outcomes[i];
      if (auto e = check_destination(d_.model, o.destination)) fail(label + ", outcome " + std::to_string(i) + ": " + *e);
      if (sgn(o.probability) <= 0) {
        fail(label + ", outcome " + std::to_string(i) + ": probability " + shown(o.probability) +
             " is not positive");
      }
      sum += o.probability;
    }
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      const Point& p = a.outcomes[x].destination;
      const Point& q = a.outcomes[y].destination;
      return p < q || (p == q && x < y);
    });
    poll(opt_);
    // Report the pair a scan in document order meets first: the smallest
    // index that repeats an earlier destination, with that earlier one.
    std::optional<std::pair<std::size_t, std::size_t>> dup;
    for (std::size_t k = 1; k < n; ++k) {
      if (a.outcomes[order[k]].destination != a.outcomes[order[k - 1]].destination) continue;
      // k - 1 starts a group of equal destinations (in index order); only
      // its second member can be the smallest repeat.
      const std::pair<std::size_t, std::size_t> pair{order[k - 1], order[k]};
      if (!dup || pair.second < dup->second) dup = pair;
      while (k + 1 < n && a.outcomes[order[k + 1]].destination == a.outcomes[order[k]].destination) ++k;
    }
    if (dup) {
      fail(label + ": outcomes " + std::to_string(dup->first) + " and " + std::to_string(dup->second) +
           " have the same destination " + shown(a.outcomes[dup->second].destination) +
           " (equal destinations must be merged)");
    }
    if (sum != 1) {
      fail(label + ": outcome probabilities sum to " + shown(sum) +
           ", not 1 (the whole distribution must be listed)");
    }
    return order;
  }

  /// The listing (sorted by `order`, check_listing()) is exactly one of the
  /// algorithm's distributions for `view`, or the compute fails.
  void match_distribution(const View& view, const ComputeAction& a, const std::vector<std::size_t>& order,
                          const std::string& label) {
    const std::size_t n = a.outcomes.size();
    // Scheduler-resolved points (dp09): the algorithm judges the listed
    // destinations itself.
    std::vector<Distribution> suggested;
    {
      std::vector<Point> listed;
      listed.reserve(n);
      for (const ListedOutcome& o : a.outcomes) listed.push_back(o.destination);
      suggested = alg_->suggested_alternatives(view, listed);
    }
    // The algorithm is asked for one more outcome than listed: a
    // distribution that still has residual mass then is infinite (or longer
    // than the list) and can never be listed whole.  A long listing is
    // matched in rounds of 64, 512, ... outcomes: an alternative leaves the
    // race as soon as one of its outcomes is not listed with its
    // probability, so a listing that differs early costs what it differs
    // by, not the expansion of a long (possibly infinite) distribution.
    const std::size_t want = n + 1;
    std::vector<Distribution> alts;
    std::size_t round = want <= 64 ? want : 64;
    while (true) {
      poll(opt_);
      alts = alg_->alternatives(view, Expansion{round});
      for (const Distribution& d : suggested) alts.push_back(d);
      bool alive = false;  // some truncated alternative still agrees with the listing
      for (const Distribution& alt : alts) {
        if (!alt.exact) continue;
        if (sgn(alt.residual) == 0) {
          if (same_as_listing(alt, a, order)) return;
        } else if (round < want) {
          alive = alive || agrees_with_listing(alt, a, order);
        }
      }
      if (!alive || round >= want) break;
      round = std::min(want, round * 8);
    }
    fail_unmatched(alts, round >= want ? round : 0, a, label);
  }

  /// Whether the whole distribution `alt` has exactly the listed (destination,
  /// probability) pairs.  Both lists are sorted by destination and compared
  /// element by element, without relying on the algorithm's destinations
  /// being distinct (the listed ones are).
  static bool same_as_listing(const Distribution& alt, const ComputeAction& a, const std::vector<std::size_t>& order) {
    const std::size_t n = a.outcomes.size();
    if (alt.outcomes.size() != n) return false;
    std::vector<std::size_t> theirs(n);
    for (std::size_t i = 0; i < n; ++i) theirs[i] = i;
    std::sort(theirs.begin(), theirs.end(), [&](std::size_t x, std::size_t y) {
      return alt.outcomes[x].destination < alt.outcomes[y].destination;
    });
    for (std::size_t k = 0; k < n; ++k) {
      const Outcome& o = alt.outcomes[theirs[k]];
      const ListedOutcome& l = a.outcomes[order[k]];
      if (o.destination != l.destination || o.probability != l.probability) return false;
    }
    return true;
  }

  /// Whether every outcome of the truncated distribution `alt` is listed
  /// with its probability (a lookup in the sorted listing).
  static bool agrees_with_listing(const Distribution& alt, const ComputeAction& a,
                                  const std::vector<std::size_t>& order) {
    for (const Outcome& o : alt.outcomes) {
      const auto it = std::lower_bound(order.begin(), order.end(), o.destination, [&](std::size_t x, const Point& d) {
        return a.outcomes[x].destination < d;
      });
      if (it == order.end() || a.outcomes[*it].destination != o.destination) return false;
      if (a.outcomes[*it].probability != o.probability) return false;
    }
    return true;
  }

  /// Why no alternative matched; `expanded` is the number of outcomes the
  /// last round asked for when it asked for the whole listing and one more,
  /// else 0.
  [[noreturn]] void fail_unmatched(const std::vector<Distribution>& alts, std::size_t expanded,
                                   const ComputeAction& a, const std::string& label) {
    bool all_truncated = !alts.empty();
    bool inexact = false;
    for (const Distribution& alt : alts) {
      if (sgn(alt.residual) == 0) all_truncated = false;
      if (!alt.exact) inexact = true;
    }
    if (alts.empty()) fail(label + ": the algorithm offers no distribution for this view");
    if (all_truncated && expanded > 0) {
      fail(label + ": the algorithm's distribution for this view is infinite (residual mass " +
           shown(alts.front().residual) + " after " + std::to_string(expanded) +
           " outcomes): it can never be listed whole");
    }
    if (inexact) {
      fail(label + ": the algorithm's distribution is a rational approximation (simulation only), it cannot "
                   "be certified");
    }
    std::string theirs = spell(alts.front());
    if (alts.size() > 1) theirs = "any of its " + std::to_string(alts.size()) + " alternatives, first " + theirs;
    fail(label + ": outcomes differ from the algorithm's distribution for the robot's view: listed " +
         spell(a.outcomes) + ", algorithm " + theirs);
  }

  // -- point 4 ---------------------------------------------------------------
  void check_strongly_connected() {
    const std::size_t n = d_.states.size();
    std::vector<std::uint32_t> component(n);
    const std::uint32_t count = strong_components(graph_.view(), component);
    if (count == 1) return;
    // Name a witness pair: a state that the entry state does not reach, or
    // one that does not reach the entry state.
    in_.assign(n, {});
    for (std::size_t i = 0; i < edges_.size(); ++i) in_[edges_[i].to].push_back(i);
    const std::vector<bool> fwd = reach(entry_, false), bwd = reach(entry_, true);
    const std::string e = std::to_string(d_.states[entry_].id);
    for (std::size_t i = 0; i < n; ++i) {
      if (!fwd[i]) {
        fail("not strongly connected (" + std::to_string(count) + " strongly connected components): state " + e +
             " does not reach state " + std::to_string(d_.states[i].id));
      }
      if (!bwd[i]) {
        fail("not strongly connected (" + std::to_string(count) + " strongly connected components): state " +
             std::to_string(d_.states[i].id) + " does not reach state " + e);
      }
    }
    fail("not strongly connected (" + std::to_string(count) + " strongly connected components)");
  }

  /// The states that `from` reaches (`backwards`: that reach `from`; needs in_).
  std::vector<bool> reach(std::size_t from, bool backwards) const {
    std::vector<bool> seen(d_.states.size(), false);
    std::deque<std::size_t> todo{from};
    seen[from] = true;
    const auto visit = [&](std::size_t b) {
      if (!seen[b]) {
        seen[b] = true;
        todo.push_back(b);
      }
    };
    while (!todo.empty()) {
      poll(opt_);
      const std::size_t u = todo.front();
      todo.pop_front();
      if (backwards) {
        for (std::size_t ei : in_[u]) visit(edges_[ei].from);
      } else {
        for (std::size_t ei = first_edge(u); ei < first_edge(u + 1); ++ei) visit(edges_[ei].to);
      }
    }
    return seen;
  }

  /// The transitions out of listed state u are edges_[first_edge(u)] ..
  /// edges_[first_edge(u + 1) - 1]: the targets of its actions in graph_.
  std::size_t first_edge(std::size_t u) const { return graph_.target_begin[graph_.action_begin[u]]; }

  // -- point 5 ---------------------------------------------------------------
  void check_collision() {
    for (std::size_t i = 0; i < d_.states.size(); ++i) {
      poll(opt_);
      if (has_collision(d_.states[i].robots)) {
        collision_ = i;
        return;
      }
    }
    fail("no state with a shared location (no listed state has two robots at the same location)");
  }

  // -- point 6 ---------------------------------------------------------------
  void check_every_robot_computes() {
    for (int k = 0; k < d_.robots; ++k) {
      if (!computes_.count(k)) {
        fail("robot " + std::to_string(k) + " never computes (no listed compute action: the scheduler is not fair)");
      }
    }
  }

  // -- the scale rule ---------------------------------------------------------
  // sigma(s): the squared scale of state s's coordinates relative to concrete
  // coordinates.  Along s -> t with map M, sigma(t) = sigma(s) |M.a|^2.  In a
  // strongly connected graph sigma is consistent (one value per state) iff
  // every closed walk has scale^2 product 1.

  struct Potentials {
    std::vector<std::optional<Rational>> sigma;
    std::vector<std::string> via;             // how each state got its value
    std::optional<std::size_t> conflict;      // an edge s -> t with sigma(s) w != sigma(t)
  };

  /// BFS from `root` with sigma(root) = `start`, stopping at the first conflict.
  Potentials potentials(std::size_t root, const Rational& start, const std::string& root_via) const {
    Potentials p;
    p.sigma.resize(d_.states.size());
    p.via.resize(d_.states.size());
    p.sigma[root] = start;
    p.via[root] = root_via;
    std::deque<std::size_t> todo{root};
    while (!todo.empty()) {
      poll(opt_);
      const std::size_t u = todo.front();
      todo.pop_front();
      for (std::size_t ei = first_edge(u); ei < first_edge(u + 1); ++ei) {
        const Edge& e = edges_[ei];
        const Rational s = *p.sigma[u] * e.scale2;
        if (!p.sigma[e.to]) {
          p.sigma[e.to] = s;
          p.via[e.to] = e.label;
          todo.push_back(e.to);
        } else if (*p.sigma[e.to] != s) {
          p.conflict = ei;
          return p;
        }
      }
    }
    return p;
  }

  /// Scale^2 product along a shortest path from `from` to `to` (exists: the
  /// graph is strongly connected).
  Rational path_product(std::size_t from, std::size_t to) const {
    std::vector<std::optional<Rational>> prod(d_.states.size());
    prod[from] = Rational(1);
    std::deque<std::size_t> todo{from};
    while (!todo.empty() && !prod[to]) {
      poll(opt_);
      const std::size_t u = todo.front();
      todo.pop_front();
      for (std::size_t ei = first_edge(u); ei < first_edge(u + 1); ++ei) {
        const Edge& e = edges_[ei];
        if (!prod[e.to]) {
          prod[e.to] = *prod[u] * e.scale2;
          todo.push_back(e.to);
        }
      }
    }
    return prod[to].value_or(Rational(1));
  }

  void check_scale(CheckResult& r) {
    const std::string cid = std::to_string(d_.states[collision_].id);

    // Informational: with potentials rooted at the first collision state c,
    // a conflict on s -> t gives two closed walks through c,
    // c ~> s -> t ~> c and c ~> t ~> c, whose products differ: one is != 1.
    const Potentials pc = potentials(collision_, Rational(1), "root");
    if (!pc.conflict) {
      r.loop_scale2 = Rational(1);
      notes_.push_back("every loop keeps the concrete scale (scale^2 product 1 around collision state " + cid + ")");
    } else {
      const Edge& e = edges_[*pc.conflict];
      const Rational back = path_product(e.to, collision_);
      Rational walk = *pc.sigma[e.from] * e.scale2 * back;
      if (walk == 1) walk = *pc.sigma[e.to] * back;
      r.loop_scale2 = walk;
      notes_.push_back("a loop through collision state " + cid + " has scale^2 product " + spell_scale2(walk) +
                       (walk > 1 ? ": the concrete configuration shrinks at every turn (valid only because "
                                   "min_move = 0: infinitesimal moves)"
                                 : ": the concrete configuration grows at every turn (with min_move > 0 this "
                                   "checker requires scale 1 on every loop)"));
    }
    if (sgn(d_.model.min_move) == 0) return;

    // min_move > 0: sigma from the entry, in concrete units, must be consistent.
    const Potentials pe = potentials(entry_, d_.entry.map.scale2(), "entry.map");
    if (pe.conflict) {
      const Edge& e = edges_[*pe.conflict];
      fail("loop scale factor ≠ 1 with min_move > 0: state " + std::to_string(d_.states[e.to].id) +
           " has scale^2 " + shown(*pe.sigma[e.to]) + " via " + pe.via[e.to] + " but " +
           shown(*pe.sigma[e.from] * e.scale2) + " via " + e.label);
    }
    const Rational d2 = d_.model.min_move * d_.model.min_move;
    for (const MoveRef& m : moves_) {
      poll(opt_);
      const Robot& rb = d_.states[m.state].robots[static_cast<std::size_t>(m.step->robot)];
      if (m.step->to == rb.d) continue;
      const Rational len2 = dist2(rb.l, m.step->to);
      const Rational& sigma = *pe.sigma[m.state];
      if (len2 < d2 * sigma) {
        fail(m.label + ": robot " + std::to_string(m.step->robot) + " moves less than min_move " +
             shown(d_.model.min_move) +
             " in concrete units without reaching its destination (squared length " + shown(len2) +
             " in state coordinates, state scale^2 " + shown(sigma) + ", so " +
             shown(len2 / sigma) + " concretely, below " + shown(d2) + ")");
      }
    }
    notes_.push_back("every move covers min_move " + shown(d_.model.min_move) +
                     " in concrete units or reaches its destination");
  }

  struct MoveRef {
    std::size_t state;
    const MoveStep* step;
    std::string label;
  };

  const Certificate& d_;
  const CheckOptions& opt_;
  std::unique_ptr<Algorithm> alg_;
  std::map<std::uint64_t, std::size_t> index_;
  std::vector<const StrategyEntry*> entries_;
  std::size_t entry_ = 0;
  std::size_t collision_ = 0;
  std::set<int> computes_;
  std::vector<Edge> edges_;
  ActionGraph graph_;                          // the listed states, actions and successors
  std::vector<std::vector<std::size_t>> in_;  // edge indices by target state, once needed
  std::vector<MoveRef> moves_;
  std::vector<std::string> notes_;
};

}  // namespace

CheckResult check_certificate(const Certificate& certificate, const CheckOptions& options) {
  // An interrupted check frees what it built while the exception passes;
  // a command that must exit at once does so itself (ascat verify ends the
  // process from its Ctrl-C path, and after a second from its alarm).
  Checker checker(certificate, options);
  return checker.run();
}

}  // namespace ascat
