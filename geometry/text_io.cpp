#include "geometry/text_io.hpp"

#include "geometry/errors.hpp"

#include <cctype>

namespace ascat {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

Rational parse_rational(std::string_view text) {
  // GMP's own parser accepts bases, white space and "+", which the certificate format
  // does not; check the spelling first so that what we accept is exactly the
  // documented grammar.
  std::string_view body = text;
  if (!body.empty() && body.front() == '-') body.remove_prefix(1);
  const auto slash = body.find('/');
  const std::string_view num = body.substr(0, slash);
  const std::string_view den = slash == std::string_view::npos ? std::string_view("1")
                                                               : body.substr(slash + 1);
  if (!all_digits(num) || !all_digits(den)) {
    throw InputError("malformed rational '" + excerpt(text) + "' (expected p or p/q)");
  }
  mpz_class d(std::string(den), 10);
  if (d == 0) throw InputError("rational '" + excerpt(text) + "' has a zero denominator");
  mpz_class n(std::string(num), 10);
  if (text.front() == '-') n = -n;
  Rational q(n, d);
  q.canonicalize();
  return q;
}

Point parse_point(std::string_view text) {
  const auto comma = text.find(',');
  if (comma == std::string_view::npos || text.find(',', comma + 1) != std::string_view::npos) {
    throw InputError("malformed point '" + excerpt(text) + "' (expected x,y)");
  }
  try {
    return {parse_rational(text.substr(0, comma)), parse_rational(text.substr(comma + 1))};
  } catch (const InputError&) {
    throw InputError("malformed point '" + excerpt(text) + "' (expected x,y of rationals p/q)");
  }
}

std::string format_rational(const Rational& q) {
  Rational r = q;
  r.canonicalize();
  if (r.get_den() == 1) return r.get_num().get_str();
  return r.get_num().get_str() + "/" + r.get_den().get_str();
}

std::string format_point(const Point& p) { return format_rational(p.x) + "," + format_rational(p.y); }

double to_double(const Rational& q) { return q.get_d(); }

}  // namespace ascat
