// Arrangement backend on Arr_algebraic_segment_traits_2<CORE::BigInt>.
// Model of the concept AnisotropicVoronoiBackend_2.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_ALGEBRAIC_SEGMENT_BACKEND_H
#define CGAL_ANISOTROPIC_VORONOI_2_ALGEBRAIC_SEGMENT_BACKEND_H

#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/CORE_BigInt.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Arr_algebraic_segment_traits_2.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Iso_rectangle_2.h>

#include <boost/variant.hpp>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `AnisotropicVoronoiBackend_2`
 *
 * Backend on `Arr_algebraic_segment_traits_2<CORE::BigInt>`.
 * Curves are integer polynomials analysed by CGAL's algebraic curve kernel; every point is an
 * exact algebraic point. Bisectors are split into x-monotone pieces, cut at the box sides,
 * and only the pieces inside the box are kept.
 */
template <class K>
class Algebraic_segment_backend {
public:
  typedef Arr_algebraic_segment_traits_2<CORE::BigInt> Arr_traits;
  typedef typename Arr_traits::Point_2 Point_2;
  typedef typename Arr_traits::X_monotone_curve_2 X_monotone_curve_2;
  typedef typename Arr_traits::Curve_2 Curve_2;
  typedef typename Arr_traits::Polynomial_2 Polynomial_2;
  typedef typename Arr_traits::Algebraic_real_1 Algebraic_real_1;
  typedef typename Arr_traits::Bound Bound;
  typedef typename K::FT FT;
  typedef typename K::Iso_rectangle_2 Box_2;
  /// a x^2 + b xy + c y^2 + d x + e y + f with rational coefficients.
  typedef std::array<FT, 6> Conic_coefficients;
  /// The same with integer coefficients.
  typedef internal::Integer_conic_coefficients Integer_coefficients;
  typedef boost::variant<X_monotone_curve_2, Point_2> Curve_or_point;

  static const char* name() { return "algebraic"; }
  static constexpr bool any_rounding_mode = false; // (not established for CGAL's algebraic kernel)

  const Arr_traits& arr_traits() const { return traits_; }

  /// The primitive integer polynomial of a conic, as the algebraic kernel wants it.
  static Polynomial_2 polynomial(const Conic_coefficients& c) {
    return polynomial(internal::primitive_integer_coefficients(c));
  }
  static Polynomial_2 polynomial(const Integer_coefficients& c) {
    const Integer_coefficients z = internal::primitive(c);
    std::array<CORE::BigInt, 6> n;
    for (int i = 0; i < 6; ++i) mpz_set(n[i].get_mp(), z[i].mpz());
    typedef typename Polynomial_2::NT Polynomial_1;
    // outer variable y: (f + d x + a x^2) + (e + b x) y + c y^2
    return Polynomial_2(Polynomial_1(n[5], n[3], n[0]), Polynomial_1(n[4], n[1]),
                        Polynomial_1(n[2]));
  }

  Point_2 point(const FT& x, const FT& y) const {
    return Point_2(bound(x), bound(y));
  }

  std::pair<double, double> to_double(const Point_2& p) const { return p.to_double(); }

  /// Intervals certified to contain the coordinates of p (from approximations to 2^-32: they
  /// feed filters, where tighter costs more than it saves).
  std::array<Interval_nt<>, 2> to_interval(const Point_2& p) const { return to_interval(p, 32); }

  /// The same to 2^-64, for a point to round.
  std::array<Interval_nt<>, 2> tight_interval(const Point_2& p) const { return to_interval(p, 64); }

private:
  std::array<Interval_nt<>, 2> to_interval(const Point_2& p, int bits) const {
    const auto& kernel = Arr_traits::CKvA_2::instance().kernel();
    const std::pair<Bound, Bound> x = kernel.approximate_absolute_x_2_object()(p.xy(), bits);
    const std::pair<Bound, Bound> y = kernel.approximate_absolute_y_2_object()(p.xy(), bits);
    // Through Gmpq, whose to_interval() rounds outwards: CORE's (Expr::doubleInterval) can
    // return the nearest double alone, which misses 3/40, and a box that misses its point
    // misleads every filter that uses it.
    auto hull = [](const std::pair<Bound, Bound>& b) {
      return Interval_nt<>(CGAL::to_interval(Gmpq(b.first.get_mp())).first,
                           CGAL::to_interval(Gmpq(b.second.get_mp())).second);
    };
    return {{hull(x), hull(y)}};
  }

public:
  /// The four sides of the box, each with the side of it where the box lies
  /// (ON_POSITIVE_SIDE: above a horizontal side, left of a vertical one).
  std::vector<std::pair<X_monotone_curve_2, Oriented_side>> box_sides(const Box_2& b) const {
    const Point_2 ll = point(b.xmin(), b.ymin()), lr = point(b.xmax(), b.ymin()),
                  ur = point(b.xmax(), b.ymax()), ul = point(b.xmin(), b.ymax());
    return {{segment(ll, lr), ON_POSITIVE_SIDE}, {segment(ul, ur), ON_NEGATIVE_SIDE},
            {segment(ll, ul), ON_NEGATIVE_SIDE}, {segment(lr, ur), ON_POSITIVE_SIDE}};
  }

  /*!
   * The zero set of the conic inside the closed box, as x-monotone curves and isolated
   * points. Pieces that lie on a side of the box are left out (the side is already an edge).
   * Arcs are cut where they cross the lines carrying the box sides, and the pieces with an
   * interior point strictly inside the box are kept. Vertical lines are never intersected
   * with Intersect_2: CGAL 5.5's curved kernel fails a precondition when a vertical segment
   * sits on a vertical asymptote of the other curve; the point on the arc at x0 is
   * constructed directly instead.
   */
  template <class OutputIterator>
  OutputIterator clip_to_box(const Conic_coefficients& c, const Box_2& b,
                             OutputIterator out) const {
    return clip_integer_conic_to_box(internal::primitive_integer_coefficients(c), b, out);
  }
  /// The same for integer coefficients.
  template <class OutputIterator>
  OutputIterator clip_integer_conic_to_box(const Integer_coefficients& z, const Box_2& b,
                                           OutputIterator out) const {
    const Curve_2 cv = traits_.construct_curve_2_object()(polynomial(z));
    std::vector<CGAL::Object> parts;
    traits_.make_x_monotone_2_object()(cv, std::back_inserter(parts));
    for (const CGAL::Object& o : parts) {
      if (const Point_2* p = object_cast<Point_2>(&o)) {
        if (inside_closed_box(*p, b)) *out++ = Curve_or_point(*p);
        continue;
      }
      const X_monotone_curve_2& arc = *object_cast<X_monotone_curve_2>(&o);
      std::vector<Point_2> cuts;
      for (const FT& y0 : {b.ymin(), b.ymax()}) {
        if (arc.is_vertical()) {
          cuts.push_back(Point_2(arc.x(), horizontal_line(bound(y0)), 0));
          continue;
        }
        std::vector<CGAL::Object> xs;
        traits_.intersect_2_object()(arc, horizontal_arc(y0), std::back_inserter(xs));
        for (const CGAL::Object& x : xs)
          if (const auto* pm = object_cast<std::pair<Point_2, unsigned int>>(&x))
            cuts.push_back(pm->first);
      }
      if (!arc.is_vertical())
        for (const FT& x0 : {b.xmin(), b.xmax()}) {
          const Algebraic_real_1 x(bound(x0));
          if (arc.is_in_x_range_interior(x))
            cuts.push_back(traits_.construct_point_2_object()(x, arc));
        }
      std::sort(cuts.begin(), cuts.end(), [this](const Point_2& p, const Point_2& q) {
        return traits_.compare_xy_2_object()(p, q) == SMALLER;
      });
      X_monotone_curve_2 rest = arc;
      for (const Point_2& p : cuts) {
        if (!in_interior(rest, p)) continue;
        X_monotone_curve_2 left, right;
        traits_.split_2_object()(rest, p, left, right);
        emit_if_inside(left, b, out);
        rest = right;
      }
      emit_if_inside(rest, b, out);
    }
    return out;
  }

  /// Sign of the conic polynomial at p, exact. Interval evaluation at ever finer
  /// approximations of p; the exact zero test (a resultant computation) runs only when the
  /// first rounds cannot decide. (The kernel's Sign_at_2 is not used: it evaluates the
  /// curve's normalised square-free polynomial, whose sign may differ from ours.)
  Sign sign_at(const Conic_coefficients& c, const Point_2& p) const {
    return sign_of_integer_conic_at(internal::primitive_integer_coefficients(c), p);
  }
  /// The same for integer coefficients.
  Sign sign_of_integer_conic_at(const Integer_coefficients& z, const Point_2& p) const {
    const auto& kernel = Arr_traits::CKvA_2::instance().kernel();
    const Polynomial_2 f = polynomial(z);
    for (long prec = 16; ; prec *= 2) {
      if (prec == 128 && kernel.is_zero_at_2_object()(f, p.xy())) return ZERO;
      const std::pair<Bound, Bound> x = kernel.approximate_absolute_x_2_object()(p.xy(), prec);
      const std::pair<Bound, Bound> y = kernel.approximate_absolute_y_2_object()(p.xy(), prec);
      const std::pair<Bound, Bound> v = CGAL::internal::Interval_evaluate_2<Polynomial_2, Bound>()(
          f, CGAL::make_array(x.first, x.second, y.first, y.second));
      const Sign lo = CGAL::sign(v.first);
      if (lo != ZERO && lo == CGAL::sign(v.second)) return lo;
    }
  }

  /// A point in the relative interior of a bounded x-monotone curve.
  Point_2 interior_point(const X_monotone_curve_2& cv) const {
    const auto& kernel = Arr_traits::CKvA_2::instance().kernel();
    const Point_2 p = cv.curve_end(ARR_MIN_END), q = cv.curve_end(ARR_MAX_END);
    if (cv.is_vertical()) {
      const Bound y = kernel.bound_between_y_2_object()(p.xy(), q.xy());
      return Point_2(p.x(), horizontal_line(y), 0);
    }
    return traits_.construct_point_2_object()(Algebraic_real_1(interior_x(cv)), cv);
  }

  bool is_vertical(const X_monotone_curve_2& cv) const { return cv.is_vertical(); }

  /*!
   * Does the line a x + b y + c = 0, (a, b, c) = line(), meet the relative interior of cv
   * (tangency included)? The candidates are the real roots of the conic() cv lies on,
   * restricted to the line; a candidate x in the open x-range of cv is a meeting point iff the
   * line vanishes at the point of cv there.
   */
  template <class LineFunction, class ConicFunction>
  bool line_meets_interior(const std::array<Interval_nt<>, 3>&, const LineFunction& line,
                           const X_monotone_curve_2& cv, const ConicFunction& conic) const {
    const std::array<FT, 3>& l = line();
    const Conic_coefficients lin = {FT(0), FT(0), FT(0), l[0], l[1], l[2]};
    if (cv.is_vertical()) { // l is linear along cv: opposite signs at the ends, or l = 0 on cv
      const Sign s0 = sign_at(lin, cv.curve_end(ARR_MIN_END)),
                 s1 = sign_at(lin, cv.curve_end(ARR_MAX_END));
      return s0 * s1 < 0 || (s0 == ZERO && s1 == ZERO);
    }
    std::vector<Algebraic_real_1> xs;
    if (l[1] == 0) { // vertical line x = -c/a
      xs.push_back(Algebraic_real_1(bound(-l[2] / l[0])));
    } else {         // substitute y = -(a x + c)/b into the conic: a quadratic in x
      const FT p = -l[0] / l[1], q = -l[2] / l[1]; // y = p x + q
      const Conic_coefficients& k = conic();
      const FT& A = k[0]; const FT& B = k[1]; const FT& C = k[2];
      const FT& D = k[3]; const FT& E = k[4]; const FT& F = k[5];
      const std::array<FT, 6> u = {A + B * p + C * p * p, FT(0), FT(0),
                                   B * q + 2 * C * p * q + D + E * p, FT(0),
                                   C * q * q + E * q + F};
      const std::array<Gmpz, 6> z = internal::primitive_integer_coefficients(u);
      if (z[0] == 0 && z[3] == 0) return z[5] == 0; // the line lies on the conic, or misses it
      std::array<CORE::BigInt, 3> n;
      for (int i : {0, 1, 2}) mpz_set(n[i].get_mp(), z[i == 0 ? 5 : i == 1 ? 3 : 0].mpz());
      typedef typename Polynomial_2::NT Polynomial_1;
      std::vector<std::pair<Algebraic_real_1, unsigned int>> roots;
      typename Arr_traits::Algebraic_kernel_d_1::Solve_1()(Polynomial_1(n[0], n[1], n[2]),
                                                           std::back_inserter(roots));
      for (const auto& r : roots) xs.push_back(r.first);
    }
    for (const Algebraic_real_1& x : xs)
      if (cv.is_in_x_range_interior(x) &&
          sign_at(lin, traits_.construct_point_2_object()(x, cv)) == ZERO)
        return true;
    return false;
  }

private:
  static Bound bound(const FT& v) {
    const Gmpq q = internal::to_gmpq(v);
    CORE::BigInt n, d;
    mpz_set(n.get_mp(), q.numerator().mpz());
    mpz_set(d.get_mp(), q.denominator().mpz());
    return Bound(n, d);
  }

  // A rational x strictly inside the x-range of a bounded non-vertical curve.
  static Bound interior_x(const X_monotone_curve_2& cv) {
    return Arr_traits::CKvA_2::instance().kernel().bound_between_1_object()(
        cv.curve_end(ARR_MIN_END).x(), cv.curve_end(ARR_MAX_END).x());
  }

  Curve_2 horizontal_line(const Bound& y) const {
    typedef typename Polynomial_2::NT Polynomial_1;
    CORE::BigInt n, d;
    typename Fraction_traits<Bound>::Decompose()(y, n, d);
    return traits_.construct_curve_2_object()(Polynomial_2(Polynomial_1(-n), Polynomial_1(d)));
  }

  X_monotone_curve_2 horizontal_arc(const FT& y) const {
    std::vector<CGAL::Object> arcs;
    traits_.make_x_monotone_2_object()(horizontal_line(bound(y)), std::back_inserter(arcs));
    return *object_cast<X_monotone_curve_2>(&arcs.front());
  }

  X_monotone_curve_2 segment(const Point_2& p, const Point_2& q) const {
    std::vector<X_monotone_curve_2> segs;
    traits_.construct_x_monotone_segment_2_object()(p, q, std::back_inserter(segs));
    CGAL_assertion(segs.size() == 1);
    return segs.front();
  }

  bool in_interior(const X_monotone_curve_2& cv, const Point_2& p) const {
    if (traits_.compare_y_at_x_2_object()(p, cv) != EQUAL) return false;
    for (Arr_curve_end e : {ARR_MIN_END, ARR_MAX_END})
      if (cv.is_finite(e) && traits_.equal_2_object()(cv.curve_end(e), p)) return false;
    return true;
  }

  bool inside_closed_box(const Point_2& p, const Box_2& b) const {
    return compare_x(p, b.xmin()) != SMALLER && compare_x(p, b.xmax()) != LARGER &&
           compare_y(p, b.ymin()) != SMALLER && compare_y(p, b.ymax()) != LARGER;
  }
  Comparison_result compare_x(const Point_2& p, const FT& x) const {
    return Comparison_result(sign_at({FT(0), FT(0), FT(0), FT(1), FT(0), -x}, p));
  }
  Comparison_result compare_y(const Point_2& p, const FT& y) const {
    return Comparison_result(sign_at({FT(0), FT(0), FT(0), FT(0), FT(1), -y}, p));
  }

  // Keeps a bounded piece whose interior lies strictly inside the box. The interior point of a
  // non-vertical piece has a rational x, so only its y needs the algebraic machinery.
  template <class OutputIterator>
  void emit_if_inside(const X_monotone_curve_2& cv, const Box_2& b, OutputIterator& out) const {
    if (!cv.is_finite(ARR_MIN_END) || !cv.is_finite(ARR_MAX_END)) return;
    Point_2 q;
    if (!cv.is_vertical()) {
      const Bound x = interior_x(cv);
      if (!(bound(b.xmin()) < x && x < bound(b.xmax()))) return;
      q = traits_.construct_point_2_object()(Algebraic_real_1(x), cv);
    } else {
      q = interior_point(cv);
      if (compare_x(q, b.xmin()) != LARGER || compare_x(q, b.xmax()) != SMALLER) return;
    }
    if (compare_y(q, b.ymin()) == LARGER && compare_y(q, b.ymax()) == SMALLER)
      *out++ = Curve_or_point(cv);
  }

  Arr_traits traits_;
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
