#include "engine/explore/next_state_generator.hpp"

#include "geometry/errors.hpp"

#include <algorithm>

namespace ascat {

ArithmeticPath parse_arithmetic_path(const std::string& s) {
  if (s == "integer-first") return ArithmeticPath::integer_first;
  if (s == "exact") return ArithmeticPath::exact_only;
  throw InputError("unknown --arithmetic '" + excerpt(s) + "' (expected integer-first or exact)");
}

std::string to_string(ArithmeticPath p) { return p == ArithmeticPath::integer_first ? "integer-first" : "exact"; }

bool ExpandedAction::escape() const {
  if (sgn(action.residual) > 0) return true;
  for (const auto& t : targets) if (!t) return true;
  return false;
}

void Workspace::release() {
  fast.reset();
  actions = IntegerActions{};
  targets = {};
  keys = {};
  key_slots.release();
  patches = {};
  patch_slots.release();
  probability_ids.clear();
  position = {};
  positions = {};
  local_permutations = {};
  outcome_ids = {};
}

namespace {

std::uint64_t fnv_mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 1099511628211ULL; }
constexpr std::uint64_t kFnvBasis = 1469598103934665603ULL;
std::uint64_t finish_hash(std::uint64_t h) { return h ^ (h >> 29); }

/// Starts the key of an action in the pool: its length, then its header.
void begin_key(std::vector<std::uint64_t>& keys, int robot, bool compute, std::uint32_t residual,
               std::size_t outcomes) {
  keys.push_back(outcomes);
  keys.push_back((static_cast<std::uint64_t>(robot) << 33) | (static_cast<std::uint64_t>(compute) << 32) | residual);
}

/// One outcome of the key being built: its target (0 when dropped) and its
/// probability id.
std::uint64_t key_entry(const std::optional<StateId>& id, std::uint32_t probability) {
  return (static_cast<std::uint64_t>(id ? *id + 1ULL : 0ULL) << 32) | probability;
}

/// The rule that keeps the first of equal actions, for both paths: the key
/// begun at `at` (outcomes in any order) is kept when no equal key was kept
/// before it in this state; a repeated key is removed from the pool.
bool first_of_equal(std::vector<std::uint64_t>& keys, IdTable& table, std::size_t at) {
  std::sort(keys.begin() + static_cast<std::ptrdiff_t>(at) + 2, keys.end());
  std::uint64_t h = kFnvBasis;
  for (std::size_t i = at; i < keys.size(); ++i) h = fnv_mix(h, keys[i]);
  const std::size_t len = keys.size() - at;
  const std::uint64_t hash = finish_hash(h);
  const std::size_t slot = table.probe(hash, [&](std::uint32_t other) {
    return keys[other] == keys[at] && std::equal(keys.begin() + other, keys.begin() + other + len, keys.begin() + at);
  });
  if (table.at(slot) != IdTable::kEmpty) {
    keys.resize(at);
    return false;
  }
  table.set(slot, static_cast<std::uint32_t>(at), hash);
  return true;
}

}  // namespace

std::optional<StateId> NextStateGenerator::found(std::optional<StateId> id, Workspace& w) const {
  if (!id) {
    for (std::size_t k = 0; k < w.position.size(); ++k) w.position[k] = static_cast<std::uint16_t>(k);
  }
  return id;
}

void NextStateGenerator::reset_keys(Workspace& w) const {
  w.local_permutations.clear();
  w.outcome_ids.clear();
}

std::uint32_t NextStateGenerator::local_permutation(Workspace& w) const {
  // A state's successors have few distinct permutations (at most n!, a
  // handful in practice), so a linear search is the cheapest table.
  const std::size_t n = w.position.size();
  const std::size_t count = n == 0 ? 0 : w.local_permutations.size() / n;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::equal(w.position.begin(), w.position.end(), w.local_permutations.begin() + static_cast<std::ptrdiff_t>(i * n))) {
      return static_cast<std::uint32_t>(i);
    }
  }
  w.local_permutations.insert(w.local_permutations.end(), w.position.begin(), w.position.end());
  return static_cast<std::uint32_t>(count);
}

std::uint32_t NextStateGenerator::outcome_key(std::uint32_t probability, std::uint32_t permutation,
                                              Workspace& w) const {
  if (symmetry_ == RobotSymmetry::none) return probability;
  const std::uint64_t pair = (static_cast<std::uint64_t>(probability) << 32) | permutation;
  return w.outcome_ids.emplace(pair, static_cast<std::uint32_t>(w.outcome_ids.size())).first->second;
}

void NextStateGenerator::expand(std::string_view bytes, std::size_t robots, const IdOf& id_of, bool exact_needed,
                                Workspace& w, const std::function<void(const ActionRecord&)>& sink) const {
  // The store may grow while this state is expanded: work on a copy.
  w.state_bytes.assign(bytes);
  if (integer_ && !exact_needed && decode_integer_configuration(w.state_bytes, robots, w.parent)) {
    if (!w.fast) {
      w.fast.emplace(gen_.model(), gen_.algorithm(), gen_.proposals(), gen_.expansion());
      ++w.value_table;
    }
    // expand_integer() gives up, if at all, before it records anything.
    if (expand_integer(w.parent, id_of, w, sink)) {
      ++w.integer_states;
      return;
    }
  }
  const Configuration c = decode_configuration(w.state_bytes, robots);
  for (const ExpandedAction& a : expand_exact(c, id_of, false, w)) {
    ActionRecord r;
    r.robot = robot_of(a.action.step);
    r.compute = std::holds_alternative<LookCompute>(a.action.step);
    r.truncated = sgn(a.action.residual) > 0;
    r.targets = a.targets.data();
    r.count = a.targets.size();
    w.probabilities.clear();
    w.coins = 0;
    for (const GeneratedOutcome& o : a.action.outcomes) {
      w.probabilities.push_back(&o.probability);
      w.coins += o.probability * o.coins;
    }
    r.probabilities = w.probabilities.data();
    r.residual = &a.action.residual;
    r.coins = &w.coins;
    r.positions = a.positions.empty() ? nullptr : a.positions.data();
    r.exact = &a;
    sink(r);
  }
}

std::vector<ExpandedAction> NextStateGenerator::expand_exact(const Configuration& c, const IdOf& id_of,
                                                             bool with_maps, Workspace& w) const {
  std::vector<ExpandedAction> out;
  std::vector<GeneratedAction> generated = gen_.actions(c);
  out.reserve(generated.size());
  // Successors are encoded as patches of the parent's integers when they
  // fit, except on the exact path: it is the reference the integer encoder
  // is checked against, so it must not use it.
  const std::optional<IntegerConfiguration> ic =
      path_ == ArithmeticPath::integer_first ? to_integer_configuration(c) : std::nullopt;
  w.keys.clear();
  w.key_slots.reset(generated.size());
  w.probability_ids.clear();
  reset_keys(w);
  const bool symmetric = symmetry_ == RobotSymmetry::robots;
  auto probability_id = [&](const Rational& p) {
    return w.probability_ids.emplace(p, static_cast<std::uint32_t>(w.probability_ids.size())).first->second;
  };
  for (GeneratedAction& a : generated) {
    poll_stop();
    ExpandedAction e;
    e.targets.reserve(a.outcomes.size());
    const int k = robot_of(a.step);
    const std::size_t at = w.keys.size();
    begin_key(w.keys, k, std::holds_alternative<LookCompute>(a.step), probability_id(a.residual), a.outcomes.size());
    for (const GeneratedOutcome& o : a.outcomes) {
      const std::optional<StateId> id = successor_id(c, ic, k, o.robot, id_of, w);
      e.targets.push_back(id);
      std::uint32_t permutation = 0;
      if (symmetric) {
        e.positions.insert(e.positions.end(), w.position.begin(), w.position.end());
        permutation = local_permutation(w);
      }
      if (with_maps) {
        e.maps.push_back(symmetric ? symmetric_canonical_form(successor(c, a, o), quotient_).map
                                   : canonical_form(successor(c, a, o), quotient_).map);
      }
      w.keys.push_back(key_entry(id, outcome_key(probability_id(o.probability), permutation, w)));
    }
    if (!first_of_equal(w.keys, w.key_slots, at)) continue;
    e.action = std::move(a);
    out.push_back(std::move(e));
  }
  return out;
}

bool NextStateGenerator::expand_integer(const IntegerConfiguration& c, const IdOf& id_of, Workspace& w,
                                        const std::function<void(const ActionRecord&)>& sink) const {
  // All proposals are computed before the first successor is looked up, so
  // giving up here leaves the store and the caller's records untouched.
  if (!w.fast->actions(c, w.actions)) return false;
  w.keys.clear();
  w.key_slots.reset(w.actions.actions.size());
  reset_keys(w);
  const bool symmetric = symmetry_ == RobotSymmetry::robots;
  // Many frames send an outcome to the same point (every frame that makes
  // some outcome land on a given point of interest), so equal patches are
  // frequent: their successor is encoded and looked up once per state.
  w.patch_slots.reset(w.actions.outcomes.size());
  w.patches.clear();
  for (const IntegerAction& a : w.actions.actions) {
    w.targets.clear();
    w.probabilities.clear();
    w.integer_ids.clear();
    w.positions.clear();
    const std::size_t at = w.keys.size();
    begin_key(w.keys, a.robot, a.compute, a.residual, a.end - a.begin);
    for (std::uint32_t i = a.begin; i < a.end; ++i) {
      const IntegerOutcome& o = w.actions.outcomes[i];
      std::uint32_t permutation = 0;
      const std::optional<StateId> id = patch_id(c, a.robot, o, id_of, w, permutation);
      w.targets.push_back(id);
      w.probabilities.push_back(&w.fast->probability(o.probability));
      w.integer_ids.push_back(o.probability);
      if (symmetric) {
        const std::size_t n = c.points.size() / 2;
        const auto from = w.local_permutations.begin() + static_cast<std::ptrdiff_t>(permutation * n);
        w.positions.insert(w.positions.end(), from, from + static_cast<std::ptrdiff_t>(n));
      }
      w.keys.push_back(key_entry(id, outcome_key(o.probability, permutation, w)));
    }
    if (!first_of_equal(w.keys, w.key_slots, at)) continue;
    ActionRecord r;
    r.robot = a.robot;
    r.compute = a.compute;
    r.truncated = w.fast->positive(a.residual);
    r.targets = w.targets.data();
    r.count = w.targets.size();
    r.probabilities = w.probabilities.data();
    r.residual = &w.fast->probability(a.residual);
    r.coins = &w.fast->probability(a.coins);
    r.value_table = w.value_table;
    r.probability_ids = w.integer_ids.data();
    r.residual_id = a.residual;
    r.coins_id = a.coins;
    r.positions = symmetric ? w.positions.data() : nullptr;
    sink(r);
  }
  return true;
}

std::optional<StateId> NextStateGenerator::patch_id(const IntegerConfiguration& c, int robot, const IntegerOutcome& o,
                                                    const IdOf& id_of, Workspace& w,
                                                    std::uint32_t& permutation) const {
  std::uint64_t h = kFnvBasis;
  for (const std::int64_t v : {static_cast<std::int64_t>(robot), o.mult, o.l.x, o.l.y, o.d.x, o.d.y}) {
    h = fnv_mix(h, static_cast<std::uint64_t>(v));
  }
  const std::uint64_t hash = finish_hash(h);
  const std::size_t slot = w.patch_slots.probe(hash, [&](std::uint32_t i) {
    const Workspace::Patch& p = w.patches[i];
    return p.robot == robot && p.outcome.mult == o.mult && p.outcome.l == o.l && p.outcome.d == o.d;
  });
  if (w.patch_slots.at(slot) != IdTable::kEmpty) {
    const Workspace::Patch& p = w.patches[w.patch_slots.at(slot)];
    permutation = p.permutation;
    return p.id;
  }
  bool exact = false;
  const std::optional<StateId> id = successor_id(c, robot, o, id_of, w, &exact);
  w.exact_fallbacks += exact;
  permutation = symmetry_ == RobotSymmetry::robots ? local_permutation(w) : 0;
  w.patch_slots.set(slot, static_cast<std::uint32_t>(w.patches.size()), hash);
  w.patches.push_back({robot, o, id, permutation});
  return id;
}

std::optional<StateId> NextStateGenerator::successor_id(const IntegerConfiguration& c, int k, const IntegerOutcome& o,
                                                        const IdOf& id_of, Workspace& w, bool* exact) const {
  const std::size_t kk = 2 * static_cast<std::size_t>(k);
  IntegerConfiguration& s = w.successor;
  w.encoding.clear();
  IntegerEncoding r = IntegerEncoding::overflow;
  try {
    s.points.resize(c.points.size());
    if (o.mult == 1) {
      s.den = c.den;
      std::copy(c.points.begin(), c.points.end(), s.points.begin());
    } else {
      s.den = checked::narrow(checked::mul(c.den, o.mult));
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        if (i == kk || i == kk + 1) continue;
        s.points[i] = {checked::narrow(checked::mul(c.points[i].x, o.mult)),
                       checked::narrow(checked::mul(c.points[i].y, o.mult))};
      }
    }
    s.points[kk] = o.l;
    s.points[kk + 1] = o.d;
    r = encode_canonical(s, quotient_, symmetry_, max_coord_bits_, w.encoding, w.position);
  } catch (const IntegerOverflow&) {
  }
  if (r == IntegerEncoding::within) return found(id_of(w.encoding), w);
  if (r == IntegerEncoding::too_large) return found(std::nullopt, w);
  // A value left the integer ranges: the same successor in GMP rationals.
  if (exact) *exact = true;
  const mpz_class den = mpz_class(static_cast<long>(c.den)) * static_cast<long>(o.mult);
  auto value = [&](std::int64_t v) {
    Rational q(mpz_class(static_cast<long>(v)), den);
    q.canonicalize();
    return q;
  };
  const Robot robot{Point(value(o.l.x), value(o.l.y)), Point(value(o.d.x), value(o.d.y))};
  return exact_successor_id(to_configuration(c), k, robot, id_of, w);
}

std::optional<StateId> NextStateGenerator::exact_successor_id(Configuration c, int k, const Robot& r,
                                                              const IdOf& id_of, Workspace& w) const {
  c[static_cast<std::size_t>(k)] = r;
  w.encoding.clear();
  if (encode_canonical(c, quotient_, symmetry_, w.encoding, w.position) <= max_coord_bits_) {
    return found(id_of(w.encoding), w);
  }
  return found(std::nullopt, w);
}

std::optional<StateId> NextStateGenerator::successor_id(const Configuration& c,
                                                        const std::optional<IntegerConfiguration>& ic, int k,
                                                        const Robot& r, const IdOf& id_of, Workspace& w) const {
  if (ic) {
    // The robot's new l and d over a multiple of the parent's denominator.
    auto fits = [](const mpz_class& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) < 61; };
    bool ok = true;
    mpz_class den(static_cast<long>(ic->den));
    for (const Rational* v : {&r.l.x, &r.l.y, &r.d.x, &r.d.y}) {
      if (!fits(v->get_den())) { ok = false; break; }
      mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), v->get_den_mpz_t());
    }
    if (ok && fits(den)) {
      IntegerOutcome o;
      o.mult = mpz_class(den / static_cast<long>(ic->den)).get_si();
      std::int64_t parts[4];
      const Rational* vs[4] = {&r.l.x, &r.l.y, &r.d.x, &r.d.y};
      for (int i = 0; i < 4 && ok; ++i) {
        const mpz_class v = vs[i]->get_num() * (den / vs[i]->get_den());
        ok = fits(v);
        if (ok) parts[i] = v.get_si();
      }
      if (ok) {
        o.l = {parts[0], parts[1]};
        o.d = {parts[2], parts[3]};
        return successor_id(*ic, k, o, id_of, w, nullptr);
      }
    }
  }
  return exact_successor_id(c, k, r, id_of, w);
}

}  // namespace ascat
