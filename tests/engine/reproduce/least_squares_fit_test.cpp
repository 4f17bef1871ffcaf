#include "engine/reproduce/least_squares_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ascat {
namespace {

TEST(LeastSquaresFit, RecoversAnExactScale) {
  const ScaledFit f = least_squares_fit({2, 4, 8}, {12, 48, 192}, [](double n) { return n * n; });
  EXPECT_DOUBLE_EQ(f.c, 3);
  EXPECT_DOUBLE_EQ(f.r_squared, 1);
  EXPECT_DOUBLE_EQ(f.max_relative_error, 0);
}

TEST(LeastSquaresFit, AWrongShapeFitsWorse) {
  const std::vector<double> n = {4, 8, 16, 32}, y = {16, 64, 256, 1024};
  const ScaledFit square = least_squares_fit(n, y, [](double x) { return x * x; });
  const ScaledFit nlogn = least_squares_fit(n, y, [](double x) { return x * std::log2(x); });
  EXPECT_GT(square.r_squared, nlogn.r_squared);
  EXPECT_GT(nlogn.max_relative_error, 0.1);
  // Hand-computed: c = sum y f / sum f^2 for f = n log2 n = 8, 24, 64, 160.
  EXPECT_NEAR(nlogn.c, (16 * 8 + 64 * 24 + 256 * 64 + 1024 * 160) / (64.0 + 576 + 4096 + 25600), 1e-12);
}

}  // namespace
}  // namespace ascat
