// The loader of C++ plug-ins (`plugin:FILE`).  The order of its checks is
// the point: the library is opened, its interface version read through a
// C function, its ABI tag compared, and only then is a C++ object (the
// entry) exchanged with it, so that a plug-in built against other headers
// or by another compiler is refused with a message instead of crashing.
#include "algorithms/plugin_source.hpp"

#include "algorithms/plugin.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace ascat {

namespace {

using VersionFunction = int (*)();
using TagFunction = const char* (*)();
using EntryFunction = void (*)(AlgorithmEntry*);

/// The view as a message shows it: "dimension 2, others here: yes,
/// occupied: 0,0 1,0".
std::string view_text(const View& v) {
  std::string s = "dimension " + std::to_string(v.dimension);
  if (v.others_here) s += std::string(", others here: ") + (*v.others_here ? "yes" : "no");
  if (v.occupied) {
    s += ", occupied:";
    for (const Point& p : *v.occupied) s += " " + excerpt(format_point(p), 60);
  }
  return s;
}

/// What is wrong with `d` as an answer for `view`, or "" when nothing is:
/// the invariants of Distribution (positive probabilities, distinct
/// destinations, probabilities plus a non-negative residual summing to 1),
/// real destinations on the line, non-negative coins.
std::string distribution_fault(const Distribution& d, const View& view) {
  if (d.outcomes.empty()) return "no outcome";
  if (d.residual < 0) return "a negative residual " + excerpt(format_rational(d.residual));
  std::vector<const Point*> destinations;
  for (const Outcome& o : d.outcomes) {
    if (o.probability <= 0) return "the probability " + excerpt(format_rational(o.probability)) + " is not positive";
    if (o.coins < 0) return "a negative coin count";
    if (view.dimension == 1 && !o.destination.is_real()) {
      return "the destination " + excerpt(format_point(o.destination)) + " is off the line";
    }
    destinations.push_back(&o.destination);
  }
  std::sort(destinations.begin(), destinations.end(), [](const Point* a, const Point* b) { return *a < *b; });
  for (std::size_t i = 1; i < destinations.size(); ++i) {
    if (*destinations[i] == *destinations[i - 1]) {
      return "the destination " + excerpt(format_point(*destinations[i])) + " twice (merge with add_merged())";
    }
  }
  const Rational sum = d.total() + d.residual;
  if (sum != 1) return "probabilities and residual sum to " + excerpt(format_rational(sum)) + ", not 1";
  return "";
}

/// The plug-in's algorithm under its `plugin:FILE` name.  A plug-in cannot
/// know the name it is loaded under, and spec() must return the name that
/// rebuilds the algorithm (certificates store it), so every algorithm of a
/// plug-in is wrapped.  Every virtual function of Algorithm is forwarded:
/// one added to Algorithm must be added here (and bumps the interface
/// version).  The wrapper holds nothing mutable, so it is as safe to share
/// between threads as the algorithm it wraps.
///
/// The distributions are checked before the engine sees them: a built-in
/// algorithm's are trusted (its tests check them), but a plug-in's are
/// someone else's code, and a malformed one would make every verdict
/// wrong, the certificate checker's included, since it asks the same
/// plug-in.  A fault is an AlgorithmFailure, which stops a search as a limit
/// does.  Cost: O(k log k) comparisons for k outcomes, per call.
class PluginAlgorithm final : public Algorithm {
public:
  PluginAlgorithm(std::unique_ptr<Algorithm> inner, std::string name)
      : inner_(std::move(inner)), name_(std::move(name)) {}

  AlgorithmSpec spec() const override {
    AlgorithmSpec s = inner_->spec();
    s.name = name_;
    return s;
  }
  Requirements requirements() const override { return inner_->requirements(); }
  std::vector<Distribution> alternatives(const View& view, const Expansion& e) const override {
    std::vector<Distribution> a = inner_->alternatives(view, e);
    if (a.empty()) fail(view, "alternatives() returned no distribution");
    check(a, view, "alternative");
    return a;
  }
  std::vector<Distribution> suggested_alternatives(const View& view, const std::vector<Point>& points) const override {
    std::vector<Distribution> a = inner_->suggested_alternatives(view, points);
    check(a, view, "suggested alternative");
    return a;
  }
  bool takes_suggestions() const override { return inner_->takes_suggestions(); }
  bool frame_invariant(const View& view) const override { return inner_->frame_invariant(view); }
  bool scales_with_view(const View& view) const override { return inner_->scales_with_view(view); }
  SuggestionRule suggestion_rule() const override { return inner_->suggestion_rule(); }
  bool infinite() const override { return inner_->infinite(); }

private:
  [[noreturn]] void fail(const View& view, const std::string& what) const {
    throw AlgorithmFailure(excerpt(name_, 200) + ": for the view (" + view_text(view) + "): " + what);
  }
  void check(const std::vector<Distribution>& a, const View& view, const char* kind) const {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string fault = distribution_fault(a[i], view);
      if (!fault.empty()) fail(view, std::string(kind) + " " + std::to_string(i + 1) + ": " + fault);
    }
  }

  std::unique_ptr<Algorithm> inner_;
  std::string name_;
};

/// The text of the last dl* failure, or `fallback`.
std::string dl_error(const char* fallback) {
  const char* e = dlerror();
  return e != nullptr ? std::string(e) : std::string(fallback);
}

/// "x, y" tags as the parts that differ ("c++ abi 1017 here, 1018 there"),
/// or both whole when they do not have the same parts.
std::string tag_difference(const std::string& theirs, const std::string& ours) {
  const auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = s.find(", ", start);
      parts.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) return parts;
      start = comma + 2;
    }
  };
  const std::vector<std::string> a = split(theirs), b = split(ours);
  if (a.size() != b.size()) return "'" + excerpt(theirs, 200) + "', this ascat has '" + ours + "'";
  std::string plugin_side, ascat_side;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    plugin_side += (plugin_side.empty() ? "" : ", ") + excerpt(a[i], 60);
    ascat_side += (ascat_side.empty() ? "" : ", ") + b[i];
  }
  return "'" + plugin_side + "', this ascat has '" + ascat_side + "'";
}

InputError version_mismatch(const std::string& who, int version) {
  return InputError(who + ": built against interface version " + std::to_string(version) + ", this ascat has " +
                    std::to_string(ASCAT_PLUGIN_INTERFACE_VERSION) + ": rebuild it against this ascat's headers");
}

/// The library at `path` (canonical) opened, checked, and its entry.
/// `who` ("plugin:FILE") starts every message.
AlgorithmEntry load(const std::string& path, const std::string& who) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const std::string error = dl_error("dlopen failed");
    // A plug-in built against other headers often fails here, on a symbol
    // that this ascat no longer has.  Opened lazily (function symbols bound
    // on first call, never here) it may still tell its version, and that
    // says what to do better than the missing symbol does.
    if (void* lazy = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL)) {
      const auto version = reinterpret_cast<VersionFunction>(dlsym(lazy, "ascat_plugin_interface_version"));
      const int v = version != nullptr ? version() : ASCAT_PLUGIN_INTERFACE_VERSION;
      // Nothing of the library has been used: closing it is safe.
      dlclose(lazy);
      if (v != ASCAT_PLUGIN_INTERFACE_VERSION) throw version_mismatch(who, v);
    }
    throw InputError(who + ": cannot open: " + error);
  }
  // From here on the library stays open even when it is refused: its static
  // constructors have run, and closing it would run their destructors in a
  // library we do not trust.
  const auto symbol = [&](const char* name) {
    void* s = dlsym(handle, name);
    if (s == nullptr) {
      throw InputError(who + ": not an ascat plug-in (it has no symbol " + name +
                       "; see ASCAT_PLUGIN in algorithms/plugin.hpp)");
    }
    return s;
  };
  const auto version = reinterpret_cast<VersionFunction>(symbol("ascat_plugin_interface_version"));
  const int v = version();
  if (v != ASCAT_PLUGIN_INTERFACE_VERSION) throw version_mismatch(who, v);
  const auto tag = reinterpret_cast<TagFunction>(symbol("ascat_plugin_abi_tag"));
  const char* theirs = tag();
  const std::string ours = plugin_abi_tag_here();
  if (theirs == nullptr || ours != theirs) {
    throw InputError(who + ": built with ABI " + tag_difference(theirs != nullptr ? theirs : "", ours) +
                     ": rebuild it with this ascat's compiler and standard library");
  }
  const auto entry_function = reinterpret_cast<EntryFunction>(symbol("ascat_plugin_entry"));
  AlgorithmEntry entry;
  try {
    entry_function(&entry);
  } catch (const InputError& e) {
    throw InputError(who + ": " + e.what());
  } catch (const std::exception& e) {
    throw InputError(who + ": its entry function failed: " + e.what());
  }
  // The name is the loader's (find_algorithm() sets it); the checks need
  // one.
  entry.name = who;
  try {
    check_algorithm_entry(entry);
  } catch (const std::invalid_argument& e) {
    throw InputError(who + ": malformed entry: " + e.what());
  }
  return entry;
}

/// The loaded libraries by canonical path, with their entries.  Allocated
/// once and never destroyed: the entries' factories are code of the
/// libraries, and no destructor must run them after the libraries' own
/// finalisers at exit.
struct Loaded {
  std::mutex lock;
  std::map<std::string, AlgorithmEntry> entries;
};

Loaded& loaded() {
  static Loaded* l = new Loaded;
  return *l;
}

AlgorithmEntry resolve(const std::string& file) {
  const std::string who = "plugin:" + excerpt(file, 200);
  if (file.empty()) throw InputError("plugin: needs a file, plugin:FILE (a shared library built against algorithms/plugin.hpp)");
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::canonical(file, ec);
  if (ec) throw InputError(who + ": cannot open '" + excerpt(file, 200) + "': " + ec.message());
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(who + ": not a regular file");
  Loaded& l = loaded();
  AlgorithmEntry entry;
  {
    // Held during the load, so that two threads resolving one file load
    // it once.
    const std::lock_guard<std::mutex> guard(l.lock);
    auto it = l.entries.find(path.string());
    if (it == l.entries.end()) it = l.entries.emplace(path.string(), load(path.string(), who)).first;
    entry = it->second;
  }
  // The name as spelt, which the certificate stores and `ascat verify`
  // resolves again.
  const std::string name = "plugin:" + file;
  entry.name = name;
  entry.make = [make = std::move(entry.make), name](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
    std::unique_ptr<Algorithm> a = make(spec);
    if (a == nullptr) throw InputError(excerpt(name, 200) + ": its factory returned no algorithm");
    return std::make_unique<PluginAlgorithm>(std::move(a), name);
  };
  return entry;
}

}  // namespace

AlgorithmSource plugin_source() {
  return {"plugin", "plugin:FILE", resolve};
}

}  // namespace ascat
