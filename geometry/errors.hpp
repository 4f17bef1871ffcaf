#pragma once
/// \file errors.hpp
/// Typed exceptions shared by every layer.  An `InputError` is something a
/// user caused (a malformed number, an unknown name, a broken file); the CLI
/// turns it into a one-line message and exit status 2.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ascat {

/// A user-caused error.  The message names the offending input.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// An algorithm that cannot answer for a view: a user's rule (a Python
/// file, a plug-in) raised, returned a malformed distribution or took too
/// long.  The message names the algorithm, the view and the cause.  A
/// search stops on it as on a limit (a partial, labelled report, no
/// certificate) and the command exits with status 2; everywhere else it is
/// the InputError it derives from.
class AlgorithmFailure : public InputError {
public:
  explicit AlgorithmFailure(const std::string& what) : InputError(what) {}
};

/// Thrown by a long computation that polls an interrupt flag (Ctrl-C) and
/// found it set.  Not a failure: the command reports "interrupted" and
/// exits with status 130.
class Interrupted : public std::runtime_error {
public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// User text cut to a readable length for a message: `text` itself when it
/// has at most `max` bytes, otherwise its first `max` bytes (never cutting a
/// UTF-8 sequence) followed by "…(N chars)", N being the whole length in
/// bytes.  Control characters (a newline in a JSON string) are shown as '?',
/// so that the message stays on one line.
inline std::string excerpt(std::string_view text, std::size_t max = 40) {
  std::size_t keep = text.size();
  if (keep > max) {
    keep = max;
    // Back up over UTF-8 continuation bytes (10xxxxxx) so that the head is
    // whole characters.
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
  }
  std::string out;
  out.reserve(keep + 24);
  for (std::size_t i = 0; i < keep; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 0x20 || c == 0x7F) ? '?' : static_cast<char>(c);
  }
  if (keep < text.size()) out += "\u2026(" + std::to_string(text.size()) + " chars)";
  return out;
}

}  // namespace ascat
