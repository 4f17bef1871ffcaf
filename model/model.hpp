#pragma once
/// \file model.hpp
/// The vocabulary of the robot model (docs/model.md): what robots sense and
/// how they move.  With the views (view.hpp), the steps (step.hpp) and the
/// rules (model_rules.hpp) it is the model layer: below the algorithms, which
/// declare their requirements in it, and the schedulers, which propose steps.

#include "geometry/exact.hpp"

#include <string>

namespace ascat {

enum class Vision { blind, locations };        ///< blind, or sees every occupied location
enum class Multiplicity { none, weak_local };  ///< weak local: "another robot is here" bit
enum class Moves { rigid, flexible };          ///< flexible: the scheduler may interrupt

/// A model: space, sensors and move rules.
struct Model {
  int dimension = 2;                       ///< 1 (the real line) or 2 (the plane)
  Vision vision = Vision::blind;
  Multiplicity multiplicity = Multiplicity::weak_local;
  Moves moves = Moves::rigid;
  Rational min_move{0};                    ///< delta >= 0; 0 = infinitesimal moves

  bool sees() const { return vision == Vision::locations; }
  bool weak_local() const { return multiplicity == Multiplicity::weak_local; }
  bool flexible() const { return moves == Moves::flexible; }
};

std::string to_string(Vision v);         ///< "yes" / "no" as on the command line
std::string to_string(Multiplicity m);   ///< "none" / "weak-local"
std::string to_string(Moves m);          ///< "rigid" / "flexible"
Vision parse_vision(const std::string& s);              ///< throws InputError
Multiplicity parse_multiplicity(const std::string& s);  ///< throws InputError
Moves parse_moves(const std::string& s);                ///< throws InputError

/// One line such as "plane, blind, weak-local, rigid, min-move 0".
std::string describe(const Model& m);

}  // namespace ascat
