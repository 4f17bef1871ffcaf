// The ascat Python module's native part (ascat._ascat): the subcommands of
// the ascat binary, run in this process, and the `python` algorithm source
// over the interpreter that loaded it.  ascat/__init__.py turns options into
// arguments and the JSON the commands print into Python values.
#include "cli/commands.hpp"
#include "geometry/errors.hpp"
#include "python/python_rule.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

using Command = int (*)(const std::vector<std::string>&);

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> c = {
      {"algorithms", ascat::cli::run_algorithms}, {"simulate", ascat::cli::run_simulate},
      {"search", ascat::cli::run_search},         {"verify", ascat::cli::run_verify},
      {"analyze", ascat::cli::run_analyze},       {"trapset", ascat::cli::run_trapset},
      {"conjecture", ascat::cli::run_conjecture},
  };
  return c;
}

/// Sends std::cout to a string while it lives (the commands print their
/// reports there).
class CaptureCout {
public:
  CaptureCout() : previous_(std::cout.rdbuf(text_.rdbuf())) {}
  ~CaptureCout() { std::cout.rdbuf(previous_); }
  CaptureCout(const CaptureCout&) = delete;
  CaptureCout& operator=(const CaptureCout&) = delete;
  std::string text() const { return text_.str(); }

private:
  std::ostringstream text_;
  std::streambuf* previous_;
};

/// Runs `command` with `args` and returns (exit status, what it printed).
/// The GIL is released meanwhile: a search's threads call rules written in
/// Python, each taking the GIL for its call only.
py::tuple run(const std::string& command, const std::vector<std::string>& args) {
  const auto it = commands().find(command);
  if (it == commands().end()) throw ascat::InputError("unknown command '" + ascat::excerpt(command) + "'");
  int status = 0;
  std::string text;
  {
    const py::gil_scoped_release release;
    std::cout.flush();
    const CaptureCout capture;
    try {
      status = it->second(args);
    } catch (const ascat::Interrupted&) {
      status = ascat::cli::kExitInterrupted;
    }
    text = capture.text();
  }
  return py::make_tuple(status, text);
}

}  // namespace

PYBIND11_MODULE(_ascat, m) {
  m.doc() = "ascat's native part: the subcommands run in this process (see the ascat package)";
  ascat::python::register_python_source(ascat::python::Interpreter::host);
  static py::exception<ascat::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<ascat::AlgorithmFailure> rule_error(m, "RuleError", input_error.ptr());
  // Translators run last-registered first: the rule's failure before the
  // InputError it derives from.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ascat::AlgorithmFailure& e) {
      rule_error(e.what());
    } catch (const ascat::InputError& e) {
      input_error(e.what());
    }
  });
  m.def("run", &run, py::arg("command"), py::arg("args"),
        "Runs an ascat subcommand in this process: (exit status, standard output).");
}
