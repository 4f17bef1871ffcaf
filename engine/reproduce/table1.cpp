#include "engine/reproduce/table1.hpp"

namespace ascat {

std::string to_string(PaperEntry e) {
  switch (e) {
    case PaperEntry::ok: return "OK";
    case PaperEntry::ko: return "KO";
    case PaperEntry::open: return "?";
  }
  return "?";
}

std::string Table1Cell::id() const {
  return std::string(vision ? "vision" : "blind") + (weak_local ? "-weak-local" : "-none") +
         (dimension == 1 ? "-line" : "-plane") + (flexible ? "-flexible" : "-rigid");
}

std::string Table1Cell::row() const {
  return std::string(vision ? "vision" : "blind") + ", " + (weak_local ? "weak-local" : "no multiplicity");
}

std::string Table1Cell::column() const {
  return std::string(dimension == 1 ? "line" : "plane") + (flexible ? " flexible" : " rigid");
}

std::vector<std::string> Table1Cell::model_options() const {
  return {"--dimension", std::to_string(dimension), "--vision", vision ? "yes" : "no",
          "--multiplicity", weak_local ? "weak-local" : "none", "--moves", flexible ? "flexible" : "rigid"};
}

const std::vector<Table1Cell>& table1_cells() {
  // The paper numbers its theorems in one sequence: 1 the theorem of choice,
  // 2 Algorithm 1 (blind rigid, the plane), 3 Algorithm 2 (flexible, the
  // line), 4 Algorithm 3 (flexible, the plane), 5-7 the complexity results,
  // 8 blind robots on the line, 9 no multiplicity detection on the line,
  // 10 blind robots without multiplicity detection.  The table cites them
  // as below, row by row.
  using E = PaperEntry;
  static const std::vector<Table1Cell> cells = [] {
    struct Row { bool vision, weak_local; E e[4]; const char* th[4]; };
    const Row rows[] = {
        {true, true, {E::ok, E::ok, E::ok, E::ok}, {"Theorem 3", "Theorem 2", "Theorem 3", "Theorem 4"}},
        {false, true, {E::ko, E::ok, E::ko, E::open}, {"Theorem 8", "Theorem 2", "Theorem 8", ""}},
        {true, false, {E::ko, E::open, E::ko, E::open}, {"Theorem 9", "", "Theorem 9", ""}},
        {false, false, {E::ko, E::ko, E::ko, E::ko}, {"Theorem 10", "Theorem 10", "Theorem 10", "Theorem 10"}},
    };
    const int dims[4] = {1, 2, 1, 2};
    const bool flex[4] = {false, false, true, true};
    std::vector<Table1Cell> v;
    for (const Row& r : rows) {
      for (int c = 0; c < 4; ++c) {
        Table1Cell cell;
        cell.vision = r.vision;
        cell.weak_local = r.weak_local;
        cell.dimension = dims[c];
        cell.flexible = flex[c];
        cell.paper = r.e[c];
        cell.theorem = r.th[c];
        v.push_back(cell);
      }
    }
    return v;
  }();
  return cells;
}

}  // namespace ascat
