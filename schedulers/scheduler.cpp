#include "schedulers/scheduler.hpp"

#include "geometry/errors.hpp"
#include "schedulers/aim_at_robot.hpp"
#include "schedulers/dissemination.hpp"
#include "schedulers/new_multiplicity_example.hpp"
#include "schedulers/overshoot_routine.hpp"
#include "schedulers/two_part_line.hpp"

#include <vector>

namespace ascat {

FrameFamily parse_frame_family(const std::string& s) {
  if (s == "identity") return FrameFamily::identity;
  if (s == "rotations") return FrameFamily::rotations;
  if (s == "random") return FrameFamily::random;
  throw InputError("unknown frame family '" + excerpt(s) + "' (expected identity, rotations or random)");
}

std::string to_string(FrameFamily f) {
  switch (f) {
    case FrameFamily::identity: return "identity";
    case FrameFamily::rotations: return "rotations";
    case FrameFamily::random: return "random";
  }
  return "?";
}

Frame draw_frame(FrameFamily family, const Model& m, Rng& rng) {
  Frame f;
  if (family == FrameFamily::identity) return f;
  const bool line = m.dimension == 1;
  // On the line a "mirror" is the sign of z, so the handedness bit stays
  // direct there and only z varies.
  if (family == FrameFamily::rotations) {
    static const long xs[4] = {1, 0, -1, 0}, ys[4] = {0, 1, 0, -1};
    const std::size_t k = line ? 2 * rng.uniform(2) : rng.uniform(4);
    f.z = Point(Rational(xs[k]), Rational(ys[k]));
  } else {
    do {
      const long a = static_cast<long>(rng.uniform(7)) - 3;
      const long b = line ? 0 : static_cast<long>(rng.uniform(7)) - 3;
      f.z = Point(Rational(a), Rational(b));
    } while (f.z.is_zero());
  }
  if (!line && rng.coin()) f.handedness = Handedness::mirrored;
  return f;
}

namespace {

int first_moving(const Configuration& c) {
  for (std::size_t i = 0; i < c.size(); ++i) if (!c[i].idle()) return static_cast<int>(i);
  return -1;
}

/// FSYNC and SSYNC as atomic steps: a round makes the chosen robots compute
/// one after the other (computing moves nobody, so they all see the same
/// snapshot), then moves every moving robot all the way to its destination.
class Synchronous : public Scheduler {
public:
  Synchronous(bool all, SchedulerOptions o) : all_(all), o_(o) {}
  std::string name() const override { return all_ ? "fsync" : "ssync"; }

  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (pending_.empty()) {
      if (const int k = first_moving(c); k >= 0) return MoveStep{k, c[static_cast<std::size_t>(k)].d, Interrupt::no};
      start_round(c.size(), rng);
    }
    const int k = pending_.back();
    pending_.pop_back();
    return LookCompute{k, draw_frame(o_.frames, m, rng)};
  }

private:
  void start_round(std::size_t n, Rng& rng) {
    // Pending robots are popped from the back; keep label order.
    for (std::size_t i = n; i-- > 0;) {
      if (all_ || rng.coin()) pending_.push_back(static_cast<int>(i));
    }
    if (pending_.empty()) pending_.push_back(static_cast<int>(rng.uniform(n)));
  }

  bool all_;
  SchedulerOptions o_;
  std::vector<int> pending_;
};

/// Robots in turn, each a whole cycle: compute, then move to the destination.
class RoundRobin : public Scheduler {
public:
  explicit RoundRobin(SchedulerOptions o) : o_(o) {}
  std::string name() const override { return "round-robin"; }
  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    if (const int k = first_moving(c); k >= 0) return MoveStep{k, c[static_cast<std::size_t>(k)].d, Interrupt::no};
    const int k = turn_;
    turn_ = (turn_ + 1) % static_cast<int>(c.size());
    return LookCompute{k, draw_frame(o_.frames, m, rng)};
  }

private:
  SchedulerOptions o_;
  int turn_ = 0;
};

/// A random interleaving of atomic steps: a uniformly chosen robot computes
/// (idle) or moves (moving); a move reaches its destination with
/// probability 1/2, otherwise stops at 1/4, 1/2 or 3/4 of the way (raised
/// to the destination when that is shorter than min-move), and in flexible
/// models an early stop is an interrupt with probability 1/2.
class AsyncRandom : public Scheduler {
public:
  explicit AsyncRandom(SchedulerOptions o) : o_(o) {}
  std::string name() const override { return "async-random"; }
  Step next(const Configuration& c, const Model& m, Rng& rng) override {
    const int k = static_cast<int>(rng.uniform(c.size()));
    const Robot& r = c[static_cast<std::size_t>(k)];
    if (r.idle()) return LookCompute{k, draw_frame(o_.frames, m, rng)};
    if (rng.coin()) return MoveStep{k, r.d, Interrupt::no};
    const Rational f(static_cast<long>(1 + rng.uniform(3)), 4);
    Point to = r.l + f * (r.d - r.l);
    if (sgn(m.min_move) > 0 && dist2(r.l, to) < m.min_move * m.min_move) to = r.d;
    const Interrupt i = (m.flexible() && to != r.d && rng.coin()) ? Interrupt::yes : Interrupt::no;
    return MoveStep{k, to, i};
  }

private:
  SchedulerOptions o_;
};

}  // namespace

const char* scheduler_names() {
  return "fsync, ssync, async-random, round-robin"
         ", aim-at-robot"
         ", overshoot-routine"
         ", new-multiplicity-example"
         ", dissemination"
         ", two-part-line";
}

std::unique_ptr<Scheduler> make_async_random(const SchedulerOptions& o) { return std::make_unique<AsyncRandom>(o); }

std::unique_ptr<Scheduler> make_scheduler(const std::string& name, const SchedulerOptions& o) {
  if (name == "fsync") return std::make_unique<Synchronous>(true, o);
  if (name == "ssync") return std::make_unique<Synchronous>(false, o);
  if (name == "async-random") return std::make_unique<AsyncRandom>(o);
  if (name == "round-robin") return std::make_unique<RoundRobin>(o);
  // The theorem schedulers read the algorithm's distributions.
  auto needs_algorithm = [&] {
    if (o.algorithm == nullptr) throw InputError("--scheduler " + name + " needs the algorithm (a black box it reads)");
  };
  if (name == "aim-at-robot") return needs_algorithm(), make_aim_at_robot(o);
  if (name == "overshoot-routine") return needs_algorithm(), make_overshoot_routine(o);
  if (name == "new-multiplicity-example") return needs_algorithm(), make_new_multiplicity_example(o);
  if (name == "dissemination") return needs_algorithm(), make_dissemination(o);
  if (name == "two-part-line") return needs_algorithm(), make_two_part_line(o);
  throw InputError("unknown scheduler '" + excerpt(name) + "' (known: " + scheduler_names() + ")");
}

}  // namespace ascat
