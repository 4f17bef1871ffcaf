#pragma once
// The message of a user's error (geometry/errors.hpp), for tests that check
// it word for word.
#include "geometry/errors.hpp"

#include <string>

namespace ascat::test {

/// The message of the InputError that `f` throws, or "(no InputError)".
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace ascat::test
