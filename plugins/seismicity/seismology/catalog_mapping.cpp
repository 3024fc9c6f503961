// The `catalog:` block of a POST.yaml, declared once like any plugin's parameters.
#include <yaml-cpp/yaml.h>

#include "crackle/params.hpp"
#include "crackle/post_processor.hpp"

namespace crackle {

namespace {
ParamSpec mappingSpec() {
  const CatalogMapping d;
  ParamSpec s("How the columns of an external catalogue map to event fields.");
  s.string("time", d.time, "column of event times in seconds");
  s.stringList("datetime", {},
               "instead of time: year, month, day, hour, minute, second columns (UTC); "
               "times become seconds since the first event");
  s.string("x", d.x, "column of x (m)");
  s.string("y", d.y, "column of y (m)");
  s.string("z", d.z, "column of z (m), read when present");
  s.string("magnitude", d.magnitude, "column of magnitudes");
  s.string("energy", d.energy, "column of energies (J), used when there is no magnitude column");
  s.real("duplicate_time", 0.0, "s", "events closer in time than this and ...").atLeast(0);
  s.real("duplicate_distance", 0.0, "m", "... closer in space than this are duplicates").atLeast(0);
  s.boolean("drop_duplicates", false, "remove duplicates (else they are only counted)");
  return s;
}
}  // namespace

CatalogMapping readCatalogMapping(const YAML::Node& block, const std::string& file) {
  Diagnostics diags;
  const Params p = validate(mappingSpec(), block, file, "catalog", diags);
  if (p.given("datetime") && p.stringList("datetime").size() != 6)
    diags.error(p.place("datetime"), "catalog.datetime needs six columns: year, month, day, hour, minute, second");
  diags.throwIfAny();
  CatalogMapping m;
  m.time = p.string("time");
  m.datetime = p.stringList("datetime");
  m.x = p.string("x");
  m.y = p.string("y");
  m.z = p.string("z");
  m.magnitude = p.string("magnitude");
  m.energy = p.string("energy");
  m.duplicate_time = p.real("duplicate_time");
  m.duplicate_distance = p.real("duplicate_distance");
  m.drop_duplicates = p.boolean("drop_duplicates");
  return m;
}

}  // namespace crackle
