#include "schedulers/aim_at_robot.hpp"

#include "schedulers/theorem_support.hpp"

namespace ascat {

namespace {

constexpr int kTarget = 0;
constexpr int kHunter = 1;
/// The hunter acts this many times between two turns of the others.
constexpr std::size_t kHunterTurns = 2;

class AimAtRobot : public Scheduler {
public:
  explicit AimAtRobot(const SchedulerOptions& o) : o_(o) {}
  std::string name() const override { return "aim-at-robot"; }
  bool stops_at_apart() const override { return false; }

  void check(const Configuration& start, const Model& m) const override {
    if (m.sees() || m.weak_local()) {
      unmet_hypothesis(name(), "blind robots without multiplicity detection (Theorem 10's setting: "
                               "--vision no --multiplicity none)");
    }
    if (start.size() < 2) unmet_hypothesis(name(), "at least 2 robots (a hunter and a target)");
    // Blind and without the bit, every robot sees the same view, whatever
    // the frame: one distribution decides whether a coincidence exists.
    const Distribution d = distribution_of(*o_.algorithm, start, m, kHunter, Frame::identity(), o_.expansion);
    if (most_likely_move(d) < 0) {
      unmet_hypothesis(name(), "an algorithm that moves with positive probability (this one always stays, so it "
                               "cannot separate stacked robots)");
    }
  }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (first_call_) {
      first_call_ = false;
      seen_apart_ = is_apart(c);
      collision_ = has_collision(c);
    }
    // Every compute of this schedule is followed by a full move.
    if (const int k = first_moving_robot(c); k >= 0) return MoveStep{k, c[static_cast<std::size_t>(k)].d, Interrupt::no};
    if (others_next_ > 0) {
      // The others' turn: robot 0, then 2, 3, ... (the hunter is skipped).
      const int k = others_next_ == 1 ? kTarget : static_cast<int>(others_next_);
      others_next_ = others_next_ == 1 ? 2 : others_next_ + 1;
      if (others_next_ >= c.size()) others_next_ = 0;
      return LookCompute{k, Frame::identity()};
    }
    ++hunter_turns_;
    if (hunter_turns_ % kHunterTurns == 0) others_next_ = 1;
    const Point& p = c[kHunter].l;
    const Point& t = c[kTarget].l;
    aiming_ = false;
    if (p == t) return LookCompute{kHunter, Frame::identity()};
    const Distribution d = distribution_of(*o_.algorithm, c, m, kHunter, Frame::identity(), o_.expansion);
    const int best = most_likely_move(d);
    if (best < 0) return LookCompute{kHunter, Frame::identity()};  // only a truncated enumeration can get here
    aiming_ = true;
    aim_ = d.outcomes[static_cast<std::size_t>(best)].destination;
    ++aims_;
    return LookCompute{kHunter, coincidence_frame(p, t, aim_)};
  }

  void observe(const Step& step, const Outcome* drawn, const Configuration& after) override {
    ++steps_;
    if (drawn != nullptr && aiming_ && robot_of(step) == kHunter) {
      // The view does not depend on the frame, so the outcome drawn is the
      // aimed one exactly when its local destination is.
      hits_ += drawn->destination == aim_;
      aiming_ = false;
    }
    const bool now = has_collision(after);
    if (now && !collision_) {
      ++entered_;
      if (seen_apart_ && first_meeting_ == 0) first_meeting_ = steps_;
    }
    collision_ = now;
    if (is_apart(after)) seen_apart_ = true;
  }

  Figures figures() const override {
    return {{"aims", static_cast<double>(aims_)},
            {"hits", static_cast<double>(hits_)},
            {"collisions_entered", static_cast<double>(entered_)},
            {"first_meeting_step", static_cast<double>(first_meeting_)},
            {"met_again", first_meeting_ > 0 ? 1.0 : 0.0}};
  }

private:
  SchedulerOptions o_;
  bool first_call_ = true, seen_apart_ = false, collision_ = false, aiming_ = false;
  Point aim_;
  std::size_t others_next_ = 0;  ///< 0: the hunter's turn; else the next other robot (1 stands for robot 0)
  std::size_t hunter_turns_ = 0, aims_ = 0, hits_ = 0, entered_ = 0, first_meeting_ = 0, steps_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_aim_at_robot(const SchedulerOptions& o) { return std::make_unique<AimAtRobot>(o); }

}  // namespace ascat
