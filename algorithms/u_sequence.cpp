#include "algorithms/u_sequence.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

namespace ascat {

namespace {

class Circle final : public USequence {
public:
  Point at(std::size_t i) const override {
    const Rational t(1, static_cast<unsigned long>(i + 1));
    const Rational d = 1 + t * t;
    return {(1 - t * t) / d, 2 * t / d};
  }
  std::optional<std::size_t> period() const override { return std::nullopt; }
  std::string spelling() const override { return "circle"; }
};

class Periodic final : public USequence {
public:
  Periodic(std::vector<Point> v, std::string s) : values_(std::move(v)), spelling_(std::move(s)) {}
  Point at(std::size_t i) const override { return values_[i % values_.size()]; }
  std::optional<std::size_t> period() const override { return values_.size(); }
  std::string spelling() const override { return spelling_; }

private:
  std::vector<Point> values_;
  std::string spelling_;
};

}  // namespace

std::unique_ptr<USequence> make_u_sequence(const std::string& s) {
  if (s == "circle") return std::make_unique<Circle>();
  if (s == "alternating") {
    return std::make_unique<Periodic>(
        std::vector<Point>{{Rational(1), Rational(0)}, {Rational(0), Rational(1)}}, s);
  }
  const std::string prefix = "periodic:";
  if (s.compare(0, prefix.size(), prefix) == 0) {
    std::vector<Point> v;
    std::string rest = s.substr(prefix.size());
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t semi = rest.find(';', start);
      const std::string item = rest.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
      try {
        v.push_back(parse_point(item));
      } catch (const InputError& e) {
        throw InputError("in --u '" + excerpt(s) + "': " + e.what());
      }
      if (semi == std::string::npos) break;
      start = semi + 1;
    }
    return std::make_unique<Periodic>(std::move(v), s);
  }
  throw InputError("unknown u sequence '" + excerpt(s) + "' (expected circle, alternating or periodic:x,y;...)");
}

}  // namespace ascat
