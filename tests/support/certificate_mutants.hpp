#pragma once
// Systematic, deterministic mutations of a certificate, and a sound test of
// equivalence for the mutants a checker accepts (tests/engine/
// certificate_check_test.cpp runs them all through the checker API,
// tests/cli/verify_cli_test.cpp a sample through `ascat verify`).
//
// A mutant is the text of a whole file.  Tree mutants change one node of the
// parsed document: every string, number and boolean gets the mutations that
// change its value (each digit, the sign, numerator and denominator,
// coordinates, +-1), every array loses, repeats and swaps its elements;
// the first two nodes of each kind (`/states/*/robots/*/l`) also get the
// spelling and type mutations (a plus sign, an unreduced rational, a float
// for an integer, out-of-range integers, 100 000 digits, a dropped or an
// unknown field, ...).  Text mutants cut the file or splice bad JSON into it.
//
// A mutant the checker accepts must be *equivalent* to the original
// (equivalent_certificates() below).  Anything else accepted is a checker
// bug, unless the test lists it as a known true variant.
#include "engine/io/json_io.hpp"
#include "geometry/errors.hpp"
#include "geometry/similarity.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ascat::test {

struct Mutant {
  std::string name;     ///< where and what, e.g. "/strategy/0/actions/1/robot: +1"
  std::string text;     ///< the whole mutated file
  std::string pointer;  ///< the JSON pointer of the changed node (tree mutants), else empty
  /// True when the mutation keeps the meaning by construction (an unreduced
  /// rational, an unknown extra field, a changed `coins`): the checker must
  /// accept it.
  bool equivalent = false;
};

namespace mutants_detail {

using Pointer = nlohmann::json_pointer<std::string>;

/// Whether `parse` accepts `s` (rather than throwing InputError).
template <class Parse>
bool parses(Parse parse, const std::string& s) {
  try {
    parse(s);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

inline bool is_rational_text(const std::string& s) { return parses([](const std::string& t) { return parse_rational(t); }, s); }
inline bool is_point_text(const std::string& s) { return parses([](const std::string& t) { return parse_point(t); }, s); }

using Edits = std::vector<std::pair<std::string, std::string>>;

inline Edits rational_value_edits(const std::string& s) {
  Edits out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') continue;
    std::string t = s;
    t[i] = static_cast<char>('0' + (s[i] - '0' + 1) % 10);
    out.push_back({"digit " + std::to_string(i) + " +1", t});
  }
  out.push_back({"negated", s[0] == '-' ? s.substr(1) : "-" + s});
  const std::string sign = s[0] == '-' ? "-" : "";
  const std::string body = s[0] == '-' ? s.substr(1) : s;
  const auto slash = body.find('/');
  if (slash != std::string::npos) {
    out.push_back({"numerator and denominator swapped", sign + body.substr(slash + 1) + "/" + body.substr(0, slash)});
    out.push_back({"denominator dropped", sign + body.substr(0, slash)});
  } else {
    out.push_back({"inverted", sign + "1/" + body});
  }
  return out;
}

/// Value mutations of one rational spelling: those that change the value
/// ("-0" for "0" does not, and is left out).
inline Edits rational_values(const std::string& s) {
  Edits all = rational_value_edits(s), out;
  const Rational q = parse_rational(s);
  for (auto& e : all) {
    try {
      if (parse_rational(e.second) == q) continue;
    } catch (const InputError&) {
    }
    out.push_back(std::move(e));
  }
  return out;
}

/// Spelling mutations of one rational (the text leaves the grammar).
inline Edits rational_spellings(const std::string& s) {
  const auto slash = s.find('/');
  return {{"over zero", slash == std::string::npos ? s + "/0" : s.substr(0, slash) + "/0"},
          {"plus sign", "+" + (s[0] == '-' ? s.substr(1) : s)},
          {"leading space", " " + s},
          {"negative denominator", slash == std::string::npos ? s + "/-1" : s.substr(0, slash + 1) + "-" + s.substr(slash + 1)},
          {"decimal", s + ".0"},
          {"exponent", s + "e0"},
          {"empty", ""},
          {"100000 digits", std::string(100000, '7')}};
}

/// The same value, spelled unreduced (3p/3q).
inline std::string unreduced(const std::string& s) {
  const Rational q = parse_rational(s);
  return mpz_class(3 * q.get_num()).get_str() + "/" + mpz_class(3 * q.get_den()).get_str();
}

/// `/states/3/robots/1/l` -> `/states/*/robots/*/l`.
inline std::string kind_of(const Pointer& at) {
  std::string k;
  Pointer p = at;
  std::vector<std::string> parts;
  while (!p.empty()) {
    parts.push_back(p.back());
    p.pop_back();
  }
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    const bool index = !it->empty() && std::all_of(it->begin(), it->end(), [](char c) { return c >= '0' && c <= '9'; });
    k += "/" + (index ? std::string("*") : *it);
  }
  return k;
}

class TreeMutator {
public:
  explicit TreeMutator(const Json& doc) : doc_(doc) {}

  std::vector<Mutant> run() {
    visit(Pointer(), doc_);
    return std::move(out_);
  }

private:
  void emit(const Pointer& at, const std::string& what, Json replacement, bool equivalent = false) {
    Json d = doc_;
    d[at] = std::move(replacement);
    out_.push_back({at.to_string() + ": " + what, d.dump(1), at.to_string(), equivalent});
  }

  void emit_doc(const Pointer& at, const std::string& what, const Json& d, bool equivalent = false) {
    out_.push_back({at.to_string() + ": " + what, d.dump(1), at.to_string(), equivalent});
  }

  /// Spelling and type mutations go to the first two nodes of each kind only:
  /// they exercise the reader, which treats every node of a kind alike.
  bool first_of_kind(const Pointer& at) { return ++seen_[kind_of(at)] <= 2; }

  void visit(const Pointer& at, const Json& node) {
    const std::string path = at.to_string();
    // Informational values: any change keeps the meaning.
    const bool info = (!at.empty() && at.back() == "coins") || path.rfind("/stats", 0) == 0 ||
                      path.find("/coins/") != std::string::npos;
    const bool first = first_of_kind(at);
    switch (node.type()) {
      case Json::value_t::string: visit_string(at, node.get<std::string>(), info, first); break;
      case Json::value_t::number_integer:
      case Json::value_t::number_unsigned: visit_integer(at, node, info, first); break;
      case Json::value_t::number_float:
        emit(at, "float +1", node.get<double>() + 1, info);
        if (first) emit(at, "float as string", std::to_string(node.get<double>()), info);
        break;
      case Json::value_t::boolean:
        emit(at, "flipped", !node.get<bool>(), info);
        if (first) {
          emit(at, "as integer", node.get<bool>() ? 1 : 0, info);
          emit(at, "as string", node.get<bool>() ? "true" : "false", info);
        }
        break;
      case Json::value_t::object: visit_object(at, node, info, first); break;
      case Json::value_t::array: visit_array(at, node, info, first); break;
      default: break;
    }
    if (first && !at.empty() && !node.is_null()) emit(at, "null", nullptr, info);
  }

  void visit_string(const Pointer& at, const std::string& s, bool info, bool first) {
    if (is_rational_text(s)) {
      for (auto& [what, t] : rational_values(s)) emit(at, what, t, info);
      if (first) {
        for (auto& [what, t] : rational_spellings(s)) emit(at, what, t, info);
      }
      if (first) emit(at, "unreduced", unreduced(s), true);
    } else if (is_point_text(s)) {
      const auto comma = s.find(',');
      const std::string x = s.substr(0, comma), y = s.substr(comma + 1);
      for (auto& [what, t] : rational_values(x)) emit(at, "x " + what, t + "," + y, info);
      for (auto& [what, t] : rational_values(y)) emit(at, "y " + what, x + "," + t, info);
      if (x != y) emit(at, "coordinates swapped", y + "," + x, info);
      if (first) {
        for (auto& [what, t] : rational_spellings(x)) emit(at, "x " + what, t + "," + y, info);
        for (auto& [what, t] : rational_spellings(y)) emit(at, "y " + what, x + "," + t, info);
        emit(at, "third coordinate", s + ",0", info);
        emit(at, "semicolon", x + ";" + y, info);
        emit(at, "space after comma", x + ", " + y, info);
      }
      if (first) emit(at, "unreduced", unreduced(x) + "," + unreduced(y), true);
    } else {
      emit(at, "appended x", s + "x", info);
      emit(at, "empty", "", info);
      std::string upper = s;
      if (!upper.empty() && upper[0] >= 'a' && upper[0] <= 'z') {
        upper[0] = static_cast<char>(upper[0] - 'a' + 'A');
        emit(at, "capitalised", upper, info);
      }
    }
    if (first) {
      emit(at, "as number", 1, info);
      emit(at, "as array", Json::array({s}), info);
    }
  }

  void visit_integer(const Pointer& at, const Json& node, bool info, bool first) {
    const std::int64_t v = node.get<std::int64_t>();
    emit(at, "+1", v + 1, info);
    emit(at, "-1", v - 1, info);
    if (v != 0) emit(at, "negated", -v, info);
    if (!first) return;
    emit(at, "2^31", std::int64_t{1} << 31, info);
    emit(at, "2^32 + v (v in 32 bits)", (std::int64_t{1} << 32) + v, info);
    emit(at, "2^53", std::int64_t{1} << 53, info);
    emit(at, "2^63 - 1", INT64_MAX, info);
    emit(at, "-2^63", INT64_MIN, info);
    emit(at, "2^64 - 1", UINT64_MAX, info);
    emit(at, "as float", static_cast<double>(v), info);
    emit(at, "plus a half", static_cast<double>(v) + 0.5, info);
    emit(at, "as string", std::to_string(v), info);
    emit(at, "as boolean", v != 0, info);
  }

  void visit_object(const Pointer& at, const Json& node, bool info, bool first) {
    if (first) {
      for (const auto& [k, v] : node.items()) {
        Json d = doc_;
        d[at].erase(k);
        const bool drop_info = info || k == "coins" || (at.empty() && k == "stats");
        emit_doc(at, "field '" + k + "' dropped", d, drop_info);
      }
      // Unknown fields are ignored, except among the algorithm's
      // parameters, which the algorithm reads.
      Json d = doc_;
      d[at]["x-unknown"] = Json::array({1, "2"});
      emit_doc(at, "unknown field added", d, at.to_string() != "/algorithm/params");
      if (!at.empty()) emit(at, "as array", Json::array(), info);
    }
    for (const auto& [k, v] : node.items()) visit(at / k, v);
  }

  void visit_array(const Pointer& at, const Json& node, bool info, bool first) {
    const std::size_t n = node.size();
    for (std::size_t i = 0; i < n; ++i) {
      Json d = doc_;
      d[at].erase(i);
      emit_doc(at, "element " + std::to_string(i) + " dropped", d, info);
      Json e = doc_;
      e[at].insert(e[at].begin() + static_cast<std::ptrdiff_t>(i), node[i]);
      emit_doc(at, "element " + std::to_string(i) + " duplicated", e, info);
      if (i + 1 < n && node[i] != node[i + 1]) {
        Json s = doc_;
        std::swap(s[at][i], s[at][i + 1]);
        emit_doc(at, "elements " + std::to_string(i) + " and " + std::to_string(i + 1) + " swapped", s, info);
      }
    }
    if (first) {
      if (n > 0) emit(at, "emptied", Json::array(), info);
      Json d = doc_;
      d[at].push_back(nullptr);
      emit_doc(at, "null appended", d, info);
      if (!at.empty()) emit(at, "as object", Json::object(), info);
    }
    for (std::size_t i = 0; i < n; ++i) visit(at / i, node[i]);
  }

  const Json& doc_;
  std::vector<Mutant> out_;
  std::map<std::string, int> seen_;
};

inline void add_text(std::vector<Mutant>& out, std::string name, std::string text, bool equivalent = false) {
  out.push_back({std::move(name), std::move(text), "", equivalent});
}

}  // namespace mutants_detail

/// Every mutant of the certificate `text` (valid JSON), in a fixed order.
inline std::vector<Mutant> certificate_mutants(const std::string& text) {
  using mutants_detail::add_text;
  const Json doc = Json::parse(text);
  std::vector<Mutant> out = mutants_detail::TreeMutator(doc).run();
  // Text mutants: cut files, bad JSON spliced in.
  for (std::size_t k = 0; k < 48; ++k) {
    const std::size_t at = text.size() * k / 48;
    add_text(out, "cut after " + std::to_string(at) + " bytes", text.substr(0, at));
  }
  add_text(out, "cut before the last byte", text.substr(0, text.size() - 1));
  add_text(out, "100000 levels of nesting", std::string(100000, '[') + std::string(100000, ']'));
  add_text(out, "100000 open brackets", std::string(100000, '['));
  const std::size_t close = text.rfind('}');
  const auto spliced = [&](const std::string& member) { return text.substr(0, close) + ",\n" + member + "}\n"; };
  add_text(out, "66 levels of nesting in an unknown field",
           spliced("\"x\":" + std::string(65, '[') + std::string(65, ']')));
  add_text(out, "64 levels of nesting in an unknown field",
           spliced("\"x\":" + std::string(63, '[') + std::string(63, ']')), true);
  add_text(out, "1e400 in an unknown field", spliced("\"x\":1e400"));
  add_text(out, "-1e400 in an unknown field", spliced("\"x\":-1e400"));
  add_text(out, "1e300 in an unknown field", spliced("\"x\":1e300"), true);
  add_text(out, "100000-digit integer in an unknown field", spliced("\"x\":" + std::string(100000, '9')));
  add_text(out, "format repeated", spliced("\"format\":\"ascat-witness/1\""));
  add_text(out, "model repeated", spliced("\"model\":" + doc["model"].dump()));
  add_text(out, "trailing garbage", text + "}");
  add_text(out, "second document", text + text);
  add_text(out, "NUL byte", text.substr(0, close) + std::string(1, '\0') + text.substr(close));
  add_text(out, "invalid UTF-8 in a string", spliced("\"x\":\"\xff\xfe\""));
  add_text(out, "control character in a string", spliced("\"x\":\"a\tb\""));
  add_text(out, "comment", "/* c */" + text);
  add_text(out, "empty file", "");
  add_text(out, "whitespace only", " \n");
  return out;
}

/// The content a checker reads from a certificate, in a canonical form: only
/// the fields the format defines (unknown fields, `coins` and `stats`
/// dropped), rationals and points spelled reduced, the listed sets sorted
/// (states by id, strategy entries by state, the actions of a state and the
/// outcomes of a compute, repeated identical actions once), and, on the line
/// (dimension 1), no `mirror` flags: mirroring is the identity on real points.
inline Json canonical_certificate(const Json& doc) {
  using Fn = std::function<Json(const Json&)>;
  const bool line = doc.is_object() && doc.contains("model") && doc["model"].is_object() &&
                    doc["model"].contains("dimension") && doc["model"]["dimension"] == 1;
  const Fn same = [](const Json& j) { return j; };
  const Fn mirror = [line](const Json& j) -> Json { return line && j.is_boolean() ? Json(false) : j; };
  const Fn rational = [](const Json& j) -> Json {
    if (!j.is_string()) return j;
    try {
      return format_rational(parse_rational(j.get<std::string>()));
    } catch (const InputError&) {
      return j;
    }
  };
  const Fn point = [](const Json& j) -> Json {
    if (!j.is_string()) return j;
    try {
      return format_point(parse_point(j.get<std::string>()));
    } catch (const InputError&) {
      return j;
    }
  };
  const auto object = [](std::vector<std::pair<std::string, Fn>> fields) -> Fn {
    return [fields](const Json& j) -> Json {
      if (!j.is_object()) return j;
      Json out = Json::object();
      for (const auto& [k, f] : fields) {
        if (j.contains(k)) out[k] = f(j.at(k));
      }
      return out;
    };
  };
  const auto array = [](Fn f) -> Fn {
    return [f](const Json& j) -> Json {
      if (!j.is_array()) return j;
      Json out = Json::array();
      for (const Json& e : j) out.push_back(f(e));
      return out;
    };
  };
  // A set: the elements canonical, sorted by `key`, repeats dropped when
  // `unique` (otherwise a repeat stays and the checker must reject it).
  const auto set = [](Fn f, std::function<std::string(const Json&)> key, bool unique) -> Fn {
    return [f, key, unique](const Json& j) -> Json {
      if (!j.is_array()) return j;
      std::vector<std::pair<std::string, Json>> v;
      for (const Json& e : j) {
        Json c = f(e);
        v.push_back({key(c), std::move(c)});
      }
      std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      Json out = Json::array();
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (unique && !out.empty() && v[i].second == out.back()) continue;
        out.push_back(std::move(v[i].second));
      }
      return out;
    };
  };
  const auto by = [](const char* field) {
    return [field](const Json& j) { return j.is_object() && j.contains(field) ? j.at(field).dump() : j.dump(); };
  };
  const auto whole = [](const Json& j) { return j.dump(); };
  const Fn robot = object({{"l", point}, {"d", point}});
  const Fn configuration = array(robot);
  const Fn map = object({{"a", point}, {"b", point}, {"mirror", mirror}});
  const Fn next = object({{"state", same}, {"map", map}});
  const Fn frame = object({{"z", point}, {"mirror", mirror}});
  const Fn compute_step = object({{"kind", same}, {"robot", same}, {"frame", frame},
                                  {"outcome", object({{"probability", rational}, {"destination", point}})}});
  const Fn move_step = object({{"kind", same}, {"robot", same}, {"to", point}, {"interrupt", same}});
  const Fn compute =
      object({{"kind", same},
              {"robot", same},
              {"frame", frame},
              {"outcomes", set(object({{"probability", rational}, {"destination", point}, {"next", next}}),
                               by("destination"), false)}});
  const Fn move = object({{"kind", same}, {"robot", same}, {"to", point}, {"interrupt", same}, {"next", next}});
  const auto by_kind = [](Fn c, Fn m) -> Fn {
    return [c, m](const Json& j) -> Json {
      if (j.is_object() && j.contains("kind") && j.at("kind") == "move") return m(j);
      return c(j);
    };
  };
  const Fn top = object({
      {"format", same},
      {"model", object({{"dimension", same}, {"robots", same}, {"vision", same}, {"multiplicity", same},
                        {"moves", same}, {"min_move", rational}})},
      {"algorithm", object({{"name", same}, {"params", same}})},
      {"initial", configuration},
      {"prefix", array(by_kind(compute_step, move_step))},
      {"entry", next},
      {"states", set(object({{"id", same}, {"robots", configuration}}), by("id"), false)},
      {"strategy", set(object({{"state", same}, {"actions", set(by_kind(compute, move), whole, true)}}), by("state"),
                       false)},
  });
  return top(doc);
}

namespace mutants_detail {

/// The successor that the map at `map_pointer` (".../map") must send onto
/// its listed state, computed from the documented rules, independently of
/// the checker: a compute sets robot k's d to l + z u (z conj(u) in a
/// mirrored frame); a move sets l = to, and d = to when interrupted; the
/// entry map applies to `initial` after the prefix.  Nothing when the
/// document does not allow it (then no equivalence is claimed).
inline std::optional<Configuration> successor_for(const Json& doc, const Pointer& map_pointer) {
  try {
    const auto compute = [](Configuration& c, const Json& step, const Point& destination) {
      const std::size_t k = step.at("robot").get<std::size_t>();
      const Frame f = frame_from_json(step.at("frame"), "frame");
      c.at(k).d = to_global(f, c.at(k).l, destination);
    };
    const auto move = [](Configuration& c, const Json& step) {
      const std::size_t k = step.at("robot").get<std::size_t>();
      const Point to = point_from_json(step.at("to"), "to");
      c.at(k).l = to;
      if (step.at("interrupt").get<bool>()) c.at(k).d = to;
    };
    const auto state_robots = [&](const Json& id) {
      for (const Json& s : doc.at("states")) {
        if (s.at("id") == id) return configuration_from_json(s.at("robots"), "robots");
      }
      throw InputError("no such state");
    };
    const std::string p = map_pointer.to_string();
    if (p == "/entry/map") {
      Configuration c = configuration_from_json(doc.at("initial"), "initial");
      for (const Json& step : doc.at("prefix")) {
        if (step.at("kind") == "compute") {
          compute(c, step, point_from_json(step.at("outcome").at("destination"), "destination"));
        } else {
          move(c, step);
        }
      }
      return c;
    }
    // /strategy/i/actions/j/next/map or /strategy/i/actions/j/outcomes/k/next/map
    Pointer action = map_pointer.parent_pointer().parent_pointer();  // drop "next/map"
    std::optional<std::size_t> outcome;
    if (action.parent_pointer().back() == "outcomes") {
      outcome = std::stoul(action.back());
      action = action.parent_pointer().parent_pointer();
    }
    const Json& a = doc.at(action);
    const Json& entry = doc.at(action.parent_pointer().parent_pointer());
    Configuration c = state_robots(entry.at("state"));
    if (outcome) {
      compute(c, a, point_from_json(a.at("outcomes").at(*outcome).at("destination"), "destination"));
    } else {
      move(c, a);
    }
    return c;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace mutants_detail

/// Whether the accepted `mutant` says what `original` says: equal canonical
/// content (canonical_certificate()), or a tree mutant that changed only a
/// similarity (`.../map/...`) into another one that also sends the
/// successor exactly onto the listed state (computed independently by
/// successor_for()), in a model with min_move = 0, where the scale of a map
/// is informational.  (A map of a configuration whose robots all share one
/// point may have any a.)
inline bool equivalent_certificates(const Json& original, const Json& mutant, const std::string& pointer) {
  if (canonical_certificate(original) == canonical_certificate(mutant)) return true;
  const auto at = pointer.find("/map");
  if (pointer.empty() || at == std::string::npos) return false;
  try {
    const mutants_detail::Pointer map_pointer(pointer.substr(0, at + 4));
    // Only the map changed.
    Json restored = mutant;
    restored[map_pointer] = original.at(map_pointer);
    if (canonical_certificate(restored) != canonical_certificate(original)) return false;
    if (parse_rational(mutant.at("model").at("min_move").get<std::string>()) != 0) return false;
    const Similarity m = similarity_from_json(mutant.at(map_pointer), "map");
    const auto succ = mutants_detail::successor_for(mutant, map_pointer);
    if (!succ) return false;
    const Json& next = mutant.at(map_pointer.parent_pointer());
    Configuration target;
    for (const Json& s : mutant.at("states")) {
      if (s.at("id") == next.at("state")) target = configuration_from_json(s.at("robots"), "robots");
    }
    if (target.size() != succ->size()) return false;
    for (std::size_t k = 0; k < target.size(); ++k) {
      if (m.apply((*succ)[k].l) != target[k].l || m.apply((*succ)[k].d) != target[k].d) return false;
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace ascat::test
