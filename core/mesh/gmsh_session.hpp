#pragma once
// Internal to the core: exclusive, quiet use of the Gmsh API, which is one global,
// non-re-entrant state per process.
#include <cstddef>
#include <mutex>
#include <string>

#include "crackle/mesh_data.hpp"

namespace crackle::gmsh_detail {

// Holds the process-wide Gmsh lock for its lifetime; initialises Gmsh on first use and
// starts each session from an empty model with fixed, quiet options. Gmsh's exceptions are
// switched off (a throw inside gmsh::open leaves it refusing every later file), so errors
// are read back from its log with `errors()`.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The error lines Gmsh logged since the session began (or the last call), joined by "; ";
  // empty when there were none.
  std::string errors();

 private:
  std::unique_lock<std::mutex> lock_;
  std::size_t log_seen_ = 0;  // log lines already looked at
};

// Converts the current Gmsh model's mesh to MeshData: triangles of physical surfaces as
// regions (all surfaces when there are none), line elements of physical curves as edge
// groups, vertices renumbered 0..n-1 in node-tag order, triangles counter-clockwise.
// `source` names the mesh in error messages.
MeshData extractMesh(const std::string& source);

}  // namespace crackle::gmsh_detail
