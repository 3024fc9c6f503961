#include "crackle_test.hpp"

#include <filesystem>

#include "crackle/error.hpp"
#include "crackle/plugin.hpp"

namespace crackle::test {

void loadPlugins() {
  static bool done = false;
  if (done) return;
  PluginLoader loader;
  loader.loadDirectory(CRACKLE_BINARY_DIR "/lib/crackle");
  done = true;
}

std::shared_ptr<Object> makeObject(const std::string& kind, const std::string& type, const std::string& yaml) {
  loadPlugins();
  const TypeEntry* e = Registry::instance().find(kind, type);
  if (!e) throw InputError(Registry::instance().unknownTypeMessage(kind, type));
  Diagnostics d;
  Params p = validate(e->params, YAML::Load(yaml), "<test>", type, d);
  d.throwIfAny();
  return Registry::instance().create(kind, type, p, type);
}

std::unique_ptr<Scene> loadSourceScene(const std::string& relative, std::vector<std::string> overrides,
                                       const std::string& out_name) {
  static PluginLoader loader = [] {
    PluginLoader l;
    l.loadDirectory(CRACKLE_BINARY_DIR "/lib/crackle");
    return l;
  }();
  std::string out;
  if (!out_name.empty()) {
    out = (std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / out_name).string();
    std::filesystem::create_directories(out);
  }
  overrides.push_back("output.enabled=false");
  return loadScene(std::string(CRACKLE_SOURCE_DIR) + "/" + relative, overrides, out, loader);
}

MeshData meshOf(const std::string& geometry_yaml) {
  Diagnostics d;
  const Params g = validate(geometrySpec(), YAML::Load(geometry_yaml), "<test>", "geometry", d);
  d.throwIfAny();
  return buildMesh(g, ".");
}

DiscretiseOptions oneMaterialOptions(const MeshData& mesh, bool cracks) {
  DiscretiseOptions opt;
  opt.material_names = {"rock"};
  opt.region_material.assign(mesh.region_names.size(), 0);
  if (cracks) {
    opt.crack_law_names = {"rock"};
    opt.region_crack_law.assign(mesh.region_names.size(), 0);
    opt.group_crack_law.assign(mesh.edge_group_names.size(), kNone);
    opt.group_interface.assign(mesh.edge_group_names.size(), Interface::IntactRock);
  }
  return opt;
}

std::unique_ptr<Simulation> makeSimulation(const MeshData& mesh, const std::string& material_yaml,
                                           std::vector<std::shared_ptr<Process>> processes, double safety,
                                           const std::string& crack_type, const std::string& crack_yaml) {
  const DiscretiseOptions opt = oneMaterialOptions(mesh, !crack_type.empty());
  auto sim = std::make_unique<Simulation>();
  discretise(mesh, opt, sim->model());
  sim->setMaterials({make<BulkLaw>("neo_hookean", material_yaml)});
  if (!crack_type.empty()) sim->setCrackLaws({make<CrackLaw>(crack_type, crack_yaml)});
  for (auto& p : processes) sim->addProcess(p);
  RunContext ctx;
  sim->initialise(ctx);
  std::string who;
  sim->setAutomaticTimeStep(safety, who);
  return sim;
}

}  // namespace crackle::test
