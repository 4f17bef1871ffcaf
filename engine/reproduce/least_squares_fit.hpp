#pragma once
/// \file least_squares_fit.hpp
/// The one-parameter least-squares fit y ~ c f(x) that the complexity
/// experiments report (c n^2 against c n log n), with its quality.  Doubles:
/// these are measured statistics, not decisions.

#include <functional>
#include <vector>

namespace ascat {

struct ScaledFit {
  double c = 0;          ///< the least-squares scale: sum y f / sum f^2
  double r_squared = 0;  ///< 1 - SS_res / SS_tot (1 is a perfect fit; may be negative)
  double max_relative_error = 0;  ///< max |y - c f| / y over the points with y != 0
};

/// Fits y ~ c f(x).  Preconditions: x and y of the same size >= 1, some
/// f(x) != 0.  Cost: linear.
ScaledFit least_squares_fit(const std::vector<double>& x, const std::vector<double>& y,
                            const std::function<double(double)>& f);

}  // namespace ascat
