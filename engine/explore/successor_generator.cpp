#include "engine/explore/successor_generator.hpp"

#include "model/model_rules.hpp"

#include <algorithm>
#include <cassert>

namespace ascat {

Configuration successor(const Configuration& c, const GeneratedAction& a, const GeneratedOutcome& o) {
  Configuration s = c;
  s[static_cast<std::size_t>(robot_of(a.step))] = o.robot;
  return s;
}

std::vector<GeneratedAction> SuccessorGenerator::actions(const Configuration& c) const {
  std::vector<GeneratedAction> out;
  // Actions hold exact rationals, whose moves are not noexcept: a vector
  // would copy them on every reallocation, so reserve generously.
  out.reserve(64 * c.size());
  const bool suggest = proposals_.set == ProposalSet::extended && algorithm_.takes_suggestions();
  const std::vector<Point> poi = suggest ? points_of_interest(c, proposals_.set) : std::vector<Point>{};
  for (std::size_t k = 0; k < c.size(); ++k) {
    const int robot = static_cast<int>(k);
    if (!proposals_.active.empty() &&
        std::find(proposals_.active.begin(), proposals_.active.end(), robot) == proposals_.active.end()) {
      continue;
    }
    if (c[k].idle()) {
      std::vector<std::pair<View, std::vector<Distribution>>> cache;
      for (const Frame& f : propose_frames(c, model_, algorithm_, robot, proposals_, expansion_)) {
        // A state of many robots has millions of frames: poll the limits
        // per frame, and admit the doublings of the action list.
        poll_stop();
        if (out.size() == out.capacity()) admit_allocation(2 * out.capacity() * sizeof(GeneratedAction));
        const LookCompute lc{robot, f};
        assert(!check_look_compute(c, model_, lc));
        const View v = view_of(c, model_, robot, f);
        // Many frames give the same view (every frame, for a blind robot):
        // ask the algorithm once per distinct view of this robot.
        const auto hit = std::find_if(cache.begin(), cache.end(), [&](const auto& e) {
          return e.first.others_here == v.others_here && e.first.occupied == v.occupied;
        });
        const std::size_t slot = static_cast<std::size_t>(hit - cache.begin());
        if (slot == cache.size()) cache.emplace_back(v, algorithm_.alternatives(v, expansion_));
        std::vector<Distribution> alts = cache[slot].second;
        if (suggest) {
          // The scheduler's own suggestions for algorithms that leave it a
          // choice of point: the points of interest, in the robot's frame.
          std::vector<Point> local;
          for (const Point& t : poi) local.push_back(to_local(f, c[k].l, t));
          for (Distribution& d : algorithm_.suggested_alternatives(v, local)) alts.push_back(std::move(d));
        }
        for (std::size_t i = 0; i < alts.size(); ++i) {
          GeneratedAction a{lc, i, {}, alts[i].residual};
          if (alts[i].outcomes.size() >= 4096) admit_allocation(alts[i].outcomes.size() * sizeof(GeneratedOutcome));
          a.outcomes.reserve(alts[i].outcomes.size());
          for (const Outcome& o : alts[i].outcomes) {
            poll_stop();
            a.outcomes.push_back({o.probability, o.destination, o.coins, after_look_compute(c[k], lc, o.destination)});
          }
          out.push_back(std::move(a));
        }
      }
    } else {
      for (const MoveStep& m : propose_moves(c, model_, robot, proposals_)) {
        poll_stop();
        if (out.size() == out.capacity()) admit_allocation(2 * out.capacity() * sizeof(GeneratedAction));
        assert(!check_move(c, model_, m));
        GeneratedAction a{m, 0, {}, Rational(0)};
        a.outcomes.push_back({Rational(1), m.to, Rational(0), after_move(c[k], m)});
        out.push_back(std::move(a));
      }
    }
  }
  return out;
}

}  // namespace ascat
