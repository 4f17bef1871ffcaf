#include "engine/conjecture/sweep_item.hpp"

#include "algorithms/algorithm.hpp"
#include "engine/certificate/certificate.hpp"
#include "engine/certificate/certificate_check.hpp"
#include "engine/conjecture/sequence_families.hpp"
#include "engine/io/start.hpp"
#include "geometry/errors.hpp"
#include "schedulers/rng.hpp"

#include <cassert>
#include <stdexcept>

namespace ascat {

std::string to_string(SweepClass c) {
  switch (c) {
    case SweepClass::both: return "both";
    case SweepClass::neither: return "neither";
    case SweepClass::trap_set_only: return "trap-set-only";
    case SweepClass::counterexample_only: return "counterexample-only";
  }
  throw std::logic_error("unknown sweep class");
}

SweepClass parse_sweep_class(const std::string& s) {
  for (SweepClass c : {SweepClass::both, SweepClass::neither, SweepClass::trap_set_only, SweepClass::counterexample_only}) {
    if (to_string(c) == s) return c;
  }
  throw InputError("unknown sweep class '" + excerpt(s) + "'");
}

std::string sweep_search_command(const std::string& spec, const SweepSearch& s, const SweepBounds& bounds) {
  const std::string start = s.start == SweepStart::together ? "together" : "trap-start.json";
  return "ascat search --algorithm alg1 --u '" + spec + "' --robots " + std::to_string(s.robots) + " --start " + start +
         " --proposals " + to_string(bounds.proposals) + " --max-states " + std::to_string(bounds.max_states) +
         // The sweep's searches keep the robots labelled (SearchRequest's
         // default), which `ascat search` does not by default.
         " --symmetry none";
}

Configuration trap_start(const std::vector<Point>& points) {
  assert(!points.empty());
  Configuration c;
  c.push_back({points[0], points[0]});
  for (const Point& p : points) c.push_back({p, p});
  return c;
}

Json trap_start_json(const std::vector<Point>& points) {
  Json j = Json::array();
  for (const Robot& r : trap_start(points)) j.push_back(to_json(r));
  return j;
}

namespace {

/// The request `ascat search --algorithm alg1 --u SPEC --robots N --start
/// together --proposals P --max-states S` builds, with every other option
/// at its default (the similarity quotient, the integer-first path): what
/// sweep_search_command() prints must repeat it exactly.
struct GameSearch {
  std::unique_ptr<Algorithm> algorithm;
  SearchRequest request;
};

GameSearch game_search(const std::string& spec, int robots, const SweepBounds& bounds, const std::atomic<bool>* interrupt,
                       const Configuration* start = nullptr) {
  GameSearch g;
  AlgorithmSpec a;
  a.name = "alg1";
  a.params = {{"u", spec}};
  a.robots = robots;
  g.algorithm = make_algorithm(a);
  SearchRequest& r = g.request;
  r.question = questions().find("scatter");
  if (r.question == nullptr) throw std::logic_error("the scatter question is not registered");
  r.algorithm = g.algorithm.get();
  r.model = g.algorithm->requirements().defaults;
  Rng rng(1);
  r.start_spec = start ? "trap-start.json" : "together";
  r.start = start ? *start : make_start(r.start_spec, robots, r.model, rng);
  r.question->check_start(r.start);
  r.limits.max_states = bounds.max_states;
  r.proposals.set = bounds.proposals;
  r.progress = false;
  r.interrupt = interrupt;
  return g;
}

/// What `ascat verify` says of the certificate, from its JSON.
std::string check_document(const Json& doc, const std::atomic<bool>* interrupt) {
  try {
    CheckOptions o;
    o.interrupt = interrupt;
    const CheckResult c = check_certificate(certificate_from_json(doc, interrupt), o);
    return c.valid ? "VALID" : "INVALID: " + c.reason;
  } catch (const InputError& e) {
    return std::string("INVALID: ") + e.what();
  }
}

SweepClass classify(bool trap_set, bool counterexample) {
  if (trap_set) return counterexample ? SweepClass::both : SweepClass::trap_set_only;
  return counterexample ? SweepClass::counterexample_only : SweepClass::neither;
}

}  // namespace

SweepItemResult run_sweep_item(const std::string& spec, const SweepBounds& bounds, const std::atomic<bool>* interrupt) {
  SweepItemResult r;
  r.spec = spec;
  TrapSetOptions to;
  to.max_size = bounds.max_size;
  to.interrupt = interrupt;
  r.trap = find_trap_set(periodic_u_values(spec), to);
  if (r.trap.interrupted) {
    r.interrupted = true;
    return r;
  }
  // The search is complete, so its answer is only re-checked here (the
  // check is cheap); a set that fails it would be an internal error.
  if (r.trap.found()) r.trap_check = check_trap_set(r.trap.values, r.trap.points, r.trap.frames);
  const auto search = [&](SweepStart where, int n) {
    const Configuration start = where == SweepStart::trap_set ? trap_start(r.trap.points) : Configuration{};
    GameSearch g = game_search(spec, n, bounds, interrupt, where == SweepStart::trap_set ? &start : nullptr);
    const SearchOutcome o = run_search_request(std::move(g.request));
    if (o.stop == StopReason::interrupted) {
      r.interrupted = true;
      return;
    }
    r.searches.push_back({where, n, o.verdict, o.stats.states, o.complete});
    if (o.verdict != Verdict::counterexample) return;
    r.smallest_failing = n;
    if (o.findings.witness) {
      r.certificate = o.findings.witness->document;
      r.certificate_check = check_document(*r.certificate, interrupt);
    } else {
      // A limit stopped the certificate writer: the verdict stands on the
      // analysis, but there is nothing to re-check.
      r.certificate_check = "not written: " + to_string(o.stop);
    }
  };
  for (int n = 2; n <= bounds.robots && !r.smallest_failing && !r.interrupted; ++n) search(SweepStart::together, n);
  // A trap set of K points defeats Algorithm 1 with K + 1 robots placed on
  // it: every robot that computes is sent into the set, so some two
  // robots always share a point.  From `together`, with fewer robots, the
  // searches need not see it; from the trap start it is a small game.
  const int k = static_cast<int>(r.trap.points.size()) + 1;
  if (!r.smallest_failing && !r.interrupted && r.trap.found() && k <= kMaxRobots) search(SweepStart::trap_set, k);
  if (r.interrupted) return r;
  r.sweep_class = classify(r.trap.found(), r.smallest_failing.has_value());
  return r;
}

Json sweep_item_json(const SweepItemResult& r, const SweepBounds& bounds, bool with_certificate) {
  Json j;
  j["u"] = r.spec;
  j["values"] = r.trap.values.size();
  j["class"] = to_string(r.sweep_class);
  j["smallest_failing_robots"] = r.smallest_failing ? Json(*r.smallest_failing) : Json(nullptr);
  Json t = trap_set_json(r.trap, 0.0);
  t.erase("seconds");
  if (r.trap.found()) t["check"] = r.trap_check.empty() ? "VALID" : "INVALID: " + r.trap_check;
  j["trap_set"] = std::move(t);
  Json searches = Json::array();
  for (const SweepSearch& s : r.searches) {
    searches.push_back(Json{{"start", s.start == SweepStart::together ? "together" : "trap-set"},
                            {"robots", s.robots},
                            {"verdict", to_string(s.verdict)},
                            {"states", s.states},
                            {"complete", s.complete},
                            {"command", sweep_search_command(r.spec, s, bounds)}});
  }
  j["searches"] = std::move(searches);
  j["bounds"] = Json{{"robots", bounds.robots},
                     {"max_states", bounds.max_states},
                     {"max_size", bounds.max_size},
                     {"proposals", to_string(bounds.proposals)}};
  if (r.smallest_failing) j["certificate_check"] = r.certificate_check;
  if (with_certificate && r.certificate) j["certificate"] = *r.certificate;
  return j;
}

}  // namespace ascat
