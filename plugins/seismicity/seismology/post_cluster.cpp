// Clustering broken crack elements into equivalent events (physics.md section 12; seed 4.1).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <stdexcept>

#include "crackle/post.hpp"

namespace crackle {

namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t root(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Events ordered by time, ties by row (a stable order for numbering).
std::vector<std::size_t> timeOrder(std::span<const double> t) {
  std::vector<std::size_t> order(t.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
  return order;
}

}  // namespace

std::vector<long> spatialClusters(const Catalog& ev) {
  const std::size_t n = ev.size();
  UnionFind uf(n);
  std::map<Index, std::size_t> first_at_vertex;  // vertex id -> an event touching it
  for (std::size_t i = 0; i < n; ++i)
    for (Index v : {ev.vertex_1[i], ev.vertex_2[i]}) {
      if (v == kNone) continue;
      const auto [it, fresh] = first_at_vertex.emplace(v, i);
      if (!fresh) uf.join(it->second, i);
    }
  std::vector<long> id(n, -1), of_root(n, -1);
  long next = 0;
  for (std::size_t i : timeOrder(ev.time)) {
    const std::size_t r = uf.root(i);
    if (of_root[r] < 0) of_root[r] = next++;
    id[i] = of_root[r];
  }
  return id;
}

std::vector<long> temporalClusters(std::span<const double> times, const TemporalOptions& o, KdeResult* kde) {
  if (times.empty()) return {};
  if (o.method == "fixed") {
    if (!(o.resolution > 0.0)) throw std::invalid_argument("temporal clustering: fixed resolution must be > 0");
    // Breaks closer than h in time (in time order) belong to one cluster.
    std::vector<long> id(times.size(), 0);
    const std::vector<std::size_t> order = timeOrder(times);
    long c = 0;
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (times[order[k]] - times[order[k - 1]] >= o.resolution) ++c;
      id[order[k]] = c;
    }
    return id;
  }
  if (o.method != "kde") throw std::invalid_argument("temporal clustering: unknown method '" + o.method + "'");
  KdeResult k = diffusionKde(times, o.grid_power, o.min_depth);
  std::vector<long> id = splitAtMinima(k, times);
  if (kde) *kde = std::move(k);
  return id;
}

// The perforation cluster most of a group's raw events carry (ties: the one its first carries).
static std::int32_t majorityCluster(const std::vector<std::int32_t>& cluster, const std::vector<std::size_t>& rows) {
  std::map<std::int32_t, std::size_t> count;
  for (std::size_t r : rows) ++count[cluster[r]];
  std::int32_t best = cluster[rows.front()];
  for (const auto& [c, n] : count)
    if (n > count[best]) best = c;
  return best;
}

EquivalentEvents equivalentEvents(const Catalog& raw, std::span<const long> fracture, std::span<const long> segment) {
  if (fracture.size() != raw.size() || segment.size() != raw.size())
    throw std::invalid_argument("equivalentEvents: labels and catalogue differ in length");
  // Group rows by (fracture, segment), each group in time order.
  std::map<std::pair<long, long>, std::vector<std::size_t>> groups;
  for (std::size_t i : timeOrder(raw.time)) groups[{fracture[i], segment[i]}].push_back(i);
  std::vector<const std::vector<std::size_t>*> ordered;
  for (const auto& [key, rows] : groups) ordered.push_back(&rows);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [&](const auto* a, const auto* b) { return raw.time[a->front()] < raw.time[b->front()]; });

  EquivalentEvents out;
  out.events.dimensions = raw.dimensions;
  out.events.has_mesh = false;
  out.events.cluster_names = raw.cluster_names;
  long next_id = 1;
  for (const auto* rows : ordered) {
    const std::size_t first = rows->front(), last = rows->back();
    Event e = raw.row(first);  // time t1 and place of the first broken element
    e.id = next_id++;
    e.element = e.vertex_1 = e.vertex_2 = kNone;
    e.fracture_id = fracture[first];
    e.cluster = majorityCluster(raw.cluster, *rows);
    double energy = 0.0, wI = 0.0, wII = 0.0, w = 0.0, length = 0.0;
    bool length_known = true, damage_known = true;
    for (std::size_t r : *rows) {
      const double E = std::isfinite(raw.energy[r]) ? raw.energy[r] : energyFromMagnitude(raw.magnitude[r]);
      energy += E;
      if (std::isfinite(raw.damage_I[r]) && std::isfinite(raw.damage_II[r])) {
        wI += E * raw.damage_I[r];
        wII += E * raw.damage_II[r];
        w += E;
      } else {
        damage_known = false;
      }
      if (std::isfinite(raw.length[r])) length += raw.length[r];
      else length_known = false;
    }
    e.energy = energy;
    e.magnitude = magnitudeFromEnergy(energy);
    // Energy-weighted mechanism: the weighted mean damages, classified as for one element.
    if (damage_known && w > 0.0) {
      e.damage_I = wI / w;
      e.damage_II = wII / w;
      e.mode = e.damage_II == 0.0 ? FailureMode::ModeI : e.damage_I == 0.0 ? FailureMode::ModeII : FailureMode::Mixed;
    } else {
      e.damage_I = e.damage_II = kNaN;
    }
    e.length = length_known ? length : kNaN;
    const double duration = raw.time[last] - raw.time[first];
    out.events.push(e);
    out.n_elements.push_back(static_cast<long>(rows->size()));
    out.t_end.push_back(raw.time[last]);
    out.members.push_back(*rows);
    out.speed.push_back(rows->size() > 1 && duration > 0.0 && length_known ? length / duration : kNaN);
  }
  return out;
}

void writeClusteredCsv(const std::string& path, const EquivalentEvents& c) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  const bool with_z = c.events.dimensions == 3;
  const bool with_cluster = !c.events.cluster_names.empty();
  std::string header = eventsCsvHeader(with_z, true, with_cluster);
  header.pop_back();
  std::string text = header + ",n_elements,t_end_s,speed_m_s\n";
  for (std::size_t i = 0; i < c.events.size(); ++i) {
    appendEventsCsvRow(text, c.events.row(i), with_z, true, with_cluster ? &c.events.cluster_names : nullptr);
    text.pop_back();
    text += ',' + std::to_string(c.n_elements[i]) + ',';
    char buf[32];
    auto put = [&](double v) {
      if (!std::isfinite(v)) return;
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      text.append(buf, r.ptr);
    };
    put(c.t_end[i]);
    text += ',';
    put(c.speed[i]);
    text += '\n';
  }
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace crackle
