#pragma once

// Static magnetic field of the whisker magnet: exact axially magnetised cylinder and
// the point-dipole approximation ([magpylib: field_BH_dipole.py, field_BH_cylinder.py, special_cel.py]; [derby2010]).
//
// Magnet frame: origin at the magnet's centre, z along its magnetisation. All
// lengths in metres, polarisation and field in tesla; the field depends only on
// length ratios and is linear in the polarisation.

#include <Eigen/Core>

namespace wb {

// Bulirsch's generalised complete elliptic integral (Numerische Mathematik 13 (1969)
// 305-315; algorithm as in magpylib special_cel.py):
//
//   cel(kc, p, c, s) = integral over [0, pi/2] of
//       (c cos^2 t + s sin^2 t) / ((cos^2 t + p sin^2 t) sqrt(cos^2 t + kc^2 sin^2 t)) dt
//
// so K(k) = Cel(sqrt(1 - k^2), 1, 1, 1) and E(k) = Cel(sqrt(1 - k^2), 1, 1, 1 - k^2).
// 'kc' is the complementary modulus (only |kc| matters) and must be non-zero; 'p' may
// be negative (Cauchy principal value). Accurate to a few ulp: the iteration stops
// once its arithmetic-geometric mean agrees to 1e-10 and then converges quadratically.
// Throws std::invalid_argument for kc == 0 (the integral diverges unless s == 0).
double Cel(double kc, double p, double c, double s);

// Uniformly, axially magnetised cylinder. Defaults: the 2 x 2 mm N45 whisker magnet, polarisation
// inside the N45 remanence band of 1.32-1.37 T [n45-vendor].
struct CylinderMagnet {
  double diameter_m = 2e-3;
  double height_m = 2e-3;
  double polarization_T = 1.35;  // J = mu0 M along +z of the magnet frame; may be negative
};

// Exact B field (T) of 'magnet' at 'r_magnet_m', the observer in the magnet frame,
// after [derby2010], as in [magpylib: field_BH_cylinder.py].
// With R = D/2, b = H/2 and the observer at cylindrical (rho, phi, z):
//
//   zeta+- = z +- b,  D+- = sqrt(zeta+-^2 + (R + rho)^2),  gamma = (R - rho) / (R + rho)
//   kc+-   = sqrt((zeta+-^2 + (R - rho)^2) / (zeta+-^2 + (R + rho)^2))
//   B_rho  = J/pi [R/D+ cel(kc+, 1, 1, -1) - R/D- cel(kc-, 1, 1, -1)]
//   B_z    = J/pi R/(R + rho) [zeta+/D+ cel(kc+, gamma^2, 1, gamma)
//                              - zeta-/D- cel(kc-, gamma^2, 1, gamma)]
//
// The formulas are regular on the axis (there B_rho -> 0, B_z -> the closed form
// J/2 [zeta+/sqrt(zeta+^2 + R^2) - zeta-/sqrt(zeta-^2 + R^2)]). Only points strictly
// outside the closed cylinder are supported: inside, B would need the +J term, on the
// mantle B_z jumps and on the rim edge (rho = R, |z| = b, where kc = 0) B diverges.
// Throws std::invalid_argument for such points and for a non-positive size.
Eigen::Vector3d CylinderFieldT(const CylinderMagnet& magnet, const Eigen::Vector3d& r_magnet_m);

// Point-dipole approximation with moment m = J V / mu0 along +z [magpylib: field_BH_dipole.py]:
//   B = J V / (4 pi) [3 (z_hat . r_hat) r_hat - z_hat] / |r|^3,   V = pi D^2 H / 4.
// 30-40 % off at 1-1.5 magnet diameters, within ~2 % for D = H at 1.5 D (against the
// exact cylinder field, our evaluation). Throws std::invalid_argument at the centre.
Eigen::Vector3d DipoleFieldT(const CylinderMagnet& magnet, const Eigen::Vector3d& r_magnet_m);

}  // namespace wb
