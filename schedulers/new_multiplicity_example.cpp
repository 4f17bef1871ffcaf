#include "schedulers/new_multiplicity_example.hpp"

#include "schedulers/theorem_support.hpp"

#include <optional>

namespace ascat {

namespace {

/// The two stacks of the start: robots of the stack of 2, of the stack of 3.
struct Stacks {
  std::vector<int> two, three;
  Point at_two, at_three;
};

std::optional<Stacks> stacks_of(const Configuration& c) {
  const std::vector<Point> occ = occupied_locations(c);
  if (c.size() != 5 || occ.size() != 2) return std::nullopt;
  Stacks s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].idle()) return std::nullopt;
    (c[i].l == occ[0] ? s.two : s.three).push_back(static_cast<int>(i));
  }
  s.at_two = occ[0];
  s.at_three = occ[1];
  if (s.two.size() == 3) {
    std::swap(s.two, s.three);
    std::swap(s.at_two, s.at_three);
  }
  if (s.two.size() != 2) return std::nullopt;
  return s;
}

enum class Phase { pair, triple, r2_moves, r2_aims, meet, over };

class NewMultiplicityExample : public Scheduler {
public:
  explicit NewMultiplicityExample(const SchedulerOptions& o) : o_(o) {}
  std::string name() const override { return "new-multiplicity-example"; }

  void check(const Configuration& start, const Model& m) const override {
    if (!m.sees()) unmet_hypothesis(name(), "robots with vision (the introduction's example runs dp09)");
    if (!o_.algorithm->takes_suggestions()) {
      unmet_hypothesis(name(), "an algorithm that moves to a point of its Voronoi cell chosen by the scheduler "
                               "(takes suggested points, as dp09)");
    }
    if (!stacks_of(start)) unmet_hypothesis(name(), "a start of two stacks of 2 and 3 idle robots (--start stacks:2,3)");
  }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (phase_ == Phase::over) return fallback(c, m, rng);
    if (!s_) s_ = stacks_of(c);
    if (!queue_.empty()) {
      const Step st = queue_.front();
      queue_.erase(queue_.begin());
      return begin(st);
    }
    switch (phase_) {
      case Phase::pair: {
        // After both computed: exactly one mover goes on.
        std::vector<int> movers;
        for (int k : s_->two) if (!c[static_cast<std::size_t>(k)].idle()) movers.push_back(k);
        if (round_done_) {
          round_done_ = false;
          if (movers.size() == 2) return fail(c, m, rng);
          if (movers.size() == 1) {
            r1_ = movers[0];
            d_ = c[static_cast<std::size_t>(r1_)].d;
            phase_ = Phase::triple;
            return next(c, m, rng);
          }
        }
        for (int k : s_->two) queue_.push_back(LookCompute{k, Frame::identity()});
        round_done_ = true;
        return next(c, m, rng);
      }
      case Phase::triple: {
        std::vector<int> movers, stayers;
        for (int k : s_->three) (c[static_cast<std::size_t>(k)].idle() ? stayers : movers).push_back(k);
        if (round_done_) {
          round_done_ = false;
          if (movers.size() == 3) return fail(c, m, rng);
          if (movers.size() == 2) {
            r2_ = movers[0];
            phase_ = Phase::r2_moves;
            return next(c, m, rng);
          }
        }
        for (int k : stayers) queue_.push_back(LookCompute{k, Frame::identity()});
        round_done_ = true;
        return next(c, m, rng);
      }
      case Phase::r2_moves:
        phase_ = Phase::r2_aims;
        return MoveStep{r2_, c[static_cast<std::size_t>(r2_)].d, Interrupt::no};
      case Phase::r2_aims: {
        const Robot& r2 = c[static_cast<std::size_t>(r2_)];
        if (!r2.idle()) {
          if (r2.d != d_) return fail(c, m, rng);  // it drew another point (cannot happen when it took d)
          phase_ = Phase::meet;
          return next(c, m, rng);
        }
        if (missed_cell_) return fail(c, m, rng);
        return begin(LookCompute{r2_, Frame::identity()});
      }
      case Phase::meet: {
        const Robot& r1 = c[static_cast<std::size_t>(r1_)];
        const Robot& r2 = c[static_cast<std::size_t>(r2_)];
        if (!r1.idle()) return MoveStep{r1_, r1.d, Interrupt::no};
        if (!r2.idle()) return MoveStep{r2_, r2.d, Interrupt::no};
        created_ = 1;
        phase_ = Phase::over;
        return fallback(c, m, rng);
      }
      case Phase::over: break;
    }
    return fallback(c, m, rng);
  }

  std::vector<Point> suggested_points(const Configuration& c, const Model& m, const LookCompute& lc) override {
    // Called before choose_alternative() for every compute: the place to
    // note where the computing robot stands.
    at_ = c[static_cast<std::size_t>(lc.robot)].l;
    if (phase_ != Phase::r2_aims || lc.robot != r2_) return {};
    aim_local_ = to_local(lc.frame, at_, d_);
    return {aim_local_};
  }

  std::size_t choose_alternative(const std::vector<Distribution>& alts, Rng& rng) override {
    if (phase_ == Phase::over) return fallback_->choose_alternative(alts, rng);
    if (phase_ == Phase::r2_aims) {
      // The alternative with r1's destination (identity frame: local = global - location).
      for (std::size_t i = 0; i < alts.size(); ++i) {
        for (const Outcome& o : alts[i].outcomes) if (o.destination == aim_local_) return i;
      }
      missed_cell_ = true;  // d is not in r2's cell: the example fails after this compute
      return 0;
    }
    // The move nearest to the goal: the other stack (pair), d (triple).
    const Point goal = phase_ == Phase::pair ? s_->at_three - at_ : d_ - at_;
    std::size_t best = 0;
    std::optional<Rational> best_d2;
    for (std::size_t i = 0; i < alts.size(); ++i) {
      for (const Outcome& o : alts[i].outcomes) {
        if (o.destination.is_zero()) continue;
        const Rational d2 = dist2(o.destination, goal);
        if (!best_d2 || d2 < *best_d2) best_d2 = d2, best = i;
      }
    }
    return best;
  }

  Figures figures() const override {
    return {{"new_multiplicity_points", static_cast<double>(created_)},
            {"attempts", static_cast<double>(attempts_)},
            {"failed", failed_ ? 1.0 : 0.0}};
  }

private:
  /// Counts the computes of the schedule.
  Step begin(const Step& st) {
    if (std::holds_alternative<LookCompute>(st)) ++attempts_;
    return st;
  }

  Step fail(const Configuration& c, const Model& m, Rng& rng) {
    failed_ = true;
    phase_ = Phase::over;
    return fallback(c, m, rng);
  }

  Step fallback(const Configuration& c, const Model& m, Rng& rng) {
    if (!fallback_) fallback_ = make_async_random(o_);
    return fallback_->next(c, m, rng);
  }

private:
  SchedulerOptions o_;
  std::unique_ptr<Scheduler> fallback_;
  std::optional<Stacks> s_;
  std::vector<Step> queue_;
  Phase phase_ = Phase::pair;
  bool round_done_ = false, missed_cell_ = false, failed_ = false;
  int r1_ = -1, r2_ = -1;
  Point d_, at_, aim_local_;
  std::size_t created_ = 0, attempts_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_new_multiplicity_example(const SchedulerOptions& o) {
  return std::make_unique<NewMultiplicityExample>(o);
}

}  // namespace ascat
