#pragma once
// Shared by the fuzz harnesses (one LLVMFuzzerTestOneInput per input
// surface).  A harness returns normally for an accepted input and for an
// expected rejection (ascat::InputError); everything else is a finding: an
// uncaught exception, a failed FUZZ_CHECK (abort), a crash, a sanitizer
// report, a timeout.

#include "geometry/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(cond, ...)                                                        \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      std::fprintf(stderr, "fuzz: property failed at %s:%d: %s\n", __FILE__, __LINE__, \
                   #cond);                                                           \
      std::fprintf(stderr, "fuzz: " __VA_ARGS__);                                    \
      std::fprintf(stderr, "\n");                                                    \
      std::abort();                                                                  \
    }                                                                                \
  } while (0)

namespace ascat::fuzz {

inline std::string text_of(const uint8_t* data, size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

/// A message prints as one line: cli/main.cpp turns line breaks (\n, \r)
/// into spaces, and user text is quoted through excerpt() (geometry/
/// errors.hpp), which shows every other control character as '?'.  So no
/// other control character may reach a message (a raw escape sequence would
/// go to the terminal).
inline bool one_line(const std::string& m) {
  for (char c : m) {
    const unsigned char u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\r') || u == 0x7F) return false;
  }
  return true;
}

/// No control character at all (text printed as it is, e.g. an INVALID
/// reason after "INVALID: ").
inline bool printable(const std::string& m) {
  for (char c : m) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) return false;
  }
  return true;
}

/// The longest InputError message accepted: messages quote user text only
/// through excerpt() (geometry/errors.hpp), so they stay short whatever the
/// input.
constexpr size_t kMaxMessage = 1024;

/// What every rejection must look like: a non-empty, short, one-line message.
inline void check_rejection(const InputError& e) {
  const std::string m = e.what();
  FUZZ_CHECK(!m.empty(), "an InputError without a message");
  FUZZ_CHECK(one_line(m), "an InputError message with a control character: %s", m.c_str());
  FUZZ_CHECK(m.size() <= kMaxMessage, "an InputError message of %zu bytes: %.200s...", m.size(), m.c_str());
}

}  // namespace ascat::fuzz
