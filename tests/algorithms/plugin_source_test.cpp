// The plug-in loader in-process: the example plug-in (examples/plugin,
// k-points) resolved through make_algorithm() as any algorithm, its name and
// spec under the `plugin:FILE` spelling, its distributions, and the
// refusals of the loader, each one line naming the file.  This binary hosts
// plug-ins as ascat does (ascat_plugin_host in tests/CMakeLists.txt).
#include "algorithms/plugin_source.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace ascat;
namespace fs = std::filesystem;

const std::string kPlugin = ASCAT_K_POINTS;

/// The message of the InputError that find_algorithm(name) throws ("" when
/// none).
std::string refusal(const std::string& name) {
  try {
    find_algorithm(name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

View together() {
  View v;
  v.dimension = 2;
  v.others_here = true;
  return v;
}

TEST(PluginSource, EveryProgramHasIt) {
  bool found = false;
  for (const AlgorithmSource& s : algorithm_sources()) found = found || (s.prefix == "plugin" && s.usage == "plugin:FILE");
  EXPECT_TRUE(found);
  // The catalogue does not list plug-ins.
  for (const AlgorithmEntry& e : algorithm_catalogue()) EXPECT_EQ(e.name.find("plugin"), std::string::npos) << e.name;
}

TEST(PluginSource, TheExampleIsAnAlgorithm) {
  const AlgorithmEntry e = find_algorithm("plugin:" + kPlugin);
  EXPECT_EQ(e.name, "plugin:" + kPlugin);
  ASSERT_EQ(e.parameters.size(), 1u);
  EXPECT_EQ(e.parameters[0].name, "k");
  EXPECT_EQ(e.parameters[0].default_value, "2");
  const auto a = make_algorithm({"plugin:" + kPlugin, {{"k", "3"}}, 2});
  // The spec rebuilds it: the loader's name, the plug-in's parameters.
  EXPECT_EQ(a->spec().name, "plugin:" + kPlugin);
  EXPECT_EQ(a->spec().params, (std::map<std::string, std::string>{{"k", "3"}}));
  EXPECT_EQ(a->requirements().defaults.dimension, 2);
  const Distribution d = a->distribution(together());
  ASSERT_EQ(d.outcomes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(d.outcomes[i].probability, Rational(1, 3));
    EXPECT_EQ(d.outcomes[i].destination, Point(Rational(1), Rational(i)));
  }
  View alone = together();
  alone.others_here = false;
  const Distribution s = a->distribution(alone);
  ASSERT_EQ(s.outcomes.size(), 1u);
  EXPECT_EQ(s.outcomes[0].destination, Point());
  // The declared default, and the factory's own refusal.
  EXPECT_EQ(make_algorithm({"plugin:" + kPlugin, {}, 2})->spec().params.at("k"), "2");
  EXPECT_THROW(make_algorithm({"plugin:" + kPlugin, {{"k", "0"}}, 2}), InputError);
  EXPECT_THROW(make_algorithm({"plugin:" + kPlugin, {{"j", "2"}}, 2}), InputError);
}

TEST(PluginSource, AnotherSpellingIsAnotherName) {
  // The same library, loaded once, under the name each spelling gives.
  const fs::path p(kPlugin);
  const std::string other = (p.parent_path() / "." / p.filename()).string();
  const auto a = make_algorithm({"plugin:" + other, {{"k", "2"}}, 2});
  EXPECT_EQ(a->spec().name, "plugin:" + other);
  EXPECT_EQ(make_algorithm({"plugin:" + kPlugin, {{"k", "2"}}, 2})->spec().name, "plugin:" + kPlugin);
}

TEST(PluginSource, RefusalsNameTheFile) {
  const std::string missing = (fs::temp_directory_path() / ("no-such-plugin-" + std::to_string(::getpid()) + ".so")).string();
  EXPECT_EQ(refusal("plugin:" + missing), "plugin:" + missing + ": cannot open '" + missing + "': No such file or directory");
  const std::string text = (fs::temp_directory_path() / ("text-plugin-" + std::to_string(::getpid()) + ".so")).string();
  std::ofstream(text) << "not a library\n";
  const std::string t = refusal("plugin:" + text);
  EXPECT_EQ(t.rfind("plugin:" + text + ": cannot open: ", 0), 0u) << t;
  fs::remove(text);
  EXPECT_EQ(refusal(std::string("plugin:") + ASCAT_NOT_A_PLUGIN),
            std::string("plugin:") + ASCAT_NOT_A_PLUGIN +
                ": not an ascat plug-in (it has no symbol ascat_plugin_interface_version; see ASCAT_PLUGIN in "
                "algorithms/plugin.hpp)");
  const std::string v = std::to_string(ASCAT_PLUGIN_VERSION);
  EXPECT_EQ(refusal(std::string("plugin:") + ASCAT_OTHER_VERSION),
            std::string("plugin:") + ASCAT_OTHER_VERSION + ": built against interface version " +
                std::to_string(ASCAT_PLUGIN_VERSION + 1) + ", this ascat has " + v +
                ": rebuild it against this ascat's headers");
  const std::string abi = refusal(std::string("plugin:") + ASCAT_OTHER_ABI);
  EXPECT_EQ(abi.rfind(std::string("plugin:") + ASCAT_OTHER_ABI + ": built with ABI 'c++ abi 0', this ascat has '", 0), 0u)
      << abi;
  EXPECT_NE(abi.find("rebuild it with this ascat's compiler and standard library"), std::string::npos) << abi;
  EXPECT_EQ(refusal("plugin:"), "plugin: needs a file, plugin:FILE (a shared library built against algorithms/plugin.hpp)");
}

}  // namespace
