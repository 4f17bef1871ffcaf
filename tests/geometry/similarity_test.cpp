// Exact similarities and frames: apply, after, inverse, to_local/to_global.
#include "geometry/similarity.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


// S: w -> (1+2i) w + (3-i);  M: w -> i conj(w) + (1+i).
const Similarity S{pt(1, 2), pt(3, -1), Handedness::direct};
const Similarity M{pt(0, 1), pt(1, 1), Handedness::mirrored};

TEST(Similarity, ApplyDirectAndMirrored) {
  // (1+2i)(2+i) + 3-i = 5i + 3 - i = 3 + 4i.
  EXPECT_EQ(S.apply(pt(2, 1)), pt(3, 4));
  // Mirrored with the same a, b: (1+2i)(2-i) + 3-i = 4+3i + 3-i = 7 + 2i.
  const Similarity Sm{S.a, S.b, Handedness::mirrored};
  EXPECT_EQ(Sm.apply(pt(2, 1)), pt(7, 2));
  // i conj(2+3i) + 1+i = i(2-3i) + 1+i = 3+2i + 1+i = 4 + 3i.
  EXPECT_EQ(M.apply(pt(2, 3)), pt(4, 3));
  EXPECT_EQ(Similarity::identity().apply(pt(-4, 9)), pt(-4, 9));
  EXPECT_EQ(S.scale2(), 5);
  EXPECT_FALSE(S.mirrored());
  EXPECT_TRUE(M.mirrored());
}

TEST(Similarity, AfterHandComputed) {
  // S(M(w)) = (1+2i)(i conj w + 1+i) + 3-i = (-2+i) conj w + (2+2i).
  const Similarity sm = S.after(M);
  EXPECT_EQ(sm, (Similarity{pt(-2, 1), pt(2, 2), Handedness::mirrored}));
  // M(S(w)) = i conj((1+2i)w + 3-i) + 1+i = (2+i) conj w + 4i.
  const Similarity ms = M.after(S);
  EXPECT_EQ(ms, (Similarity{pt(2, 1), pt(0, 4), Handedness::mirrored}));
  // M(M(w)) = i conj(i conj w + 1+i) + 1+i = i(-i w + 1 - i) + 1+i = w + 2 + 2i.
  EXPECT_EQ(M.after(M), (Similarity{pt(1, 0), pt(2, 2), Handedness::direct}));
}

TEST(Similarity, AfterMatchesCompositionOnPoints) {
  const std::vector<Similarity> maps = {
      S, M, {pt(0, -3), pt(-2, 5), Handedness::direct}, {Point(q(1, 2), q(-1, 3)), pt(7, 0), Handedness::mirrored}};
  const std::vector<Point> ws = {pt(0, 0), pt(1, 0), pt(0, 1), Point(q(-5, 7), q(11, 3))};
  for (const Similarity& f : maps) {
    for (const Similarity& g : maps) {
      const Similarity fg = f.after(g);
      EXPECT_EQ(fg.mirrored(), f.mirrored() != g.mirrored());
      for (const Point& w : ws) EXPECT_EQ(fg.apply(w), f.apply(g.apply(w)));
    }
  }
}

TEST(Similarity, InverseHandComputed) {
  // S^-1(w) = (w - 3 + i)/(1+2i) = (1-2i)/5 w + (-1+7i)/5.
  EXPECT_EQ(S.inverse(), (Similarity{Point(q(1, 5), q(-2, 5)), Point(q(-1, 5), q(7, 5)), Handedness::direct}));
  // M^-1(w) = i conj(w) - 1 - i.
  EXPECT_EQ(M.inverse(), (Similarity{pt(0, 1), pt(-1, -1), Handedness::mirrored}));
}

TEST(Similarity, InverseComposesToIdentity) {
  for (const Similarity& f : {S, M, Similarity{Point(q(3, 4), q(-2)), pt(-1, 8), Handedness::mirrored}}) {
    EXPECT_EQ(f.after(f.inverse()), Similarity::identity());
    EXPECT_EQ(f.inverse().after(f), Similarity::identity());
    EXPECT_EQ(f.inverse().apply(f.apply(pt(5, -6))), pt(5, -6));
  }
}

TEST(Frame, ToGlobalHandComputed) {
  const Point p = pt(1, 1);
  const Frame direct{pt(2, 1), Handedness::direct};
  // p + (2+i)(1) = 3 + 2i; p + (2+i) i = 1+i + (-1+2i) = 3i.
  EXPECT_EQ(to_global(direct, p, pt(1, 0)), pt(3, 2));
  EXPECT_EQ(to_global(direct, p, pt(0, 1)), pt(0, 3));
  const Frame mirrored{pt(0, 2), Handedness::mirrored};
  // p + 2i conj(1+i) = 1+i + 2i(1-i) = 3 + 3i.
  EXPECT_EQ(to_global(mirrored, p, pt(1, 1)), pt(3, 3));
  EXPECT_EQ(to_local(mirrored, p, pt(3, 3)), pt(1, 1));
  EXPECT_EQ(to_local(direct, p, pt(0, 3)), pt(0, 1));
  EXPECT_EQ(to_global(Frame::identity(), p, pt(4, 5)), pt(5, 6));
  EXPECT_EQ(mirrored.to_global(p), (Similarity{pt(0, 2), p, Handedness::mirrored}));
}

TEST(Frame, LocalGlobalRoundTrip) {
  std::mt19937_64 gen(7);
  std::uniform_int_distribution<long> num(-9, 9), den(1, 5);
  auto r = [&] { return q(num(gen), den(gen)); };
  for (int i = 0; i < 200; ++i) {
    Frame f{Point(r(), r()), (i % 2) ? Handedness::mirrored : Handedness::direct};
    if (f.z.is_zero()) continue;
    const Point p(r(), r()), x(r(), r());
    EXPECT_EQ(to_local(f, p, to_global(f, p, x)), x);
    EXPECT_EQ(to_global(f, p, to_local(f, p, x)), x);
    // The robot itself is the local origin.
    EXPECT_EQ(to_local(f, p, p), Point{});
  }
}

}  // namespace
}  // namespace ascat
