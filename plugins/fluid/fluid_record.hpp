#pragma once
// The pressure history both fluid drivers keep: the series "fluid" of Model::series (which a
// restart restores) and, in a run with an output folder, fluid_pressure.csv, one row per record
// with the same columns.
#include <array>
#include <cstddef>
#include <cstdio>
#include <string>

#include "crackle/model.hpp"

namespace crackle::fluid {

// {time_s, pressure_Pa, rate_m2_s, injected_m2, cavity_m2, wet_elements}
using FluidRow = std::array<double, 6>;

// Adds the series to `m` and returns its index; with an output folder, opens
// out_dir/fluid_pressure.csv (its path into `path`) and writes the header. Throws
// std::runtime_error naming the file when it cannot be written.
std::size_t beginFluidRecord(Model& m, const std::string& out_dir, std::string& path, std::FILE*& file);

// Appends `row` to the series and, when `file` is open, writes it there and flushes: a stopped
// run keeps its history.
void appendFluidRow(Model& m, std::size_t series, std::FILE* file, const FluidRow& row);

}  // namespace crackle::fluid
