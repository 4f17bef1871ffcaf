#pragma once
/// \file similarity.hpp
/// Exact similarities of the plane `w -> a*w + b` (direct) and
/// `w -> a*conj(w) + b` (mirrored), and robots' frames, which are similarities
/// centred on the robot (docs/model.md, docs/certificates.md).

#include "geometry/point.hpp"

namespace ascat {

/// Whether a map keeps or flips the handedness of the plane.
enum class Handedness { direct, mirrored };

/// `w -> a*w + b`, or `a*conj(w) + b` when mirrored.  Invariant: `a != 0`.
struct Similarity {
  Point a{Rational(1), Rational(0)};
  Point b{};
  Handedness handedness = Handedness::direct;

  bool mirrored() const { return handedness == Handedness::mirrored; }

  /// The identity map.
  static Similarity identity() { return {}; }

  /// Image of `w`.  Cost: a few rational multiplications.
  Point apply(const Point& w) const { return a * (mirrored() ? conj(w) : w) + b; }

  /// `(*this)(other(w))`: first `other`, then this.
  Similarity after(const Similarity& other) const;

  /// The inverse map.  Precondition: `a != 0`.
  Similarity inverse() const;

  /// |a|^2, the square of the scale factor.
  Rational scale2() const { return norm2(a); }

  friend bool operator==(const Similarity& s, const Similarity& t) {
    return s.a == t.a && s.b == t.b && s.handedness == t.handedness;
  }
};

/// A frame of a robot at `p`: the local point `x` is the global point
/// `p + z*x` (or `p + z*conj(x)` when mirrored).  Invariant: `z != 0`.
struct Frame {
  Point z{Rational(1), Rational(0)};
  Handedness handedness = Handedness::direct;

  bool mirrored() const { return handedness == Handedness::mirrored; }
  static Frame identity() { return {}; }

  /// The similarity local -> global for a robot at `p`.
  Similarity to_global(const Point& p) const { return {z, p, handedness}; }

  friend bool operator==(const Frame& f, const Frame& g) {
    return f.z == g.z && f.handedness == g.handedness;
  }
};

/// Global -> local coordinates of a robot at `p` with frame `f`.
Point to_local(const Frame& f, const Point& p, const Point& global);

/// Local -> global coordinates of a robot at `p` with frame `f`.
inline Point to_global(const Frame& f, const Point& p, const Point& local) {
  return f.to_global(p).apply(local);
}

}  // namespace ascat
