// The constants of Theorem 11 (Section 10): gamma from theta_bound and the input-angle bound.
// These are reporting and set-up constants, computed in double; the predicates that use them
// take the bound as an exact rational (see Anisotropic_voronoi_traits_2).
#ifndef CGAL_ANISOTROPIC_VORONOI_2_TERMINATION_H
#define CGAL_ANISOTROPIC_VORONOI_2_TERMINATION_H

#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/// The largest angle bound Theorem 11 allows: arcsin(1/(2 sqrt 2)) ~ 20.7048 degrees.
inline double max_angle_bound_degrees() {
  return std::asin(1.0 / (2.0 * std::sqrt(2.0))) * 180.0 / M_PI;
}

/*!
 * The real root gamma > 1 of gamma^8 + 2 gamma^4 sqrt(gamma^2+1) sin(theta) - gamma^4 - 1 = 0
 * (Theorem 11). Throws Error when theta is outside [0, max_angle_bound_degrees()).
 * The left side is increasing in gamma on [1, 2] and changes sign there, so bisection is exact
 * to double precision.
 */
inline double gamma_from_angle_bound(double theta_degrees) {
  if (!(theta_degrees >= 0) || !(theta_degrees < max_angle_bound_degrees()))
    throw Error("angle bound " + std::to_string(theta_degrees) +
                " degrees is unreachable: Theorem 11 needs 0 <= theta < " +
                std::to_string(max_angle_bound_degrees()));
  const double s = std::sin(theta_degrees * M_PI / 180.0);
  auto F = [s](double g) {
    const double g4 = g * g * g * g;
    return g4 * g4 + 2 * g4 * std::sqrt(g * g + 1) * s - g4 - 1;
  };
  double lo = 1.0, hi = 2.0; // F(1) = 2 sqrt2 s - 1 < 0, F(2) > 0
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (F(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The smallest input angle Theorem 11 accepts between adjoining segments: 2 arcsin(gamma^2/2).
inline double input_angle_bound_degrees(double gamma) {
  return 2.0 * std::asin(gamma * gamma / 2.0) * 180.0 / M_PI;
}

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
