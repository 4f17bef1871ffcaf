#include "engine/io/json_io.hpp"

#include "engine/io/start.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <atomic>
#include <memory>
#include <unordered_set>
#include <vector>

namespace ascat {

Json to_json(const Rational& q) { return format_rational(q); }
Json to_json(const Point& p) { return format_point(p); }
Json to_json(const Robot& r) { return Json{{"l", to_json(r.l)}, {"d", to_json(r.d)}}; }
Json to_json(const Configuration& c) {
  Json a = Json::array();
  for (const Robot& r : c) a.push_back(to_json(r));
  return a;
}
Json to_json(const Similarity& s) {
  return Json{{"a", to_json(s.a)}, {"b", to_json(s.b)}, {"mirror", s.mirrored()}};
}
Json count_to_json(const Rational& q) {
  if (q.get_den() == 1 && mpz_fits_slong_p(q.get_num_mpz_t())) return q.get_num().get_si();
  return q.get_d();
}

Json to_json(const Frame& f) { return Json{{"z", to_json(f.z)}, {"mirror", f.mirrored()}}; }

Json model_to_json(const Model& m, int robots) {
  return Json{{"dimension", m.dimension},
              {"robots", robots},
              {"vision", m.sees()},
              {"multiplicity", to_string(m.multiplicity)},
              {"moves", to_string(m.moves)},
              {"min_move", to_json(m.min_move)}};
}

const Json& field(const Json& j, const char* name, const std::string& where) {
  if (!j.is_object() || !j.contains(name)) {
    throw InputError(where + ": missing field '" + name + "'");
  }
  return j.at(name);
}

const Json& object_from_json(const Json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object, got " + describe_json(j));
  return j;
}

std::string describe_json(const Json& j) {
  switch (j.type()) {
    case Json::value_t::string: return "\"" + excerpt(j.get_ref<const std::string&>()) + "\"";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    // Numbers, booleans and null print short (a double has at most 24
    // characters), so dump() is safe here.
    default: return j.dump();
  }
}

bool boolean_from_json(const Json& j, const std::string& where) {
  if (!j.is_boolean()) throw InputError(where + ": expected true or false, got " + describe_json(j));
  return j.get<bool>();
}

std::int64_t integer_from_json(const Json& j, const std::string& where, std::int64_t min, std::int64_t max) {
  const std::string range = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  // nlohmann keeps non-negative integers as unsigned 64-bit values and
  // negative ones as signed; a float (2.0, 1e3) is never an integer here,
  // because the certificate format spells integers without a fraction or
  // exponent.  Comparing in the matching type avoids any silent truncation
  // (get<int>() would read 4294967299 as 3).
  if (j.is_number_unsigned()) {
    const std::uint64_t u = j.get<std::uint64_t>();
    if (max < 0 || u > static_cast<std::uint64_t>(max) || (min > 0 && u < static_cast<std::uint64_t>(min))) {
      throw InputError(where + ": " + std::to_string(u) + " is out of range (expected " + range + ")");
    }
    return static_cast<std::int64_t>(u);
  }
  if (j.is_number_integer()) {
    const std::int64_t v = j.get<std::int64_t>();
    if (v < min || v > max) throw InputError(where + ": " + std::to_string(v) + " is out of range (expected " + range + ")");
    return v;
  }
  throw InputError(where + ": expected " + range + ", got " + describe_json(j));
}

Rational rational_from_json(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a rational string \"p/q\", got " + describe_json(j));
  try {
    return parse_rational(j.get_ref<const std::string&>());
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

Point point_from_json(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a point string \"x,y\", got " + describe_json(j));
  try {
    return parse_point(j.get_ref<const std::string&>());
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

Robot robot_from_json(const Json& j, const std::string& where) {
  return {point_from_json(field(j, "l", where), where + ".l"), point_from_json(field(j, "d", where), where + ".d")};
}

Configuration configuration_from_json(const Json& j, const std::string& where) {
  if (!j.is_array() || j.empty()) throw InputError(where + ": expected a non-empty array of robots");
  Configuration c;
  for (std::size_t i = 0; i < j.size(); ++i) c.push_back(robot_from_json(j[i], where + "[" + std::to_string(i) + "]"));
  return c;
}

Similarity similarity_from_json(const Json& j, const std::string& where) {
  Similarity s;
  s.a = point_from_json(field(j, "a", where), where + ".a");
  s.b = point_from_json(field(j, "b", where), where + ".b");
  s.handedness = boolean_from_json(field(j, "mirror", where), where + ".mirror") ? Handedness::mirrored
                                                                               : Handedness::direct;
  if (s.a.is_zero()) throw InputError(where + ".a: a similarity needs a != 0");
  return s;
}

Frame frame_from_json(const Json& j, const std::string& where) {
  Frame f;
  f.z = point_from_json(field(j, "z", where), where + ".z");
  f.handedness = boolean_from_json(field(j, "mirror", where), where + ".mirror") ? Handedness::mirrored
                                                                               : Handedness::direct;
  return f;
}

Model model_from_json(const Json& j, int& robots, const std::string& where) {
  Model m;
  m.dimension = static_cast<int>(integer_from_json(field(j, "dimension", where), where + ".dimension", 1, 2));
  robots = static_cast<int>(integer_from_json(field(j, "robots", where), where + ".robots", 1, kMaxRobots));
  m.vision = boolean_from_json(field(j, "vision", where), where + ".vision") ? Vision::locations : Vision::blind;
  const Json& mult = field(j, "multiplicity", where);
  const Json& moves = field(j, "moves", where);
  if (!mult.is_string()) throw InputError(where + ".multiplicity: expected a string, got " + describe_json(mult));
  if (!moves.is_string()) throw InputError(where + ".moves: expected a string, got " + describe_json(moves));
  try {
    m.multiplicity = parse_multiplicity(mult.get<std::string>());
  } catch (const InputError& e) {
    throw InputError(where + ".multiplicity: " + e.what());
  }
  try {
    m.moves = parse_moves(moves.get<std::string>());
  } catch (const InputError& e) {
    throw InputError(where + ".moves: " + e.what());
  }
  m.min_move = rational_from_json(field(j, "min_move", where), where + ".min_move");
  if (m.min_move < 0) throw InputError(where + ".min_move: must be >= 0");
  return m;
}

namespace {

/// parse_json()'s reader: nlohmann's SAX interface hands it every token, and
/// it builds the value itself.  Building it here rather than with
/// Json::parse lets one pass bound the depth, refuse repeated keys, report
/// parse errors with the input cut short, and poll the interrupt flag.
/// (nlohmann's parser is iterative, but dump(), copies and comparisons of a
/// value recurse once per level: a document 100 000 levels deep overflows
/// the stack in the first of them, so the bound must hold before a value
/// exists.  The callback form of Json::parse cannot bound it instead: it
/// rescans the parent container after every object, which is quadratic in
/// the length of an array of objects; and inserting through an ordered
/// object's operator[] is quadratic in its number of keys, while appending
/// after our own duplicate check is not.)
class Reader final : public nlohmann::json_sax<Json> {
public:
  explicit Reader(const std::atomic<bool>* interrupt) : interrupt_(interrupt) {}

  bool null() override { return put(Json(nullptr)); }
  bool boolean(bool b) override { return put(Json(b)); }
  bool number_integer(number_integer_t v) override { return put(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
  bool string(string_t& v) override { return put(Json(std::move(v))); }
  // JSON text has no binary values; only binary formats produce them.
  bool binary(binary_t&) override {
    error_ = "is not valid JSON (a binary value)";
    return false;
  }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Level& l = levels_[depth_ - 1];
    // Objects of a certificate have a handful of keys: a linear scan is the
    // fastest check there; a large object moves to a hash set, so that no
    // object makes the check quadratic.
    if (l.big) {
      if (!l.big->insert(k).second) return duplicate(k);
    } else {
      for (const std::string& seen : l.small) {
        if (seen == k) return duplicate(k);
      }
      l.small.push_back(k);
      if (l.small.size() > 16) {
        l.big = std::make_unique<std::unordered_set<std::string>>(l.small.begin(), l.small.end());
        l.small.clear();
      }
    }
    l.key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    if (ex.id == 406) {
      // nlohmann reports a number beyond the range of a double as an
      // out_of_range error with the whole token in its text.
      error_ = "number '" + excerpt(last_token) + "' near byte " + std::to_string(position) +
               " is out of range (beyond a double; exact values are strings \"p/q\")";
      return false;
    }
    std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 3: ...;
    // last read: 'TOKEN'; expected ...": drop the tag, cut the token.
    if (const auto close = what.find("] "); what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) {
      what.erase(0, close + 2);
    }
    const std::string marker = "last read: '";
    if (const auto at = what.find(marker);
        at != std::string::npos && what.compare(at + marker.size(), last_token.size(), last_token) == 0) {
      what.replace(at + marker.size(), last_token.size(), excerpt(last_token));
    }
    error_ = "is not valid JSON (" + excerpt(what, 200) + ")";
    return false;
  }

  /// Empty when the text passed; otherwise the reason, without the name.
  const std::string& error() const { return error_; }
  bool interrupted() const { return interrupted_; }
  Json& result() { return root_; }

private:
  struct Level {
    Json* value = nullptr;  // the open container
    std::string key;        // object: the key of the value being read
    std::vector<std::string> small;
    std::unique_ptr<std::unordered_set<std::string>> big;
  };

  /// Places a value in the open container (or at the top) and returns where
  /// it lives.  Pointers to open containers stay valid: a container grows
  /// only while it is the innermost open one.
  Json* place(Json&& v) {
    if (depth_ == 0) {
      root_ = std::move(v);
      return &root_;
    }
    Level& l = levels_[depth_ - 1];
    if (l.value->is_array()) {
      auto& a = l.value->get_ref<Json::array_t&>();
      a.push_back(std::move(v));
      return &a.back();
    }
    // The key is new (key() checked it): append without the ordered map's
    // linear search.
    auto& o = l.value->get_ref<Json::object_t&>();
    o.emplace_back(std::move(l.key), std::move(v));
    return &o.back().second;
  }

  bool put(Json&& v) {
    if (poll()) return false;
    place(std::move(v));
    return true;
  }

  bool open(Json&& empty) {
    if (poll()) return false;
    if (depth_ >= kMaxJsonDepth) {
      error_ = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels of arrays and objects (at " +
               excerpt(path(depth_), 60) + ")";
      return false;
    }
    Json* where = place(std::move(empty));
    if (levels_.size() <= depth_) levels_.emplace_back();
    // Levels are reused, not reallocated: a document is a long sequence of
    // small objects at the same few depths.
    Level& l = levels_[depth_++];
    l.value = where;
    l.key.clear();
    l.small.clear();
    l.big.reset();
    return true;
  }

  bool close() {
    --depth_;
    return true;
  }

  /// True when the interrupt flag is set; read once every 4096 tokens, so
  /// that the check costs nothing measurable.
  bool poll() {
    if (interrupt_ == nullptr || (++tokens_ & 4095u) != 0 || !interrupt_->load(std::memory_order_relaxed)) {
      return false;
    }
    interrupted_ = true;
    error_ = "interrupted";
    return true;
  }

  bool duplicate(const std::string& k) {
    error_ = "key '" + excerpt(k) + "' appears twice in the object at " + excerpt(path(depth_ - 1), 60) +
             " (a reader could take either value)";
    return false;
  }

  /// Where the container at nesting level `level` (0: the whole document)
  /// sits, in the spelling of the checker's messages: `strategy[0].actions[1]`.
  /// Each enclosing level contributes the key or the index of its newest child.
  std::string path(std::size_t level) const {
    std::string p;
    for (std::size_t i = 0; i < level; ++i) {
      const Level& l = levels_[i];
      if (l.value->is_object()) {
        // The key of the newest member: place() moved it out of l.key.
        const auto& o = l.value->get_ref<const Json::object_t&>();
        p += (p.empty() ? "" : ".") + excerpt(o.empty() ? l.key : o.back().first, 20);
      } else {
        p += "[" + std::to_string(l.value->size() - 1) + "]";  // the newest element
      }
    }
    return p.empty() ? "the top level" : p;
  }

  const std::atomic<bool>* interrupt_;
  Json root_;
  std::vector<Level> levels_;
  std::size_t depth_ = 0;
  std::uint32_t tokens_ = 0;
  bool interrupted_ = false;
  std::string error_;
};

}  // namespace

Json parse_json(const std::string& text, const std::string& name, const std::atomic<bool>* interrupt) {
  auto r = std::make_unique<Reader>(interrupt);
  if (!Json::sax_parse(text, r.get(), Json::input_format_t::json, /*strict=*/true)) {
    // What was read so far is freed as the exception passes (a command
    // that must exit at once does so itself).
    if (r->interrupted()) throw Interrupted();
    throw InputError(name + (r->error().rfind("is not", 0) == 0 ? " " : ": ") +
                     (r->error().empty() ? "is not valid JSON" : r->error()));
  }
  return std::move(r->result());
}

Json read_json_file(const std::string& path, const std::string& what, const std::atomic<bool>* interrupt) {
  return parse_json(read_input_file(path, what), what + " '" + path + "'", interrupt);
}

Configuration read_configuration_file(const std::string& path) {
  const Json j = read_json_file(path, "--start file");
  if (j.is_array()) return configuration_from_json(j, path);
  if (j.is_object() && j.contains("initial")) return configuration_from_json(j["initial"], path + ": initial");
  if (j.is_object() && j.contains("robots")) return configuration_from_json(j["robots"], path + ": robots");
  throw InputError("--start file '" + path + "' holds no configuration (an array of robots, or \"initial\"/\"robots\")");
}

}  // namespace ascat
