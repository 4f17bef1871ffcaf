#include "engine/explore/integer_successors.hpp"

#include <algorithm>
#include <cassert>

namespace ascat {

namespace {

using namespace checked;

bool fits61(const mpz_class& z) {
  return mpz_sizeinbase(z.get_mpz_t(), 2) < 61;
}

/// gcd(|a|, |b|, |c|).
i128 gcd3(i128 a, i128 b, i128 c) {
  return static_cast<i128>(gcd128(gcd128(abs128(a), abs128(b)), abs128(c)));
}

/// `p` as (a + b i) / c over the least c, when every part fits in 61 bits.
bool to_gaussian(const Point& p, std::int64_t& a, std::int64_t& b, std::int64_t& c) {
  mpz_class d;
  mpz_lcm(d.get_mpz_t(), p.x.get_den_mpz_t(), p.y.get_den_mpz_t());
  const mpz_class x = p.x.get_num() * (d / p.x.get_den());
  const mpz_class y = p.y.get_num() * (d / p.y.get_den());
  if (!fits61(x) || !fits61(y) || !fits61(d)) return false;
  a = x.get_si();
  b = y.get_si();
  c = d.get_si();
  return true;
}

Point to_point(std::int64_t a, std::int64_t b, std::int64_t c) {
  Rational x(mpz_class(static_cast<long>(a)), mpz_class(static_cast<long>(c)));
  Rational y(mpz_class(static_cast<long>(b)), mpz_class(static_cast<long>(c)));
  x.canonicalize();
  y.canonicalize();
  return {x, y};
}


}  // namespace

bool IntegerSuccessors::covers(const Model& m, const Algorithm& a, const ProposalOptions& o) {
  if (o.set == ProposalSet::extended && a.takes_suggestions() &&
      a.suggestion_rule() != Algorithm::SuggestionRule::voronoi_coin) {
    return false;
  }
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
  voronoi_suggestions_ = proposals_.set == ProposalSet::extended && a.takes_suggestions() &&
                         a.suggestion_rule() == Algorithm::SuggestionRule::voronoi_coin;
  if (voronoi_suggestions_) half_ = intern(Rational(1, 2));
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
  // The view cache is bounded: a search meets ever new views, and the ones
  // of the last states are those the next ones share.  Entries are only
  // dropped here, between states, so none is dropped while in use.
  if (vision_.size() > kMaxVisionViews || vision_values_ > kMaxVisionValues) {
    vision_.clear();
    vision_values_ = 0;
  }
  try {
    points_of_interest(c);
    for (std::size_t k = 0; k < c.robots(); ++k) {
      const int robot = static_cast<int>(k);
      if (!proposals_.active.empty() &&
          std::find(proposals_.active.begin(), proposals_.active.end(), robot) == proposals_.active.end()) {
        continue;
      }
      if (c.points[2 * k] == c.points[2 * k + 1]) {
        if (model_.sees()) {
          vision_compute_actions(c, robot, out);
        } else {
          compute_actions(c, robot, out);
        }
      } else {
        move_actions(c, robot, out);
      }
    }
  } catch (const IntegerOverflow&) {
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Vision.  A robot's view is its occupied locations in its frame; the
// frame changes it, so the algorithm's answer is looked up per (robot,
// frame) in a cache keyed by the view's integer form.
//
// The locations relative to the robot are D_i = l_i - p over den.  Under a
// frame z (local x is global p + z x, or p + z conj(x) when mirrored), with
// z den = ZN / ZM (ZN a Gaussian integer, ZM > 0), the local view is
// x_i = D_i / (z den) = D_i Q / R with Q = ZM conj(ZN), R = |ZN|^2 (its
// conjugate when mirrored).  The key of a view is its points over one
// positive denominator with no common factor, sorted as Point's order sorts
// them (over a common positive denominator, the order of the numerators):
// a unique integer form of the exact view.  Where the algorithm says its
// answer scales with the view (Algorithm::scales_with_view()), the key is
// the view's shape instead -- the numerators over their gcd g, the view
// being g / R times it -- so that one entry serves the view at every size.
// A destination u of the keyed view lands at p + z s u (or p + z s
// conj(u)), s = g / R the scale (1 for an exact key), computed in checked
// integers; any value that does not fit sends the state to the exact path.
// ---------------------------------------------------------------------------

std::size_t IntegerSuccessors::KeyHash::operator()(const std::vector<std::int64_t>& k) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (const std::int64_t v : k) {
    h = (h ^ static_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 31;
  }
  return static_cast<std::size_t>(h);
}

IntegerSuccessors::VisionView& IntegerSuccessors::build_vision_view(std::size_t count, std::int64_t den,
                                                                    bool scaled) {
  // key_ is [scaled, bit, count, den, x0, y0, x1, y1, ...].
  VisionView v;
  View view;
  view.dimension = model_.dimension;
  if (bit_ >= 0) view.others_here = bit_ == 1;
  std::vector<Point> occupied;
  occupied.reserve(count);
  for (std::size_t i = 0; i < count; ++i) occupied.push_back(to_point(key_[4 + 2 * i], key_[5 + 2 * i], den));
  view.occupied = std::move(occupied);
  v.scales = scaled && algorithm_.scales_with_view(view);
  if (scaled && !v.scales) {
    // A shape whose answer does not scale only says so: its views are
    // keyed exactly, and the algorithm is asked about those.
    return vision_.emplace(key_, std::move(v)).first->second;
  }
  v.invariant = algorithm_.frame_invariant(view);
  const std::vector<Distribution> alts = algorithm_.alternatives(view, expansion_);
  v.alt_begin.push_back(0);
  for (const Distribution& d : alts) {
    Rational coins(0);
    for (const Outcome& o : d.outcomes) {
      GaussianRational g;
      if (!to_gaussian(o.destination, g.a, g.b, g.c)) v.fits = false;
      v.destination.push_back(g);
      v.outcome_probability.push_back(intern(o.probability));
      coins += o.probability * o.coins;
    }
    v.alt_begin.push_back(static_cast<std::uint32_t>(v.destination.size()));
    v.residual.push_back(intern(d.residual));
    v.coins.push_back(intern(coins));
  }
  vision_values_ += v.destination.size();
  return vision_.emplace(key_, std::move(v)).first->second;
}

IntegerSuccessors::ScaledView IntegerSuccessors::vision_view(bool sees_only_itself, i128 qa, i128 qb, i128 r,
                                                             bool mirror) {
  const std::size_t n = relative_.size();
  key_.clear();
  if (sees_only_itself) {
    // The origin alone: the same view in every frame.
    key_.assign({0, bit_, 1, 1, 0, 0});
    const auto hit = vision_.find(key_);
    return {hit != vision_.end() ? &hit->second : &build_vision_view(1, 1, false), 1, 1};
  }
  local_.clear();
  i128 g = 0;
  for (const GaussianInteger& d : relative_) {
    const i128 x = sub(mul(d.x, qa), mul(d.y, qb));
    i128 y = add(mul(d.x, qb), mul(d.y, qa));
    if (mirror) y = -y;
    local_.emplace_back(x, y);
    g = static_cast<i128>(gcd128(gcd128(static_cast<u128>(g), abs128(x)), abs128(y)));
  }
  std::sort(local_.begin(), local_.end());
  // The shape: the numerators over their gcd.
  key_.assign({1, bit_, static_cast<std::int64_t>(n), 1});
  for (const auto& [x, y] : local_) {
    key_.push_back(narrow(x / g));
    key_.push_back(narrow(y / g));
  }
  auto hit = vision_.find(key_);
  VisionView* shape = hit != vision_.end() ? &hit->second : &build_vision_view(n, 1, true);
  const i128 h = static_cast<i128>(gcd128(static_cast<u128>(g), static_cast<u128>(r)));
  if (shape->scales) return {shape, g / h, r / h};
  // The exact view: the numerators and r over their common factor.
  key_.assign({0, bit_, static_cast<std::int64_t>(n), narrow(r / h)});
  for (const auto& [x, y] : local_) {
    key_.push_back(narrow(x / h));
    key_.push_back(narrow(y / h));
  }
  hit = vision_.find(key_);
  return {hit != vision_.end() ? &hit->second : &build_vision_view(n, key_[3], false), 1, 1};
}

void IntegerSuccessors::vision_frames(VisionView& v) {
  // As propose_frames(): the coincidence destinations are the keyed view's
  // distinct non-zero destinations, sorted (a positive scale keeps their
  // order), and each kind's factor comes from frame_factor().
  std::vector<Point> us;
  for (const GaussianRational& d : v.destination) {
    if (d.a != 0 || d.b != 0) us.push_back(to_point(d.a, d.b, d.c));
  }
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());
  FrameLayout layout;
  layout.plane = model_.dimension == 2;
  layout.extended = proposals_.set == ProposalSet::extended;
  layout.scales = 1 + proposals_.scales.size();
  layout.destinations = us.size();
  // The table is (frame kinds) long: linear in the destinations.
  admit_allocation(layout.kinds() * (sizeof(GaussianRational) + 1));
  std::vector<GaussianRational> factor(layout.kinds());
  std::vector<std::uint8_t> mirrored(layout.kinds());
  for (std::size_t s = 0; s < layout.scales; ++s) {
    for (int flip = 0; flip < kFrameFlips; ++flip) {
      for (int t = 0; t < kFrameTurns; ++t) {
        for (std::size_t b = 0; b < layout.base_kinds(); ++b) {
          const FrameKind kind{s, flip, t, b};
          const Frame f = frame_factor(layout, kind, us, proposals_.scales);
          const std::size_t at = frame_kind_index(layout, kind);
          if (!to_gaussian(f.z, factor[at].a, factor[at].b, factor[at].c)) throw IntegerOverflow{};
          mirrored[at] = f.mirrored();
        }
      }
      poll_stop();
    }
  }
  v.layout = layout;
  v.factor = std::move(factor);
  v.mirrored = std::move(mirrored);
  v.frames_ready = true;
  vision_values_ += v.factor.size();
}

void IntegerSuccessors::emit_vision(const IntegerConfiguration& c, int k, const ScaledView& sv, i128 zna, i128 znb,
                                    i128 zm, bool mirror, IntegerActions& out) {
  const VisionView& v = *sv.view;
  if (!v.fits) throw IntegerOverflow{};
  const GaussianInteger& p = c.points[2 * static_cast<std::size_t>(k)];
  const std::size_t total = v.alt_begin.back();
  poll_stop();
  if (out.outcomes.size() + total > out.outcomes.capacity()) {
    admit_allocation(std::max(2 * out.outcomes.capacity(), out.outcomes.size() + total) * sizeof(IntegerOutcome));
  }
  for (std::size_t a = 0; a + 1 < v.alt_begin.size(); ++a) {
    IntegerAction act;
    act.robot = k;
    act.compute = true;
    act.residual = v.residual[a];
    act.coins = v.coins[a];
    act.begin = static_cast<std::uint32_t>(out.outcomes.size());
    for (std::uint32_t j = v.alt_begin[a]; j < v.alt_begin[a + 1]; ++j) {
      const GaussianRational& u = v.destination[j];
      const i128 ub = mirror ? -static_cast<i128>(u.b) : static_cast<i128>(u.b);
      // z s u den = ZN u num / (ZM den_s c): the offset over den * m.
      i128 num = sv.num, m = mul(mul(zm, sv.den), u.c);
      const i128 h = static_cast<i128>(gcd128(static_cast<u128>(num), static_cast<u128>(m)));
      num /= h;
      m /= h;
      const i128 wx = mul(sub(mul(u.a, zna), mul(ub, znb)), num);
      const i128 wy = mul(add(mul(u.a, znb), mul(ub, zna)), num);
      const i128 nx = add(mul(p.x, m), wx), ny = add(mul(p.y, m), wy);
      const i128 g = gcd3(m, nx, ny);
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

void IntegerSuccessors::emit_suggestions(const IntegerConfiguration& c, int k, IntegerActions& out) {
  // SuggestionRule::voronoi_coin in the identity frame, where the local
  // suggestion of the point of interest t is t - p: the test |c|^2 <
  // |c - q|^2 reads |t - p|^2 < |t - l_i|^2, over (den e)^2, and the
  // points of interest are already in Point's order and distinct.  In any
  // other frame the same points pass (a similarity keeps the test) and
  // give the same global outcomes, p and t: those actions repeat the
  // identity frame's, which SuccessorGenerator lists first, and the search
  // keeps the first of equal actions, so they are not listed again.
  if (!voronoi_suggestions_ || bit_ == 0) return;
  const GaussianInteger& p = c.points[2 * static_cast<std::size_t>(k)];
  for (const ScaledPoint& t : poi_) {
    poll_stop();
    const i128 ax = sub(t.n.x, mul(p.x, t.e)), ay = sub(t.n.y, mul(p.y, t.e));
    if (ax == 0 && ay == 0) continue;
    if (model_.dimension == 1 && ay != 0) continue;
    const i128 own = add(mul(ax, ax), mul(ay, ay));
    bool inside = true;
    for (const GaussianInteger& d : relative_) {
      if (d.x == 0 && d.y == 0) continue;
      const i128 bx = sub(ax, mul(d.x, t.e)), by = sub(ay, mul(d.y, t.e));
      if (!(own < add(mul(bx, bx), mul(by, by)))) {
        inside = false;
        break;
      }
    }
    if (!inside) continue;
    IntegerAction act;
    act.robot = k;
    act.compute = true;
    act.residual = zero_;
    act.coins = one_;  // 1/2 x 1 + 1/2 x 1
    act.begin = static_cast<std::uint32_t>(out.outcomes.size());
    IntegerOutcome stay;
    stay.probability = half_;
    stay.l = p;
    stay.d = p;
    out.outcomes.push_back(stay);
    IntegerOutcome go;
    go.probability = half_;
    go.mult = t.e;
    go.l = {narrow(mul(p.x, t.e)), narrow(mul(p.y, t.e))};
    go.d = t.n;
    out.outcomes.push_back(go);
    act.end = act.begin + 2;
    out.actions.push_back(act);
  }
}

void IntegerSuccessors::vision_compute_actions(const IntegerConfiguration& c, int k, IntegerActions& out) {
  const std::size_t n = c.robots();
  const GaussianInteger& p = c.points[2 * static_cast<std::size_t>(k)];
  bit_ = -1;
  if (model_.weak_local()) {
    bool other = false;
    for (std::size_t i = 0; i < n && !other; ++i) other = static_cast<int>(i) != k && c.points[2 * i] == p;
    bit_ = other ? 1 : 0;
  }
  // Parts below 2^61: the differences fit in 63 bits.
  relative_.clear();
  for (std::size_t i = 0; i < n; ++i) relative_.push_back({c.points[2 * i].x - p.x, c.points[2 * i].y - p.y});
  auto before = [](const GaussianInteger& a, const GaussianInteger& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; };
  std::sort(relative_.begin(), relative_.end(), before);
  relative_.erase(std::unique(relative_.begin(), relative_.end()), relative_.end());
  const bool only_itself = relative_.size() == 1;

  // The identity frame: z den = den, so Q = 1 and R = den.
  const ScaledView identity = vision_view(only_itself, 1, 0, c.den, false);
  if (!identity.view->fits) throw IntegerOverflow{};
  if (identity.view->invariant) {
    emit_vision(c, k, identity, c.den, 0, 1, false, out);
    emit_suggestions(c, k, out);
    return;
  }
  VisionView& iv = *identity.view;
  if (!iv.frames_ready) vision_frames(iv);
  auto at_p = [&](std::size_t t) {
    return static_cast<i128>(poi_[t].n.x) == static_cast<i128>(p.x) * poi_[t].e &&
           static_cast<i128>(poi_[t].n.y) == static_cast<i128>(p.y) * poi_[t].e;
  };
  // The entry's layout and factors are copied out: looking up the frames'
  // views inserts into the cache (which keeps references, but be plain).
  const FrameLayout layout = iv.layout;
  const std::vector<GaussianRational>& factor = iv.factor;
  const std::vector<std::uint8_t>& mirrored = iv.mirrored;
  for_each_frame_kind(layout, poi_.size(), at_p, [&](const FrameKind& kind, std::size_t t) {
    const std::size_t at = frame_kind_index(layout, kind);
    const GaussianRational& f = factor[at];
    const bool mirror = mirrored[at] != 0;
    // A coincidence factor 1/u of the keyed view's u is s times the met
    // view's 1/(s u).
    i128 fa = f.a, fb = f.b, fc = f.c;
    if (kind.base > 0) {
      fa = mul(fa, identity.den);
      fb = mul(fb, identity.den);
      fc = mul(fc, identity.num);
    }
    i128 zna, znb, zm;
    if (t == kNoTarget) {
      zna = mul(fa, c.den);
      znb = mul(fb, c.den);
      zm = fc;
    } else {
      // z = F (t - p), t - p = W / (den e).
      const ScaledPoint& target = poi_[t];
      const i128 wx = sub(target.n.x, mul(p.x, target.e)), wy = sub(target.n.y, mul(p.y, target.e));
      zna = sub(mul(fa, wx), mul(fb, wy));
      znb = add(mul(fa, wy), mul(fb, wx));
      zm = mul(fc, target.e);
    }
    const i128 g = gcd3(zna, znb, zm);
    zna /= g;
    znb /= g;
    zm /= g;
    if (only_itself) {
      emit_vision(c, k, identity, zna, znb, zm, mirror, out);
    } else {
      i128 qa = mul(zm, zna), qb = -mul(zm, znb), r = add(mul(zna, zna), mul(znb, znb));
      const i128 h = gcd3(qa, qb, r);
      qa /= h;
      qb /= h;
      r /= h;
      emit_vision(c, k, vision_view(false, qa, qb, r, mirror), zna, znb, zm, mirror, out);
    }
    if (t == kNoTarget && at == 0) emit_suggestions(c, k, out);
  });
}

}  // namespace ascat
