#pragma once
// A microseismic event catalogue, column by column, and its readers and writers:
// a run folder's events.csv, an external (field) CSV through a column mapping, and the
// /events group of results.h5.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "crackle/model.hpp"

namespace crackle {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The magnitudes a catalogue may hold: M 12 (6e22 J) is beyond any earthquake (the largest
// recorded is M 9.5) and M -20 (6e-26 J) below any event a laboratory or a simulation resolves.
// A value outside is a typo or a sentinel, and binning over it would be unbounded work.
inline constexpr double kMagnitudeMin = -20.0, kMagnitudeMax = 12.0;

// Gutenberg (1956): log10 E = 1.5 M + 4.8, E in J.
double magnitudeFromEnergy(double energy_J);
double energyFromMagnitude(double magnitude);

// Names used in CSV files and filters: "I", "II", "I-II", "none"; "intact_rock", "bedding",
// "pre_existing". Parsers throw std::invalid_argument for anything else.
const char* modeName(FailureMode mode);
const char* interfaceName(Interface iface);
FailureMode parseMode(const std::string& text);
Interface parseInterface(const std::string& text);

// One event, for building a catalogue row by row.
struct Event {
  long id = 0;
  double time = 0, x = 0, y = 0, z = kNaN;
  double energy = kNaN, magnitude = kNaN;
  FailureMode mode = FailureMode::None;
  double damage_I = kNaN, damage_II = kNaN;
  Interface interface = Interface::IntactRock;
  Index element = kNone, vertex_1 = kNone, vertex_2 = kNone;
  double length = kNaN;
  long fracture_id = -1;
  // The perforation cluster whose fluid reached it first: an index into the catalogue's
  // cluster_names (the model's clusters for a detector), -1 for none (dry, or outside a stage).
  std::int32_t cluster = -1;
  // Source parameters (crackle/moment_tensor.hpp): the moment tensor per metre of
  // thickness (N m / m), scalar moment, moment magnitude, ISO/DC/CLVD fractions, stress drop.
  double m_xx = kNaN, m_yy = kNaN, m_xy = kNaN, m_zz = kNaN;
  double m0 = kNaN, mw = kNaN, iso = kNaN, dc = kNaN, clvd = kNaN, stress_drop = kNaN;
};

// Columnar events. Unknown values are NaN (reals) or kNone / -1 (indices).
struct Catalog {
  std::vector<long> id;
  std::vector<double> time, x, y, z, energy, magnitude;
  std::vector<FailureMode> mode;
  std::vector<double> damage_I, damage_II;
  std::vector<Interface> interface;
  std::vector<Index> element, vertex_1, vertex_2;
  std::vector<double> length;
  std::vector<long> fracture_id;
  std::vector<std::int32_t> cluster;
  std::vector<double> m_xx, m_yy, m_xy, m_zz, m0, mw, iso, dc, clvd, stress_drop;
  std::vector<std::string> cluster_names;  // a stage's clusters (empty: no cluster column)
  int dimensions = 2;                      // 3 when z is known
  bool has_mesh = false;                   // vertex_1/vertex_2 known (simulated events)

  std::size_t size() const { return time.size(); }
  bool empty() const { return time.empty(); }
  void reserve(std::size_t n);
  void push(const Event& e);
  Event row(std::size_t i) const;
  // The rows `rows` of this catalogue, in that order.
  Catalog subset(const std::vector<std::size_t>& rows) const;
  // Keeps the rows whose `keep` is nonzero, in order, in place (no second catalogue in memory).
  void keepRows(const std::vector<char>& keep);
  // The heap bytes its columns hold.
  std::size_t bytes() const;
};

// How the columns of an external catalogue map to the event fields.
struct CatalogMapping {
  std::string time = "time_s";                  // seconds
  std::vector<std::string> datetime;            // or: Year, Month, Day, Hour, Minute, Second (UTC)
  std::string x = "x_m", y = "y_m", z = "z_m";  // z read when the column exists
  std::string magnitude = "magnitude";          // else energy, converted by Gutenberg
  std::string energy = "energy_J";
  // Two events closer than both tolerances are duplicates (0, 0: same time and place).
  double duplicate_time = 0.0, duplicate_distance = 0.0;
  bool drop_duplicates = false;
};

struct CatalogReport {
  std::string file;
  long rows = 0;                      // data rows in the file
  long skipped_rows = 0;              // a needed value was missing (empty, NaN)
  long duplicates = 0;                // events found to repeat an earlier one
  std::vector<long> duplicate_lines;  // file lines of the first few duplicates
};

// A run folder's events.csv (the columns the crack_break detector writes).
Catalog readEventsCsv(const std::string& path, CatalogReport& report);
// An external catalogue. Missing column, empty catalogue, text in a number column, an infinite
// number, a magnitude outside [kMagnitudeMin, kMagnitudeMax], an impossible date, a column name
// the mapping reads given twice: InputError naming the file, line and column. A UTF-8 byte-order
// mark before the header is skipped. Rows with a missing needed value (empty, NaN, NA, null)
// are skipped and counted.
Catalog readCatalogCsv(const std::string& path, const CatalogMapping& mapping, CatalogReport& report);

// The events.csv layout: id,time_s,x_m,y_m,mode,energy_J,magnitude,damage_I,damage_II,
// interface,element,vertex_1,vertex_2,length_m,m0_Nm,mw,iso,dc,clvd,stress_drop_Pa,mxx_N,myy_N,
// mxy_N,mzz_N, then z_m, fracture_id and cluster (a stage's events) when asked for.
// Numbers are written shortest-exact; unknown values as empty fields.
// `clusters`: the names the events' cluster indices refer to, for the cluster column ("none"
// for -1); null: no such column.
std::string eventsCsvHeader(bool with_z = false, bool with_fracture = false, bool with_cluster = false);
void appendEventsCsvRow(std::string& out, const Event& e, bool with_z = false, bool with_fracture = false,
                        const std::vector<std::string>* clusters = nullptr);
// Writes the events.csv columns (id,time_s,x_m,y_m,mode,energy_J,magnitude,...).
void writeEventsCsv(const std::string& path, const Catalog& catalog);
// Adds an /events group (one dataset per column) to an existing results.h5.
void writeEventsH5(const std::string& results_h5_path, const Catalog& catalog);

}  // namespace crackle
