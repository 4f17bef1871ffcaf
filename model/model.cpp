#include "model/model.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

namespace ascat {

std::string to_string(Vision v) { return v == Vision::locations ? "yes" : "no"; }
std::string to_string(Multiplicity m) { return m == Multiplicity::weak_local ? "weak-local" : "none"; }
std::string to_string(Moves m) { return m == Moves::flexible ? "flexible" : "rigid"; }

Vision parse_vision(const std::string& s) {
  if (s == "yes" || s == "true") return Vision::locations;
  if (s == "no" || s == "false") return Vision::blind;
  throw InputError("unknown vision '" + excerpt(s) + "' (expected yes or no)");
}

Multiplicity parse_multiplicity(const std::string& s) {
  if (s == "none") return Multiplicity::none;
  if (s == "weak-local") return Multiplicity::weak_local;
  throw InputError("unknown multiplicity '" + excerpt(s) + "' (expected none or weak-local)");
}

Moves parse_moves(const std::string& s) {
  if (s == "rigid") return Moves::rigid;
  if (s == "flexible") return Moves::flexible;
  throw InputError("unknown moves '" + excerpt(s) + "' (expected rigid or flexible)");
}

std::string describe(const Model& m) {
  return std::string(m.dimension == 1 ? "line" : "plane") + ", vision " + to_string(m.vision) +
         ", multiplicity " + to_string(m.multiplicity) + ", " + to_string(m.moves) +
         " moves, min-move " + format_rational(m.min_move);
}

}  // namespace ascat
