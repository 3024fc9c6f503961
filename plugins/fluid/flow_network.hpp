#pragma once
// Viscous flow in a network of fracture cells (the `fracture_flow` driver, docs/fluid.md). One
// pressure per cell (a crack element, or the well); cells meet at junctions (mesh vertices),
// which hold no fluid: the junction's pressure is the conductance-weighted mean of its members',
// and each member exchanges C_k (p_j - p_k) with it, C_k = a^3 / (12 mu L/2) the cubic law
// over half the cell. In a chain this is the series (harmonic) conductance of two half cells, so
// a straight fracture of constant aperture carries a^3 dp / (12 mu L) exactly. A member with
// infinite conductance (the well, whose inside has no viscous drop) sets its junction's pressure.
// Explicit in time, sub-cycled with its own stable limit.
#include <cstdint>
#include <limits>
#include <vector>

#include "perforation_split.hpp"

namespace crackle::fluid {

class FlowNetwork {
 public:
  static constexpr double kInfinite = 1e300;

  // Cells: storage volume V, conductance of half the cell, stored fluid (volume at zero
  // pressure: mass over the reference density), pressure p = K (stored / V - 1), at least 0.
  // A fixed cell keeps its pressure (pressure control, an outlet); what it gives or takes is
  // counted in boundaryInflow().
  std::vector<double> volume, half_conductance, stored, pressure;
  std::vector<std::uint8_t> fixed;
  // Junctions (CSR): the members of junction j are member_cell[junction_start[j] ..
  // junction_start[j + 1]). Set by the owner whenever the topology changes.
  std::vector<int> junction_start{0}, member_cell;

  void resize(std::size_t cells);
  // p from stored and V (fixed cells keep theirs).
  void updatePressures(double bulk_modulus);
  // Largest stable explicit step: min over free cells of V / (K sum of its members'
  // conductances); Gershgorin's bound on the exchange matrix with the junctions eliminated.
  // limitingCell() is then the cell that sets it.
  double stableStep(double bulk_modulus) const;
  std::size_t limitingCell() const { return limiting_; }
  // Advances the exchange by `dt` in as many equal sub-steps as the stable limit needs, with
  // `source_rate` (m^2/s) into cell `source` (if >= 0). Returns the sub-step count; where more
  // than `max_substeps` would be needed, -1 without advancing (neededSubsteps() says how many).
  // With `split`, cells 0..k-1 are a well's clusters fed through their perforations instead
  // (`source` unused; `source_rate` the well's rate under rate control, else its pressure).
  long advance(double dt, double bulk_modulus, int source, double source_rate, double safety = 0.9,
               long max_substeps = std::numeric_limits<long>::max(), PerforationSplit* split = nullptr,
               bool split_by_rate = true);
  double neededSubsteps() const { return needed_; }
  // Net volume that fixed cells have pushed into the network so far.
  double boundaryInflow() const { return boundary_inflow_; }
  // What a checkpoint keeps of the network (state.hpp's field list), `cells` long; its topology
  // is rebuilt by the owner, not saved.
  template <class Self, class Visit>
  static void stateFields(Self& self, Visit&& visit, long cells) {
    visit("stored", self.stored, cells);
    visit("pressure", self.pressure, cells);
    visit("boundary_inflow", self.boundary_inflow_);
  }
  // Flux out of a cell in the last sub-step (m^2/s, positive out): the flow a fixed cell feeds.
  double lastOutflow(int cell) const { return -flux_[static_cast<std::size_t>(cell)]; }

 private:
  void exchange();
  std::vector<double> flux_;
  mutable std::vector<double> row_sum_;  // stableStep's scratch, sized with the cells
  mutable std::size_t limiting_ = 0;
  double needed_ = 0.0;  // dt over the stable sub-step, as a double: it may exceed any integer
  double boundary_inflow_ = 0.0;
};

}  // namespace crackle::fluid
