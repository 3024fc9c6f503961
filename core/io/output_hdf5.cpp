// results.h5 (mesh and constant fields once, the other fields per output) and the light
// indices ParaView reads: results.xdmf (both collections), bulk.xdmf and cracks.xdmf (one
// each: ParaView's default reader, Xdmf3ReaderS, merges the collections of one file into one
// data set and keeps only their common arrays). All are brought up to date after every
// output, so a stopped run can be opened.
#include <H5Cpp.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "crackle/error.hpp"
#include "crackle/output.hpp"

namespace crackle {
namespace fs = std::filesystem;

namespace {

const char* kH5Name = "results.h5";
const char* kXdmfName = "results.xdmf";
const char* kBulkXdmfName = "bulk.xdmf";
const char* kCracksXdmfName = "cracks.xdmf";

// Components as stored: 2-D vectors get z = 0 so that ParaView sees 3-vectors.
int storedComponents(int components) { return components == 2 ? 3 : components; }

// Creates the dataset, or overwrites it when `replace` (same name, same shape). Without `data`,
// the dataset is allocated and left for the ranks of a split run to write (parallel HDF5 writes
// only into space allocated before).
template <class T>
void writeDataset(H5::Group& group, const std::string& name, const H5::PredType& type, const T* data, hsize_t rows,
                  hsize_t cols, bool replace = false) {
  const hsize_t dims[2] = {rows, cols};
  H5::DataSpace space(cols == 1 ? 1 : 2, dims);
  H5::DataSet set;
  if (replace) {
    set = group.openDataSet(name);
  } else if (data) {
    set = group.createDataSet(name, type, space);
  } else {
    H5::DSetCreatPropList early;
    early.setAllocTime(H5D_ALLOC_TIME_EARLY);
    set = group.createDataSet(name, type, space, early);
  }
  if (data) set.write(data, type);
  set.close();  // a failure throws here (the destructor would only print it)
}

template <class T>
void writeScalarAttribute(H5::Group& group, const std::string& name, const H5::PredType& type, const T& value,
                          bool replace) {
  H5::Attribute a = replace ? group.openAttribute(name) : group.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, &value);
}

// Shortest text that reads back as the same double.
std::string formatNumber(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

struct FieldOut {
  const FieldSource* source;
  std::size_t count;
};

// The reason a write failed, when the system gave one (HDF5 says only "H5Fflush failed").
std::string systemReason() {
  const int e = errno;
  if (e == ENOSPC || e == EDQUOT || e == EIO || e == EFBIG || e == EROFS)
    return std::string(" (") + std::strerror(e) + ")";
  return "";
}

}  // namespace

// The arrays a field is stored as: `stress` as stress_xx, stress_yy, ... (ParaView shows
// names, not component indices); others whole, 2-D vectors as 3-vectors.
std::vector<StoredArray> storedArrays(const FieldSource& f) {
  std::vector<StoredArray> out;
  if (f.component_names.size() == static_cast<std::size_t>(f.components) && f.components > 1) {
    for (int c = 0; c < f.components; ++c) out.push_back({f.name + "_" + f.component_names[c], c, 1});
  } else {
    out.push_back({f.name, -1, storedComponents(f.components)});
  }
  return out;
}

struct ResultsWriter::Impl {
  fs::path dir;
  H5::H5File file;
  // After a failed write the file is never closed: closing flushes, fails again, and HDF5 1.10
  // then keeps a freed file in its table, on which it crashes at exit (HDFGroup/hdf5#2496).
  H5::H5File* abandoned = nullptr;
  std::vector<std::string> names;  // fields written, in order
  std::vector<FieldOut> fields;
  std::vector<double> times;
  std::size_t n_nodes = 0, n_triangles = 0, n_cracks = 0;
  std::vector<double> buffer, stored;  // reused at each output
  std::vector<std::int32_t> integers;

  void writeMesh(const Model& model);
  void writeField(H5::Group& group, const FieldOut& f, bool replace, bool values = true);
  // An output's group and fields (their values, or only their datasets); whether it replaced
  // the previous output (same time).
  bool writeOutput(const Model& model, bool values);
  bool deferred_replace = false;  // the output begun replaces the previous one
  void resume(long outputs);
  void writeXdmf() const;
  void writeXdmfFile(const char* file_name, bool bulk, bool cracks) const;
  std::string xdmfGrid(std::size_t step, bool cracks) const;
  [[noreturn]] void fail(const std::string& where, const H5::Exception& e);
};

void ResultsWriter::Impl::fail(const std::string& where, const H5::Exception& e) {
  const std::string reason = systemReason();
  if (!abandoned) abandoned = new H5::H5File(file);  // the last reference, deliberately never closed
  throw std::runtime_error((dir / kH5Name).string() + ": cannot write" + where + ": " + e.getDetailMsg() + reason);
}

// A text attribute, e.g. the names that the `region` and `material` indices refer to.
void writeText(H5::Group& group, const std::string& name, const std::string& text) {
  H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(text.size(), 1));
  H5::Attribute attribute = group.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  attribute.write(type, text.empty() ? std::string(" ") : text);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

void ResultsWriter::Impl::writeMesh(const Model& model) {
  H5::Group mesh = file.createGroup("/mesh");
  std::vector<std::string> materials;
  for (const MaterialGroup& g : model.materials) materials.push_back(g.name);
  writeText(mesh, "region_names", joined(model.region_names));
  writeText(mesh, "material_names", joined(materials));
  std::vector<double> xyz(3 * n_nodes, 0.0);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    xyz[3 * i] = model.nodes.X[i];
    xyz[3 * i + 1] = model.nodes.Y[i];
  }
  writeDataset(mesh, "nodes", H5::PredType::NATIVE_DOUBLE, xyz.data(), n_nodes, 3);
  static_assert(sizeof(std::array<Index, 3>) == 3 * sizeof(Index));
  writeDataset(mesh, "triangles", H5::PredType::NATIVE_INT32,
               reinterpret_cast<const Index*>(model.triangles.nodes.data()), n_triangles, 3);
  if (n_cracks > 0) {
    std::vector<Index> lines(2 * n_cracks);
    for (std::size_t c = 0; c < n_cracks; ++c) {
      lines[2 * c] = model.cracks.nodes[c][0];
      lines[2 * c + 1] = model.cracks.nodes[c][1];
    }
    writeDataset(mesh, "cracks", H5::PredType::NATIVE_INT32, lines.data(), n_cracks, 2);
  }
  // The boundary edges with their groups (an edge once per group it is in), for figures that
  // draw a borehole or an outline.
  const std::size_t n_edges = static_cast<std::size_t>(model.boundary.size());
  if (n_edges > 0) {
    writeText(mesh, "boundary_names", joined(model.boundary_names));
    static_assert(sizeof(std::array<Index, 2>) == 2 * sizeof(Index));
    writeDataset(mesh, "boundary", H5::PredType::NATIVE_INT32,
                 reinterpret_cast<const Index*>(model.boundary.nodes.data()), n_edges, 2);
    writeDataset(mesh, "boundary_group", H5::PredType::NATIVE_INT32, model.boundary.group.data(), n_edges, 1);
  }
  // Constant fields (material, region, initial_aperture) once, in a group of their own so that
  // no field name meets the mesh's datasets.
  H5::Group constants = mesh.createGroup("fields");
  for (const FieldOut& f : fields)
    if (f.source->constant) writeField(constants, f, false);
}

// A field's arrays into `group`: doubles, or int32 for integer fields.
void ResultsWriter::Impl::writeField(H5::Group& group, const FieldOut& f, bool replace, bool values) {
  if (!values) {  // the datasets only, for the ranks to fill
    const H5::PredType& type = f.source->integer ? H5::PredType::NATIVE_INT32 : H5::PredType::NATIVE_DOUBLE;
    for (const StoredArray& a : storedArrays(*f.source))
      writeDataset<double>(group, a.name, type, nullptr, f.count, static_cast<hsize_t>(a.components), replace);
    return;
  }
  const int comps = f.source->components;
  buffer.assign(f.count * static_cast<std::size_t>(comps), 0.0);
  f.source->fill(buffer);
  for (const StoredArray& a : storedArrays(*f.source)) {
    const std::size_t width = static_cast<std::size_t>(a.components);
    stored.assign(width * f.count, 0.0);
    for (std::size_t i = 0; i < f.count; ++i) {
      if (a.component >= 0) {
        stored[i] = buffer[static_cast<std::size_t>(comps) * i + static_cast<std::size_t>(a.component)];
      } else {
        for (std::size_t k = 0; k < static_cast<std::size_t>(comps); ++k)
          stored[width * i + k] = buffer[static_cast<std::size_t>(comps) * i + k];
      }
    }
    if (f.source->integer) {
      integers.resize(stored.size());
      for (std::size_t i = 0; i < stored.size(); ++i) integers[i] = static_cast<std::int32_t>(std::lround(stored[i]));
      writeDataset(group, a.name, H5::PredType::NATIVE_INT32, integers.data(), f.count, width, replace);
    } else {
      writeDataset(group, a.name, H5::PredType::NATIVE_DOUBLE, stored.data(), f.count, width, replace);
    }
  }
}

void ResultsWriter::Impl::resume(long outputs) {
  const std::string path = (dir / kH5Name).string();
  auto refuse = [&](const std::string& why) {
    throw std::runtime_error(path + ": cannot continue the stopped run's results: " + why);
  };
  try {
    H5::Exception::dontPrint();
    errno = 0;
    if (!fs::exists(path)) refuse("the file is missing");
    file = H5::H5File(path, H5F_ACC_RDWR);
    hsize_t dims[2] = {0, 0};
    file.openDataSet("/mesh/nodes").getSpace().getSimpleExtentDims(dims);
    hsize_t tri[2] = {0, 0};
    file.openDataSet("/mesh/triangles").getSpace().getSimpleExtentDims(tri);
    if (dims[0] != n_nodes || tri[0] != n_triangles)
      refuse("its mesh has " + std::to_string(dims[0]) + " nodes and " + std::to_string(tri[0]) +
             " triangles, this model " + std::to_string(n_nodes) + " and " + std::to_string(n_triangles));
    H5::Group steps = file.openGroup("/steps");
    const hsize_t present = steps.getNumObjs();
    if (present < static_cast<hsize_t>(outputs))
      refuse("it holds " + std::to_string(present) + " outputs, the checkpoint counts " + std::to_string(outputs));
    // Outputs written after the checkpoint (and the frame a stopped run adds at its end) go:
    // the restarted run writes them again.
    for (hsize_t k = static_cast<hsize_t>(outputs); k < present; ++k) steps.unlink(std::to_string(k));
    for (long k = 0; k < outputs; ++k) {
      double t = 0.0;
      steps.openGroup(std::to_string(k)).openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &t);
      times.push_back(t);
    }
    file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    fail("", e);
  }
  writeXdmf();
}

std::string ResultsWriter::Impl::xdmfGrid(std::size_t step, bool cracks) const {
  std::ostringstream x;
  const std::string h5 = std::string(kH5Name) + ":";
  auto item = [&](const std::string& dims, const char* type, int precision, const std::string& path) {
    x << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">" << h5 << path << "</DataItem>";
  };
  const std::size_t cells = cracks ? n_cracks : n_triangles;
  x << "   <Grid Name=\"" << (cracks ? "cracks" : "bulk") << "\" GridType=\"Uniform\">\n"
    << "    <Time Value=\"" << formatNumber(times[step]) << "\"/>\n    ";
  if (cracks) {
    x << "<Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << cells << "\">";
    item(std::to_string(cells) + " 2", "Int", 4, "/mesh/cracks");
  } else {
    x << "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" << cells << "\">";
    item(std::to_string(cells) + " 3", "Int", 4, "/mesh/triangles");
  }
  x << "</Topology>\n    <Geometry GeometryType=\"XYZ\">";
  item(std::to_string(n_nodes) + " 3", "Float", 8, "/mesh/nodes");
  x << "</Geometry>\n";
  for (const FieldOut& f : fields) {
    // Node fields on both grids (they share the nodes), cell fields on their own.
    const FieldSource::On on = f.source->on;
    if (on != FieldSource::On::Node && (on == FieldSource::On::Crack) != cracks) continue;
    const std::string group = f.source->constant ? "/mesh/fields/" : "/steps/" + std::to_string(step) + "/";
    for (const StoredArray& a : storedArrays(*f.source)) {
      const int comps = a.components;
      const char* type = comps == 1 ? "Scalar" : comps == 3 ? "Vector" : "Matrix";
      const char* center = on == FieldSource::On::Node ? "Node" : "Cell";
      std::string dims = std::to_string(f.count);
      if (comps > 1) dims += " " + std::to_string(comps);
      x << "    <Attribute Name=\"" << a.name << "\" AttributeType=\"" << type << "\" Center=\"" << center << "\">";
      if (f.source->integer) item(dims, "Int", 4, group + a.name);
      else item(dims, "Float", 8, group + a.name);
      x << "</Attribute>\n";
    }
  }
  x << "   </Grid>\n";
  return x.str();
}

void ResultsWriter::Impl::writeXdmf() const {
  writeXdmfFile(kXdmfName, true, true);
  writeXdmfFile(kBulkXdmfName, true, false);
  if (n_cracks > 0) writeXdmfFile(kCracksXdmfName, false, true);
}

void ResultsWriter::Impl::writeXdmfFile(const char* file_name, bool bulk, bool with_cracks) const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  for (bool cracks : {false, true}) {
    if (cracks ? !with_cracks || n_cracks == 0 : !bulk) continue;
    x << "  <Grid Name=\"" << (cracks ? "cracks" : "bulk")
      << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t s = 0; s < times.size(); ++s) x << xdmfGrid(s, cracks);
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  // Written aside, then renamed over the old one: a reader never sees half a file.
  const fs::path target = dir / file_name, temp = dir / (std::string(file_name) + ".tmp");
  {
    std::ofstream out(temp, std::ios::trunc);
    out << x.str();
    out.close();
    if (!out) throw std::runtime_error(temp.string() + ": cannot write" + systemReason());
  }
  fs::rename(temp, target);
}

ResultsWriter::ResultsWriter(const std::string& out_dir, const Model& model, std::vector<std::string> fields)
    : ResultsWriter(out_dir, model, std::move(fields), -1) {}

ResultsWriter::ResultsWriter(const std::string& out_dir, const Model& model, std::vector<std::string> fields,
                             long resume_outputs)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.dir = out_dir;
  w.n_nodes = static_cast<std::size_t>(model.nodes.size());
  w.n_triangles = static_cast<std::size_t>(model.triangles.size());
  w.n_cracks = static_cast<std::size_t>(model.cracks.size());
  if (fields.empty())
    for (const FieldSource& f : model.fields) fields.push_back(f.name);
  for (const std::string& name : fields) {
    auto it =
        std::find_if(model.fields.begin(), model.fields.end(), [&](const FieldSource& f) { return f.name == name; });
    if (it == model.fields.end()) {
      std::string known;
      for (const FieldSource& f : model.fields) known += (known.empty() ? "" : ", ") + f.name;
      throw InputError("output: unknown field '" + name + "'; available: " + known);
    }
    if (std::find(w.names.begin(), w.names.end(), name) != w.names.end()) continue;
    const std::size_t count = entityCount(model, it->on);
    if (count == 0) continue;  // e.g. crack fields of a model without crack elements
    w.names.push_back(name);
    w.fields.push_back({&*it, count});
  }
  std::error_code ec;
  fs::create_directories(w.dir, ec);
  if (resume_outputs >= 0) {
    w.resume(resume_outputs);
    return;
  }
  try {
    H5::Exception::dontPrint();
    errno = 0;
    w.file = H5::H5File((w.dir / kH5Name).string(), H5F_ACC_TRUNC);
    w.writeMesh(model);
    w.file.createGroup("/steps");
    w.file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    w.fail("", e);
  }
}

ResultsWriter::~ResultsWriter() = default;

int ResultsWriter::outputs() const { return static_cast<int>(impl_->times.size()); }

bool ResultsWriter::Impl::writeOutput(const Model& model, bool values) {
  // A second output at the time of the last one replaces it: a temporal collection with two
  // grids at one time shows ParaView an empty data set.
  const bool replace = !times.empty() && model.time == times.back();
  const std::size_t step = replace ? times.size() - 1 : times.size();
  try {
    errno = 0;
    const std::string path = "/steps/" + std::to_string(step);
    H5::Group group = replace ? file.openGroup(path) : file.createGroup(path);
    writeScalarAttribute(group, "time", H5::PredType::NATIVE_DOUBLE, model.time, replace);
    writeScalarAttribute(group, "step", H5::PredType::NATIVE_LONG, model.step, replace);
    for (const FieldOut& f : fields)
      if (!f.source->constant) writeField(group, f, replace, values);
    file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    fail("", e);
  }
  return replace;
}

void ResultsWriter::write(const Model& model) {
  Impl& w = *impl_;
  const bool replaced = w.writeOutput(model, true);
  if (!replaced) w.times.push_back(model.time);
  w.writeXdmf();
  writeSeries(model);
}

std::string ResultsWriter::beginOutput(const Model& model) {
  Impl& w = *impl_;
  w.deferred_replace = w.writeOutput(model, false);
  const std::size_t step = w.deferred_replace ? w.times.size() - 1 : w.times.size();
  try {
    w.file.close();
  } catch (const H5::Exception& e) {
    w.fail("", e);
  }
  return "/steps/" + std::to_string(step);
}

void ResultsWriter::finishOutput(const Model& model) {
  Impl& w = *impl_;
  try {
    errno = 0;
    w.file = H5::H5File((w.dir / kH5Name).string(), H5F_ACC_RDWR);
  } catch (const H5::Exception& e) {
    w.fail("", e);
  }
  if (!w.deferred_replace) w.times.push_back(model.time);
  w.writeXdmf();
  writeSeries(model);
}

void ResultsWriter::writeSeries(const Model& model) {
  if (model.series.empty()) return;
  Impl& w = *impl_;
  if (w.abandoned) return;  // after a failed write (the run stops with it)
  try {
    errno = 0;
    if (!w.file.nameExists("/series")) w.file.createGroup("/series");
    H5::Group group = w.file.openGroup("/series");
    for (const TimeSeries& s : model.series) {
      // Rewritten whole: a series is small beside the fields, and its length changes.
      if (group.nameExists(s.name)) group.unlink(s.name);
      const hsize_t cols = std::max<std::size_t>(s.columns.size(), 1);
      const hsize_t rows = s.rows.size() / cols;
      const hsize_t dims[2] = {rows, cols};
      H5::DataSet set = group.createDataSet(s.name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
      if (rows > 0) set.write(s.rows.data(), H5::PredType::NATIVE_DOUBLE);
      H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(joined(s.columns).size(), 1));
      set.createAttribute("columns", type, H5::DataSpace(H5S_SCALAR)).write(type, joined(s.columns));
    }
    w.file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    w.fail(" /series", e);
  }
}

std::size_t entityCount(const Model& model, FieldSource::On on) {
  switch (on) {
    case FieldSource::On::Node: return static_cast<std::size_t>(model.nodes.size());
    case FieldSource::On::Triangle: return static_cast<std::size_t>(model.triangles.size());
    case FieldSource::On::Crack: return static_cast<std::size_t>(model.cracks.size());
  }
  return 0;
}

}  // namespace crackle
