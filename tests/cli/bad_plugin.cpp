// The libraries the plug-in loader must refuse, one per value of
// ASCAT_BAD_PLUGIN (tests/CMakeLists.txt builds each): 0, a shared object
// that is not a plug-in; 1, a plug-in built against another interface
// version; 2, a plug-in of the right version whose compiler had another ABI;
// 3, a plug-in of another version that calls a function this ascat does not
// have (RTLD_NOW refuses it; the loader still reads its version).  These
// include none of ascat's headers: the loader reads the first two symbols as
// C functions and must stop before it asks for the entry.  4, a well-built
// plug-in whose distribution is malformed (probabilities summing to 1/2),
// which the loader's wrapper refuses when the engine asks.  The current version
// comes from the build (ASCAT_CURRENT_VERSION, read from algorithms/plugin.hpp).

#if ASCAT_BAD_PLUGIN == 0

extern "C" int not_an_ascat_plugin(void) { return 0; }

#elif ASCAT_BAD_PLUGIN == 1

extern "C" int ascat_plugin_interface_version(void) { return ASCAT_CURRENT_VERSION + 1; }
extern "C" const char* ascat_plugin_abi_tag(void) { return "never read"; }
extern "C" void ascat_plugin_entry(void*) {}

#elif ASCAT_BAD_PLUGIN == 2

extern "C" int ascat_plugin_interface_version(void) { return ASCAT_CURRENT_VERSION; }
extern "C" const char* ascat_plugin_abi_tag(void) { return "c++ abi 0"; }
extern "C" void ascat_plugin_entry(void*) {}

#elif ASCAT_BAD_PLUGIN == 3

extern "C" int ascat_function_of_another_version(void);
extern "C" int ascat_plugin_interface_version(void) { return ASCAT_CURRENT_VERSION + 1; }
extern "C" const char* ascat_plugin_abi_tag(void) { return "never read"; }
extern "C" void ascat_plugin_entry(void*) { ascat_function_of_another_version(); }

#elif ASCAT_BAD_PLUGIN == 4

#include "algorithms/plugin.hpp"

namespace {

using namespace ascat;

class HalfMass final : public Algorithm {
public:
  AlgorithmSpec spec() const override { return {"half-mass", {}, 0}; }
  Requirements requirements() const override {
    return {{2}, Vision::blind, Multiplicity::weak_local,
            Model{2, Vision::blind, Multiplicity::weak_local, Moves::rigid, Rational(0)}};
  }
  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    if (!view.others_here.value_or(true)) return {stay()};
    Distribution d;
    add_merged(d, {Rational(1, 2), Point(1), Rational(1)});
    return {d};
  }
};

AlgorithmEntry half_mass_entry() {
  return {"half-mass", "a malformed distribution: 1/2 at (1, 0) and nothing else", "blind + weak-local", "2", {},
          [](const AlgorithmSpec&) -> std::unique_ptr<Algorithm> { return std::make_unique<HalfMass>(); }};
}

}  // namespace

ASCAT_PLUGIN(half_mass_entry)

#endif
