#include "engine/conjecture/trap_set.hpp"

#include "geometry/text_io.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>

// The search of docs/conjecture.md, "Trap sets: the complete search".  In
// the normalised frame x_0 = 0, the robot at x_0 has the direct frame that
// sends u_0 to x_1 = 1, so x_{t+1} = u_t/u_0.  Every point is an affine
// expression c_0 + c_1 w_1 + ... + c_V w_V over Q(i) in the free variables
// w (one per point introduced as the u_0-image of a point i >= 1); a
// constraint solves one variable and substitutes it everywhere, so the
// expressions stay in reduced form and a solved variable never comes back.

namespace ascat {

namespace {

// out = a * b (complex).
void mul_into(Point& out, const Point& a, const Point& b) {
  out.x = a.x * b.x - a.y * b.y;
  out.y = a.x * b.y + a.y * b.x;
}

/// One size K of the search.  Labels are the points introduced so far, in
/// first-occurrence order; label k's expression is the row
/// x_[k*w_ .. k*w_ + w_), coefficient 0 the constant, coefficient v >= 1
/// that of the variable w_v.  Points are processed in label order.
class Searcher {
public:
  struct Stop {};

  Searcher(const std::vector<Point>& u, std::size_t size, const std::atomic<bool>* interrupt, std::uint64_t& nodes)
      : r_(u.size()), k_(size), w_(size - r_), interrupt_(interrupt), nodes_(nodes) {
    // At most K - r - 1 variables: one per label introduced as the u_0-image
    // of a point i >= 1, beyond the r + 1 labels fixed by point 0.
    for (int m = 0; m < 2; ++m) {
      rho_[m].resize(r_);
      for (std::size_t t = 0; t < r_; ++t) {
        const Point q = u[t] / u[0];
        rho_[m][t] = m == 0 ? q : conj(q);
      }
    }
    x_.assign(k_ * w_, Point());
    e_.assign(k_ * r_ * w_, Point());
    saved_.assign(k_ * r_ * k_ * w_, Point());
    g_.assign(w_, Point());
    choice_.assign(k_, Choice{});
  }

  /// True when a trap set of at most K points exists; then points(),
  /// mirror() and j0() describe one (normalised frame).  Throws Stop when
  /// the interrupt flag is set.
  bool run() {
    // Point 0, direct, sends u_t to label t + 1: x_0 = 0, x_{t+1} = u_t/u_0.
    n_ = r_ + 1;
    for (std::size_t t = 0; t < r_; ++t) x_[(t + 1) * w_] = rho_[0][t];
    choice_[0] = Choice{false, 1};
    return point(1);
  }

  /// The leaf's points, after generic values of its free variables.
  const std::vector<Point>& points() const { return leaf_; }
  bool mirror(std::size_t i) const { return choice_[i].mirror; }
  /// The label of the u_0-image of point i.
  std::size_t j0(std::size_t i) const { return choice_[i].j0; }

private:
  struct Choice {
    bool mirror = false;
    std::size_t j0 = 0;
  };

  Point* x(std::size_t k) { return &x_[k * w_]; }
  const Point* x(std::size_t k) const { return &x_[k * w_]; }

  void tick() {
    ++nodes_;
    if (interrupt_ != nullptr && (nodes_ & 0xFFF) == 0 && interrupt_->load()) throw Stop{};
  }

  /// Equal expressions (columns above nv_ are zero in every row).
  bool same(const Point* a, const Point* b) const {
    for (std::size_t c = 0; c <= nv_; ++c) {
      if (a[c] != b[c]) return false;
    }
    return true;
  }

  /// No two labels are forced to coincide.
  bool all_distinct() const {
    for (std::size_t a = 0; a < n_; ++a) {
      for (std::size_t b = a + 1; b < n_; ++b) {
        if (same(x(a), x(b))) return false;
      }
    }
    return true;
  }

  /// The scale rule: point 0 has a frame of the largest scale, so every
  /// processed point whose u_0-vector x_j0 - x_i is constant has
  /// |x_j0 - x_i| <= |x_1 - x_0| = 1.
  bool scale_ok(std::size_t i) const {
    const Point* a = x(choice_[i].j0);
    const Point* b = x(i);
    for (std::size_t c = 1; c <= nv_; ++c) {
      if (a[c] != b[c]) return true;
    }
    return norm2(a[0] - b[0]) <= 1;
  }
  bool scales_ok(std::size_t processed) const {
    for (std::size_t i = 1; i <= processed; ++i) {
      if (!scale_ok(i)) return false;
    }
    return true;
  }

  /// Every label is processed.  Picks generic values for the free
  /// variables: for each in turn the first of 0, 1, 2, ... that forces no
  /// coincidence (each pair of labels excludes at most one value).
  bool leaf() {
    std::vector<Point> keep;
    for (std::size_t v = 1; v <= nv_; ++v) {
      keep.assign(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n_ * w_));
      for (long c = 0;; ++c) {
        const Point value(c);
        Point t;
        for (std::size_t k = 0; k < n_; ++k) {
          Point* p = x(k);
          if (p[v].is_zero()) continue;
          mul_into(t, p[v], value);
          p[0] += t;
          p[v] = Point();
        }
        if (all_distinct()) break;
        std::copy(keep.begin(), keep.end(), x_.begin());
      }
    }
    leaf_.clear();
    for (std::size_t k = 0; k < n_; ++k) leaf_.push_back(x(k)[0]);
    return true;
  }

  /// Points 0 .. i-1 are processed; processes point i (a leaf when every
  /// label is processed).
  bool point(std::size_t i) {
    if (i == n_) return leaf();
    for (int m = 0; m < 2; ++m) {
      choice_[i].mirror = m == 1;
      // u_0 goes to an existing label ...
      for (std::size_t j = 0; j < n_; ++j) {
        if (j == i) continue;
        tick();
        choice_[i].j0 = j;
        if (!scale_ok(i)) continue;
        if (target(i, 1, std::uint64_t{1} << j)) return true;
      }
      // ... or to the next new label, a new free variable.
      if (n_ < k_) {
        tick();
        const std::size_t j = n_++;
        const std::size_t v = ++nv_;
        Point* p = x(j);
        for (std::size_t c = 0; c < w_; ++c) p[c] = Point();
        p[v] = Point(1);
        choice_[i].j0 = j;
        if (target(i, 1, std::uint64_t{1} << j)) return true;
        p[v] = Point();
        --nv_;
        --n_;
      }
    }
    return false;
  }

  /// Point i with choice_[i] made: the images of u_t, u_{t+1}, ...; `used`
  /// holds the labels already taken by images of point i.
  bool target(std::size_t i, std::size_t t, std::uint64_t used) {
    if (t == r_) return point(i + 1);
    const Point* rho = rho_[choice_[i].mirror ? 1 : 0].data();
    // e = x_i + rho_t (x_j0 - x_i)
    Point* e = &e_[(i * r_ + t) * w_];
    const Point* xi = x(i);
    const Point* xj = x(choice_[i].j0);
    for (std::size_t c = 0; c <= nv_; ++c) {
      mul_into(e[c], rho[t], xj[c] - xi[c]);
      e[c] += xi[c];
    }
    for (std::size_t c = nv_ + 1; c < w_; ++c) e[c] = Point();

    // An existing label k: the constraint x_k = e.
    for (std::size_t k = 0; k < n_; ++k) {
      if (k == i || ((used >> k) & 1) != 0) continue;
      tick();
      const Point* xk = x(k);
      std::size_t v = 0;  // the last variable whose coefficients differ
      for (std::size_t c = nv_; c >= 1; --c) {
        if (xk[c] != e[c]) {
          v = c;
          break;
        }
      }
      if (v == 0) {
        // A constant difference: the constraint holds, or it is inconsistent.
        if (xk[0] == e[0] && target(i, t + 1, used | (std::uint64_t{1} << k))) return true;
        continue;
      }
      // x_k - e = a w_v + rest = 0 solves w_v = g = -rest / a; substitute.
      const Point a = xk[v] - e[v];
      for (std::size_t c = 0; c <= nv_; ++c) g_[c] = c == v ? Point() : -((xk[c] - e[c]) / a);
      Point* save = &saved_[(i * r_ + t) * k_ * w_];
      std::copy(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n_ * w_), save);
      Point prod;
      for (std::size_t l = 0; l < n_; ++l) {
        Point* p = x(l);
        if (p[v].is_zero()) continue;
        const Point coef = p[v];
        p[v] = Point();
        for (std::size_t c = 0; c <= nv_; ++c) {
          if (g_[c].is_zero()) continue;
          mul_into(prod, coef, g_[c]);
          p[c] += prod;
        }
      }
      if (all_distinct() && scales_ok(i) && target(i, t + 1, used | (std::uint64_t{1} << k))) return true;
      std::copy(save, save + n_ * w_, x_.begin());  // `e` is that of the restored labels
    }

    // The next new label, e itself, unless e is forced onto a label.
    if (n_ < k_) {
      tick();
      for (std::size_t k = 0; k < n_; ++k) {
        if (same(x(k), e)) return false;
      }
      const std::size_t j = n_++;
      std::copy(e, e + w_, x(j));
      if (target(i, t + 1, used | (std::uint64_t{1} << j))) return true;
      --n_;
    }
    return false;
  }

  std::size_t r_, k_, w_;
  const std::atomic<bool>* interrupt_;
  std::uint64_t& nodes_;
  std::vector<Point> rho_[2];  // rho_[mirror][t] = sigma(u_t / u_0)
  std::vector<Point> x_;       // the labels' expressions
  std::vector<Point> e_;       // the image of u_t from point i, per (i, t)
  std::vector<Point> saved_;   // the labels before a substitution, per (i, t)
  std::vector<Point> g_;       // the value of the variable solved
  std::vector<Choice> choice_;
  std::vector<Point> leaf_;
  std::size_t n_ = 0;   // labels introduced
  std::size_t nv_ = 0;  // variables introduced, w_1 .. w_nv_
};

}  // namespace

std::vector<Point> trap_set_values(const std::vector<Point>& values) {
  std::vector<Point> out;
  for (const Point& u : values) {
    if (u.is_zero()) continue;
    bool seen = false;
    for (const Point& o : out) seen = seen || o == u;
    if (!seen) out.push_back(u);
  }
  return out;
}

std::optional<Point> open_half_plane_direction(const std::vector<Point>& values) {
  const std::vector<Point> u = trap_set_values(values);
  if (u.empty()) return Point(1);
  const auto works = [&u](const Point& w) {
    for (const Point& v : u) {
      if (sgn(dot(w, v)) <= 0) return false;
    }
    return true;
  };
  for (const Point& v : u) {
    if (works(v)) return v;
  }
  const auto perp = [](const Point& p) { return Point(-p.y, p.x); };
  for (std::size_t a = 0; a < u.size(); ++a) {
    for (std::size_t b = a + 1; b < u.size(); ++b) {
      for (int sa : {1, -1}) {
        for (int sb : {1, -1}) {
          const Point w = Rational(sa) * perp(u[a]) + Rational(sb) * perp(u[b]);
          if (works(w)) return w;
        }
      }
    }
  }
  return std::nullopt;
}

TrapSetResult find_trap_set(const std::vector<Point>& input, const TrapSetOptions& options) {
  if (options.max_size > kMaxTrapSetSize) {
    throw std::invalid_argument("find_trap_set: max_size " + std::to_string(options.max_size) + " is above " +
                                std::to_string(kMaxTrapSetSize));
  }
  TrapSetResult res;
  res.values = trap_set_values(input);
  res.max_size = options.max_size;
  const std::vector<Point>& u = res.values;
  const std::size_t r = u.size();
  if (r == 0) {
    // Nothing to catch: every one-point set is a trap set.
    if (options.max_size >= 1) {
      res.answer = TrapSetAnswer::found;
      res.points = {Point()};
      res.frames = {TrapFrame{Point(), Point(1), false}};
      res.sizes_searched = {1};
    }
    return res;
  }
  if (!open_half_plane_direction(u)) {
    res.answer = TrapSetAnswer::none_any_size;
    return res;
  }
  res.answer = TrapSetAnswer::none_up_to_size;
  for (std::size_t size = r + 1; size <= options.max_size; ++size) {
    Searcher s(u, size, options.interrupt, res.nodes);
    bool found = false;
    try {
      found = s.run();
    } catch (const Searcher::Stop&) {
      res.interrupted = true;
      return res;
    }
    res.sizes_searched.push_back(size);
    if (!found) continue;
    // Back from the normalised frame: multiply by u_0, so that the robot at
    // 0 has the identity frame.  The frame at x_i sends u_0 to x_j0, so its
    // normalised z is (x_j0 - x_i) / sigma(u_0); times u_0 here.
    const std::vector<Point> x = s.points();
    for (const Point& p : x) res.points.push_back(u[0] * p);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool m = s.mirror(i);
      const Point d = x[s.j0(i)] - x[i];
      res.frames.push_back(TrapFrame{res.points[i], u[0] * d / (m ? conj(u[0]) : u[0]), m});
    }
    const std::string bad = check_trap_set(u, res.points, res.frames);
    if (!bad.empty()) throw std::logic_error("find_trap_set: the set found is no trap set: " + bad);
    res.answer = TrapSetAnswer::found;
    return res;
  }
  return res;
}

std::string check_trap_set(const std::vector<Point>& values, const std::vector<Point>& points,
                           const std::vector<TrapFrame>& frames) {
  if (points.empty()) return "the set is empty";
  if (frames.size() != points.size()) {
    return std::to_string(points.size()) + " points but " + std::to_string(frames.size()) + " frames";
  }
  std::unordered_set<Point, PointHash> set;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!set.insert(points[k]).second) return "point " + std::to_string(k) + " (" + format_point(points[k]) + ") is repeated";
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const TrapFrame& f = frames[k];
    const std::string at = "frame " + std::to_string(k);
    if (f.point != points[k]) {
      return at + " is at " + format_point(f.point) + ", not at point " + format_point(points[k]);
    }
    if (f.z.is_zero()) return at + " (at " + format_point(f.point) + ") has z = 0";
    for (const Point& u : values) {
      const Point image = f.point + f.z * (f.mirror ? conj(u) : u);
      if (set.count(image) == 0) {
        return at + " (at " + format_point(f.point) + ") sends " + format_point(u) + " to " + format_point(image) +
               ", which is not in the set";
      }
    }
  }
  return {};
}

Json trap_set_json(const TrapSetResult& r, double seconds) {
  Json j;
  j["found"] = r.found();
  j["answer"] = r.answer == TrapSetAnswer::found           ? "found"
                : r.answer == TrapSetAnswer::none_any_size ? "none-any-size"
                                                           : "none-up-to-size";
  j["proof"] = r.answer == TrapSetAnswer::none_any_size ? "half-plane" : "search";
  Json values = Json::array();
  for (const Point& u : r.values) values.push_back(to_json(u));
  j["values"] = values;
  j["max_size"] = r.max_size;
  Json points = Json::array();
  for (const Point& p : r.points) points.push_back(to_json(p));
  j["points"] = points;
  Json frames = Json::array();
  for (const TrapFrame& f : r.frames) {
    frames.push_back(Json{{"point", to_json(f.point)}, {"z", to_json(f.z)}, {"mirror", f.mirror}});
  }
  j["frames"] = frames;
  j["sizes_searched"] = r.sizes_searched;
  j["nodes"] = r.nodes;
  j["interrupted"] = r.interrupted;
  j["seconds"] = seconds;
  return j;
}

}  // namespace ascat
