// crackle-law-test LAW.yaml: one crack law alone, on the SDK's two-triangle pair
// (crackle/sdk/law_pair.hpp), driven along prescribed opening and slip paths, against the
// tractions, damage and dissipated energy the file expects (LAMMPS' force-style tests, for
// crack laws). Exit 0 when every check holds, 1 when one fails, 2 for a bad file.
//
//   type: mode_I_cohesive                 # found among the plugins (CRACKLE_PLUGIN_PATH adds folders)
//   law: {tensile_strength: 5 MPa, G_I: 20 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
//   element: {length: 30 mm, h: 20 mm}
//   paths:
//     - name: opening
//       opening: [0, 0.667 um, 16 um]     # the path's corners; straight between them
//       slip: [0, 0, 0]
//       steps: 2000                       # increments per segment
//       expect: {peak_sigma: 5 MPa, dissipated: 22.22 J/m^2, broken: true, tolerance: 0.01,
//                at: [{opening: 8 um, sigma: 2.5 MPa}]}
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "crackle/crack_law.hpp"
#include "crackle/error.hpp"
#include "crackle/params.hpp"
#include "crackle/plugin.hpp"
#include "crackle/sdk/law_pair.hpp"

using namespace crackle;

namespace {

ParamSpec fileSpec() {
  ParamSpec at("a point of the path, the first increment at or past it");
  at.realOptional("opening", "m", "the opening reached");
  at.realOptional("slip", "m", "the slip reached");
  at.realOptional("sigma", "Pa", "expected normal traction (tension positive)");
  at.realOptional("tau", "Pa", "expected shear traction");
  at.realOptional("damage", "", "expected damage");
  ParamSpec expect("what the path must give");
  expect.realOptional("peak_sigma", "Pa", "largest normal traction");
  expect.realOptional("peak_tau", "Pa", "largest shear traction (magnitude)");
  expect.realOptional("dissipated", "J/m^2", "work of the tractions per unit area over the path (sigma do + tau ds)");
  expect.realOptional("damage", "", "damage at the end");
  expect.choice("broken", "any", {"any", "true", "false"}, "whether the element broke");
  expect.real("tolerance", 0.01, "", "relative tolerance of the values").above(0);
  expect.real("absolute", 1e-9, "", "absolute tolerance (for expected values of 0), in the value's unit").atLeast(0);
  expect.blockList("at", at, "values at points of the path");
  ParamSpec path("one loading path from the intact state");
  path.stringRequired("name", "what the path checks");
  path.realListRequired("opening", "m", "opening at the path's corners");
  path.realListRequired("slip", "m", "slip at the path's corners (as many)");
  path.integer("steps", 1000, "increments per segment").atLeast(1);
  path.block("expect", expect, "the checks", true);
  ParamSpec element("the two triangles and their crack element");
  element.real("length", 0.03, "m", "L, the element's length").above(0);
  element.real("h", 0.02, "m", "the triangles' height (the element size the penalties divide)").above(0);
  element.real("angle", 0.0, "deg", "direction of the element");
  ParamSpec s("a crack law's test");
  s.stringRequired("type", "the crack law's type");
  s.block("element", element, "the pair", true);
  s.blockList("paths", path, "the loading paths");
  s.allowKey("law");  // validated by the law's own declaration
  return s;
}

struct Checker {
  const std::string& file;
  bool ok = true;
  void value(const std::string& what, double got, double want, double rel, double abs) {
    const bool pass = std::abs(got - want) <= std::max(abs, rel * std::abs(want));
    std::printf("  %-34s %-4s %.6g (expected %.6g, tolerance %.3g)\n", what.c_str(), pass ? "ok" : "FAIL", got, want,
                std::max(abs, rel * std::abs(want)));
    ok = ok && pass;
  }
};

int run(const std::string& file) {
  const YAML::Node root = YAML::LoadFile(file);
  Diagnostics diags;
  const Params p = validate(fileSpec(), root, file, "", diags);
  diags.throwIfAny();
  PluginLoader loader;
  loader.loadDefault();
  const std::string& type = p.string("type");
  const TypeEntry* entry = Registry::instance().find(CrackLaw::kKind, type);
  if (!entry) throw InputError(p.place("type"), Registry::instance().unknownTypeMessage(CrackLaw::kKind, type));
  const Params law_params = validate(entry->params, root["law"], file, "law", diags);
  diags.throwIfAny();
  const Params& el = p.block("element");
  Checker check{file};
  std::printf("%s: %s\n", file.c_str(), type.c_str());
  for (const Params& path : p.blocks("paths")) {
    const std::vector<double>& O = path.realList("opening");
    const std::vector<double>& S = path.realList("slip");
    if (O.size() != S.size() || O.size() < 2)
      throw InputError(path.place("slip"), "a path needs as many slips as openings, at least two corners");
    auto law = Registry::instance().create<CrackLaw>(type, law_params, "law");
    sdk::Pair pair = sdk::makePair(el.real("length"), el.real("h"), el.real("angle"));
    law->setup(pair.m, {0, 1});
    std::vector<Index> broke;
    const Params& expect = path.block("expect");
    const double rel = expect.real("tolerance"), abs = expect.real("absolute");
    const std::vector<Params>& at = expect.blocks("at");
    std::vector<char> seen(at.size(), 0);
    sdk::Traction prev = sdk::impose(pair, *law, O[0], S[0], broke);
    double work = 0.0, peak_sigma = prev.sigma, peak_tau = std::abs(prev.tau);
    std::printf(" path %s\n", path.string("name").c_str());
    const long steps = path.integer("steps");
    double prev_o = O[0], prev_s = S[0];  // where the last increment ended
    for (std::size_t seg = 1; seg < O.size(); ++seg)
      for (long k = 1; k <= steps; ++k) {
        const double f = static_cast<double>(k) / static_cast<double>(steps);
        const double o = O[seg - 1] + f * (O[seg] - O[seg - 1]), s = S[seg - 1] + f * (S[seg] - S[seg - 1]);
        const sdk::Traction now = sdk::impose(pair, *law, o, s, broke);
        work += 0.5 * (prev.sigma + now.sigma) * (o - prev_o) + 0.5 * (prev.tau + now.tau) * (s - prev_s);
        prev_o = o;
        prev_s = s;
        peak_sigma = std::max(peak_sigma, now.sigma);
        peak_tau = std::max(peak_tau, std::abs(now.tau));
        for (std::size_t a = 0; a < at.size(); ++a) {
          const bool reached =
              (!at[a].has("opening") || o >= at[a].real("opening")) && (!at[a].has("slip") || s >= at[a].real("slip"));
          if (seen[a] || !reached) continue;
          seen[a] = 1;
          char what[96];
          std::snprintf(what, sizeof what, "at (%.4g, %.4g) m", o, s);
          if (at[a].has("sigma")) check.value(std::string(what) + " sigma", now.sigma, at[a].real("sigma"), rel, abs);
          if (at[a].has("tau")) check.value(std::string(what) + " tau", now.tau, at[a].real("tau"), rel, abs);
          if (at[a].has("damage"))
            check.value(std::string(what) + " damage", pair.m.cracks.damage[0], at[a].real("damage"), rel, abs);
        }
        prev = now;
      }
    for (std::size_t a = 0; a < at.size(); ++a)
      if (!seen[a]) {
        std::printf("  %-34s FAIL the path never reaches it\n", ("at[" + std::to_string(a) + "]").c_str());
        check.ok = false;
      }
    if (expect.has("peak_sigma")) check.value("peak sigma (Pa)", peak_sigma, expect.real("peak_sigma"), rel, abs);
    if (expect.has("peak_tau")) check.value("peak |tau| (Pa)", peak_tau, expect.real("peak_tau"), rel, abs);
    if (expect.has("dissipated")) check.value("work per area (J/m^2)", work, expect.real("dissipated"), rel, abs);
    if (expect.has("damage"))
      check.value("damage at the end", pair.m.cracks.damage[0], expect.real("damage"), rel, abs);
    const std::string broken = expect.string("broken");
    if (broken != "any") {
      const bool got = !broke.empty(), pass = got == (broken == "true");
      std::printf("  %-34s %-4s %s (expected %s)\n", "broken", pass ? "ok" : "FAIL", got ? "true" : "false",
                  broken.c_str());
      check.ok = check.ok && pass;
    }
  }
  std::printf("%s\n", check.ok ? "all checks hold" : "FAILED");
  return check.ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << "usage: crackle-law-test LAW.yaml (the file's layout: sdk/README.md, \"Test a crack law\")\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    return run(argv[1]);
  } catch (const InputError& e) {
    if (e.diagnostics().empty()) std::cerr << argv[1] << ": error: " << e.what() << "\n";
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return 2;
  } catch (const YAML::Exception& e) {
    std::cerr << argv[1] << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": error: " << e.what() << "\n";
    return 1;
  }
}
