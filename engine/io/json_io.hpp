#pragma once
/// \file json_io.hpp
/// JSON spelling of exact values (docs/certificates.md, "Exact values"): rationals and
/// points as strings, robots, configurations, similarities and frames as
/// objects.  Readers throw InputError naming the offending field.

#include "engine/io/file_io.hpp"
#include "geometry/configuration.hpp"
#include "geometry/similarity.hpp"
#include "model/model.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace ascat {

using Json = nlohmann::ordered_json;

Json to_json(const Rational& q);
Json to_json(const Point& p);
Json to_json(const Robot& r);
Json to_json(const Configuration& c);
Json to_json(const Similarity& s);
Json to_json(const Frame& f);
/// An informational count (`coins` of a certificate): a JSON number, an integer
/// when the value is one, otherwise its nearest double (never read back).
Json count_to_json(const Rational& q);
/// The certificate's `model` object (robots = n).
Json model_to_json(const Model& m, int robots);

/// Readers.  `where` names the place in the document for error messages;
/// a message quotes user text only through excerpt() (geometry/errors.hpp).
Rational rational_from_json(const Json& j, const std::string& where);
Point point_from_json(const Json& j, const std::string& where);
Robot robot_from_json(const Json& j, const std::string& where);
Configuration configuration_from_json(const Json& j, const std::string& where);
Similarity similarity_from_json(const Json& j, const std::string& where);
Frame frame_from_json(const Json& j, const std::string& where);
/// A JSON integer in [min, max].  Throws InputError naming `where` for a
/// non-integer (a string, a float such as 2.0, ...) or a value out of range,
/// e.g. "model.robots: 4294967299 is out of range (expected an integer from
/// 1 to 1000)".
std::int64_t integer_from_json(const Json& j, const std::string& where, std::int64_t min, std::int64_t max);
/// The member `name` of the object `j`.  Throws InputError "WHERE: missing
/// field 'NAME'" when `j` has no such member or is no object.
const Json& field(const Json& j, const char* name, const std::string& where);
/// `j` itself when it is an object; throws InputError "WHERE: expected an
/// object, got ..." otherwise (the certificate reader's objects say so before
/// they say which field is missing).
const Json& object_from_json(const Json& j, const std::string& where);
/// "true" or "false"; throws InputError naming `where` otherwise.
bool boolean_from_json(const Json& j, const std::string& where);
/// A short description of a JSON value for messages: `2.0`, `"abc"` (cut by
/// excerpt()), `an array`, `null`, ...
std::string describe_json(const Json& j);

/// Reads a `model` object; sets `robots` to its robot count (1 to kMaxRobots
/// of engine/io/start.hpp, the bound of --robots).
Model model_from_json(const Json& j, int& robots, const std::string& where);

/// The deepest nesting of arrays and objects that parse_json() accepts.  A
/// certificate needs 9 levels; the bound keeps every recursive walk over a
/// document (dump, copy, comparison) far from the stack's limit.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parses a whole JSON document strictly (RFC 8259, nothing after it).
/// `name` names the input in messages, e.g. "certificate 'w.json'".  Throws
/// InputError when the text is not JSON, nests deeper than kMaxJsonDepth,
/// repeats a key within one object (readers would disagree on its value),
/// or holds a number outside the range of a double (e.g. 1e400).  Messages
/// quote the input only through excerpt().  When `interrupt` is given and
/// becomes true, throws Interrupted within a few thousand tokens (leaving
/// the values read so far unfreed: the caller is expected to exit).
Json parse_json(const std::string& text, const std::string& name, const std::atomic<bool>* interrupt = nullptr);

/// Reads a whole JSON file with read_input_file() (so a directory or a FIFO
/// is refused, never waited on) and parse_json().  `what` names the kind of
/// file in messages: "certificate 'w.json': is a directory".
Json read_json_file(const std::string& path, const std::string& what = "file",
                    const std::atomic<bool>* interrupt = nullptr);

/// Reads a start configuration file: either an array of robots or an object
/// with an `initial` (certificate) or `robots` array.
Configuration read_configuration_file(const std::string& path);

// write_file_atomically() and read_input_file() live in engine/io/file_io.hpp,
// included above.

}  // namespace ascat
