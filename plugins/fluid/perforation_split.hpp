#pragma once
// The split of a well's flow between its perforation clusters (docs/multicluster.md). One
// wellbore pressure p_w; cluster i takes Q_i with p_w - p_i = c_i Q_i |Q_i| (perforation
// friction, c_i = 8 rho H^2 / (pi^2 C_d^2 n_i^2 d_i^4) for per-metre rates over a height H),
// and sum Q_i = Q under rate control. Each cluster's inlet cell is taken implicitly in its own
// pressure over a flow sub-step, p_i' = p_i + a_i (Q_i + F_i), a_i = K h / V_i (F_i: what the
// network gives it), so a low friction (Q_i steep in p_i) stays stable; sum Q_i is monotone in
// p_w, solved by safeguarded Newton.
#include <vector>

namespace crackle::fluid {

class PerforationSplit {
 public:
  // Perforation friction coefficient (Pa s^2 / m^4) of n perforations of diameter d with the
  // discharge coefficient C_d, for a rate per metre over the height H of fluid of density rho.
  static double friction(double density, double height, double discharge, long perforations, double diameter);

  std::vector<double> coefficient;  // c_i
  // From the last solve: the wellbore pressure, each cluster's rate, and the inlet pressures it
  // balanced, p_i' = p_w - c_i Q_i |Q_i| (each inlet's at the sub-step's end).
  double well_pressure = 0.0;
  std::vector<double> rate, inlet_pressure;
  // Over the run: the volume each cluster took, its largest rate (m^2, m^2/s).
  std::vector<double> injected, max_rate;

  void resize(std::size_t clusters);
  // One flow sub-step of length h into inlet cells 0..k-1 of volume V_i at pressure p_i that
  // the network gives F_i: solves the split (rate control: `value` is Q, else p_w) and adds the
  // rates to `flux`.
  void step(double h, double bulk_modulus, bool rate_control, double value, const double* volume,
            const double* pressure, double* flux);

  // Rate control: the p_w at which sum Q_i = total. `pressure`, `gain` (a_i) and `network` (F_i)
  // are per cluster, in the inlet cells' order; the rates go to `rate`.
  void solveRate(double total, const double* pressure, const double* gain, const double* network);
  // Pressure control: p_w given.
  void solvePressure(double well, const double* pressure, const double* gain, const double* network);

 private:
  std::vector<double> gain_;        // a_i of the sub-step
  std::vector<double> root_c_, b_;  // sqrt(c_i) and b_i = a_i / sqrt(c_i), per solve
  void prepare(const double* gain);
  double clusterRate(std::size_t i, double well, const double* pressure, const double* gain, const double* network,
                     double& slope) const;
};

}  // namespace crackle::fluid
