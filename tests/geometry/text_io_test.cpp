// Text spelling of exact values (docs/certificates.md): the strict grammar p, p/q, -p/q
// and x,y.
#include "geometry/text_io.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <string>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;


TEST(ParseRational, AcceptsTheGrammar) {
  EXPECT_EQ(parse_rational("0"), q(0));
  EXPECT_EQ(parse_rational("7"), q(7));
  EXPECT_EQ(parse_rational("-7"), q(-7));
  EXPECT_EQ(parse_rational("3/4"), q(3, 4));
  EXPECT_EQ(parse_rational("-3/4"), q(-3, 4));
  EXPECT_EQ(parse_rational("007"), q(7));
}

TEST(ParseRational, ReducesTheResult) {
  const Rational r = parse_rational("6/8");
  EXPECT_EQ(r.get_num(), 3);
  EXPECT_EQ(r.get_den(), 4);
  const Rational s = parse_rational("-10/5");
  EXPECT_EQ(s.get_num(), -2);
  EXPECT_EQ(s.get_den(), 1);
}

TEST(ParseRational, BigNumbers) {
  const Rational r = parse_rational("123456789012345678901234567891/7");
  EXPECT_EQ(r.get_num(), mpz_class("123456789012345678901234567891"));
  EXPECT_EQ(r.get_den(), 7);
}

void expect_rejected(const std::string& text) {
  try {
    parse_rational(text);
    ADD_FAILURE() << "accepted '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + text + "'"), std::string::npos)
        << "message does not name the input: " << e.what();
  }
}

TEST(ParseRational, RejectsMalformedInputNamingIt) {
  for (const char* t : {"", "1/0", "-3/0", "a", "1/2/3", "+1", " 1", "1 ", "1,2,3", "-", "/2", "2/", "1/-2",
                        "--1", "0x10", "1.5", "1e3"}) {
    expect_rejected(t);
  }
}

TEST(ParseRational, ZeroDenominatorMessage) {
  try {
    parse_rational("1/0");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero denominator"), std::string::npos) << e.what();
  }
}

TEST(ParsePoint, AcceptsAndRejects) {
  EXPECT_EQ(parse_point("1,2"), Point(q(1), q(2)));
  EXPECT_EQ(parse_point("-1/2,3/4"), Point(q(-1, 2), q(3, 4)));
  EXPECT_EQ(parse_point("0,-5"), Point(q(0), q(-5)));
  for (const char* t : {"", "1", "1,2,3", "1;2", ",2", "1,", "a,1", "1,x", "1, 2", "1/0,1"}) {
    try {
      parse_point(t);
      ADD_FAILURE() << "accepted '" << t << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + std::string(t) + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(FormatRational, LowestTerms) {
  EXPECT_EQ(format_rational(q(0)), "0");
  EXPECT_EQ(format_rational(q(5)), "5");
  EXPECT_EQ(format_rational(q(-5)), "-5");
  EXPECT_EQ(format_rational(q(2, 4)), "1/2");
  EXPECT_EQ(format_rational(q(-6, 9)), "-2/3");
  // A non-canonical value is printed reduced.
  Rational raw;
  mpq_set_si(raw.get_mpq_t(), 4, 8);
  EXPECT_EQ(format_rational(raw), "1/2");
}

TEST(FormatPoint, Spelling) {
  EXPECT_EQ(format_point(Point(q(1, 3), q(-2))), "1/3,-2");
  EXPECT_EQ(format_point(Point{}), "0,0");
}

TEST(TextIo, RoundTrips) {
  for (const char* t : {"0", "1", "-1", "1/2", "-355/113", "98765432109876543211/3"}) {
    EXPECT_EQ(format_rational(parse_rational(t)), t);
  }
  for (const char* t : {"0,0", "1/2,-1/3", "-7,22/7"}) EXPECT_EQ(format_point(parse_point(t)), t);
  const Rational r = q(-12345, 678);
  EXPECT_EQ(parse_rational(format_rational(r)), r);
  const Point p(q(3, 7), q(-9, 11));
  EXPECT_EQ(parse_point(format_point(p)), p);
}

TEST(TextIo, ToDouble) {
  EXPECT_DOUBLE_EQ(to_double(q(1, 4)), 0.25);
  EXPECT_DOUBLE_EQ(to_double(q(-3, 2)), -1.5);
}


TEST(Excerpt, ShortTextIsKeptLongTextIsCut) {
  EXPECT_EQ(excerpt("1/2"), "1/2");
  EXPECT_EQ(excerpt(std::string(40, 'x')), std::string(40, 'x'));
  EXPECT_EQ(excerpt(std::string(41, 'x')), std::string(40, 'x') + "\u2026(41 chars)");
  EXPECT_EQ(excerpt(std::string(100000, '7'), 10), "7777777777\u2026(100000 chars)");
  EXPECT_EQ(excerpt("a\nb\tc"), "a?b?c");  // one line
  // A UTF-8 character is never cut in the middle: 'é' is two bytes.
  std::string accents;
  for (int i = 0; i < 30; ++i) accents += "\u00e9";
  const std::string cut = excerpt(accents, 5);
  EXPECT_EQ(cut, "\u00e9\u00e9\u2026(60 chars)");
}

TEST(ParseRational, LongInputIsEchoedCut) {
  const std::string digits(100000, '5');
  for (const std::string& bad : {digits + "x", digits + "/0", "x" + digits}) {
    try {
      parse_rational(bad);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_LT(m.size(), 120u) << m.substr(0, 200);
      EXPECT_NE(m.find("\u2026(" + std::to_string(bad.size()) + " chars)"), std::string::npos) << m;
    }
  }
  try {
    parse_point(digits + ";1");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 120u);
    EXPECT_NE(std::string(e.what()).find("malformed point '5555"), std::string::npos) << e.what();
  }
  // A long valid value is read whole.
  EXPECT_EQ(parse_rational(digits + "/5").get_den(), 1);
}

}  // namespace
}  // namespace ascat
