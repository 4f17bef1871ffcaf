#include "algorithms/table.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <map>

namespace ascat {

namespace {

class Table final : public Algorithm {
public:
  Table(Distribution d, std::string spelling) : d_(std::move(d)), spelling_(std::move(spelling)) {}

  AlgorithmSpec spec() const override { return {"table", {{"outcomes", spelling_}}, 0}; }

  Requirements requirements() const override {
    bool real = true;
    for (const Outcome& o : d_.outcomes) real = real && o.destination.is_real();
    Requirements r;
    r.dimensions = real ? std::vector<int>{1, 2} : std::vector<int>{2};
    r.defaults = Model{2, Vision::blind, Multiplicity::weak_local, Moves::rigid, Rational(0)};
    return r;
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // The bit is only there when the model has it: a robot that knows it is
    // alone stays, one that cannot know always draws.
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    return {d_};
  }

private:
  Distribution d_;
  std::string spelling_;
};

std::unique_ptr<Algorithm> build_table(const AlgorithmSpec& spec) {
  const std::string& text = spec.params.at("outcomes");
  // make_algorithm() has seen that the outcomes are given, but they may be
  // given empty.
  if (text.empty()) throw InputError("--outcomes: algorithm 'table' needs a distribution \"p:x,y;...\"");
  Distribution d;
  // Equal destinations are merged through an index, so that a table of k
  // outcomes costs O(k log k) comparisons (add_merged scans all outcomes).
  std::map<Point, std::size_t> index;
  std::size_t start = 0;
  while (true) {
    const std::size_t semi = text.find(';', start);
    const std::string item = text.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw InputError("--outcomes: malformed outcome '" + excerpt(item) + "' (expected p:x,y)");
    }
    // The number parsers name the text but not the option it came from; the
    // prefix tells the user which option to fix.
    Rational p;
    Point dest;
    try {
      p = parse_rational(item.substr(0, colon));
      dest = parse_point(item.substr(colon + 1));
    } catch (const InputError& e) {
      throw InputError(std::string("--outcomes: ") + e.what());
    }
    if (p <= 0) throw InputError("--outcomes: outcome '" + excerpt(item) + "' has a non-positive probability");
    const auto [it, inserted] = index.emplace(dest, d.outcomes.size());
    if (inserted) d.outcomes.push_back({p, std::move(dest), Rational(0)});
    else d.outcomes[it->second].probability += p;  // coins are set below
    if (semi == std::string::npos) break;
    start = semi + 1;
  }
  // A table is drawn with fair coins: ceil(log2 k) of them for k outcomes
  // (informational, as for every algorithm).
  for (Outcome& o : d.outcomes) o.coins = Rational(coins_for_uniform(d.outcomes.size()));
  if (d.total() != 1) {
    throw InputError("--outcomes: probabilities in '" + excerpt(text) + "' sum to " + excerpt(format_rational(d.total())) +
                     ", not 1");
  }
  return std::make_unique<Table>(std::move(d), text);
}

}  // namespace

AlgorithmEntry table_entry() {
  return {"table", "blind robot given by a finite distribution (Theorem 10)",
          "blind (+ weak-local if present)", "2 (1 with real outcomes)",
          {{"outcomes", "\"p:x,y;p:x,y;...\"", {}, std::nullopt, "a distribution"}},
          build_table};
}

}  // namespace ascat
