// A scene's YAML before validation: duplicate keys, and `--set` overrides (their places, a path
// through a value, anchors).
#include <doctest/doctest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "crackle/params.hpp"
#include "crackle/scene.hpp"

using namespace crackle;

namespace {

// The first diagnostic of an InputError thrown by `f`, as the command line prints it.
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics().empty() ? e.what() : e.diagnostics().front().str();
  }
  return "no error";
}

ParamSpec timeBlock() {
  ParamSpec time("time");
  time.realOptional("end", "s", "end").above(0);
  time.integer("steps", 0, "steps").atLeast(0);
  return time;
}

}  // namespace

TEST_CASE("a key given twice in a mapping is an error naming both places, at any depth") {
  const YAML::Node root = YAML::Load(
      "time: {steps: 20}\n"
      "materials:\n"
      "  rock: {E: 30 GPa, nu: 0.25}\n"
      "  rock: {E: 3 GPa}\n"
      "loads:\n"
      "  - {vx: 1, vx: 2}\n"
      "time: {steps: 40}\n");
  Diagnostics d;
  checkDuplicateKeys(root, "s.yaml", d);
  REQUIRE(d.list().size() == 3);
  CHECK(d.list()[0].str() == "s.yaml:4:3: error: duplicate key 'rock' in materials (first given at s.yaml:3:3)");
  CHECK(d.list()[1].str() == "s.yaml:6:13: error: duplicate key 'vx' in loads[0] (first given at s.yaml:6:6)");
  CHECK(d.list()[2].str() == "s.yaml:7:1: error: duplicate key 'time' (first given at s.yaml:1:1)");
}

TEST_CASE("the duplicate-key walk visits an alias once: a YAML bomb costs its distinct nodes") {
  // 9 levels of 9 aliases: 9^9 = 387 million leaves when expanded, 10 distinct lists.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string prev = "*a" + std::to_string(k - 1);
    text += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 9; ++j) text += (j ? ", " : "") + prev;
    text += "]\n";
  }
  text += "a0: again\n";  // one real duplicate, found after the bomb
  Diagnostics d;
  checkDuplicateKeys(YAML::Load(text), "bomb.yaml", d);
  REQUIRE(d.list().size() == 1);
  CHECK(d.list()[0].str() == "bomb.yaml:11:1: error: duplicate key 'a0' (first given at bomb.yaml:1:1)");
}

TEST_CASE("an error in a --set value is placed at the option, the file's own keys at their lines") {
  YAML::Node root = YAML::Load("description: x\ntime:\n  steps: -1\n");
  const NotedPlaces scope;
  applyOverride(root, "time.end=-1ms", "s.yaml");
  Diagnostics d;
  validate(timeBlock(), root["time"], "s.yaml", "time", d);
  REQUIRE(d.list().size() == 2);
  CHECK(d.list()[0].str() == "s.yaml:3:10: error: 'time.steps' = -1 is out of range: must be >= 0");
  CHECK(d.list()[1].str() == "--set time.end=-1ms: error: 'time.end' = -1ms (-0.001 s) is out of range: must be > 0 s");
  // A key the option adds is placed at the option too, and so is a block it creates.
  applyOverride(root, "tme.end=1", "s.yaml");
  CHECK(placeOf(root["tme"], "s.yaml").str() == "--set tme.end=1");
  // The copied time block keeps its own place.
  CHECK(placeOf(root["time"], "s.yaml").str() == "s.yaml:3:3");
}

TEST_CASE("noted places end with their scope") {
  YAML::Node root = YAML::Load("time: {end: 1}\n");
  {
    const NotedPlaces scope;
    applyOverride(root, "time.end=2", "s.yaml");
    CHECK(placeOf(root["time"]["end"], "s.yaml").str() == "--set time.end=2");
  }
  // Outside it, the value has only its own mark: line 1 of the option's text.
  CHECK(placeOf(root["time"]["end"], "s.yaml").str() == "s.yaml:1:1");
}

TEST_CASE("a --set path through a value, a word as a list index, or an index past the end is an input error") {
  const NotedPlaces scope;
  YAML::Node root = YAML::Load("materials:\n  rock: {E: 30 GPa}\nloads:\n  - {vx: 1}\n");
  CHECK(inputError([&] { applyOverride(root, "materials.rock.E.x=1", "s.yaml"); }) ==
        "--set materials.rock.E.x=1: error: 'materials.rock.E.x': 'materials.rock.E' is the value '30 GPa', not a "
        "block: it has no 'x' to set");
  CHECK(inputError([&] { applyOverride(root, "loads.first.vx=2", "s.yaml"); }) ==
        "--set loads.first.vx=2: error: 'loads.first.vx': 'loads' is a list: 'first' must be an index 0, 1, ...");
  CHECK(inputError([&] { applyOverride(root, "loads.1.vx=2", "s.yaml"); }) ==
        "--set loads.1.vx=2: error: 'loads.1.vx': index 1 is past the end of 'loads' (length 1)");
  CHECK(inputError([&] { applyOverride(root, "loads..vx=2", "s.yaml"); }) ==
        "--set loads..vx=2: error: 'loads..vx' has an empty name between its dots");
  CHECK(inputError([&] { applyOverride(root, "=2", "s.yaml"); }) ==
        "--set =2: error: '=2' is not KEY=VALUE (e.g. --set time.end=2ms)");
  // Nothing was changed by the refused ones.
  CHECK(root["materials"]["rock"]["E"].Scalar() == "30 GPa");
  CHECK(root["loads"].size() == 1);
}

TEST_CASE("--set changes only the path named, not every alias of an anchor") {
  const NotedPlaces scope;
  YAML::Node root = YAML::Load(
      "materials:\n"
      "  rock: &rock {E: 30 GPa, nu: 0.25}\n"
      "  soft: *rock\n"
      "loads:\n"
      "  - &pull {vx: -1}\n"
      "  - *pull\n");
  applyOverride(root, "materials.soft.E=3 GPa", "s.yaml");
  applyOverride(root, "loads.1.vx=5", "s.yaml");
  CHECK(root["materials"]["soft"]["E"].Scalar() == "3 GPa");
  CHECK(root["materials"]["rock"]["E"].Scalar() == "30 GPa");
  CHECK(root["materials"]["soft"]["nu"].Scalar() == "0.25");
  CHECK(root["loads"][1]["vx"].Scalar() == "5");
  CHECK(root["loads"][0]["vx"].Scalar() == "-1");
  // The order of keys and items stays (materials are numbered in the order written).
  auto it = root["materials"].begin();
  CHECK(it->first.Scalar() == "rock");
  CHECK((++it)->first.Scalar() == "soft");
  // Untouched nodes keep their marks.
  CHECK(placeOf(root["materials"]["soft"]["nu"], "s.yaml").str() == "s.yaml:2:31");
}

TEST_CASE("--set takes a list index as .N or as [N], the spelling error messages print") {
  const NotedPlaces scope;
  YAML::Node root = YAML::Load(
      "cracks:\n  interfaces:\n    - {group: a, law: {G_I: 5}}\n    - {group: b, law: {G_I: 5}}\n"
      "grid: [[1, 2], [3, 4]]\n");
  applyOverride(root, "cracks.interfaces[1].law.G_I=7", "s.yaml");
  applyOverride(root, "cracks.interfaces.0.law.G_I=6", "s.yaml");
  applyOverride(root, "grid[1][0]=9", "s.yaml");
  CHECK(root["cracks"]["interfaces"][0]["law"]["G_I"].Scalar() == "6");
  CHECK(root["cracks"]["interfaces"][1]["law"]["G_I"].Scalar() == "7");
  CHECK(root["grid"][1][0].Scalar() == "9");
  CHECK(root["grid"][0][0].Scalar() == "1");
  CHECK(inputError([&] { applyOverride(root, "cracks.interfaces[2].group=c", "s.yaml"); }) ==
        "--set cracks.interfaces[2].group=c: error: 'cracks.interfaces[2].group': index 2 is past the end of "
        "'cracks.interfaces' (length 2)");
  CHECK(inputError([&] { applyOverride(root, "cracks.interfaces[x].group=c", "s.yaml"); }) ==
        "--set cracks.interfaces[x].group=c: error: 'cracks.interfaces[x].group': '[x]' is not a list index: "
        "write [N] or .N with N a whole number");
  CHECK(inputError([&] { applyOverride(root, "cracks.interfaces[0.group=c", "s.yaml"); }).find("is not a list index") !=
        std::string::npos);
}
