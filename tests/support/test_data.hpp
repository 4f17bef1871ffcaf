#pragma once
// The fixtures of tests/data/: each is kept once, as a file, and read by
// every test that needs it (ASCAT_SOURCE_DIR is the source tree, defined by
// tests/CMakeLists.txt).
#include "engine/io/json_io.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ascat::test {

/// The path of tests/data/`name`.
inline std::string data_path(const std::string& name) { return std::string(ASCAT_SOURCE_DIR) + "/tests/data/" + name; }

/// The text of a file; throws std::runtime_error when it cannot be read.
inline std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("missing test data " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The text of tests/data/`name`.
inline std::string data_file(const std::string& name) { return file_text(data_path(name)); }

/// tests/data/`name`, parsed.
inline Json data_json(const std::string& name) { return Json::parse(data_file(name)); }

}  // namespace ascat::test
