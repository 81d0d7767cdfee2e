// Metrics in double, and the intersection of two of them: where sites are chosen (frontal
// seeds) and where a site's metric in the diagram looks ahead along its element (the
// refinement traits). Choices of points and shapes only: every predicate stays exact.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_METRIC_INTERSECTION_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_METRIC_INTERSECTION_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

typedef std::array<double, 3> Sym; // m11, m12, m22

// An exact metric's entries, rounded to doubles.
template <class Metric>
Sym to_sym(const Metric& M) {
  return {{CGAL::to_double(M.m11()), CGAL::to_double(M.m12()), CGAL::to_double(M.m22())}};
}

inline double squared_length(const Sym& M, double x, double y) {
  return M[0] * x * x + 2 * M[1] * x * y + M[2] * y * y;
}

// A positive definite metric (a field answers NaN where it has none).
inline bool is_metric(const Sym& M) {
  return std::isfinite(M[0]) && std::isfinite(M[1]) && std::isfinite(M[2]) && M[0] > 0 &&
         M[0] * M[2] - M[1] * M[1] > 0;
}

// A symmetric matrix's eigen-decomposition: the angle of the eigenvector of its larger
// eigenvalue, and the eigenvalues mean +- radius.
struct Eigen_2 {
  double angle, mean, radius;
};
inline Eigen_2 eigen(const Sym& M) {
  return {0.5 * std::atan2(2 * M[1], M[0] - M[2]), (M[0] + M[2]) / 2,
          std::hypot((M[0] - M[2]) / 2, M[1])};
}

// The intersection of two metrics: the largest whose unit ball lies in both of theirs, by
// simultaneous reduction: with A = L L^T (Cholesky), C = L^-1 B L^-T = U diag(mu) U^T, the
// intersection is L U diag(max(1, mu)) U^T L^T: A or B itself when one contains the other.
// A symmetric eigenproblem stays accurate when A and B are (nearly) proportional, where the
// eigenvectors of B - l A are not determined.
inline Sym intersection(const Sym& A, const Sym& B) {
  const double l11 = std::sqrt(A[0]), l21 = A[1] / l11, l22 = std::sqrt(A[2] - l21 * l21);
  // C = L^-1 B L^-T, with L^-1 = [[1/l11, 0], [-l21/(l11 l22), 1/l22]]
  const double i11 = 1 / l11, i21 = -l21 / (l11 * l22), i22 = 1 / l22;
  const double c11 = i11 * i11 * B[0], c12 = i11 * (i21 * B[0] + i22 * B[1]),
               c22 = i21 * i21 * B[0] + 2 * i21 * i22 * B[1] + i22 * i22 * B[2];
  const Eigen_2 e = eigen(Sym{{c11, c12, c22}});
  const double co = std::cos(e.angle), si = std::sin(e.angle), mean = e.mean, radius = e.radius;
  // When one ball holds the other (up to rounding), the smaller ball's metric, as it is.
  const double tolerance = 1e-9;
  if (mean + radius <= 1 + tolerance) return A;
  if (mean - radius >= 1 - tolerance) return B;
  const double mu[2] = {mean + radius, (std::max)(1.0, mean - radius)};
  // K = L U, U's columns (co, si) and (-si, co); the result is K diag(mu) K^T.
  const double k[2][2] = {{l11 * co, -l11 * si}, {l21 * co + l22 * si, -l21 * si + l22 * co}};
  const Sym r{{mu[0] * k[0][0] * k[0][0] + mu[1] * k[0][1] * k[0][1],
               mu[0] * k[0][0] * k[1][0] + mu[1] * k[0][1] * k[1][1],
               mu[0] * k[1][0] * k[1][0] + mu[1] * k[1][1] * k[1][1]}};
  return is_metric(r) ? r : A[0] + A[2] >= B[0] + B[2] ? A : B;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
