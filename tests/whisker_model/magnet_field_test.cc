#include "whisker_model/magnet_field.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Complete elliptic integrals for the parameter m = k^2, via Cel.
double EllipticK(double m) { return Cel(std::sqrt(1.0 - m), 1.0, 1.0, 1.0); }
double EllipticE(double m) { return Cel(std::sqrt(1.0 - m), 1.0, 1.0, 1.0 - m); }

TEST(Cel, ReproducesCompleteEllipticIntegralsOfTheFirstAndSecondKind) {
  EXPECT_NEAR(EllipticK(0.0), kPi / 2, 1e-15);
  EXPECT_NEAR(EllipticE(0.0), kPi / 2, 1e-15);
  // Abramowitz & Stegun tables 17.1; the same digits from mpmath.ellipk/ellipe.
  EXPECT_NEAR(EllipticK(0.5), 1.854074677301372, 1e-14);
  EXPECT_NEAR(EllipticE(0.5), 1.350643881047675, 1e-14);
  EXPECT_NEAR(EllipticK(0.9), 2.578092113348173, 1e-14);
  EXPECT_NEAR(EllipticE(0.9), 1.104774732704073, 1e-14);
}

TEST(Cel, MatchesItsDefiningIntegralForGeneralArguments) {
  // The integrand depends on t through cos^2 and sin^2 only, so it is smooth, even and
  // pi-periodic, and the trapezoidal rule on [0, pi/2] converges exponentially.
  const auto integral = [](double kc, double p, double c, double s) {
    constexpr int kIntervals = 4000;
    const double h = 0.5 * kPi / kIntervals;
    double sum = 0.0;
    for (int i = 0; i <= kIntervals; ++i) {
      const double cos2 = std::cos(i * h) * std::cos(i * h);
      const double sin2 = 1.0 - cos2;
      const double weight = (i == 0 || i == kIntervals) ? 0.5 : 1.0;
      sum +=
          weight * (c * cos2 + s * sin2) / ((cos2 + p * sin2) * std::sqrt(cos2 + kc * kc * sin2));
    }
    return sum * h;
  };
  struct Args {
    double kc, p, c, s;
  };
  // p = gamma^2 and s = gamma as in the cylinder's B_z; p = 0 is the rim radius rho = R.
  for (const Args& a : std::vector<Args>{{0.3, 0.7, 1.2, -0.4},
                                         {0.9, 0.01, 1.0, 0.1},
                                         {0.05, 1.0, 1.0, -1.0},
                                         {0.6, 0.0, 1.0, 0.0}}) {
    const double expected = integral(a.kc, a.p, a.c, a.s);
    EXPECT_NEAR(Cel(a.kc, a.p, a.c, a.s), expected, 1e-9 * std::abs(expected))
        << "kc=" << a.kc << " p=" << a.p << " c=" << a.c << " s=" << a.s;
  }
}

TEST(Cel, EvaluatesThePrincipalValueForNegativeP) {
  // Complete elliptic integral of the third kind Pi(n, k) = cel(kc, 1 - n, 1, 1); for
  // n > 1 its principal value obeys Pi(n, k) = K(k) - Pi(k^2 / n, k) (Abramowitz &
  // Stegun 17.7, case n > 1, at phi = pi/2; checked against mpmath.ellippi).
  for (double m : {0.3, 0.5, 0.8}) {
    for (double n : {1.5, 2.0, 4.0}) {
      const double kc = std::sqrt(1.0 - m);
      const double expected = EllipticK(m) - Cel(kc, 1.0 - m / n, 1.0, 1.0);
      EXPECT_NEAR(Cel(kc, 1.0 - n, 1.0, 1.0), expected, 1e-12 * std::abs(expected))
          << "m=" << m << " n=" << n;
    }
  }
}

TEST(Cel, RejectsAVanishingComplementaryModulus) {
  EXPECT_THROW(Cel(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
}

TEST(CylinderField, EqualsTheClosedFormOnTheAxis) {
  const CylinderMagnet magnet;  // 2 x 2 mm, J = 1.35 T
  const double radius_m = 0.5 * magnet.diameter_m;
  const double half_height_m = 0.5 * magnet.height_m;
  for (double z_m : {1.01e-3, 2.5e-3, 6e-3, 20e-3, -1.5e-3, -4e-3}) {
    const double zeta_plus = z_m + half_height_m;
    const double zeta_minus = z_m - half_height_m;
    const double expected_T = 0.5 * magnet.polarization_T *
                              (zeta_plus / std::hypot(zeta_plus, radius_m) -
                               zeta_minus / std::hypot(zeta_minus, radius_m));
    const Eigen::Vector3d field_T = CylinderFieldT(magnet, Eigen::Vector3d(0.0, 0.0, z_m));
    EXPECT_NEAR(field_T.z(), expected_T, 1e-9 * std::abs(expected_T)) << "z=" << z_m;
    EXPECT_EQ(field_T.x(), 0.0);
    EXPECT_EQ(field_T.y(), 0.0);
    // Just off the axis the general formula must agree with the limit.
    const Eigen::Vector3d near_axis_T = CylinderFieldT(magnet, Eigen::Vector3d(1e-12, 0.0, z_m));
    EXPECT_NEAR(near_axis_T.z(), expected_T, 1e-9 * std::abs(expected_T)) << "z=" << z_m;
    EXPECT_LT(std::abs(near_axis_T.x()), 1e-6 * std::abs(expected_T)) << "z=" << z_m;
  }
}

TEST(CylinderField, MatchesDipoleTenDiametersAway) {
  const CylinderMagnet magnet;
  const double distance_m = 10.0 * magnet.diameter_m;
  for (const Eigen::Vector3d& direction :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0),
        Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(-1, 2, -3), Eigen::Vector3d(0.2, -1, 0.5)}) {
    const Eigen::Vector3d r_m = distance_m * direction.normalized();
    const Eigen::Vector3d cylinder_T = CylinderFieldT(magnet, r_m);
    const Eigen::Vector3d dipole_T = DipoleFieldT(magnet, r_m);
    EXPECT_NEAR(cylinder_T.norm(), dipole_T.norm(), 0.01 * dipole_T.norm())
        << direction.transpose();
    EXPECT_LT((cylinder_T - dipole_T).norm(), 0.01 * dipole_T.norm()) << direction.transpose();
  }
}

TEST(CylinderField, ReproducesTheMagpylibDocstringExample) {
  // magpylib field_BH_cylinder.py::magnet_cylinder_axial_Bfield: unit polarisation,
  // lengths in cylinder radii, z0 = [1, 2], r = [1, 2], z = [2, 3] ->
  // Br = [0.056, 0.041], Bz = [0.067, 0.018] (printed to 3 decimals).
  const double z0[] = {1.0, 2.0}, r[] = {1.0, 2.0}, z[] = {2.0, 3.0};
  const double br[] = {0.056, 0.041}, bz[] = {0.067, 0.018};
  for (int i = 0; i < 2; ++i) {
    const CylinderMagnet magnet{2.0, 2.0 * z0[i], 1.0};
    const Eigen::Vector3d field_T = CylinderFieldT(magnet, Eigen::Vector3d(r[i], 0.0, z[i]));
    EXPECT_NEAR(field_T.x(), br[i], 5e-4) << i;
    EXPECT_NEAR(field_T.y(), 0.0, 1e-15) << i;
    EXPECT_NEAR(field_T.z(), bz[i], 5e-4) << i;
  }
}

// Independent reference: an axially magnetised cylinder is equivalent to a surface
// current K = (J / mu0) phi_hat on its mantle, so by Biot-Savart
//   B(r) = J / (4 pi) * integral of phi_hat' x (r - r') / |r - r'|^3 R dphi' dz'.
// Trapezoidal rule in phi' (periodic: exponential convergence), Simpson in z'.
Eigen::Vector3d BiotSavartOfMantleCurrentT(const CylinderMagnet& magnet,
                                           const Eigen::Vector3d& r_m) {
  constexpr int kPhiSteps = 720;
  constexpr int kZIntervals = 2000;  // even, for Simpson
  const double radius_m = 0.5 * magnet.diameter_m;
  const double half_height_m = 0.5 * magnet.height_m;
  const double dphi = 2.0 * kPi / kPhiSteps;
  const double dz_m = 2.0 * half_height_m / kZIntervals;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int j = 0; j <= kZIntervals; ++j) {
    const double simpson_weight = (j == 0 || j == kZIntervals) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    const double z_source_m = -half_height_m + j * dz_m;
    for (int i = 0; i < kPhiSteps; ++i) {
      const double phi = i * dphi;
      const Eigen::Vector3d source_m(radius_m * std::cos(phi), radius_m * std::sin(phi),
                                     z_source_m);
      const Eigen::Vector3d phi_hat(-std::sin(phi), std::cos(phi), 0.0);
      const Eigen::Vector3d d_m = r_m - source_m;
      sum += simpson_weight * phi_hat.cross(d_m) / std::pow(d_m.norm(), 3);
    }
  }
  return magnet.polarization_T / (4.0 * kPi) * radius_m * dphi * (dz_m / 3.0) * sum;
}

TEST(CylinderField, MatchesBiotSavartOfTheEquivalentSurfaceCurrentNearTheMagnet) {
  const CylinderMagnet magnet;  // R = b = 1 mm
  for (const Eigen::Vector3d& r_m :
       {Eigen::Vector3d(0.0, 0.0, -3e-3),           // the sensor at rest (the 2 x 2 mm unit)
        Eigen::Vector3d(0.5e-3, 0.2e-3, 1.5e-3),    // 0.5 mm above the top face
        Eigen::Vector3d(1.5e-3, 0.0, 0.3e-3),       // 0.5 mm beside the mantle
        Eigen::Vector3d(-1.2e-3, 0.9e-3, -1.4e-3),  // diagonally off the lower rim
        Eigen::Vector3d(2e-3, -3e-3, 4e-3)}) {
    const Eigen::Vector3d expected_T = BiotSavartOfMantleCurrentT(magnet, r_m);
    const Eigen::Vector3d field_T = CylinderFieldT(magnet, r_m);
    // The quadrature is converged to ~1e-12 here; 1e-8 leaves room for other compilers.
    EXPECT_LT((field_T - expected_T).norm(), 1e-8 * expected_T.norm())
        << "r=" << r_m.transpose() << " got " << field_T.transpose() << " want "
        << expected_T.transpose();
  }
}

TEST(CylinderField, DependsOnLengthRatiosOnly) {
  // Scale invariance of the cylinder field [derby2010]: the 4 x 2 mm magnet at 3 mm gap
  // equals the 2 x 1 mm one at 1.5 mm.
  const CylinderMagnet small{2e-3, 1e-3, 1.35};
  const CylinderMagnet large{4e-3, 2e-3, 1.35};
  const Eigen::Vector3d r_small_m(0.4e-3, -0.3e-3, -2e-3);
  const Eigen::Vector3d small_T = CylinderFieldT(small, r_small_m);
  EXPECT_LT((CylinderFieldT(large, 2.0 * r_small_m) - small_T).norm(), 1e-12 * small_T.norm());
}

TEST(CylinderField, RejectsObserversInsideOrOnTheMagnet) {
  const CylinderMagnet magnet;  // R = b = 1 mm
  const std::vector<Eigen::Vector3d> inside_or_on_m = {
      Eigen::Vector3d(0.0, 0.0, 0.0),        // centre
      Eigen::Vector3d(0.5e-3, 0.0, 0.9e-3),  // inside
      Eigen::Vector3d(0.0, 0.3e-3, 1e-3),    // on the top face
      Eigen::Vector3d(1e-3, 0.0, 0.2e-3),    // on the mantle
      Eigen::Vector3d(0.0, -1e-3, -1e-3),    // on the lower rim edge
  };
  for (const Eigen::Vector3d& r_m : inside_or_on_m) {
    EXPECT_THROW(CylinderFieldT(magnet, r_m), std::invalid_argument) << r_m.transpose();
  }
}

TEST(DipoleField, HasTheTextbookAxialAndEquatorialValues) {
  const CylinderMagnet magnet;
  const double distance_m = 5e-3;
  const double volume_m3 = kPi / 4.0 * magnet.diameter_m * magnet.diameter_m * magnet.height_m;
  const double scale_T = magnet.polarization_T * volume_m3 / (4.0 * kPi * std::pow(distance_m, 3));
  const Eigen::Vector3d axial_T = DipoleFieldT(magnet, Eigen::Vector3d(0.0, 0.0, -distance_m));
  const Eigen::Vector3d equatorial_T = DipoleFieldT(magnet, Eigen::Vector3d(0.0, distance_m, 0.0));
  EXPECT_LT((axial_T - Eigen::Vector3d(0.0, 0.0, 2.0 * scale_T)).norm(), 1e-12 * scale_T);
  EXPECT_LT((equatorial_T - Eigen::Vector3d(0.0, 0.0, -scale_T)).norm(), 1e-12 * scale_T);
}

}  // namespace
}  // namespace wb
