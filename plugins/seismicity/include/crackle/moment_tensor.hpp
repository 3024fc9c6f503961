#pragma once
// Seismic source of a broken crack element (docs/seismograms.md): the 2-D moment tensor per
// metre of thickness from the displacement jump [u] across a crack of length L and normal n,
//   M_ij = L (lambda [u].n delta_ij + mu (n_i [u]_j + n_j [u]_i)),   i, j in {x, y, z},
// with [u]_z = n_z = 0 (plane strain: M_zz = L lambda [u].n), its ISO/DC/CLVD decomposition,
// the scalar moment over an out-of-plane extent W, Mw, and the stress drop.
#include "crackle/catalog.hpp"

namespace crackle::seismicity {

struct MomentTensor {
  double xx = 0, yy = 0, xy = 0, zz = 0;  // N m per metre of thickness (N)
};

MomentTensor momentTensor(double length, double lambda, double mu, double nx, double ny, double jump_x, double jump_y);

// Vavrycuk (2001, 2015): M_ISO = tr M / 3; of the deviatoric eigenvalues, eps = -m_|min| / |m_|max||,
// M_CLVD = 2 eps |m_|max||, M_DC = (1 - 2 |eps|) |m_|max||; fractions over
// |M_ISO| + |M_CLVD| + M_DC, so |iso| + |clvd| + dc = 1 (iso, clvd signed: + opening).
struct SourceParts {
  double iso = 0, dc = 0, clvd = 0;
  double eigen[3] = {0, 0, 0};  // descending
};
SourceParts decompose(const MomentTensor& m);

// Scalar moment of the tensor times the out-of-plane extent (N m): sqrt(sum M_ij^2 / 2)
// (Silver and Jordan 1982), mu A |[u]| for a pure double couple.
double scalarMoment(const MomentTensor& m_per_metre, double width);
// Hanks and Kanamori (1979), IASPEI: Mw = 2/3 log10 M0 - 6.07, M0 in N m.
double momentMagnitude(double m0_Nm);
// The out-of-plane extent of a circular source of diameter L with the same area: pi L / 4.
double circularSourceWidth(double length);
// Stress drop of a 2-D (plane-strain) crack of length L under a uniform drop, whose mean jump
// is |[u]| (Sneddon): 4 mu |[u]| / (pi (1 - nu) L).
double stressDrop2D(double jump, double length, double mu, double nu);

// Fills e.m_xx..m_zz, m0, mw, iso, dc, clvd from a tensor per metre and the extent W.
void setSource(Event& e, const MomentTensor& m, double width);

// The source class the decomposition says: "I" (dc <= 0.1: tensile), "II" (dc >= 0.9: shear),
// else "I-II"; compared in summary.json with the crack law's own mode.
FailureMode sourceMode(double dc);

}  // namespace crackle::seismicity
