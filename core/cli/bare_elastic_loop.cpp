#include "bare_elastic_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crackle::cli {

BareElasticLoop::BareElasticLoop(const MeshData& mesh, double E, double nu, double density, double damping, double size)
    : X_(mesh.x), Y_(mesh.y), xi_(damping) {
  const size_t nn = X_.size(), nt = mesh.triangles.size();
  for (auto* v : {&ux_, &uy_, &vx_, &vy_, &fx_, &fy_, &inv_mass_}) v->assign(nn, 0.0);
  lambda_ = E * nu / ((1 + nu) * (1 - 2 * nu));
  mu_ = E / (2 * (1 + nu));
  damp_ = damping * std::sqrt(E * density);
  c_p_ = std::sqrt((lambda_ + 2 * mu_) / density);
  std::vector<double> mass(nn, 0.0);
  for (size_t t = 0; t < nt; ++t) {
    const auto& v = mesh.triangles[t];
    tri_.push_back({v[0], v[1], v[2]});
    const double a = X_[v[1]] - X_[v[0]], b = X_[v[2]] - X_[v[0]];
    const double c = Y_[v[1]] - Y_[v[0]], d = Y_[v[2]] - Y_[v[0]];
    const double det = a * d - b * c;
    grad_.push_back({d / det, -c / det, -b / det, a / det});
    area_.push_back(0.5 * det);
    double lmax = 0;
    for (int k = 0; k < 3; ++k)
      lmax = std::max(lmax, std::hypot(X_[v[(k + 1) % 3]] - X_[v[k]], Y_[v[(k + 1) % 3]] - Y_[v[k]]));
    h_.push_back(det / lmax);
    for (Index n : v) mass[n] += density * 0.5 * det / 3.0;
  }
  for (size_t i = 0; i < nn; ++i) {
    inv_mass_[i] = 1.0 / mass[i];
    vx_[i] = 0.01 * std::sin(3.1 * X_[i] / size) * std::cos(2.3 * Y_[i] / size);
    vy_[i] = 0.01 * std::cos(1.7 * X_[i] / size) * std::sin(2.9 * Y_[i] / size);
  }
}

double BareElasticLoop::stableTimeStep() const {
  return *std::min_element(h_.begin(), h_.end()) * (std::sqrt(1 + xi_ * xi_) - xi_) / c_p_;
}

void BareElasticLoop::run(long steps, double dt) {
  const size_t nt = tri_.size(), nn = X_.size();
  for (long s = 0; s < steps; ++s) {
    for (size_t t = 0; t < nt; ++t) {
      const auto& n = tri_[t];
      const auto& G = grad_[t];
      const double du1x = ux_[n[1]] - ux_[n[0]], du2x = ux_[n[2]] - ux_[n[0]];
      const double du1y = uy_[n[1]] - uy_[n[0]], du2y = uy_[n[2]] - uy_[n[0]];
      const double H00 = du1x * G[0] + du2x * G[1], H01 = du1x * G[2] + du2x * G[3];
      const double H10 = du1y * G[0] + du2y * G[1], H11 = du1y * G[2] + du2y * G[3];
      const double Jm1 = H00 + H11 + H00 * H11 - H01 * H10, J = 1 + Jm1, iJ = 1 / J;
      const double lnJ = std::log1p(Jm1);
      const double t00 = mu_ * (2 * H00 + H00 * H00 + H01 * H01) + lambda_ * lnJ;
      const double t11 = mu_ * (2 * H11 + H10 * H10 + H11 * H11) + lambda_ * lnJ;
      const double t01 = mu_ * (H01 + H10 + H00 * H10 + H01 * H11);
      const double F00 = 1 + H00, F01 = H01, F10 = H10, F11 = 1 + H11;
      const double dv1x = vx_[n[1]] - vx_[n[0]], dv2x = vx_[n[2]] - vx_[n[0]];
      const double dv1y = vy_[n[1]] - vy_[n[0]], dv2y = vy_[n[2]] - vy_[n[0]];
      const double Fd00 = dv1x * G[0] + dv2x * G[1], Fd01 = dv1x * G[2] + dv2x * G[3];
      const double Fd10 = dv1y * G[0] + dv2y * G[1], Fd11 = dv1y * G[2] + dv2y * G[3];
      const double eta = 2 * damp_ * h_[t] * iJ;
      const double sxx = t00 * iJ + eta * (Fd00 * F11 - Fd01 * F10);
      const double syy = t11 * iJ + eta * (-Fd10 * F01 + Fd11 * F00);
      const double sxy = t01 * iJ + 0.5 * eta * ((-Fd00 * F01 + Fd01 * F00) + (Fd10 * F11 - Fd11 * F10));
      const double A0 = area_[t];
      const double a1x = A0 * (F11 * G[0] - F10 * G[2]), a1y = A0 * (-F01 * G[0] + F00 * G[2]);
      const double a2x = A0 * (F11 * G[1] - F10 * G[3]), a2y = A0 * (-F01 * G[1] + F00 * G[3]);
      const double f1x = -(sxx * a1x + sxy * a1y), f1y = -(sxy * a1x + syy * a1y);
      const double f2x = -(sxx * a2x + sxy * a2y), f2y = -(sxy * a2x + syy * a2y);
      fx_[n[1]] += f1x;
      fy_[n[1]] += f1y;
      fx_[n[2]] += f2x;
      fy_[n[2]] += f2y;
      fx_[n[0]] -= f1x + f2x;
      fy_[n[0]] -= f1y + f2y;
    }
    for (size_t i = 0; i < nn; ++i) {
      vx_[i] += dt * inv_mass_[i] * fx_[i];
      vy_[i] += dt * inv_mass_[i] * fy_[i];
      fx_[i] = fy_[i] = 0.0;
      ux_[i] += dt * vx_[i];
      uy_[i] += dt * vy_[i];
    }
  }
}

}  // namespace crackle::cli
