#pragma once
/// \file plugin.hpp
/// The contract of a C++ plug-in: a shared library that adds one algorithm,
/// named `plugin:FILE` on the command line, in a certificate and in
/// `ascat verify` (docs/extending.md, "A C++ plug-in").
///
/// A plug-in is one or more C++ files that include this header, define an
/// Algorithm (algorithms/algorithm.hpp) and a function returning its
/// AlgorithmEntry, exactly as a built-in algorithm does (its name is
/// replaced by `plugin:FILE`), and end with one line naming that function:
///
///     ascat::AlgorithmEntry k_points_entry() { return {...}; }
///     ASCAT_PLUGIN(k_points_entry)
///
/// The library is built against ascat's headers only, never linked with
/// ascat's libraries: the symbols it uses (Algorithm::distribution,
/// add_merged, the Rational helpers, ...) are those of the program that
/// loads it, which exports them (a second copy would bring a second
/// catalogue and a second stop signal).  With CMake: `find_package(ascat)`
/// and `target_link_libraries(my_plugin PRIVATE ascat::plugin)` on a
/// `MODULE` library; examples/plugin is a complete one.
///
/// The loader (algorithms/plugin_source.hpp) opens the library, then, before
/// any C++ type crosses the boundary, reads the interface version through
/// the C function ascat_plugin_interface_version(); then compares the ABI
/// tag of the plug-in's compiler with its own (ascat_plugin_abi_tag()); only
/// then calls ascat_plugin_entry() for the entry.  It refuses the library,
/// with a message naming the file, when any of the three is missing or
/// differs.
///
/// Rules for the algorithm itself: those of every algorithm
/// (docs/extending.md, "What an algorithm guarantees": oblivious,
/// deterministic, exact distributions built with add_merged(), destinations
/// in the local frame), and, since the search runs several threads over one
/// Algorithm, its const member functions must be safe to call concurrently
/// (no mutable caches, no statics written after construction).  Keep the
/// plug-in's own classes and functions in an anonymous namespace: a symbol
/// of the plug-in with the name of one of ascat's would resolve to ascat's.

#include "algorithms/algorithm.hpp"
#include "geometry/exact.hpp"

#include <gmp.h>

#include <functional>
#include <string>

/// The version of the interface between ascat and its plug-ins.  Bump rule:
/// it goes up by one whenever a change of ascat makes a plug-in built
/// against the previous headers wrong to load: any change of the layout or
/// the virtual functions of Algorithm, of the layout of AlgorithmEntry,
/// AlgorithmSpec, Parameter, Requirements, Expansion, View, Outcome,
/// Distribution, Model (or of the types they hold: Point, Rational's
/// alias), of the signatures of the functions of the headers a plug-in
/// includes, or of the three symbols below.  Adding a function that no
/// existing plug-in calls needs no bump.  A plug-in is loaded only by an
/// ascat whose version equals the one it was built with.
#define ASCAT_PLUGIN_INTERFACE_VERSION 1

/// \cond internal
#define ASCAT_PLUGIN_STRINGIFY_(x) #x
#define ASCAT_PLUGIN_STRINGIFY(x) ASCAT_PLUGIN_STRINGIFY_(x)
#if defined(__GXX_ABI_VERSION)
#define ASCAT_PLUGIN_CXX_ABI_ "c++ abi " ASCAT_PLUGIN_STRINGIFY(__GXX_ABI_VERSION)
#else
#define ASCAT_PLUGIN_CXX_ABI_ "c++ abi unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define ASCAT_PLUGIN_STDLIB_ ", libstdc++ cxx11 abi " ASCAT_PLUGIN_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_ABI_VERSION)
#define ASCAT_PLUGIN_STDLIB_ ", libc++ abi " ASCAT_PLUGIN_STRINGIFY(_LIBCPP_ABI_VERSION)
#else
#define ASCAT_PLUGIN_STDLIB_ ", standard library unknown"
#endif
#if defined(_GLIBCXX_DEBUG)
#define ASCAT_PLUGIN_DEBUG_ ", debug containers"
#else
#define ASCAT_PLUGIN_DEBUG_ ""
#endif
/// \endcond

namespace ascat {

/// The ABI tag of the translation unit that expands it: the C++ ABI version
/// of the compiler, the standard library and its dual-ABI switch, debug
/// containers, GMP's major version and the sizes of the library types the
/// interface holds.  Two binaries with equal tags lay out the interface's
/// types alike.  Internal linkage on purpose: each binary computes its own
/// (an inline function of the plug-in would resolve to ascat's copy).
/// Cost: a few string concatenations.
static inline std::string plugin_abi_tag_here() {
  return std::string(ASCAT_PLUGIN_CXX_ABI_ ASCAT_PLUGIN_STDLIB_ ASCAT_PLUGIN_DEBUG_) + ", gmp " +
         std::to_string(__GNU_MP_VERSION) + ", sizeof mpq_class " + std::to_string(sizeof(Rational)) +
         ", std::string " + std::to_string(sizeof(std::string)) + ", std::function " +
         std::to_string(sizeof(std::function<void()>)) + ", std::vector " + std::to_string(sizeof(std::vector<int>));
}

}  // namespace ascat

/// The three symbols a plug-in exports, with C linkage so that the loader
/// finds them by name (dlsym) and reads the first two without touching a
/// C++ type:
///   int ascat_plugin_interface_version(void)   ASCAT_PLUGIN_INTERFACE_VERSION as built
///   const char* ascat_plugin_abi_tag(void)      plugin_abi_tag_here() as built
///   void ascat_plugin_entry(ascat::AlgorithmEntry* out)   *out = entry_function()
/// `entry_function` is a function `ascat::AlgorithmEntry ()` of the plug-in;
/// it is called once per process (the loader keeps the entry), may throw
/// InputError, and its entry's name is replaced by `plugin:FILE`.  Write the
/// macro once, at namespace scope, in one file of the plug-in.
#define ASCAT_PLUGIN(entry_function)                                                 \
  extern "C" __attribute__((visibility("default"))) int ascat_plugin_interface_version(void) { \
    return ASCAT_PLUGIN_INTERFACE_VERSION;                                           \
  }                                                                                  \
  extern "C" __attribute__((visibility("default"))) const char* ascat_plugin_abi_tag(void) { \
    static const std::string tag = ::ascat::plugin_abi_tag_here();                   \
    return tag.c_str();                                                              \
  }                                                                                  \
  extern "C" __attribute__((visibility("default"))) void ascat_plugin_entry(::ascat::AlgorithmEntry* out) { \
    *out = entry_function();                                                         \
  }
