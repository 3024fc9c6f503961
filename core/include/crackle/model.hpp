#pragma once
// The kernel's registries: nodes, triangles, crack elements and boundary edges, held as
// structure-of-arrays. Plugins read and write these arrays over contiguous ranges.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace crackle {

using Index = std::int32_t;
inline constexpr Index kNone = -1;

// A contiguous range [begin, end) of elements: the unit of work handed to a plugin.
struct Range {
  Index begin = 0, end = 0;
  Index size() const { return end - begin; }
  bool empty() const { return end <= begin; }
};

struct Nodes {
  std::vector<double> X, Y;    // reference position
  std::vector<double> ux, uy;  // displacement (current position = X + u; exact under translation)
  std::vector<double> vx, vy;  // velocity at the half step
  std::vector<double> fx, fy;  // force accumulator of the current step
  // Viscous forces of the step from bulk laws that are viscous(): added to f by the kernel,
  // which measures their work (the energy balance's damping term). Empty when no law is.
  std::vector<double> vfx, vfy;
  std::vector<double> mass;   // lumped
  std::vector<Index> vertex;  // the undivided mesh vertex this node comes from
  Index size() const { return static_cast<Index>(X.size()); }
  void resize(Index n);
  double x(Index i) const { return X[i] + ux[i]; }
  double y(Index i) const { return Y[i] + uy[i]; }
};

struct Triangles {
  std::vector<std::array<Index, 3>> nodes;     // counter-clockwise in the reference configuration
  std::vector<std::array<double, 4>> inv_ref;  // inverse of [X1-X0, X2-X0] (column-major a00,a10,a01,a11)
  std::vector<double> area0;                   // reference area
  std::vector<double> h;                       // element size: smallest altitude
  std::vector<Index> material;                 // index into Model::materials
  std::vector<Index> region;                   // index into Model::region_names
  std::vector<double> s0xx, s0yy, s0xy;        // initial (in-situ) stress, compression negative
  // Whether any s0 is non-zero: Simulation::initialise() finds out after the processes' setup
  // (which fills s0), and bulk laws skip the three reads when not.
  bool has_initial_stress = true;
  // No current stress is kept: triangleStress() (bulk_law.hpp) measures it when asked.
  Index size() const { return static_cast<Index>(nodes.size()); }
  void resize(Index n);
};

// Which kind of interface a crack element sits on.
enum class Interface : std::uint8_t { IntactRock = 0, Bedding = 1, PreExisting = 2 };
const char* toString(Interface);

// Failure mode recorded at breakage.
enum class FailureMode : std::uint8_t { None = 0, ModeI = 1, ModeII = 2, Mixed = 3 };
const char* toString(FailureMode);

// 4-node crack elements between two triangles that share an edge: nodes a1,a2 on triangle A,
// b1,b2 on triangle B with b1 initially on a1 and b2 on a2; the normal points out of A.
struct CrackElements {
  std::vector<std::array<Index, 4>> nodes;  // a1, a2, b1, b2
  std::vector<Index> tri_a, tri_b;
  std::vector<std::array<Index, 2>> vertex;  // the undivided mesh vertices of the edge
  std::vector<double> length0, h;            // reference length, element size (mean of A and B)
  std::vector<Index> law;                    // index into Model::crack_laws
  std::vector<Interface> interface;
  std::vector<Index> group;  // interface group (index into Model::interface_names), kNone for rock
  // Initial aperture (m) of a partly open pre-existing fracture: its faces, coincident in the
  // mesh, count as that far apart, so contact engages once they have closed by it. 0 elsewhere.
  std::vector<double> aperture0;
  // State, kept by the crack law and read by outputs and event detectors.
  std::vector<double> damage_I, damage_II, damage;
  std::vector<std::uint8_t> broken;
  std::vector<FailureMode> mode;
  std::vector<double> t_break;
  Index size() const { return static_cast<Index>(nodes.size()); }
  void resize(Index n);
};

// Edges on the outer boundary, on holes, or on any named curve group of the mesh.
struct BoundaryEdges {
  std::vector<std::array<Index, 2>> nodes;  // node indices, counter-clockwise around the solid
  std::vector<Index> tri;                   // the triangle owning the edge
  std::vector<Index> group;                 // index into Model::boundary_names
  Index size() const { return static_cast<Index>(nodes.size()); }
};

class BulkLaw;
class CrackLaw;

// This rank's part of a model split across MPI ranks (crackle/partition.hpp, docs/mpi.md). A
// rank holds the triangles and crack elements that touch a node it owns, and the nodes of those
// (its own first, then ghosts): every force on an owned node is computed here, in the order the
// whole model adds it, so that a split run moves exactly as the serial one. A ghost's motion is
// its owner's, received each step. A model that is not split has ranks 1 and none of the arrays.
struct Partition {
  int rank = 0, ranks = 1;
  Index owned_nodes = 0;  // local nodes [0, owned_nodes) are this rank's; the rest are ghosts
  Index global_nodes = 0, global_triangles = 0, global_cracks = 0;
  std::vector<Index> node_global, triangle_global, crack_global;  // local index -> the whole model's
  // Each triangle and crack element counts (energies, outputs, events) on one rank: the owner of
  // its first node.
  std::vector<std::uint8_t> triangle_owned, crack_owned;
  // The halo: per peer rank, the owned nodes sent to it and the ghosts received from it each
  // step, both in the whole model's node order.
  std::vector<int> peers;
  std::vector<std::vector<Index>> send, receive;
  bool split() const { return ranks > 1; }
};

struct MaterialGroup {
  std::string name;
  BulkLaw* law = nullptr;      // owned by the simulation
  std::vector<Range> batches;  // triangle ranges of this material, each inside one tile
};

struct CrackLawGroup {
  std::string name;
  CrackLaw* law = nullptr;
  std::vector<Range> batches;  // crack-element ranges of this law, each inside one tile
};

// An output field a plugin offers: filled on demand at output time.
struct FieldSource {
  enum class On { Node, Triangle, Crack } on = On::Node;
  std::string name;
  int components = 1;
  // Writes size()*components values into `out` (resized by the caller).
  std::function<void(std::vector<double>& out)> fill;
  // Constant during a run (e.g. material): written once, to /mesh/<name>, not at every output.
  bool constant = false;
  // Whole numbers (indices, flags, modes): stored as int32.
  bool integer = false;
  // Names of the components (e.g. xx, yy, xy, zz): each is written as its own scalar array
  // <name>_<component>, which ParaView shows by name (XDMF cannot name components).
  std::vector<std::string> component_names = {};
};

// A time series a plugin records as the run goes (one row of `columns.size()` values per
// record), written to results.h5 as /series/<name> with the column names as an attribute.
struct TimeSeries {
  std::string name;
  std::vector<std::string> columns;
  std::vector<double> rows;  // row-major
};

// A perforation cluster of a well (geometry.wells): its notch, the edge group `name`, is a
// pre-existing fracture through which the well's fluid enters the rock (docs/multicluster.md).
struct PerforationCluster {
  std::string well, name;
  double x = 0, y = 0;  // where it meets the well (m)
  long perforations = 0;
  double diameter = 0;  // of each perforation (m)
  double aperture = 0;  // the notch's initial aperture (m)
};

// Everything the time loop advances. Arrays are ordered so that each tile's triangles and
// crack elements are contiguous ranges, and each colour a contiguous run of tiles: forces are
// added without atomics and the result does not depend on the thread count.
struct Model {
  Nodes nodes;
  Triangles triangles;
  CrackElements cracks;
  BoundaryEdges boundary;
  std::vector<std::string> region_names, boundary_names, interface_names;
  std::vector<MaterialGroup> materials;
  std::vector<CrackLawGroup> crack_laws;
  // A tile is a compact patch of the mesh: a contiguous run of triangles and the contiguous run
  // of crack elements that start on them (their first triangle along the curve). One thread
  // runs a tile serially, its triangles then its crack elements, which then find most of their
  // nodes in cache. A colour is a contiguous run of tiles of which no two share a node, so the
  // tiles of a colour run in parallel without atomics and the order in which forces add up at a
  // node depends on the tiles only, never on the thread count. A model built by hand may leave
  // both empty: it then runs as one tile.
  struct Tile {
    Range triangles, cracks;
  };
  std::vector<Tile> tiles;
  std::vector<Range> tile_colours;  // ranges of indices into `tiles`
  std::vector<FieldSource> fields;
  std::vector<TimeSeries> series;
  double thickness = 1.0;  // out-of-plane thickness for energies reported in J
  double time = 0.0, dt = 0.0;
  long step = 0;

  Index boundaryGroup(const std::string& name) const;  // kNone if absent
  Index region(const std::string& name) const;

  // Lines a plugin's setup adds for `crackle check` to print (a fluid driver's regime, say).
  // Last, so that adding it moved no member a plugin built before reads.
  std::vector<std::string> notes;
  // The wells' perforation clusters, and per crack element the cluster whose fluid reached it
  // first (index into `clusters`, -1: none), kept by a fluid driver fed by a well (empty
  // otherwise) and read by event detectors.
  std::vector<PerforationCluster> clusters;
  std::vector<std::int32_t> crack_cluster;
  // Per tile, its position along the space-filling curve (tiles are numbered by colour): what a
  // split across ranks cuts into contiguous runs. Empty for a model built by hand.
  std::vector<Index> tile_curve;
  Partition partition;
  // Whether node n is this rank's (always, unless the model is split).
  bool owns(Index n) const { return !partition.split() || n < partition.owned_nodes; }
};

}  // namespace crackle
