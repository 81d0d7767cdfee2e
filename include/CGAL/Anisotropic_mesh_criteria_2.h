// Quality and size criteria of anisotropic triangles (Sections 6 and 9), in the style of
// CGAL's Delaunay_mesh_criteria_2 and Delaunay_mesh_size_criteria_2 -- decided exactly.
#ifndef CGAL_ANISOTROPIC_MESH_CRITERIA_2_H
#define CGAL_ANISOTROPIC_MESH_CRITERIA_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/termination.h>
#include <CGAL/Mesh_2/Face_badness.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A triangle t is bad when, as measured by any of the metrics sampled in t (the mesher samples
 * the metric at the three vertices and at the centroid), it is inverted, has an angle below
 * theta_bound, or has a circumradius above the size bound. The angle bound is given in degrees
 * and stored as an exact squared sine (the double nearest sin^2(theta), converted exactly), so no
 * trigonometry is done on the triangle; the size bound is stored as an exact squared radius.
 * Both tests are exact in the rationals.
 */
template <class K>
class Anisotropic_mesh_criteria_2 {
public:
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef std::array<Point_2, 3> Triangle;

  /// Reported and used for ordering only: the smallest squared sine of an angle and the largest
  /// ratio circumradius / size bound over the sampled metrics, in double.
  struct Quality {
    double squared_sine = 1;
    double size_ratio = 0;
  };

  /*!
   * `angle_degrees` in [0, 20.7048] (Theorem 11's limit arcsin(1/(2 sqrt 2))) and
   * `max_radius` > 0, or 0 for no size bound. Throws Anisotropic_Voronoi_2::Error otherwise.
   */
  explicit Anisotropic_mesh_criteria_2(double angle_degrees = 20, double max_radius = 0)
    : angle_(angle_degrees), radius_(max_radius) {
    Anisotropic_Voronoi_2::gamma_from_angle_bound(angle_degrees); // throws when unreachable
    if (!(max_radius >= 0) || !std::isfinite(max_radius))
      throw Anisotropic_Voronoi_2::Error("size bound " + std::to_string(max_radius) +
                                         " must be a positive number (or 0 for none)");
    const double s = std::sin(angle_degrees * M_PI / 180.0);
    sine2_ = FT(s * s);
    radius2_ = FT(max_radius) * FT(max_radius);
  }

  double angle_bound_degrees() const { return angle_; }
  const FT& squared_sine_bound() const { return sine2_; }
  bool has_size_bound() const { return radius_ > 0; }
  double size_bound() const { return radius_; }
  const FT& squared_radius_bound() const { return radius2_; }

  class Is_bad {
  public:
    explicit Is_bad(const Anisotropic_mesh_criteria_2& c) : c_(c) {}

    /// Badness of t as measured by each metric of `samples`; IMPERATIVELY_BAD when inverted.
    Mesh_2::Face_badness operator()(const Triangle& t, const std::vector<Metric_2>& samples,
                                    Quality& q) const {
      q = quality(t, samples);
      if (typename K::Orientation_2()(t[0], t[1], t[2]) != LEFT_TURN) return Mesh_2::IMPERATIVELY_BAD;
      typename Anisotropic_voronoi_traits_2<K>::Has_angle_below_2 below;
      for (const Metric_2& M : samples)
        if (below(M, t[0], t[1], t[2], c_.sine2_) || (c_.has_size_bound() && too_large(M, t)))
          return Mesh_2::BAD;
      return Mesh_2::NOT_BAD;
    }

  private:
    // R_M^2 = L_ab L_bc L_ca / (4 det(M) cross^2) > R^2, with squared M-lengths L and the
    // Euclidean cross product of two edges (an affine map by F, M = F^T F, scales areas by
    // sqrt(det M)).
    bool too_large(const Metric_2& M, const Triangle& t) const {
      const FT cross = (t[1].x() - t[0].x()) * (t[2].y() - t[0].y()) -
                       (t[1].y() - t[0].y()) * (t[2].x() - t[0].x());
      const FT l = M.squared_distance(t[0], t[1]) * M.squared_distance(t[1], t[2]) *
                   M.squared_distance(t[2], t[0]);
      return l > c_.radius2_ * 4 * M.determinant() * cross * cross;
    }

    Quality quality(const Triangle& t, const std::vector<Metric_2>& samples) const {
      Quality q;
      for (const Metric_2& M : samples) {
        q.squared_sine = (std::min)(q.squared_sine, min_squared_sine(M, t));
        if (c_.has_size_bound()) q.size_ratio = (std::max)(q.size_ratio, radius(M, t) / c_.radius_);
      }
      return q;
    }

    const Anisotropic_mesh_criteria_2& c_;
  };

  Is_bad is_bad_object() const { return Is_bad(*this); }

  /// The smallest angle of t in degrees as measured by M (for reports; double).
  static double min_angle_degrees(const Metric_2& M, const Triangle& t) {
    return std::asin(std::sqrt((std::min)(1.0, min_squared_sine(M, t)))) * 180.0 / M_PI;
  }

  /// The circumradius of t as measured by M (for reports; double).
  static double radius(const Metric_2& M, const Triangle& t) {
    const double l = std::sqrt(CGAL::to_double(M.squared_distance(t[0], t[1]))) *
                     std::sqrt(CGAL::to_double(M.squared_distance(t[1], t[2]))) *
                     std::sqrt(CGAL::to_double(M.squared_distance(t[2], t[0])));
    const double cross = CGAL::to_double((t[1].x() - t[0].x()) * (t[2].y() - t[0].y()) -
                                         (t[1].y() - t[0].y()) * (t[2].x() - t[0].x()));
    return l / (2 * std::sqrt(CGAL::to_double(M.determinant())) * std::abs(cross));
  }

private:
  // sin^2 of the smallest angle, in double: det(M) cross^2 / (|u|^2 |v|^2) at each vertex.
  static double min_squared_sine(const Metric_2& M, const Triangle& t) {
    double r = 1;
    for (int i = 0; i < 3; ++i) {
      const auto u = t[(i + 1) % 3] - t[i], v = t[(i + 2) % 3] - t[i];
      const double cross = CGAL::to_double(u.x() * v.y() - u.y() * v.x());
      const double s = CGAL::to_double(M.determinant()) * cross * cross /
                       (CGAL::to_double(M.squared_length(u)) * CGAL::to_double(M.squared_length(v)));
      if (CGAL::to_double(M.inner_product(u, v)) > 0) r = (std::min)(r, s); // acute angles only
    }
    return r;
  }

  double angle_, radius_;
  FT sine2_, radius2_;
};

} // namespace CGAL

#endif
