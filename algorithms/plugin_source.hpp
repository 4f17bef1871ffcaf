#pragma once
/// \file plugin_source.hpp
/// The source of the algorithms named `plugin:FILE`: C++ shared libraries
/// written against algorithms/plugin.hpp, one algorithm each, loaded with
/// dlopen (docs/extending.md, "A C++ plug-in").

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The `plugin` AlgorithmSource: resolve(FILE) loads the library FILE (a
/// path, relative to the current directory unless absolute) and returns
/// its entry, whose algorithms report the name `plugin:FILE` as spelt (so
/// that a certificate rebuilds them from the same directory).
///
/// Each library is opened once per process (RTLD_NOW | RTLD_LOCAL) and kept
/// by canonical path, with its entry; it is never closed, since algorithms
/// built from it may live until the process ends.  Before any C++ type
/// crosses the boundary the loader reads the plug-in's interface version,
/// then compares its ABI tag with this program's.  Throws InputError, one
/// line naming FILE, when the file cannot be opened (dlerror's text), is
/// not an ascat plug-in (a symbol is missing), was built against another
/// interface version or with another ABI tag, or its entry is malformed or
/// its entry function throws.  The algorithms it builds check every
/// distribution the plug-in answers (positive probabilities, distinct
/// destinations, real ones on the line, probabilities and residual summing
/// to 1) and throw AlgorithmFailure, naming the plug-in, the view and the
/// fault, for a malformed one.
///
/// The plug-in's undefined symbols resolve against the program: it must
/// export the interface's symbols (cmake/plugin_host.cmake).  Thread-safe.
/// Cost: the first resolve of a file loads it; later ones copy the entry.
AlgorithmSource plugin_source();

}  // namespace ascat
