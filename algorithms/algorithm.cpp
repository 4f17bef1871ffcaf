#include "algorithms/algorithm.hpp"

#include "geometry/errors.hpp"

#include <algorithm>
#include <cassert>

namespace ascat {

Distribution Algorithm::distribution(const View& view, const Expansion& e) const {
  std::vector<Distribution> a = alternatives(view, e);
  assert(a.size() == 1);
  return std::move(a.front());
}

void check_model(const Algorithm& a, const Model& model) {
  const Requirements r = a.requirements();
  const std::string name = a.spec().name;
  if (std::find(r.dimensions.begin(), r.dimensions.end(), model.dimension) == r.dimensions.end()) {
    throw InputError("algorithm '" + name + "' does not run in dimension " +
                     std::to_string(model.dimension));
  }
  if (r.vision == Vision::locations && !model.sees()) {
    throw InputError("algorithm '" + name + "' needs vision (--vision yes)");
  }
  if (r.multiplicity == Multiplicity::weak_local && !model.weak_local()) {
    throw InputError("algorithm '" + name +
                     "' needs weak local multiplicity detection (--multiplicity weak-local)");
  }
}

std::string shown_values(const Parameter& p) {
  if (!p.values.empty() || p.choices.empty()) return p.values;
  std::string s;
  for (const std::string& c : p.choices) s += (s.empty() ? "" : "|") + c;
  return s;
}

namespace {

/// "(it takes none)", "(it takes u, weights)": what to give instead.
std::string takes(const AlgorithmEntry& entry) {
  std::string names;
  for (const Parameter& p : entry.parameters) names += (names.empty() ? "" : ", ") + p.name;
  return "(it takes " + (names.empty() ? std::string("none") : names) + ")";
}

/// "a or b", "a, b or c".
std::string alternatives_text(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    s += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  return s;
}

}  // namespace

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmEntry& entry, const AlgorithmSpec& spec) {
  for (const auto& given : spec.params) {
    if (std::none_of(entry.parameters.begin(), entry.parameters.end(),
                     [&](const Parameter& p) { return p.name == given.first; })) {
      throw InputError("algorithm '" + entry.name + "' has no parameter '" + excerpt(given.first) + "' " +
                       takes(entry));
    }
  }
  // The factory gets every declared parameter, given or defaulted, so that
  // a default is written once, in the declaration.
  AlgorithmSpec checked{entry.name, {}, spec.robots};
  checked.call_timeout = spec.call_timeout;
  for (const Parameter& p : entry.parameters) {
    const auto given = spec.params.find(p.name);
    if (given == spec.params.end() && !p.default_value) {
      throw InputError("--" + p.name + ": algorithm '" + entry.name + "' needs " + p.help + " " + shown_values(p));
    }
    const std::string& value = given != spec.params.end() ? given->second : *p.default_value;
    if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), value) == p.choices.end()) {
      throw InputError("unknown --" + p.name + " '" + excerpt(value) + "' for '" + entry.name + "' (expected " +
                       alternatives_text(p.choices) + ")");
    }
    checked.params[p.name] = value;
  }
  return entry.make(checked);
}

}  // namespace ascat
