// validate() on YAML text: defaults, conversion, and every kind of refusal with its place.
#include <doctest/doctest.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "crackle/params.hpp"

using namespace crackle;

namespace {

ParamSpec rockSpec() {
  ParamSpec rock("An elastic rock");
  rock.realRequired("E", "Pa", "Young's modulus").above(0);
  rock.real("nu", 0.25, "", "Poisson's ratio").atLeast(0).below(0.5);
  rock.real("density", 2700, "kg/m^3", "mass density").above(0);
  rock.real("friction_angle", 30, "deg", "friction angle").atLeast(0).below(90);
  rock.real("tensile_strength", 5, "MPa", "tensile strength").atLeast(0);
  rock.real("bulk_modulus", 10, "GPa", "bulk modulus").atLeast(0);
  rock.realOptional("cohesion", "MPa", "cohesion; none when left out");
  rock.integer("seed", 7, "random seed").atLeast(0);
  rock.boolean("damped", true, "viscous damping on");
  rock.choice("mc", "maxc", {"maxc", "gof", "mbs"}, "completeness method");
  rock.realList("origin", {0, 0}, "m", "a point").size(2);
  rock.stringList("fields", {"stress"}, "fields to write");
  rock.string("label", "granite", "a name");
  rock.allowKey("type");
  return rock;
}

// scene: materials: rock: {...}
ParamSpec sceneSpec() {
  ParamSpec materials("materials");
  materials.block("rock", rockSpec(), "the rock");
  ParamSpec hole("a circular hole");
  hole.realList("center", {0, 0}, "m", "centre").size(2);
  hole.realRequired("radius", "m", "radius").above(0);
  ParamSpec geometry("geometry");
  geometry.blockList("holes", hole, "holes in the plate");
  ParamSpec output("output");
  output.real("interval", 1, "ms", "output interval").above(0);
  ParamSpec scene("a scene");
  scene.block("materials", materials, "materials");
  scene.block("geometry", geometry, "geometry");
  scene.block("output", output, "output", /*always=*/true);
  scene.block("fluid", ParamSpec("fluid"), "fluid injection");
  return scene;
}

struct Checked {
  Params params;
  Diagnostics diags;
};

Checked check(const ParamSpec& spec, const std::string& yaml, const std::string& path = "") {
  Checked c;
  c.params = validate(spec, YAML::Load(yaml), "scene.yaml", path, c.diags);
  return c;
}

// The single diagnostic of a check, with its place.
std::string only(const Checked& c) {
  REQUIRE(c.diags.list().size() == 1);
  return c.diags.list()[0].str();
}

}  // namespace

TEST_CASE("defaults are filled in SI") {
  const Checked c = check(rockSpec(), "E: 30 GPa\n");
  CHECK(c.diags.empty());
  const Params& p = c.params;
  CHECK(p.real("E") == 30e9);
  CHECK(p.given("E"));
  CHECK(p.real("nu") == 0.25);
  CHECK_FALSE(p.given("nu"));
  CHECK(p.real("density") == 2700.0);
  CHECK(p.real("friction_angle") == doctest::Approx(std::numbers::pi / 6).epsilon(1e-15));
  CHECK(p.real("tensile_strength") == 5e6);
  CHECK(p.real("bulk_modulus") == 10e9);
  CHECK_FALSE(p.has("cohesion"));
  CHECK(p.integer("seed") == 7);
  CHECK(p.boolean("damped"));
  CHECK(p.string("mc") == "maxc");
  CHECK(p.realList("origin") == std::vector<double>{0.0, 0.0});
  CHECK(p.stringList("fields") == std::vector<std::string>{"stress"});
  CHECK(p.string("label") == "granite");
  CHECK(p.place("E").str() == "scene.yaml:1:4");
  CHECK(p.place("nu").str() == p.where().str());  // not written: the block's place
}

TEST_CASE("units are converted to SI") {
  const Checked c = check(rockSpec(),
                          "E: 30e9\n"
                          "friction_angle: 30 deg\n"
                          "density: 2.7 g/cm^3\n"
                          "tensile_strength: 500 kPa\n"
                          "bulk_modulus: 12\n"
                          "cohesion: '2 MPa'\n"
                          "origin: [1 km, 250 mm]\n");
  CHECK(c.diags.empty());
  CHECK(c.params.real("E") == 30e9);  // bare: in the declared unit, Pa
  CHECK(c.params.real("friction_angle") == doctest::Approx(std::numbers::pi / 6).epsilon(1e-15));
  CHECK(c.params.real("density") == doctest::Approx(2700.0).epsilon(1e-15));
  CHECK(c.params.real("tensile_strength") == 5e5);
  CHECK(c.params.real("bulk_modulus") == 12e9);  // bare: in GPa as declared
  CHECK(c.params.real("cohesion") == 2e6);
  CHECK(c.params.realList("origin")[0] == 1000.0);
  CHECK(c.params.realList("origin")[1] == doctest::Approx(0.25).epsilon(1e-15));

  const Checked radians = check(rockSpec(), "E: 1 GPa\nfriction_angle: 0.5 rad\n");
  CHECK(radians.params.real("friction_angle") == 0.5);
  const Checked bare = check(rockSpec(), "E: 1 GPa\nfriction_angle: 45\n");
  CHECK(bare.params.real("friction_angle") == doctest::Approx(std::numbers::pi / 4).epsilon(1e-15));
  const Checked text_list = check(rockSpec(), "E: 1 GPa\norigin: '[1, 2.5] km'\n");
  CHECK(text_list.diags.empty());
  CHECK(text_list.params.realList("origin") == std::vector<double>{1000.0, 2500.0});
}

TEST_CASE("a misspelt key is refused at its place, with a suggestion") {
  const Checked c = check(sceneSpec(),
                          "materials:\n"
                          "  rock:\n"
                          "    E: 30 GPa\n"
                          "    tensile_strenght: 5 MPa\n");
  CHECK(only(c) ==
        "scene.yaml:4:5: error: unknown key 'tensile_strenght' in materials.rock (did you mean "
        "'tensile_strength'?)");
  const Checked far = check(rockSpec(), "E: 1 GPa\nporosity: 0.1\n");
  CHECK(only(far) == "scene.yaml:2:1: error: unknown key 'porosity'");
  const Checked top = check(sceneSpec(), "materiels: {}\n");
  CHECK(only(top) == "scene.yaml:1:1: error: unknown key 'materiels' (did you mean 'materials'?)");
}

TEST_CASE("a unit of the wrong dimension is refused") {
  CHECK(only(check(rockSpec(), "E: 30 m\n")) ==
        "scene.yaml:1:4: error: 'E' expects a pressure (kg m^-1 s^-2, e.g. Pa), got '30 m'");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nfriction_angle: 30 MPa\n")) ==
        "scene.yaml:2:17: error: 'friction_angle' expects an angle (rad, e.g. deg), got '30 MPa'");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nnu: 0.3 deg\n")) ==
        "scene.yaml:2:5: error: 'nu' expects a dimensionless number, got '0.3 deg'");
  CHECK(only(check(rockSpec(), "E: 30 Gpa\n")) ==
        "scene.yaml:1:4: error: 'E': unknown unit 'Gpa' in '30 Gpa' (did you mean 'GPa'?)");
}

TEST_CASE("ranges are checked in the declared unit") {
  CHECK(only(check(rockSpec(), "E: -1 GPa\n")) ==
        "scene.yaml:1:4: error: 'E' = -1 GPa (-1e9 Pa) is out of range: must be > 0 Pa");
  CHECK(only(check(rockSpec(), "E: 0\n")) == "scene.yaml:1:4: error: 'E' = 0 is out of range: must be > 0 Pa");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nbulk_modulus: -3\n")) ==
        "scene.yaml:2:15: error: 'bulk_modulus' = -3 is out of range: must be >= 0 GPa");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nnu: 0.5\n")) == "scene.yaml:2:5: error: 'nu' = 0.5 is out of range [0, 0.5)");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nnu: -0.1\n")) ==
        "scene.yaml:2:5: error: 'nu' = -0.1 is out of range [0, 0.5)");
  // The exclusive bound itself, written in the declared unit, is refused exactly.
  CHECK(only(check(rockSpec(), "E: 1 GPa\nfriction_angle: 90 deg\n")) ==
        "scene.yaml:2:17: error: 'friction_angle' = 90 deg is out of range [0, 90) deg");
  const Checked inside = check(rockSpec(), "E: 1 GPa\nnu: 0.4999\nfriction_angle: 89.9 deg\n");
  CHECK(inside.diags.empty());
  CHECK(inside.params.real("nu") == 0.4999);
}

TEST_CASE("every error of a file is collected") {
  const Checked c = check(sceneSpec(),
                          "materials:\n"
                          "  rock:\n"
                          "    E: -30 GPa\n"         // range
                          "    nu: 0.5\n"            // range
                          "    densty: 2700\n"       // unknown key
                          "    mc: maxk\n"           // choice
                          "    seed: 1.5\n"          // not an integer
                          "    damped: maybe\n"      // not a boolean
                          "    origin: [1, 2, 3]\n"  // size
                          "output:\n"
                          "  interval: 2 m\n");  // dimension
  REQUIRE(c.diags.list().size() == 8);
  const auto& l = c.diags.list();
  CHECK(l[0].place.line == 3);
  CHECK(l[1].place.line == 4);
  CHECK(l[2].str() == "scene.yaml:5:5: error: unknown key 'densty' in materials.rock (did you mean 'density'?)");
  CHECK(l[3].message == "'materials.rock.mc' must be one of maxc, gof, mbs; got 'maxk' (did you mean 'maxc'?)");
  CHECK(l[4].message == "'materials.rock.seed' expects an integer, got '1.5'");
  CHECK(l[5].message == "'materials.rock.damped' expects true or false, got 'maybe'");
  CHECK(l[6].message == "'materials.rock.origin' expects 2 values, got 3");
  CHECK(l[7].str() == "scene.yaml:11:13: error: 'output.interval' expects a time (s, e.g. ms), got '2 m'");
  try {
    c.diags.throwIfAny();
    FAIL("throwIfAny did not throw");
  } catch (const InputError& e) {
    CHECK(e.diagnostics().size() == 8);
    CHECK(std::string(e.what()) == c.diags.str());
    const std::string all = c.diags.str();
    CHECK(std::count(all.begin(), all.end(), '\n') == 7);
  }
}

TEST_CASE("block lists carry dotted paths") {
  const Checked c = check(sceneSpec(),
                          "geometry:\n"
                          "  holes:\n"
                          "    - {center: [0, 0], radius: 1 m}\n"
                          "    - center: [5 m, 2 m]\n"
                          "      radius: -20 cm\n"
                          "    - {center: [1, 1]}\n"
                          "    - 3\n");
  REQUIRE(c.diags.list().size() == 3);
  CHECK(c.diags.list()[0].str() ==
        "scene.yaml:5:15: error: 'geometry.holes[1].radius' = -20 cm (-0.2 m) is out of range: must be > 0 m");
  CHECK(c.diags.list()[1].str() ==
        "scene.yaml:6:7: error: missing required key 'radius' in geometry.holes[2] (radius, in m)");
  CHECK(c.diags.list()[2].str() == "scene.yaml:7:7: error: 'geometry.holes[3]' expects a block of keys, got '3'");
  const auto& holes = c.params.block("geometry").blocks("holes");
  REQUIRE(holes.size() == 3);
  CHECK(holes[0].real("radius") == 1.0);
  CHECK(holes[1].realList("center") == std::vector<double>{5.0, 2.0});
  CHECK(holes[1].dottedPath() == "geometry.holes[1]");
  CHECK(holes[1].place("center").str() == "scene.yaml:4:15");
  CHECK(holes[1].place("radius").str() == "scene.yaml:4:7");  // refused: the block's place
}

TEST_CASE("a required key left out is refused at its block") {
  CHECK(only(check(sceneSpec(), "materials:\n  rock:\n    nu: 0.2\n")) ==
        "scene.yaml:3:5: error: missing required key 'E' in materials.rock (Young's modulus, in Pa)");
  CHECK(only(check(rockSpec(), "{}")) == "scene.yaml:1:1: error: missing required key 'E' (Young's modulus, in Pa)");
}

TEST_CASE("blocks: absent, always present, empty") {
  const Checked c = check(sceneSpec(), "materials:\n  rock: {E: 1 GPa}\n");
  CHECK(c.diags.empty());
  CHECK(c.params.has("materials"));
  CHECK_FALSE(c.params.has("geometry"));
  CHECK_FALSE(c.params.has("fluid"));
  REQUIRE(c.params.has("output"));  // declared always: defaults filled
  CHECK(c.params.block("output").real("interval") == 1e-3);
  CHECK_FALSE(c.params.given("output"));
  CHECK(c.params.block("materials").block("rock").real("E") == 1e9);
  const Checked empty_fluid = check(sceneSpec(), "fluid:\n");
  CHECK(empty_fluid.diags.empty());
  CHECK(empty_fluid.params.has("fluid"));
  const Checked no_holes = check(sceneSpec(), "geometry:\n  holes:\n");
  CHECK(no_holes.diags.empty());
  CHECK(no_holes.params.block("geometry").blocks("holes").empty());
  CHECK(no_holes.params.block("geometry").given("holes"));
  CHECK(only(check(sceneSpec(), "fluid: [1, 2]\n")) ==
        "scene.yaml:1:8: error: 'fluid' expects a block of keys, got a list");
  CHECK(only(check(sceneSpec(), "geometry: {holes: 5}\n")) ==
        "scene.yaml:1:19: error: 'geometry.holes' expects a list of blocks, got '5'");
}

TEST_CASE("scalars: integers, booleans, strings, lists") {
  const Checked c = check(rockSpec(), "E: 1 GPa\nseed: 1e4\ndamped: no\nlabel: basalt\nfields: [stress, damage]\n");
  CHECK(c.diags.empty());
  CHECK(c.params.integer("seed") == 10000);
  CHECK_FALSE(c.params.boolean("damped"));
  CHECK(c.params.string("label") == "basalt");
  CHECK(c.params.stringList("fields") == std::vector<std::string>{"stress", "damage"});
  CHECK(check(rockSpec(), "E: 1 GPa\ndamped: Yes\n").params.boolean("damped"));
  CHECK(only(check(rockSpec(), "E: 1 GPa\nseed: -2\n")) ==
        "scene.yaml:2:7: error: 'seed' = -2 is out of range: must be >= 0");
  CHECK(only(check(rockSpec(), "E: [1, 2]\n")) ==
        "scene.yaml:1:4: error: 'E' expects a number with an optional unit, got a list");
  CHECK(only(check(rockSpec(), "E: 1 GPa\nfields: stress\n")) ==
        "scene.yaml:2:9: error: 'fields' expects a list of words, got 'stress'");
  CHECK(only(check(rockSpec(), "E: 1 GPa\norigin: {x: 1}\n")) ==
        "scene.yaml:2:9: error: 'origin' expects a list of numbers, got a block of keys");
  CHECK(only(check(rockSpec(), "E: 1 GPa\norigin: [1 s, 2]\n")) ==
        "scene.yaml:2:10: error: 'origin[0]' expects a length (m, e.g. m), got '1 s'");
  CHECK(only(check(rockSpec(), "E:\n")) ==
        "scene.yaml:1:1: error: 'E' expects a number with an optional unit, got no value");
}

TEST_CASE("allowed keys are kept as extras; duplicates are refused") {
  const Checked c = check(rockSpec(), "type: neo_hookean\nE: 1 GPa\n");
  CHECK(c.diags.empty());
  CHECK(c.params.extra("type") == std::optional<std::string>("neo_hookean"));
  CHECK_FALSE(c.params.extra("name").has_value());
  const Checked twice = check(rockSpec(), "E: 1 GPa\nnu: 0.2\nnu: 0.3\n");
  CHECK(only(twice) == "scene.yaml:3:1: error: duplicate key 'nu' (first given at scene.yaml:2:1)");
  CHECK(only(check(rockSpec(), "- 1\n- 2\n")) == "scene.yaml:1:1: error: the file expects a block of keys, got a list");
}

TEST_CASE("reading: programming errors and misuses") {
  const Checked c = check(rockSpec(), "E: 1 GPa\n", "materials.rock");
  CHECK_THROWS_AS(c.params.real("young"), std::logic_error);
  CHECK_THROWS_AS(c.params.has("young"), std::logic_error);
  try {
    (void)c.params.integer("E");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "scene.yaml:1:4: error: 'materials.rock.E' is a real number, not an integer");
  }
  try {
    (void)c.params.real("cohesion");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "scene.yaml:1:1: error: missing 'materials.rock.cohesion': it is needed here");
  }
  CHECK(c.params.real("seed") == 7.0);  // an integer reads as a real too
}

TEST_CASE("declaration mistakes are logic errors") {
  ParamSpec s;
  s.real("x", 1, "m", "");
  CHECK_THROWS_AS(s.real("x", 2, "m", ""), std::logic_error);
  CHECK_THROWS_AS(s.real("y", 2, "Mpa", ""), std::logic_error);
  CHECK_THROWS_AS(s.choice("c", "d", {"a", "b"}, ""), std::logic_error);
  ParamSpec needs;
  needs.realRequired("r", "m", "");
  CHECK_THROWS_AS(s.block("b", needs, "", true), std::logic_error);
  ParamSpec bad_default;
  bad_default.real("z", -1, "m", "").above(0);
  Diagnostics d;
  CHECK_THROWS_AS(validate(bad_default, YAML::Load("{}"), "f", "", d), std::logic_error);
}

TEST_CASE("did you mean") {
  const std::vector<std::string> keys{"tensile_strength", "density", "nu", "E"};
  CHECK(didYouMean("tensile_strenght", keys) == "tensile_strength");
  CHECK(didYouMean("densty", keys) == "density");
  CHECK(didYouMean("un", keys) == "nu");            // a transposition is one edit
  CHECK(didYouMean("porosity", keys) == "");        // distance 7 > cutoff 2
  CHECK(didYouMean("dxnxxty", keys) == "");         // distance 3 > cutoff 1 + 7/5 = 2
  CHECK(didYouMean("denxxty", keys) == "density");  // distance 2
  CHECK(didYouMean("denxity", keys) == "density");  // distance 1
  CHECK(didYouMean("x", {}) == "");
}

TEST_CASE("places are 1-based") {
  const YAML::Node n = YAML::Load("a: 1\nblock:\n  bb: 22\n");
  CHECK(placeOf(n["a"], "f.yaml").str() == "f.yaml:1:4");
  CHECK(placeOf(n["block"]["bb"], "f.yaml").str() == "f.yaml:3:7");
  CHECK(placeOf(n["missing"], "f.yaml").str() == "f.yaml");
  CHECK(Diagnostic{Place{"f.yaml", 3, 0}, "m"}.str() == "f.yaml:3: error: m");
  CHECK(Diagnostic{Place{"f.yaml", 0, 0}, "m"}.str() == "f.yaml: error: m");
  CHECK(Diagnostic{Place{}, "m"}.str() == "error: m");
  CHECK(std::string(InputError(Place{"f.yaml", 2, 5}, "bad").what()) == "f.yaml:2:5: error: bad");
  CHECK(std::string(InputError("plain").what()) == "plain");
  CHECK(InputError("plain").diagnostics().size() == 1);
  const InputError two({Diagnostic{Place{"a", 1, 2}, "x"}, Diagnostic{Place{"b"}, "y"}});
  CHECK(std::string(two.what()) == "a:1:2: error: x\nb: error: y");
  CHECK(std::string(InstabilityError("NaN at node 3").what()) == "NaN at node 3");
  Diagnostics none;
  CHECK_NOTHROW(none.throwIfAny());
  CHECK(none.str().empty());
}
