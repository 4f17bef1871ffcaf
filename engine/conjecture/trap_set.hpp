#pragma once
/// \file trap_set.hpp
/// Trap sets of a periodic u sequence (the conjecture ending Section 4 of
/// the paper; docs/conjecture.md, "Trap sets: the complete search").
///
/// A trap set of the distinct nonzero values u_0, ..., u_{r-1} is a finite
/// non-empty set C of points such that every c in C has a frame (z != 0 in
/// Q(i), direct or mirrored) that sends every value into C:
/// c + z*sigma(u_t) is in C for every t, sigma being the identity (direct)
/// or conj (mirrored).  A zero value asks nothing (the robot stays at c), so
/// zero values are dropped; equal values ask the same, so they are merged.
///
/// find_trap_set() decides, exactly and completely, whether a trap set of
/// at most `max_size` points exists, finds one of the fewest points when it
/// does, and proves that none of any size exists when no open half-plane
/// bounded by a line through the origin contains every value.

#include "engine/io/json_io.hpp"
#include "geometry/point.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

/// The largest max_size find_trap_set() takes (the labels of a set are
/// the bits of a 64-bit mask); `ascat trapset` allows far less.
inline constexpr std::size_t kMaxTrapSetSize = 64;

struct TrapSetOptions {
  /// The largest set searched (sizes 1 + r, ..., max_size are searched in
  /// turn).  The cost grows steeply with it: docs/conjecture.md, "Cost".
  std::size_t max_size = 6;
  /// Polled every few thousand search nodes; when it becomes true the
  /// search stops and returns what it has proved (interrupted = true).
  const std::atomic<bool>* interrupt = nullptr;
};

/// The frame of the robot at `point`: the value u goes to point + z*u
/// (direct) or point + z*conj(u) (mirror).  Invariant of a found set: z != 0.
struct TrapFrame {
  Point point;
  Point z;
  bool mirror = false;
};

enum class TrapSetAnswer {
  found,            ///< `points` is a trap set of the fewest points (all smaller sizes were searched)
  none_up_to_size,  ///< no trap set of at most max_size points (of at most the last size searched when interrupted)
  none_any_size     ///< no trap set at all: no open half-plane through the origin contains every value
};

struct TrapSetResult {
  TrapSetAnswer answer = TrapSetAnswer::none_up_to_size;
  /// The distinct nonzero values searched, in the order of their first
  /// occurrence in the input (trap_set_values()).  u_0 is the first.
  std::vector<Point> values;
  /// When found: the set, its first point 0,0 with the identity frame (so
  /// every value is itself a point of the set), the others in the order in
  /// which the search introduced them.  Empty otherwise.
  std::vector<Point> points;
  /// One frame per point, in the order of `points`.
  std::vector<TrapFrame> frames;
  /// The sizes whose search ran to its end, increasing (1 + r, 2 + r, ...);
  /// a found set has the last one.  Empty for the half-plane proof.
  std::vector<std::size_t> sizes_searched;
  std::size_t max_size = 0;  ///< options.max_size, as asked
  std::uint64_t nodes = 0;   ///< target choices tried by the search, all sizes together
  /// The interrupt flag stopped the search: `sizes_searched` lists only the
  /// sizes searched to their end, and the answer speaks of those only.
  bool interrupted = false;

  bool found() const { return answer == TrapSetAnswer::found; }
};

/// The values a trap set must catch: those of `values` that are not zero,
/// each once, in the order of their first occurrence.  Cost: quadratic.
std::vector<Point> trap_set_values(const std::vector<Point>& values);

/// A direction w with dot(w, u) > 0 for every nonzero u of `values` (the
/// values lie in the open half-plane {dot(w, .) > 0}), or nothing when there
/// is none.  Exact; (1,0) when no value is nonzero.  The candidates tried,
/// in this order, are the values themselves, then +-perp(u_a) +- perp(u_b)
/// over the pairs a < b; docs/conjecture.md proves that some candidate
/// works whenever any w does.  Cost: O(r^3) rational products.
std::optional<Point> open_half_plane_direction(const std::vector<Point>& values);

/// Searches for a trap set of the values (after trap_set_values()) with at
/// most options.max_size points, by sizes 1 + r, 2 + r, ... (r the number
/// of distinct nonzero values): the first set found has the fewest points.
/// No nonzero value: the one-point set {0,0} (sizes_searched [1]).  Values
/// in no open half-plane through the origin: none_any_size without search.
/// Every set found is re-checked by check_trap_set() (a failure there is an
/// internal error: std::logic_error).  Deterministic: the same values give
/// the same result.  Precondition: max_size <= kMaxTrapSetSize, else
/// std::invalid_argument (max_size < 1 + r searches nothing and answers
/// none_up_to_size, which is then true of every set).  Cost:
/// exponential in max_size - r; see docs/conjecture.md for measured
/// figures (well under 0.1 s on average for 2 to 5 small values at 6).
TrapSetResult find_trap_set(const std::vector<Point>& values, const TrapSetOptions& options = {});

/// Empty string when `points` (non-empty, pairwise distinct) with
/// `frames` (one per point, frames[k].point == points[k], z != 0) is a trap
/// set of `values` (every value as given, zero and repeated values
/// included), else a one-line statement of the first failure.  Shares no
/// code with the search.  Cost: |points| * |values| complex products and
/// hash look-ups.
std::string check_trap_set(const std::vector<Point>& values, const std::vector<Point>& points,
                           const std::vector<TrapFrame>& frames);

/// The `ascat trapset --json` object: found, answer ("found",
/// "none-up-to-size", "none-any-size"), proof ("search" or "half-plane"),
/// values, max_size, points, frames [{point, z, mirror}], sizes_searched,
/// nodes, interrupted, seconds.  Points in the certificate spelling "x,y".
/// Everything but `seconds` depends on the result only.
Json trap_set_json(const TrapSetResult& result, double seconds);

}  // namespace ascat
