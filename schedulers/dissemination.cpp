#include "schedulers/dissemination.hpp"

#include "schedulers/theorem_support.hpp"

#include <deque>
#include <set>

namespace ascat {

namespace {

enum class Phase { compute_all, travel, over };

class Dissemination : public Scheduler {
public:
  explicit Dissemination(const SchedulerOptions& o) : o_(o) {}
  std::string name() const override { return "dissemination"; }

  void check(const Configuration& start, const Model& m) const override {
    if (m.dimension != 1 || !m.sees() || !m.weak_local() || !m.flexible() || sgn(m.min_move) != 0) {
      unmet_hypothesis(name(), "the line, vision, weak local multiplicity and flexible moves with min-move 0 "
                               "(Section 6's setting: --dimension 1 --vision yes --multiplicity weak-local "
                               "--moves flexible)");
    }
    if (start.size() < 4 || occupied_locations(start).size() != 1 || first_moving_robot(start) >= 0) {
      unmet_hypothesis(name(), "at least 4 robots idle at one location (--start together)");
    }
  }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (phase_ == Phase::over) return fallback(c, m, rng);
    if (!planned_.empty()) {
      const Step s = planned_.front();
      planned_.pop_front();
      return s;
    }
    if (phase_ == Phase::compute_all) {
      if (!started_) {
        started_ = true;
        origin_ = c[0].l;
        for (std::size_t i = 0; i < c.size(); ++i) planned_.push_back(LookCompute{static_cast<int>(i), Frame::identity()});
        return next(c, m, rng);
      }
      if (!choose(c)) {
        aborted_ = true;
        return over(c, m, rng);
      }
      phase_ = Phase::travel;
      return next(c, m, rng);
    }
    // Travel: q* computed (or nothing yet): bring it back strictly inside
    // ]origin, p[ if its destination is outside.
    if (star_ >= 0) {
      const Robot& s = c[static_cast<std::size_t>(star_)];
      const int k = star_;
      star_ = -1;
      if (!s.idle()) {
        Point to = s.d;
        Interrupt in = Interrupt::no;
        while (!inside(to.x)) {
          to = s.l + Rational(1, 2) * (to - s.l);
          in = Interrupt::yes;
        }
        return MoveStep{k, to, in};
      }
    }
    while (next_held_ < held_.size()) {
      const int q = held_[next_held_];
      const Rational x = c[static_cast<std::size_t>(q)].l.x;
      // The nearest disseminated robot ahead of q that q has not met.
      int star = -1;
      for (int k : spread_) {
        if (met_.count(k)) continue;
        const Rational y = c[static_cast<std::size_t>(k)].l.x;
        if (ahead(y, x) && (star < 0 || ahead(c[static_cast<std::size_t>(star)].l.x, y))) star = k;
      }
      if (star >= 0) {
        met_.insert(star);
        star_ = star;
        planned_.push_back(LookCompute{star, Frame::identity()});
        return MoveStep{q, c[static_cast<std::size_t>(star)].l, Interrupt::no};
      }
      ++next_held_;
      met_.clear();
      return MoveStep{q, p_, Interrupt::yes};
    }
    return over(c, m, rng);
  }

  void observe(const Step& step, const Outcome* drawn, const Configuration& after) override {
    if (phase_ == Phase::over || drawn == nullptr) return;
    coins_ += drawn->coins;
    if (robots_at(after, after[static_cast<std::size_t>(robot_of(step))].l) > 1) ++on_multiplicity_;
  }

  Figures figures() const override {
    return {{"coins", to_double(coins_)},
            {"computes_on_multiplicity", static_cast<double>(on_multiplicity_)},
            {"disseminated", static_cast<double>(spread_.size())},
            {"held", static_cast<double>(held_.size())},
            {"aborted", aborted_ ? 1.0 : 0.0}};
  }

private:
  static double to_double(const Rational& q) { return q.get_d(); }

  /// Step 1's choice of side and p, and step 2's dissemination (planned).
  bool choose(const Configuration& c) {
    std::vector<int> right, left;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int s = sgn(c[i].d.x - origin_.x);
      if (s > 0) right.push_back(static_cast<int>(i));
      if (s < 0) left.push_back(static_cast<int>(i));
    }
    const std::vector<int>& go = right.size() >= left.size() ? right : left;
    if (go.size() < 2) return false;
    side_ = &go == &right ? 1 : -1;
    Rational nearest = abs_value(c[static_cast<std::size_t>(go[0])].d.x - origin_.x);
    for (int k : go) nearest = std::min(nearest, abs_value(c[static_cast<std::size_t>(k)].d.x - origin_.x));
    p_ = origin_ + Point(Rational(side_) * nearest / 2, Rational(0));
    const std::size_t k = go.size() / 2;
    spread_.assign(go.begin(), go.begin() + static_cast<std::ptrdiff_t>(k));
    held_.assign(go.begin() + static_cast<std::ptrdiff_t>(k), go.end());
    for (std::size_t j = 0; j < k; ++j) {
      const Point to = origin_ + Rational(static_cast<long>(j + 1), static_cast<long>(k + 1)) * (p_ - origin_);
      planned_.push_back(MoveStep{spread_[j], to, Interrupt::yes});
    }
    return true;
  }

  /// Strictly between the origin and p.
  bool inside(const Rational& x) const {
    return sgn(x - origin_.x) == side_ && sgn(p_.x - x) == side_;
  }
  /// y is strictly ahead of x toward p.
  bool ahead(const Rational& y, const Rational& x) const { return sgn(y - x) == side_; }

  Step over(const Configuration& c, const Model& m, Rng& rng) {
    phase_ = Phase::over;
    return fallback(c, m, rng);
  }
  Step fallback(const Configuration& c, const Model& m, Rng& rng) {
    if (!fallback_) fallback_ = make_async_random(o_);
    return fallback_->next(c, m, rng);
  }

  SchedulerOptions o_;
  std::unique_ptr<Scheduler> fallback_;
  std::deque<Step> planned_;
  Phase phase_ = Phase::compute_all;
  bool started_ = false, aborted_ = false;
  Point origin_, p_;
  int side_ = 1, star_ = -1;
  std::vector<int> spread_, held_;
  std::size_t next_held_ = 0;
  std::set<int> met_;
  Rational coins_{0};
  std::size_t on_multiplicity_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_dissemination(const SchedulerOptions& o) { return std::make_unique<Dissemination>(o); }

}  // namespace ascat
