#include "whisker_model/magnet_field.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Stop once the arithmetic-geometric mean has converged to this relative level; the
// convergence is quadratic, so the result is then accurate to rounding.
constexpr double kCelAgmTolerance = 1e-10;

}  // namespace

double Cel(double kc, double p, double c, double s) {
  // Non-finite input would never satisfy the convergence test.
  if (!(std::isfinite(kc) && std::isfinite(p) && std::isfinite(c) && std::isfinite(s))) {
    throw std::invalid_argument(std::string(__func__) + ": non-finite argument");
  }
  if (kc == 0.0) {
    throw std::invalid_argument(std::string(__func__) + ": kc == 0, the integral diverges");
  }
  double k = std::abs(kc);
  if (p > 0.0) {
    p = std::sqrt(p);
    s /= p;
  } else {
    // Principal value for p <= 0: Bulirsch's substitution maps it onto an integral
    // with a positive parameter (f = kc^2 - p > 0 and g = 1 - p >= 1 here).
    const double kc2 = k * k;
    const double g = 1.0 - p;
    const double f = kc2 - p;
    const double q = (1.0 - kc2) * (s - c * p);
    p = std::sqrt(f / g);
    c = (c - s) / g;
    s = -q / (g * g * p) + c * p;
  }
  // Gauss/Landen iteration: 'mean' and 'k' run through the arithmetic-geometric mean of
  // 1 and |kc| (doubled at each step), 'mean_times_k' is their product; c, s and p are
  // transformed along with them.
  double mean = 1.0;
  double mean_times_k = k;
  while (true) {
    const double c_previous = c;
    c += s / p;
    const double g = mean_times_k / p;
    s = 2.0 * (s + c_previous * g);
    p += g;
    const double mean_previous = mean;
    mean += k;
    if (std::abs(mean_previous - k) <= kCelAgmTolerance * mean_previous) break;
    k = 2.0 * std::sqrt(mean_times_k);
    mean_times_k = k * mean;
  }
  return 0.5 * kPi * (s + c * mean) / (mean * (mean + p));
}

Eigen::Vector3d CylinderFieldT(const CylinderMagnet& magnet, const Eigen::Vector3d& r_magnet_m) {
  const double radius_m = 0.5 * magnet.diameter_m;
  const double half_height_m = 0.5 * magnet.height_m;
  if (!(radius_m > 0.0 && half_height_m > 0.0)) {
    throw std::invalid_argument(std::string(__func__) + ": magnet size must be positive");
  }
  const double rho_m = std::hypot(r_magnet_m.x(), r_magnet_m.y());
  if (rho_m <= radius_m && std::abs(r_magnet_m.z()) <= half_height_m) {
    throw std::invalid_argument(std::string(__func__) +
                                ": observer inside or on the surface of the magnet");
  }

  // Lengths in units of the radius (magpylib does the same): the formulas see ratios only.
  const double rho = rho_m / radius_m;
  const double z = r_magnet_m.z() / radius_m;
  const double b = half_height_m / radius_m;

  const double zeta_plus = z + b;
  const double zeta_minus = z - b;
  const double rho_sum = 1.0 + rho;
  const double rho_diff = 1.0 - rho;
  const double d_plus = std::sqrt(zeta_plus * zeta_plus + rho_sum * rho_sum);
  const double d_minus = std::sqrt(zeta_minus * zeta_minus + rho_sum * rho_sum);
  const double kc_plus = std::sqrt(zeta_plus * zeta_plus + rho_diff * rho_diff) / d_plus;
  const double kc_minus = std::sqrt(zeta_minus * zeta_minus + rho_diff * rho_diff) / d_minus;
  const double gamma = rho_diff / rho_sum;
  const double gamma2 = gamma * gamma;

  const double j_over_pi = magnet.polarization_T / kPi;
  const double b_rho_T =
      j_over_pi * (Cel(kc_plus, 1.0, 1.0, -1.0) / d_plus - Cel(kc_minus, 1.0, 1.0, -1.0) / d_minus);
  const double b_z_T = j_over_pi / rho_sum *
                       (zeta_plus / d_plus * Cel(kc_plus, gamma2, 1.0, gamma) -
                        zeta_minus / d_minus * Cel(kc_minus, gamma2, 1.0, gamma));

  // B_rho vanishes linearly on the axis, so B_rho * x / rho stays regular; exactly on
  // the axis the direction is undefined and the radial part is zero.
  if (rho_m == 0.0) return Eigen::Vector3d(0.0, 0.0, b_z_T);
  return Eigen::Vector3d(b_rho_T * r_magnet_m.x() / rho_m, b_rho_T * r_magnet_m.y() / rho_m, b_z_T);
}

Eigen::Vector3d DipoleFieldT(const CylinderMagnet& magnet, const Eigen::Vector3d& r_magnet_m) {
  const double distance_m = r_magnet_m.norm();
  if (!(distance_m > 0.0)) {
    throw std::invalid_argument(std::string(__func__) + ": observer at the dipole");
  }
  const double volume_m3 = 0.25 * kPi * magnet.diameter_m * magnet.diameter_m * magnet.height_m;
  const Eigen::Vector3d r_hat = r_magnet_m / distance_m;
  const double scale_T =
      magnet.polarization_T * volume_m3 / (4.0 * kPi * distance_m * distance_m * distance_m);
  return scale_T * (3.0 * r_hat.z() * r_hat - Eigen::Vector3d::UnitZ());
}

}  // namespace wb
