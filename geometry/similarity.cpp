#include "geometry/similarity.hpp"

#include <cassert>

namespace ascat {

Similarity Similarity::after(const Similarity& o) const {
  // this(o(w)) = a * c(o.a * c'(w) + o.b) + b, where c is conj when this is
  // mirrored.  conj distributes over products and sums, so the composite is
  // again a similarity whose handedness is the xor of the two.
  const Point oa = mirrored() ? conj(o.a) : o.a;
  const Point ob = mirrored() ? conj(o.b) : o.b;
  const bool m = mirrored() != o.mirrored();
  return {a * oa, a * ob + b, m ? Handedness::mirrored : Handedness::direct};
}

Similarity Similarity::inverse() const {
  assert(!a.is_zero());
  // w = a*c(v) + b  =>  c(v) = (w - b)/a  =>  v = c(1/a) c(w) + c(-b/a) when
  // mirrored, v = (1/a) w - b/a when direct.
  const Point one{Rational(1), Rational(0)};
  const Point ia = one / a;
  if (mirrored()) return {conj(ia), conj(-(ia * b)), Handedness::mirrored};
  return {ia, -(ia * b), Handedness::direct};
}

Point to_local(const Frame& f, const Point& p, const Point& global) {
  const Point q = (global - p) / f.z;
  return f.mirrored() ? conj(q) : q;
}

}  // namespace ascat
