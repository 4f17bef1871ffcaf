// The sequences of a sweep: periodic values, family files, the seeded
// random generator and the structured family.
#include "engine/conjecture/sequence_families.hpp"

#include "../../support/input_error.hpp"
#include "../../support/subprocess.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <set>

namespace ascat {
namespace {

template <class F>
void expect_input_error(F f, const std::string& needle) {
  const std::string m = test::input_error(f);
  EXPECT_NE(m.find(needle), std::string::npos) << m;
}

TEST(SequenceFamilies, PeriodicValuesAreDistinctInOrder) {
  const std::vector<Point> v = periodic_u_values("periodic:1,0;0,1;1,0;2,2");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], Point(1));
  EXPECT_EQ(v[1], Point(Rational(0), Rational(1)));
  EXPECT_EQ(v[2], Point(Rational(2), Rational(2)));
  EXPECT_EQ(periodic_u_values("alternating").size(), 2u);
  EXPECT_EQ(periodic_u_spelling(v), "periodic:1,0;0,1;2,2");
  EXPECT_THROW(periodic_u_values("circle"), InputError);
  EXPECT_THROW(periodic_u_values("periodic:1,0;x"), InputError);
}

TEST(SequenceFamilies, AFamilyFileSkipsCommentsAndNamesTheBadLine) {
  const std::string f = testing::temp_path("family.txt");
  testing::spill(f, "# comment\n  alternating  \n\nperiodic:1,0;2,0\n");
  const std::vector<USequenceSpec> family = read_u_family(f);
  ASSERT_EQ(family.size(), 2u);
  EXPECT_EQ(family[0].spec, "alternating");
  EXPECT_EQ(family[0].source, "file:2");
  EXPECT_EQ(family[1].source, "file:4");
  testing::spill(f, "alternating\ncircle\n");
  expect_input_error([&] { read_u_family(f); }, "line 2");
  testing::spill(f, "# nothing\n");
  expect_input_error([&] { read_u_family(f); }, "no u sequence");
  expect_input_error([&] { read_u_family(testing::temp_path("missing.txt")); }, "missing.txt");
}

TEST(SequenceFamilies, RandomSequencesAreSmallDistinctAndSeeded) {
  const std::vector<USequenceSpec> a = random_u_family(300, 7), b = random_u_family(300, 7), c = random_u_family(300, 8);
  ASSERT_EQ(a.size(), 300u);
  std::size_t same = 0;
  std::set<std::size_t> sizes;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].spec, b[i].spec);
    same += a[i].spec == c[i].spec;
    EXPECT_EQ(a[i].source, "random");
    const std::vector<Point> v = periodic_u_values(a[i].spec);
    sizes.insert(v.size());
    for (const Point& p : v) {
      EXPECT_FALSE(p.is_zero()) << a[i].spec;
      for (const Rational* x : {&p.x, &p.y}) {
        EXPECT_LE(abs(*x), 4) << a[i].spec;
        EXPECT_LE(x->get_den(), 3) << a[i].spec;
      }
    }
  }
  EXPECT_LT(same, 10u);
  EXPECT_EQ(sizes, (std::set<std::size_t>{2, 3, 4, 5}));
}

TEST(SequenceFamilies, TheStructuredFamilyHasEveryKindOnce) {
  const std::vector<USequenceSpec> s = structured_u_family();
  EXPECT_GT(s.size(), 100u);
  std::set<std::string> specs, kinds;
  for (const USequenceSpec& u : s) {
    EXPECT_TRUE(specs.insert(u.spec).second) << u.spec << " twice";
    ASSERT_EQ(u.source.rfind("structured:", 0), 0u) << u.source;
    kinds.insert(u.source.substr(11));
    EXPECT_NO_THROW(periodic_u_values(u.spec)) << u.spec;
  }
  for (const char* k : {"paper", "collinear", "collinear-opposite", "right-angle", "equal-lengths", "circle-prefix",
                        "square", "square-part", "around-origin", "half-plane", "lattice"}) {
    EXPECT_TRUE(kinds.count(k)) << k;
  }
  EXPECT_EQ(s.front().spec, "periodic:1,0;0,1");  // the paper's example first
}

}  // namespace
}  // namespace ascat
