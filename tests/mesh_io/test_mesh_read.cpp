// readMsh and geometry.file: hand-written and Gmsh-written files, and broken ones.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mesh_test_util.hpp"

using namespace crackle;
using namespace crackle::test;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(CRACKLE_BINARY_DIR) / "tests" / "mesh_io_scratch";
  fs::create_directories(dir);
  return dir / name;
}

void writeText(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// A unit square of two triangles (the second written clockwise), sparse node tags, a
// physical surface "rock" and a physical curve "base" on y = 0.
const char* kSquareMsh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
1 7 "base"
2 3 "rock"
$EndPhysicalNames
$Entities
0 1 1 0
1 0 0 0 1 0 0 1 7 0
1 0 0 0 1 1 0 1 3 0
$EndEntities
$Nodes
2 4 10 40
1 1 0 2
10
20
0 0 0
1 0 0
2 1 0 2
30
40
1 1 0
0 1 0
$EndNodes
$Elements
2 3 1 3
1 1 1 1
1 10 20
2 1 2 2
2 10 20 30
3 10 40 30
$EndElements
)";

void expectInputError(const std::string& file, const std::string& words) {
  try {
    readMsh(file);
    FAIL("no error for " << file);
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_MESSAGE(what.find(file) != std::string::npos, what);
    CHECK_MESSAGE(what.find(words) != std::string::npos, what);
  }
}
}  // namespace

TEST_CASE("a .msh file holding a Gmsh script is refused before Gmsh reads it, and its command never runs") {
  const fs::path marker = scratch("script_ran");
  fs::remove(marker);
  const fs::path file = scratch("evil.msh");
  writeText(file, "SystemCall \"touch " + marker.string() + "\";\nPoint(1) = {0, 0, 0};\n");
  expectInputError(file.string(), "not a Gmsh .msh file");
  CHECK_FALSE(fs::exists(marker));
  // A script after a valid-looking header is not a 4.1 mesh either.
  writeText(file, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\nSystemCall \"touch " + marker.string() + "\";\n");
  expectInputError(file.string(), "version");
  CHECK_FALSE(fs::exists(marker));
}

TEST_CASE("a hand-written .msh: regions, groups, compact numbering, counter-clockwise") {
  const fs::path file = scratch("square.msh");
  writeText(file, kSquareMsh);
  const MeshData m = readMsh(file.string());
  CHECK(m.x == std::vector<double>{0, 1, 1, 0});  // node tags 10..40 in order
  CHECK(m.y == std::vector<double>{0, 0, 1, 1});
  REQUIRE(m.triangles.size() == 2);
  CHECK(m.triangles[0] == std::array<Index, 3>{0, 1, 2});
  CHECK(m.triangles[1] == std::array<Index, 3>{0, 2, 3});  // reoriented
  CHECK(triangleArea(m, 1) == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(m.region_names == std::vector<std::string>{"rock"});
  CHECK(m.triangle_region == std::vector<Index>{0, 0});
  CHECK(m.edge_group_names == std::vector<std::string>{"base"});
  CHECK(m.edges == std::vector<std::array<Index, 2>>{{0, 1}});
}

TEST_CASE("unnamed physical groups are named by their tags") {
  std::string text = kSquareMsh;
  const auto from = text.find("$PhysicalNames"), to = text.find("$EndPhysicalNames\n");
  text.erase(from, to + std::string("$EndPhysicalNames\n").size() - from);
  const fs::path file = scratch("unnamed.msh");
  writeText(file, text);
  const MeshData m = readMsh(file.string());
  CHECK(m.region_names == std::vector<std::string>{"region3"});
  CHECK(m.edge_group_names == std::vector<std::string>{"curve7"});
  CHECK(m.triangles.size() == 2);
}

TEST_CASE("a mesh written by Gmsh reads back the same") {
  const fs::path file = scratch("plate.msh");
  const Params g = geometryParams(R"({
    domain: {rectangle: {min: [0, 0], max: [1, 0.5]}},
    holes: [{name: bore, center: [0.5, 0.25], radius: 0.05, size: 0.01,
             rings: [{material: steel, thickness: 0.01}]}],
    polylines: [{name: joint, points: [0.1, 0.1, 0.9, 0.4]}],
    mesh: {size: 0.05}})");
  const MeshData built = buildMesh(g, "", file.string());
  const MeshData read = readMsh(file.string());
  CHECK(read.x.size() == built.x.size());
  CHECK(read.triangles == built.triangles);
  CHECK(read.triangle_region == built.triangle_region);
  CHECK(read.region_names == built.region_names);
  CHECK(read.edge_group_names == built.edge_group_names);
  CHECK(read.edges == built.edges);
  CHECK(read.edge_group == built.edge_group);
  double max_diff = 0;
  for (std::size_t i = 0; i < read.x.size() && i < built.x.size(); ++i)
    max_diff = std::max({max_diff, std::abs(read.x[i] - built.x[i]), std::abs(read.y[i] - built.y[i])});
  CHECK(max_diff < 1e-14);

  SUBCASE("through geometry.file, relative to the scene's folder") {
    const MeshData via_scene = buildMesh(geometryParams("{file: plate.msh}"), file.parent_path().string());
    CHECK(via_scene.triangles == built.triangles);
    CHECK(via_scene.edge_group_names == built.edge_group_names);
  }
  SUBCASE("a truncated copy is refused, naming the file") {
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path cut = scratch("truncated.msh");
    writeText(cut, text.substr(0, text.size() / 2));
    expectInputError(cut.string(), "cannot read");
  }
}

TEST_CASE("missing, corrupt and triangle-free .msh files are InputErrors naming the file") {
  expectInputError(scratch("does_not_exist.msh").string(), "no such mesh file");

  const fs::path garbage = scratch("garbage.msh");
  writeText(garbage, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\nnot numbers\n");
  expectInputError(garbage.string(), "cannot read");

  const fs::path lines_only = scratch("lines_only.msh");
  writeText(lines_only, R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 2 1 2
1 1 0 2
1
2
0 0 0
1 0 0
$EndNodes
$Elements
1 1 1 1
1 1 1 1
1 1 2
$EndElements
)");
  expectInputError(lines_only.string(), "no triangles");

  // Found by tests/fuzz/fuzz_msh: Gmsh 4.8 indexes its node table by an element's node tags
  // unchecked (a segfault), and sizes tables by the declared tag range; both refused first.
  const char* kHead = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n";
  const char* kNodes = "2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n";
  const fs::path undefined_node = scratch("undefined_node.msh");
  writeText(undefined_node, std::string(kHead) + "1 3 1 3\n" + kNodes +
                                "$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 -7\n$EndElements\n");
  expectInputError(undefined_node.string(), "(a node tag): '-7' is not a whole number");
  writeText(undefined_node, std::string(kHead) + "1 3 1 3\n" + kNodes +
                                "$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 9\n$EndElements\n");
  expectInputError(undefined_node.string(), "refers to node 9, which $Nodes does not define");
  const fs::path binary = scratch("binary.msh");  // text flagged binary: std::length_error in Gmsh
  writeText(binary, "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n" + std::string(kNodes));
  expectInputError(binary.string(), "binary .msh files are not read");
  const fs::path wrong_range = scratch("wrong_range.msh");
  writeText(wrong_range, std::string(kHead) + "1 3 1 4000000000\n" + kNodes);
  expectInputError(wrong_range.string(), "not a whole number in [0, 2147483647]");
  writeText(wrong_range, std::string(kHead) + "1 3 1 2000000000\n" + kNodes);
  expectInputError(wrong_range.string(), "$Nodes declares 3 nodes tagged 1 to 2000000000, its blocks hold 3");

  // Found by fuzz_msh: Gmsh 4.8 reads as many physical names as the count says, past the
  // section's end, and segfaults in GModel::setPhysicalName; every section's count is checked.
  std::string square = kSquareMsh;
  const fs::path names = scratch("physical_names.msh");
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = square;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  writeText(names, replaced("$PhysicalNames\n2\n", "$PhysicalNames\n5\n"));
  expectInputError(names.string(), "$PhysicalNames (a dimension): '$EndPhysicalNames' is not");
  // Gmsh takes a line that begins with a section's name as the section, whatever follows.
  writeText(names, replaced("$PhysicalNames\n2\n", "$PhysicalNames\x93\x93\n5\n"));
  expectInputError(names.string(), "$PhysicalNames (a dimension): '$EndPhysicalNames' is not");
  writeText(names, replaced("1 7 \"base\"", "1 7 *base\""));
  expectInputError(names.string(), "the name must be one quoted string, it is '*base\"'");
  writeText(names, replaced("$PhysicalNames\n2\n", "$PhysicalNames\n1\n"));
  expectInputError(names.string(), "expected $EndPhysicalNames where it has '2'");
  writeText(names, replaced("0 1 1 0\n", "0 3 1 0\n"));
  expectInputError(names.string(), "$Entities (an entity tag): '$EndEntities' is not");
  writeText(names, replaced("1 0 0 0 1 1 0 1 3 0", "1 0 0 0 1 1 0 900000 3 0"));
  expectInputError(names.string(), "it ends inside $Entities (physical tags)");
  writeText(names, replaced("$EndNodes", "$EndNode"));
  expectInputError(names.string(), "expected $EndNodes where it has '$EndNode'");
  writeText(names, square);
  CHECK(readMsh(names.string()).triangles.size() == 2);

  // A file named by the scene but absent: the error names the resolved path.
  try {
    buildMesh(geometryParams("{file: nowhere.msh}"), "/tmp/crackle_scene_dir");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("/tmp/crackle_scene_dir/nowhere.msh") != std::string::npos);
  }
}
