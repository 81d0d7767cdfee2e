// Quality and size criteria of anisotropic triangles (Sections 6 and 9), in the style of
// CGAL's Delaunay_mesh_criteria_2 and Delaunay_mesh_size_criteria_2 -- decided exactly.
#ifndef CGAL_ANISOTROPIC_MESH_CRITERIA_2_H
#define CGAL_ANISOTROPIC_MESH_CRITERIA_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/termination.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>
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
 * Both tests are exact in the rationals, filtered by intervals.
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
    sine2_interval_ = CGAL::to_interval(sine2_);
    radius2_interval_ = CGAL::to_interval(radius2_);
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
    /// Decided with intervals first, exactly when they cannot decide.
    Mesh_2::Face_badness operator()(const Triangle& t, const std::vector<Metric_2>& samples,
                                    Quality& q) const {
      const Approximation a = approximate(t, samples);
      q = quality(a);
      {
        Protect_FPU_rounding<true> upward;
        try {
          return judge(a.points, a.metrics, c_.sine2_interval_, c_.has_size_bound() ? &c_.radius2_interval_ : nullptr);
        } catch (Uncertain_conversion_exception&) {}
      }
      std::vector<std::array<FT, 3>> m;
      for (const Metric_2& M : samples) m.push_back({{M.m11(), M.m12(), M.m22()}});
      const std::array<std::array<FT, 2>, 3> p{{{{t[0].x(), t[0].y()}}, {{t[1].x(), t[1].y()}}, {{t[2].x(), t[2].y()}}}};
      return judge(p, m, c_.sine2_, c_.has_size_bound() ? &c_.radius2_ : nullptr);
    }

  private:
    // t and the metrics as intervals around their entries: the filter's input, and (their
    // lower ends) the doubles of the quality report.
    struct Approximation {
      std::array<std::array<Interval_nt<false>, 2>, 3> points;
      std::vector<std::array<Interval_nt<false>, 3>> metrics;
    };
    static Approximation approximate(const Triangle& t, const std::vector<Metric_2>& samples) {
      Approximation a;
      using Anisotropic_Voronoi_2::internal::to_interval;
      for (int i = 0; i < 3; ++i) a.points[i] = {{to_interval(t[i].x()), to_interval(t[i].y())}};
      for (const Metric_2& M : samples)
        a.metrics.push_back({{to_interval(M.m11()), to_interval(M.m12()), to_interval(M.m22())}});
      return a;
    }

    Quality quality(const Approximation& a) const {
      Quality q;
      const std::array<std::array<double, 2>, 3> p{{{{a.points[0][0].inf(), a.points[0][1].inf()}},
                                                    {{a.points[1][0].inf(), a.points[1][1].inf()}},
                                                    {{a.points[2][0].inf(), a.points[2][1].inf()}}}};
      for (const auto& m : a.metrics) {
        const std::array<double, 3> M{{m[0].inf(), m[1].inf(), m[2].inf()}};
        q.squared_sine = (std::min)(q.squared_sine, min_squared_sine(M, p));
        if (c_.has_size_bound()) q.size_ratio = (std::max)(q.size_ratio, radius(M, p) / c_.radius_);
      }
      return q;
    }

    const Anisotropic_mesh_criteria_2& c_;
  };

  Is_bad is_bad_object() const { return Is_bad(*this); }

  /// The smallest angle of t in degrees as measured by M (for reports; double).
  static double min_angle_degrees(const Metric_2& M, const Triangle& t) {
    return std::asin(std::sqrt((std::min)(1.0, min_squared_sine(to_double(M), to_double(t))))) * 180.0 / M_PI;
  }

  /// The circumradius of t as measured by M (for reports; double).
  static double radius(const Metric_2& M, const Triangle& t) { return radius(to_double(M), to_double(t)); }

private:
  typedef std::array<double, 3> Double_metric;
  typedef std::array<std::array<double, 2>, 3> Double_triangle;

  static Double_metric to_double(const Metric_2& M) {
    return {{CGAL::to_double(M.m11()), CGAL::to_double(M.m12()), CGAL::to_double(M.m22())}};
  }
  static Double_triangle to_double(const Triangle& t) {
    Double_triangle r;
    for (int i = 0; i < 3; ++i) r[i] = {{CGAL::to_double(t[i].x()), CGAL::to_double(t[i].y())}};
    return r;
  }

  template <class NT>
  static NT inner(const std::array<NT, 3>& M, const NT& ux, const NT& uy, const NT& vx, const NT& vy) {
    return Anisotropic_Voronoi_2::internal::metric_inner(M[0], M[1], M[2], ux, uy, vx, vy);
  }

  /*!
   * The test itself, in NT (intervals for the filter: a comparison they cannot decide throws;
   * FT exactly). Inverted or flat: imperatively bad. An angle below the bound at vertex i,
   * with u, v its edges: u^T M v > 0 (acute; the smallest angle is) and
   * det(M) cross^2 < sin^2(theta) |u|_M^2 |v|_M^2. Too large:
   * R_M^2 = L_ab L_bc L_ca / (4 det(M) cross^2) > R^2, with squared M-lengths L and the
   * Euclidean cross product of two edges (an affine map by F, M = F^T F, scales areas by
   * sqrt(det M)).
   */
  template <class NT>
  static Mesh_2::Face_badness judge(const std::array<std::array<NT, 2>, 3>& t,
                                    const std::vector<std::array<NT, 3>>& samples, const NT& sine2,
                                    const NT* radius2) {
    const NT cross = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]);
    if (!(cross > 0)) return Mesh_2::IMPERATIVELY_BAD;
    const NT cross2 = cross * cross;
    for (const auto& M : samples) {
      const NT det = M[0] * M[2] - M[1] * M[1];
      NT L[3]; // L[i]: squared M-length of the edge from vertex i to vertex i+1
      for (int i = 0; i < 3; ++i) {
        const NT dx = t[(i + 1) % 3][0] - t[i][0], dy = t[(i + 1) % 3][1] - t[i][1];
        L[i] = inner(M, dx, dy, dx, dy);
      }
      for (int i = 0; i < 3; ++i) {
        const NT ux = t[(i + 1) % 3][0] - t[i][0], uy = t[(i + 1) % 3][1] - t[i][1],
                 vx = t[(i + 2) % 3][0] - t[i][0], vy = t[(i + 2) % 3][1] - t[i][1];
        if (inner(M, ux, uy, vx, vy) > 0 && det * cross2 < sine2 * L[i] * L[(i + 2) % 3]) return Mesh_2::BAD;
      }
      if (radius2 && L[0] * L[1] * L[2] > *radius2 * 4 * det * cross2) return Mesh_2::BAD;
    }
    return Mesh_2::NOT_BAD;
  }

  // sin^2 of the smallest angle, in double: det(M) cross^2 / (|u|^2 |v|^2) at each vertex.
  static double min_squared_sine(const Double_metric& M, const Double_triangle& t) {
    double r = 1;
    const double det = M[0] * M[2] - M[1] * M[1];
    for (int i = 0; i < 3; ++i) {
      const double ux = t[(i + 1) % 3][0] - t[i][0], uy = t[(i + 1) % 3][1] - t[i][1],
                   vx = t[(i + 2) % 3][0] - t[i][0], vy = t[(i + 2) % 3][1] - t[i][1];
      const double cross = ux * vy - uy * vx;
      const double s = det * cross * cross / (inner(M, ux, uy, ux, uy) * inner(M, vx, vy, vx, vy));
      if (inner(M, ux, uy, vx, vy) > 0) r = (std::min)(r, s); // acute angles only
    }
    return r;
  }

  static double radius(const Double_metric& M, const Double_triangle& t) {
    double l = 1;
    for (int i = 0; i < 3; ++i) {
      const double dx = t[(i + 1) % 3][0] - t[i][0], dy = t[(i + 1) % 3][1] - t[i][1];
      l *= std::sqrt(inner(M, dx, dy, dx, dy));
    }
    const double cross = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]);
    return l / (2 * std::sqrt(M[0] * M[2] - M[1] * M[1]) * std::abs(cross));
  }

  double angle_, radius_;
  FT sine2_, radius2_;
  Interval_nt<false> sine2_interval_, radius2_interval_;
};

} // namespace CGAL

#endif
