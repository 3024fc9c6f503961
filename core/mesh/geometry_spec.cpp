// The `geometry:` block of a scene: the solid's outline, holes with their rings, polylines
// for interfaces, element sizes; or a Gmsh .msh file.
#include "crackle/mesh_data.hpp"

namespace crackle {

// One declaration list, long because the block has many keys: each line is a key's type,
// unit, range and doc, from which validation and docs/reference.md both come.
ParamSpec geometrySpec() {
  ParamSpec rectangle("A rectangle aligned with the axes.");
  rectangle.realListRequired("min", "m", "lower-left corner [x, y]").size(2);
  rectangle.realListRequired("max", "m", "upper-right corner [x, y]").size(2);

  ParamSpec arc("A named part of a disc's rim, from one angle counter-clockwise to another.");
  arc.stringRequired("name", "edge group of the arc (besides `outer`)");
  arc.realRequired("from", "deg", "start angle, counter-clockwise from +x");
  arc.realRequired("to", "deg", "end angle, counter-clockwise from +x");

  ParamSpec disc("A disc, e.g. a Brazilian test specimen.");
  disc.realList("center", {0.0, 0.0}, "m", "centre [x, y]").size(2);
  disc.realRequired("radius", "m", "radius").above(0.0);
  disc.blockList("arcs", arc, "named parts of the rim, e.g. where loading platens press");

  ParamSpec domain("The solid's outline: give exactly one shape.");
  domain.block("rectangle", rectangle, "rectangular domain; edge groups outer, left, right, bottom, top");
  domain.block("disc", disc, "circular domain; edge group outer");

  ParamSpec ring("An annulus around a hole (casing, cement), listed from the hole outwards.");
  ring.stringRequired("material", "region (material) name of the annulus");
  ring.realRequired("thickness", "m", "radial thickness").above(0.0);

  ParamSpec perforation(
      "A slot from the hole wall through the rings into the rock, empty like "
      "the hole; its faces join the hole's edge groups.");
  perforation.real("direction", 0.0, "deg", "direction of the slot, counter-clockwise from +x");
  perforation.realRequired("length", "m", "radial length from the hole wall; longer than the rings").above(0.0);
  perforation.realRequired("width", "m", "width of the slot; less than the hole's diameter").above(0.0);

  ParamSpec hole("A circular hole; the rings around it are solid, the inside is empty.");
  hole.string("name", "",
              "edge group of the hole's surface (besides `hole`); empty: hole1, hole2, ... "
              "in list order");
  hole.realListRequired("center", "m", "centre [x, y]").size(2);
  hole.realRequired("radius", "m", "radius of the empty hole").above(0.0);
  hole.realOptional("size", "m", "element size on the hole's surface; default mesh.size").above(0.0);
  hole.blockList("rings", ring,
                 "annular regions from the hole outwards; the outer circle of ring k is the "
                 "edge group <name>_ring<k>");
  hole.blockList("perforations", perforation,
                 "slots cut from the hole into the rock (perforation tunnels); they must not "
                 "overlap outside the hole");

  ParamSpec polyline("A polyline embedded in the mesh: element edges follow it.");
  polyline.stringRequired("name", "edge group of the polyline's edges");
  polyline.realListRequired("points", "m",
                            "x0, y0, x1, y1, ...: two points or more; parts "
                            "outside the solid are dropped");
  polyline.realOptional("size", "m", "element size along the polyline; default mesh.size").above(0.0);

  ParamSpec mesh("Element sizes and the mesher's options.");
  mesh.real("size", 0.0, "m", "element size away from features; 0: a fortieth of the domain's smaller extent")
      .atLeast(0.0);
  mesh.real("near_distance", 0.0, "m",
            "distance over which the size grows linearly from a feature's size to `size`; "
            "0: five times their difference")
      .atLeast(0.0);
  mesh.choice("algorithm", "frontal_delaunay", {"frontal_delaunay", "delaunay", "meshadapt"},
              "Gmsh's 2-D meshing algorithm");
  mesh.integer("seed", 1, "the mesher's random seed: one scene and one seed give one mesh").atLeast(0.0);

  ParamSpec set(
      "A set of straight fractures (a DFN): parallel traces of one orientation, spaced "
      "evenly across the domain, each broken into segments of one length and gap, with "
      "random offsets from the seed. The segments are embedded like polylines, clipped to "
      "the solid, and form one edge group.");
  set.stringRequired("name", "edge group of all the set's segments");
  set.realRequired("orientation", "deg", "angle of the traces from the x axis, counter-clockwise");
  set.realRequired("spacing", "m", "distance between neighbouring traces").above(0.0);
  set.realRequired("length", "m", "length of each segment").above(0.0);
  set.realOptional("gap", "m", "rock bridge between segments along a trace; default `length`").atLeast(0.0);
  set.integer("seed", 1, "random seed of the traces' and segments' offsets").atLeast(0.0);
  set.realOptional("size", "m", "element size along the segments; default mesh.size").above(0.0);

  ParamSpec cluster(
      "A perforation cluster of the well: a straight notch through the well (a pre-existing fracture of its own "
      "edge group, the cluster's name) that the well's fluid enters through the cluster's perforations.");
  cluster.stringRequired("name", "edge group of the notch, and the cluster's name in the fluid's and events' outputs");
  cluster.realRequired("at", "m", "distance along the well from the middle of its path (negative: towards its start)");
  cluster.integer("perforations", 6, "number of perforations, whose friction sets the cluster's share").atLeast(1);
  cluster.realRequired("diameter", "m", "diameter of each perforation").above(0.0);
  cluster.real("direction", 90.0, "deg", "angle of the notch from the well's axis, counter-clockwise");
  cluster.realRequired("length", "m", "length of the notch, centred on the well").above(0.0);
  cluster.real("aperture", 1e-3, "m", "initial aperture of the notch, which holds the cluster's first fluid")
      .above(0.0);

  ParamSpec well(
      "A well in plan view: a straight path (not meshed: its diameter is small against the stage) with perforation "
      "clusters along it.");
  well.stringRequired("name", "name a fluid driver's `source` gives to take all its clusters");
  well.realListRequired("path", "m", "its two ends, [[x0, y0], [x1, y1]]").points().size(4);
  well.blockList("clusters", cluster, "the perforation clusters of the stage");
  well.realOptional("size", "m", "element size along the notches; default mesh.size").above(0.0);

  ParamSpec geometry(
      "The solid and its mesh: a domain with holes and polylines meshed by Gmsh, or a .msh "
      "file.");
  geometry.block("domain", domain, "the solid's outline (or give `file`)");
  geometry.string("file", "",
                  "Gmsh .msh (4.1) file used instead of `domain`, relative to the scene's "
                  "folder: physical surfaces are regions, physical curves edge groups");
  geometry.string("region", "rock", "region (material) name of the domain");
  geometry.blockList("holes", hole, "circular holes, e.g. a borehole with casing and cement");
  geometry.blockList("polylines", polyline, "interfaces (bedding planes, faults) to conform to");
  geometry.blockList("fracture_sets", set, "sets of pre-existing fractures by orientation, spacing and length");
  geometry.blockList("wells", well, "wells in plan view with perforation clusters (a horizontal-well stage)");
  geometry.block("mesh", mesh, "element sizes and mesher options", true);
  return geometry;
}

}  // namespace crackle
