// What a run will write, estimated before its first step, and the refusal beyond the limit.
#include <sys/statvfs.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "crackle/error.hpp"
#include "crackle/output.hpp"
#include "crackle/scene.hpp"
#include "crackle/simulation.hpp"

namespace crackle {
namespace {

// An events.csv row holds 24 numbers written shortest-exact (up to about 20 characters each),
// and results.h5's /events 26 columns of 8 bytes.
constexpr double kEventBytes = 24 * 20 + 26 * 8;

}  // namespace

DiskEstimate estimateDisk(const Scene& S) {
  const Model& m = S.sim->model();
  DiskEstimate d;
  if (S.output_every > 0.0) {
    // An output at t = 0 and at every multiple of output.every to the end, at most one a step.
    d.outputs = std::min(std::floor(S.end_time / S.output_every + 1e-9), static_cast<double>(S.max_steps)) + 1.0;
    double once = 16.0 * static_cast<double>(m.nodes.size()) + 12.0 * static_cast<double>(m.triangles.size()) +
                  16.0 * static_cast<double>(m.cracks.size());  // the mesh: coordinates, connectivity
    for (const FieldSource& f : m.fields) {
      const bool written = S.output_fields.empty() ||
                           std::find(S.output_fields.begin(), S.output_fields.end(), f.name) != S.output_fields.end();
      if (!written) continue;
      const double bytes = static_cast<double>(entityCount(m, f.on)) * f.components * (f.integer ? 4.0 : 8.0);
      if (f.constant) once += bytes;
      else d.per_output += bytes;
    }
    d.fields = once + d.outputs * d.per_output;
  }
  d.events = kEventBytes * static_cast<double>(m.cracks.size());
  // The geophones keep (1 + 2 receivers) doubles a sample and write them to results.h5 and to
  // miniSEED (float64): the bytes their memory estimate counts.
  d.records = S.record_bytes;
  return d;
}

double freeDiskBytes(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir), ec);
  while (!p.empty() && !fs::exists(p, ec) && p != p.parent_path()) p = p.parent_path();
  struct statvfs st {};
  if (p.empty() || statvfs(p.c_str(), &st) != 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

void checkRunDisk(const Scene& S, const SceneLimits& limits, const std::string& out_dir) {
  const DiskEstimate d = estimateDisk(S);
  const bool given = limits.max_disk_bytes > 0.0;
  const double limit = given ? limits.max_disk_bytes : freeDiskBytes(out_dir);
  // What the run will write whatever happens: the events' bound is reported, not refused on (a
  // run in which every crack element breaks is the exception).
  if (d.written() <= limit) return;
  std::string parts;
  auto add = [&](double bytes, const std::string& what) {
    if (bytes > 0.0) parts += (parts.empty() ? "" : ", ") + what + " " + formatBytes(bytes);
  };
  char outputs[200];
  std::snprintf(outputs, sizeof outputs, "the field outputs (%.3g outputs of %s, every %.3g s to t = %.6g s)",
                d.outputs, formatBytes(d.per_output).c_str(), S.output_every, S.end_time);
  add(d.fields, outputs);
  add(d.records, "the geophone records");
  if (d.events > 0.0)
    parts += " (and the events up to " + formatBytes(d.events) + ", if every crack element broke once)";
  // At the key that costs the most.
  Place where{S.file};
  if (d.fields >= d.records && d.fields >= d.events)
    where = S.output.has("every") ? S.output.place("every") : S.time.place(S.time.has("end") ? "end" : "steps");
  else if (d.records >= d.events) where = S.record_place;
  throw InputError(where, "the run would write about " + formatBytes(d.written()) + ": " + parts + "; more than " +
                              (given ? "the limit of " + formatBytes(limit) + " (--max-disk)"
                                     : formatBytes(limit) + " free where it writes (--max-disk sets another limit)"));
}

}  // namespace crackle
