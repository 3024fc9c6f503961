// The .msh reader (core/src/mesh_gmsh.cpp): any file is a mesh or an InputError naming it.
// Text that is not a Gmsh 4.1 mesh must be refused before Gmsh parses it (a script never runs).
#include <cstdint>
#include <cstdlib>

#include "crackle/error.hpp"
#include "crackle/mesh_data.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = crackle::fuzz::writeInput(data, size, "input.msh");
  try {
    const crackle::MeshData mesh = crackle::readMsh(path);
    // What the reader returns is a usable mesh: every triangle's vertices exist.
    for (const auto& t : mesh.triangles)
      for (crackle::Index v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= mesh.x.size()) std::abort();
  } catch (const crackle::InputError&) {
  }
  return 0;
}
