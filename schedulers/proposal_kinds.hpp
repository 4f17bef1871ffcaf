#pragma once
/// \file proposal_kinds.hpp
/// The adversary's proposals as ordered lists of kinds that every
/// arithmetic walks, written once: the frames proposed to an idle robot
/// (propose_frames() builds each in GMP rationals, the integer successor
/// generator a table of 64-bit factors indexed by kind) and the moves
/// proposed to a moving robot (both generators give the stops, in their own
/// numbers, and for_each_move() orders and filters them).  The order of the
/// lists, the index of a kind and the geometric meaning of a kind live here.
///
/// A kind is (scale, flip, turn, base).  Its frame has z = s * i^turn * w,
/// where s is the scale (1, then the extra scales), w = 1 for the identity
/// base and w = (t - p) / u or (t - p) / conj(u) for the coincidence base
/// of destination u (it puts the outcome u of robot p exactly on the point
/// of interest t), and the base's handedness, flipped when flip = 1.

#include "algorithms/distribution.hpp"
#include "geometry/point.hpp"
#include "geometry/similarity.hpp"
#include "model/step.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ascat {

constexpr int kFrameTurns = 4;  ///< powers of i
constexpr int kFrameFlips = 2;  ///< handedness kept or flipped

/// The shape of the list for one robot.
struct FrameLayout {
  bool plane = true;             ///< the plane: mirrors and quarter turns; the line: the half turn only
  bool extended = false;         ///< turns, flips and scales (ProposalSet::extended)
  std::size_t scales = 1;        ///< 1 + the extra scales when extended
  std::size_t destinations = 0;  ///< distinct non-zero destinations u under the identity frame
  std::size_t hands() const { return plane ? 2 : 1; }
  /// The identity, then (destination, handedness) pairs.
  std::size_t base_kinds() const { return 1 + destinations * hands(); }
  /// The size of a table indexed by frame_kind_index().
  std::size_t kinds() const { return scales * kFrameFlips * kFrameTurns * base_kinds(); }
};

struct FrameKind {
  std::size_t scale = 0;  ///< 0: unscaled; s >= 1: the s-th extra scale
  int flip = 0;           ///< 1: the handedness of the base flipped
  int turn = 0;           ///< z multiplied by i^turn
  std::size_t base = 0;   ///< 0: identity; 1 + u * hands + hand: coincidence with destination u
};

/// The position of `k` in a table of layout.kinds() entries.
inline std::size_t frame_kind_index(const FrameLayout& layout, const FrameKind& k) {
  return ((k.scale * kFrameFlips + static_cast<std::size_t>(k.flip)) * kFrameTurns + static_cast<std::size_t>(k.turn)) *
             layout.base_kinds() +
         k.base;
}

/// The distinct non-zero destinations of `alternatives`, sorted: the u of
/// the coincidence frames.
std::vector<Point> coincidence_destinations(const std::vector<Distribution>& alternatives);

/// The frame of kind `k` for a target at t - p = 1: z = s * i^turn * w with
/// w = 1 or 1/u or 1/conj(u), and its handedness.  A coincidence frame for
/// the target t is then z * (t - p).  `destinations` as from
/// coincidence_destinations(), `scales` the extra scales.
Frame frame_factor(const FrameLayout& layout, const FrameKind& k, const std::vector<Point>& destinations,
                   const std::vector<Rational>& scales);

/// Calls `visit(kind, target)` for every proposed frame, in the proposal
/// order: scale by scale, unflipped then flipped, the base frames (the
/// identity, then for each of the `targets` points of interest and each
/// coincidence base), then each base frame's turns.  `target` is the index
/// of the point of interest of a coincidence frame, `npos` for the
/// identity's.  Targets for which `at_robot(t)` holds (the robot's own
/// location) give no coincidence frame.  Cost: O(kinds x targets) visits.
constexpr std::size_t kNoTarget = static_cast<std::size_t>(-1);
template <class AtRobot, class Visit>
void for_each_frame_kind(const FrameLayout& layout, std::size_t targets, AtRobot at_robot, Visit visit) {
  const int flips = layout.extended && layout.plane ? kFrameFlips : 1;
  const std::size_t scales = layout.extended ? layout.scales : 1;
  const std::size_t bases = layout.base_kinds();
  for (std::size_t s = 0; s < scales; ++s) {
    for (int flip = 0; flip < flips; ++flip) {
      // Phase 0 lists the base frames, phase 1 their turns (the half turn
      // alone on the line), base frame by base frame.
      for (int phase = 0; phase < (layout.extended ? 2 : 1); ++phase) {
        auto kinds_of = [&](std::size_t b, std::size_t t) {
          if (phase == 0) {
            visit(FrameKind{s, flip, 0, b}, t);
            return;
          }
          for (int turn = 1; turn < kFrameTurns; ++turn) {
            if (!layout.plane && turn != 2) continue;
            visit(FrameKind{s, flip, turn, b}, t);
          }
        };
        kinds_of(0, kNoTarget);
        for (std::size_t t = 0; t < targets; ++t) {
          if (at_robot(t)) continue;
          for (std::size_t b = 1; b < bases; ++b) kinds_of(b, t);
        }
      }
    }
  }
}

/// The moves proposed to a moving robot, in the proposal order, from its
/// candidate stops: `stops[0]` is its destination d, the others points of
/// ]l, d[ in any order (points of interest, fractions of the way).  The
/// others are sorted by distance from l (`closer(a, b)`), equal ones merged,
/// those that `too_short(stop)` rejects (closer to l than min-move)
/// dropped; each is visited as a plain move, then, in flexible models and
/// before d, as an interrupted one: `visit(stop, Interrupt)`.
/// Cost: O(s log s) comparisons for s stops.
template <class Stop, class Closer, class TooShort, class Visit>
void for_each_move(std::vector<Stop>& stops, bool flexible, Closer closer, TooShort too_short, Visit visit) {
  std::sort(stops.begin() + 1, stops.end(), closer);
  // Stops at one distance from l on the segment are one point.
  auto same = [&](const Stop& a, const Stop& b) { return !closer(a, b) && !closer(b, a); };
  stops.erase(std::unique(stops.begin() + 1, stops.end(), same), stops.end());
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const bool before_d = i > 0;
    if (before_d && too_short(stops[i])) continue;
    visit(stops[i], Interrupt::no);
    if (flexible && before_d) visit(stops[i], Interrupt::yes);
  }
}

}  // namespace ascat
