// The event catalogue: names, Gutenberg's relation, row access.
#include <cmath>
#include <stdexcept>

#include "crackle/catalog.hpp"

namespace crackle {

double magnitudeFromEnergy(double energy_J) { return (std::log10(energy_J) - 4.8) / 1.5; }
double energyFromMagnitude(double magnitude) { return std::pow(10.0, 1.5 * magnitude + 4.8); }

const char* modeName(FailureMode mode) {
  switch (mode) {
    case FailureMode::ModeI: return "I";
    case FailureMode::ModeII: return "II";
    case FailureMode::Mixed: return "I-II";
    case FailureMode::None: break;
  }
  return "none";
}

const char* interfaceName(Interface iface) {
  switch (iface) {
    case Interface::Bedding: return "bedding";
    case Interface::PreExisting: return "pre_existing";
    case Interface::IntactRock: break;
  }
  return "intact_rock";
}

FailureMode parseMode(const std::string& text) {
  if (text == "I") return FailureMode::ModeI;
  if (text == "II") return FailureMode::ModeII;
  if (text == "I-II" || text == "mixed") return FailureMode::Mixed;
  if (text == "none" || text.empty()) return FailureMode::None;
  throw std::invalid_argument("mode '" + text + "' is not one of I, II, I-II, none");
}

Interface parseInterface(const std::string& text) {
  if (text == "intact_rock" || text.empty()) return Interface::IntactRock;
  if (text == "bedding") return Interface::Bedding;
  if (text == "pre_existing") return Interface::PreExisting;
  throw std::invalid_argument("interface '" + text + "' is not one of intact_rock, bedding, pre_existing");
}

namespace {
// Every column of a catalogue, for what is done to all of them alike.
template <class C, class F>
void eachColumn(C& c, F&& f) {
  f(c.id), f(c.time), f(c.x), f(c.y), f(c.z), f(c.energy), f(c.magnitude), f(c.mode), f(c.damage_I);
  f(c.damage_II), f(c.interface), f(c.element), f(c.vertex_1), f(c.vertex_2), f(c.length), f(c.fracture_id),
      f(c.cluster);
  f(c.m_xx), f(c.m_yy), f(c.m_xy), f(c.m_zz), f(c.m0), f(c.mw), f(c.iso), f(c.dc), f(c.clvd), f(c.stress_drop);
}
}  // namespace

void Catalog::reserve(std::size_t n) {
  eachColumn(*this, [n](auto& col) { col.reserve(n); });
}

void Catalog::keepRows(const std::vector<char>& keep) {
  eachColumn(*this, [&keep](auto& col) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < col.size(); ++i)
      if (keep[i]) col[w++] = col[i];
    col.resize(w);
  });
}

std::size_t Catalog::bytes() const {
  std::size_t b = 0;
  eachColumn(*this, [&b](const auto& col) { b += col.capacity() * sizeof(col[0]); });
  return b;
}

void Catalog::push(const Event& e) {
  id.push_back(e.id);
  time.push_back(e.time);
  x.push_back(e.x);
  y.push_back(e.y);
  z.push_back(e.z);
  energy.push_back(e.energy);
  magnitude.push_back(e.magnitude);
  mode.push_back(e.mode);
  damage_I.push_back(e.damage_I);
  damage_II.push_back(e.damage_II);
  interface.push_back(e.interface);
  element.push_back(e.element);
  vertex_1.push_back(e.vertex_1);
  vertex_2.push_back(e.vertex_2);
  length.push_back(e.length);
  fracture_id.push_back(e.fracture_id);
  cluster.push_back(e.cluster);
  m_xx.push_back(e.m_xx);
  m_yy.push_back(e.m_yy);
  m_xy.push_back(e.m_xy);
  m_zz.push_back(e.m_zz);
  m0.push_back(e.m0);
  mw.push_back(e.mw);
  iso.push_back(e.iso);
  dc.push_back(e.dc);
  clvd.push_back(e.clvd);
  stress_drop.push_back(e.stress_drop);
}

Event Catalog::row(std::size_t i) const {
  Event e;
  e.id = id[i];
  e.time = time[i];
  e.x = x[i];
  e.y = y[i];
  e.z = z[i];
  e.energy = energy[i];
  e.magnitude = magnitude[i];
  e.mode = mode[i];
  e.damage_I = damage_I[i];
  e.damage_II = damage_II[i];
  e.interface = interface[i];
  e.element = element[i];
  e.vertex_1 = vertex_1[i];
  e.vertex_2 = vertex_2[i];
  e.length = length[i];
  e.fracture_id = fracture_id[i];
  e.cluster = cluster[i];
  e.m_xx = m_xx[i];
  e.m_yy = m_yy[i];
  e.m_xy = m_xy[i];
  e.m_zz = m_zz[i];
  e.m0 = m0[i];
  e.mw = mw[i];
  e.iso = iso[i];
  e.dc = dc[i];
  e.clvd = clvd[i];
  e.stress_drop = stress_drop[i];
  return e;
}

Catalog Catalog::subset(const std::vector<std::size_t>& rows) const {
  Catalog out;
  out.dimensions = dimensions;
  out.has_mesh = has_mesh;
  out.cluster_names = cluster_names;
  out.reserve(rows.size());
  for (std::size_t r : rows) out.push(row(r));
  return out;
}

}  // namespace crackle
