// The geometry Voronoi refinement (Section 9) needs, gathered in one traits class: the metric
// field, exact encroachment and orientation predicates, and the constructions of new sites.
#ifndef CGAL_ANISOTROPIC_REFINEMENT_TRAITS_2_H
#define CGAL_ANISOTROPIC_REFINEMENT_TRAITS_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Loose_anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/metric_intersection.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include <boost/optional.hpp>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `AnisotropicRefinementTraits_2`
 *
 * `MetricField` is a model of `AnisotropicMetricField_2`; `Backend` chooses the arrangement
 * traits of the loose diagram the mesher refines. With `determinant_normalized` (the default,
 * Section 9's variant) the diagram is defined by M' = (det M)^(-1/2) M while M judges sizes and
 * angles (see diagram_metric() for its rounding). With `look_ahead` > 0 (the default 0.8) and a
 * size bound, a site's metric in the diagram is first intersected with itself turned as M
 * turns a little way along the site's element (see diagram_metric(p, M, R)).
 */
template <class MetricField,
          class Backend_ = Anisotropic_Voronoi_2::Bisector_conic_backend<typename MetricField::Kernel>>
class Anisotropic_refinement_traits_2 : public Anisotropic_voronoi_traits_2<typename MetricField::Kernel> {
public:
  typedef typename MetricField::Kernel Kernel;
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_2 Point_2;
  typedef Anisotropic_metric_2<Kernel> Metric_2;
  typedef Anisotropic_site_2<Kernel> Site_2;
  typedef MetricField Metric_field;
  typedef Backend_ Backend;
  typedef Loose_anisotropic_voronoi_diagram_2<Kernel, Backend> Diagram;

  explicit Anisotropic_refinement_traits_2(const MetricField& field, bool determinant_normalized = true,
                                           double look_ahead = 0.8)
    : field_(field), normalized_(determinant_normalized), look_ahead_(look_ahead) {}

  const MetricField& metric_field() const { return field_; }
  bool determinant_normalized() const { return normalized_; }
  double look_ahead() const { return look_ahead_; }

  /// M(p): judges sizes and angles.
  Metric_2 size_metric(const Point_2& p) const { return field_(p); }

  /*!
   * The metric that a site measures with in the diagram, given M at the site: M'(p) or M(p),
   * with each entry rounded to 20 significant bits (more if that would break positive
   * definiteness). The diagram only needs each site's metric to be fixed; short entries keep
   * the bisector polynomials small, which is what the exact curve analyses pay for. The
   * criteria judge triangles with M itself, exactly.
   */
  Metric_2 diagram_metric(const Metric_2& M) const {
    const double c = normalized_ ? 1.0 / std::sqrt(CGAL::to_double(M.determinant())) : 1.0;
    for (int bits = 20; bits < 53; bits += 11) {
      const double a = round(c * CGAL::to_double(M.m11()), bits), b = round(c * CGAL::to_double(M.m12()), bits),
                   d = round(c * CGAL::to_double(M.m22()), bits);
      if (a > 0 && FT(a) * FT(d) > FT(b) * FT(b)) return Metric_2(FT(a), FT(b), FT(d));
    }
    return normalized_ ? Metric_2(FT(c) * M.m11(), FT(c) * M.m12(), FT(c) * M.m22()) : M;
  }

  /*!
   * The metric a site at p measures with in the diagram when triangles must have circumradius
   * at most R in M (R = 0: no size bound), given M = M(p): diagram_metric() of the intersection
   * of M with M turned as the field turns at the two points `look_ahead` R unit lengths away
   * along M's long axis, where p's triangles reach farthest. Where the field turns within an
   * element, a triangle must fit the metrics at all its corners and its centroid; a site shaped
   * by M(p) alone gives triangles that the others reject, and refinement pays for them many
   * times over. Only the turn is taken from the field there, not its sizes: where M shrinks or
   * stretches along the axis the size bound already refines, and intersecting with those
   * metrics themselves would make the sites' cells needlessly small (twice the triangles on a
   * background mesh of the tests). The intersection is then brought back towards M until it is
   * at most twice as fine as M in any direction (below). Computed in double and converted
   * exactly (the diagram needs only a fixed positive definite metric per site); M itself where
   * the field throws or does not turn (a constant field, `linear`), or without a size bound or
   * look-ahead.
   */
  Metric_2 diagram_metric(const Point_2& p, const Metric_2& M, double R) const {
    namespace I = Anisotropic_Voronoi_2::internal;
    if (!(look_ahead_ > 0) || !(R > 0)) return diagram_metric(M);
    const I::Sym A = I::to_sym(M);
    // The unit eigenvector of A's smaller eigenvalue, scaled to look_ahead R in A.
    const I::Eigen_2 a = I::eigen(A);
    const double phi = a.angle, reach = look_ahead_ * R / std::sqrt(a.mean - a.radius);
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), dx = -std::sin(phi) * reach,
                 dy = std::cos(phi) * reach;
    I::Sym D = A;
    for (double side : {-1.0, 1.0}) {
      if (!std::isfinite(x + side * dx) || !std::isfinite(y + side * dy)) continue;
      try {
        const I::Sym B = I::to_sym(field_(Point_2(x + side * dx, y + side * dy)));
        const I::Eigen_2 b = I::eigen(B);
        if (!(b.mean + b.radius > 1.2 * (b.mean - b.radius))) continue; // (nearly) round: no axis to follow
        // A turned by the angle from its axes to B's: Q A Q^T, Q = [[c, -s], [s, c]].
        const double t = b.angle - phi, c = std::cos(t), s = std::sin(t);
        D = I::intersection(D, I::Sym{{c * c * A[0] - 2 * c * s * A[1] + s * s * A[2],
                                       c * s * (A[0] - A[2]) + (c * c - s * s) * A[1],
                                       s * s * A[0] + 2 * c * s * A[1] + c * c * A[2]}});
      } catch (const Anisotropic_Voronoi_2::Error&) {} // no metric there, or outside the field
    }
    // At most twice as fine as M in any direction: D := A + s (D - A), which keeps D >= A,
    // with s such that the largest eigenvalue of A^-1 D is 4 (the eigenvalues are the roots
    // of det(D - l A) = det A l^2 - t l + det D). A site keeps its metric for
    // good, and the sites that later crowd around it (small spacing, little look-ahead)
    // measure with M itself; much finer than theirs, its cell and theirs agree on no good
    // triangle and refinement piles sites up around it (polar1 on the cube-cylinder, where the
    // intersection is 9 times finer across: 61,757 triangles down to 0.12 degrees, 16,121
    // meeting both bounds with this).
    const double detA = A[0] * A[2] - A[1] * A[1], t = A[0] * D[2] + A[2] * D[0] - 2 * A[1] * D[1];
    const double lmax = (t + std::sqrt((std::max)(0.0, t * t - 4 * detA * (D[0] * D[2] - D[1] * D[1])))) / (2 * detA);
    const double finest = 4; // (twice as fine in lengths: the form's eigenvalue squares it)
    if (lmax > finest)
      for (int k = 0; k < 3; ++k) D[k] = A[k] + (finest - 1) / (lmax - 1) * (D[k] - A[k]);
    if (D == A || !I::is_metric(D) || !(FT(D[0]) * FT(D[2]) > FT(D[1]) * FT(D[1]))) return diagram_metric(M);
    return diagram_metric(Metric_2(FT(D[0]), FT(D[1]), FT(D[2])));
  }

  /// A site as intervals around x, y, m11, m12, m22: what the filters of the predicates use.
  typedef std::array<Interval_nt<false>, 5> Site_approximation;

  struct Approximate_site_2 {
    Site_approximation operator()(const Site_2& s) const {
      using Anisotropic_Voronoi_2::internal::to_interval;
      return {{to_interval(s.point.x()), to_interval(s.point.y()), to_interval(s.metric.m11()),
               to_interval(s.metric.m12()), to_interval(s.metric.m22())}};
    }
  };

  /*!
   * Does site w encroach upon the segment ab between sites a and b (Section 9): is some point p
   * of ab strictly closer to w than to both a and b? Along p(t) = a + t(b-a),
   * d_a^2 = t^2 La and d_b^2 = (1-t)^2 Lb, so a owns [0, tz] and b owns [tz, 1] with
   * tz = rho/(1+rho), rho = sqrt(Lb/La); on each part d_w^2 - d_owner^2 is a quadratic in t.
   * Its minimum is at an end or at its vertex, and its sign at tz is that of P + Q rho: all
   * exact, with one comparison of squares for the square root, and decided with intervals
   * first (every answer the filter gives is certain; the rest go to the exact path).
   */
  /// A site as an array x, y, m11, m12, m22 of exact numbers or intervals.
  template <class NT>
  using Site_array = std::array<NT, 5>;

  static Site_array<FT> exact_site(const Site_2& s) {
    return {{s.point.x(), s.point.y(), s.metric.m11(), s.metric.m12(), s.metric.m22()}};
  }

  /// Along p(t) = a + t (b - a): g_a = d_w^2 - d_a^2 and g_b = d_w^2 - d_b^2 as coefficients
  /// {A, B, C} of A t^2 + B t + C, with La = d_a(b)^2 and Lb = d_b(a)^2 (d_a^2 = t^2 La,
  /// d_b^2 = (1-t)^2 Lb).
  template <class NT>
  struct Distance_differences {
    std::array<NT, 3> ga, gb;
    NT La, Lb;
  };
  template <class NT>
  static Distance_differences<NT> distance_differences(const Site_array<NT>& w, const Site_array<NT>& a,
                                                       const Site_array<NT>& b) {
    auto inner = [](const Site_array<NT>& m, const NT& ux, const NT& uy, const NT& vx, const NT& vy) {
      return Anisotropic_Voronoi_2::internal::metric_inner(m[2], m[3], m[4], ux, uy, vx, vy);
    };
    const NT Dx = b[0] - a[0], Dy = b[1] - a[1], ax = a[0] - w[0], ay = a[1] - w[1];
    const NT La = inner(a, Dx, Dy, Dx, Dy), Lb = inner(b, Dx, Dy, Dx, Dy);
    const NT Lw = inner(w, Dx, Dy, Dx, Dy), beta = inner(w, Dx, Dy, ax, ay), gamma = inner(w, ax, ay, ax, ay);
    return {{{Lw - La, 2 * beta, gamma}}, {{Lw - Lb, 2 * beta + 2 * Lb, gamma - Lb}}, La, Lb};
  }

  struct Is_encroached_2 {
    bool operator()(const Site_2& w, const Site_2& a, const Site_2& b) const {
      const Approximate_site_2 approx;
      return (*this)(w, a, b, approx(w), approx(a), approx(b));
    }
    /// The same, given the sites' interval approximations (a mesher keeps them).
    bool operator()(const Site_2& w, const Site_2& a, const Site_2& b, const Site_approximation& wi,
                    const Site_approximation& ai, const Site_approximation& bi) const {
      { // Interval filter: every comparison it cannot decide throws, and the exact path decides.
        Protect_FPU_rounding<true> upward;
        try {
          return encroaches(wi, ai, bi);
        } catch (Uncertain_conversion_exception&) {}
      }
      return encroaches(exact_site(w), exact_site(a), exact_site(b));
    }

  private:

    template <class NT>
    static bool encroaches(const std::array<NT, 5>& w, const std::array<NT, 5>& a, const std::array<NT, 5>& b) {
      const Distance_differences<NT> g = distance_differences(w, a, b);
      const NT R = g.Lb / g.La; // rho^2
      // g_a on [0, tz] and g_b on [tz, 1]
      if (sign_at_tz(g.ga, R) == NEGATIVE) return true; // g_a(tz) = g_b(tz)
      return dips_below_zero(g.ga, g.La, g.Lb, true) || dips_below_zero(g.gb, g.La, g.Lb, false);
    }
    // q(tz) (1+rho)^2 = (A+B+C) R + C + (B+2C) rho.
    template <class NT>
    static Sign sign_at_tz(const std::array<NT, 3>& q, const NT& R) {
      const NT P = (q[0] + q[1] + q[2]) * R + q[2], Q = q[1] + 2 * q[2];
      const Sign sp = CGAL::sign(P), sq = CGAL::sign(Q);
      if (sq == ZERO || sp == sq) return sp;
      if (sp == ZERO) return sq;
      const Sign s = CGAL::sign(P * P - Q * Q * R); // |P| vs |Q| rho
      return sp * s;
    }
    // Is the vertex t* of a convex q inside (0, tz) (first part) or (tz, 1), with q(t*) < 0?
    template <class NT>
    static bool dips_below_zero(const std::array<NT, 3>& q, const NT& La, const NT& Lb, bool first) {
      if (q[0] <= 0) return false; // concave or linear: the minimum is at an end
      const NT t = -q[1] / (2 * q[0]);
      if (!(t > 0 && t < 1)) return false;
      // t < tz  <=>  t sqrt(La) < (1-t) sqrt(Lb)  <=>  t^2 La < (1-t)^2 Lb (both sides >= 0)
      const Comparison_result c = CGAL::compare(t * t * La, (1 - t) * (1 - t) * Lb);
      if (first ? c != SMALLER : c != LARGER) return false;
      return (q[0] * t + q[1]) * t + q[2] < 0;
    }
  };

  /*!
   * The parameter of the point splitting a subsegment [ta, tb] of an input segment (parameter
   * 0 at its first end, 1 at its second), given the sites a and b at its ends: the anisotropic
   * midpoint d_a = d_b (Section 9) rounded to the dyadic grid of step at most (tb-ta)/1024 and
   * kept at least one step from either end. The split point A + t (B - A) then lies exactly on
   * the input segment, and its coordinates do not grow with the depth of splitting.
   */
  struct Construct_split_parameter_2 {
    FT operator()(const Site_2& a, const Site_2& b, const FT& ta, const FT& tb) const {
      const auto D = b.point - a.point;
      const double rho = std::sqrt(CGAL::to_double(b.metric.squared_length(D)) /
                                   CGAL::to_double(a.metric.squared_length(D)));
      return round_parameter(CGAL::to_double(ta) + CGAL::to_double(tb - ta) * rho / (1 + rho), ta, tb);
    }
  };

  /*!
   * Section 9 wants a split point z of the subsegment between sites a and b in the cell of a
   * site c that encroaches upon it, as close to the midpoint as possible. On the subsegment, the
   * points strictly closer to c than to both a and b (d_c(z) < d_a(z), d_c(z) < d_b(z)) form
   * that part of Vor(c) wherever a and b are the nearest other sites: on a subsegment that no
   * site of the diagram encroaches upon, for a vetoed violator c (the cell it would have), and
   * in general for the union over the encroaching sites c, which is the part of ab outside the
   * closed cells of a and b.
   *
   * The subsegment is [ta, tb] along the input segment AB, its points A + t (B - A). Returns
   * t0 if its point lies in that set for some c in `cs`; otherwise a parameter near the point of
   * the set nearest t0: the pieces of the set are found in floating point (two quadratics per
   * c, in the parameter u = (t - ta)/(tb - ta)), the nearest end moved inside its piece by an
   * eighth of the piece (at most 1/4096 of the subsegment), rounded to a dyadic grid four times
   * finer than that, and checked exactly; the centre of a piece is the next candidate. None when
   * no candidate checks (the set is empty, or thinner than doubles see).
   */
  struct Construct_split_parameter_in_cells_2 {
    boost::optional<FT> operator()(const std::vector<const Site_2*>& cs, const Site_2& a, const Site_2& b,
                                   const Point_2& A, const Point_2& B, const FT& ta, const FT& tb,
                                   const FT& t0) const {
      auto in_cells = [&](const FT& t) {
        if (!(ta < t && t < tb)) return false;
        const Point_2 z(A.x() + t * (B.x() - A.x()), A.y() + t * (B.y() - A.y()));
        const FT da = a.metric.squared_length(z - a.point), db = b.metric.squared_length(z - b.point);
        for (const Site_2* c : cs) {
          const FT dc = c->metric.squared_length(z - c->point);
          if (dc < da && dc < db) return true;
        }
        return false;
      };
      if (in_cells(t0)) return t0;
      const double width = CGAL::to_double(tb - ta), u0 = CGAL::to_double(t0 - ta) / width;
      std::vector<std::pair<double, FT>> candidates; // (distance in u from u0, parameter)
      auto candidate = [&](double u, double delta) {
        const int k = -static_cast<int>(std::floor(std::log2(delta * width / 4)));
        const double t = CGAL::to_double(ta) + u * width;
        candidates.emplace_back(std::abs(u - u0), FT(std::ldexp(std::round(std::ldexp(t, k)), -k)));
      };
      for (const Site_2* c : cs)
        for (const Piece& p : cell_pieces(*c, a, b)) {
          const double delta = (std::min)((p.second - p.first) / 8, 1.0 / 4096);
          if (!(delta > 0)) continue;
          candidate((std::min)((std::max)(u0, p.first + delta), p.second - delta), delta);
          candidate(0.5 * (p.first + p.second), delta);
        }
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const std::pair<double, FT>& x, const std::pair<double, FT>& y) { return x.first < y.first; });
      for (const auto& c : candidates)
        if (in_cells(c.second)) return c.second;
      return boost::none;
    }

  private:
    typedef std::pair<double, double> Piece;

    // {u in (0,1) : d_c < d_a and d_c < d_b at a + u (b - a)}: where g_a < 0 and g_b < 0, with
    // the exact coefficients rounded to doubles.
    static std::vector<Piece> cell_pieces(const Site_2& c, const Site_2& a, const Site_2& b) {
      const Distance_differences<FT> g = distance_differences(exact_site(c), exact_site(a), exact_site(b));
      auto negative = [](const std::array<FT, 3>& q) {
        return negative_part(CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2]));
      };
      return intersection(negative(g.ga), negative(g.gb));
    }

    // {u in (0,1) : A u^2 + B u + C < 0}.
    static std::vector<Piece> negative_part(double A, double B, double C) {
      std::vector<Piece> r;
      auto add = [&r](double l, double h) {
        l = (std::max)(l, 0.0), h = (std::min)(h, 1.0);
        if (l < h) r.emplace_back(l, h);
      };
      if (A == 0) {
        if (B > 0) add(0, -C / B);
        else if (B < 0) add(-C / B, 1);
        else if (C < 0) add(0, 1);
        return r;
      }
      const double disc = B * B - 4 * A * C;
      if (!(disc > 0)) {
        if (A < 0) add(0, 1);
        return r;
      }
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      const double r1 = (std::min)(q / A, C / q), r2 = (std::max)(q / A, C / q);
      if (A > 0) add(r1, r2);
      else add(0, r1), add(r2, 1);
      return r;
    }

    static std::vector<Piece> intersection(const std::vector<Piece>& x, const std::vector<Piece>& y) {
      std::vector<Piece> r;
      for (const Piece& p : x)
        for (const Piece& q : y)
          if ((std::max)(p.first, q.first) < (std::min)(p.second, q.second))
            r.emplace_back((std::max)(p.first, q.first), (std::min)(p.second, q.second));
      return r;
    }
  };

  /*!
   * Concentric shells (as Ruppert's algorithm and Triangle use them around small input
   * angles): for a subsegment [ta, tb] with one end at the input vertex at parameter `t_apex`,
   * the parameter at a power-of-two distance from that vertex, as it measures (the whole input
   * segment has length `length` in its metric), nearest to the midpoint parameter `t`, rounded
   * as Construct_split_parameter_2 rounds. Subsegments that meet at the vertex then keep equal
   * lengths and stop encroaching upon each other.
   */
  struct Construct_shell_parameter_2 {
    FT operator()(const FT& t, const FT& t_apex, double length, const FT& ta, const FT& tb) const {
      const double from_apex = std::abs(CGAL::to_double(t - t_apex)) * length;
      const double shell = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(from_apex)))) / length;
      return round_parameter(CGAL::to_double(t_apex) + (t > t_apex ? shell : -shell), ta, tb);
    }
  };

  /*!
   * A rational point near an algebraic point given by an interval box: the insertion point for
   * a Voronoi vertex. The centre of the box is rounded to the dyadic grid of step at most
   * `scale`/1024 (`scale` > 0: the distance to the vertex's owners, so the point moves by a
   * thousandth of the triangle's size at most), or taken as it is with `scale` = 0. The mesher
   * checks that the point lies in a cell of the vertex's owners before inserting it, and falls
   * back to `scale` = 0 when the coarse point does not.
   */
  struct Round_point_2 {
    Point_2 operator()(const std::array<Interval_nt<>, 2>& box, double scale) const {
      const double x = 0.5 * box[0].inf() + 0.5 * box[0].sup(), y = 0.5 * box[1].inf() + 0.5 * box[1].sup();
      if (!(scale > 0)) return Point_2(FT(x), FT(y));
      const int k = 10 - static_cast<int>(std::floor(std::log2(scale)));
      return Point_2(FT(std::ldexp(std::round(std::ldexp(x, k)), -k)), FT(std::ldexp(std::round(std::ldexp(y, k)), -k)));
    }
  };

  /*!
   * A point of a Voronoi vertex's box near the vertex of sites u, v, w that it holds. A backend
   * certifies the box but need not make it tight: on a steep arc a narrow x gives a wide y, and
   * the box's centre may then lie in a fourth site's cell. Newton's iteration in doubles on
   * d_u^2 - d_v^2 = d_u^2 - d_w^2 = 0 from the box's centre gives the point, returned as a
   * degenerate box for Round_point_2; the box itself when the iteration ends outside it. The
   * mesher still checks the rounded point exactly.
   */
  struct Approximate_voronoi_vertex_2 {
    typedef std::array<Interval_nt<>, 2> Box;
    Box operator()(const Box& box, const Site_2& u, const Site_2& v, const Site_2& w) const {
      const Quadric q[3] = {quadric(u), quadric(v), quadric(w)};
      double x = 0.5 * box[0].inf() + 0.5 * box[0].sup(), y = 0.5 * box[1].inf() + 0.5 * box[1].sup();
      for (int k = 0; k < 20; ++k) {
        double g[3][2];
        const double f0 = q[0].at(x, y, g[0]), f1 = f0 - q[1].at(x, y, g[1]), f2 = f0 - q[2].at(x, y, g[2]);
        const double j11 = g[0][0] - g[1][0], j12 = g[0][1] - g[1][1], j21 = g[0][0] - g[2][0],
                     j22 = g[0][1] - g[2][1], det = 2 * (j11 * j22 - j12 * j21);
        if (!(det != 0) || !std::isfinite(det)) return box;
        const double sx = (f1 * j22 - f2 * j12) / det, sy = (j11 * f2 - j21 * f1) / det;
        x -= sx, y -= sy;
        if (std::abs(sx) + std::abs(sy) <= 1e-15 * (std::abs(x) + std::abs(y))) break;
      }
      if (!box[0].do_overlap(x) || !box[1].do_overlap(y)) return box; // (also when not finite)
      return {{Interval_nt<>(x), Interval_nt<>(y)}};
    }

  private:
    struct Quadric { // d^2(p) = a X^2 + 2b XY + c Y^2 with (X, Y) = p - (x, y)
      double x, y, a, b, c;
      // d^2 at (px, py), and half its gradient in g
      double at(double px, double py, double* g) const {
        const double X = px - x, Y = py - y;
        g[0] = a * X + b * Y, g[1] = b * X + c * Y;
        return X * g[0] + Y * g[1];
      }
    };
    static Quadric quadric(const Site_2& s) {
      return {CGAL::to_double(s.point.x()), CGAL::to_double(s.point.y()), CGAL::to_double(s.metric.m11()),
              CGAL::to_double(s.metric.m12()), CGAL::to_double(s.metric.m22())};
    }
  };

  Approximate_site_2 approximate_site_2_object() const { return {}; }
  Approximate_voronoi_vertex_2 approximate_voronoi_vertex_2_object() const { return {}; }
  Is_encroached_2 is_encroached_2_object() const { return {}; }
  Construct_split_parameter_2 construct_split_parameter_2_object() const { return {}; }
  Construct_split_parameter_in_cells_2 construct_split_parameter_in_cells_2_object() const { return {}; }
  Construct_shell_parameter_2 construct_shell_parameter_2_object() const { return {}; }
  Round_point_2 round_point_2_object() const { return {}; }

private:
  // t rounded to the dyadic grid of step at most (tb-ta)/1024, at least one step inside.
  static FT round_parameter(double t, const FT& ta, const FT& tb) {
    const int k = 10 - static_cast<int>(std::floor(std::log2(CGAL::to_double(tb - ta))));
    const FT step(std::ldexp(1.0, -k));
    const FT r(std::ldexp(std::round(std::ldexp(t, k)), -k));
    return (std::min)((std::max)(r, ta + step), tb - step);
  }

  static double round(double v, int bits) {
    int e;
    const double m = std::frexp(v, &e); // v = m 2^e, 1/2 <= |m| < 1
    return std::ldexp(std::round(std::ldexp(m, bits)), e - bits);
  }

  MetricField field_;
  bool normalized_;
  double look_ahead_;
};

} // namespace CGAL

#endif
