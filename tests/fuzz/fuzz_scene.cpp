// The scene loader (core/src/scene.cpp and the validation it calls): any YAML text is a
// scene, loaded as `crackle check` loads it (plugins, validation, mesh, simulation, without a
// step), or an InputError with the file's diagnostics.
#include <cstdint>

#include "crackle/error.hpp"
#include "crackle/scene.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = crackle::fuzz::writeInput(data, size, "scene.yaml");
  // One loader for the process: plugins found beside the executable load once, under ASan too.
  static crackle::PluginLoader loader;
  try {
    (void)crackle::loadScene(path, {}, "", loader);
  } catch (const crackle::InputError&) {
  }
  return 0;
}
