#pragma once
/// \file json_io.hpp
/// JSON spelling of exact values (WITNESS.md conventions): rationals and
/// points as strings, robots, configurations, similarities and frames as
/// objects.  Readers throw InputError naming the offending field.

#include "algorithms/model.hpp"
#include "geometry/configuration.hpp"
#include "geometry/similarity.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ascat {

using Json = nlohmann::ordered_json;

Json to_json(const Rational& q);
Json to_json(const Point& p);
Json to_json(const Robot& r);
Json to_json(const Configuration& c);
Json to_json(const Similarity& s);
Json to_json(const Frame& f);
/// An informational count (WITNESS.md `coins`): a JSON number, an integer
/// when the value is one, otherwise its nearest double (never read back).
Json count_to_json(const Rational& q);
/// The certificate's `model` object (robots = n).
Json model_to_json(const Model& m, int robots);

/// Readers.  `where` names the place in the document for error messages.
Rational rational_from_json(const Json& j, const std::string& where);
Point point_from_json(const Json& j, const std::string& where);
Robot robot_from_json(const Json& j, const std::string& where);
Configuration configuration_from_json(const Json& j, const std::string& where);
Similarity similarity_from_json(const Json& j, const std::string& where);
Frame frame_from_json(const Json& j, const std::string& where);
/// Reads a `model` object; sets `robots` to its robot count.
Model model_from_json(const Json& j, int& robots, const std::string& where);

/// Reads a whole JSON file; throws InputError naming the file when it cannot
/// be read or parsed.
Json read_json_file(const std::string& path);

/// Reads a start configuration file: either an array of robots or an object
/// with an `initial` (certificate) or `robots` array.
Configuration read_configuration_file(const std::string& path);

/// Writes `text` to `path` atomically (temporary file + rename), so that a
/// failure never leaves a partial output file.  Throws InputError when the
/// path cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace ascat
