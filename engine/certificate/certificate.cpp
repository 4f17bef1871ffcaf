// Reading and writing `ascat-witness/1` (docs/certificates.md).  Every
// object of the document has one reader and one writer here, next to each
// other, so that a field cannot be spelled one way when written and another
// when read.  Readers name the offending field by its path in the document
// (`strategy[1].actions[0].to`); the messages are part of the interface
// (`ascat verify` prints them, tests check them).
#include "engine/certificate/certificate.hpp"

#include "geometry/errors.hpp"

#include <memory>

namespace ascat {

namespace {

std::string at(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }

/// The member `name` of `j`, which must be an object.
const Json& member(const Json& j, const char* name, const std::string& where) {
  return field(object_from_json(j, where), name, where);
}

const Json& array_member(const Json& j, const char* name, const std::string& where) {
  const Json& a = member(j, name, where);
  if (!a.is_array()) throw InputError(where + "." + name + ": expected an array, got " + describe_json(a));
  return a;
}

/// Polls the interrupt flag: a relaxed load per value read, which costs
/// nothing next to parsing its rationals.
void poll(const std::atomic<bool>* interrupt) {
  if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) throw Interrupted();
}

std::uint64_t state_id_from_json(const Json& j, const std::string& where) {
  return static_cast<std::uint64_t>(
      integer_from_json(j, where, 0, static_cast<std::int64_t>(kMaxCertificateStateId)));
}

/// A robot index: 0 to model.robots - 1.
int robot_index_from_json(const Json& j, int robots, const std::string& where) {
  return static_cast<int>(integer_from_json(j, where, 0, robots - 1));
}

Configuration robots_from_json(const Json& j, int robots, const std::string& where) {
  Configuration c = configuration_from_json(j, where);
  if (static_cast<long long>(c.size()) != robots) {
    throw InputError(where + ": " + std::to_string(c.size()) + " robots, but model.robots is " +
                     std::to_string(robots));
  }
  return c;
}

// -- state references and outcomes ------------------------------------------

StateRef state_ref_from_json(const Json& j, const std::string& where) {
  StateRef r;
  r.state = state_id_from_json(member(j, "state", where), where + ".state");
  r.map = similarity_from_json(field(j, "map", where), where + ".map");
  return r;
}

Json state_ref_to_json(const StateRef& r) { return Json{{"state", r.state}, {"map", to_json(r.map)}}; }

void read_drawn(const Json& j, const std::string& where, DrawnOutcome& o) {
  o.probability = rational_from_json(member(j, "probability", where), where + ".probability");
  o.destination = point_from_json(field(j, "destination", where), where + ".destination");
  // "coins" is informational: kept as written, never interpreted.
  if (const auto it = j.find("coins"); it != j.end()) o.coins = *it;
}

Json drawn_to_json(const DrawnOutcome& o) {
  Json j{{"probability", to_json(o.probability)}, {"destination", to_json(o.destination)}};
  if (!o.coins.is_null()) j["coins"] = o.coins;
  return j;
}

// -- actions and prefix steps -------------------------------------------------
// An action and a prefix step begin alike (kind, robot) and a move step is
// read alike in both; they differ in `outcomes` / `outcome` and `next`.

enum class Kind { compute, move };

Kind kind_from_json(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected \"compute\" or \"move\", got " + describe_json(j));
  const std::string& k = j.get_ref<const std::string&>();
  if (k == "compute") return Kind::compute;
  if (k == "move") return Kind::move;
  throw InputError(where + ": unknown kind '" + excerpt(k) + "' (expected \"compute\" or \"move\")");
}

struct Head {
  Kind kind;
  int robot;
};

Head head_from_json(const Json& j, int robots, const std::string& where) {
  const Kind kind = kind_from_json(member(j, "kind", where), where + ".kind");
  return {kind, robot_index_from_json(field(j, "robot", where), robots, where + ".robot")};
}

LookCompute look_compute_from_json(const Json& j, int robot, const std::string& where) {
  return {robot, frame_from_json(field(j, "frame", where), where + ".frame")};
}

MoveStep move_step_from_json(const Json& j, int robot, const std::string& where) {
  MoveStep m;
  m.robot = robot;
  m.to = point_from_json(field(j, "to", where), where + ".to");
  m.interrupt = boolean_from_json(field(j, "interrupt", where), where + ".interrupt") ? Interrupt::yes : Interrupt::no;
  return m;
}

Json step_to_json(const LookCompute& s) { return Json{{"kind", "compute"}, {"robot", s.robot}, {"frame", to_json(s.frame)}}; }

Json step_to_json(const MoveStep& s) {
  return Json{{"kind", "move"}, {"robot", s.robot}, {"to", to_json(s.to)}, {"interrupt", s.interrupt == Interrupt::yes}};
}

ListedAction action_from_json(const Json& j, int robots, const std::string& where,
                              const std::atomic<bool>* interrupt) {
  const Head h = head_from_json(j, robots, where);
  if (h.kind == Kind::move) {
    MoveAction m{move_step_from_json(j, h.robot, where), {}};
    m.next = state_ref_from_json(field(j, "next", where), where + ".next");
    return m;
  }
  ComputeAction c{look_compute_from_json(j, h.robot, where), {}};
  const Json& outs = array_member(j, "outcomes", where);
  c.outcomes.reserve(outs.size());
  for (std::size_t i = 0; i < outs.size(); ++i) {
    poll(interrupt);
    const std::string w = at(where + ".outcomes", i);
    ListedOutcome& o = c.outcomes.emplace_back();
    read_drawn(outs[i], w, o);
    o.next = state_ref_from_json(field(outs[i], "next", w), w + ".next");
  }
  return c;
}

Json action_to_json(const ListedAction& a) {
  if (const auto* m = std::get_if<MoveAction>(&a)) {
    Json j = step_to_json(m->step);
    j["next"] = state_ref_to_json(m->next);
    return j;
  }
  const auto& c = std::get<ComputeAction>(a);
  Json outs = Json::array();
  for (const ListedOutcome& o : c.outcomes) {
    Json jo = drawn_to_json(o);
    jo["next"] = state_ref_to_json(o.next);
    outs.push_back(std::move(jo));
  }
  Json j = step_to_json(c.step);
  j["outcomes"] = std::move(outs);
  return j;
}

Json prefix_step_to_json(const PrefixStep& s) {
  if (const auto* m = std::get_if<MoveStep>(&s)) return step_to_json(*m);
  const auto& c = std::get<PrefixCompute>(s);
  Json j = step_to_json(c.step);
  j["outcome"] = drawn_to_json(c.outcome);
  return j;
}

// -- the document ---------------------------------------------------------------

void read_algorithm(const Json& doc, Certificate& c) {
  const Json& alg = field(doc, "algorithm", "certificate");
  const Json& name = member(alg, "name", "algorithm");
  if (!name.is_string()) throw InputError("algorithm.name: expected a string, got " + describe_json(name));
  c.algorithm.name = name.get<std::string>();
  const Json& params = field(alg, "params", "algorithm");
  if (!params.is_object()) {
    throw InputError("algorithm.params: expected an object of strings, got " + describe_json(params));
  }
  for (const auto& [k, v] : params.items()) {
    if (!v.is_string()) throw InputError("algorithm.params." + excerpt(k) + ": expected a string, got " + describe_json(v));
    c.algorithm.params[k] = v.get<std::string>();
  }
  c.algorithm.robots = c.robots;
}

void read_states(const Json& doc, Certificate& c, const std::atomic<bool>* interrupt) {
  const Json& states = array_member(doc, "states", "certificate");
  c.states.reserve(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string w = at("states", i);
    poll(interrupt);
    ListedState& s = c.states.emplace_back();
    s.id = state_id_from_json(member(states[i], "id", w), w + ".id");
    s.robots = robots_from_json(field(states[i], "robots", w), c.robots, w + ".robots");
  }
}

void read_strategy(const Json& doc, Certificate& c, const std::atomic<bool>* interrupt) {
  const Json& strategy = array_member(doc, "strategy", "certificate");
  c.strategy.reserve(strategy.size());
  for (std::size_t i = 0; i < strategy.size(); ++i) {
    const std::string w = at("strategy", i);
    StrategyEntry& e = c.strategy.emplace_back();
    e.state = state_id_from_json(member(strategy[i], "state", w), w + ".state");
    const Json& actions = array_member(strategy[i], "actions", w);
    e.actions.reserve(actions.size());
    for (std::size_t k = 0; k < actions.size(); ++k) {
      poll(interrupt);
      e.actions.push_back(action_from_json(actions[k], c.robots, at(w + ".actions", k), interrupt));
    }
  }
}

/// Reads `doc` into `c`, field by field in document order, so that the
/// first malformed field is the one reported.
void read_certificate(const Json& doc, Certificate& c, const std::atomic<bool>* interrupt) {
  if (!doc.is_object()) throw InputError("certificate: expected a JSON object, got " + describe_json(doc));
  const Json& format = field(doc, "format", "certificate");
  if (!format.is_string() || format.get_ref<const std::string&>() != kCertificateFormat) {
    throw InputError(std::string("format: expected \"") + kCertificateFormat + "\", got " + describe_json(format));
  }
  c.model = model_from_json(field(doc, "model", "certificate"), c.robots, "model");
  read_algorithm(doc, c);
  c.initial = robots_from_json(field(doc, "initial", "certificate"), c.robots, "initial");
  const Json& prefix = array_member(doc, "prefix", "certificate");
  c.prefix.reserve(prefix.size());
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    poll(interrupt);
    c.prefix.push_back(prefix_step_from_json(prefix[i], c.robots, at("prefix", i)));
  }
  c.entry = state_ref_from_json(field(doc, "entry", "certificate"), "entry");
  read_states(doc, c, interrupt);
  read_strategy(doc, c, interrupt);
  if (const auto it = doc.find("stats"); it != doc.end()) c.stats = *it;
}

}  // namespace

PrefixStep prefix_step_from_json(const Json& step, int robots, const std::string& where) {
  const Head h = head_from_json(step, robots, where);
  if (h.kind == Kind::move) return move_step_from_json(step, h.robot, where);
  PrefixCompute c{look_compute_from_json(step, h.robot, where), {}};
  read_drawn(field(step, "outcome", where), where + ".outcome", c.outcome);
  return c;
}

Certificate certificate_from_json(const Json& doc, const std::atomic<bool>* interrupt) {
  // An interrupted read frees what it built as the exception passes.
  Certificate c;
  read_certificate(doc, c, interrupt);
  return c;
}

Json certificate_to_json(const Certificate& c) {
  Json params = Json::object();
  for (const auto& [k, v] : c.algorithm.params) params[k] = v;
  Json prefix = Json::array(), states = Json::array(), strategy = Json::array();
  for (const PrefixStep& s : c.prefix) prefix.push_back(prefix_step_to_json(s));
  for (const ListedState& s : c.states) states.push_back(Json{{"id", s.id}, {"robots", to_json(s.robots)}});
  for (const StrategyEntry& e : c.strategy) {
    Json actions = Json::array();
    for (const ListedAction& a : e.actions) actions.push_back(action_to_json(a));
    strategy.push_back(Json{{"state", e.state}, {"actions", std::move(actions)}});
  }
  Json doc;
  doc["format"] = kCertificateFormat;
  doc["model"] = model_to_json(c.model, c.robots);
  doc["algorithm"] = Json{{"name", c.algorithm.name}, {"params", std::move(params)}};
  doc["initial"] = to_json(c.initial);
  doc["prefix"] = std::move(prefix);
  doc["entry"] = state_ref_to_json(c.entry);
  doc["states"] = std::move(states);
  doc["strategy"] = std::move(strategy);
  if (!c.stats.is_null()) doc["stats"] = c.stats;
  return doc;
}

}  // namespace ascat
