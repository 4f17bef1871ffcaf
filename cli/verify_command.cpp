// `ascat verify FILE`: reads an `ascat-witness/1` certificate
// (engine/certificate/certificate.hpp) and re-checks it from scratch
// (engine/certificate/certificate_check.hpp; docs/certificates.md).  Prints
// `VALID` (exit 0) or `INVALID: reason` (exit 1); a malformed or unreadable
// file is an InputError (exit 2, in main()).  Ctrl-C stops it within about
// a second: "interrupted", exit 130.
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/certificate/certificate_check.hpp"
#include "geometry/errors.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace ascat::cli {

namespace {

// Ctrl-C sets this flag, which the readers and the checker poll between
// steps (parse_json(), certificate_from_json(), CheckOptions::interrupt):
// they stop by throwing Interrupted, and run_verify reports it.  Reading the
// file itself does not poll (a read of hundreds of megabytes takes seconds
// on a loaded machine), so the handler also arms a one-second alarm whose
// handler ends the process with the same message and status if the normal
// path has not.
// Both handlers use only async-signal-safe calls (atomics, signal, alarm,
// write, _exit).  SIGINT gets its default action back, so that a second
// Ctrl-C ends the process at once.
std::atomic<bool> g_verify_interrupted{false};
std::atomic<bool> g_verify_reported{false};  // "interrupted" is printed

constexpr char kInterrupted[] = "ascat verify: interrupted\n";

extern "C" void on_verify_alarm(int) {
  if (!g_verify_reported.exchange(true)) {
    const ssize_t ignored = ::write(STDERR_FILENO, kInterrupted, sizeof kInterrupted - 1);
    (void)ignored;
  }
  ::_exit(130);
}

extern "C" void on_verify_sigint(int) {
  g_verify_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGALRM, on_verify_alarm);
  ::alarm(1);
}

/// Installs the handler for the lifetime of the object; cancels a pending
/// alarm when the command returns by itself.
class SigintGuard {
public:
  SigintGuard() : previous_(std::signal(SIGINT, on_verify_sigint)) {}
  ~SigintGuard() {
    ::alarm(0);
    std::signal(SIGINT, previous_);
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

private:
  void (*previous_)(int);
};

}  // namespace

int run_verify(const std::vector<std::string>& args) {
  po::options_description d("ascat verify");
  d.add_options()
      ("file", po::value<std::string>(), "the certificate (JSON, format ascat-witness/1); also the first operand")
      ("verbose,v", "after VALID, print informational notes (sizes, loop scale factor)")
      ("json", "print one JSON object (file, valid, reason or notes) instead of the verdict");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  if (!parse_command("verify", d, pos, args, vm)) return 0;
  if (!vm.count("file")) throw InputError("verify needs a certificate FILE (see ascat verify --help)");

  const std::string path = vm["file"].as<std::string>();
  g_verify_interrupted.store(false);
  g_verify_reported.store(false);
  const SigintGuard guard;
  // The document and the certificate are held by pointer so that an
  // interrupted run can skip freeing them: releasing millions of values
  // could take longer than the check took to stop.  The document goes as
  // soon as it is read: the check needs the certificate only.
  std::unique_ptr<Json> doc;
  std::unique_ptr<Certificate> certificate;
  CheckResult r;
  try {
    doc = std::make_unique<Json>(read_json_file(path, "certificate", &g_verify_interrupted));
    CheckOptions options;
    options.interrupt = &g_verify_interrupted;
    try {
      certificate = std::make_unique<Certificate>(certificate_from_json(*doc, &g_verify_interrupted));
      doc.reset();
      r = check_certificate(*certificate, options);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  } catch (const Interrupted&) {
    // The process ends now, without freeing the document and the
    // certificate: releasing millions of values could take longer than the
    // check took to stop.  (The library freed its own partial work.)
    if (!g_verify_reported.exchange(true)) std::cerr << kInterrupted << std::flush;
    std::_Exit(130);
  }
  if (vm.count("json")) {
    Json j;
    j["file"] = path;
    j["valid"] = r.valid;
    if (!r.valid) j["reason"] = r.reason;
    else j["notes"] = r.notes;
    std::cout << j.dump() << "\n";
    return r.valid ? 0 : 1;
  }
  if (!r.valid) {
    std::cout << "INVALID: " << r.reason << "\n";
    return 1;
  }
  std::cout << "VALID\n";
  if (vm.count("verbose")) {
    for (const std::string& n : r.notes) std::cout << "note: " << n << "\n";
  }
  return 0;
}

}  // namespace ascat::cli
