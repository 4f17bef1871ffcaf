#include "algorithms/alg1.hpp"

#include "algorithms/u_sequence.hpp"

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace ascat {

namespace {

enum class Weights { geometric, inverse_square };

/// Collects outcomes like add_merged() (distribution.hpp), with the same
/// arithmetic, polling and memory admission, but finds an outcome of the
/// same destination through an ordered index: n outcomes cost O(n log n)
/// comparisons instead of the O(n^2) of a scan per outcome.
class Merger {
public:
  void add(Outcome o) {
    poll_stop();
    if (d_.outcomes.size() == d_.outcomes.capacity() && d_.outcomes.size() >= 4096) {
      admit_allocation(2 * d_.outcomes.capacity() * sizeof(Outcome));
    }
    const auto [it, inserted] = index_.emplace(o.destination, d_.outcomes.size());
    if (inserted) {
      d_.outcomes.push_back(std::move(o));
      return;
    }
    Outcome& e = d_.outcomes[it->second];
    const Rational p = e.probability + o.probability;
    e.coins = (e.coins * e.probability + o.coins * o.probability) / p;
    e.probability = p;
  }
  Distribution& distribution() { return d_; }

private:
  Distribution d_;
  std::map<Point, std::size_t> index_;
};

/// A non-negative integer built as a sum of small values placed at given bit
/// offsets, in limbs with carries: adding a value touches O(1) limbs
/// (amortised), whereas adding a shifted value to a big mpz_class costs its
/// whole length.
class BitSum {
public:
  explicit BitSum(std::size_t bits) : limbs_(bits / 64 + 2, 0) {}
  void add(std::uint64_t v, std::size_t bit) {
    const std::size_t i = bit / 64, b = bit % 64;
    add_at(i, v << b);
    if (b != 0) add_at(i + 1, v >> (64 - b));
  }
  mpz_class value() const {
    mpz_class z;
    mpz_import(z.get_mpz_t(), limbs_.size(), -1, sizeof(std::uint64_t), 0, 0, limbs_.data());
    return z;
  }

private:
  void add_at(std::size_t i, std::uint64_t v) {
    while (v != 0) {
      const std::uint64_t before = limbs_[i];
      limbs_[i] = before + v;
      v = limbs_[i] < before ? 1 : 0;
      ++i;
    }
  }
  std::vector<std::uint64_t> limbs_;
};

class Alg1 final : public Algorithm {
public:
  Alg1(std::unique_ptr<USequence> u, Weights w) : u_(std::move(u)), weights_(w) {
    // A periodic distribution does not depend on the view (only on whether
    // the robot is alone): it is built once here, not at every compute.
    if (u_->period() && weights_ == Weights::geometric) periodic_ = periodic_distribution(*u_->period());
  }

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
    if (periodic_) return {*periodic_};
    // The circle: u(i) with probability 2^-(i+1) and i + 1 coins.
    Merger m;
    for (std::size_t i = 0; i < e.max_outcomes; ++i) {
      m.add({power_of_two(-static_cast<long>(i + 1)), u_->at(i), Rational(static_cast<long>(i + 1))});
    }
    Distribution& d = m.distribution();
    // The listed mass is 1 - 2^-n exactly.
    d.residual = power_of_two(-static_cast<long>(e.max_outcomes));
    return {std::move(d)};
  }

private:
  // P(i) = 2^-(i+1); the indices i = j (mod r) share u(j), so u(j) gets
  // 2^-(j+1) / (1 - 2^-r) = 2^(r-j-1) / (2^r - 1).  Given j, the number of
  // coins is j + 1 + r m with m geometric of ratio 2^-r, whose mean is
  // 1 / (2^r - 1): the expected coins are j + 1 + r / (2^r - 1).
  //
  // Equal values u(j) are merged (the order of the outcomes is that of the
  // first occurrences).  Exactly as add_merged() would, but in time linear
  // in the size of the result: the merged numerator of a value is the sum
  // of the distinct powers 2^(r-j-1) over its indices j, an integer with
  // one bit per index; and the probability-weighted mean of the coins is
  // (sum of (j + 1) 2^(r-j-1)) / (that numerator) + r / (2^r - 1).  Adding
  // rationals one index at a time instead (a gcd of r-bit numbers per
  // index) made a u of 20 000 values take minutes.
  Distribution periodic_distribution(std::size_t r) const {
    mpz_class denom;
    mpz_ui_pow_ui(denom.get_mpz_t(), 2, static_cast<unsigned long>(r));
    denom -= 1;
    Rational extra_coins(mpz_class(static_cast<unsigned long>(r)), denom);
    extra_coins.canonicalize();  // gcd(r, 2^r - 1) may exceed 1 (r = 6: 6/63)
    struct Group {
      Point value;
      mpz_class numerator;  // sum of 2^(r-j-1)
      BitSum weighted;      // sum of (j + 1) 2^(r-j-1)
      std::size_t members = 0;
    };
    std::vector<Group> groups;
    std::map<Point, std::size_t> index;
    for (std::size_t j = 0; j < r; ++j) {
      poll_stop();
      Point v = u_->at(j);
      const auto [it, inserted] = index.emplace(v, groups.size());
      // The group's bits lie below r - j (plus the 64 bits of a value).
      if (inserted) groups.push_back({std::move(v), mpz_class(0), BitSum(r - j + 64), 0});
      Group& g = groups[it->second];
      // The first index of a group sets its highest bit, so the numerator
      // is allocated once.
      mpz_setbit(g.numerator.get_mpz_t(), static_cast<mp_bitcnt_t>(r - j - 1));
      g.weighted.add(static_cast<std::uint64_t>(j + 1), r - j - 1);
      ++g.members;
    }
    Distribution d;
    d.outcomes.reserve(groups.size());
    for (Group& g : groups) {
      Outcome o;
      o.destination = std::move(g.value);
      mpq_set_num(o.probability.get_mpq_t(), g.numerator.get_mpz_t());
      mpq_set_den(o.probability.get_mpq_t(), denom.get_mpz_t());
      // A single power of two is prime to the odd 2^r - 1: already reduced.
      if (g.members > 1) o.probability.canonicalize();
      Rational mean(g.weighted.value(), g.numerator);
      mean.canonicalize();
      o.coins = mean + extra_coins;
      d.outcomes.push_back(std::move(o));
    }
    return d;
  }

  // The variant of Section 6: P(i) = 6 / (pi^2 i^2) for i >= 1, moving to
  // u(i - 1).  The weights are irrational; we list rational approximations
  // (from doubles) and mark the distribution inexact, so only the simulator
  // may use it.  Coins: the paper does not say how the variant draws i; we
  // report none.
  Distribution inverse_square(const Expansion& e) const {
    Merger m;
    Rational listed(0);
    const double c = 6.0 / (M_PI * M_PI);
    for (std::size_t i = 1; i <= e.max_outcomes; ++i) {
      Rational p(c / (static_cast<double>(i) * static_cast<double>(i)));
      listed += p;
      m.add({std::move(p), u_->at(i - 1), Rational(0)});
    }
    Distribution& d = m.distribution();
    d.exact = false;
    d.residual = 1 - listed;
    return std::move(d);
  }

  std::unique_ptr<USequence> u_;
  Weights weights_;
  std::optional<Distribution> periodic_;
};

}  // namespace

AlgorithmEntry alg1_entry() {
  return {"alg1", "Algorithm 1 (Section 4): blind rigid scattering with u(i)",
          "blind + weak-local", "2 (1 with real u)",
          {{"u", "circle|alternating|periodic:x,y;x,y;...", {}, "circle", "u sequence"},
           {"weights", "geometric|inverse-square (simulation only)", {"geometric", "inverse-square"}, "geometric",
            "weights"}},
          [](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
            // make_algorithm() has checked the weights against the choices.
            const Weights w =
                spec.params.at("weights") == "inverse-square" ? Weights::inverse_square : Weights::geometric;
            return std::make_unique<Alg1>(make_u_sequence(spec.params.at("u")), w);
          }};
}

}  // namespace ascat
