// Metric tensors and anisotropic distances (Section 2 of Labelle & Shewchuk).
#ifndef CGAL_ANISOTROPIC_METRIC_2_H
#define CGAL_ANISOTROPIC_METRIC_2_H

#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {

namespace Anisotropic_Voronoi_2 {
namespace internal {

/// u^T M v for M given by its entries m11, m12, m22, in any number type: the formula of
/// Anisotropic_metric_2::inner_product, for the interval filters of the predicates.
template <class NT>
NT metric_inner(const NT& m11, const NT& m12, const NT& m22, const NT& ux, const NT& uy, const NT& vx,
                const NT& vy) {
  return m11 * ux * vx + m12 * (ux * vy + uy * vx) + m22 * uy * vy;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A symmetric positive definite 2x2 metric tensor M = [[m11, m12], [m12, m22]] with exact
 * entries of the kernel's field type. Lengths as seen by its owner p are
 * d_p(a,b)^2 = (a-b)^T M (a-b). Construction checks positive definiteness exactly and throws
 * Anisotropic_Voronoi_2::Invalid_metric_error otherwise.
 */
template <class K>
class Anisotropic_metric_2 {
public:
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef typename K::Vector_2 Vector_2;

  /// The identity metric (the Euclidean distance).
  Anisotropic_metric_2() : m11_(1), m12_(0), m22_(1) {}

  /// Exact entries; `what` names the item in the error message.
  Anisotropic_metric_2(const FT& m11, const FT& m12, const FT& m22,
                       const std::string& what = "metric")
    : m11_(m11), m12_(m12), m22_(m22) {
    if (!is_positive_definite()) {
      std::ostringstream os;
      os << what << " is not positive definite (m11=" << CGAL::to_double(m11_)
         << ", m12=" << CGAL::to_double(m12_) << ", m22=" << CGAL::to_double(m22_) << ")";
      throw Anisotropic_Voronoi_2::Invalid_metric_error(os.str());
    }
  }

  /// Doubles converted exactly; non-finite entries and m12 != m21 are rejected.
  static Anisotropic_metric_2 from_doubles(double m11, double m12, double m21, double m22,
                                           const std::string& what = "metric") {
    if (!std::isfinite(m11) || !std::isfinite(m12) || !std::isfinite(m21) ||
        !std::isfinite(m22))
      throw Anisotropic_Voronoi_2::Invalid_metric_error(what + " has a non-finite entry");
    if (m12 != m21)
      throw Anisotropic_Voronoi_2::Invalid_metric_error(what + " is not symmetric");
    return Anisotropic_metric_2(FT(m11), FT(m12), FT(m22), what);
  }
  static Anisotropic_metric_2 from_doubles(double m11, double m12, double m22,
                                           const std::string& what = "metric") {
    return from_doubles(m11, m12, m12, m22, what);
  }

  const FT& m11() const { return m11_; }
  const FT& m12() const { return m12_; }
  const FT& m22() const { return m22_; }
  FT determinant() const { return m11_ * m22_ - m12_ * m12_; }

  /// u^T M v.
  FT inner_product(const Vector_2& u, const Vector_2& v) const {
    return Anisotropic_Voronoi_2::internal::metric_inner(m11_, m12_, m22_, u.x(), u.y(), v.x(), v.y());
  }
  FT squared_length(const Vector_2& u) const { return inner_product(u, u); }
  /// d(a,b)^2 = (a-b)^T M (a-b).
  FT squared_distance(const Point_2& a, const Point_2& b) const { return squared_length(a - b); }

  /// Is s*this - t*other positive semidefinite (Loewner order, exact)?
  bool is_psd_combination(const FT& s, const Anisotropic_metric_2& other, const FT& t) const {
    FT a = s * m11_ - t * other.m11_, b = s * m12_ - t * other.m12_, c = s * m22_ - t * other.m22_;
    return a >= 0 && c >= 0 && a * c - b * b >= 0;
  }

  friend bool operator==(const Anisotropic_metric_2& a, const Anisotropic_metric_2& b) {
    return a.m11_ == b.m11_ && a.m12_ == b.m12_ && a.m22_ == b.m22_;
  }
  friend bool operator!=(const Anisotropic_metric_2& a, const Anisotropic_metric_2& b) {
    return !(a == b);
  }

private:
  // m11 > 0 and det > 0: in intervals, which decide for all but nearly singular metrics
  // (a site file or a mesh has thousands), else exactly.
  bool is_positive_definite() const {
    {
      typedef Interval_nt<> I;
      using Anisotropic_Voronoi_2::internal::to_interval;
      const I a(to_interval(m11_)), b(to_interval(m12_)), c(to_interval(m22_));
      if (a.inf() > 0 && (a * c - CGAL::square(b)).inf() > 0) return true;
    }
    return m11_ > 0 && m11_ * m22_ - m12_ * m12_ > 0;
  }

  FT m11_, m12_, m22_;
};

/// A site of an anisotropic Voronoi diagram: a point and the metric it measures with.
template <class K>
struct Anisotropic_site_2 {
  typedef typename K::Point_2 Point_2;
  typedef Anisotropic_metric_2<K> Metric;
  Point_2 point;
  Metric metric;
  Anisotropic_site_2() = default;
  Anisotropic_site_2(const Point_2& p, const Metric& m) : point(p), metric(m) {}
  /// d_v(q)^2, the squared distance from the site to q as the site measures it.
  typename K::FT squared_distance(const Point_2& q) const {
    return metric.squared_distance(point, q);
  }
};

/*!
 * Exact test tau(p,q) <= gamma, given gamma^2 (a rational). Since
 * ||F_q F_p^{-1}||_2 <= gamma iff gamma^2 M_p - M_q is positive semidefinite, this needs no
 * square root: both gamma^2 M_p - M_q and gamma^2 M_q - M_p must be PSD.
 */
template <class K>
bool relative_distortion_at_most(const Anisotropic_metric_2<K>& Mp,
                                 const Anisotropic_metric_2<K>& Mq,
                                 const typename K::FT& gamma_squared) {
  typedef typename K::FT FT;
  return Mp.is_psd_combination(gamma_squared, Mq, FT(1)) &&
         Mq.is_psd_combination(gamma_squared, Mp, FT(1));
}

/*!
 * tau(p,q) in double, for reporting only. With lambda the generalized eigenvalues of
 * (M_q, M_p), tau = max(sqrt(lambda_max), 1/sqrt(lambda_min)).
 */
template <class K>
double relative_distortion(const Anisotropic_metric_2<K>& Mp, const Anisotropic_metric_2<K>& Mq) {
  const double a = CGAL::to_double(Mp.m11()), b = CGAL::to_double(Mp.m12()),
               c = CGAL::to_double(Mp.m22());
  const double e = CGAL::to_double(Mq.m11()), f = CGAL::to_double(Mq.m12()),
               g = CGAL::to_double(Mq.m22());
  // det(Mq - l Mp) = 0: (a c - b^2) l^2 - (a g + c e - 2 b f) l + (e g - f^2) = 0
  const double A = a * c - b * b, B = -(a * g + c * e - 2 * b * f), C = e * g - f * f;
  const double disc = std::max(0.0, B * B - 4 * A * C);
  const double lmax = (-B + std::sqrt(disc)) / (2 * A);
  const double lmin = C / (A * lmax);
  return std::max(std::sqrt(lmax), 1.0 / std::sqrt(lmin));
}

} // namespace CGAL

#endif
