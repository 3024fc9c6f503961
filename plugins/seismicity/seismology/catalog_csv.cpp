// Catalogue CSV files: reading (with a column mapping, missing values, duplicates) and writing.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>

#include "crackle/catalog.hpp"
#include "crackle/error.hpp"
#include "crackle/params.hpp"

namespace crackle {

namespace {

struct Field {
  std::string text;  // trimmed
  int column = 1;    // 1-based character column where the field starts
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Splits one CSV line; double quotes group commas and "" is a quote.
std::vector<Field> splitCsv(const std::string& line) {
  std::vector<Field> fields;
  std::string cur;
  int start = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back({trim(cur), start});
      cur.clear();
      start = static_cast<int>(i) + 2;
    } else {
      cur += c;
    }
  }
  fields.push_back({trim(cur), start});
  return fields;
}

bool isMissing(const std::string& t) {
  if (t.empty()) return true;
  std::string l = t;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return l == "nan" || l == "na" || l == "null" || l == "-nan";
}

std::optional<double> parseNumber(const std::string& t) {
  double v = 0.0;
  const char* b = t.data();
  if (!t.empty() && t[0] == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long daysFromCivil(long y, long m, long d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

// The number as written, shortest ("1e+12", "-0.5").
std::string shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

class Reader {
 public:
  Reader(const std::string& path, const std::vector<Field>& header) : path_(path) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      header_.push_back(header[i].text);
      header_columns_.push_back(header[i].column);
      columns_[header[i].text].push_back(i);
    }
  }
  // A column the mapping reads; given twice, which one is meant is ambiguous.
  std::optional<std::size_t> find(const std::string& name) const {
    const auto it = columns_.find(name);
    if (it == columns_.end()) return std::nullopt;
    const std::vector<std::size_t>& cols = it->second;
    if (cols.size() > 1)
      throw InputError(Place{path_, 1, header_columns_[cols[1]]},
                       "columns " + std::to_string(cols[0] + 1) + " and " + std::to_string(cols[1] + 1) +
                           " of the header are both named '" + name +
                           "' (at 1:" + std::to_string(header_columns_[cols[0]]) +
                           " and 1:" + std::to_string(header_columns_[cols[1]]) + "): rename or remove one");
    return cols[0];
  }
  std::size_t require(const std::string& name, const std::string& what) const {
    if (auto i = find(name)) return *i;
    std::string msg = "missing column '" + name + "' (" + what + ")";
    const std::string near = didYouMean(name, header_);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    msg += "; the header has: ";
    for (std::size_t i = 0; i < header_.size(); ++i) msg += (i ? ", " : "") + header_[i];
    throw InputError(Place{path_, 1, 1}, msg);
  }
  // A needed number: nullopt when missing; InputError when it is text or infinite (an
  // infinity is no measurement, and NaN spelled other than as a missing value is a typo).
  std::optional<double> number(const std::vector<Field>& row, std::size_t col, long line) const {
    const Field& f = row[col];
    if (isMissing(f.text)) return std::nullopt;
    const auto v = parseNumber(f.text);
    if (!v) throw InputError(place(line, f.column), "column '" + header_[col] + "': '" + f.text + "' is not a number");
    if (!std::isfinite(*v))
      throw InputError(place(line, f.column), "column '" + header_[col] + "': '" + f.text + "' is not a finite number");
    return v;
  }
  // An optional number: `fallback` when the column is absent or the value missing.
  double optional(const std::vector<Field>& row, std::optional<std::size_t> col, long line, double fallback) const {
    if (!col) return fallback;
    return number(row, *col, line).value_or(fallback);
  }
  Place place(long line, int column) const { return Place{path_, static_cast<int>(line), column}; }
  const std::string& name(std::size_t col) const { return header_[col]; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<int> header_columns_;
  std::map<std::string, std::vector<std::size_t>> columns_;
};

// The source-parameter columns, in file order.
const char* const kSourceColumns[10] = {"m0_Nm",          "mw",    "iso",   "dc",    "clvd",
                                        "stress_drop_Pa", "mxx_N", "myy_N", "mxy_N", "mzz_N"};

bool leapYear(long y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

// Seconds since 1970 of year, month, day, hour, minute, second (UTC); an impossible date or
// time (month 13, 31 February, hour 25) is an InputError at its field.
double checkedDateTime(const double part[6], const std::vector<std::size_t>& cols, const std::vector<Field>& row,
                       const Reader& r, long line) {
  auto refuse = [&](int k, const std::string& why) {
    const std::size_t col = cols[static_cast<std::size_t>(k)];
    throw InputError(r.place(line, row[col].column), "column '" + r.name(col) + "': " + row[col].text + " " + why);
  };
  static const char* const kWhat[5] = {"year", "month", "day", "hour", "minute"};
  for (int k = 0; k < 5; ++k)
    if (part[k] != std::floor(part[k])) refuse(k, std::string("is not a whole ") + kWhat[k]);
  // In range before they become integers: a month of 1e49 has no long.
  if (!(part[0] >= 1 && part[0] <= 9999)) refuse(0, "is not a year from 1 to 9999");
  if (!(part[1] >= 1 && part[1] <= 12)) refuse(1, "is not a month (1 to 12)");
  const long year = static_cast<long>(part[0]), month = static_cast<long>(part[1]);
  static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const int days = kDays[month - 1] + (month == 2 && leapYear(year) ? 1 : 0);
  if (part[2] < 1 || part[2] > days)
    refuse(2, "is not a day of " + std::to_string(year) + "-" + (month < 10 ? "0" : "") + std::to_string(month) +
                  " (1 to " + std::to_string(days) + ")");
  if (part[3] < 0 || part[3] > 23) refuse(3, "is not an hour (0 to 23)");
  if (part[4] < 0 || part[4] > 59) refuse(4, "is not a minute (0 to 59)");
  if (part[5] < 0 || part[5] >= 61) refuse(5, "is not a second (0 to 60.999..., 60 for a leap second)");
  return static_cast<double>(daysFromCivil(year, month, static_cast<long>(part[2]))) * 86400.0 + part[3] * 3600.0 +
         part[4] * 60.0 + part[5];
}

// A magnitude outside [kMagnitudeMin, kMagnitudeMax], read or from an energy, refused at its field.
void checkMagnitude(double magnitude, const Field& field, const std::string& column, bool from_energy, const Reader& r,
                    long line) {
  if (magnitude >= kMagnitudeMin && magnitude <= kMagnitudeMax) return;
  const std::string range = "[" + shortest(kMagnitudeMin) + ", " + shortest(kMagnitudeMax) + "]";
  throw InputError(r.place(line, field.column),
                   "column '" + column + "': " +
                       (from_energy ? field.text + " J is magnitude " + shortest(magnitude) + ", outside "
                                    : "magnitude " + field.text + " is outside ") +
                       range + " (no physical event; binning over it would never end)");
}

void markDuplicates(Catalog& cat, std::vector<long>& lines, const CatalogMapping& m, CatalogReport& report) {
  std::vector<std::size_t> order(cat.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cat.time[a] < cat.time[b]; });
  std::vector<char> dup(cat.size(), 0);
  for (std::size_t a = 0; a < order.size(); ++a) {
    const std::size_t i = order[a];
    if (dup[i]) continue;
    for (std::size_t b = a + 1; b < order.size() && cat.time[order[b]] - cat.time[i] <= m.duplicate_time; ++b) {
      const std::size_t j = order[b];
      const double dz = cat.dimensions == 3 ? cat.z[j] - cat.z[i] : 0.0;
      const double d = std::hypot(cat.x[j] - cat.x[i], cat.y[j] - cat.y[i], dz);
      if (!dup[j] && d <= m.duplicate_distance) dup[j] = 1;
    }
  }
  for (std::size_t i = 0; i < cat.size(); ++i)
    if (dup[i]) {
      ++report.duplicates;
      if (report.duplicate_lines.size() < 20) report.duplicate_lines.push_back(lines[i]);
    }
  if (report.duplicates > 0 && m.drop_duplicates) {
    for (char& d : dup) d = static_cast<char>(!d);
    cat.keepRows(dup);
  }
}

// A line longer than this is no catalogue row: the reader stops there rather than read a
// binary file or a device (/dev/zero) into memory looking for a line end.
constexpr std::size_t kMaxLine = std::size_t{1} << 20;

// Reads one line into `line` (without its end); false at the end of the file.
bool readLine(std::istream& in, std::vector<char>& buf, std::string& line, const std::string& path, long line_no) {
  in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (in.bad()) throw InputError(Place{path, static_cast<int>(line_no), 1}, "read error");
  if (in.fail()) {
    if (got == 0) return false;
    throw InputError(Place{path, static_cast<int>(line_no), 1},
                     "no line end in " + std::to_string(kMaxLine >> 20) + " MiB of line " + std::to_string(line_no) +
                         ": not a CSV text file (a binary file or a device?); reading stopped there");
  }
  line.assign(buf.data(), in.eof() ? got : got - 1);
  return true;
}

// The lines of a regular file (an upper bound on its rows), to size the columns once: growing
// them by doubling would hold up to twice the catalogue. 0 for a pipe or a device.
std::size_t countLines(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  std::vector<char> block(std::size_t{1} << 20);
  std::size_t n = 0, got = 0;
  while ((got = std::fread(block.data(), 1, block.size(), f)) > 0)
    n += std::count(block.data(), block.data() + got, '\n');
  std::fclose(f);
  return n + 1;
}

}  // namespace

namespace {

// The header's columns the mapping reads (required ones refused when missing) and the optional
// ones of a crackle events.csv.
struct Columns {
  std::vector<std::size_t> datetime;
  std::optional<std::size_t> time, z, magnitude, energy, id, mode, iface, damage_I, damage_II, element, vertex_1,
      vertex_2, length, fracture, cluster;
  std::size_t x = 0, y = 0;
  std::optional<std::size_t> source[10];

  Columns(const Reader& r, const CatalogMapping& m, const std::string& path) {
    if (!m.datetime.empty()) {
      if (m.datetime.size() != 6)
        throw InputError(Place{path, 0, 0}, "datetime needs six columns (year, month, day, hour, minute, second)");
      for (const std::string& c : m.datetime) datetime.push_back(r.require(c, "date and time"));
    } else {
      time = r.require(m.time, "time in seconds");
    }
    x = r.require(m.x, "x in metres");
    y = r.require(m.y, "y in metres");
    z = r.find(m.z);
    magnitude = r.find(m.magnitude);
    energy = r.find(m.energy);
    if (!magnitude && !energy) r.require(m.magnitude, "magnitude, or " + m.energy + " in J");
    id = r.find("id");
    mode = r.find("mode");
    iface = r.find("interface");
    damage_I = r.find("damage_I");
    damage_II = r.find("damage_II");
    element = r.find("element");
    vertex_1 = r.find("vertex_1");
    vertex_2 = r.find("vertex_2");
    length = r.find("length_m");
    fracture = r.find("fracture_id");
    cluster = r.find("cluster");
    for (int k = 0; k < 10; ++k) source[k] = r.find(kSourceColumns[k]);
  }
};

// One data row as an event; false when a needed value is missing (the row is skipped). A value
// that is there but wrong is an InputError at its field.
bool readRow(const Reader& r, const Columns& c, const CatalogMapping& m, const std::vector<Field>& row, long line_no,
             long next_id, Event& e) {
  bool missing = false;
  auto need = [&](std::size_t col) {
    const auto v = r.number(row, col, line_no);
    if (!v) missing = true;
    return v.value_or(kNaN);
  };
  if (c.time) {
    e.time = need(*c.time);
  } else {
    double part[6];
    for (int k = 0; k < 6; ++k) part[k] = need(c.datetime[static_cast<std::size_t>(k)]);
    if (!missing) e.time = checkedDateTime(part, c.datetime, row, r, line_no);
  }
  e.x = need(c.x);
  e.y = need(c.y);
  if (c.z) e.z = need(*c.z);
  if (c.magnitude) {
    e.magnitude = need(*c.magnitude);
    if (std::isfinite(e.magnitude)) checkMagnitude(e.magnitude, row[*c.magnitude], m.magnitude, false, r, line_no);
    e.energy = r.optional(row, c.energy, line_no, kNaN);
    if (!std::isfinite(e.energy) && std::isfinite(e.magnitude)) e.energy = energyFromMagnitude(e.magnitude);
  } else {
    e.energy = need(*c.energy);
    if (!(e.energy > 0.0) && !missing)
      throw InputError(r.place(line_no, row[*c.energy].column), "column '" + m.energy + "': energy must be > 0");
    e.magnitude = magnitudeFromEnergy(e.energy);
    if (std::isfinite(e.magnitude)) checkMagnitude(e.magnitude, row[*c.energy], m.energy, true, r, line_no);
  }
  if (missing) return false;
  e.id = static_cast<long>(r.optional(row, c.id, line_no, static_cast<double>(next_id)));
  auto parsed = [&](std::optional<std::size_t> col, auto parse, auto fallback) {
    if (!col) return fallback;
    try {
      return parse(row[*col].text);
    } catch (const std::invalid_argument& err) {
      throw InputError(r.place(line_no, row[*col].column), "column '" + r.name(*col) + "': " + err.what());
    }
  };
  e.mode = parsed(c.mode, parseMode, FailureMode::None);
  e.interface = parsed(c.iface, parseInterface, Interface::IntactRock);
  e.damage_I = r.optional(row, c.damage_I, line_no, kNaN);
  e.damage_II = r.optional(row, c.damage_II, line_no, kNaN);
  e.element = static_cast<Index>(r.optional(row, c.element, line_no, kNone));
  e.vertex_1 = static_cast<Index>(r.optional(row, c.vertex_1, line_no, kNone));
  e.vertex_2 = static_cast<Index>(r.optional(row, c.vertex_2, line_no, kNone));
  e.length = r.optional(row, c.length, line_no, kNaN);
  e.fracture_id = static_cast<long>(r.optional(row, c.fracture, line_no, -1));
  double* source[10] = {&e.m0, &e.mw, &e.iso, &e.dc, &e.clvd, &e.stress_drop, &e.m_xx, &e.m_yy, &e.m_xy, &e.m_zz};
  for (int k = 0; k < 10; ++k) *source[k] = r.optional(row, c.source[k], line_no, kNaN);
  return true;
}

}  // namespace

// A cluster's name as an index into `names` (added when new); "none" or empty: -1.
static std::int32_t clusterIndex(std::vector<std::string>& names, const std::string& name) {
  if (name.empty() || name == "none") return -1;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<std::int32_t>(it - names.begin());
  names.push_back(name);
  return static_cast<std::int32_t>(names.size() - 1);
}

Catalog readCatalogCsv(const std::string& path, const CatalogMapping& m, CatalogReport& report) {
  report = CatalogReport{};
  report.file = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(Place{path, 0, 0}, "is a directory, not a catalogue file");
  std::ifstream in(path);
  if (!in) throw InputError(Place{path, 0, 0}, "cannot open the catalogue");
  std::string line;
  std::vector<char> buf(kMaxLine + 1);
  if (!readLine(in, buf, line, path, 1) || trim(line).empty())
    throw InputError(Place{path, 1, 1}, "empty catalogue: no header row");
  // Spreadsheet programs start a UTF-8 file with a byte-order mark; it is no part of a name.
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  const std::vector<Field> header = splitCsv(line);
  const Reader r(path, header);
  const Columns columns(r, m, path);

  Catalog cat;
  cat.dimensions = columns.z ? 3 : 2;
  cat.has_mesh = columns.vertex_1 && columns.vertex_2;
  std::vector<long> lines;
  const std::size_t expected_rows = countLines(path);
  cat.reserve(expected_rows);
  lines.reserve(expected_rows);
  long line_no = 1;
  while (readLine(in, buf, line, path, line_no + 1)) {
    ++line_no;
    if (trim(line).empty()) continue;
    ++report.rows;
    const std::vector<Field> row = splitCsv(line);
    if (row.size() != header.size())
      throw InputError(r.place(line_no, 1),
                       "expected " + std::to_string(header.size()) + " fields, found " + std::to_string(row.size()));
    Event e;
    if (!readRow(r, columns, m, row, line_no, static_cast<long>(cat.size() + 1), e)) {
      ++report.skipped_rows;
      continue;
    }
    if (columns.cluster) e.cluster = clusterIndex(cat.cluster_names, row[*columns.cluster].text);
    cat.push(e);
    lines.push_back(line_no);
  }
  if (cat.empty())
    throw InputError(Place{path, static_cast<int>(std::min<long>(line_no, 2)), 1},
                     report.rows == 0
                         ? "empty catalogue: no events after the header"
                         : "empty catalogue: all " + std::to_string(report.rows) + " rows miss a needed value");
  if (!columns.time) {  // date-time: seconds since the first event
    const double t0 = *std::min_element(cat.time.begin(), cat.time.end());
    for (double& t : cat.time) t -= t0;
  }
  markDuplicates(cat, lines, m, report);
  return cat;
}

Catalog readEventsCsv(const std::string& path, CatalogReport& report) {
  return readCatalogCsv(path, CatalogMapping{}, report);
}

namespace {
void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) return;
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}
void appendInteger(std::string& out, long v) {
  if (v < 0) return;
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}
}  // namespace

std::string eventsCsvHeader(bool with_z, bool with_fracture, bool with_cluster) {
  std::string h =
      "id,time_s,x_m,y_m,mode,energy_J,magnitude,damage_I,damage_II,interface,element,vertex_1,vertex_2,length_m";
  for (const char* c : kSourceColumns) h = h + ',' + c;
  if (with_z) h += ",z_m";
  if (with_fracture) h += ",fracture_id";
  if (with_cluster) h += ",cluster";
  return h + "\n";
}

void appendEventsCsvRow(std::string& out, const Event& e, bool with_z, bool with_fracture,
                        const std::vector<std::string>* clusters) {
  appendInteger(out, e.id);
  for (double v : {e.time, e.x, e.y}) {
    out += ',';
    appendNumber(out, v);
  }
  out += ',';
  out += modeName(e.mode);
  for (double v : {e.energy, e.magnitude, e.damage_I, e.damage_II}) {
    out += ',';
    appendNumber(out, v);
  }
  out += ',';
  out += interfaceName(e.interface);
  for (long v : {static_cast<long>(e.element), static_cast<long>(e.vertex_1), static_cast<long>(e.vertex_2)}) {
    out += ',';
    appendInteger(out, v);
  }
  out += ',';
  appendNumber(out, e.length);
  for (double v : {e.m0, e.mw, e.iso, e.dc, e.clvd, e.stress_drop, e.m_xx, e.m_yy, e.m_xy, e.m_zz}) {
    out += ',';
    appendNumber(out, v);
  }
  if (with_z) {
    out += ',';
    appendNumber(out, e.z);
  }
  if (with_fracture) {
    out += ',';
    appendInteger(out, e.fracture_id);
  }
  if (clusters) {
    out += ',';
    out += e.cluster >= 0 && static_cast<std::size_t>(e.cluster) < clusters->size()
               ? (*clusters)[static_cast<std::size_t>(e.cluster)]
               : "none";
  }
  out += '\n';
}

void writeEventsCsv(const std::string& path, const Catalog& cat) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  const bool with_z = cat.dimensions == 3;
  const bool with_fracture = std::any_of(cat.fracture_id.begin(), cat.fracture_id.end(), [](long f) { return f >= 0; });
  const bool with_cluster = !cat.cluster_names.empty();
  std::string text = eventsCsvHeader(with_z, with_fracture, with_cluster);
  for (std::size_t i = 0; i < cat.size(); ++i)
    appendEventsCsvRow(text, cat.row(i), with_z, with_fracture, with_cluster ? &cat.cluster_names : nullptr);
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace crackle
