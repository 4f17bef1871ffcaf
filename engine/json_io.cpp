#include "engine/json_io.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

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

namespace {
const Json& field(const Json& j, const char* name, const std::string& where) {
  if (!j.is_object() || !j.contains(name)) {
    throw InputError(where + ": missing field '" + name + "'");
  }
  return j.at(name);
}
bool bool_from_json(const Json& j, const std::string& where) {
  if (!j.is_boolean()) throw InputError(where + ": expected true or false");
  return j.get<bool>();
}
}  // namespace

Rational rational_from_json(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a rational string \"p/q\"");
  try {
    return parse_rational(j.get<std::string>());
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

Point point_from_json(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a point string \"x,y\"");
  try {
    return parse_point(j.get<std::string>());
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
  s.handedness = bool_from_json(field(j, "mirror", where), where + ".mirror") ? Handedness::mirrored
                                                                               : Handedness::direct;
  if (s.a.is_zero()) throw InputError(where + ".a: a similarity needs a != 0");
  return s;
}

Frame frame_from_json(const Json& j, const std::string& where) {
  Frame f;
  f.z = point_from_json(field(j, "z", where), where + ".z");
  f.handedness = bool_from_json(field(j, "mirror", where), where + ".mirror") ? Handedness::mirrored
                                                                               : Handedness::direct;
  return f;
}

Model model_from_json(const Json& j, int& robots, const std::string& where) {
  Model m;
  const Json& dim = field(j, "dimension", where);
  if (!dim.is_number_integer() || (dim.get<int>() != 1 && dim.get<int>() != 2)) {
    throw InputError(where + ".dimension: expected 1 or 2");
  }
  m.dimension = dim.get<int>();
  const Json& n = field(j, "robots", where);
  if (!n.is_number_integer() || n.get<int>() < 1) throw InputError(where + ".robots: expected a positive integer");
  robots = n.get<int>();
  m.vision = bool_from_json(field(j, "vision", where), where + ".vision") ? Vision::locations : Vision::blind;
  const Json& mult = field(j, "multiplicity", where);
  const Json& moves = field(j, "moves", where);
  if (!mult.is_string() || !moves.is_string()) throw InputError(where + ": multiplicity and moves are strings");
  try {
    m.multiplicity = parse_multiplicity(mult.get<std::string>());
    m.moves = parse_moves(moves.get<std::string>());
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  m.min_move = rational_from_json(field(j, "min_move", where), where + ".min_move");
  if (m.min_move < 0) throw InputError(where + ".min_move: must be >= 0");
  return m;
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("file '" + path + "' is not valid JSON (" + std::string(e.what()) + ")");
  }
}

Configuration read_configuration_file(const std::string& path) {
  const Json j = read_json_file(path);
  if (j.is_array()) return configuration_from_json(j, path);
  if (j.is_object() && j.contains("initial")) return configuration_from_json(j["initial"], path + ": initial");
  if (j.is_object() && j.contains("robots")) return configuration_from_json(j["robots"], path + ": robots");
  throw InputError("file '" + path + "' holds no configuration (an array of robots, or \"initial\"/\"robots\")");
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-ascat";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write file '" + path + "'");
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("cannot write file '" + path + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("cannot write file '" + path + "'");
  }
}

}  // namespace ascat
