#include "engine/reproduce/reproduction_plan.hpp"

#include "engine/reproduce/candidate_families.hpp"

#include <algorithm>
#include <utility>

namespace ascat {

std::string to_string(Effort e) {
  switch (e) {
    case Effort::quick: return "quick";
    case Effort::standard: return "standard";
    case Effort::thorough: return "thorough";
  }
  return "quick";
}

std::string to_string(EvidenceKind k) {
  switch (k) {
    case EvidenceKind::paper_algorithm: return "search";
    case EvidenceKind::paper_simulation: return "simulation";
    case EvidenceKind::outside_hypotheses: return "outside-hypotheses";
    case EvidenceKind::family: return "family";
    case EvidenceKind::theorem_scheduler: return "theorem-scheduler";
    case EvidenceKind::open_search: return "open-search";
  }
  return "search";
}

ReproductionBounds reproduction_bounds(Effort e) {
  ReproductionBounds b;
  switch (e) {
    case Effort::quick:
      // The demo and the test suite: every cell gathers each kind of its
      // evidence once, on the smallest instances that show it.
      b.search_robots = {2, 3};
      b.max_states = 20000;
      b.max_states_two = 200000;
      b.simulation_robots = {3};
      b.runs = 20;
      b.max_steps = 100000;
      b.family_limit = 6;
      b.theorem_runs = 100;
      b.horizons = {500};
      b.theorem_members = 2;
      b.complexity_robots = {2, 3};
      b.lower_bound_robots = {4, 8, 16};
      break;
    case Effort::standard:
      // Under 10 minutes on 2 cores: the searches of vision algorithms
      // (the exact path) and the theorem schedulers' long runs set the pace.
      b.search_robots = {2, 3, 4};
      b.max_states = 100000;
      b.max_states_two = 2000000;
      b.simulation_robots = {3, 5};
      b.runs = 200;
      b.max_steps = 1000000;
      b.family_limit = 0;
      b.theorem_runs = 200;
      b.horizons = {100, 1000};
      b.theorem_members = 3;
      b.complexity_robots = {2, 3, 4, 5};
      b.lower_bound_robots = {4, 8, 16, 32, 64};
      break;
    case Effort::thorough:
      b.search_robots = {2, 3, 4};
      b.max_states = 5000000;
      b.max_states_two = 20000000;
      b.simulation_robots = {3, 5, 8};
      b.runs = 2000;
      b.max_steps = 10000000;
      b.family_limit = 0;
      b.wide_grid = true;
      b.theorem_runs = 5000;
      b.horizons = {100, 1000, 10000, 100000};
      b.theorem_members = 0;
      b.complexity_robots = {2, 3, 4, 5, 6};
      b.lower_bound_robots = {4, 8, 16, 32, 64, 128};
      break;
  }
  return b;
}

namespace {

using Args = std::vector<std::string>;

Args operator+(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The words of a job name: "table 1/2:-1,0;1/2:1,0" becomes
/// "table-1_2m1_0..." style file-name-safe text.
std::string safe(const std::string& s) {
  std::string out;
  for (char c : s) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) out += c;
    else if (c == '-') out += 'm';
    else if (c == '/') out += '_';
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

/// Builds the jobs of one cell; every certificate goes to cells/ID/.
class CellPlanner {
public:
  CellPlanner(const Table1Cell& cell, const ReproductionBounds& b) : cell_(cell), b_(b) { plan_.cell = cell; }

  /// A search of the scatter question, certificate to cells/ID/NAME.json.
  /// `two_robot_bound`: a search of 2 robots may store max_states_two
  /// states (the paper's algorithms, whose 2-robot games are often finite);
  /// the families' searches keep max_states, since most of their members
  /// fall within a few thousand states and the others would only run long.
  Job search(const std::string& name, const Args& algorithm, int robots, const std::string& start,
             const Args& extra = {}, bool two_robot_bound = true) const {
    Job j;
    j.name = name;
    j.algorithm = describe_member(algorithm);
    j.witness = "cells/" + cell_.id() + "/" + name + ".json";
    const std::size_t max_states = robots <= 2 && two_robot_bound ? b_.max_states_two : b_.max_states;
    j.args = Args{"search"} + algorithm + cell_.model_options() + extra +
             Args{"--robots", std::to_string(robots), "--start", start, "--max-states", std::to_string(max_states),
                  "--json", "--quiet", "--witness", j.witness};
    return j;
  }

  Job simulation(const std::string& name, const Args& algorithm, int robots, const std::string& start,
                 const std::string& scheduler, std::size_t runs, std::size_t max_steps) const {
    Job j;
    j.name = name;
    j.algorithm = describe_member(algorithm);
    j.args = Args{"simulate"} + algorithm + cell_.model_options() +
             Args{"--robots", std::to_string(robots), "--start", start, "--scheduler", scheduler, "--runs",
                  std::to_string(runs), "--seed", "1", "--max-steps", std::to_string(max_steps), "--json"};
    return j;
  }

  void add(EvidenceKind kind, std::string title, std::vector<Job> jobs) {
    plan_.evidence.push_back({kind, std::move(title), std::move(jobs)});
  }
  void note(std::string n) { plan_.notes.push_back(std::move(n)); }

  /// An OK cell: the paper's algorithms searched (complete for 2 robots
  /// where the game is finite, bounded beyond) and simulated under every
  /// simulation scheduler.
  void ok_cell(const std::vector<Args>& algorithms, const std::vector<std::string>& extra_schedulers) {
    std::vector<Job> searches, simulations;
    for (const Args& a : algorithms) {
      const std::string an = safe(a[1]);
      for (int n : b_.search_robots) searches.push_back(search("search-" + an + "-" + std::to_string(n), a, n, "together"));
      for (int n : b_.simulation_robots) {
        std::vector<std::string> schedulers = {"fsync", "ssync", "async-random", "round-robin"};
        schedulers.insert(schedulers.end(), extra_schedulers.begin(), extra_schedulers.end());
        for (const std::string& s : schedulers) {
          // The dissemination schedule needs a stack of at least 4 robots.
          const int robots = s == "dissemination" ? std::max(n, 4) : n;
          simulations.push_back(simulation("simulate-" + an + "-" + std::to_string(robots) + "-" + s, a, robots,
                                           "together", s, b_.runs, b_.max_steps));
        }
      }
    }
    add(EvidenceKind::paper_algorithm, "the paper's algorithm, exhaustive search (a certificate would refute the paper)",
        std::move(searches));
    add(EvidenceKind::paper_simulation, "the paper's algorithm under every simulation scheduler", std::move(simulations));
  }

  /// A family of candidates, one search each.
  void family(const std::string& title, const std::vector<Args>& members, int robots, const std::string& start,
              EvidenceKind kind = EvidenceKind::family) {
    // The kind names the jobs, so that two groups of a cell never share a
    // certificate file.
    const std::string prefix = kind == EvidenceKind::family               ? "member-"
                               : kind == EvidenceKind::outside_hypotheses ? "outside-"
                                                                          : "candidate-" + std::to_string(++groups_) + "-";
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::string name = prefix + std::to_string(i + 1) + "-";
      jobs.push_back(search(name + std::to_string(robots), members[i], robots, start, {}, false));
      if (robots == 2) jobs.back().if_none.push_back(search(name + "3", members[i], 3, start, {}, false));
    }
    add(kind, title, std::move(jobs));
  }

  /// The theorem's scheduler against `algorithms`, for every horizon.
  void theorem(const std::string& title, const std::string& scheduler, const std::vector<Args>& algorithms, int robots,
               const std::string& start) {
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < algorithms.size(); ++i) {
      for (std::size_t h : b_.horizons) {
        jobs.push_back(simulation(scheduler + "-" + std::to_string(i + 1) + "-h" + std::to_string(h), algorithms[i],
                                  robots, start, scheduler, b_.theorem_runs, h));
      }
    }
    add(EvidenceKind::theorem_scheduler, title, std::move(jobs));
  }

  std::vector<Args> first_members(const std::vector<Args>& family) const {
    const std::size_t k = b_.theorem_members == 0 ? family.size() : std::min(family.size(), b_.theorem_members);
    return std::vector<Args>(family.begin(), family.begin() + static_cast<std::ptrdiff_t>(k));
  }

  CellPlan take() { return std::move(plan_); }

private:
  Table1Cell cell_;
  ReproductionBounds b_;
  CellPlan plan_;
  int groups_ = 0;  ///< open-search groups so far
};

CellPlan plan_cell(const Table1Cell& c, const ReproductionBounds& b) {
  CellPlanner p(c, b);
  const FamilySize size{b.family_limit};
  const Args alg1 = {"--algorithm", "alg1"}, alg2 = {"--algorithm", "alg2"}, alg3 = {"--algorithm", "alg3"};
  const Args dp09 = {"--algorithm", "dp09"}, bt17 = {"--algorithm", "bt17"}, cdpim10 = {"--algorithm", "cdpim10"};
  if (c.paper == PaperEntry::ok) {
    if (c.dimension == 1) {
      // Algorithm 2 solves the flexible case, so also the rigid one (a
      // rigid scheduler is a flexible one that never interrupts).  Its
      // lower-bound scheduler of the complexity section is a flexible one.
      p.ok_cell({alg2}, c.flexible ? std::vector<std::string>{"dissemination"} : std::vector<std::string>{});
    } else if (!c.vision) {
      p.ok_cell({alg1}, {});
    } else if (!c.flexible) {
      // Theorem 2's blind algorithm also runs with vision; Algorithm 3
      // (flexible) covers the rigid case as well.
      p.ok_cell({alg1, alg3}, {});
    } else {
      p.ok_cell({alg3}, {});
    }
    return p.take();
  }
  const int d = c.dimension;
  if (!c.vision && c.weak_local && d == 1) {
    // Theorem 8: blind robots on the line, with the multiplicity bit.
    const std::vector<Args> outside = {alg1 + Args{"--u", "periodic:1,0;-1,0"}, alg1 + Args{"--u", "periodic:1,0;2,0"}};
    p.family("Algorithm 1 on the line (its theorem is for the plane) with real u sequences", outside, 3, "together",
             EvidenceKind::outside_hypotheses);
    const auto members = blind_table_family(1, b.wide_grid, size);
    p.family("blind table distributions with 2-3 outcomes on the line, with the multiplicity bit", members, 3, "together");
    std::vector<Args> against = {outside[0]};
    for (const Args& m : p.first_members(members)) against.push_back(m);
    p.theorem("the proof's routine(i): frame scales that make the needed overshoot likely", "overshoot-routine", against,
              3, "stacks:1,2");
  } else if (c.vision && !c.weak_local && d == 1) {
    // Theorem 9: vision without multiplicity detection, on the line.
    p.family("the SSYNC algorithms of the introduction under ASYNC (their finite-choice versions), without the bit",
             {dp09, bt17, cdpim10}, 2, "together", EvidenceKind::outside_hypotheses);
    const auto members = nearest_family(size);
    p.family("rules that move a fraction of the way to or away from the nearest robot (or one unit), with "
             "probabilities p and q",
             members, 2, "together");
    p.theorem("the proof's two-part schedule", "two-part-line", p.first_members(members), 2, "line");
  } else if (!c.vision && !c.weak_local) {
    // Theorem 10: blind without multiplicity detection: every robot draws
    // at every activation.  Algorithm 1 needs the bit, but its distribution
    // runs as a table (a robot that cannot know it is alone always draws).
    const Args alternating = d == 1 ? Args{"--algorithm", "table", "--outcomes", "2/3:1,0;1/3:-1,0"}
                                    : Args{"--algorithm", "table", "--outcomes", "2/3:1,0;1/3:0,1"};
    p.family("Algorithm 1's distribution (u = alternating) without its multiplicity bit", {alternating}, 2, "together",
             EvidenceKind::outside_hypotheses);
    const auto members = blind_table_family(d, b.wide_grid, size);
    p.family("blind table distributions with 2-3 outcomes, without multiplicity detection", members, 2, "together");
    std::vector<Args> against = {alternating};
    for (const Args& m : p.first_members(members)) against.push_back(m);
    p.theorem("the proof's frames that aim a robot at another's location, from a scattered start", "aim-at-robot",
              against, 2, "line");
  } else if (!c.vision && c.weak_local && d == 2 && c.flexible) {
    // Open: blind flexible scattering in the plane; the paper conjectures
    // that Algorithm 1 solves it.
    std::vector<Job> jobs;
    const std::vector<Args> us = {alg1, alg1 + Args{"--u", "periodic:1,0;0,1;-1,-1"}};
    for (std::size_t i = 0; i < us.size(); ++i) {
      for (int n : b.search_robots) {
        jobs.push_back(p.search("alg1-" + std::to_string(i + 1) + "-" + std::to_string(n), us[i], n, "together"));
      }
      // With a minimal move the quotient is by translations only.
      jobs.push_back(p.search("alg1-" + std::to_string(i + 1) + "-min-move", us[i], 2, "together",
                              Args{"--min-move", "1/4", "--quotient", "translation"}));
    }
    p.add(EvidenceKind::open_search, "the paper's candidate (Algorithm 1) under flexible moves", std::move(jobs));
    p.family("blind table distributions with 2-3 outcomes in the plane, with the multiplicity bit",
             blind_table_family(2, b.wide_grid, size), 3, "together", EvidenceKind::open_search);
  } else {
    // Open: vision without multiplicity detection in the plane.
    p.family("the SSYNC algorithms of the introduction under ASYNC (their finite-choice versions), without the bit",
             {dp09, bt17, cdpim10}, 2, "together", EvidenceKind::open_search);
    p.family("rules that move a fraction of the way to or away from the nearest robot (or one unit)",
             nearest_family(size), 2, "together", EvidenceKind::open_search);
  }
  return p.take();
}

/// A simulation outside the cells (in the algorithm's own model).
Job complexity_simulation(const std::string& name, const Args& algorithm, int robots, const std::string& scheduler,
                          std::size_t runs, std::size_t max_steps, const std::string& start = "together") {
  Job j;
  j.name = name;
  j.algorithm = describe_member(algorithm);
  j.args = Args{"simulate"} + algorithm +
           Args{"--robots", std::to_string(robots), "--start", start, "--scheduler", scheduler, "--runs",
                std::to_string(runs), "--seed", "1", "--max-steps", std::to_string(max_steps), "--json"};
  return j;
}

ComplexityPlan plan_complexity(const ReproductionBounds& b) {
  ComplexityPlan c;
  const Args alg1 = {"--algorithm", "alg1"};
  const Args inverse = {"--algorithm", "alg1", "--weights", "inverse-square"};
  for (int n : b.complexity_robots) {
    for (const char* s : {"fsync", "ssync", "async-random"}) {
      c.upper.push_back(complexity_simulation("alg1-" + std::to_string(n) + "-" + s, alg1, n, s, b.runs, b.max_steps));
    }
    c.upper.push_back(complexity_simulation("alg1-inverse-square-" + std::to_string(n) + "-async-random", inverse, n,
                                            "async-random", b.runs, b.max_steps));
  }
  // The exact worst case on games the explorer finishes: two robots, with
  // a finite u (the circle's infinite distribution leaves residual mass).
  for (const char* u : {"alternating", "periodic:1,0;0,1;-1,-1"}) {
    Job j;
    j.name = std::string("analyze-alg1-") + safe(u) + "-2";
    j.algorithm = describe_member(alg1 + Args{"--u", u});
    j.args = {"analyze", "--algorithm", "alg1", "--u", u, "--robots", "2", "--horizon", "20",
              "--max-states", std::to_string(b.max_states_two), "--json", "--quiet"};
    c.exact.push_back(j);
  }
  const Args alg2 = {"--algorithm", "alg2", "--moves", "flexible"};
  for (int n : b.lower_bound_robots) {
    c.lower.push_back(complexity_simulation("dissemination-alg2-" + std::to_string(n), alg2, n, "dissemination",
                                            std::max<std::size_t>(1, b.runs / 10), b.max_steps));
  }
  return c;
}

}  // namespace

ReproductionPlan plan_reproduction(Effort effort) {
  ReproductionPlan plan;
  plan.effort = effort;
  plan.bounds = reproduction_bounds(effort);
  for (const Table1Cell& c : table1_cells()) plan.cells.push_back(plan_cell(c, plan.bounds));
  plan.complexity = plan_complexity(plan.bounds);
  Job path;
  path.name = "dp09-new-multiplicity";
  path.algorithm = "dp09";
  path.args = {"search", "--algorithm", "dp09", "--start", "stacks:2,3", "--question", "new-multiplicity",
               "--max-states", std::to_string(plan.bounds.max_states), "--json", "--quiet"};
  // The example's schedule takes a dozen steps; after it, dp09 under a
  // random scheduler would only grow the configuration's coordinates.
  const Job example = complexity_simulation("dp09-new-multiplicity-example", {"--algorithm", "dp09"}, 5,
                                            "new-multiplicity-example", plan.bounds.theorem_runs, 40, "stacks:2,3");
  plan.introduction = {path, example};
  return plan;
}

std::string command_line(const std::vector<std::string>& args) {
  // Single quotes keep every character but the quote itself, which is
  // written '\'' (close, escaped quote, reopen).
  std::string out = "ascat";
  for (const std::string& a : args) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                          "0123456789-_./:,=+") == std::string::npos;
    out += " ";
    if (plain) {
      out += a;
      continue;
    }
    out += "'";
    for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += "'";
  }
  return out;
}

}  // namespace ascat
