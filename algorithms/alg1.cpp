#include "algorithms/alg1.hpp"

#include "algorithms/u_sequence.hpp"
#include "geometry/errors.hpp"

#include <cmath>

namespace ascat {

namespace {

enum class Weights { geometric, inverse_square };

class Alg1 final : public Algorithm {
public:
  Alg1(std::unique_ptr<USequence> u, Weights w) : u_(std::move(u)), weights_(w) {}

  AlgorithmSpec spec() const override {
    AlgorithmSpec s{"alg1", {{"u", u_->spelling()}}, 0};
    if (weights_ == Weights::inverse_square) s.params["weights"] = "inverse-square";
    return s;
  }

  Requirements requirements() const override {
    Requirements r;
    // The line needs real u values; a periodic sequence is checked value by
    // value, the circle is never real.
    bool real = u_->period().has_value();
    if (real) {
      for (std::size_t i = 0; i < *u_->period(); ++i) real = real && u_->at(i).is_real();
    }
    r.dimensions = real ? std::vector<int>{1, 2} : std::vector<int>{2};
    r.vision = Vision::blind;
    r.multiplicity = Multiplicity::weak_local;
    r.defaults = Model{2, Vision::blind, Multiplicity::weak_local, Moves::rigid, Rational(0)};
    return r;
  }

  bool infinite() const override { return !u_->period() || weights_ == Weights::inverse_square; }

  std::vector<Distribution> alternatives(const View& view, const Expansion& e) const override {
    // Line 1-2: a robot that is alone does nothing (but still computes).
    if (!view.others_here.value_or(true)) return {stay()};
    if (weights_ == Weights::inverse_square) return {inverse_square(e)};
    Distribution d;
    if (const auto r = u_->period()) {
      // P(i) = 2^-(i+1); the indices i = j (mod r) share u(j), so u(j) gets
      // 2^-(j+1) / (1 - 2^-r) = 2^(r-j-1) / (2^r - 1).  Given j, the number
      // of coins is j + 1 + r m with m geometric of ratio 2^-r, whose mean is
      // 1 / (2^r - 1): the expected coins are j + 1 + r / (2^r - 1).
      const Rational denom = power_of_two(static_cast<long>(*r)) - 1;
      for (std::size_t j = 0; j < *r; ++j) {
        const Rational p = power_of_two(static_cast<long>(*r - j - 1)) / denom;
        const Rational coins = Rational(static_cast<long>(j + 1)) + Rational(static_cast<long>(*r)) / denom;
        add_merged(d, {p, u_->at(j), coins});
      }
      return {d};
    }
    Rational listed(0);
    for (std::size_t i = 0; i < e.max_outcomes; ++i) {
      const Rational p = power_of_two(-static_cast<long>(i + 1));
      add_merged(d, {p, u_->at(i), Rational(static_cast<long>(i + 1))});
      listed += p;
    }
    d.residual = 1 - listed;
    return {d};
  }

private:
  // The variant of Section 6: P(i) = 6 / (pi^2 i^2) for i >= 1, moving to
  // u(i - 1).  The weights are irrational; we list rational approximations
  // (from doubles) and mark the distribution inexact, so only the simulator
  // may use it.  Coins: the paper does not say how the variant draws i; we
  // report none.
  Distribution inverse_square(const Expansion& e) const {
    Distribution d;
    d.exact = false;
    Rational listed(0);
    const double c = 6.0 / (M_PI * M_PI);
    for (std::size_t i = 1; i <= e.max_outcomes; ++i) {
      Rational p(c / (static_cast<double>(i) * static_cast<double>(i)));
      add_merged(d, {p, u_->at(i - 1), Rational(0)});
      listed += p;
    }
    d.residual = 1 - listed;
    return d;
  }

  std::unique_ptr<USequence> u_;
  Weights weights_;
};

}  // namespace

std::unique_ptr<Algorithm> make_alg1(const AlgorithmSpec& spec) {
  std::string u = "circle";
  Weights w = Weights::geometric;
  for (const auto& [k, v] : spec.params) {
    if (k == "u") {
      u = v;
    } else if (k == "weights") {
      if (v == "geometric") w = Weights::geometric;
      else if (v == "inverse-square") w = Weights::inverse_square;
      else throw InputError("unknown --weights '" + v + "' (expected geometric or inverse-square)");
    } else {
      throw InputError("algorithm 'alg1' has no parameter '" + k + "'");
    }
  }
  return std::make_unique<Alg1>(make_u_sequence(u), w);
}

}  // namespace ascat
