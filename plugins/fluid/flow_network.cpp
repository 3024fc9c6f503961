#include "flow_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crackle::fluid {

void FlowNetwork::resize(std::size_t cells) {
  volume.resize(cells, 0.0);
  half_conductance.resize(cells, 0.0);
  stored.resize(cells, 0.0);
  pressure.resize(cells, 0.0);
  fixed.resize(cells, 0);
  flux_.resize(cells, 0.0);
  row_sum_.resize(cells, 0.0);
}

void FlowNetwork::updatePressures(double K) {
  for (std::size_t i = 0; i < volume.size(); ++i)
    if (!fixed[i]) pressure[i] = std::max(0.0, K * (stored[i] / volume[i] - 1.0));
}

double FlowNetwork::stableStep(double K) const {
  // Gershgorin on the exchange with the junctions eliminated: cell i exchanges C_i C_k / S with
  // each other member k of a junction of total conductance S, C_i (S - C_i) / S in all; next to
  // the well (C infinite) C_i, and the well the sum of the others'. Explicit Euler is stable
  // while dt (K / V_i) 2 sum <= 2 (the chain's highest mode reaches this bound).
  std::fill(row_sum_.begin(), row_sum_.end(), 0.0);
  for (std::size_t j = 0; j + 1 < junction_start.size(); ++j) {
    const int b = junction_start[j], e = junction_start[j + 1];
    if (e - b < 2) continue;  // a dead end
    double finite = 0.0;
    bool well = false;
    for (int k = b; k < e; ++k) {
      const double c = half_conductance[static_cast<std::size_t>(member_cell[static_cast<std::size_t>(k)])];
      if (c >= kInfinite) well = true;
      else finite += c;
    }
    for (int k = b; k < e; ++k) {
      const std::size_t i = static_cast<std::size_t>(member_cell[static_cast<std::size_t>(k)]);
      const double c = half_conductance[i];
      row_sum_[i] += c >= kInfinite ? finite : (well ? c : c * (finite - c) / finite);
    }
  }
  double dt = std::numeric_limits<double>::infinity();
  limiting_ = 0;
  for (std::size_t i = 0; i < volume.size(); ++i)
    if (!fixed[i] && row_sum_[i] > 0.0 && volume[i] / (K * row_sum_[i]) < dt) {
      dt = volume[i] / (K * row_sum_[i]);
      limiting_ = i;
    }
  return dt;
}

// One explicit exchange: flux_ (m^2/s, into each cell) from the current pressures.
void FlowNetwork::exchange() {
  std::fill(flux_.begin(), flux_.end(), 0.0);
  const std::size_t nj = junction_start.size() - 1;
  for (std::size_t j = 0; j < nj; ++j) {
    const int b = junction_start[j], e = junction_start[j + 1];
    if (e - b < 2) continue;
    int well = -1;
    double cp = 0.0, c = 0.0;
    for (int k = b; k < e; ++k) {
      const int i = member_cell[static_cast<std::size_t>(k)];
      const double ci = half_conductance[static_cast<std::size_t>(i)];
      if (ci >= kInfinite) well = i;
      cp += ci * pressure[static_cast<std::size_t>(i)];
      c += ci;
    }
    const double pj = well >= 0 ? pressure[static_cast<std::size_t>(well)] : cp / c;
    double into_well = 0.0;
    for (int k = b; k < e; ++k) {
      const int i = member_cell[static_cast<std::size_t>(k)];
      if (i == well) continue;
      const double q = half_conductance[static_cast<std::size_t>(i)] * (pj - pressure[static_cast<std::size_t>(i)]);
      flux_[static_cast<std::size_t>(i)] += q;
      into_well -= q;
    }
    if (well >= 0) flux_[static_cast<std::size_t>(well)] += into_well;
  }
}

long FlowNetwork::advance(double dt, double K, int source, double source_rate, double safety, long max_substeps,
                          PerforationSplit* split, bool split_by_rate) {
  const double limit = safety * stableStep(K);
  // The count as a double first: dt / limit may exceed any integer (a tiny viscosity).
  needed_ = std::isfinite(limit) ? std::max(1.0, std::ceil(dt / limit)) : 1.0;
  if (!(needed_ <= static_cast<double>(max_substeps)) || needed_ >= 0x1p62) return -1;
  const long n = static_cast<long>(needed_);
  const double h = dt / static_cast<double>(n);
  for (long s = 0; s < n; ++s) {
    exchange();
    if (split) split->step(h, K, split_by_rate, source_rate, volume.data(), pressure.data(), flux_.data());
    else if (source >= 0) flux_[static_cast<std::size_t>(source)] += source_rate;
    for (std::size_t i = 0; i < volume.size(); ++i) {
      if (fixed[i]) {
        boundary_inflow_ -= h * flux_[i];  // what it gave the network
        continue;
      }
      stored[i] += h * flux_[i];
    }
    updatePressures(K);
  }
  return n;
}

}  // namespace crackle::fluid
