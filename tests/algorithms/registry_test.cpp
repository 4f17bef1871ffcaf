// The catalogue of algorithms: an algorithm added the way docs/extending.md
// says (its class, its entry, one registration), the checks make_algorithm()
// applies to parameters, and what the catalogue holds.
#include "algorithms/algorithm.hpp"

#include "engine/explore/explorer.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;
using test::q;

// ---------------------------------------------------------------------------
// The worked example of docs/extending.md, "Adding an algorithm": what
// algorithms/hop.cpp would hold.

/// A blind robot that is not alone tosses one coin: it stays, or hops
/// `step` along the x axis of its frame.
class Hop final : public Algorithm {
public:
  explicit Hop(Rational step) : step_(std::move(step)) {}

  AlgorithmSpec spec() const override { return {"hop", {{"step", format_rational(step_)}}, 0}; }

  // Dimensions, the sensors it needs, and its own model.
  Requirements requirements() const override {
    return {{2, 1}, Vision::blind, Multiplicity::weak_local,
            Model{2, Vision::blind, Multiplicity::weak_local, Moves::rigid, Rational(0)}};
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // The bit is always there in a model that check_model() accepted.
    if (!view.others_here.value_or(true)) return {stay()};
    Distribution d;
    add_merged(d, {Rational(1, 2), Point{}, Rational(1)});
    add_merged(d, {Rational(1, 2), Point(step_, Rational(0)), Rational(1)});
    return {d};
  }

private:
  Rational step_;
};

AlgorithmEntry hop_entry() {
  return {"hop", "example: a coin, then stay or hop `step` along the frame's x axis",
          "blind + weak-local", "2, 1",
          {{"step", "p/q > 0", {}, "1", "hop length"}},
          [](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
            const std::string& text = spec.params.at("step");
            Rational step;
            try {
              step = parse_rational(text);
            } catch (const InputError& e) {
              throw InputError(std::string("--step: ") + e.what());
            }
            if (step <= 0) throw InputError("--step must be positive, not " + excerpt(text));
            return std::make_unique<Hop>(step);
          }};
}

// ---------------------------------------------------------------------------

/// Registers hop once per process, whichever test runs first.
void register_hop() {
  static const bool registered = [] {
    register_algorithm(hop_entry());
    return true;
  }();
  (void)registered;
}

std::string input_error(const AlgorithmSpec& spec) {
  try {
    make_algorithm(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

const AlgorithmEntry* find(const std::vector<AlgorithmEntry>& catalogue, const std::string& name) {
  const auto it =
      std::find_if(catalogue.begin(), catalogue.end(), [&](const AlgorithmEntry& e) { return e.name == name; });
  return it == catalogue.end() ? nullptr : &*it;
}

TEST(Registry, RegisteredAlgorithmIsBuiltByName) {
  register_hop();
  const auto a = make_algorithm({"hop", {{"step", "2/4"}}, 0});
  EXPECT_EQ(a->spec().name, "hop");
  EXPECT_EQ(a->spec().params.at("step"), "1/2");
  EXPECT_NO_THROW(check_model(*a, a->requirements().defaults));
  View v;
  v.others_here = true;
  const Distribution d = a->distribution(v);
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[1].destination, pt(q(1, 2), q(0)));
  EXPECT_EQ(d.total(), 1);
  v.others_here = false;
  EXPECT_EQ(a->distribution(v).outcomes.size(), 1u);
}

TEST(Registry, DefaultsComeFromTheDeclaration) {
  register_hop();
  EXPECT_EQ(make_algorithm({"hop", {}, 0})->spec().params.at("step"), "1");
  // The factory sees every declared parameter, given or defaulted.
  AlgorithmSpec seen;
  AlgorithmEntry probe = hop_entry();
  probe.parameters.push_back({"axis", "", {"x", "y"}, "x", "hop axis"});
  const AlgorithmEntry hop = hop_entry();
  probe.make = [&](const AlgorithmSpec& s) {
    seen = s;
    return hop.make({s.name, {{"step", s.params.at("step")}}, s.robots});
  };
  make_algorithm(probe, {"anything", {{"axis", "y"}}, 4});
  EXPECT_EQ(seen.name, "hop");
  EXPECT_EQ(seen.robots, 4);
  EXPECT_EQ(seen.params, (std::map<std::string, std::string>{{"axis", "y"}, {"step", "1"}}));
}

TEST(Registry, RegisteredAlgorithmIsInTheCatalogue) {
  register_hop();
  const std::vector<AlgorithmEntry> c = algorithm_catalogue();
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().name, "alg1");
  const AlgorithmEntry* hop = find(c, "hop");
  ASSERT_NE(hop, nullptr);
  EXPECT_GT(hop - c.data(), find(c, "table") - c.data());  // after the built-in algorithms
  ASSERT_EQ(hop->parameters.size(), 1u);
  EXPECT_EQ(hop->parameters[0].name, "step");
  EXPECT_EQ(hop->parameters[0].default_value, "1");
}

TEST(Registry, RegisteredAlgorithmIsExplored) {
  register_hop();
  const auto a = make_algorithm({"hop", {}, 0});
  const Model m = a->requirements().defaults;
  check_model(*a, m);
  ProposalOptions basic;
  basic.set = ProposalSet::basic;
  ProgressOptions quiet;
  quiet.show = false;
  const SuccessorGenerator gen(m, *a, basic, Expansion{});
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, quiet);
  ex.explore({{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(0, 0)}});
  EXPECT_EQ(ex.stats().stop, StopReason::complete);
  EXPECT_TRUE(ex.stats().complete());
  EXPECT_GT(ex.stats().states, 2u);
  bool apart = false;
  for (StateId s = 0; s < ex.stats().states; ++s) apart = apart || is_apart(ex.state(s));
  EXPECT_TRUE(apart);
}

TEST(Registry, RegistrationChecksTheEntry) {
  register_hop();
  EXPECT_THROW(register_algorithm(hop_entry()), std::invalid_argument);  // the name is taken
  AlgorithmEntry e = hop_entry();
  e.name = "";
  EXPECT_THROW(register_algorithm(e), std::invalid_argument);
  e = hop_entry();
  e.name = "hop-without-factory";
  e.make = nullptr;
  EXPECT_THROW(register_algorithm(e), std::invalid_argument);
  for (const char* bad : {"", "Step", "2step", "step size", "--step"}) {
    e = hop_entry();
    e.name = "hop-bad-name";
    e.parameters[0].name = bad;
    EXPECT_THROW(register_algorithm(e), std::invalid_argument) << bad;
  }
  e = hop_entry();
  e.name = "hop-twice";
  e.parameters.push_back(e.parameters[0]);
  EXPECT_THROW(register_algorithm(e), std::invalid_argument);
  e = hop_entry();
  e.name = "hop-without-help";
  e.parameters[0].help = "";
  EXPECT_THROW(register_algorithm(e), std::invalid_argument);
  e = hop_entry();
  e.name = "hop-bad-default";
  e.parameters[0].choices = {"1/2", "1/3"};
  EXPECT_THROW(register_algorithm(e), std::invalid_argument);
  for (const char* name : {"", "hop-without-factory", "hop-bad-name", "hop-twice", "hop-without-help", "hop-bad-default"}) {
    EXPECT_EQ(find(algorithm_catalogue(), name), nullptr) << name;
  }
}

TEST(Registry, UnknownParameterIsNamed) {
  register_hop();
  EXPECT_EQ(input_error({"alg2", {{"u", "alternating"}}, 0}), "algorithm 'alg2' has no parameter 'u' (it takes none)");
  EXPECT_EQ(input_error({"alg1", {{"colour", "red"}}, 0}),
            "algorithm 'alg1' has no parameter 'colour' (it takes u, weights)");
  EXPECT_EQ(input_error({"hop", {{"stride", "1"}}, 0}), "algorithm 'hop' has no parameter 'stride' (it takes step)");
  EXPECT_NE(input_error({"nosuch", {}, 0}).find("unknown algorithm 'nosuch' (known: alg1, alg2, alg3"),
            std::string::npos);
}

TEST(Registry, ValuesAreChecked) {
  register_hop();
  // Against the declared choices...
  EXPECT_EQ(input_error({"dp09", {{"candidates", "all"}}, 0}),
            "unknown --candidates 'all' for 'dp09' (expected basic or pairs)");
  EXPECT_EQ(input_error({"alg1", {{"weights", "uniform"}}, 0}),
            "unknown --weights 'uniform' for 'alg1' (expected geometric or inverse-square)");
  // ... a parameter without default must be given...
  EXPECT_EQ(input_error({"table", {}, 0}), "--outcomes: algorithm 'table' needs a distribution \"p:x,y;p:x,y;...\"");
  // ... and the factory parses the rest.
  EXPECT_EQ(input_error({"hop", {{"step", "-1"}}, 0}), "--step must be positive, not -1");
  EXPECT_NE(input_error({"hop", {{"step", "x"}}, 0}).find("--step: "), std::string::npos);
  EXPECT_NE(input_error({"alg1", {{"u", "spiral"}}, 0}).find("spiral"), std::string::npos);
}

TEST(Registry, BuiltInCatalogue) {
  const std::vector<AlgorithmEntry> c = algorithm_catalogue();
  std::vector<std::string> names;
  for (const AlgorithmEntry& e : c) names.push_back(e.name);
  names.resize(std::min<std::size_t>(names.size(), 7));
  EXPECT_EQ(names, (std::vector<std::string>{"alg1", "alg2", "alg3", "dp09", "cdpim10", "bt17", "table"}));
  for (const AlgorithmEntry& e : c) {
    EXPECT_FALSE(e.paper.empty()) << e.name;
    EXPECT_FALSE(e.sensors.empty()) << e.name;
    EXPECT_FALSE(e.dimensions.empty()) << e.name;
  }
  const AlgorithmEntry& alg1 = *find(c, "alg1");
  ASSERT_EQ(alg1.parameters.size(), 2u);
  EXPECT_EQ(alg1.parameters[0].name, "u");
  EXPECT_EQ(alg1.parameters[0].default_value, "circle");
  EXPECT_EQ(alg1.parameters[1].name, "weights");
  EXPECT_EQ(alg1.parameters[1].choices, (std::vector<std::string>{"geometric", "inverse-square"}));
  EXPECT_EQ(shown_values(find(c, "dp09")->parameters.at(0)), "basic|pairs");
  EXPECT_FALSE(find(c, "table")->parameters.at(0).default_value.has_value());
  EXPECT_TRUE(find(c, "cdpim10")->parameters.empty());
  // Every default rebuilds the algorithm: the declarations agree with the
  // factories.
  for (const char* name : {"alg1", "alg2", "alg3", "dp09", "cdpim10", "bt17"}) {
    EXPECT_NO_THROW(make_algorithm({name, {}, 3})) << name;
  }
}

}  // namespace
}  // namespace ascat
