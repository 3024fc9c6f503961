// The flow network alone (no mechanics): the cubic law's discretisation and its stable step.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "flow_network.hpp"

using crackle::fluid::FlowNetwork;

namespace {
// A straight fracture of n cells of aperture a between two fixed pressures: cell 0 (the inlet)
// and cell n + 1 (the outlet), each of infinite conductance, so that the fracture's ends sit at
// their pressures. Cells start full at zero pressure.
FlowNetwork chain(int n, double a, double length, double mu, double K, double p_in, double p_out) {
  FlowNetwork net;
  net.resize(static_cast<std::size_t>(n) + 2);
  const double ds = length / n;
  for (int k = 1; k <= n; ++k) {
    net.volume[static_cast<std::size_t>(k)] = a * ds;
    net.stored[static_cast<std::size_t>(k)] = a * ds;
    net.half_conductance[static_cast<std::size_t>(k)] = a * a * a / (6 * mu * ds);
  }
  for (int end : {0, n + 1}) {
    net.volume[static_cast<std::size_t>(end)] = 1.0;
    net.half_conductance[static_cast<std::size_t>(end)] = FlowNetwork::kInfinite;
    net.fixed[static_cast<std::size_t>(end)] = 1;
  }
  net.pressure[0] = p_in;
  net.pressure[static_cast<std::size_t>(n) + 1] = p_out;
  net.junction_start.clear();
  net.member_cell.clear();
  for (int j = 0; j <= n; ++j) {  // junction j between cells j and j + 1
    net.junction_start.push_back(static_cast<int>(net.member_cell.size()));
    net.member_cell.push_back(j);
    net.member_cell.push_back(j + 1);
  }
  net.junction_start.push_back(static_cast<int>(net.member_cell.size()));
  net.updatePressures(K);
  return net;
}
}  // namespace

TEST_CASE(
    "Poiseuille: steady flow through an open straight fracture of fixed aperture between two pressures "
    "carries a^3 dp / (12 mu L) within 1 %, with a linear pressure between them") {
  // 0.1 m of a 0.1 mm aperture, water, 1 MPa across: q = 8.33e-4 m^2/s. The pressure diffuses
  // along it in 12 mu L^2 / (K a^2) = 5.5 us; 40 of those reach steady state to 1e-8.
  const double a = 1e-4, L = 0.1, mu = 1e-3, K = 2.2e9, p_in = 2e6, p_out = 1e6;
  const double q = a * a * a * (p_in - p_out) / (12 * mu * L);
  for (int n : {1, 7, 50}) {
    FlowNetwork net = chain(n, a, L, mu, K, p_in, p_out);
    const double t_diffusion = 12 * mu * L * L / (K * a * a);
    long substeps = 0;
    double low = p_out, high = p_in;
    for (int k = 0; k < 400; ++k) {
      substeps += net.advance(0.1 * t_diffusion, K, -1, 0.0);
      for (int c = 1; c <= n; ++c) {
        low = std::min(low, net.pressure[static_cast<std::size_t>(c)]);
        high = std::max(high, net.pressure[static_cast<std::size_t>(c)]);
      }
    }
    const double q_in = net.lastOutflow(0), q_out = -net.lastOutflow(n + 1);
    MESSAGE(n << " cells: inflow " << q_in << ", outflow " << q_out << " m^2/s against " << q << "; " << substeps
              << " sub-steps");
    CHECK(q_in == doctest::Approx(q).epsilon(0.01));
    CHECK(q_out == doctest::Approx(q).epsilon(0.01));
    // Linear between the ends: cell k's centre at (k - 1/2) L / n.
    for (int c = 1; c <= n; ++c)
      CHECK(net.pressure[static_cast<std::size_t>(c)] ==
            doctest::Approx(p_in - (p_in - p_out) * (c - 0.5) / n).epsilon(0.01));
    // The stable step holds the maximum principle of diffusion: no cell left [p_out, p_in]
    // on the way (1 Pa for rounding), beyond where it started (0).
    CHECK(low >= 0.0);
    CHECK(high <= p_in + 1.0);
  }
}

TEST_CASE(
    "the network's stable step is its explicit limit: at 0.9 of it the pressures stay bounded, at four times "
    "the Gershgorin bound they grow without limit") {
  // Closed chain (no fixed ends) with a pressure step in the middle: diffusion only smooths it.
  const double a = 1e-4, ds = 2e-3, mu = 1e-3, K = 2.2e9;
  FlowNetwork net = chain(20, a, 20 * ds, mu, K, 0.0, 0.0);
  for (int end : {0, 21}) net.fixed[static_cast<std::size_t>(end)] = 0;            // ends now store too
  for (int c = 1; c <= 10; ++c) net.stored[static_cast<std::size_t>(c)] *= 1.001;  // 2.2 MPa
  net.updatePressures(K);
  // An inner cell exchanges C/2 with each neighbour (two half cells in series), V / (K C) its
  // bound; the first cell also C with its end cell (infinite conductance, no drop): V / (1.5 K C).
  const double bound = net.stableStep(K), C = a * a * a / (6 * mu * ds);
  CHECK(bound == doctest::Approx(a * ds / (1.5 * K * C)).epsilon(1e-12));
  FlowNetwork unstable = net;
  for (int k = 0; k < 200; ++k) net.advance(bound, K, -1, 0.0, 0.9);
  double high = 0.0;
  for (double p : net.pressure) high = std::max(high, p);
  CHECK(high <= 2.2e6 * 1.0001);
  // One sub-step of 4 times the bound (safety 4): the chain's highest mode, of rate 2 K C / V,
  // is then multiplied by |1 - 2 * 4 / 1.5| = 4.3 every sub-step.
  for (int k = 0; k < 30; ++k) CHECK(unstable.advance(4 * bound, K, -1, 0.0, 4.0) == 1);
  double wild = 0.0;
  for (double p : unstable.pressure) wild = std::max(wild, p);
  CHECK(wild > 1e3 * 2.2e6);
}
