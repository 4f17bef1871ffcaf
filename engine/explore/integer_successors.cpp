#include "engine/explore/integer_successors.hpp"

#include <algorithm>
#include <cassert>

namespace ascat {

namespace {

using namespace checked;

bool fits61(const mpz_class& z) {
  return mpz_sizeinbase(z.get_mpz_t(), 2) < 61;
}


}  // namespace

bool IntegerSuccessors::covers(const Model& m, const Algorithm& a, const ProposalOptions& o) {
  if (m.sees()) return false;
  if (o.set == ProposalSet::extended && a.takes_suggestions()) return false;
  if (!fits61(m.min_move.get_num()) || !fits61(m.min_move.get_den())) return false;
  for (const Rational& s : o.scales) {
    if (!fits61(s.get_num()) || !fits61(s.get_den())) return false;
  }
  for (const Rational& f : o.fractions) {
    if (!fits61(f.get_num()) || !fits61(f.get_den())) return false;
  }
  return true;
}

IntegerSuccessors::IntegerSuccessors(const Model& m, const Algorithm& a, ProposalOptions o, Expansion e)
    : model_(m), algorithm_(a), proposals_(std::move(o)), expansion_(e) {
  assert(covers(m, a, proposals_));
  one_ = intern(Rational(1));
  zero_ = intern(Rational(0));
  if (proposals_.set == ProposalSet::extended) {
    for (const Rational& f : proposals_.fractions) {
      if (f > 0 && f < 1) fractions_.emplace_back(f.get_num().get_si(), f.get_den().get_si());
    }
  }
  min_num_ = m.min_move.get_num().get_si();
  min_den_ = m.min_move.get_den().get_si();
}

std::uint32_t IntegerSuccessors::intern(const Rational& p) {
  // Few distinct probabilities exist (a handful per view), so a linear
  // search is the cheapest map; it runs only when a view is first met.
  poll_stop();
  for (std::size_t i = 0; i < probabilities_.size(); ++i) {
    if (probabilities_[i] == p) return static_cast<std::uint32_t>(i);
  }
  probabilities_.push_back(p);
  return static_cast<std::uint32_t>(probabilities_.size() - 1);
}

IntegerSuccessors::ViewData& IntegerSuccessors::view_data(int key) {
  ViewData& v = views_[static_cast<std::size_t>(key)];
  if (v.ready) return v;
  // Built from scratch: a limit may stop alternatives() (an infinite
  // distribution of 10^8 outcomes) half-way, and the view must then be
  // built again, not taken half-built.
  v = ViewData{};
  View view;
  view.dimension = model_.dimension;
  if (key > 0) view.others_here = key == 2;
  v.invariant = algorithm_.frame_invariant(view);
  const std::vector<Distribution> alts = algorithm_.alternatives(view, expansion_);
  std::vector<Point> destinations;
  v.alt_begin.push_back(0);
  for (const Distribution& d : alts) {
    Rational coins(0);
    for (const Outcome& o : d.outcomes) {
      destinations.push_back(o.destination);
      v.outcome_probability.push_back(intern(o.probability));
      coins += o.probability * o.coins;
    }
    v.alt_begin.push_back(static_cast<std::uint32_t>(destinations.size()));
    v.residual.push_back(intern(d.residual));
    v.coins.push_back(intern(coins));
  }
  // The frames of propose_frames(), kind by kind (schedulers/proposal_kinds.hpp):
  // an outcome with local destination u_j lands at p + z u_j (or p + z
  // conj(u_j)), z = factor (identity kinds) or factor * (t - p).  The table
  // holds rho = factor * u_j, or factor * conj(u_j), per kind and outcome.
  const std::vector<Point> us = coincidence_destinations(alts);
  v.layout.plane = model_.dimension == 2;
  v.layout.extended = proposals_.set == ProposalSet::extended;
  v.layout.scales = 1 + proposals_.scales.size();
  v.layout.destinations = us.size();
  const std::size_t total = destinations.size();
  // The table is (frame kinds x outcomes): quadratic in --max-outcomes.
  admit_allocation(v.layout.kinds() * total * sizeof(GaussianRational));
  v.rho.resize(v.layout.kinds() * total);
  for (std::size_t s = 0; s < v.layout.scales; ++s) {
    for (int flip = 0; flip < kFrameFlips; ++flip) {
      for (int t = 0; t < kFrameTurns; ++t) {
        for (std::size_t b = 0; b < v.layout.base_kinds(); ++b) {
          const FrameKind kind{s, flip, t, b};
          const Frame f = frame_factor(v.layout, kind, us, proposals_.scales);
          const std::size_t at = frame_kind_index(v.layout, kind) * total;
          for (std::size_t j = 0; j < total; ++j) {
            const Point rho = f.z * (f.mirrored() ? conj(destinations[j]) : destinations[j]);
            mpz_class c;
            mpz_lcm(c.get_mpz_t(), rho.x.get_den_mpz_t(), rho.y.get_den_mpz_t());
            const mpz_class a = rho.x.get_num() * (c / rho.x.get_den());
            const mpz_class bb = rho.y.get_num() * (c / rho.y.get_den());
            if (!fits61(a) || !fits61(bb) || !fits61(c)) {
              v.fits = false;
              continue;
            }
            v.rho[at + j] = {a.get_si(), bb.get_si(), c.get_si()};
          }
          poll_stop();
        }
      }
    }
  }
  v.ready = true;
  return v;
}

void IntegerSuccessors::points_of_interest(const IntegerConfiguration& c) {
  // As schedulers/points_of_interest(): every l_i and d_i, the crossings of
  // two moving robots' paths (extended), sorted by value and duplicate-free.
  poi_.clear();
  for (const GaussianInteger& p : c.points) poi_.push_back({p, 1});
  const std::size_t n = c.robots();
  if (proposals_.set == ProposalSet::extended) {
    for (std::size_t i = 0; i < n; ++i) {
      poll_stop();
      for (std::size_t j = i + 1; j < n; ++j) {
        const GaussianInteger &p1 = c.points[2 * i], &q1 = c.points[2 * i + 1];
        const GaussianInteger &p2 = c.points[2 * j], &q2 = c.points[2 * j + 1];
        if (p1 == q1 || p2 == q2) continue;
        // The same formula as segment_crossing(), over the denominator:
        // p1 + t r = p2 + u s with t = (p2 - p1) x s / (r x s).
        const i128 rx = static_cast<i128>(q1.x) - p1.x, ry = static_cast<i128>(q1.y) - p1.y;
        const i128 sx = static_cast<i128>(q2.x) - p2.x, sy = static_cast<i128>(q2.y) - p2.y;
        i128 den = rx * sy - ry * sx;
        if (den == 0) continue;
        const i128 ax = static_cast<i128>(p2.x) - p1.x, ay = static_cast<i128>(p2.y) - p1.y;
        i128 tn = ax * sy - ay * sx, un = ax * ry - ay * rx;
        if (den < 0) { den = -den; tn = -tn; un = -un; }
        if (tn < 0 || tn > den || un < 0 || un > den) continue;
        i128 nx = add(mul(p1.x, den), mul(tn, rx)), ny = add(mul(p1.y, den), mul(tn, ry));
        const i128 g = static_cast<i128>(gcd128(gcd128(static_cast<u128>(den), abs128(nx)), abs128(ny)));
        poi_.push_back({{narrow(nx / g), narrow(ny / g)}, narrow(den / g)});
      }
    }
  }
  // Parts and e are below 2^61, so these cross products fit in 128 bits.
  auto less = [](const ScaledPoint& a, const ScaledPoint& b) {
    const i128 ax = static_cast<i128>(a.n.x) * b.e, bx = static_cast<i128>(b.n.x) * a.e;
    if (ax != bx) return ax < bx;
    return static_cast<i128>(a.n.y) * b.e < static_cast<i128>(b.n.y) * a.e;
  };
  auto equal = [&](const ScaledPoint& a, const ScaledPoint& b) { return !less(a, b) && !less(b, a); };
  std::sort(poi_.begin(), poi_.end(), less);
  poi_.erase(std::unique(poi_.begin(), poi_.end(), equal), poi_.end());
}

void IntegerSuccessors::emit_compute(const IntegerConfiguration& c, int k, const ViewData& v, std::size_t kind,
                                     const ScaledPoint* target, IntegerActions& out) {
  const GaussianInteger& p = c.points[2 * static_cast<std::size_t>(k)];
  const std::size_t total = v.alt_begin.back();
  const GaussianRational* rho = v.rho.data() + kind * total;
  // One poll per frame; a state of a thousand robots has millions.
  poll_stop();
  if (out.outcomes.size() + total > out.outcomes.capacity()) {
    admit_allocation(std::max(2 * out.outcomes.capacity(), out.outcomes.size() + total) * sizeof(IntegerOutcome));
  }
  i128 wx = 0, wy = 0;
  if (target != nullptr) {
    wx = sub(target->n.x, mul(p.x, target->e));
    wy = sub(target->n.y, mul(p.y, target->e));
  }
  for (std::size_t a = 0; a + 1 < v.alt_begin.size(); ++a) {
    IntegerAction act;
    act.robot = k;
    act.compute = true;
    act.residual = v.residual[a];
    act.coins = v.coins[a];
    act.begin = static_cast<std::uint32_t>(out.outcomes.size());
    for (std::uint32_t j = v.alt_begin[a]; j < v.alt_begin[a + 1]; ++j) {
      const GaussianRational& r = rho[j];
      i128 m, nx, ny;
      if (target == nullptr) {
        // p + rho over den * c.
        m = r.c;
        nx = add(mul(p.x, r.c), mul(c.den, r.a));
        ny = add(mul(p.y, r.c), mul(c.den, r.b));
      } else {
        // p + (t - p) rho over den * e * c.
        m = mul(target->e, r.c);
        nx = add(mul(p.x, m), sub(mul(wx, r.a), mul(wy, r.b)));
        ny = add(mul(p.y, m), add(mul(wx, r.b), mul(wy, r.a)));
      }
      const i128 g = static_cast<i128>(gcd128(gcd128(static_cast<u128>(m), abs128(nx)), abs128(ny)));
      IntegerOutcome o;
      o.probability = v.outcome_probability[j];
      o.mult = narrow(m / g);
      o.l = {narrow(mul(p.x, o.mult)), narrow(mul(p.y, o.mult))};
      o.d = {narrow(nx / g), narrow(ny / g)};
      out.outcomes.push_back(o);
    }
    act.end = static_cast<std::uint32_t>(out.outcomes.size());
    out.actions.push_back(act);
  }
}

void IntegerSuccessors::compute_actions(const IntegerConfiguration& c, int k, IntegerActions& out) {
  const std::size_t n = c.robots();
  const GaussianInteger& p = c.points[2 * static_cast<std::size_t>(k)];
  int key = 0;
  if (model_.weak_local()) {
    bool other = false;
    for (std::size_t i = 0; i < n && !other; ++i) other = static_cast<int>(i) != k && c.points[2 * i] == p;
    key = other ? 2 : 1;
  }
  const ViewData& v = view_data(key);
  if (!v.fits) throw IntegerOverflow{};
  if (v.invariant) {
    emit_compute(c, k, v, 0, nullptr, out);
    return;
  }
  // Points of interest equal to p give no coincidence frame (parts and e
  // are below 2^61, so the products fit).
  auto at_p = [&](std::size_t t) {
    return static_cast<i128>(poi_[t].n.x) == static_cast<i128>(p.x) * poi_[t].e &&
           static_cast<i128>(poi_[t].n.y) == static_cast<i128>(p.y) * poi_[t].e;
  };
  for_each_frame_kind(v.layout, poi_.size(), at_p, [&](const FrameKind& kind, std::size_t t) {
    emit_compute(c, k, v, frame_kind_index(v.layout, kind), t == kNoTarget ? nullptr : &poi_[t], out);
  });
}

void IntegerSuccessors::move_actions(const IntegerConfiguration& c, int k, IntegerActions& out) {
  const GaussianInteger& l = c.points[2 * static_cast<std::size_t>(k)];
  const GaussianInteger& d = c.points[2 * static_cast<std::size_t>(k) + 1];
  const i128 sx = static_cast<i128>(d.x) - l.x, sy = static_cast<i128>(d.y) - l.y;
  // As propose_moves(): d first, then the points of interest in ]l, d[ and
  // the fractions; for_each_move() orders them.
  stops_.clear();
  stops_.push_back({d, 1});
  for (const ScaledPoint& t : poi_) {
    poll_stop();
    const i128 ax = sub(t.n.x, mul(l.x, t.e)), ay = sub(t.n.y, mul(l.y, t.e));  // t - l
    if (ax == 0 && ay == 0) continue;
    const i128 bx = sub(t.n.x, mul(d.x, t.e)), by = sub(t.n.y, mul(d.y, t.e));  // t - d
    if (bx == 0 && by == 0) continue;
    if (sub(mul(sx, ay), mul(sy, ax)) != 0) continue;   // not on the line through l and d
    if (add(mul(ax, bx), mul(ay, by)) > 0) continue;    // outside [l, d]
    stops_.push_back(t);
  }
  for (const auto& [fn, fd] : fractions_) {
    // l + f (d - l) over den * fd.
    const i128 nx = add(mul(l.x, fd), mul(sx, fn)), ny = add(mul(l.y, fd), mul(sy, fn));
    const i128 g = static_cast<i128>(gcd128(gcd128(static_cast<u128>(fd), abs128(nx)), abs128(ny)));
    stops_.push_back({{narrow(nx / g), narrow(ny / g)}, narrow(fd / g)});
  }
  // |t - l|^2 * den^2 * e^2, compared without the common den^2.
  auto dist = [&](const ScaledPoint& t, i128& num, i128& e2) {
    const i128 ax = sub(t.n.x, mul(l.x, t.e)), ay = sub(t.n.y, mul(l.y, t.e));
    num = add(mul(ax, ax), mul(ay, ay));
    e2 = mul(t.e, t.e);
  };
  auto closer = [&](const ScaledPoint& a, const ScaledPoint& b) {
    i128 na, ea, nb, eb;
    dist(a, na, ea);
    dist(b, nb, eb);
    return mul(na, eb) < mul(nb, ea);
  };
  auto too_short = [&](const ScaledPoint& s) {
    if (min_num_ == 0) return false;
    // dist2(l, s) < min_move^2, i.e. |s - l|^2 md^2 < mn^2 (den e)^2.
    i128 num, e2;
    dist(s, num, e2);
    const i128 de = mul(c.den, s.e);
    return mul(num, mul(min_den_, min_den_)) < mul(mul(min_num_, min_num_), mul(de, de));
  };
  for_each_move(stops_, model_.flexible(), closer, too_short, [&](const ScaledPoint& s, Interrupt interrupt) {
    IntegerAction act;
    act.robot = k;
    act.compute = false;
    act.residual = zero_;
    act.coins = zero_;
    act.begin = static_cast<std::uint32_t>(out.outcomes.size());
    IntegerOutcome o;
    o.probability = one_;
    o.mult = s.e;
    o.l = s.n;
    o.d = interrupt == Interrupt::yes ? s.n : GaussianInteger{narrow(mul(d.x, s.e)), narrow(mul(d.y, s.e))};
    out.outcomes.push_back(o);
    act.end = act.begin + 1;
    out.actions.push_back(act);
  });
}

bool IntegerSuccessors::actions(const IntegerConfiguration& c, IntegerActions& out) {
  out.clear();
  try {
    points_of_interest(c);
    for (std::size_t k = 0; k < c.robots(); ++k) {
      const int robot = static_cast<int>(k);
      if (!proposals_.active.empty() &&
          std::find(proposals_.active.begin(), proposals_.active.end(), robot) == proposals_.active.end()) {
        continue;
      }
      if (c.points[2 * k] == c.points[2 * k + 1]) {
        compute_actions(c, robot, out);
      } else {
        move_actions(c, robot, out);
      }
    }
  } catch (const IntegerOverflow&) {
    return false;
  }
  return true;
}

}  // namespace ascat
