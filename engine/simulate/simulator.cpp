#include "engine/simulate/simulator.hpp"

#include "engine/simulate/sample_outcome.hpp"
#include "model/model_rules.hpp"

#include <vector>

namespace ascat {

namespace {

/// Counts rounds as the paper defines them: the smallest fragments in which
/// every robot executes at least one whole Look-Compute-Move cycle.  A cycle
/// that started before the fragment does not count for it; a cycle ends when
/// the robot is idle again after its Look-Compute.
class RoundCounter {
public:
  explicit RoundCounter(std::size_t n) : started_(n, false), done_(n, false) {}

  void computed(int k, bool idle_after) {
    started_[static_cast<std::size_t>(k)] = true;
    if (idle_after) finish(k);
  }
  void moved(int k, bool idle_after) {
    if (idle_after && started_[static_cast<std::size_t>(k)]) finish(k);
  }
  std::size_t rounds() const { return rounds_; }

private:
  void finish(int k) {
    done_[static_cast<std::size_t>(k)] = true;
    for (bool b : done_) if (!b) return;
    ++rounds_;
    done_.assign(done_.size(), false);
    started_.assign(started_.size(), false);
  }
  std::vector<bool> started_, done_;
  std::size_t rounds_ = 0;
};

}  // namespace

RunResult simulate(const Configuration& start, const Model& model, const Algorithm& algorithm,
                   Scheduler& scheduler, Rng& rng, const SimulationOptions& options, const TraceSink& trace) {
  RunResult res;
  res.seed = rng.seed();
  Configuration c = start;
  RoundCounter rounds(c.size());
  // The algorithm's distributions and the resampling below poll it too.
  const StopScope scope(options.monitor != nullptr ? options.monitor : current_stop_signal());
  const bool stop_at_apart = scheduler.stops_at_apart();
  bool collision = has_collision(c);
  while (!(stop_at_apart && is_apart(c)) && res.steps < options.max_steps) {
    if (options.monitor != nullptr) {
      // A step is applied whole or not at all: the limit is looked at
      // before it, and one reached inside it leaves `c` as it was.
      try {
        options.monitor->poll();
      } catch (const LimitReached& e) {
        res.stopped = e.reason();
        break;
      }
    }
    Step step;
    Outcome o;
    std::vector<Distribution> alts;
    std::size_t pick = 0;
    try {
      step = scheduler.next(c, model, rng);
      if (const auto* lc = std::get_if<LookCompute>(&step)) {
        if (const auto e = check_look_compute(c, model, *lc)) throw IllegalStep("scheduler " + scheduler.name() + ": " + *e);
        const View v = view_of(c, model, lc->robot, lc->frame);
        alts = algorithm.alternatives(v, options.expansion);
        const std::size_t own = alts.size();
        if (const std::vector<Point> points = scheduler.suggested_points(c, model, *lc); !points.empty()) {
          for (Distribution& d : algorithm.suggested_alternatives(v, points)) alts.push_back(std::move(d));
        }
        pick = scheduler.choose_alternative(alts, rng);
        if (pick >= alts.size()) throw IllegalStep("scheduler " + scheduler.name() + ": no such alternative");
        auto again = [&](std::size_t k) {
          // Suggested alternatives are finite: never enumerated again.
          if (pick >= own) return alts[pick];
          Expansion e = options.expansion;
          e.max_outcomes = k;
          return algorithm.alternatives(v, e)[pick];
        };
        o = sample_outcome(alts[pick], again, options.expansion.max_outcomes, rng);
      }
    } catch (const LimitReached& e) {
      if (options.monitor == nullptr) throw;
      res.stopped = e.reason();
      break;
    }
    Json rec{{"step", res.steps}, {"robot", robot_of(step)}};
    if (const auto* lc = std::get_if<LookCompute>(&step)) {
      res.exact = res.exact && alts[pick].exact;
      apply_look_compute(c, *lc, o.destination);
      res.coins += o.coins;
      ++res.computes;
      rounds.computed(lc->robot, c[static_cast<std::size_t>(lc->robot)].idle());
      if (trace) {
        rec["kind"] = "compute";
        rec["frame"] = to_json(lc->frame);
        if (alts.size() > 1) rec["alternative"] = pick;
        rec["outcome"] = Json{{"probability", to_json(o.probability)},
                              {"destination", to_json(o.destination)},
                              {"coins", to_json(o.coins)}};
        rec["d"] = to_json(c[static_cast<std::size_t>(lc->robot)].d);
      }
    } else {
      const auto& mv = std::get<MoveStep>(step);
      if (const auto e = check_move(c, model, mv)) throw IllegalStep("scheduler " + scheduler.name() + ": " + *e);
      apply_move(c, mv);
      rounds.moved(mv.robot, c[static_cast<std::size_t>(mv.robot)].idle());
      if (trace) {
        rec["kind"] = "move";
        rec["to"] = to_json(mv.to);
        rec["interrupt"] = mv.interrupt == Interrupt::yes;
      }
    }
    ++res.steps;
    const bool now = has_collision(c);
    res.collision_steps += now;
    res.collisions_entered += now && !collision;
    collision = now;
    scheduler.observe(step, std::holds_alternative<LookCompute>(step) ? &o : nullptr, c);
    if (trace) trace(rec);
  }
  res.scattered = is_apart(c);
  res.figures = scheduler.figures();
  res.rounds = rounds.rounds();
  res.final_configuration = std::move(c);
  return res;
}

}  // namespace ascat
