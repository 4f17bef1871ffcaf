#include "engine/conjecture/sweep_report.hpp"

#include "engine/io/json_io.hpp"

#include <array>
#include <set>
#include <sstream>

namespace ascat {

namespace {

std::string item_directory(std::size_t id) {
  // items/NNNNNN.json -> disagreements/NNNNNN
  const std::string item = SweepJournal::item_name(id);
  return "disagreements/" + item.substr(6, item.size() - 6 - 5);
}

bool disagreement(const Json& r) {
  const std::string c = r.at("class").get<std::string>();
  return c == "trap-set-only" || c == "counterexample-only";
}

bool trap_set_found(const Json& r) { return r.at("trap_set").at("found").get<bool>(); }

/// "found (4 points)", "none up to 6 points", "none of any size".
std::string trap_set_text(const Json& r) {
  const Json& t = r.at("trap_set");
  if (t.at("found").get<bool>()) return "found (" + std::to_string(t.at("points").size()) + " points)";
  if (t.value("proof", "") == "half-plane") return "none of any size";
  return "none up to " + std::to_string(t.at("max_size").get<std::size_t>()) + " points";
}

std::string searches_text(const Json& r) {
  std::string s;
  for (const Json& g : r.at("searches")) {
    if (!s.empty()) s += ";";
    s += std::to_string(g.at("robots").get<int>()) + (g.value("start", "together") == "trap-set" ? "@trap-set" : "") +
         ":" + g.at("verdict").get<std::string>() + ":" +
         std::to_string(g.at("states").get<std::size_t>());
  }
  return s;
}

/// Whether every game search of the record covered its whole game.
bool all_complete(const Json& r) {
  for (const Json& g : r.at("searches")) {
    if (!g.at("complete").get<bool>()) return false;
  }
  return true;
}

std::string failing_text(const Json& r) {
  const Json& f = r.at("smallest_failing_robots");
  return f.is_null() ? std::string() : std::to_string(f.get<int>());
}

/// A CSV field: quoted when it holds a separator (u specs hold ';' and ',').
std::string csv(const std::string& s) {
  if (s.find_first_of(",;\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// The record as results.jsonl shows it: without the certificate, with the
/// paths of the saved files.
Json result_line(std::size_t id, const Json& r) {
  Json j = r;
  j.erase("certificate");
  if (disagreement(r)) {
    Json files = Json::array();
    files.push_back(item_directory(id) + "/trap-set.json");
    if (trap_set_found(r)) files.push_back(item_directory(id) + "/trap-start.json");
    if (r.contains("certificate")) files.push_back(item_directory(id) + "/certificate.json");
    j["files"] = std::move(files);
  }
  return j;
}

const std::array<const char*, 4> kClasses = {"both", "neither", "trap-set-only", "counterexample-only"};

const char* class_meaning(const std::string& c) {
  if (c == "both") return "a trap set and a counterexample: agrees with the conjecture";
  if (c == "neither") return "neither: agrees with the conjecture, within the bounds";
  if (c == "trap-set-only") return "a trap set, but no counterexample within the bounds";
  return "a counterexample, but no trap set within the size bound";
}

void summary_header(std::ostream& out, const SweepDefinition& d, std::size_t done) {
  const SweepBounds& b = d.bounds;
  out << "# Conjecture sweep\n\n";
  if (done < d.sequences.size()) {
    out << "**Partial: " << done << " of " << d.sequences.size()
        << " sequences are done** (the sweep was interrupted; `ascat conjecture --out DIR --resume` "
           "runs the others and rewrites these files).\n\n";
  }
  out << "- inputs: `" << d.inputs << "` (" << d.sequences.size() << " sequences)\n"
      << "- trap sets: the complete search over every set of at most " << b.max_size << " points\n"
      << "- game searches: Algorithm 1 with the sequence as `u` (blind robots with the multiplicity bit, rigid "
         "moves, the plane), every robot starting at one point, n = 2 to "
      << b.robots << " robots, at most " << b.max_states
      << " states each, " << to_string(b.proposals) << " proposals, stopping at the first n with a counterexample; "
         "from the trap start (K + 1 robots on a trap set of K points) when none was found and a trap set was\n\n";
}

void class_table(std::ostream& out, const std::map<std::size_t, Json>& records) {
  std::map<std::string, std::size_t> count;
  std::size_t any_size = 0;
  for (const auto& [id, r] : records) {
    ++count[r.at("class").get<std::string>()];
    if (r.at("class") == "counterexample-only" && r.at("trap_set").value("proof", "") == "half-plane") ++any_size;
  }
  out << "## Classes\n\n| class | meaning | sequences |\n|---|---|---:|\n";
  for (const char* c : kClasses) out << "| " << c << " | " << class_meaning(c) << " | " << count[c] << " |\n";
  out << "\n";
  if (any_size > 0) {
    out << any_size << " counterexample-only sequences have no trap set of any size (no open half-plane through the "
        << "origin holds their values): each of them, with its re-checked certificate, contradicts the conjecture's "
           "claim that a sequence without a trap set lets Algorithm 1 scatter.\n\n";
  }
}

void disagreement_table(std::ostream& out, const std::map<std::size_t, Json>& records, const SavedChecks& checks) {
  out << "## Disagreements\n\n";
  std::size_t n = 0;
  for (const auto& [id, r] : records) n += disagreement(r) ? 1 : 0;
  if (n == 0) {
    out << "None.\n\n";
    return;
  }
  out << "| id | u | source | class | trap set | smallest failing n | files | verify |\n"
         "|---:|---|---|---|---|---:|---|---|\n";
  for (const auto& [id, r] : records) {
    if (!disagreement(r)) continue;
    const std::string dir = item_directory(id);
    std::string files = "[trap set](" + dir + "/trap-set.json)";
    if (trap_set_found(r)) files += ", [trap start](" + dir + "/trap-start.json)";
    if (r.contains("certificate")) files += ", [certificate](" + dir + "/certificate.json)";
    const auto c = checks.find(id);
    out << "| " << id << " | `" << r.at("u").get<std::string>() << "` | " << r.at("source").get<std::string>() << " | "
        << r.at("class").get<std::string>() << " | " << trap_set_text(r) << " | " << failing_text(r) << " | " << files
        << " | " << (c == checks.end() ? std::string("-") : c->second) << " |\n";
  }
  out << "\n";
}

/// Whether the record's counterexample came from the trap start.
bool failed_from_trap_start(const Json& r) {
  const Json& g = r.at("searches");
  return !g.empty() && g.back().value("start", "together") == "trap-set" && g.back().at("verdict") == "counterexample";
}

void failing_distribution(std::ostream& out, const SweepDefinition& d, const std::map<std::size_t, Json>& records) {
  // Rows: the number of distinct values.  Columns: the smallest failing n
  // from `together`, then the trap start (column -1), then none (0).
  std::map<std::size_t, std::map<int, std::size_t>> table;
  std::map<std::size_t, std::size_t> with_trap_set;
  std::map<int, std::size_t> trap_start_robots;
  for (const auto& [id, r] : records) {
    const std::size_t v = r.at("values").get<std::size_t>();
    const Json& f = r.at("smallest_failing_robots");
    const int column = f.is_null() ? 0 : failed_from_trap_start(r) ? -1 : f.get<int>();
    ++table[v][column];
    if (column == -1) ++trap_start_robots[f.get<int>()];
    if (trap_set_found(r)) ++with_trap_set[v];
  }
  out << "## Smallest failing number of robots against the number of distinct u values\n\n| values | sequences | with a "
         "trap set |";
  for (int n = 2; n <= d.bounds.robots; ++n) out << " n = " << n << " |";
  out << " from the trap start | no counterexample |\n|---:|---:|---:|";
  for (int n = 2; n <= d.bounds.robots + 2; ++n) out << "---:|";
  out << "\n";
  const auto cell = [](const std::map<int, std::size_t>& row, int column) {
    const auto k = row.find(column);
    return k == row.end() ? std::size_t{0} : k->second;
  };
  for (const auto& [v, row] : table) {
    std::size_t total = 0;
    for (const auto& [n, k] : row) total += k;
    out << "| " << v << " | " << total << " | " << with_trap_set[v] << " |";
    for (int n = 2; n <= d.bounds.robots; ++n) out << " " << cell(row, n) << " |";
    out << " " << cell(row, -1) << " | " << cell(row, 0) << " |\n";
  }
  out << "\nThe columns n = 2 .. " << d.bounds.robots
      << " count the smallest failing number of robots from `together`; \"from the trap start\" counts the sequences "
         "defeated only from the trap start (a trap set of K points, K + 1 robots on it)";
  if (!trap_start_robots.empty()) {
    out << ", with";
    bool first = true;
    for (const auto& [n, k] : trap_start_robots) {
      out << (first ? " " : ", ") << k << " at n = " << n;
      first = false;
    }
  }
  out << ".\n\n";
}

void completeness(std::ostream& out, const std::map<std::size_t, Json>& records) {
  std::size_t searches = 0, complete = 0, neither_complete = 0, neither = 0;
  for (const auto& [id, r] : records) {
    for (const Json& g : r.at("searches")) {
      ++searches;
      complete += g.at("complete").get<bool>() ? 1 : 0;
    }
    if (r.at("class") == "neither") {
      ++neither;
      neither_complete += all_complete(r) ? 1 : 0;
    }
  }
  out << "## What is proved and what is not\n\n"
      << "- A counterexample is a certificate (format `ascat-witness/1`), re-checked in this run: it proves that the "
         "scheduler defeats Algorithm 1 with that `u` and that many robots.\n"
      << "- \"none up to K points\" is a proof that no set of at most K points is a trap set; \"none of any size\" "
         "(the half-plane condition) a proof that none exists at all. Neither says anything about larger sets otherwise.\n"
      << "- \"no counterexample\" is bounded evidence: " << complete << " of " << searches
      << " game searches covered their whole game; of the " << neither << " sequences of class neither, " << neither_complete
      << " had every search complete (their games, with these proposals and from this start, hold no counterexample), "
         "the others were cut by the state bound. It is never a proof that Algorithm 1 scatters.\n";
}

}  // namespace

std::vector<SweepFile> disagreement_files(const std::map<std::size_t, Json>& records) {
  std::vector<SweepFile> files;
  for (const auto& [id, r] : records) {
    if (!disagreement(r)) continue;
    Json t = r.at("trap_set");
    t["u"] = r.at("u");
    files.push_back({item_directory(id) + "/trap-set.json", t.dump(2) + "\n"});
    if (trap_set_found(r)) {
      // The start of the search from the trap set, so that its command
      // (`--start trap-start.json`) runs as the record says.
      std::vector<Point> points;
      for (const Json& p : r.at("trap_set").at("points")) points.push_back(point_from_json(p, "trap set"));
      files.push_back({item_directory(id) + "/trap-start.json", trap_start_json(points).dump(2) + "\n"});
    }
    if (r.contains("certificate")) files.push_back({item_directory(id) + "/certificate.json", r.at("certificate").dump(2) + "\n"});
  }
  return files;
}

std::vector<SweepFile> sweep_reports(const SweepDefinition& d, const std::map<std::size_t, Json>& records,
                                     const SavedChecks& checks) {
  std::ostringstream jsonl, table, summary;
  table << "id,source,u,values,class,trap_set,trap_set_size,smallest_failing_robots,searches,all_searches_complete,"
           "certificate_check\n";
  for (const auto& [id, r] : records) {
    jsonl << result_line(id, r).dump() << "\n";
    const Json& t = r.at("trap_set");
    table << id << "," << csv(r.at("source").get<std::string>()) << "," << csv(r.at("u").get<std::string>()) << ","
          << r.at("values").get<std::size_t>() << "," << r.at("class").get<std::string>() << "," << csv(trap_set_text(r))
          << "," << (t.at("found").get<bool>() ? std::to_string(t.at("points").size()) : std::string()) << ","
          << failing_text(r) << "," << csv(searches_text(r)) << "," << (all_complete(r) ? "yes" : "no") << ","
          << csv(r.value("certificate_check", "")) << "\n";
  }
  summary_header(summary, d, records.size());
  class_table(summary, records);
  disagreement_table(summary, records, checks);
  failing_distribution(summary, d, records);
  completeness(summary, records);
  return {{"results.jsonl", jsonl.str()}, {"results.csv", table.str()}, {"summary.md", summary.str()}};
}

}  // namespace ascat
