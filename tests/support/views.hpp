#pragma once
// A vision robot's view built by hand, shared by the algorithm tests.
#include "algorithms/algorithm.hpp"
#include "model/view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

namespace ascat::test {

/// The view of a robot at the origin that sees `others` (local
/// coordinates), with the weak local bit `bit` when given.
inline View make_view(std::vector<Point> others, std::optional<bool> bit, int dimension = 2) {
  others.push_back(Point{});
  std::sort(others.begin(), others.end());
  others.erase(std::unique(others.begin(), others.end()), others.end());
  View v;
  v.dimension = dimension;
  v.others_here = bit;
  v.occupied = others;
  return v;
}

/// `v` with every occupied location multiplied by `s`.
inline View scaled_view(const View& v, const Rational& s) {
  View w = v;
  for (Point& p : *w.occupied) p = s * p;
  return w;
}

/// Checks the contract of Algorithm::scales_with_view() on `v` (which must
/// claim it): for a few scales s, alternatives(s v) is alternatives(v)
/// scaled, in the same order, and frame_invariant() agrees.
inline void expect_scales_with_view(const Algorithm& a, const View& v) {
  ASSERT_TRUE(a.scales_with_view(v));
  const std::vector<Distribution> base = a.alternatives(v, Expansion{});
  for (const Rational& s : {Rational(2), Rational(1, 3), Rational(7, 5)}) {
    const View w = scaled_view(v, s);
    EXPECT_TRUE(a.scales_with_view(w));
    EXPECT_EQ(a.frame_invariant(w), a.frame_invariant(v));
    const std::vector<Distribution> alts = a.alternatives(w, Expansion{});
    ASSERT_EQ(alts.size(), base.size());
    for (std::size_t i = 0; i < alts.size(); ++i) {
      ASSERT_EQ(alts[i].outcomes.size(), base[i].outcomes.size());
      EXPECT_EQ(alts[i].residual, base[i].residual);
      for (std::size_t j = 0; j < alts[i].outcomes.size(); ++j) {
        EXPECT_EQ(alts[i].outcomes[j].probability, base[i].outcomes[j].probability);
        EXPECT_EQ(alts[i].outcomes[j].coins, base[i].outcomes[j].coins);
        EXPECT_EQ(alts[i].outcomes[j].destination, s * base[i].outcomes[j].destination);
      }
    }
  }
}

}  // namespace ascat::test
