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

}  // namespace ascat
