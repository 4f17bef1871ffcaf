#include "schedulers/overshoot_routine.hpp"

#include "schedulers/theorem_support.hpp"

#include <algorithm>
#include <deque>
#include <optional>

namespace ascat {

namespace {

/// The roles of routine(i) in a configuration, when its assumptions hold.
struct Roles {
  int p = -1, q = -1, h = -1;
};

int side(const Rational& x) { return sgn(x); }

/// p, q sharing a location, h elsewhere, p idle, q not moving toward h.
/// When both are idle, p is the one that did not compute last (so both
/// compute in turn).
std::optional<Roles> roles_of(const Configuration& c, int last_computed) {
  if (c.size() != 3) return std::nullopt;
  for (int h = 0; h < 3; ++h) {
    const int a = (h + 1) % 3, b = (h + 2) % 3;
    const Robot& ra = c[static_cast<std::size_t>(a)];
    const Robot& rb = c[static_cast<std::size_t>(b)];
    const Robot& rh = c[static_cast<std::size_t>(h)];
    if (ra.l != rb.l || rh.l == ra.l) continue;
    Roles r{a, b, h};
    if (!ra.idle() && !rb.idle()) return std::nullopt;
    if (!ra.idle() || (rb.idle() && a == last_computed)) std::swap(r.p, r.q);
    const Robot& q = c[static_cast<std::size_t>(r.q)];
    if (!q.idle() && side(q.d.x - q.l.x) == side(rh.l.x - q.l.x)) return std::nullopt;
    return r;
  }
  return std::nullopt;
}

/// Where p, going toward h, stops on h.  The proof's h is idle; ours may be
/// moving (it was q of the previous routine, going away from p), and then
/// it first completes its move and p is stopped at its destination, so that
/// the next routine has an idle robot in its stack again.  (Stopping p on
/// h's current location would stack two moving robots: routine(i+1)'s
/// assumption fails.)  When h moves toward p (it never does here) it is
/// not waited for.
Point landing(const Robot& h) {
  return h.idle() ? h.l : h.d;
}

class OvershootRoutine : public Scheduler {
public:
  explicit OvershootRoutine(const SchedulerOptions& o) : o_(o) {}
  std::string name() const override { return "overshoot-routine"; }

  void check(const Configuration& start, const Model& m) const override {
    if (m.dimension != 1 || m.sees()) {
      unmet_hypothesis(name(), "blind robots on the line (Theorem 8's setting: --dimension 1 --vision no)");
    }
    if (start.size() != 3) unmet_hypothesis(name(), "exactly 3 robots (routine(i) of Theorem 8's proof)");
    if (!roles_of(start, -1)) {
      unmet_hypothesis(name(), "a start where exactly two robots share a location, one of them idle and the other "
                               "not moving toward the third (e.g. --start stacks:1,2)");
    }
  }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (fallback_) return fallback_->next(c, m, rng);
    if (!planned_.empty()) {
      const MoveStep mv = planned_.front();
      planned_.pop_front();
      return mv;
    }
    if (computed_) {
      computed_ = false;
      if (!react(c)) return abort(c, m, rng);
      if (!planned_.empty()) return next(c, m, rng);
    }
    const std::optional<Roles> r = roles_of(c, last_computed_);
    if (!r) return abort(c, m, rng);
    return compute(c, m, *r);
  }

  void observe(const Step& step, const Outcome* drawn, const Configuration& after) override {
    unscattered_ = !is_apart(after);
  }

  Figures figures() const override {
    return {{"routine_level", static_cast<double>(level_)},
            {"aborted", fallback_ ? 1.0 : 0.0},
            {"unscattered", unscattered_ ? 1.0 : 0.0}};
  }

private:
  /// p computes in a frame of scale s = 2D/m and of the sign that gives the
  /// smaller probability of stopping short of h (see below).
  Step compute(const Configuration& c, const Model& m, const Roles& r) {
    roles_ = r;
    const Robot& p = c[static_cast<std::size_t>(r.p)];
    const Robot& q = c[static_cast<std::size_t>(r.q)];
    const Point& h = c[static_cast<std::size_t>(r.h)].l;
    const Robot& rh = c[static_cast<std::size_t>(r.h)];
    Rational dist = abs_value(h.x - p.l.x);
    if (!q.idle()) dist = std::max(dist, abs_value(q.d.x - p.l.x));
    if (!rh.idle()) dist = std::max(dist, abs_value(rh.d.x - p.l.x));
    const Distribution d = distribution_of(*o_.algorithm, c, m, r.p, Frame::identity(), o_.expansion);
    // m: the largest |u| such that the moving outcomes with |u| >= m hold at
    // least 1 - 2^-(i+1) of the moving mass.  The residual mass of a
    // truncated enumeration counts as moving but never as long enough.
    std::vector<const Outcome*> moving;
    for (const Outcome& o : d.outcomes) if (!o.destination.is_zero()) moving.push_back(&o);
    Frame f;
    if (!moving.empty()) {
      std::sort(moving.begin(), moving.end(), [](const Outcome* a, const Outcome* b) {
        return abs_value(a->destination.x) > abs_value(b->destination.x);
      });
      const Rational need = (Rational(1) - inverse_power_of_two(level_ + 1)) * moving_mass(d);
      Rational held(0), mu = abs_value(moving.back()->destination.x);
      for (const Outcome* o : moving) {
        held += o->probability;
        if (held >= need) {
          mu = abs_value(o->destination.x);
          break;
        }
      }
      const Rational s = 2 * dist / mu;
      // Both signs give moves longer than 2D with that probability; only a
      // move toward h that stops short of it breaks the routine.  Take the
      // sign under which that has the smaller probability (+ on a tie).
      const int toward = side(h.x - p.l.x);
      const Rational reach = abs_value(landing(rh).x - p.l.x);
      auto short_mass = [&](int sign) {
        Rational mass(0);
        for (const Outcome* o : moving) {
          if (side(o->destination.x) * sign == toward && s * abs_value(o->destination.x) < reach) {
            mass += o->probability;
          }
        }
        return mass;
      };
      f.z = Point(short_mass(-1) < short_mass(1) ? Rational(-s) : s, Rational(0));
    }
    computed_ = true;
    last_computed_ = r.p;
    return LookCompute{r.p, f};
  }

  /// Plans the moves after p's compute; false when the routine aborts.
  bool react(const Configuration& c) {
    const Roles& r = roles_;
    const Robot& p = c[static_cast<std::size_t>(r.p)];
    const Robot& q = c[static_cast<std::size_t>(r.q)];
    const Point& h = c[static_cast<std::size_t>(r.h)].l;
    if (p.idle()) return true;  // p stays: the routine computes again, same i
    const Robot& rh = c[static_cast<std::size_t>(r.h)];
    const Rational go = p.d.x - p.l.x;
    if (side(go) == side(h.x - p.l.x)) {
      const Point at = landing(rh);
      if (side(at.x - p.l.x) != side(go) || abs_value(go) < abs_value(at.x - p.l.x)) return false;  // short of h
      if (!rh.idle()) planned_.push_back(MoveStep{r.h, rh.d, Interrupt::no});
      planned_.push_back(MoveStep{r.p, at, Interrupt::no});  // exactly onto h
    } else if (!q.idle()) {
      // Both go away from h, on the same side: the nearer destination is
      // reached, the other robot is stopped exactly there.
      const bool p_farther = abs_value(go) >= abs_value(q.d.x - q.l.x);
      const int near = p_farther ? r.q : r.p, far = p_farther ? r.p : r.q;
      const Point stop = c[static_cast<std::size_t>(near)].d;
      planned_.push_back(MoveStep{near, stop, Interrupt::no});
      planned_.push_back(MoveStep{far, stop, Interrupt::no});
    }
    ++level_;
    return true;
  }

  Step abort(const Configuration& c, const Model& m, Rng& rng) {
    planned_.clear();
    fallback_ = make_async_random(o_);
    return fallback_->next(c, m, rng);
  }

  SchedulerOptions o_;
  std::unique_ptr<Scheduler> fallback_;
  std::deque<MoveStep> planned_;
  Roles roles_;
  bool computed_ = false, unscattered_ = true;
  int last_computed_ = -1;
  std::size_t level_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_overshoot_routine(const SchedulerOptions& o) {
  return std::make_unique<OvershootRoutine>(o);
}

}  // namespace ascat
