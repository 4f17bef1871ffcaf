#include "engine/reproduce/least_squares_fit.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ascat {

ScaledFit least_squares_fit(const std::vector<double>& x, const std::vector<double>& y,
                            const std::function<double(double)>& f) {
  assert(x.size() == y.size() && !x.empty());
  // Minimising sum (y - c f)^2 over c gives c = sum y f / sum f^2: a fit
  // through the origin, which is the shape of the paper's bounds.
  double yf = 0, ff = 0, mean = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double fx = f(x[i]);
    yf += y[i] * fx;
    ff += fx * fx;
    mean += y[i];
  }
  assert(ff > 0);
  mean /= static_cast<double>(y.size());
  ScaledFit fit;
  fit.c = yf / ff;
  double res = 0, tot = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - fit.c * f(x[i]);
    res += e * e;
    tot += (y[i] - mean) * (y[i] - mean);
    if (y[i] != 0) fit.max_relative_error = std::max(fit.max_relative_error, std::abs(e / y[i]));
  }
  fit.r_squared = tot > 0 ? 1 - res / tot : (res == 0 ? 1 : 0);
  return fit;
}

}  // namespace ascat
