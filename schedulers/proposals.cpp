#include "schedulers/proposals.hpp"

#include "geometry/errors.hpp"
#include "geometry/segment.hpp"

#include <algorithm>
#include <set>

namespace ascat {

ProposalSet parse_proposal_set(const std::string& s) {
  if (s == "basic") return ProposalSet::basic;
  if (s == "extended") return ProposalSet::extended;
  throw InputError("unknown --proposals '" + excerpt(s) + "' (expected basic or extended)");
}

std::string to_string(ProposalSet p) { return p == ProposalSet::basic ? "basic" : "extended"; }

namespace {

template <class T, class Key>
void dedupe_stable(std::vector<T>& v, Key key) {
  // Keep the first occurrence: the order of proposals is part of the
  // deterministic output (action indices in certificates).
  std::vector<T> out;
  std::set<decltype(key(v.front()))> seen;
  for (T& x : v) {
    if (seen.insert(key(x)).second) out.push_back(std::move(x));
  }
  v.swap(out);
}

}  // namespace

std::vector<Point> points_of_interest(const Configuration& c, ProposalSet set) {
  std::vector<Point> pts;
  for (const Robot& r : c) {
    pts.push_back(r.l);
    pts.push_back(r.d);
  }
  if (set == ProposalSet::extended) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (std::size_t j = i + 1; j < c.size(); ++j) {
        if (c[i].idle() || c[j].idle()) continue;
        if (auto x = segment_crossing(c[i].l, c[i].d, c[j].l, c[j].d)) pts.push_back(*x);
      }
    }
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

std::vector<Frame> propose_frames(const Configuration& c, const Model& m, const Algorithm& a, int k,
                                  const ProposalOptions& o, const Expansion& e) {
  const Point p = c[static_cast<std::size_t>(k)].l;
  const bool line = m.dimension == 1;
  std::vector<Frame> frames{Frame::identity()};
  const View identity_view = view_of(c, m, k, Frame::identity());
  if (a.frame_invariant(identity_view)) return frames;
  // Destinations under the identity frame.  For a blind robot (and for any
  // view that a frame does not change) the frame z sends the local point u
  // to p + z u, so z = (t - p)/u puts that outcome exactly on t.
  std::vector<Point> us;
  for (const Distribution& d : a.alternatives(identity_view, e)) {
    for (const Outcome& out : d.outcomes) {
      if (!out.destination.is_zero()) us.push_back(out.destination);
    }
  }
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());
  for (const Point& t : points_of_interest(c, o.set)) {
    if (t == p) continue;
    for (const Point& u : us) {
      frames.push_back({(t - p) / u, Handedness::direct});
      if (!line) frames.push_back({(t - p) / conj(u), Handedness::mirrored});
    }
  }
  if (o.set == ProposalSet::extended) {
    const std::size_t base = frames.size();
    const Point turns[3] = {{Rational(0), Rational(1)}, {Rational(-1), Rational(0)}, {Rational(0), Rational(-1)}};
    for (std::size_t i = 0; i < base; ++i) {
      const Frame f = frames[i];
      for (int t = 0; t < 3; ++t) {
        if (line && t != 1) continue;
        frames.push_back({f.z * turns[t], f.handedness});
      }
    }
    if (!line) {
      const std::size_t now = frames.size();
      for (std::size_t i = 0; i < now; ++i) {
        Frame f = frames[i];
        f.handedness = f.mirrored() ? Handedness::direct : Handedness::mirrored;
        frames.push_back(f);
      }
    }
    const std::size_t now = frames.size();
    for (const Rational& s : o.scales) {
      for (std::size_t i = 0; i < now; ++i) frames.push_back({s * frames[i].z, frames[i].handedness});
    }
  }
  dedupe_stable(frames, [](const Frame& f) { return std::make_pair(f.z, f.handedness); });
  return frames;
}

std::vector<MoveStep> propose_moves(const Configuration& c, const Model& m, int k, const ProposalOptions& o) {
  const Robot& r = c[static_cast<std::size_t>(k)];
  std::vector<Point> stops{r.d};
  for (const Point& t : points_of_interest(c, o.set)) {
    if (t != r.d && in_half_open_segment(t, r.l, r.d)) stops.push_back(t);
  }
  if (o.set == ProposalSet::extended) {
    for (const Rational& f : o.fractions) {
      if (f > 0 && f < 1) stops.push_back(r.l + f * (r.d - r.l));
    }
  }
  std::sort(stops.begin() + 1, stops.end(), [&](const Point& a, const Point& b) {
    return dist2(r.l, a) < dist2(r.l, b);
  });
  dedupe_stable(stops, [](const Point& p) { return p; });
  std::vector<MoveStep> moves;
  for (const Point& s : stops) {
    const bool before_d = s != r.d;
    if (sgn(m.min_move) > 0 && before_d && dist2(r.l, s) < m.min_move * m.min_move) continue;
    moves.push_back({k, s, Interrupt::no});
    if (m.flexible() && before_d) moves.push_back({k, s, Interrupt::yes});
  }
  return moves;
}

}  // namespace ascat
