#pragma once
/// \file errors.hpp
/// Typed exceptions shared by every layer.  An `InputError` is something a
/// user caused (a malformed number, an unknown name, a broken file); the CLI
/// turns it into a one-line message and exit status 2.

#include <stdexcept>
#include <string>

namespace ascat {

/// A user-caused error.  The message names the offending input.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ascat
