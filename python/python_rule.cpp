// The `python` algorithm source: a class of a Python file as an Algorithm.
#include "python/python_rule.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <pybind11/embed.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <sstream>
#include <thread>
#include <unordered_map>

namespace py = pybind11;

namespace ascat::python {

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kHashParameter = "file-sha256";

std::mutex g_interpreter_lock;

/// Starts the embedded interpreter once.  The thread that starts it hands
/// the GIL back at once: every call into Python, on whatever thread (the
/// search's workers too), takes it for the call only.
void ensure_interpreter(Interpreter how) {
  const std::lock_guard<std::mutex> guard(g_interpreter_lock);
  if (Py_IsInitialized()) return;
  if (how == Interpreter::host) throw InputError("python: no Python interpreter in this process");
  // Without Python's own signal handlers: Ctrl-C stays ascat's (a clean stop).
  py::initialize_interpreter(false);
  PyEval_SaveThread();
}

/// The last line of the traceback of the Python exception being handled:
/// "ValueError: message".
std::string last_line(py::error_already_set& e) {
  try {
    py::object lines = py::module_::import("traceback").attr("format_exception_only")(e.type(), e.value());
    std::string text;
    for (py::handle l : lines) text = py::str(l);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (!text.empty()) return text;
  } catch (const py::error_already_set&) {
  }
  return e.what();
}

/// Raises TimeoutError in a Python call that passed its deadline.  A call
/// registers itself (begin) and leaves (end) with the GIL held, and the
/// watchdog fires with the GIL held after checking, under its lock, that
/// the call is still there: so the exception can only land inside the call
/// it was meant for, and end() withdraws one that was set but not raised.
class Watchdog {
public:
  static Watchdog& instance() {
    // Never destroyed: its thread runs until the process ends.
    static Watchdog* w = new Watchdog;
    return *w;
  }

  void begin(unsigned long thread, Clock::time_point deadline) {
    {
      const std::lock_guard<std::mutex> guard(lock_);
      calls_[thread] = Call{deadline, false};
      if (!started_) {
        started_ = true;
        std::thread([this] { run(); }).detach();
      }
    }
    wake_.notify_one();
  }

  /// True when the call had passed its deadline.
  bool end(unsigned long thread) {
    const std::lock_guard<std::mutex> guard(lock_);
    const auto it = calls_.find(thread);
    const bool fired = it != calls_.end() && it->second.fired;
    if (fired) PyThreadState_SetAsyncExc(thread, nullptr);
    if (it != calls_.end()) calls_.erase(it);
    return fired;
  }

private:
  struct Call {
    Clock::time_point deadline;
    bool fired;
  };

  void run() {
    std::unique_lock<std::mutex> guard(lock_);
    for (;;) {
      wake_.wait_for(guard, std::chrono::milliseconds(10));
      std::vector<unsigned long> late;
      const Clock::time_point now = Clock::now();
      for (const auto& [thread, call] : calls_) {
        if (!call.fired && call.deadline <= now) late.push_back(thread);
      }
      if (late.empty()) continue;
      guard.unlock();
      {
        const py::gil_scoped_acquire gil;
        const std::lock_guard<std::mutex> again(lock_);
        for (unsigned long thread : late) {
          const auto it = calls_.find(thread);
          if (it == calls_.end() || it->second.fired) continue;
          it->second.fired = true;
          PyThreadState_SetAsyncExc(thread, PyExc_TimeoutError);
        }
      }
      guard.lock();
    }
  }

  std::mutex lock_;
  std::condition_variable wake_;
  std::map<unsigned long, Call> calls_;
  bool started_ = false;
};

/// A loaded rule file.  Held for the life of the process (never freed: a
/// Python object must not outlive the interpreter in a static destructor).
struct LoadedFile {
  std::string sha256;
  py::object module;
};

std::mutex g_files_lock;
std::map<std::string, LoadedFile*>& loaded_files() {
  static auto* files = new std::map<std::string, LoadedFile*>;
  return *files;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("python rule: cannot read '" + excerpt(path, 120) + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The module of `path`, loaded again when the file's content changed.
/// Precondition: the GIL is held.
const LoadedFile& load(const std::string& path) {
  const std::string content = read_file(path);
  const std::string sha =
      py::module_::import("hashlib").attr("sha256")(py::bytes(content)).attr("hexdigest")().cast<std::string>();
  const std::string key = std::filesystem::weakly_canonical(path).string();
  const std::lock_guard<std::mutex> guard(g_files_lock);
  LoadedFile*& slot = loaded_files()[key + "\n" + sha];
  if (slot != nullptr) return *slot;
  try {
    // The file's folder goes on the path, so that a rule may import its
    // neighbours; the module name is unique per content.
    const std::string folder = std::filesystem::path(key).parent_path().string();
    py::list sys_path = py::module_::import("sys").attr("path");
    if (!sys_path.contains(folder)) sys_path.insert(0, folder);
    py::module_ util = py::module_::import("importlib.util");
    py::object spec = util.attr("spec_from_file_location")("ascat_rule_" + sha.substr(0, 16), key);
    py::object module = util.attr("module_from_spec")(spec);
    spec.attr("loader").attr("exec_module")(module);
    slot = new LoadedFile{sha, module};
  } catch (py::error_already_set& e) {
    throw InputError("python rule '" + excerpt(path, 120) + "': the file raised while loading: " + last_line(e));
  }
  return *slot;
}

std::string text_of(py::handle h) { return py::str(h).cast<std::string>(); }

/// A parameter value or default as the command line spells it.
std::string parameter_text(py::handle v) { return py::isinstance<py::str>(v) ? v.cast<std::string>() : text_of(v); }

/// "others here: yes, occupied: 0,0 1,0" -- the view as a message shows it.
std::string describe(const View& v) {
  std::string s = "view (dimension " + std::to_string(v.dimension);
  if (v.others_here) s += std::string(", others here: ") + (*v.others_here ? "yes" : "no");
  if (v.occupied) {
    s += ", occupied:";
    for (const Point& p : *v.occupied) {
      s += " " + format_rational(p.x);
      if (v.dimension == 2) s += "," + format_rational(p.y);
    }
  }
  return s + ")";
}

/// The answers of the rule, per distinct view.
std::string cache_key(const View& v, std::size_t max_outcomes) {
  std::string k = std::to_string(v.dimension) + (v.others_here ? (*v.others_here ? "+" : "-") : "?");
  k += std::to_string(max_outcomes);
  if (v.occupied) {
    for (const Point& p : *v.occupied) k += ";" + format_rational(p.x) + "," + format_rational(p.y);
  }
  return k;
}

/// What a rule's class says it needs.
struct RuleClass {
  std::string file, name;
  std::vector<int> dimensions;
  Vision vision = Vision::blind;
  Multiplicity multiplicity = Multiplicity::none;
  Moves moves = Moves::rigid;
  bool infinite = false;
  bool has_frame_invariant = false;   // a frame_invariant(view) method
  bool has_scales_with_view = false;  // a scales_with_view(view) method
  std::vector<std::pair<std::string, std::string>> parameters;  // name, default
  std::string doc;
};

class PythonRule final : public Algorithm {
public:
  PythonRule(RuleClass c, py::object instance, AlgorithmSpec spec)
      : class_(std::move(c)), instance_(std::move(instance)), spec_(std::move(spec)) {}
  ~PythonRule() override {
    const py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  AlgorithmSpec spec() const override {
    AlgorithmSpec s = spec_;
    s.call_timeout = 0;
    return s;
  }
  Requirements requirements() const override {
    Requirements r;
    r.dimensions = class_.dimensions;
    r.vision = class_.vision;
    r.multiplicity = class_.multiplicity;
    r.defaults.dimension = class_.dimensions.front();
    r.defaults.vision = class_.vision;
    r.defaults.multiplicity = class_.multiplicity;
    r.defaults.moves = class_.moves;
    return r;
  }
  bool infinite() const override { return class_.infinite; }
  // The two promises of the Algorithm interface that let a search ask less
  // (fewer frames, one answer per shape of view), when the class makes them.
  bool frame_invariant(const View& view) const override {
    return class_.has_frame_invariant && promise("frame_invariant", invariant_, view);
  }
  bool scales_with_view(const View& view) const override {
    return class_.has_scales_with_view && promise("scales_with_view", scales_, view);
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion& e) const override {
    // The rule is a function of the view (docs/python.md): one answer per
    // distinct view, shared by every thread of a search, so that Python --
    // and its lock -- is met only on views not seen before.
    const std::string key = cache_key(view, class_.infinite ? e.max_outcomes : 0);
    if (auto hit = cached(key)) return {std::move(*hit)};
    // Askers are serialised by the GIL: the second of two threads that
    // missed the same view finds the first one's answer.
    const py::gil_scoped_acquire gil;
    if (auto hit = cached(key)) return {std::move(*hit)};
    Distribution d = ask(view, e);
    const std::unique_lock<std::shared_mutex> write(cache_lock_);
    return {cache_.emplace(key, std::move(d)).first->second};
  }

private:
  std::optional<Distribution> cached(const std::string& key) const {
    const std::shared_lock<std::shared_mutex> read(cache_lock_);
    const auto it = cache_.find(key);
    if (it == cache_.end()) return std::nullopt;
    return it->second;
  }

  [[noreturn]] void fail(const View& v, const std::string& why) const {
    throw AlgorithmFailure("python rule " + class_.name + " (" + excerpt(class_.file, 120) + ") on " + describe(v) + ": " +
                           why);
  }

  Rational exact(py::handle h, const View& v, const std::string& what) const {
    if (py::isinstance<py::bool_>(h)) fail(v, what + " is a bool, not a number");
    if (py::isinstance<py::int_>(h)) return Rational(text_of(h));
    if (py::isinstance(h, fraction_type())) {
      Rational q(text_of(h.attr("numerator")) + "/" + text_of(h.attr("denominator")));
      q.canonicalize();
      return q;
    }
    if (py::isinstance<py::float_>(h)) fail(v, what + " " + text_of(h) + " is a float: use fractions.Fraction");
    fail(v, what + " is a " + text_of(py::type::of(h).attr("__name__")) + ", not an int or a fractions.Fraction");
  }

  Point destination(py::handle h, const View& v, const std::string& what) const {
    const bool sequence = py::isinstance<py::tuple>(h) || py::isinstance<py::list>(h);
    if (!sequence) {
      if (v.dimension == 1) return Point(exact(h, v, what), Rational(0));
      fail(v, what + " is not a pair (x, y)");
    }
    py::sequence s = py::reinterpret_borrow<py::sequence>(h);
    if (s.size() != 2) fail(v, what + " has " + std::to_string(s.size()) + " coordinates, not 2");
    Point p(exact(s[0], v, what + "'s x"), exact(s[1], v, what + "'s y"));
    if (v.dimension == 1 && !p.is_real()) fail(v, what + " is off the line (y != 0) in dimension 1");
    return p;
  }

  static py::handle fraction_type() {
    // Looked up once, with the GIL held; the class outlives every rule.
    static py::handle t = py::object(py::module_::import("fractions").attr("Fraction")).release();
    return t;
  }

  /// The rule's answer to `method(view)`, True or False, asked once per
  /// distinct view like distribution() and kept in `answers`.
  bool promise(const char* method, std::unordered_map<std::string, bool>& answers, const View& view) const {
    const std::string key = cache_key(view, 0);
    {
      const std::shared_lock<std::shared_mutex> read(cache_lock_);
      const auto it = answers.find(key);
      if (it != answers.end()) return it->second;
    }
    const py::gil_scoped_acquire gil;
    bool answer = false;
    try {
      py::object r = instance_.attr(method)(python_view(view, Expansion{}));
      if (!py::isinstance<py::bool_>(r)) fail(view, std::string(method) + "() returned " + text_of(r) + ", not True or False");
      answer = r.cast<bool>();
    } catch (py::error_already_set& err) {
      fail(view, std::string(method) + "() raised " + last_line(err));
    }
    const std::unique_lock<std::shared_mutex> write(cache_lock_);
    return answers.emplace(key, answer).first->second;
  }

  /// The view as the rule sees it.  Precondition: the GIL is held.
  static py::object python_view(const View& v, const Expansion& e) {
    py::object view = py::module_::import("types").attr("SimpleNamespace")();
    view.attr("dimension") = v.dimension;
    view.attr("others_here") = v.others_here ? py::object(py::bool_(*v.others_here)) : py::none();
    view.attr("max_outcomes") = e.max_outcomes;
    if (v.occupied) {
      py::list occupied;
      for (const Point& p : *v.occupied) {
        py::object x = fraction_type()(format_rational(p.x)), y = fraction_type()(format_rational(p.y));
        occupied.append(py::make_tuple(x, y));
      }
      view.attr("occupied") = occupied;
    } else {
      view.attr("occupied") = py::none();
    }
    return view;
  }

  /// Asks Python and checks the answer.  Precondition: the GIL is held.
  Distribution ask(const View& v, const Expansion& e) const {
    py::object answer;
    // The identifier PyThreadState_SetAsyncExc() looks threads up by.
    const unsigned long thread = PyThread_get_thread_ident();
    const bool timed = spec_.call_timeout > 0;
    try {
      py::object view = python_view(v, e);
      if (timed) {
        const auto span = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spec_.call_timeout));
        Watchdog::instance().begin(thread, Clock::now() + span);
      }
      try {
        answer = instance_.attr("distribution")(view);
      } catch (py::error_already_set&) {
        if (timed && Watchdog::instance().end(thread)) {
          fail(v, "took more than " + text_of(py::float_(spec_.call_timeout)) + " s (--rule-timeout)");
        }
        throw;
      }
      if (timed && Watchdog::instance().end(thread)) {
        fail(v, "took more than " + text_of(py::float_(spec_.call_timeout)) + " s (--rule-timeout)");
      }
    } catch (py::error_already_set& err) {
      fail(v, "distribution() raised " + last_line(err));
    }
    return check(answer, v);
  }

  Distribution check(py::handle answer, const View& v) const {
    Distribution d;
    py::object outcomes = py::reinterpret_borrow<py::object>(answer);
    if (py::isinstance<py::dict>(answer)) {
      py::dict a = py::reinterpret_borrow<py::dict>(answer);
      if (!a.contains("outcomes")) fail(v, "the answer is a dict without 'outcomes'");
      outcomes = a["outcomes"];
      if (a.contains("residual")) {
        d.residual = exact(a["residual"], v, "the residual");
        if (d.residual < 0) fail(v, "the residual " + format_rational(d.residual) + " is negative");
        if (d.residual > 0 && !class_.infinite) fail(v, "a residual mass needs `infinite = True` on the class");
      }
    }
    if (!py::isinstance<py::list>(outcomes) && !py::isinstance<py::tuple>(outcomes)) {
      fail(v, "distribution() returned a " + text_of(py::type::of(outcomes).attr("__name__")) +
                  ", not a list of (probability, destination)");
    }
    std::size_t i = 0;
    for (py::handle item : outcomes) {
      const std::string what = "outcome " + std::to_string(i++);
      const bool pair = py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item);
      py::sequence s = pair ? py::reinterpret_borrow<py::sequence>(item) : py::sequence();
      if (!pair || (s.size() != 2 && s.size() != 3)) fail(v, what + " is not (probability, destination[, coins])");
      Outcome o;
      o.probability = exact(s[0], v, what + "'s probability");
      if (o.probability <= 0) fail(v, what + "'s probability " + format_rational(o.probability) + " is not positive");
      o.destination = destination(s[1], v, what + "'s destination");
      if (s.size() == 3) o.coins = exact(s[2], v, what + "'s coins");
      add_merged(d, o);
    }
    if (d.outcomes.empty()) fail(v, "distribution() returned no outcome");
    const Rational total = d.total() + d.residual;
    if (total != 1) fail(v, "the probabilities sum to " + format_rational(total) + ", not 1");
    return d;
  }

  RuleClass class_;
  py::object instance_;
  AlgorithmSpec spec_;
  mutable std::shared_mutex cache_lock_;
  mutable std::unordered_map<std::string, Distribution> cache_;
  mutable std::unordered_map<std::string, bool> invariant_, scales_;
};

/// Reads what class `name` of `file` declares.  Precondition: the GIL.
RuleClass read_class(const std::string& file, const std::string& name, py::object cls) {
  RuleClass c;
  c.file = file;
  c.name = name;
  const std::string who = "python rule " + name + " (" + excerpt(file, 120) + "): ";
  const auto attr = [&](const char* a) { return py::hasattr(cls, a) ? cls.attr(a) : py::object(); };
  py::object dims = attr("dimension");
  if (!dims) throw InputError(who + "the class does not say its `dimension` (1, 2 or [1, 2])");
  if (py::isinstance<py::int_>(dims)) c.dimensions.push_back(dims.cast<int>());
  else if (py::isinstance<py::list>(dims) || py::isinstance<py::tuple>(dims)) {
    for (py::handle d : dims) c.dimensions.push_back(py::isinstance<py::int_>(d) ? d.cast<int>() : 0);
  }
  if (c.dimensions.empty() ||
      std::any_of(c.dimensions.begin(), c.dimensions.end(), [](int d) { return d != 1 && d != 2; })) {
    throw InputError(who + "`dimension` must be 1, 2 or a list of them, not " + text_of(dims));
  }
  const auto flag = [&](const char* a) {
    py::object v = attr(a);
    if (!v) return false;
    if (!py::isinstance<py::bool_>(v)) throw InputError(who + "`" + a + "` must be True or False, not " + text_of(v));
    return v.cast<bool>();
  };
  c.vision = flag("vision") ? Vision::locations : Vision::blind;
  c.multiplicity = flag("multiplicity") ? Multiplicity::weak_local : Multiplicity::none;
  c.infinite = flag("infinite");
  c.has_frame_invariant = py::hasattr(cls, "frame_invariant");
  c.has_scales_with_view = py::hasattr(cls, "scales_with_view");
  if (py::object m = attr("moves")) c.moves = parse_moves(parameter_text(m));
  if (py::object p = attr("parameters")) {
    if (!py::isinstance<py::dict>(p)) throw InputError(who + "`parameters` must be a dict of name: default");
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(p)) {
      const std::string key = parameter_text(k);
      if (key == kHashParameter) throw InputError(who + "the parameter name '" + key + "' is ascat's");
      c.parameters.emplace_back(key, parameter_text(v));
    }
  }
  if (!py::hasattr(cls, "distribution")) throw InputError(who + "the class has no distribution(view) method");
  if (py::object d = attr("__doc__"); d && !d.is_none()) {
    std::string doc = text_of(d);
    const std::size_t start = doc.find_first_not_of(" \n\t");
    doc = start == std::string::npos ? "" : doc.substr(start);
    c.doc = doc.substr(0, doc.find('\n'));
  }
  return c;
}

AlgorithmEntry resolve(Interpreter how, const std::string& rest) {
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
    throw InputError("python algorithm '" + excerpt(rest, 120) + "': expected python:FILE:CLASS");
  }
  const std::string file = rest.substr(0, colon), name = rest.substr(colon + 1);
  ensure_interpreter(how);
  const py::gil_scoped_acquire gil;
  const LoadedFile& loaded = load(file);
  if (!py::hasattr(loaded.module, name.c_str())) {
    throw InputError("python rule file '" + excerpt(file, 120) + "' has no class '" + excerpt(name) + "'");
  }
  const RuleClass c = read_class(file, name, loaded.module.attr(name.c_str()));
  AlgorithmEntry e;
  e.paper = c.doc.empty() ? "a rule written in Python: class " + name + " of " + file : c.doc;
  e.sensors = std::string(c.vision == Vision::locations ? "vision" : "blind") +
              (c.multiplicity == Multiplicity::weak_local ? " + weak-local" : "");
  for (int d : c.dimensions) e.dimensions += (e.dimensions.empty() ? "" : ", ") + std::to_string(d);
  for (const auto& [key, value] : c.parameters) e.parameters.push_back({key, "text", {}, value, "parameter of the rule"});
  e.parameters.push_back({kHashParameter, "hex digest", {}, loaded.sha256, "the rule file's SHA-256 (checked)"});
  const std::string sha = loaded.sha256;
  e.make = [how, file, name, sha](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
    if (spec.params.at(kHashParameter) != sha) {
      throw InputError("python rule file '" + excerpt(file, 120) + "' has changed: its SHA-256 is " + sha + ", not " +
                       excerpt(spec.params.at(kHashParameter), 80) + " as recorded");
    }
    ensure_interpreter(how);
    const py::gil_scoped_acquire gil;
    const LoadedFile& f = load(file);
    if (f.sha256 != sha) throw InputError("python rule file '" + excerpt(file, 120) + "' changed while it was in use");
    py::object cls = f.module.attr(name.c_str());
    RuleClass c = read_class(file, name, cls);
    py::dict kwargs;
    for (const auto& [key, value] : spec.params) {
      if (key != kHashParameter) kwargs[py::str(key)] = value;
    }
    py::object instance;
    try {
      instance = cls(**kwargs);
    } catch (py::error_already_set& err) {
      throw InputError("python rule " + name + " (" + excerpt(file, 120) + "): the class raised on its parameters: " +
                       last_line(err));
    }
    return std::make_unique<PythonRule>(std::move(c), std::move(instance), spec);
  };
  return e;
}

}  // namespace

void register_python_source(Interpreter how) {
  register_algorithm_source({"python", "python:FILE:CLASS", [how](const std::string& rest) { return resolve(how, rest); }});
}

}  // namespace ascat::python
