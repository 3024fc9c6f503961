// ResultsWriter and addStandardFields: what is written reads back, the XDMF points at
// datasets that exist.
#include <doctest/doctest.h>

#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "crackle/bulk_law.hpp"
#include "crackle/error.hpp"
#include "crackle/output.hpp"

using namespace crackle;
namespace fs = std::filesystem;

namespace {
// A bulk law of uniform, given stress: what the output fields read is then known exactly.
class GivenStress final : public BulkLaw {
 public:
  explicit GivenStress(std::array<double, 4> s) : s_(s) {}
  double density() const override { return 1.0; }
  double youngsModulus() const override { return 1.0; }
  double pWaveSpeed() const override { return 1.0; }
  double sWaveSpeed() const override { return 1.0; }
  double stableTimeStep(const Model&, Range, Index&) const override { return 1.0; }
  Index addForces(Model&, Range) const override { return 0; }
  double strainEnergy(const Model&, Range) const override { return 0.0; }
  void stress(const Model&, Range r, double* out) const override {
    for (Index t = r.begin; t < r.end; ++t)
      for (int k = 0; k < 4; ++k) out[4 * t + k] = s_[k];
  }

 private:
  std::array<double, 4> s_;
};
GivenStress granite({-10e6, -20e6, 5e6, -7e6}), steel({2e6, 2e6, 0, 1e6});

// Two triangles of a unit square, with the node split of one crack element on the diagonal.
Model twoTriangles() {
  Model m;
  m.nodes.resize(6);
  m.nodes.X = {0, 1, 1, 0, 0, 1};
  m.nodes.Y = {0, 0, 1, 1, 0, 1};
  for (Index i = 0; i < 6; ++i) {
    m.nodes.ux[i] = 1e-3 * i;
    m.nodes.uy[i] = -2e-3 * i;
    m.nodes.vx[i] = 0.5 * i;
    m.nodes.vy[i] = 0.25;
  }
  m.triangles.resize(2);
  m.triangles.nodes = {{0, 1, 2}, {4, 5, 3}};
  m.triangles.material = {0, 1};
  m.region_names = {"rock", "steel"};
  m.materials.resize(2);
  m.materials[0].name = "granite";
  m.materials[1].name = "steel";
  m.materials[0].law = &granite;
  m.materials[1].law = &steel;
  m.materials[0].batches = {{0, 1}};
  m.materials[1].batches = {{1, 2}};
  m.triangles.region = {0, 1};
  m.cracks.resize(1);
  m.cracks.nodes = {{0, 2, 4, 5}};
  m.cracks.damage = {0.25};
  m.cracks.damage_I = {0.2};
  m.cracks.damage_II = {0.05};
  m.cracks.broken = {1};
  m.cracks.mode = {FailureMode::Mixed};
  return m;
}

std::vector<double> readDoubles(const H5::H5File& f, const std::string& path, std::vector<hsize_t>& dims) {
  H5::DataSet set = f.openDataSet(path);
  H5::DataSpace space = set.getSpace();
  dims.assign(static_cast<std::size_t>(space.getSimpleExtentNdims()), 0);
  space.getSimpleExtentDims(dims.data());
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<double> v(n);
  set.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

fs::path outDir(const std::string& name) {
  const fs::path dir = fs::path(CRACKLE_BINARY_DIR) / "tests" / "mesh_io_scratch" / name;
  fs::remove_all(dir);
  return dir;
}
}  // namespace

TEST_CASE("addStandardFields: principal stresses and the crack fields") {
  Model m = twoTriangles();
  addStandardFields(m);
  std::vector<std::string> names;
  for (const auto& f : m.fields) names.push_back(f.name);
  for (const char* n : {"displacement", "velocity", "stress", "sigma_1", "sigma_3", "material", "damage", "damage_I",
                        "damage_II", "broken", "opening", "slip", "mode"})
    CHECK_MESSAGE(std::find(names.begin(), names.end(), n) != names.end(), n);
  addStandardFields(m);  // twice: no duplicates
  CHECK(m.fields.size() == names.size());

  auto fill = [&](const std::string& name) {
    for (const auto& f : m.fields)
      if (f.name == name) {
        const std::size_t n = f.on == FieldSource::On::Node ? 6 : f.on == FieldSource::On::Triangle ? 2 : 1;
        std::vector<double> out(n * static_cast<std::size_t>(f.components));
        f.fill(out);
        return out;
      }
    FAIL("no field " << name);
    return std::vector<double>{};
  };
  // Mohr's circle of (-10, -20, 5) MPa: centre -15, radius sqrt(50) MPa.
  const auto s1 = fill("sigma_1"), s3 = fill("sigma_3");
  CHECK(s1[0] == doctest::Approx(-15e6 + std::sqrt(50.0) * 1e6).epsilon(1e-14));
  CHECK(s3[0] == doctest::Approx(-15e6 - std::sqrt(50.0) * 1e6).epsilon(1e-14));
  CHECK(s1[1] == doctest::Approx(2e6).epsilon(1e-14));
  CHECK(fill("mode")[0] == 3.0);
  CHECK(fill("displacement") ==
        std::vector<double>{0, 0, 1e-3, -2e-3, 2e-3, -4e-3, 3e-3, -6e-3, 4e-3, -8e-3, 5e-3, -1e-2});

  Model plain = twoTriangles();
  plain.cracks.resize(0);
  addStandardFields(plain);
  for (const auto& f : plain.fields) CHECK(f.on != FieldSource::On::Crack);
}

bool isInteger(const H5::H5File& f, const std::string& path) {
  return f.openDataSet(path).getDataType().getClass() == H5T_INTEGER;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<double> timeValues(const std::string& xdmf) {
  std::vector<double> times;
  const std::regex time_value(R"re(<Time Value="([^"]+)"/>)re");
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), time_value); it != std::sregex_iterator(); ++it)
    times.push_back(std::stod((*it)[1]));
  return times;
}

TEST_CASE(
    "ResultsWriter: HDF5 values read back, stress by named components, constant fields once as "
    "integers, XDMF files reference existing datasets") {
  Model m = twoTriangles();
  addStandardFields(m);
  const fs::path dir = outDir("writer");
  {
    ResultsWriter writer(dir.string(), m, {"displacement", "stress", "sigma_1", "damage", "mode", "material"});
    m.time = 1e-4;
    m.step = 10;
    writer.write(m);
    m.time = 2e-4;
    m.step = 20;
    m.nodes.ux[5] = 0.125;
    m.cracks.damage[0] = 0.75;
    writer.write(m);
    CHECK(writer.outputs() == 2);
    m.cracks.damage[0] = 0.875;  // again at 2e-4: replaces the second output
    m.step = 21;
    writer.write(m);
    CHECK(writer.outputs() == 2);

    // Readable while the writer is alive (a run stopped at this point opens).
    H5::H5File f((dir / "results.h5").string(), H5F_ACC_RDONLY);
    std::vector<hsize_t> dims;
    const auto nodes = readDoubles(f, "/mesh/nodes", dims);
    CHECK(dims == std::vector<hsize_t>{6, 3});
    CHECK(nodes[3 * 2] == 1.0);
    CHECK(nodes[3 * 2 + 1] == 1.0);
    CHECK(nodes[3 * 2 + 2] == 0.0);
    const auto disp = readDoubles(f, "/steps/1/displacement", dims);
    CHECK(dims == std::vector<hsize_t>{6, 3});
    CHECK(disp[3 * 5] == 0.125);
    CHECK(disp[3 * 5 + 1] == -1e-2);
    CHECK(disp[3 * 5 + 2] == 0.0);
    const auto first = readDoubles(f, "/steps/0/displacement", dims);
    CHECK(first[3 * 5] == 5e-3);
    // The stress as one scalar array per named component (xx, yy, xy, zz).
    CHECK(!f.nameExists("/steps/0/stress"));
    CHECK(readDoubles(f, "/steps/0/stress_xx", dims) == std::vector<double>{-10e6, 2e6});
    CHECK(dims == std::vector<hsize_t>{2});
    CHECK(readDoubles(f, "/steps/0/stress_yy", dims) == std::vector<double>{-20e6, 2e6});
    CHECK(readDoubles(f, "/steps/1/stress_xy", dims) == std::vector<double>{5e6, 0});
    CHECK(readDoubles(f, "/steps/1/stress_zz", dims) == std::vector<double>{-7e6, 1e6});
    // Material: once, in /mesh/fields, as int32; mode: every output, as int32.
    CHECK(readDoubles(f, "/mesh/fields/material", dims) == std::vector<double>{0, 1});
    CHECK(isInteger(f, "/mesh/fields/material"));
    CHECK(!f.nameExists("/steps/0/material"));
    CHECK(isInteger(f, "/steps/1/mode"));
    CHECK(!isInteger(f, "/steps/1/damage"));
    CHECK(readDoubles(f, "/steps/0/damage", dims) == std::vector<double>{0.25});
    CHECK(readDoubles(f, "/steps/1/damage", dims) == std::vector<double>{0.875});
    CHECK(!f.nameExists("/steps/2"));
    long step = 0;
    f.openGroup("/steps/1").openAttribute("step").read(H5::PredType::NATIVE_LONG, &step);
    CHECK(step == 21);
    CHECK(readDoubles(f, "/steps/1/mode", dims) == std::vector<double>{3.0});

    H5::DataSet tris = f.openDataSet("/mesh/triangles");
    std::vector<std::int32_t> t(6);
    tris.read(t.data(), H5::PredType::NATIVE_INT32);
    CHECK(t == std::vector<std::int32_t>{0, 1, 2, 4, 5, 3});
    H5::DataSet cracks = f.openDataSet("/mesh/cracks");
    std::vector<std::int32_t> c(2);
    cracks.read(c.data(), H5::PredType::NATIVE_INT32);
    CHECK(c == std::vector<std::int32_t>{0, 2});
    std::string names;
    H5::Attribute regions = f.openGroup("/mesh").openAttribute("region_names");
    regions.read(regions.getStrType(), names);
    CHECK(names == "rock,steel");
    H5::Attribute materials = f.openGroup("/mesh").openAttribute("material_names");
    materials.read(materials.getStrType(), names);
    CHECK(names == "granite,steel");
    double time = 0;
    f.openGroup("/steps/1").openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &time);
    CHECK(time == 2e-4);
  }

  const std::string xdmf = readText(dir / "results.xdmf");
  CHECK(xdmf.find("CollectionType=\"Temporal\"") != std::string::npos);
  // Each grid's time reads back exactly: both collections (bulk, cracks) list the two outputs.
  CHECK(timeValues(xdmf) == std::vector<double>{1e-4, 2e-4, 1e-4, 2e-4});
  CHECK(xdmf.find("TopologyType=\"Polyline\"") != std::string::npos);
  CHECK(xdmf.find("Name=\"stress_xy\"") != std::string::npos);
  CHECK(xdmf.find("NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">results.h5:/steps/1/mode<") != std::string::npos);
  CHECK(xdmf.find("NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">results.h5:/mesh/fields/material<") !=
        std::string::npos);
  CHECK(!fs::exists(dir / "results.xdmf.tmp"));
  // One collection per file, for ParaView's default reader (which merges a file's collections).
  const std::string bulk = readText(dir / "bulk.xdmf"), cracks = readText(dir / "cracks.xdmf");
  CHECK(timeValues(bulk) == std::vector<double>{1e-4, 2e-4});
  CHECK(timeValues(cracks) == std::vector<double>{1e-4, 2e-4});
  CHECK(bulk.find("Polyline") == std::string::npos);
  CHECK(bulk.find("Name=\"sigma_1\"") != std::string::npos);
  CHECK(cracks.find("TopologyType=\"Triangle\"") == std::string::npos);
  CHECK(cracks.find("Name=\"damage\"") != std::string::npos);
  H5::H5File f((dir / "results.h5").string(), H5F_ACC_RDONLY);
  const std::regex ref(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*>results\.h5:([^<]+)</DataItem>)re");
  auto references = [&](const std::string& text) {
    int refs = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ref); it != std::sregex_iterator(); ++it) {
      const std::string path = (*it)[2];
      INFO(path);
      REQUIRE(f.nameExists(path));
      H5::DataSpace space = f.openDataSet(path).getSpace();
      std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
      space.getSimpleExtentDims(dims.data());
      std::string written;
      for (hsize_t d : dims) written += (written.empty() ? "" : " ") + std::to_string(d);
      CHECK((*it)[1] == written);
      ++refs;
    }
    return refs;
  };
  // Per step: bulk (topology, geometry, displacement, stress_xx, _yy, _xy, _zz, sigma_1,
  // material) and cracks (topology, geometry, displacement, damage, mode).
  CHECK(references(xdmf) == 2 * (9 + 5));
  CHECK(references(bulk) == 2 * 9);
  CHECK(references(cracks) == 2 * 5);
}

TEST_CASE("an unknown output field is an InputError listing the available ones") {
  Model m = twoTriangles();
  addStandardFields(m);
  try {
    ResultsWriter writer(outDir("unknown").string(), m, {"displacment"});
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("displacment") != std::string::npos);
    CHECK(what.find("available: displacement, velocity") != std::string::npos);
  }
}
