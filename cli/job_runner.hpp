#pragma once
/// \file job_runner.hpp
/// Runs `ascat` commands as child processes, several at a time: what
/// `ascat reproduce` does with the jobs of its plan.  Each child runs in a
/// given directory with its standard output and error captured; Ctrl-C
/// stops the launching of new jobs and is passed on to the running ones.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ascat::cli {

/// One command and what it printed.
struct ProcessRun {
  std::vector<std::string> args;  ///< after the program
  bool ran = false;
  int status = 0;                 ///< exit status, or 128 + the signal that ended it
  std::string out, err;
};

struct RunnerOptions {
  std::string program;    ///< the executable (this `ascat`)
  std::string directory;  ///< where the children run
  std::size_t jobs = 1;   ///< children at a time
  /// Set by a SIGINT handler: no new child is started, running ones get SIGINT.
  const std::atomic<bool>* interrupt = nullptr;
  /// Called on the calling thread about once a second and at the end with
  /// (finished, total, running).
  std::function<void(std::size_t, std::size_t, std::size_t)> progress;
};

/// A unit of work for run_all(): runs its commands through `run`, one after
/// the other (a search, then the verification of its certificate).
using Task = std::function<void(const std::function<void(ProcessRun&)>& run)>;

/// The path of the running executable (/proc/self/exe).
std::string own_executable();

/// Runs every task, `options.jobs` at a time, each task's commands in
/// order; returns when all are done or, after an interrupt, when the
/// running ones have ended (the others are left with ran = false).  Throws
/// std::runtime_error when a child cannot be started.  Output capture goes
/// through temporary files in `options.directory`, removed afterwards.
void run_all(const std::vector<Task>& tasks, const RunnerOptions& options);

}  // namespace ascat::cli
