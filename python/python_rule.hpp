#pragma once
/// \file python_rule.hpp
/// Robot algorithms written in Python: the `python` algorithm source.
///
/// `python:FILE:CLASS` names the class CLASS of the Python file FILE
/// (relative to the current directory unless absolute).  The class says what
/// it needs (`dimension`, `vision`, `multiplicity`, optionally `moves`,
/// `parameters`, `infinite`) and answers `distribution(view)` with exact
/// `fractions.Fraction` probabilities and destinations; docs/python.md is the
/// contract.  The algorithm asks the class once per distinct view and keeps
/// the answer, so that a search asks Python only when it meets a new view.
///
/// Every entry of the source declares the class's parameters plus
/// `file-sha256`, whose default is the SHA-256 of FILE's content when it was
/// loaded: a certificate records it, and rebuilding the algorithm with
/// another value (the file changed since) is an InputError naming both.
///
/// A rule that raises, answers with a float, a probability that is not
/// positive, probabilities that do not sum to 1, a destination of the wrong
/// dimension, or takes longer than AlgorithmSpec::call_timeout throws
/// AlgorithmFailure, naming the rule, the view and the last line of the
/// Python traceback.

namespace ascat::python {

/// Who runs the Python interpreter.
enum class Interpreter {
  /// This program embeds one: it starts on the first `python:` name (the
  /// ascat binary).
  embedded,
  /// The process is Python itself, which loaded the ascat module.
  host,
};

/// Registers the `python` AlgorithmSource (algorithms/algorithm.hpp),
/// replacing one registered before.  Thread-safe; cheap (nothing is loaded
/// until a name is resolved).
void register_python_source(Interpreter how);

}  // namespace ascat::python
