"""ascat: exact adversarial search for the asynchronous scattering of oblivious robots.

The functions take the options of the command line as keyword arguments
(``max_states=1000`` for ``--max-states 1000``) and return what the command
prints with ``--json``, as Python values.  docs/python.md is the guide.

    >>> import ascat
    >>> r = ascat.search(u="alternating", robots=3, max_states=5000)
    >>> r["verdict"]
"""

import fractions as _fractions
import inspect as _inspect
import json as _json
import os as _os
import sys as _sys

# The native part is loaded with its symbols global, so that a C++ plug-in
# (--algorithm plugin:FILE) opened later finds ascat's interface in it, as it
# does in the ascat binary.
_flags = _sys.getdlopenflags()
_sys.setdlopenflags(_flags | _os.RTLD_GLOBAL)
try:
    from . import _ascat
finally:
    _sys.setdlopenflags(_flags)

InputError = _ascat.InputError
"""Bad input, as the command line reports with exit status 2 (a ValueError)."""

RuleError = _ascat.RuleError
"""An algorithm could not answer for a view: a Python rule raised, answered
with a float, probabilities that do not sum to 1, ... (an InputError).  When
it stopped a search, ``result`` holds the partial report."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped the run cleanly; ``result`` holds its partial report."""

    def __init__(self, result):
        super().__init__("interrupted")
        self.result = result


__all__ = ["search", "simulate", "verify", "analyze", "algorithms", "algorithm_name",
           "InputError", "RuleError", "Interrupted"]


def algorithm_name(algorithm):
    """The --algorithm spelling of ``algorithm``: a name as the command line
    takes it ("alg1", "python:FILE:CLASS", "plugin:FILE"), or a rule class
    defined in a Python file (python:ABSOLUTE_FILE:CLASS)."""
    if isinstance(algorithm, str):
        return algorithm
    if isinstance(algorithm, type):
        try:
            path = _inspect.getsourcefile(algorithm)
        except TypeError:
            path = None
        if not path or not _os.path.isfile(path):
            raise InputError("rule class %s is not defined in a file: ascat loads rules from their file "
                             "(and a certificate names it)" % algorithm.__qualname__)
        if "." in algorithm.__qualname__:
            raise InputError("rule class %s is nested: define it at the top level of its file"
                             % algorithm.__qualname__)
        return "python:%s:%s" % (_os.path.abspath(path), algorithm.__qualname__)
    raise InputError("algorithm must be a name or a rule class, not %r" % (algorithm,))


def _text(value):
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, _os.PathLike):
        return _os.fspath(value)
    if isinstance(value, float):
        raise InputError("option value %r is a float: ascat takes exact numbers (a str, an int or a "
                         "fractions.Fraction)" % value)
    return str(value)


def _arguments(options):
    """Keyword arguments as command-line arguments: ``name=value`` becomes
    ``--name value`` (``_`` for ``-``); True a switch, False and None
    nothing; a list or tuple the option repeated; ``param`` may be a dict
    of NAME: VALUE."""
    args = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        option = "--" + key.replace("_", "-")
        if key == "algorithm":
            value = algorithm_name(value)
        if key == "param" and isinstance(value, dict):
            value = ["%s=%s" % (k, _text(v)) for k, v in value.items()]
        if value is True:
            args.append(option)
        elif isinstance(value, (list, tuple)):
            for v in value:
                args += [option, _text(v)]
        else:
            args += [option, _text(value)]
    return args


def _run_json(command, args):
    status, out = _ascat.run(command, args)
    try:
        result = _json.loads(out) if out.strip() else {}
    except ValueError:
        raise RuntimeError("ascat %s printed no JSON: %s" % (command, out[:200]))
    return status, result


def _report(command, options, operands=()):
    status, result = _run_json(command, list(operands) + _arguments(options) + ["--json"])
    if status == 130:
        raise Interrupted(result)
    if status == 2 and isinstance(result, dict) and "error" in result:
        error = RuleError(result["error"])
        error.result = result
        raise error
    return result


def search(**options):
    """``ascat search --json`` with these options: the report as a dict.
    ``witness="file.json"`` writes the certificate of a counterexample."""
    return _report("search", options)


def simulate(**options):
    """``ascat simulate --json`` with these options: the report as a dict."""
    return _report("simulate", options)


def analyze(**options):
    """``ascat analyze --json`` with these options: the report as a dict."""
    return _report("analyze", options)


def verify(path, **options):
    """``ascat verify --json FILE``: {"valid": bool, "reason": ..., ...}."""
    return _report("verify", options, [_os.fspath(path)])


def algorithms():
    """``ascat algorithms --json``: the catalogue and the algorithm sources."""
    return _report("algorithms", {})
