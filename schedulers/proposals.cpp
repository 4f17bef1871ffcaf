#include "schedulers/proposals.hpp"

#include "geometry/errors.hpp"
#include "geometry/segment.hpp"
#include "schedulers/proposal_kinds.hpp"

#include <algorithm>
#include <optional>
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
  const View identity_view = view_of(c, m, k, Frame::identity());
  if (a.frame_invariant(identity_view)) return {Frame::identity()};
  const std::vector<Point> us = coincidence_destinations(a.alternatives(identity_view, e));
  FrameLayout layout;
  layout.plane = m.dimension == 2;
  layout.extended = o.set == ProposalSet::extended;
  layout.scales = 1 + o.scales.size();
  layout.destinations = us.size();
  // Each kind's factor once; a coincidence frame is its factor times t - p.
  std::vector<std::optional<Frame>> factors(layout.kinds());
  const std::vector<Point> targets = points_of_interest(c, o.set);
  std::vector<Frame> frames;
  for_each_frame_kind(layout, targets.size(), [&](std::size_t t) { return targets[t] == p; },
                      [&](const FrameKind& kind, std::size_t t) {
                        std::optional<Frame>& f = factors[frame_kind_index(layout, kind)];
                        if (!f) f = frame_factor(layout, kind, us, o.scales);
                        frames.push_back(t == kNoTarget ? *f : Frame{f->z * (targets[t] - p), f->handedness});
                      });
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
  std::vector<MoveStep> moves;
  const Rational min2 = m.min_move * m.min_move;
  for_each_move(
      stops, m.flexible(), [&](const Point& a, const Point& b) { return dist2(r.l, a) < dist2(r.l, b); },
      [&](const Point& s) { return sgn(m.min_move) > 0 && dist2(r.l, s) < min2; },
      [&](const Point& s, Interrupt i) { moves.push_back({k, s, i}); });
  return moves;
}

}  // namespace ascat
