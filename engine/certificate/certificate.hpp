#pragma once
/// \file certificate.hpp
/// The certificate `ascat-witness/1` (docs/certificates.md, "The format") as
/// a typed value, and its JSON reading and writing, in one place: the
/// certificate writer (engine/certificate/witness_writer.hpp) builds a Certificate and
/// writes it with certificate_to_json(); `ascat verify` reads one with
/// certificate_from_json() and hands it to check_certificate()
/// (engine/certificate/certificate_check.hpp).  Reading checks the format only (fields,
/// types, spellings, ranges); what the certificate claims is the checker's.

#include "algorithms/algorithm.hpp"
#include "engine/io/json_io.hpp"
#include "model/step.hpp"

#include <atomic>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace ascat {

/// The value of the certificate's `format` field.
inline constexpr const char* kCertificateFormat = "ascat-witness/1";

/// The largest state id (and reference to one) a certificate may hold:
/// 2^53 - 1, which every JSON reader, including those that hold numbers as
/// doubles, reads exactly.
inline constexpr std::uint64_t kMaxCertificateStateId = (std::uint64_t{1} << 53) - 1;

/// `entry` and every `next`: a listed state and the similarity that sends a
/// configuration exactly onto it.
struct StateRef {
  std::uint64_t state = 0;
  Similarity map;
};

/// The chosen outcome of a prefix compute (`outcome`): a destination in the
/// robot's local frame and its probability.
struct DrawnOutcome {
  Rational probability;
  Point destination;
  /// Informational (the expected number of coin flips given the outcome),
  /// never checked: the JSON value as written, null when absent.
  Json coins;
};

/// One outcome of a listed compute, with the listed state it leads to.
struct ListedOutcome : DrawnOutcome {
  StateRef next;
};

/// A listed Look-Compute: the robot, its frame, and the whole distribution.
struct ComputeAction {
  LookCompute step;
  std::vector<ListedOutcome> outcomes;
};

/// A listed Move, with the listed state it leads to.
struct MoveAction {
  MoveStep step;
  StateRef next;
};

using ListedAction = std::variant<ComputeAction, MoveAction>;

/// A compute step of the prefix: one drawn outcome, no `next`.
struct PrefixCompute {
  LookCompute step;
  DrawnOutcome outcome;
};

/// A step of the prefix, in the concrete coordinates of `initial`.
using PrefixStep = std::variant<PrefixCompute, MoveStep>;

/// A listed state: an id and one representative configuration.
struct ListedState {
  std::uint64_t id = 0;
  Configuration robots;
};

/// The scheduler's actions in one listed state.
struct StrategyEntry {
  std::uint64_t state = 0;
  std::vector<ListedAction> actions;
};

/// A whole certificate, in document order.  A value read by
/// certificate_from_json() is well formed (every field present and spelled
/// right, every configuration of `robots` robots, robot indices below
/// `robots`, ids at most kMaxCertificateStateId), not necessarily valid.
struct Certificate {
  Model model;
  int robots = 0;           ///< `model.robots`
  AlgorithmSpec algorithm;  ///< `algorithm.name` and `.params`; its `robots` is `robots`
  Configuration initial;
  std::vector<PrefixStep> prefix;
  StateRef entry;
  std::vector<ListedState> states;
  std::vector<StrategyEntry> strategy;
  /// Free-form, never checked: the JSON value as written, null when absent.
  Json stats;
};

/// Reads a certificate document strictly.  Throws InputError for a
/// malformed one, naming the field by its path in the document, e.g.
/// `strategy[0].actions[0].outcomes[1].probability: rational '1/0' has a
/// zero denominator` or `initial: 2 robots, but model.robots is 3`; the
/// message quotes the document only through excerpt().  Unknown fields are
/// ignored.  When `interrupt` is given and becomes true, throws Interrupted
/// between two values (leaving the part read unfreed: the caller is
/// expected to exit).  Cost: linear in the size of the document.
Certificate certificate_from_json(const Json& doc, const std::atomic<bool>* interrupt = nullptr);

/// One step of a prefix (`where` names it in messages, e.g. "prefix[3]"),
/// as certificate_from_json() reads it; `robots` bounds its robot index.
PrefixStep prefix_step_from_json(const Json& step, int robots, const std::string& where);

/// The document of `c`, fields in the format's order (docs/certificates.md);
/// null `coins` and `stats` are left out.  certificate_from_json() of the
/// result gives `c` back, and for a document that ascat wrote, this gives
/// that document back, so that `dump(2)` reproduces the file byte for byte.
Json certificate_to_json(const Certificate& c);

}  // namespace ascat
