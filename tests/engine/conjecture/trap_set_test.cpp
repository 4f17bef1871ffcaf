// The complete trap-set search (engine/conjecture/trap_set.hpp): the sets
// of hand-checked sequences, the half-plane proof, the checker against
// mutated sets, an independent brute force that must agree on the fewest
// points, determinism and the interrupt.
#include <gtest/gtest.h>

#include "engine/conjecture/trap_set.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>
#include <atomic>
#include <random>
#include <set>
#include <stdexcept>

namespace ascat {
namespace {

Point P(const char* s) { return parse_point(s); }

std::vector<Point> pts(std::initializer_list<const char*> l) {
  std::vector<Point> v;
  for (const char* s : l) v.push_back(P(s));
  return v;
}

std::set<Point> as_set(const std::vector<Point>& v) { return {v.begin(), v.end()}; }

/// find_trap_set(), with the checker run once more on what it found.
TrapSetResult find(const std::vector<Point>& u, std::size_t max_size = 6) {
  TrapSetOptions o;
  o.max_size = max_size;
  TrapSetResult r = find_trap_set(u, o);
  if (r.found()) {
    EXPECT_EQ(check_trap_set(u, r.points, r.frames), "");
  } else {
    EXPECT_TRUE(r.points.empty());
    EXPECT_TRUE(r.frames.empty());
  }
  EXPECT_EQ(r.max_size, max_size);
  EXPECT_FALSE(r.interrupted);
  return r;
}

const TrapFrame& frame_at(const TrapSetResult& r, const char* p) {
  for (const TrapFrame& f : r.frames) {
    if (f.point == P(p)) return f;
  }
  throw std::logic_error(std::string("no frame at ") + p);
}

TEST(TrapSet, AlternatingGivesTheUnitSquare) {
  const TrapSetResult r = find(pts({"1,0", "0,1"}));
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.values, pts({"1,0", "0,1"}));
  EXPECT_EQ(as_set(r.points), as_set(pts({"0,0", "1,0", "0,1", "1,1"})));
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{3, 4}));
  // The first point is 0,0 with the identity frame.
  EXPECT_EQ(r.points.front(), P("0,0"));
  EXPECT_EQ(r.frames.front().z, P("1,0"));
  EXPECT_FALSE(r.frames.front().mirror);
  for (std::size_t k = 0; k < r.points.size(); ++k) EXPECT_EQ(r.frames[k].point, r.points[k]);
}

TEST(TrapSet, ValuesAroundTheOriginHaveNoTrapSetOfAnySize) {
  const TrapSetResult r = find(pts({"1,0", "0,1", "-1,-1"}));
  EXPECT_EQ(r.answer, TrapSetAnswer::none_any_size);
  EXPECT_TRUE(r.sizes_searched.empty());
  EXPECT_EQ(r.nodes, 0u);
  EXPECT_FALSE(open_half_plane_direction(r.values).has_value());
}

TEST(TrapSet, OppositeValuesHaveNoTrapSetOfAnySize) {
  // (1,0) and (-1,0) lie in a closed half-plane but in no open one.
  EXPECT_EQ(find(pts({"1,0", "-1,0"})).answer, TrapSetAnswer::none_any_size);
  EXPECT_EQ(find(pts({"2,1", "-4,-2", "0,5"})).answer, TrapSetAnswer::none_any_size);
}

// u = (1,0), (0,2).  By hand: C = {0, 1, 2i, 1+2i}.  From 0 the identity
// frame.  From 1 the other points are at -1, 2i - 1, 2i; a direct z needs
// z and 2iz among them, which fails for each z; mirrored, the images are z
// and -2iz: z = -1 gives -1 and 2i, so 1 -> 0 and 1 + 2i.  From 2i,
// mirrored z = 1: 2i + 1 and 2i - 2i = 0.  From 1+2i, direct z = -1: 2i and
// 1 + 2i - 2i = 1.  No 3-point set: from 1 the images would be 0 and 2i, at
// -1 and -1 + 2i, and neither z = -1 nor z = -1 + 2i sends 2i there (up to
// conjugation).
TEST(TrapSet, ARightAnglePairGivesARectangleWithMirroredFrames) {
  const TrapSetResult r = find(pts({"1,0", "0,2"}));
  ASSERT_TRUE(r.found());
  EXPECT_EQ(as_set(r.points), as_set(pts({"0,0", "1,0", "0,2", "1,2"})));
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{3, 4}));
  EXPECT_TRUE(frame_at(r, "1,0").mirror);
  EXPECT_EQ(frame_at(r, "1,0").z, P("-1,0"));
  EXPECT_TRUE(frame_at(r, "0,2").mirror);
  EXPECT_EQ(frame_at(r, "0,2").z, P("1,0"));
  EXPECT_FALSE(frame_at(r, "1,2").mirror);
  EXPECT_EQ(frame_at(r, "1,2").z, P("-1,0"));
}

// u = (1,0), (1,1).  The search's first 4-point set is the parallelogram
// {0, 1, 1+i, -i}: from 1, direct z = -1 gives 0 and -i; from 1+i,
// mirrored z = -i gives 1 and 1+i - i(1-i) = 0; from -i, mirrored z = i
// gives 1 and -i + i(1-i) = 1+i.  The unit square is a trap set too (the
// checker accepts the frames below); no 3-point set exists (it would be a
// triangle whose three angles all equal the 45 degrees between the values).
TEST(TrapSet, ADiagonalPairHasFourPointSetsTheSquareAmongThem) {
  const std::vector<Point> u = pts({"1,0", "1,1"});
  const TrapSetResult r = find(u);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(as_set(r.points), as_set(pts({"0,0", "1,0", "1,1", "0,-1"})));
  const std::vector<Point> square = pts({"0,0", "1,0", "1,1", "0,1"});
  const std::vector<TrapFrame> frames = {{P("0,0"), P("1,0"), false},
                                         {P("1,0"), P("0,1"), false},  // 1 + i, 1 + i(1+i) = i
                                         {P("1,1"), P("-1,0"), false},  // i, 0
                                         {P("0,1"), P("0,-1"), false}};  // 1, i - i(1+i) = 1
  EXPECT_EQ(check_trap_set(u, square, frames), "");
}

TEST(TrapSet, ObtusePairsNeedMoreThanSixPoints) {
  // 135 degrees between the values: every vertex of the hull of a trap set
  // has an interior angle of at least 135 degrees, so the hull has at least
  // 8 vertices (docs/conjecture.md); the search agrees up to 6.
  const TrapSetResult r = find(pts({"1,0", "-1,1"}));
  EXPECT_EQ(r.answer, TrapSetAnswer::none_up_to_size);
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_GT(r.nodes, 0u);
}

TEST(TrapSet, APairInAHalfPlaneWithNoTrapSetOfAtMostSixPoints) {
  // (1,0), (2,2): 45 degrees apart, so the angle bound says nothing; the
  // search proves that no set of at most 6 points exists ((1,0), (1,1) has
  // one of 4).
  const TrapSetResult r = find(pts({"1,0", "2,2"}));
  EXPECT_EQ(r.answer, TrapSetAnswer::none_up_to_size);
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_TRUE(open_half_plane_direction(r.values).has_value());
}

TEST(TrapSet, SixPointSets) {
  // Smallest sets of 6 points (none of 3, 4 or 5): hand-checkable ones.
  // (1,0), (3,0): the integers -2 .. 3; from c <= 0, z = 1 gives c + 1 and
  // c + 3; from c >= 1, z = -1 gives c - 1 and c - 3.
  const TrapSetResult a = find(pts({"1,0", "3,0"}));
  ASSERT_TRUE(a.found());
  EXPECT_EQ(as_set(a.points), as_set(pts({"-2,0", "-1,0", "0,0", "1,0", "2,0", "3,0"})));
  EXPECT_EQ(a.sizes_searched, (std::vector<std::size_t>{3, 4, 5, 6}));
  const TrapSetResult b = find(pts({"1,0", "2,1"}));
  ASSERT_TRUE(b.found());
  EXPECT_EQ(b.points.size(), 6u);
}

TEST(TrapSet, OneValueGivesTwoPoints) {
  const TrapSetResult r = find(pts({"2,3"}));
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.points, pts({"0,0", "2,3"}));
  EXPECT_EQ(r.sizes_searched, (std::vector<std::size_t>{2}));
}

TEST(TrapSet, ZeroValuesAreDroppedAndRepeatedValuesMerged) {
  const std::vector<Point> u = pts({"1,0", "0,0", "0,1", "1,0", "0,1"});
  EXPECT_EQ(trap_set_values(u), pts({"1,0", "0,1"}));
  const TrapSetResult r = find(u);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.values, pts({"1,0", "0,1"}));
  EXPECT_EQ(as_set(r.points), as_set(pts({"0,0", "1,0", "0,1", "1,1"})));
  // Only zero values: any one point is a trap set.
  const TrapSetResult z = find(pts({"0,0"}));
  ASSERT_TRUE(z.found());
  EXPECT_EQ(z.points, pts({"0,0"}));
  EXPECT_TRUE(z.values.empty());
}

TEST(TrapSet, AMaxSizeBelowTheFewestPossibleSearchesNothing) {
  const TrapSetResult r = find(pts({"1,0", "0,1", "1,1"}), 3);
  EXPECT_EQ(r.answer, TrapSetAnswer::none_up_to_size);
  EXPECT_TRUE(r.sizes_searched.empty());
  TrapSetOptions o;
  o.max_size = kMaxTrapSetSize + 1;
  EXPECT_THROW(find_trap_set(pts({"1,0"}), o), std::invalid_argument);
}

// The checker.
TEST(TrapSetCheck, RejectsMutatedSets) {
  const std::vector<Point> u = pts({"1,0", "0,1"});
  const TrapSetResult r = find(u);
  ASSERT_TRUE(r.found());
  ASSERT_EQ(check_trap_set(u, r.points, r.frames), "");

  std::vector<Point> points = r.points;
  std::vector<TrapFrame> frames = r.frames;
  points[2] = P("5,5");  // a wrong point (its frame still says 0,1)
  EXPECT_NE(check_trap_set(u, points, frames), "");
  frames[2].point = P("5,5");  // the frame follows: now the images miss
  EXPECT_NE(check_trap_set(u, points, frames), "");

  frames = r.frames;
  frames[1].z = frames[1].z + P("1,0");  // a wrong frame
  EXPECT_NE(check_trap_set(u, r.points, frames), "");
  frames = r.frames;
  frames[1].mirror = !frames[1].mirror;  // the wrong orientation
  EXPECT_NE(check_trap_set(u, r.points, frames), "");
  frames = r.frames;
  frames[3].z = Point();  // z = 0 would send every value onto the point itself
  EXPECT_NE(check_trap_set(u, r.points, frames).find("z = 0"), std::string::npos);

  points = r.points;
  points.push_back(points[1]);  // a repeated point
  frames = r.frames;
  frames.push_back(frames[1]);
  EXPECT_NE(check_trap_set(u, points, frames).find("repeated"), std::string::npos);

  frames = r.frames;
  frames.pop_back();
  EXPECT_NE(check_trap_set(u, r.points, frames), "");
  EXPECT_NE(check_trap_set(u, {}, {}), "");
  // A value the set does not catch (the square also catches the diagonal 1,1).
  EXPECT_EQ(check_trap_set(pts({"1,0", "0,1", "1,1"}), r.points, r.frames), "");
  EXPECT_NE(check_trap_set(pts({"1,0", "0,1", "2,0"}), r.points, r.frames).find("not in the set"), std::string::npos);
  // Zero and repeated values ask nothing more.
  EXPECT_EQ(check_trap_set(pts({"1,0", "0,0", "0,1", "0,1"}), r.points, r.frames), "");
}

// An independent decision of "a trap set of exactly K points exists", for
// small K: every labelling of K points (x_0 = 0 sending u_t to label t + 1
// directly, the normalisation), every orientation and injective image map
// at every other point, the linear equations in reduced row echelon form
// over Q(i), coincidences tested only at the end.  No first-occurrence
// labelling, no scale rule, no shared code with the search.
class BruteForce {
public:
  static bool exact(const std::vector<Point>& u, std::size_t k) {
    BruteForce b(u, k);
    return b.point(1, System{b.m_, {}, {}});
  }

private:
  struct System {
    std::size_t m;                         // unknowns y_0 .. y_{m-1} (points r+1 .. K-1)
    std::vector<std::vector<Point>> rows;  // sum a_j y_j + a_m = 0
    std::vector<std::size_t> pivot;
    void reduce(std::vector<Point>& f) const {
      for (std::size_t q = 0; q < rows.size(); ++q) {
        const Point c = f[pivot[q]];
        if (c.is_zero()) continue;
        for (std::size_t j = 0; j <= m; ++j) f[j] -= c * rows[q][j];
      }
    }
    bool add(std::vector<Point> f) {
      reduce(f);
      std::size_t p = 0;
      while (p < m && f[p].is_zero()) ++p;
      if (p == m) return f[m].is_zero();
      const Point inv = Point(1) / f[p];
      for (Point& v : f) v = v * inv;
      for (auto& row : rows) {
        const Point c = row[p];
        if (c.is_zero()) continue;
        for (std::size_t j = 0; j <= m; ++j) row[j] -= c * f[j];
      }
      rows.push_back(f);
      pivot.push_back(p);
      return true;
    }
  };

  BruteForce(const std::vector<Point>& u, std::size_t k) : r_(u.size()), k_(k), m_(k - u.size() - 1) {
    for (const Point& v : u) {
      rho_[0].push_back(v / u[0]);
      rho_[1].push_back(conj(v / u[0]));
    }
  }

  std::vector<Point> form(std::size_t k) const {
    std::vector<Point> f(m_ + 1);
    if (k == 0) return f;
    if (k <= r_) f[m_] = rho_[0][k - 1];
    else f[k - r_ - 1] = Point(1);
    return f;
  }

  bool point(std::size_t i, const System& s) {
    if (i == k_) {
      for (std::size_t a = 0; a < k_; ++a) {
        for (std::size_t b = a + 1; b < k_; ++b) {
          std::vector<Point> f = form(a);
          const std::vector<Point> g = form(b);
          for (std::size_t j = 0; j <= m_; ++j) f[j] -= g[j];
          s.reduce(f);
          if (std::all_of(f.begin(), f.end(), [](const Point& v) { return v.is_zero(); })) return false;
        }
      }
      return true;
    }
    std::vector<std::size_t> image(r_);
    std::vector<bool> used(k_, false);
    used[i] = true;
    for (int mirror = 0; mirror < 2; ++mirror) {
      if (images(i, mirror, 0, image, used, s)) return true;
    }
    return false;
  }

  bool images(std::size_t i, int mirror, std::size_t t, std::vector<std::size_t>& image, std::vector<bool>& used,
              const System& s) {
    if (t == r_) {
      System n = s;
      const std::vector<Point> xi = form(i), xj = form(image[0]);
      for (std::size_t q = 1; q < r_; ++q) {
        std::vector<Point> f = form(image[q]);
        for (std::size_t j = 0; j <= m_; ++j) f[j] -= xi[j] + rho_[mirror][q] * (xj[j] - xi[j]);
        if (!n.add(f)) return false;
      }
      return point(i + 1, n);
    }
    for (std::size_t k = 0; k < k_; ++k) {
      if (used[k]) continue;
      used[k] = true;
      image[t] = k;
      const bool ok = images(i, mirror, t + 1, image, used, s);
      used[k] = false;
      if (ok) return true;
    }
    return false;
  }

  std::size_t r_, k_, m_;
  std::vector<Point> rho_[2];
};

Point random_point(std::mt19937_64& g, long p, long q) {
  const auto c = [&] {
    Rational x(static_cast<long>(g() % (2 * p + 1)) - p, static_cast<long>(1 + g() % q));
    x.canonicalize();
    return x;
  };
  Rational x = c();
  return {x, c()};
}

TEST(TrapSet, AgreesWithABruteForceOnTheFewestPoints) {
  std::mt19937_64 g(20240611);
  int found = 0, none = 0;
  const auto compare = [&](const std::vector<Point>& u, std::size_t max_size) {
    std::size_t fewest = 0;
    for (std::size_t k = u.size() + 1; k <= max_size && fewest == 0; ++k) {
      if (BruteForce::exact(u, k)) fewest = k;
    }
    const TrapSetResult r = find(u, max_size);
    std::string spelled;
    for (const Point& p : u) spelled += format_point(p) + " ";
    EXPECT_EQ(r.found() ? r.points.size() : 0, fewest) << spelled;
    (fewest == 0 ? none : found) += 1;
  };
  for (int n = 0; n < 40; ++n) {
    const std::size_t r = n < 30 ? 2 : 3;
    std::vector<Point> u;
    for (std::size_t t = 0; t < r; ++t) u.push_back(random_point(g, n % 2 == 0 ? 1 : 2, n % 3 == 0 ? 2 : 1));
    u = trap_set_values(u);
    if (u.size() < 2 || !open_half_plane_direction(u)) continue;
    compare(u, 5);
  }
  compare(pts({"1,0", "2,1"}), 6);  // the fewest is 6
  EXPECT_GT(found, 5);
  EXPECT_GT(none, 5);
}

TEST(TrapSet, EveryFoundSetPassesTheChecker) {
  std::mt19937_64 g(7);
  int found = 0;
  for (int n = 0; n < 60; ++n) {
    std::vector<Point> u;
    for (int t = 0; t < 2 + n % 2; ++t) u.push_back(random_point(g, 2, 1 + n % 2));
    const TrapSetResult r = find(u);  // re-checks
    found += r.found();
  }
  EXPECT_GT(found, 5);
}

TEST(TrapSet, IsDeterministic) {
  for (const auto& u : {pts({"1,0", "3,1"}), pts({"1,0", "2,2"}), pts({"1,0", "0,1", "1,1"})}) {
    Json a = trap_set_json(find(u), 1.0);
    Json b = trap_set_json(find(u), 2.0);
    a.erase("seconds");
    b.erase("seconds");
    EXPECT_EQ(a.dump(), b.dump());
  }
}

TEST(TrapSet, TheJsonObject) {
  const TrapSetResult r = find(pts({"1,0", "0,2"}));
  const Json j = trap_set_json(r, 0.5);
  EXPECT_EQ(j["found"], true);
  EXPECT_EQ(j["answer"], "found");
  EXPECT_EQ(j["proof"], "search");
  EXPECT_EQ(j["values"], (Json{"1,0", "0,2"}));
  EXPECT_EQ(j["max_size"], 6);
  EXPECT_EQ(j["points"].size(), 4u);
  EXPECT_EQ(j["points"][0], "0,0");
  EXPECT_EQ(j["frames"][0], (Json{{"point", "0,0"}, {"z", "1,0"}, {"mirror", false}}));
  EXPECT_EQ(j["sizes_searched"], (Json{3, 4}));
  EXPECT_EQ(j["nodes"], r.nodes);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["seconds"], 0.5);
  const Json h = trap_set_json(find(pts({"1,0", "-1,0"})), 0);
  EXPECT_EQ(h["found"], false);
  EXPECT_EQ(h["answer"], "none-any-size");
  EXPECT_EQ(h["proof"], "half-plane");
  EXPECT_EQ(trap_set_json(find(pts({"1,0", "2,2"})), 0)["answer"], "none-up-to-size");
}

TEST(TrapSet, AnInterruptStopsWithWhatIsProved) {
  const std::atomic<bool> stop{true};
  TrapSetOptions o;
  o.interrupt = &stop;
  const TrapSetResult r = find_trap_set(pts({"1,0", "2,2"}), o);  // about 20 000 nodes; polled every 4096
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.answer, TrapSetAnswer::none_up_to_size);
  EXPECT_TRUE(r.points.empty());
  EXPECT_LT(r.sizes_searched.size(), 4u);
  for (std::size_t k = 0; k < r.sizes_searched.size(); ++k) EXPECT_EQ(r.sizes_searched[k], 3 + k);
  EXPECT_EQ(trap_set_json(r, 0)["interrupted"], true);
}

// The half-plane test against Caratheodory: the nonzero values lie in an
// open half-plane through 0 iff 0 is not in their convex hull, i.e. in no
// segment or triangle of values.
bool origin_in_hull(const std::vector<Point>& u) {
  const Point o;
  for (std::size_t a = 0; a < u.size(); ++a) {
    for (std::size_t b = a + 1; b < u.size(); ++b) {
      if (sgn(cross(u[a], u[b])) == 0 && sgn(dot(u[a], u[b])) < 0) return true;
      for (std::size_t c = b + 1; c < u.size(); ++c) {
        const int s1 = sgn(cross(u[b] - u[a], o - u[a]));
        const int s2 = sgn(cross(u[c] - u[b], o - u[b]));
        const int s3 = sgn(cross(u[a] - u[c], o - u[c]));
        if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return true;
      }
    }
  }
  return false;
}

TEST(TrapSet, TheHalfPlaneTestIsExact) {
  EXPECT_TRUE(open_half_plane_direction(pts({"1,0", "0,1"})).has_value());
  EXPECT_FALSE(open_half_plane_direction(pts({"1,0", "-1,0"})).has_value());
  EXPECT_FALSE(open_half_plane_direction(pts({"1,0", "-1,1", "-1,-1"})).has_value());
  EXPECT_FALSE(open_half_plane_direction(pts({"1,0", "-1,1", "-1,-1/2"})).has_value());  // 0 inside the triangle
  EXPECT_TRUE(open_half_plane_direction(pts({"1,0", "-1,1", "-1,2"})).has_value());
  EXPECT_EQ(open_half_plane_direction(pts({"0,0"})), P("1,0"));
  std::mt19937_64 g(3);
  for (int n = 0; n < 3000; ++n) {
    std::vector<Point> u;
    for (std::size_t t = 0; t < 2 + static_cast<std::size_t>(n % 4); ++t) u.push_back(random_point(g, 2, 1));
    u = trap_set_values(u);
    if (u.empty()) continue;
    const std::optional<Point> w = open_half_plane_direction(u);
    EXPECT_EQ(w.has_value(), !origin_in_hull(u));
    if (w) {
      for (const Point& v : u) EXPECT_GT(sgn(dot(*w, v)), 0);
    }
  }
}

}  // namespace
}  // namespace ascat
