#include "geometry/canonical_form.hpp"

#include "geometry/errors.hpp"

#include <optional>

#include <algorithm>
#include <cassert>
#include <numeric>

namespace ascat {

Quotient parse_quotient(const std::string& s) {
  if (s == "similarity") return Quotient::similarity;
  if (s == "direct-similarity") return Quotient::direct_similarity;
  if (s == "translation") return Quotient::translation;
  throw InputError("unknown quotient '" + excerpt(s) + "' (expected similarity, direct-similarity or translation)");
}

std::string to_string(Quotient q) {
  switch (q) {
    case Quotient::similarity: return "similarity";
    case Quotient::direct_similarity: return "direct-similarity";
    case Quotient::translation: return "translation";
  }
  return "?";
}

namespace {

/// Lexicographic comparison of the coordinate sequences lx, ly, dx, dy, ...
int compare(const Configuration& a, const Configuration& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const auto* pa : {&a[i].l, &a[i].d}) {
      const Point& pb = pa == &a[i].l ? b[i].l : b[i].d;
      if (const int cx = cmp(pa->x, pb.x)) return cx;
      if (const int cy = cmp(pa->y, pb.y)) return cy;
    }
  }
  return 0;
}

}  // namespace

Canonical canonical_form(const Configuration& c, Quotient q) {
  const Point x0 = c.front().l;
  const Point* x1 = nullptr;
  for (const Robot& r : c) {
    if (r.l != x0) { x1 = &r.l; break; }
    if (r.d != x0) { x1 = &r.d; break; }
  }
  const Point one{Rational(1), Rational(0)};
  Similarity translate{one, -x0, Handedness::direct};
  if (x1 == nullptr || q == Quotient::translation) return {image(c, translate), translate};
  // Direct: w -> (w - x0)/(x1 - x0).  Mirrored: w -> conj((w - x0)/(x1 - x0)),
  // i.e. a = 1/conj(x1 - x0), b = -a conj(x0).
  const Point a = one / (*x1 - x0);
  Similarity direct{a, -(a * x0), Handedness::direct};
  Canonical best{image(c, direct), direct};
  if (q == Quotient::similarity) {
    const Point am = conj(a);
    Similarity mirrored{am, -(am * conj(x0)), Handedness::mirrored};
    Configuration m = image(c, mirrored);
    if (compare(m, best.configuration) < 0) best = {std::move(m), mirrored};
  }
  return best;
}

namespace {

int compare_robot(const Robot& a, const Robot& b) {
  if (const int c = cmp(a.l.x, b.l.x)) return c;
  if (const int c = cmp(a.l.y, b.l.y)) return c;
  if (const int c = cmp(a.d.x, b.d.x)) return c;
  return cmp(a.d.y, b.d.y);
}

}  // namespace

SymmetricCanonical symmetric_canonical_form(const Configuration& c, Quotient q) {
  // The reference definition in GMP rationals; the integer encoder of the
  // state store (engine/explore/state_store.cpp) enumerates the same
  // candidates in the same order, so both give the same configuration and
  // the same permutation.
  const std::size_t n = c.size();
  std::vector<const Point*> pts;
  pts.reserve(2 * n);
  for (const Robot& r : c) { pts.push_back(&r.l); pts.push_back(&r.d); }
  const Point one{Rational(1), Rational(0)};
  std::optional<SymmetricCanonical> best;
  std::vector<std::uint16_t> order(n);
  auto consider = [&](std::size_t anchor, const Similarity& s) {
    const Configuration im = image(c, s);
    std::iota(order.begin(), order.end(), std::uint16_t{0});
    order.erase(order.begin() + static_cast<std::ptrdiff_t>(anchor));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint16_t x, std::uint16_t y) { return compare_robot(im[x], im[y]) < 0; });
    order.insert(order.begin(), static_cast<std::uint16_t>(anchor));
    Configuration listed;
    listed.reserve(n);
    for (std::uint16_t k : order) listed.push_back(im[k]);
    if (best && compare(listed, best->configuration) >= 0) return;
    std::vector<std::uint16_t> position(n);
    for (std::size_t i = 0; i < n; ++i) position[order[i]] = static_cast<std::uint16_t>(i);
    best = SymmetricCanonical{std::move(listed), s, std::move(position)};
  };
  for (std::size_t a = 0; a < n; ++a) {
    const Point& x0 = c[a].l;
    bool any = false;
    if (q != Quotient::translation) {
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point& p = *pts[i];
        if (p == x0) continue;
        bool seen = false;
        for (std::size_t j = 0; j < i && !seen; ++j) seen = *pts[j] == p;
        if (seen) continue;
        any = true;
        const Point m = one / (p - x0);
        consider(a, Similarity{m, -(m * x0), Handedness::direct});
        if (q == Quotient::similarity) {
          const Point mm = conj(m);
          consider(a, Similarity{mm, -(mm * conj(x0)), Handedness::mirrored});
        }
      }
    }
    if (!any) consider(a, Similarity{one, -x0, Handedness::direct});
  }
  assert(best);
  return std::move(*best);
}

Configuration relabel(const Configuration& c, const std::vector<std::uint16_t>& position) {
  assert(position.size() == c.size());
  Configuration out(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) out[k] = c[position[k]];
  return out;
}

Configuration image(const Configuration& c, const Similarity& s) {
  Configuration out;
  out.reserve(c.size());
  for (const Robot& r : c) out.push_back({s.apply(r.l), s.apply(r.d)});
  return out;
}

}  // namespace ascat
