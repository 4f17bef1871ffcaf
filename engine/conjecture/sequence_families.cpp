#include "engine/conjecture/sequence_families.hpp"

#include "algorithms/u_sequence.hpp"
#include "engine/io/file_io.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"
#include "schedulers/rng.hpp"

#include <algorithm>
#include <sstream>

namespace ascat {

std::vector<Point> periodic_u_values(const std::string& spec) {
  const std::unique_ptr<USequence> u = make_u_sequence(spec);
  const std::optional<std::size_t> r = u->period();
  if (!r) throw InputError("u sequence '" + excerpt(spec) + "' is not periodic (expected alternating or periodic:x,y;...)");
  std::vector<Point> values;
  for (std::size_t i = 0; i < *r; ++i) {
    Point p = u->at(i);
    if (std::find(values.begin(), values.end(), p) == values.end()) values.push_back(std::move(p));
  }
  return values;
}

std::string periodic_u_spelling(const std::vector<Point>& values) {
  std::string s = "periodic:";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ";" : "") + format_point(values[i]);
  return s;
}

std::vector<USequenceSpec> read_u_family(const std::string& path) {
  const std::string what = "--family '" + path + "'";
  const std::string text = read_input_file(path, "--family file");
  std::vector<USequenceSpec> family;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::size_t last = line.find_last_not_of(" \t\r");
    const std::string spec = line.substr(first, last - first + 1);
    try {
      periodic_u_values(spec);
    } catch (const InputError& e) {
      throw InputError(what + ": line " + std::to_string(number) + ": " + e.what());
    }
    family.push_back({spec, "file:" + std::to_string(number)});
  }
  if (family.empty()) throw InputError(what + ": no u sequence in the file");
  return family;
}

std::vector<USequenceSpec> random_u_family(std::size_t count, std::uint64_t seed) {
  Rng rng(seed);
  // Each draw uses the generator's own integers only (no floating point),
  // so the sequences are the same on every machine.
  const auto coordinate = [&rng] {
    const long n = static_cast<long>(rng.uniform(9)) - 4;
    const long d = static_cast<long>(rng.uniform(3)) + 1;
    Rational q(n, d);
    q.canonicalize();  // 2/2 and 1 must compare equal
    return q;
  };
  std::vector<USequenceSpec> family;
  family.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t r = 2 + rng.uniform(4);
    std::vector<Point> values;
    while (values.size() < r) {
      Point p(coordinate(), coordinate());
      if (p.is_zero() || std::find(values.begin(), values.end(), p) != values.end()) continue;
      values.push_back(std::move(p));
    }
    family.push_back({periodic_u_spelling(values), "random"});
  }
  return family;
}

namespace {

Point pt(long x, long y, long d = 1) {
  Point p(Rational(x, d), Rational(y, d));
  p.x.canonicalize();
  p.y.canonicalize();
  return p;
}
Point q(const char* x, const char* y) { return {parse_rational(x), parse_rational(y)}; }

/// Collects the structured sequences; a set already listed (same values
/// in the same order) is not listed twice.
class Family {
public:
  void add(const std::string& kind, const std::vector<Point>& values) {
    const std::string s = periodic_u_spelling(values);
    for (const USequenceSpec& f : family_) {
      if (f.spec == s) return;
    }
    family_.push_back({s, "structured:" + kind});
  }
  /// The values and their reverse order (the order changes the
  /// probabilities Algorithm 1 gives them, not the trap sets).
  void add_both_orders(const std::string& kind, std::vector<Point> values) {
    add(kind, values);
    std::reverse(values.begin(), values.end());
    add(kind, values);
  }
  std::vector<USequenceSpec> take() { return std::move(family_); }

private:
  std::vector<USequenceSpec> family_;
};

void collinear(Family& f) {
  const std::vector<Point> directions = {pt(1, 0), pt(1, 1), pt(2, 1)};
  const std::vector<std::vector<Rational>> multipliers = {
      {1, 2}, {1, 3}, {1, Rational(1, 2)}, {2, 3}, {1, 2, 3}, {1, 2, 4}, {1, 2, 3, 4}, {1, 3, Rational(1, 2), 5}};
  const std::vector<std::vector<Rational>> opposite = {{1, -1}, {1, -2}, {2, -1}, {1, -1, 2}, {1, 2, -1, -2},
                                                       {1, -3, 2}, {1, -1, 2, -2, 3}};
  for (const Point& a : directions) {
    for (const auto& m : multipliers) {
      std::vector<Point> v;
      for (const Rational& k : m) v.push_back(k * a);
      f.add_both_orders("collinear", v);
    }
    for (const auto& m : opposite) {
      std::vector<Point> v;
      for (const Rational& k : m) v.push_back(k * a);
      f.add_both_orders("collinear-opposite", v);
    }
  }
}

void right_angles(Family& f) {
  const Point i = pt(0, 1);
  const std::vector<Point> bases = {pt(1, 0), pt(1, 1), pt(2, 1), pt(3, 4), q("1/2", "1")};
  const std::vector<Rational> lengths = {1, 2, 3, Rational(1, 2), Rational(2, 3), -1, -2};
  for (const Point& a : bases) {
    for (const Rational& k : lengths) f.add_both_orders("right-angle", {a, k * (i * a)});
  }
  // Three values with two right angles: a, i a, -a (a half-plane's edge)
  // and a, i a, a + i a (a corner and the far vertex of its square).
  for (const Point& a : {pt(1, 0), pt(2, 1)}) {
    f.add("right-angle", {a, i * a, -a});
    f.add("right-angle", {a, i * a, a + i * a});
    f.add("right-angle", {a, 2 * (i * a), a + 2 * (i * a)});
  }
}

void equal_lengths(Family& f) {
  // Rational points of the unit circle (Pythagorean triples).
  const std::vector<Point> circle = {pt(0, 1),           q("3/5", "4/5"),  q("4/5", "3/5"),   q("-3/5", "4/5"),
                                     q("-4/5", "3/5"),   q("5/13", "12/13"), q("12/13", "5/13"), q("8/17", "15/17"),
                                     q("-5/13", "12/13"), q("0", "-1"),      q("-4/5", "-3/5"),  q("3/5", "-4/5")};
  const Point one = pt(1, 0);
  for (const Point& c : circle) f.add_both_orders("equal-lengths", {one, c});
  for (const Rational& radius : {Rational(1), Rational(2), Rational(5)}) {
    f.add("equal-lengths", {radius * one, radius * circle[1], radius * circle[0]});
    f.add("equal-lengths", {radius * one, radius * circle[2], radius * circle[1]});
    f.add("equal-lengths", {radius * circle[2], radius * circle[4], radius * circle[0]});
    f.add("equal-lengths", {radius * one, radius * circle[3], radius * circle[9]});
    f.add("equal-lengths", {radius * one, radius * circle[1], radius * circle[3], radius * circle[10]});
  }
  // Prefixes of Algorithm 1's own `circle` sequence, as periodic sequences.
  const std::unique_ptr<USequence> u = make_u_sequence("circle");
  for (std::size_t r = 2; r <= 5; ++r) {
    std::vector<Point> v;
    for (std::size_t k = 0; k < r; ++k) v.push_back(u->at(k));
    f.add("circle-prefix", v);
  }
}

void squares(Family& f) {
  // The squares are the only regular polygons with rational vertices.
  const std::vector<std::vector<Point>> whole = {
      {pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)}, {pt(1, 1), pt(-1, 1), pt(-1, -1), pt(1, -1)},
      {pt(1, 0), pt(2, 0), pt(2, 1), pt(1, 1)},   {pt(0, 1), pt(1, 1), pt(1, 2), pt(0, 2)},
      {pt(1, 2), pt(3, 1), pt(4, 3), pt(2, 4)},   {pt(2, 0), pt(3, 1), pt(2, 2), pt(1, 1)}};
  for (const auto& s : whole) {
    f.add("square", s);
    for (std::size_t skip = 0; skip < 4; ++skip) {
      std::vector<Point> three;
      for (std::size_t k = 0; k < 4; ++k) {
        if (k != skip) three.push_back(s[k]);
      }
      f.add("square-part", three);
    }
    f.add("square-part", {s[0], s[2]});
    f.add("square-part", {s[0], s[1]});
  }
}

void around_origin(Family& f) {
  const std::vector<std::vector<Point>> sets = {
      {pt(1, 0), pt(0, 1), pt(-1, -1)},  {pt(1, 0), pt(-1, 1), pt(-1, -1)},  {pt(2, 1), pt(-1, 2), pt(-1, -3)},
      {pt(1, 0), pt(-1, 2), pt(-1, -2)}, {pt(3, 0), pt(-1, 1), pt(-1, -1)},  {pt(1, 1), pt(-2, 1), pt(1, -2)},
      {pt(1, 0), pt(-1, 1, 2), pt(0, -1)}, {pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1), pt(1, 1)},
      {pt(2, 0), pt(0, 1), pt(-2, 1), pt(-1, -1)}, {pt(1, 0), pt(1, 1), pt(-1, 1), pt(-1, -1), pt(1, -1)}};
  for (const auto& s : sets) f.add("around-origin", s);
}

void half_plane(Family& f) {
  const std::vector<std::vector<Point>> sets = {
      {pt(1, 0), pt(0, 1), pt(-1, 1)},       {pt(1, 1), pt(-1, 1), pt(0, 2)},   {pt(2, 1), pt(1, 2), pt(-1, 1)},
      {pt(1, 0), pt(1, 1), pt(0, 1), pt(-1, 1)}, {pt(1, 0), pt(2, 1), pt(1, 2), pt(0, 1), pt(-1, 2)},
      {pt(1, 0), pt(-1, 1)},                  {pt(1, 0), pt(-2, 1)},             {pt(1, 0), pt(-1, 0), pt(0, 1)},
      {pt(3, 1), pt(-3, 1), pt(0, 1)},        {pt(1, 0), pt(1, 2), pt(1, -2)},   {pt(2, 0), pt(1, 1), pt(1, -1)},
      {pt(1, 0), pt(1, 1), pt(1, -1), pt(2, 0)}};
  for (const auto& s : sets) f.add("half-plane", s);
}

void lattice(Family& f) {
  const std::vector<std::vector<Point>> sets = {
      {pt(1, 0), pt(1, 1)}, {pt(1, 0), pt(2, 1)}, {pt(1, 0), pt(1, 2)},       {pt(2, 0), pt(1, 1)},
      {pt(1, 0), pt(1, 1, 2)}, {pt(1, 0), pt(1, 2, 2)}, {pt(1, 0), pt(3, 1)}, {pt(1, 0), pt(0, 1), pt(1, 1)},
      {pt(1, 0), pt(2, 0), pt(1, 1)}, {pt(1, 0), pt(1, 1), pt(2, 1)}, {pt(1, 0), pt(2, 1), pt(1, 2)}};
  for (const auto& s : sets) f.add_both_orders("lattice", s);
}

}  // namespace

std::vector<USequenceSpec> structured_u_family() {
  Family f;
  f.add("paper", {pt(1, 0), pt(0, 1)});
  collinear(f);
  right_angles(f);
  equal_lengths(f);
  squares(f);
  around_origin(f);
  half_plane(f);
  lattice(f);
  return f.take();
}

}  // namespace ascat
