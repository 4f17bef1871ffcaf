// `ascat trapset --u SPEC [--max-size K] [--json]`: the complete search for
// a trap set of a periodic u sequence (engine/conjecture/trap_set.hpp;
// docs/conjecture.md).  Exit 0 with the answer (found or not: both are
// results), 2 for bad input, 130 after the partial report of a run stopped
// by Ctrl-C.
#include "algorithms/u_sequence.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/game_options.hpp"
#include "engine/conjecture/trap_set.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ascat::cli {

namespace {

/// The largest --max-size: size 7 takes seconds for two values, and each
/// size beyond multiplies that (docs/conjecture.md, "Cost").
constexpr std::uint64_t kMaxTrapsetSize = 12;

/// "3..6", "3", or "none".
std::string sizes_text(const std::vector<std::size_t>& s) {
  if (s.empty()) return "none";
  if (s.size() == 1) return std::to_string(s.front());
  return std::to_string(s.front()) + ".." + std::to_string(s.back());
}

/// "1 point", "4 points".
std::string count(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string values_text(const std::vector<Point>& v) {
  std::string s;
  for (const Point& u : v) s += (s.empty() ? "" : " ") + format_point(u);
  return s;
}

void print_text(const TrapSetResult& r, const std::string& spelling, std::size_t period, double seconds) {
  std::ostringstream out;
  out << "u = " << spelling << ": " << count(r.values.size(), "distinct nonzero value")
      << (r.values.empty() ? "" : " " + values_text(r.values));
  if (r.values.size() != period) out << " (zero values dropped, repeated values merged)";
  out << "\n";
  const std::size_t first = r.values.size() + 1;
  if (r.interrupted) {
    out << "interrupted: partial result; ";
    if (r.sizes_searched.empty()) {
      out << "no size was searched to its end (the first is " << first << "), nothing is proved\n";
    } else {
      const std::string most = count(r.sizes_searched.back(), "point");
      out << "none with at most " << most << " (searched sizes " << sizes_text(r.sizes_searched) << " of " << first
          << ".." << r.max_size << "; this is a proof about every set of at most " << most << ")\n";
    }
  } else if (r.answer == TrapSetAnswer::none_any_size) {
    out << "none of any size: no open half-plane through the origin contains every u value (proof)\n";
  } else if (r.answer == TrapSetAnswer::none_up_to_size) {
    const std::string most = count(r.max_size, "point");
    out << "none with at most " << most << " (";
    if (r.sizes_searched.empty()) {
      out << "no size searched: a trap set of " << count(r.values.size(), "value") << " has at least "
          << count(first, "point");
    } else {
      out << "searched sizes " << sizes_text(r.sizes_searched) << "; this is a proof about every set of at most "
          << most;
    }
    out << ")\n";
  } else {
    out << "found: a trap set of " << count(r.points.size(), "point") << " (searched sizes " << sizes_text(r.sizes_searched) << ", so none has fewer); the point 0,0 has the "
        << "identity frame\n";
    for (const TrapFrame& f : r.frames) {
      out << "point " << format_point(f.point) << ": " << (f.mirror ? "mirrored" : "direct") << " z = " << format_point(f.z);
      const char* sep = ": ";
      for (const Point& u : r.values) {
        out << sep << format_point(u) << " -> " << format_point(f.point + f.z * (f.mirror ? conj(u) : u));
        sep = "; ";
      }
      out << "\n";
    }
  }
  out << "nodes: " << r.nodes << ", seconds: " << std::fixed << std::setprecision(3) << seconds << "\n";
  std::cout << out.str();
}

}  // namespace

int run_trapset(const std::vector<std::string>& args) {
  po::options_description d("ascat trapset");
  d.add_options()
      ("u", po::value<std::string>(), "the u sequence: alternating | periodic:x,y;x,y;... (circle is not periodic)")
      ("max-size", po::value<std::size_t>()->default_value(6), "search sets of at most this many points (1 to 12)")
      ("json", "print one JSON object instead of the text report");
  po::variables_map vm;
  if (!parse_command("trapset", d, args, vm)) return 0;
  if (!vm.count("u")) throw InputError("trapset needs --u SPEC (alternating or periodic:x,y;x,y;...)");
  const std::size_t max_size = static_cast<std::size_t>(unsigned_option(vm, "max-size", 1, kMaxTrapsetSize));
  const std::unique_ptr<USequence> seq = make_u_sequence(vm["u"].as<std::string>());
  const std::optional<std::size_t> period = seq->period();
  if (!period) {
    throw InputError("--u " + excerpt(seq->spelling()) +
                     " is not periodic: trapset needs finitely many values (alternating or periodic:x,y;...)");
  }
  std::vector<Point> values;
  for (std::size_t i = 0; i < *period; ++i) values.push_back(seq->at(i));

  const SigintScope sigint;
  TrapSetOptions options;
  options.max_size = max_size;
  options.interrupt = SigintScope::flag();
  const auto t0 = std::chrono::steady_clock::now();
  const TrapSetResult r = find_trap_set(values, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (vm.count("json")) std::cout << trap_set_json(r, seconds).dump() << "\n";
  else print_text(r, seq->spelling(), *period, seconds);
  return r.interrupted ? kExitInterrupted : 0;
}

}  // namespace ascat::cli
