#pragma once
/// \file start.hpp
/// Start configurations shared by `simulate` and `search`.

#include "geometry/configuration.hpp"
#include "model/model.hpp"
#include "schedulers/rng.hpp"

#include <optional>
#include <string>

namespace ascat {

/// The most robots a run may have, from --robots or from the start.
constexpr int kMaxRobots = 1000;

/// `together` (all idle at the origin), `line` (robot i idle at (i, 0)),
/// `stacks:a,b,...` (stack j of the given size idle at (j, 0); the sizes must
/// add up to `robots`), `random` (each robot idle at a point drawn from the
/// grid {0..g}^2, g = max(1, robots/2), so that multiplicities occur; on the
/// line y = 0), or the path of a JSON configuration file.
/// Throws InputError for an unknown spelling, a size mismatch, a file that
/// does not fit the model (`robots` is then ignored when <= 0).
/// Throws InputError naming --start for more than kMaxRobots robots; a
/// `stacks:` spec is checked before any robot is built.
Configuration make_start(const std::string& spec, int robots, const Model& model, Rng& rng);

/// The number of robots that `spec` fixes by itself: the sum of the stack
/// sizes of `stacks:a,b,...`, or the length of a start file (which is then
/// read); nullopt for together, line and random, whose size is --robots.
/// Builds no configuration.  Throws InputError naming --start for a
/// malformed spec, an unreadable file, or more than kMaxRobots robots.
std::optional<int> start_robot_count(const std::string& spec);

}  // namespace ascat
