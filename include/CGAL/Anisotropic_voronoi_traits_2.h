// Exact geometric predicates of anisotropic Voronoi diagrams at rational points
// (Sections 2, 5 and 6). Model of the concept AnisotropicVoronoiTraits_2.
#ifndef CGAL_ANISOTROPIC_VORONOI_TRAITS_2_H
#define CGAL_ANISOTROPIC_VORONOI_TRAITS_2_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/enum.h>

#include <array>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `AnisotropicVoronoiTraits_2`
 *
 * Exact predicates for sites with metrics. `K` must have an exact field number type
 * (the default kernel uses `CGAL::Gmpq`): every predicate is decided by the sign of a
 * polynomial in the input rationals, with no rounding and no square root.
 */
template <class K_ = Simple_cartesian<Gmpq>>
class Anisotropic_voronoi_traits_2 {
public:
  typedef K_ Kernel;
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_2 Point_2;
  typedef typename Kernel::Vector_2 Vector_2;
  typedef Anisotropic_metric_2<Kernel> Metric_2;
  typedef Anisotropic_site_2<Kernel> Site_2;

  /// Coefficients of a x^2 + b xy + c y^2 + d x + e y + f.
  typedef std::array<FT, 6> Conic_coefficients;

  /// Which of two sites is closer to p, each measuring with its own metric:
  /// SMALLER if d_u(p) < d_v(p), EQUAL on the bisector, LARGER otherwise.
  struct Compare_anisotropic_distance_2 {
    Comparison_result operator()(const Site_2& u, const Site_2& v, const Point_2& p) const {
      return CGAL::compare(u.squared_distance(p), v.squared_distance(p));
    }
  };

  /// The polynomial d_w(p)^2 = (p-w)^T M_w (p-w) of p: the paraboloid of w (Section 3).
  struct Construct_squared_distance_coefficients_2 {
    Conic_coefficients operator()(const Site_2& w) const {
      const Metric_2& M = w.metric;
      const FT &wx = w.point.x(), &wy = w.point.y();
      const FT a = M.m11(), b = M.m12(), d = M.m22();
      const FT gx = a * wx + b * wy, gy = b * wx + d * wy; // M w
      return {{a, 2 * b, d, -2 * gx, -2 * gy, gx * wx + gy * wy}};
    }
  };

  /// The bisector polynomial d_u(p)^2 - d_v(p)^2 (Proposition 2): a conic, or a line when
  /// M_u = M_v. Positive where v is closer. The difference of the two sites' paraboloids,
  /// which a caller that holds them (Construct_squared_distance_coefficients_2) can also take.
  struct Construct_bisector_coefficients_2 {
    Conic_coefficients operator()(const Site_2& u, const Site_2& v) const {
      return (*this)(Construct_squared_distance_coefficients_2()(u),
                     Construct_squared_distance_coefficients_2()(v));
    }
    Conic_coefficients operator()(const Conic_coefficients& du, const Conic_coefficients& dv) const {
      // (made in place: a default FT, then assigned, would be an allocation wasted per entry)
      return {{du[0] - dv[0], du[1] - dv[1], du[2] - dv[2], du[3] - dv[3], du[4] - dv[4],
               du[5] - dv[5]}};
    }
  };

  /// The linear forms whose positivity defines wedge(v,w) (Definition 2): positive integer
  /// multiples of (q-v)^T M_v (w-v) and (q-w)^T M_w (v-w), each as (a, b, c) with a x + b y + c.
  struct Construct_wedge_lines_2 {
    std::array<std::array<FT, 3>, 2> operator()(const Site_2& v, const Site_2& w) const {
      return {{line(v, w), line(w, v)}};
    }
  private:
    // (in integers, without a gcd per rational operation: a diagram's wedge report makes two
    // per Voronoi arc)
    static std::array<FT, 3> line(const Site_2& v, const Site_2& w) {
      using Anisotropic_Voronoi_2::internal::to_gmpq;
      const std::array<Gmpz, 3> l = Anisotropic_Voronoi_2::internal::scaled_wedge_form(
          to_gmpq(v.metric.m11()), to_gmpq(v.metric.m12()), to_gmpq(v.metric.m22()),
          to_gmpq(v.point.x()), to_gmpq(v.point.y()), to_gmpq(w.point.x()), to_gmpq(w.point.y()));
      return {{FT(Gmpq(l[0])), FT(Gmpq(l[1])), FT(Gmpq(l[2]))}};
    }
  };

  /// Is q strictly inside wedge(v,w)? (Definition 2; the wedge is open.)
  struct Has_on_wedge_2 {
    bool operator()(const Site_2& v, const Site_2& w, const Point_2& q) const {
      return v.metric.inner_product(q - v.point, w.point - v.point) > 0 &&
             w.metric.inner_product(q - w.point, v.point - w.point) > 0;
    }
  };

  /// Orientation of three points. It does not depend on the metric (det F > 0).
  struct Orientation_2 {
    Orientation operator()(const Point_2& a, const Point_2& b, const Point_2& c) const {
      return typename Kernel::Orientation_2()(a, b, c);
    }
  };

  /*!
   * Tests whether triangle abc has an angle below theta as measured by M, where the bound is
   * given as sin^2(theta) (a rational, theta <= 90 degrees). The smallest angle of a triangle is acute,
   * so it is enough to test the acute angles: at vertex a with u = b-a, v = c-a the angle is
   * acute iff u^T M v > 0, and sin^2 = det(M) (u x v)^2 / (|u|_M^2 |v|_M^2).
   * Degenerate triangles have an angle of 0, so the answer for them is always true.
   */
  struct Has_angle_below_2 {
    bool operator()(const Metric_2& M, const Point_2& a, const Point_2& b, const Point_2& c,
                    const FT& squared_sine_bound) const {
      const Point_2* p[3] = {&a, &b, &c};
      const FT det = M.determinant();
      for (int i = 0; i < 3; ++i) {
        const Vector_2 u = *p[(i + 1) % 3] - *p[i], v = *p[(i + 2) % 3] - *p[i];
        const FT dot = M.inner_product(u, v);
        if (dot <= 0) continue; // right or obtuse angle: not the smallest unless degenerate
        const FT cross = u.x() * v.y() - u.y() * v.x();
        if (det * cross * cross < squared_sine_bound * M.squared_length(u) * M.squared_length(v))
          return true;
      }
      // Collinear points: one angle is 180 degrees and the others are 0.
      return Orientation_2()(a, b, c) == COLLINEAR;
    }
  };

  /// Exact test tau(p,q) <= gamma given gamma^2 (see relative_distortion_at_most()).
  struct Relative_distortion_at_most_2 {
    bool operator()(const Metric_2& Mp, const Metric_2& Mq, const FT& gamma_squared) const {
      return relative_distortion_at_most(Mp, Mq, gamma_squared);
    }
  };

  /*!
   * The input-angle condition of Theorem 11 at apex o between segments oa and ob, measured by
   * M: angle >= 2 arcsin(g/2) with g = gamma^2, that is cos(angle) <= 1 - g^2/2 =: k. With
   * n = u^T M v and |u|^2|v|^2 = L this is n <= k sqrt(L), decided by squaring with signs.
   */
  struct Satisfies_input_angle_condition_2 {
    bool operator()(const Metric_2& M, const Point_2& o, const Point_2& a, const Point_2& b,
                    const FT& gamma_squared) const {
      const Vector_2 u = a - o, v = b - o;
      const FT n = M.inner_product(u, v), L = M.squared_length(u) * M.squared_length(v);
      const FT k = 1 - gamma_squared * gamma_squared / 2;
      if (n <= 0 && k >= 0) return true;
      if (n > 0 && k <= 0) return false;
      if (n <= 0) return n * n >= k * k * L; // both negative: |n| >= |k| sqrt(L)
      return n * n <= k * k * L;
    }
  };

  Compare_anisotropic_distance_2 compare_anisotropic_distance_2_object() const { return {}; }
  Construct_squared_distance_coefficients_2 construct_squared_distance_coefficients_2_object() const { return {}; }
  Construct_bisector_coefficients_2 construct_bisector_coefficients_2_object() const { return {}; }
  Construct_wedge_lines_2 construct_wedge_lines_2_object() const { return {}; }
  Has_on_wedge_2 has_on_wedge_2_object() const { return {}; }
  Orientation_2 orientation_2_object() const { return {}; }
  Has_angle_below_2 has_angle_below_2_object() const { return {}; }
  Relative_distortion_at_most_2 relative_distortion_at_most_2_object() const { return {}; }
  Satisfies_input_angle_condition_2 satisfies_input_angle_condition_2_object() const { return {}; }
};

} // namespace CGAL

#endif
