#pragma once
// The edges and nodes of the named boundary groups a load acts on.
#include <string>
#include <vector>

#include "crackle/model.hpp"
#include "crackle/params.hpp"

namespace crackle::loads {

struct BoundarySet {
  std::vector<Index> edges;  // indices into Model::boundary
  std::vector<Index> nodes;  // distinct nodes of those edges, sorted
};

// The groups named by the `boundary` string list of `p`; an unknown name is an InputError at
// the key, listing the groups the mesh has.
BoundarySet boundarySet(const Model& m, const Params& p, const std::string& key = "boundary");

// Per material of the model, whether the `materials` string list of `p` names it (all when
// the list is empty); an unknown name is an InputError at the key, with a did-you-mean.
std::vector<char> materialSet(const Model& m, const Params& p, const std::string& key = "materials");

}  // namespace crackle::loads
