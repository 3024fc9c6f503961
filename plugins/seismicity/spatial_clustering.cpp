// spatial_clustering: broken crack elements sharing a mesh vertex form one fracture.
#include <algorithm>
#include <map>

#include "seismicity.hpp"

namespace crackle::seismicity {

std::string SpatialClustering::doc() {
  return "Connects broken crack elements that share an (undivided) mesh vertex into continuous "
         "fractures (union-find); fracture ids follow the time of each fracture's first event.";
}

ParamSpec SpatialClustering::validParams() { return ParamSpec(doc()); }

nlohmann::json SpatialClustering::run(PostContext& ctx) {
  if (ctx.clustered) throw InputError(ctx.place, "spatial_clustering works on raw events (events: raw)");
  if (!ctx.state.raw.has_mesh)
    throw InputError("spatial_clustering needs the vertex_1/vertex_2 columns of a simulated events.csv");
  const std::vector<long> id = spatialClusters(ctx.events);
  PostState& st = ctx.state;
  st.fracture.assign(st.raw.size(), -1);
  st.segment.clear();
  st.fracture_kde.clear();
  for (std::size_t i = 0; i < id.size(); ++i) {
    st.fracture[ctx.rows[i]] = id[i];
    st.raw.fracture_id[ctx.rows[i]] = id[i];
  }
  std::map<long, long> sizes;
  for (long f : id) ++sizes[f];
  long largest = 0;
  for (const auto& [f, n] : sizes) largest = std::max(largest, n);
  return {{"fractures", sizes.size()}, {"largest_fracture_elements", largest}, {"events", id.size()}};
}

}  // namespace crackle::seismicity
