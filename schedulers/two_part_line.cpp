#include "schedulers/two_part_line.hpp"

#include "schedulers/theorem_support.hpp"

#include <optional>

namespace ascat {

namespace {

constexpr int kA = 0;
constexpr int kB = 1;
/// B aims this many times between two computes of A (absolute rules).
constexpr std::size_t kAimsPerTurnOfA = 2;
/// Moves of B while A is on hold before an attempt is given up.
constexpr std::size_t kMaxWalk = 64;
/// Rounds of the coincidence-frame search, and frames tried per round.
constexpr std::size_t kFrameRounds = 3, kFramesPerRound = 8;

Frame frame_z(const Rational& z) {
  Frame f;
  f.z = Point(z, Rational(0));
  return f;
}

Step full_move(const Configuration& c, int k) { return MoveStep{k, c[static_cast<std::size_t>(k)].d, Interrupt::no}; }

/// Robot k's outcomes in global coordinates (probability, destination).
std::vector<std::pair<Rational, Point>> global_outcomes(const Distribution& d, const Point& p, const Frame& f) {
  std::vector<std::pair<Rational, Point>> out;
  for (const Outcome& o : d.outcomes) if (sgn(o.probability) > 0) out.emplace_back(o.probability, to_global(f, p, o.destination));
  return out;
}

/// Whether the two lists hold the same pairs (order aside).
bool same_outcomes(const std::vector<std::pair<Rational, Point>>& x, const std::vector<std::pair<Rational, Point>>& y) {
  if (x.size() != y.size()) return false;
  for (const auto& o : x) {
    bool found = false;
    for (const auto& q : y) found = found || q == o;
    if (!found) return false;
  }
  return true;
}

/// The sign of (p - from) along the line.
int side(const Point& from, const Point& p) { return sgn(p.x - from.x); }

class TwoPartLine : public Scheduler {
public:
  explicit TwoPartLine(const SchedulerOptions& o) : o_(o) {}
  std::string name() const override { return "two-part-line"; }
  bool stops_at_apart() const override { return false; }

  void check(const Configuration& start, const Model& m) const override {
    if (m.dimension != 1 || !m.sees() || m.weak_local() || sgn(m.min_move) != 0) {
      unmet_hypothesis(name(), "the line, vision, no multiplicity detection and min-move 0 (Theorem 9's setting: "
                               "--dimension 1 --multiplicity none --min-move 0)");
    }
    if (start.size() == 3) {
      if (!stack_of_two(start)) {
        unmet_hypothesis(name(), "with 3 robots (the proof's first part), two of them on one location and the third "
                                 "elsewhere, all idle (--start stacks:1,2)");
      }
    } else if (start.size() != 2) {
      unmet_hypothesis(name(), "2 robots (the proof's second part) or 3 (its first part, --start stacks:1,2)");
    }
  }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (first_call_) {
      first_call_ = false;
      collision_ = has_collision(c);
      part_ = c.size() == 3 ? 1 : 2;
      if (part_ == 1) start_part1(c, m);
    }
    if (fallback_) {
      if (!async_) async_ = make_async_random(o_);
      return async_->next(c, m, rng);
    }
    return part_ == 1 ? next_part1(c, m, rng) : next_part2(c, m);
  }

  // The alternative the schedule planned for this compute (the scheduler's
  // choice where the algorithm leaves one); async-random, once it plays,
  // chooses at random.
  std::size_t choose_alternative(const std::vector<Distribution>& alts, Rng& rng) override {
    if (fallback_ && async_) return async_->choose_alternative(alts, rng);
    return planned_ < alts.size() ? planned_ : 0;
  }

  void observe(const Step& step, const Outcome* drawn, const Configuration& after) override {
    const bool now = has_collision(after);
    meetings_ += now && !collision_;
    collision_ = now;
    if (drawn == nullptr) return;
    const int k = robot_of(step);
    const Robot& r = after[static_cast<std::size_t>(k)];
    if (aim_ && k == aimer_) hits_ += r.d == *aim_;
    aim_.reset();
    // Part 1's premise: a stacked robot never decides to move toward A.
    if (part_ == 1 && !fallback_ && k != a1_ && side(r.l, r.d) == -dir_) fallback_ = true;
  }

  Figures figures() const override {
    return {{"meetings", static_cast<double>(meetings_)},
            {"met_again", meetings_ > 0 ? 1.0 : 0.0},
            {"attempts", static_cast<double>(attempts_)},
            {"hits", static_cast<double>(hits_)},
            {"part", static_cast<double>(part_)},
            {"part1_inapplicable", part1_inapplicable_ ? 1.0 : 0.0},
            {"fallback", fallback_ ? 1.0 : 0.0}};
  }

private:
  static bool stack_of_two(const Configuration& c) {
    for (const Robot& r : c) if (!r.idle()) return false;
    return occupied_locations(c).size() == 2;
  }

  /// Robot k's alternatives (one distribution for most algorithms; the
  /// scheduler picks one, choose_alternative()).
  std::vector<Distribution> alts(const Configuration& c, const Model& m, int k, const Frame& f) const {
    return o_.algorithm->alternatives(view_of(c, m, k, f), o_.expansion);
  }

  /// A compute of robot k in `f`, drawing from alternative `alt`.
  Step compute(int k, const Frame& f, std::size_t alt = 0) {
    planned_ = alt;
    return LookCompute{k, f};
  }

  /// The probability that robot k, at p, moves strictly toward `target`
  /// (global), plus the residual mass.
  static Rational mass_toward(const Distribution& d, const Point& p, const Frame& f, const Point& target) {
    Rational s = d.residual;
    for (const auto& [q, g] : global_outcomes(d, p, f)) if (g != p && side(p, g) == side(p, target)) s += q;
    return s;
  }

  /// The alternative of robot k (identity frame) with the most (or, with
  /// `least`, the least) mass toward `target`; the first of equals.
  std::size_t alternative_toward(const Configuration& c, const Model& m, int k, const Point& target,
                                 bool least = false) const {
    const auto as = alts(c, m, k, Frame::identity());
    const Point& p = c[static_cast<std::size_t>(k)].l;
    std::size_t best = 0;
    Rational best_mass = mass_toward(as[0], p, Frame::identity(), target);
    for (std::size_t i = 1; i < as.size(); ++i) {
      const Rational w = mass_toward(as[i], p, Frame::identity(), target);
      if (least ? w < best_mass : w > best_mass) best = i, best_mass = w;
    }
    return best;
  }

  // ---- Part 1 -------------------------------------------------------------

  void start_part1(const Configuration& c, const Model& m) {
    for (int k = 0; k < 3; ++k) {
      if (robots_at(c, c[static_cast<std::size_t>(k)].l) == 1) a1_ = k;
    }
    b1_ = a1_ == 0 ? 1 : 0;
    c1_ = 3 - a1_ - b1_;
    const Point& s = c[static_cast<std::size_t>(b1_)].l;
    dir_ = side(c[static_cast<std::size_t>(a1_)].l, s);
    // The proof's case: no mass toward A, in the frames of the schedule (the
    // identity); an alternative without any, when the algorithm leaves the
    // choice to the scheduler.
    const std::size_t alt = alternative_toward(c, m, b1_, c[static_cast<std::size_t>(a1_)].l, true);
    if (sgn(mass_toward(alts(c, m, b1_, Frame::identity())[alt], s, Frame::identity(),
                        c[static_cast<std::size_t>(a1_)].l)) > 0) {
      part1_inapplicable_ = fallback_ = true;
    }
  }

  Step next_part1(const Configuration& c, const Model& m, Rng& rng) {
    const Robot& a = c[static_cast<std::size_t>(a1_)];
    const Robot& b = c[static_cast<std::size_t>(b1_)];
    const Robot& cc = c[static_cast<std::size_t>(c1_)];
    if (!a.idle()) return full_move(c, a1_);
    // A must stay on its side of B and C (its moves are the algorithm's).
    if (side(a.l, b.l) != dir_ || side(a.l, cc.l) != dir_) return give_up(c, m, rng);
    if (b.l == cc.l) {
      if (b.idle() || cc.idle()) {
        if (a_owed_) {
          a_owed_ = false;
          // A keeps to its side as far as the algorithm lets it.
          return compute(a1_, Frame::identity(), alternative_toward(c, m, a1_, b.l, true));
        }
        ++attempts_;
        const int k = b.idle() ? b1_ : c1_;
        return compute(k, Frame::identity(), alternative_toward(c, m, k, a.l, true));
      }
      // Both decided: the nearer destination leads (B on a tie).
      const Rational db = abs(b.d.x - b.l.x), dc = abs(cc.d.x - cc.l.x);
      return full_move(c, db <= dc ? b1_ : c1_);
    }
    // Apart: the follower moves to the leader, which stands on its way.
    for (const auto& [f, l] : {std::pair<int, int>{b1_, c1_}, std::pair<int, int>{c1_, b1_}}) {
      const Robot& rf = c[static_cast<std::size_t>(f)];
      const Robot& rl = c[static_cast<std::size_t>(l)];
      if (rf.idle() || !rl.idle()) continue;
      if (side(rf.l, rl.l) != side(rf.l, rf.d) || side(rl.l, rf.d) == -side(rf.l, rf.d)) continue;
      if (++rounds_ % 2 == 0) a_owed_ = true;
      return MoveStep{f, rl.l, Interrupt::no};
    }
    return give_up(c, m, rng);
  }

  Step give_up(const Configuration& c, const Model& m, Rng& rng) {
    fallback_ = true;
    if (!async_) async_ = make_async_random(o_);
    return async_->next(c, m, rng);
  }

  // ---- Part 2 -------------------------------------------------------------

  enum class State { begin, a_computed, window, final_compute, separate };

  Step next_part2(const Configuration& c, const Model& m) {
    if (state_ == State::window || state_ == State::final_compute) {
      if (has_collision(c)) state_ = State::separate;
    }
    switch (state_) {
      case State::separate: return separate(c, m);
      case State::begin: return begin(c, m);
      case State::a_computed: return a_computed(c, m);
      case State::window: return window(c, m);
      case State::final_compute: return final_compute(c, m);
    }
    return begin(c, m);
  }

  Step separate(const Configuration& c, const Model& m) {
    if (const int k = first_moving_robot(c); k >= 0) return full_move(c, k);
    if (!has_collision(c)) {
      state_ = State::begin;
      return begin(c, m);
    }
    sep_turn_ = 1 - sep_turn_;
    return compute(sep_turn_, Frame::identity());
  }

  Step begin(const Configuration& c, const Model& m) {
    if (const int k = first_moving_robot(c); k >= 0) return full_move(c, k);
    if (has_collision(c)) {
      state_ = State::separate;
      return separate(c, m);
    }
    if (b_owed_) {
      b_owed_ = false;
      return compute(kB, Frame::identity(), alternative_toward(c, m, kB, c[kA].l));
    }
    const Point& a = c[kA].l;
    const Point& b = c[kB].l;
    const auto one = alts(c, m, kB, frame_z(Rational(1))), two = alts(c, m, kB, frame_z(Rational(2)));
    bool invariant = one.size() == two.size();
    for (std::size_t i = 0; invariant && i < one.size(); ++i) {
      invariant = same_outcomes(global_outcomes(one[i], b, frame_z(Rational(1))),
                                global_outcomes(two[i], b, frame_z(Rational(2))));
    }
    ++attempts_;
    if (invariant) {
      state_ = State::a_computed;
      return compute(kA, Frame::identity(), alternative_toward(c, m, kA, b));
    }
    // A rule of absolute distances: aim B at A; A computes every few aims.
    if (a_owed_) {
      a_owed_ = false;
      return compute(kA, Frame::identity());
    }
    if (++aims_ % kAimsPerTurnOfA == 0) a_owed_ = true;
    if (const auto f = coincidence(c, m, b, a)) {
      aimer_ = kB;
      aim_ = a;
      return compute(kB, f->first, f->second);
    }
    return compute(kB, Frame::identity(), alternative_toward(c, m, kB, a));
  }

  /// A frame of B and an alternative in which one of its outcomes is `t`
  /// exactly (global), of largest probability among those found.
  std::optional<std::pair<Frame, std::size_t>> coincidence(const Configuration& c, const Model& m, const Point& p,
                                                           const Point& t) const {
    std::vector<Rational> tried, round{Rational(1)};
    std::optional<std::pair<Frame, std::size_t>> best;
    Rational best_p(0);
    for (std::size_t r = 0; r < kFrameRounds && !round.empty(); ++r) {
      std::vector<Rational> next;
      for (const Rational& z : round) {
        tried.push_back(z);
        const auto as = alts(c, m, kB, frame_z(z));
        for (std::size_t i = 0; i < as.size(); ++i) for (const Outcome& o : as[i].outcomes) {
          if (sgn(o.probability) <= 0 || o.destination.is_zero()) continue;
          if (to_global(frame_z(z), p, o.destination) == t) {
            if (o.probability > best_p) best_p = o.probability, best = std::make_pair(frame_z(z), i);
            continue;
          }
          if (sgn(o.destination.y) != 0) continue;
          const Rational w = (t.x - p.x) / o.destination.x;
          bool seen = false;
          for (const Rational& q : tried) seen = seen || q == w;
          for (const Rational& q : next) seen = seen || q == w;
          if (!seen && next.size() < kFramesPerRound) next.push_back(w);
        }
      }
      round = std::move(next);
    }
    return best;
  }

  Step a_computed(const Configuration& c, const Model& m) {
    const Robot& a = c[kA];
    const Point& b = c[kB].l;
    if (!a.idle() && side(a.l, a.d) == side(a.l, b)) {
      walk_ = 0;
      state_ = State::window;
      return window(c, m);
    }
    // A stays or moves away: it completes its move and B takes a turn.
    state_ = State::begin;
    b_owed_ = true;
    return begin(c, m);
  }

  /// A on hold (at its location, toward t_A), B idle or moving.
  Step window(const Configuration& c, const Model& m) {
    const Robot& a = c[kA];
    const Robot& b = c[kB];
    if (!b.idle()) return full_move(c, kB);
    if (a.idle()) {
      // A was stopped on t_A itself and B drew another outcome.
      state_ = State::begin;
      return begin(c, m);
    }
    if (b.l == a.d) {
      state_ = State::begin;
      return full_move(c, kA);
    }
    if (const auto x = window_point(c, m)) {
      state_ = State::final_compute;
      final_alt_ = x->second;
      return MoveStep{kA, x->first, Interrupt::no};
    }
    if (++walk_ > kMaxWalk) {
      state_ = State::begin;
      return full_move(c, kA);
    }
    return compute(kB, Frame::identity(), alternative_toward(c, m, kB, a.l));
  }

  /// A stopped at x: B computes.  Then (window()) B moves all the way: on
  /// t_A, A follows; elsewhere B waits for a new window.
  Step final_compute(const Configuration& c, const Model& m) {
    state_ = State::window;
    aimer_ = kB;
    aim_ = c[kA].d;
    return compute(kB, Frame::identity(), final_alt_);
  }

  /// A point x of ]A's location, t_A] and an alternative from which B, idle
  /// at y, has an outcome with destination t_A exactly (the one of largest
  /// probability among the candidates), or none.
  std::optional<std::pair<Point, std::size_t>> window_point(const Configuration& c, const Model& m) const {
    const Point p = c[kA].l, t = c[kA].d, y = c[kB].l;
    auto at = [&](const Point& x) {
      Configuration h = c;
      h[kA].l = x;
      std::vector<std::vector<std::pair<Rational, Point>>> out;
      for (const Distribution& d : alts(h, m, kB, Frame::identity())) {
        out.push_back(global_outcomes(d, y, Frame::identity()));
      }
      return out;
    };
    const Point x1 = t, x2 = Rational(1, 2) * (p + t);
    std::vector<Point> candidates{x1};
    const auto g1 = at(x1), g2 = at(x2);
    // For a rule whose destination is affine in A's location, pair the
    // outcomes at x1 and x2 (of one alternative) and solve for the point that
    // sends one to t.
    for (std::size_t i = 0; i < g1.size() && i < g2.size(); ++i) {
      for (const auto& [p1, d1] : g1[i]) {
        for (const auto& [p2, d2] : g2[i]) {
          if (d1.x == d2.x) continue;
          candidates.emplace_back(x1.x + (t.x - d1.x) * (x2.x - x1.x) / (d2.x - d1.x), Rational(0));
        }
      }
    }
    std::optional<std::pair<Point, std::size_t>> best;
    Rational best_p(0);
    const int s = side(p, t);
    for (const Point& x : candidates) {
      if (side(p, x) != s || side(x, t) == -s || x == y) continue;
      const auto g = at(x);
      for (std::size_t i = 0; i < g.size(); ++i) {
        for (const auto& [q, d] : g[i]) {
          if (d == t && q > best_p) best_p = q, best = std::make_pair(x, i);
        }
      }
    }
    return best;
  }

  SchedulerOptions o_;
  std::unique_ptr<Scheduler> async_;
  bool first_call_ = true, collision_ = false, fallback_ = false, part1_inapplicable_ = false;
  int part_ = 2;
  // Part 1: the robots' roles, the side of B and C seen from A, A's turns.
  int a1_ = 0, b1_ = 1, c1_ = 2, dir_ = 1;
  bool a_owed_ = false;
  std::size_t rounds_ = 0;
  // Part 2.
  State state_ = State::begin;
  bool b_owed_ = false;
  std::size_t final_alt_ = 0;
  int sep_turn_ = 1;
  std::size_t aims_ = 0, walk_ = 0;
  // The aimed compute: its robot and global destination.
  int aimer_ = -1;
  std::size_t planned_ = 0;  ///< the alternative of the next compute
  std::optional<Point> aim_;
  std::size_t meetings_ = 0, attempts_ = 0, hits_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_two_part_line(const SchedulerOptions& o) { return std::make_unique<TwoPartLine>(o); }

}  // namespace ascat
