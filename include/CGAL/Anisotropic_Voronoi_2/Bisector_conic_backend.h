// Arrangement backend on Bisector_conic_traits_2 (exact, interval-filtered conic arcs).
// Model of the concept AnisotropicVoronoiBackend_2.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_BISECTOR_CONIC_BACKEND_H
#define CGAL_ANISOTROPIC_VORONOI_2_BISECTOR_CONIC_BACKEND_H

#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Linear_form_2.h>

#include <boost/container/small_vector.hpp>
#include <boost/variant.hpp>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `AnisotropicVoronoiBackend_2`
 *
 * Backend on `Bisector_conic_traits_2`. A bisector is clipped to the box by the traits'
 * `Make_x_monotone_2` on the conic inside the closed box; the pieces lying on a box side are
 * left out. Signs of conics at points are interval-filtered and exact.
 */
template <class K>
class Bisector_conic_backend {
  typedef internal::bisector_conic::Algebraic_x Algebraic_x;
  typedef internal::bisector_conic::Y_formula Y_formula;

public:
  typedef Bisector_conic_traits_2 Arr_traits;
  typedef typename Arr_traits::Point_2 Point_2;
  typedef typename Arr_traits::X_monotone_curve_2 X_monotone_curve_2;
  typedef typename Arr_traits::Curve_2 Curve_2;
  typedef typename Arr_traits::Rational Rational;
  typedef typename K::FT FT;
  typedef typename K::Iso_rectangle_2 Box_2;
  /// a x^2 + b xy + c y^2 + d x + e y + f with rational coefficients.
  typedef std::array<FT, 6> Conic_coefficients;
  /// The same with integer coefficients.
  typedef internal::Integer_conic_coefficients Integer_coefficients;
  typedef boost::variant<X_monotone_curve_2, Point_2> Curve_or_point;

  static const char* name() { return "bisector"; }
  static constexpr bool any_rounding_mode = true; // (intervals set their mode, GMP needs none)

  const Arr_traits& arr_traits() const { return traits_; }

  Point_2 point(const FT& x, const FT& y) const {
    return Point_2(internal::to_gmpq(x), internal::to_gmpq(y));
  }

  std::pair<double, double> to_double(const Point_2& p) const { return p.to_double(); }

  std::array<Interval_nt<>, 2> to_interval(const Point_2& p) const {
    return {{p.x_interval(), p.tight_y_interval()}};
  }

  /// The same, x to a relative 2^-40 (internal::bisector_conic::tightened()), for a point to
  /// round: a Voronoi vertex's bracket, certified from a resultant's interval coefficients,
  /// can be 1e-6 wide, and on a steep branch its y then spans 1e-3.
  std::array<Interval_nt<>, 2> tight_interval(const Point_2& p) const {
    if (p.x().rational) return to_interval(p);
    const Interval_nt<> x = internal::bisector_conic::tightened(p.x()).interval;
    return {{x, p.y()(x)}};
  }

  /// The four sides of the box, each with the side of it where the box lies
  /// (ON_POSITIVE_SIDE: above a horizontal side, left of a vertical one).
  std::vector<std::pair<X_monotone_curve_2, Oriented_side>> box_sides(const Box_2& b) const {
    const Rational x0 = internal::to_gmpq(b.xmin()), x1 = internal::to_gmpq(b.xmax()),
                   y0 = internal::to_gmpq(b.ymin()), y1 = internal::to_gmpq(b.ymax());
    return {{segment(x0, y0, x1, y0), ON_POSITIVE_SIDE}, {segment(x0, y1, x1, y1), ON_NEGATIVE_SIDE},
            {segment(x0, y0, x0, y1), ON_NEGATIVE_SIDE}, {segment(x1, y0, x1, y1), ON_POSITIVE_SIDE}};
  }

  /// The zero set of the conic inside the closed box, without the pieces on its sides.
  /// Throws Backend_error for the zero polynomial.
  template <class OutputIterator>
  OutputIterator clip_to_box(const Conic_coefficients& c, const Box_2& b,
                             OutputIterator out) const {
    return clip_integer_conic_to_box(internal::primitive_integer_coefficients(c), b, out);
  }
  /// The same for integer coefficients.
  template <class OutputIterator>
  OutputIterator clip_integer_conic_to_box(const Integer_coefficients& z, const Box_2& b,
                                           OutputIterator out) const {
    if (std::all_of(z.begin(), z.end(), [](const Gmpz& v) { return v == 0; }))
      throw Backend_error("bisector conic backend: the zero polynomial has no curve");
    const Rational x0 = internal::to_gmpq(b.xmin()), x1 = internal::to_gmpq(b.xmax()),
                   y0 = internal::to_gmpq(b.ymin()), y1 = internal::to_gmpq(b.ymax());
    boost::container::small_vector<boost::variant<Point_2, X_monotone_curve_2>, 4> parts;
    traits_.make_x_monotone_2_object()(Curve_2(std::make_shared<const Conic_2>(z), x0, y0, x1, y1),
                                       std::back_inserter(parts));
    // A part on a side of the box is left out. Only a conic without x^2 (y^2) term can
    // contain a horizontal (vertical) line: for the others no part needs the test. The
    // conic contains the line y = p / q iff a = 0, b p + d q = 0 and c p^2 + e p q + f q^2 = 0.
    auto contains_level = [&z](const Rational& y) {
      if (z[0] != 0 || (z[1] == 0 && z[3] != 0)) return false; // (most: no arithmetic)
      const Gmpz &p = y.numerator(), &q = y.denominator();
      return z[1] * p + z[3] * q == 0 && (z[2] * p + z[4] * q) * p + z[5] * q * q == 0;
    };
    const bool level_sides = contains_level(y0) || contains_level(y1);
    const Y_formula bottom(y0), top(y1);
    for (const auto& part : parts) {
      if (const Point_2* p = boost::get<Point_2>(&part)) {
        *out++ = Curve_or_point(*p);
        continue;
      }
      const X_monotone_curve_2& cv = boost::get<X_monotone_curve_2>(part);
      bool on_side;
      if (cv.is_vertical()) {
        on_side = z[2] == 0 &&
                  (compare(cv.left().x(), x0) == EQUAL || compare(cv.left().x(), x1) == EQUAL);
      } else if (level_sides) {
        const Algebraic_x q = internal::bisector_conic::x_between(cv.left().x(), cv.right().x());
        on_side = compare_y(cv.y(), bottom, q) == EQUAL || compare_y(cv.y(), top, q) == EQUAL;
      } else {
        on_side = false;
      }
      if (!on_side) *out++ = Curve_or_point(cv);
    }
    return out;
  }

  /// Sign of the conic polynomial at p, exact (intervals first).
  Sign sign_at(const Conic_coefficients& c, const Point_2& p) const {
    return sign_of_integer_conic_at(internal::primitive_integer_coefficients(c), p);
  }
  /// The same for integer coefficients.
  Sign sign_of_integer_conic_at(const Integer_coefficients& z, const Point_2& p) const {
    int first = 0;
    while (first < 6 && z[first] == 0) ++first;
    if (first == 6) return ZERO;
    const Conic_2 f(z); // normalised to a positive first coefficient
    return CGAL::sign(z[first]) * internal::bisector_conic::sign_of_conic_at(f, p);
  }

  /// A point in the relative interior of a bounded x-monotone curve, with a rational x (a
  /// rational y on vertical segments).
  Point_2 interior_point(const X_monotone_curve_2& cv) const {
    if (!cv.is_vertical())
      return Point_2(internal::bisector_conic::x_between(cv.left().x(), cv.right().x()), cv.y());
    const Algebraic_x& x = cv.left().x();
    const Y_formula &lo = cv.left().y(), &hi = cv.right().y();
    Rational a(cv.left().y_interval().inf()), b(cv.right().y_interval().sup());
    for (;;) { // bisection with exact tests: lo < t < hi
      const Rational t = (a + b) / 2;
      if (compare_y(Y_formula(t), lo, x) != LARGER) a = t;
      else if (compare_y(Y_formula(t), hi, x) != SMALLER) b = t;
      else return Point_2(x, Y_formula(t));
    }
  }

  bool is_vertical(const X_monotone_curve_2& cv) const { return cv.is_vertical(); }

  /*!
   * Does the line a x + b y + c = 0, (a, b, c) = line(), meet the relative interior of cv
   * (tangency included)? Along a vertical segment the line is linear; otherwise the candidates
   * are the roots of the resultant of cv's support and the line in the open x-range of cv, and
   * a candidate is a meeting point iff cv and the line have the same y there. Most lines keep
   * away from the arc, and most others cross it once: the enclosures `approx` (of a positive
   * multiple of line()) tell that first, the second by opposite signs at the ends, and then
   * line() is not called.
   */
  template <class LineFunction, class ConicFunction> // (cv's support is at hand)
  bool line_meets_interior(const std::array<Interval_nt<>, 3>& approx, const LineFunction& line,
                           const X_monotone_curve_2& cv, const ConicFunction&) const {
    if (!Bisector_conic_filter::exact_only()) {
      auto end_sign = [&approx](const Point_2& p) {
        return internal::sign_on_box(approx, {{p.x_interval(), p.y_interval()}});
      };
      if (end_sign(cv.left()) * end_sign(cv.right()) < 0) return true;
      if (!cv.is_vertical() && line_keeps_sign_on(approx, cv)) return false;
    }
    const std::array<FT, 3>& l = line();
    const Conic_coefficients lin = {FT(0), FT(0), FT(0), l[0], l[1], l[2]};
    if (cv.is_vertical()) {
      const Sign s0 = sign_at(lin, cv.left()), s1 = sign_at(lin, cv.right());
      return s0 * s1 < 0 || (s0 == ZERO && s1 == ZERO);
    }
    const std::array<Gmpz, 6> z = internal::primitive_integer_coefficients(lin);
    const auto line_conic = std::make_shared<const Conic_2>(z);
    if (line_conic->degree_in_y() == 0) { // x = x0 crosses cv iff x0 is inside its x-range
      const Algebraic_x x0(Rational(-z[5], z[3]));
      return compare(cv.left().x(), x0) == SMALLER && compare(x0, cv.right().x()) == SMALLER;
    }
    const Y_formula on_line(line_conic, 0);
    const auto r = internal::bisector_conic::resultant_y(*cv.support(), *line_conic);
    if (internal::bisector_conic::is_zero(r)) // the line is a component of the support
      return compare_y(cv.y(), on_line,
                       internal::bisector_conic::x_between(cv.left().x(), cv.right().x())) == EQUAL;
    for (const auto& x : internal::bisector_conic::real_roots(r, cv.left().x(), cv.right().x()))
      if (compare(cv.left().x(), x.first) == SMALLER && compare(x.first, cv.right().x()) == SMALLER &&
          compare_y(cv.y(), on_line, x.first) == EQUAL)
        return true;
    return false;
  }

private:
  typedef typename Arr_traits::Conic_2 Conic_2;

  // Whether a x + b y + c, with (a, b, c) in the intervals l, certainly has one sign, not
  // zero, on the whole non-vertical arc cv: it has one on the enclosure of cv over each piece
  // of its x-range (the pieces halved where one does not tell, down to 64 of them), and then
  // the same on all, the arc being connected. A line nearly parallel to the arc, as a wedge's
  // side is to a Voronoi arc, is told by the mean value form on the piece: the value at its
  // middle m plus (a + b y'(X)) (X - m), with y' = -F_x / F_y over the piece's enclosure
  // (F = 0 the support, y' defined where that enclosure of F_y excludes 0). Without it the
  // pieces shrink to the line's distance: 8 a test on the arcs of a mesh's sites, 2 with it.
  static bool line_keeps_sign_on(const std::array<Interval_nt<>, 3>& l, const X_monotone_curve_2& cv) {
    typedef internal::Fast_interval I;
    const internal::Upward_rounding upward; // for all the enclosures
    const I a = internal::fast(l[0]), b = internal::fast(l[1]), c = internal::fast(l[2]);
    const Conic_2& f = *cv.support(); // (its intervals are scaled alike: the quotient is not)
    const I fa = internal::fast(f.interval(0)), fb = internal::fast(f.interval(1)),
            fc = internal::fast(f.interval(2)), fd = internal::fast(f.interval(3)),
            fe = internal::fast(f.interval(4));
    const double inside_from = cv.left().x_interval().sup(), inside_to = cv.right().x_interval().inf();
    auto one_sign = [](const I& v) { return v.inf() > 0 || v.sup() < 0; };
    boost::container::small_vector<std::pair<double, double>, 8> todo = {
        {cv.left().x_interval().inf(), cv.right().x_interval().sup()}};
    int budget = 64;
    while (!todo.empty()) {
      const std::pair<double, double> x = todo.back();
      todo.pop_back();
      const I X(x.first, x.second), Y = cv.y().upward_at(X);
      if (one_sign(a * X + b * Y + c)) continue;
      const double m = x.first / 2 + x.second / 2; // (the halves cover the piece exactly)
      if (m > inside_from && m < inside_to) { // (y(m) is then a point of the arc)
        const I fy = fb * X + 2 * fc * Y + fe;
        if (one_sign(fy)) {
          const I M(m), slope = a - b * ((2 * fa * X + fb * Y + fd) / fy);
          if (one_sign(a * M + b * cv.y().upward_at(M) + c + slope * (X - M))) continue;
        }
      }
      if (--budget <= 0 || !(x.first < m && m < x.second)) return false;
      todo.push_back({m, x.second});
      todo.push_back({x.first, m});
    }
    return true;
  }

  static Comparison_result compare(const Algebraic_x& a, const Algebraic_x& b) {
    return internal::bisector_conic::compare(a, b);
  }
  static Comparison_result compare(const Algebraic_x& a, const Rational& b) {
    return internal::bisector_conic::compare(a, b);
  }
  static Comparison_result compare_y(const Y_formula& a, const Y_formula& b, const Algebraic_x& x) {
    return internal::bisector_conic::compare_y(a, b, x);
  }

  X_monotone_curve_2 segment(const Rational& px, const Rational& py, const Rational& qx,
                             const Rational& qy) const {
    std::vector<boost::variant<Point_2, X_monotone_curve_2>> parts;
    traits_.make_x_monotone_2_object()(Curve_2::segment(px, py, qx, qy), std::back_inserter(parts));
    CGAL_assertion(parts.size() == 1);
    return boost::get<X_monotone_curve_2>(parts.front());
  }

  Arr_traits traits_;
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
