#pragma once
// Helpers shared by the tests: plugins from the build tree, objects from YAML text, small
// simulations built without a scene file.
#include <yaml-cpp/yaml.h>
#include <memory>
#include <string>
#include <vector>

#include "crackle/discretise.hpp"
#include "crackle/mesh_data.hpp"
#include "crackle/scene.hpp"
#include "crackle/simulation.hpp"

namespace crackle::test {

// True in a build under AddressSanitizer (scripts/sanitize.sh). A case that repeats, at finer
// meshes or for a longer run, a scene that another test runs sanitized is skipped there
// (`TEST_CASE("..." * doctest::skip(kSanitized))`, naming that test beside it); the Release
// suite runs every case.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// Loads every plugin of the build tree once.
void loadPlugins();

// A plugin object of kind Base::kKind made from YAML text such as "{E: 30 GPa, nu: 0.25}".
std::shared_ptr<Object> makeObject(const std::string& kind, const std::string& type, const std::string& yaml);
template <class Base>
std::shared_ptr<Base> make(const std::string& type, const std::string& yaml) {
  return std::static_pointer_cast<Base>(makeObject(Base::kKind, type, yaml));
}

// One material "rock" on every region of `mesh`, and with `cracks` one crack law "rock" on every
// interior edge (no interface groups).
DiscretiseOptions oneMaterialOptions(const MeshData& mesh, bool cracks);

// A simulation over `mesh` with one material (and crack elements everywhere when `crack_law`
// is given), initialised, with the automatic step safety * stable limit.
std::unique_ptr<Simulation> makeSimulation(const MeshData& mesh, const std::string& material_yaml,
                                           std::vector<std::shared_ptr<Process>> processes = {}, double safety = 0.5,
                                           const std::string& crack_type = {}, const std::string& crack_yaml = {});

// A scene of the source tree (`relative` to it) loaded with this build's plugins, field output
// off, the overrides applied; its run folder is tests/<out_name> of the build tree ("": none).
std::unique_ptr<Scene> loadSourceScene(const std::string& relative, std::vector<std::string> overrides = {},
                                       const std::string& out_name = {});

// A Gmsh mesh of the geometry block written as YAML text (see geometrySpec()).
MeshData meshOf(const std::string& geometry_yaml);

inline const char* kRock = "{E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}";

}  // namespace crackle::test
