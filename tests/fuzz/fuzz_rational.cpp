// Fuzz harness: the text spelling of exact values (geometry/text_io.hpp),
// parse_rational and parse_point, and their JSON readers
// (rational_from_json, point_from_json).  Properties checked on every input:
//  - what parse_rational accepts is exactly the documented grammar
//    -?[0-9]+(/[0-9]+)? with a non-zero denominator;
//  - the value is right (q * den == ±num) and format_rational(q) is
//    canonical: it parses back to q, formats to itself, is never longer;
//  - parse_point accepts exactly "x,y" of two rationals, with the same values;
//  - the JSON readers agree with the text parsers.
#include "engine/io/json_io.hpp"
#include "geometry/text_io.hpp"
#include "tests/fuzz/harness.hpp"

#include <optional>

using namespace ascat;

namespace {

bool digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

/// The grammar, written independently of the parser: {negative, num, den}.
struct Spelling {
  bool negative = false;
  std::string num, den = "1";
};
std::optional<Spelling> spelling(const std::string& s) {
  Spelling r;
  std::string body = s;
  if (!body.empty() && body[0] == '-') {
    r.negative = true;
    body.erase(0, 1);
  }
  const size_t slash = body.find('/');
  r.num = body.substr(0, slash);
  if (slash != std::string::npos) r.den = body.substr(slash + 1);
  if (!digits(r.num) || !digits(r.den)) return std::nullopt;
  return r;
}

std::optional<Rational> try_rational(const std::string& s) {
  try {
    return parse_rational(s);
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
    return std::nullopt;
  }
}

std::optional<Point> try_point(const std::string& s) {
  try {
    return parse_point(s);
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
    return std::nullopt;
  }
}

void check_rational(const std::string& s) {
  const std::optional<Rational> q = try_rational(s);
  const std::optional<Spelling> sp = spelling(s);
  const bool zero_den = sp && mpz_class(sp->den, 10) == 0;
  FUZZ_CHECK(q.has_value() == (sp.has_value() && !zero_den), "parse_rational(\"%s\") %s", s.c_str(),
             q ? "accepted a spelling outside the grammar" : "rejected a spelling of the grammar");
  if (!q) return;

  mpz_class num(sp->num, 10), den(sp->den, 10);
  if (sp->negative) num = -num;
  FUZZ_CHECK(*q * Rational(den) == Rational(num), "parse_rational(\"%s\") has the wrong value", s.c_str());

  const std::string t = format_rational(*q);
  const std::optional<Rational> back = try_rational(t);
  FUZZ_CHECK(back.has_value() && *back == *q, "format_rational of \"%s\" = \"%s\" does not parse back",
             s.c_str(), t.c_str());
  FUZZ_CHECK(format_rational(*back) == t, "format_rational is not canonical on \"%s\"", t.c_str());
  FUZZ_CHECK(t.size() <= s.size(), "canonical \"%s\" is longer than \"%s\"", t.c_str(), s.c_str());
}

void check_point(const std::string& s) {
  const std::optional<Point> p = try_point(s);
  const size_t comma = s.find(',');
  const bool one_comma = comma != std::string::npos && s.find(',', comma + 1) == std::string::npos;
  std::optional<Rational> x, y;
  if (one_comma) {
    x = try_rational(s.substr(0, comma));
    y = try_rational(s.substr(comma + 1));
  }
  FUZZ_CHECK(p.has_value() == (one_comma && x && y), "parse_point(\"%s\") disagrees with parse_rational",
             s.c_str());
  if (!p) return;
  FUZZ_CHECK(p->x == *x && p->y == *y, "parse_point(\"%s\") has the wrong value", s.c_str());
  const std::string t = format_point(*p);
  const std::optional<Point> back = try_point(t);
  FUZZ_CHECK(back && *back == *p && format_point(*back) == t, "format_point \"%s\" does not round-trip",
             t.c_str());
}

void check_json_readers(const std::string& s) {
  const Json j = s;
  bool rational_ok = true, point_ok = true;
  try {
    FUZZ_CHECK(rational_from_json(j, "fuzz") == parse_rational(s), "rational_from_json differs");
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
    rational_ok = false;
  }
  try {
    FUZZ_CHECK(point_from_json(j, "fuzz") == parse_point(s), "point_from_json differs");
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
    point_ok = false;
  }
  FUZZ_CHECK(rational_ok == try_rational(s).has_value(), "rational_from_json(\"%s\") disagrees", s.c_str());
  FUZZ_CHECK(point_ok == try_point(s).has_value(), "point_from_json(\"%s\") disagrees", s.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Any length is exact; a few KiB of digits explore everything and keep
  // each run fast.
  if (size > 4096) return 0;
  const std::string s = fuzz::text_of(data, size);
  check_rational(s);
  check_point(s);
  check_json_readers(s);
  return 0;
}
