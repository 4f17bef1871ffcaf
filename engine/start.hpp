#pragma once
/// \file start.hpp
/// Start configurations shared by `simulate` and `search`.

#include "algorithms/model.hpp"
#include "geometry/configuration.hpp"
#include "schedulers/rng.hpp"

#include <string>

namespace ascat {

/// `together` (all idle at the origin), `line` (robot i idle at (i, 0)),
/// `stacks:a,b,...` (stack j of the given size idle at (j, 0); the sizes must
/// add up to `robots`), `random` (each robot idle at a point drawn from the
/// grid {0..g}^2, g = max(1, robots/2), so that multiplicities occur; on the
/// line y = 0), or the path of a JSON configuration file.
/// Throws InputError for an unknown spelling, a size mismatch, a file that
/// does not fit the model (`robots` is then ignored when <= 0).
Configuration make_start(const std::string& spec, int robots, const Model& model, Rng& rng);

}  // namespace ascat
