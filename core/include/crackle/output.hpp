#pragma once
// results.h5 + results.xdmf: the mesh once, fields at each output, the XDMF rewritten after
// each output so that a stopped run opens in ParaView.
#include <memory>
#include <string>
#include <vector>

#include "crackle/model.hpp"

namespace crackle {

class ResultsWriter {
 public:
  // `fields`: names of Model::fields to write (empty: all). Writes the mesh (triangles, and the
  // crack elements as line cells when there are any).
  ResultsWriter(const std::string& out_dir, const Model& model, std::vector<std::string> fields);
  // A restart: opens the results.h5 of out_dir to append, keeping its first `outputs` outputs
  // (those written before the checkpoint) and dropping the rest. Throws std::runtime_error
  // naming the file when it is not this model's or holds fewer outputs.
  ResultsWriter(const std::string& out_dir, const Model& model, std::vector<std::string> fields, long outputs);
  ~ResultsWriter();
  // One output at model.time; one at the time of the previous output replaces that one.
  void write(const Model& model);
  // The same in two halves, for a split run through parallel HDF5 (core/run/parallel_fields.cpp):
  // beginOutput() makes the output's group with its datasets allocated but not written, closes
  // the file for the ranks to open together and returns the group's path; finishOutput(), once
  // they wrote the values, opens it again and brings the XDMF and the series up to date.
  std::string beginOutput(const Model& model);
  void finishOutput(const Model& model);
  int outputs() const;
  // Brings /series/<name> up to date with model.series (write() does it too): for series that
  // grow after the last field output, e.g. in the processes' finish().
  void writeSeries(const Model& model);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How a field is stored: whole (2-D vectors as 3-vectors, for ParaView), or one array a named
// component (`stress` as stress_xx, ...). `component` -1: all of the field's.
struct StoredArray {
  std::string name;
  int component;
  int components;
};
std::vector<StoredArray> storedArrays(const FieldSource& f);

// Adds the kernel's standard fields to model.fields: displacement, velocity (node vectors),
// stress (xx, yy, xy, zz), sigma_1 and sigma_3 (max and min in-plane principal), material;
// and, when there are crack elements: damage, damage_I, damage_II, broken, opening, slip.
void addStandardFields(Model& model);
// The nodes, triangles or crack elements a field has a value for.
std::size_t entityCount(const Model& model, FieldSource::On on);

}  // namespace crackle
