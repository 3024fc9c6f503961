// The plugin loader and registry: ABI refusal, duplicates, unknown types, lifetime.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "crackle/bulk_law.hpp"
#include "crackle/plugin.hpp"
#include "crackle_test.hpp"

using namespace crackle;

TEST_CASE("a plugin of another ABI is refused, naming both ABI numbers") {
  PluginLoader loader;
  try {
    loader.loadDirectory(CRACKLE_BINARY_DIR "/tests/bad_abi_plugins");
    FAIL("the plugin was loaded");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("ABI 999") != std::string::npos);
    CHECK(msg.find("has ABI " + std::to_string(kAbiVersion)) != std::string::npos);
    CHECK(msg.find("libcrackle_test_bad_abi.so") != std::string::npos);
  }
}

TEST_CASE("a library that is not a plugin, or does not load, is an error quoting the reason") {
  PluginLoader loader;
  CHECK_THROWS_WITH_AS(loader.loadLibrary(CRACKLE_SOURCE_DIR "/LICENSE"),
                       doctest::Contains("not a loadable plugin library"), InputError);
}

TEST_CASE("two types of one name are refused, naming both libraries") {
  test::loadPlugins();
  Registry& reg = Registry::instance();
  const TypeEntry* nh = reg.find("bulk_law", "neo_hookean");
  REQUIRE(nh != nullptr);
  TypeEntry twin = *nh;
  reg.beginLibrary("/tmp/libtwin.so", nullptr);
  try {
    reg.add(twin);
    FAIL("a duplicate was registered");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("libcrackle_elastic.so") != std::string::npos);
    CHECK(msg.find("/tmp/libtwin.so") != std::string::npos);
  }
  reg.endLibrary();
}

TEST_CASE("an unknown type lists the known ones and the folders searched, with did-you-mean") {
  test::loadPlugins();
  const std::string msg = Registry::instance().unknownTypeMessage("bulk_law", "neo_hooke");
  CHECK(msg.find("did you mean 'neo_hookean'") != std::string::npos);
  CHECK(msg.find("lib/crackle") != std::string::npos);
}

TEST_CASE("an object keeps its library loaded and carries its type and instance names") {
  auto law = test::make<BulkLaw>("neo_hookean", test::kRock);
  CHECK(law->typeName() == "neo_hookean");
  CHECK(law->density() == doctest::Approx(2700));
  CHECK(law.use_count() == 1);
}

TEST_CASE("defaults that name plugin types come from the plugins: the crack law, the detector, post") {
  test::loadPlugins();
  Registry& reg = Registry::instance();
  CHECK(reg.defaultType("crack_law") == "mixed_mode");        // declared by crackle_fracture
  CHECK(reg.defaultType("event_detector") == "crack_break");  // declared by crackle_seismicity
  CHECK(reg.defaultType("bulk_law").empty());                 // none declared: a scene must name it
  REQUIRE(reg.postRunStage() != nullptr);
  CHECK(reg.postRunStage()->library.find("libcrackle_seismicity.so") != std::string::npos);
  // A second declaration is refused, naming both libraries.
  reg.beginLibrary("/tmp/libother.so", nullptr);
  try {
    reg.setDefaultType("crack_law", "mode_I_cohesive");
    FAIL("a second default crack law was accepted");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("'mixed_mode' from") != std::string::npos);
    CHECK(msg.find("libcrackle_fracture.so") != std::string::npos);
    CHECK(msg.find("/tmp/libother.so") != std::string::npos);
  }
  PostRunStage other;
  other.run = [](const std::string&, const YAML::Node&, const std::string&, const std::string&, long&) {
    return nlohmann::json::object();
  };
  CHECK_THROWS_WITH_AS(reg.setPostRunStage(other), doctest::Contains("libcrackle_seismicity.so"), InputError);
  reg.endLibrary();
  CHECK(reg.defaultType("crack_law") == "mixed_mode");
}

TEST_CASE("a plugin of another compiler, standard library or debug mode is refused with the fix") {
  const std::string core = compilerId();
  const std::string other_family =
      core.rfind("gcc", 0) == 0 ? "clang-14" + core.substr(core.find(' ')) : "gcc-12" + core.substr(core.find(' '));
  const std::string compiler = compilerMismatchMessage("law", other_family);
  CHECK(compiler.find("plugin 'law' was built with " + other_family + ", crackle with " + core) == 0);
  CHECK(compiler.find("configure the plugin with -DCMAKE_CXX_COMPILER=/") != std::string::npos);
  const std::string debug = compilerMismatchMessage("law", core + " debug-mode");
  CHECK(debug.find("the plugin was built with -D_GLIBCXX_DEBUG") != std::string::npos);
  CHECK(debug.find("-D_GLIBCXX_ASSERTIONS keeps the checks") != std::string::npos);
  const std::string abi = compilerMismatchMessage("law", core.substr(0, core.find(' ')) + " libstdc++-cxx11abi0");
  CHECK(abi.find("the standard library or its ABI differs") != std::string::npos);
}
