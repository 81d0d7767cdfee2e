// Arrangement backend on Arr_conic_traits_2 (CORE rationals and CORE::Expr algebraic numbers).
// Model of the concept AnisotropicVoronoiBackend_2; see doc/conic_backend_notes.md for the
// inputs it handles.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_CONIC_BACKEND_H
#define CGAL_ANISOTROPIC_VORONOI_2_CONIC_BACKEND_H

#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Arr_conic_traits_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Iso_rectangle_2.h>

#include <boost/optional.hpp>
#include <boost/variant.hpp>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

namespace internal {

/*!
 * Arr_conic_traits_2 on CORE, with one repair. CGAL 5.5 reports the single intersection of a
 * "special segment" (a segment of a line with irrational coefficients) and a conic as a
 * tangency (multiplicity 2) whenever the conic meets the line only once, also when it crosses
 * it there (a conic without y^2 term and a vertical line, a line parallel to an asymptote);
 * the sweep then keeps the two curves in the wrong order and the arrangement becomes invalid.
 * Intersections of special segments are reported with multiplicity 0 (unknown) instead, so
 * the sweep compares the curves itself.
 */
class Conic_traits_2 : public Arr_conic_traits_2<Cartesian<CORE::BigRat>, Cartesian<CORE::Expr>,
                                                 CORE_algebraic_number_traits> {
public:
  typedef Arr_conic_traits_2<Cartesian<CORE::BigRat>, Cartesian<CORE::Expr>,
                             CORE_algebraic_number_traits> Base;

  class Intersect_2 {
  public:
    explicit Intersect_2(const Base::Intersect_2& base) : base_(base) {}

    template <class OutputIterator>
    OutputIterator operator()(const X_monotone_curve_2& cv1, const X_monotone_curve_2& cv2,
                              OutputIterator oi) const {
      typedef std::pair<Point_2, Multiplicity> Intersection_point;
      typedef boost::variant<Intersection_point, X_monotone_curve_2> Intersection_result;
      std::vector<Intersection_result> xs;
      base_(cv1, cv2, std::back_inserter(xs));
      const bool special = is_special(cv1) || is_special(cv2);
      for (Intersection_result& x : xs) {
        if (Intersection_point* ip = boost::get<Intersection_point>(&x))
          if (special) ip->second = 0;
        *oi++ = x;
      }
      return oi;
    }

  private:
    // Special segments carry no integer coefficients.
    static bool is_special(const X_monotone_curve_2& cv) {
      return cv.orientation() == COLLINEAR && CGAL::sign(cv.u()) == ZERO &&
             CGAL::sign(cv.v()) == ZERO && CGAL::sign(cv.r()) == ZERO &&
             CGAL::sign(cv.s()) == ZERO && CGAL::sign(cv.t()) == ZERO;
    }

    Base::Intersect_2 base_;
  };

  Intersect_2 intersect_2_object() const { return Intersect_2(Base::intersect_2_object()); }
};

} // namespace internal

/*!
 * Curves are conic arcs with exact endpoints whose coordinates are CORE::Expr numbers
 * (rationals and square roots). The traits cannot split a whole hyperbola or parabola into
 * x-monotone arcs, so clip_to_box() does it itself: it computes the crossings of the conic
 * with the box sides and its vertical tangency points exactly, decides which x-monotone piece
 * between consecutive critical x-values lies inside the box at one interior point, and builds
 * each such piece as an arc between two of those points. Degenerate conics (line pairs, a
 * point) become segments (or a point).
 */
template <class K>
class Conic_backend {
public:
  typedef Cartesian<CORE::BigRat> Rat_kernel;
  typedef Cartesian<CORE::Expr> Alg_kernel;
  /// Arr_conic_traits_2<Rat_kernel, Alg_kernel, CORE_algebraic_number_traits>, repaired.
  typedef internal::Conic_traits_2 Arr_traits;
  typedef typename Arr_traits::Point_2 Point_2;
  typedef typename Arr_traits::X_monotone_curve_2 X_monotone_curve_2;
  typedef typename Arr_traits::Curve_2 Curve_2;
  typedef CORE::BigRat Rational;
  typedef CORE::Expr Algebraic;
  typedef typename K::FT FT;
  typedef typename K::Iso_rectangle_2 Box_2;
  /// a x^2 + b xy + c y^2 + d x + e y + f with rational coefficients.
  typedef std::array<FT, 6> Conic_coefficients;
  /// The same with integer coefficients.
  typedef internal::Integer_conic_coefficients Integer_coefficients;
  typedef boost::variant<X_monotone_curve_2, Point_2> Curve_or_point;

  static const char* name() { return "conic"; }
  static constexpr bool any_rounding_mode = false; // (CORE's filters assume rounding to nearest)

  const Arr_traits& arr_traits() const { return traits_; }

  Point_2 point(const FT& x, const FT& y) const {
    return Point_2(Algebraic(rational(x)), Algebraic(rational(y)));
  }

  std::pair<double, double> to_double(const Point_2& p) const {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  }

  /// Intervals certified to contain the coordinates of p.
  std::array<Interval_nt<>, 2> to_interval(const Point_2& p) const {
    return {{Interval_nt<>(CGAL::to_interval(p.x())), Interval_nt<>(CGAL::to_interval(p.y()))}};
  }

  /// The same (CORE's intervals are as tight as doubles allow already).
  std::array<Interval_nt<>, 2> tight_interval(const Point_2& p) const { return to_interval(p); }

  /// The four sides of the box, each with the side of it where the box lies
  /// (ON_POSITIVE_SIDE: above a horizontal side, left of a vertical one).
  std::vector<std::pair<X_monotone_curve_2, Oriented_side>> box_sides(const Box_2& b) const {
    const Rat_box r = rat_box(b);
    const Rat_point_2 ll(r.x0, r.y0), lr(r.x1, r.y0), ur(r.x1, r.y1), ul(r.x0, r.y1);
    return {{segment(ll, lr), ON_POSITIVE_SIDE}, {segment(ul, ur), ON_NEGATIVE_SIDE},
            {segment(ll, ul), ON_NEGATIVE_SIDE}, {segment(lr, ur), ON_POSITIVE_SIDE}};
  }

  /*!
   * The zero set of the conic inside the closed box, as x-monotone curves and isolated
   * points. Pieces that lie on a side of the box are left out (the side is already an edge).
   * Throws Backend_error for the zero polynomial and when the conic traits reject an arc.
   */
  template <class OutputIterator>
  OutputIterator clip_to_box(const Conic_coefficients& cf, const Box_2& box,
                             OutputIterator out) const {
    return clip(rationals(cf), box, out);
  }
  /// The same for integer coefficients.
  template <class OutputIterator>
  OutputIterator clip_integer_conic_to_box(const Integer_coefficients& z, const Box_2& box,
                                           OutputIterator out) const {
    return clip(rationals(z), box, out);
  }

  /// Sign of the conic polynomial at p, exact (CORE::Expr decides signs exactly).
  Sign sign_at(const Conic_coefficients& cf, const Point_2& p) const {
    return sign_of(rationals(cf), p);
  }
  /// The same for integer coefficients.
  Sign sign_of_integer_conic_at(const Integer_coefficients& z, const Point_2& p) const {
    return sign_of(rationals(z), p);
  }

  /// A point in the relative interior of a bounded x-monotone curve, with a rational
  /// x-coordinate (a rational y-coordinate on vertical segments).
  Point_2 interior_point(const X_monotone_curve_2& cv) const {
    const Point_2 &l = cv.left(), &r = cv.right();
    if (cv.is_vertical()) return Point_2(l.x(), Algebraic(rational_between(l.y(), r.y())));
    const Algebraic x(rational_between(l.x(), r.x()));
    return Point_2(cv.point_at_x(Point_2(x, Algebraic(0))));
  }

  bool is_vertical(const X_monotone_curve_2& cv) const { return cv.is_vertical(); }

  /*!
   * Does the line a x + b y + c = 0, (a, b, c) = line(), meet the relative interior of cv
   * (tangency included)? `conic()` is the curve cv lies on. Along a segment the line is
   * linear; otherwise the candidates are the real roots of the conic restricted to the line,
   * and a candidate x in the open x-range of cv is a meeting point iff the line vanishes at the
   * point of cv there.
   */
  template <class LineFunction, class ConicFunction>
  bool line_meets_interior(const std::array<Interval_nt<>, 3>&, const LineFunction& line,
                           const X_monotone_curve_2& cv, const ConicFunction& conic) const {
    const std::array<FT, 3>& l = line();
    const Conic_coefficients lin = {FT(0), FT(0), FT(0), l[0], l[1], l[2]};
    const Point_2 &lp = cv.left(), &rp = cv.right();
    if (cv.orientation() == COLLINEAR) {
      const Sign s0 = sign_at(lin, lp), s1 = sign_at(lin, rp);
      return s0 * s1 < 0 || (s0 == ZERO && s1 == ZERO);
    }
    const Rational a = rational(l[0]), b = rational(l[1]), c = rational(l[2]);
    if (is_zero(b)) { // x = -c/a: cv is not vertical, so it meets the line once in its x-range
      const Algebraic x(-c / a);
      return lp.x() < x && x < rp.x();
    }
    const Conic_coefficients& f = conic();
    std::array<Rational, 6> q;
    for (int i = 0; i < 6; ++i) q[i] = rational(f[i]);
    const Rational m = -a / b, k = -c / b; // y = m x + k
    const Rational u2 = q[0] + q[1] * m + q[2] * m * m,
                   u1 = q[1] * k + 2 * q[2] * m * k + q[3] + q[4] * m,
                   u0 = q[2] * k * k + q[4] * k + q[5];
    if (is_zero(u2) && is_zero(u1)) return false; // a curved conic contains no line
    for (const Algebraic& x : real_roots(u2, u1, u0))
      if (lp.x() < x && x < rp.x() &&
          sign_at(lin, Point_2(cv.point_at_x(Point_2(x, Algebraic(0))))) == ZERO)
        return true;
    return false;
  }

private:
  typedef typename Rat_kernel::Point_2 Rat_point_2;
  typedef typename Alg_kernel::Point_2 Alg_point_2;
  typedef typename X_monotone_curve_2::Conic_id Conic_id;

  /*!
   * A conic arc of the curve q (a..f as in Conic_coefficients) from s to t turning by o.
   * CGAL 5.5's _Conic_arc_2 computes the line separating the two branches of a hyperbola with
   * the sine and cosine of the axis angle swapped: for rotated hyperbolas (an xy term and
   * unequal x^2 and y^2 terms) that line can cut a branch, and the arc then rejects its own
   * points or accepts points of the other branch (its assertion "_extra_data_P->side == ..."
   * fires; without assertions arcs are rejected, diagrams come out wrong or the sweep
   * crashes). Hyperbolic arcs therefore
   * set the fields of the base class themselves, with a rational separating line: through the
   * centre, in a direction that no point of the hyperbola reaches from there.
   */
  class Arc_2 : public Curve_2 {
  public:
    Arc_2(const std::array<Rational, 6>& q, Orientation o, const Alg_point_2& s,
          const Alg_point_2& t) {
      const Rational &A = q[0], &B = q[1], &C = q[2], &D = q[3], &E = q[4], &F = q[5];
      const Rational c[6] = {A, C, B, D, E, F}; // the traits order x^2, y^2, xy, x, y, 1
      const Rational delta = B * B - 4 * A * C;
      if (CGAL::sign(delta) != POSITIVE) {
        Curve_2::operator=(Curve_2(c[0], c[1], c[2], c[3], c[4], c[5], o, s, t));
        return;
      }
      // As Curve_2 does: integer coefficients, negated so that the conic's orientation is o.
      typename CORE_algebraic_number_traits::Integer z[6];
      CORE_algebraic_number_traits().convert_coefficients(c, c + 6, z);
      const bool negate =
          o != typename Rat_kernel::Conic_2(c[0], c[1], c[2], c[3], c[4], c[5]).orientation();
      for (int i = 0; i < 6; ++i)
        if (negate) z[i] = -z[i];
      this->_r = z[0]; this->_s = z[1]; this->_t = z[2];
      this->_u = z[3]; this->_v = z[4]; this->_w = z[5];
      this->_orient = o;
      this->_source = s;
      this->_target = t;
      this->_info = Curve_2::IS_VALID;
      // F(p) = Q(p - m) + F(m) around the centre m: the hyperbola lies where Q(p - m) has the
      // sign of -F(m), so a direction w with sign Q(w) = sign F(m) is never reached.
      const Rational x0 = (B * E - 2 * C * D) / -delta, y0 = (B * D - 2 * A * E) / -delta;
      const Rational fm = ((A * x0 + B * y0 + D) * x0 + (C * y0 + E) * y0 + F);
      const int k = CGAL::sign(fm) == POSITIVE ? 1 : -1; // P = k Q must be positive at w
      const Rational R = k * A, T = k * B, S = k * C;
      Rational w1(1), w2(0);
      if (CGAL::sign(R) != POSITIVE) {
        if (CGAL::sign(S) == POSITIVE) { w1 = 0; w2 = 1; }
        else if (CGAL::sign(S) == ZERO) w2 = (1 - R) / T;  // P(1, w2) = 1
        else w2 = -T / (2 * S);                           // the maximum, (4RS - T^2) / 4S > 0
      }
      typename Curve_2::Extra_data* x = new typename Curve_2::Extra_data;
      x->a = Algebraic(w2);
      x->b = Algebraic(-w1);
      x->c = Algebraic(w1 * y0 - w2 * x0);
      x->side = CGAL::sign(x->a * s.x() + x->b * s.y() + x->c);
      this->_extra_data_P = x;
      if (x->side == ZERO || x->side != CGAL::sign(x->a * t.x() + x->b * t.y() + x->c))
        this->_info = 0; // the ends lie on different branches
    }
  };

  struct Rat_box {
    Rational x0, x1, y0, y1;
  };

  /// a x + b y + c = 0; `rat` holds the coefficients when they are rational.
  struct Line {
    Algebraic a, b, c;
    boost::optional<std::array<Rational, 3>> rat;
  };

  /// A point of the conic that may end an x-monotone piece, and its branch: the sign of
  /// dF/dy (0 at a vertical tangency, where both branches meet; 0 when c = 0, single branch).
  struct Special {
    Alg_point_2 p;
    int branch;
  };

  static bool is_zero(const Rational& r) { return CGAL::sign(r) == ZERO; }

  static Rational rational(const FT& v) { return Rational(internal::to_gmpq(v).mpq()); }
  static Rational rational(const Gmpz& v) { return Rational(Gmpq(v).mpq()); }
  template <class Coefficients>
  static std::array<Rational, 6> rationals(const Coefficients& c) {
    std::array<Rational, 6> q;
    for (int i = 0; i < 6; ++i) q[i] = rational(c[i]);
    return q;
  }

  template <class OutputIterator>
  OutputIterator clip(const std::array<Rational, 6>& q, const Box_2& box,
                      OutputIterator out) const {
    const Rat_box b = rat_box(box);
    if (is_zero(q[0]) && is_zero(q[1]) && is_zero(q[2])) {
      if (!is_zero(q[3]) || !is_zero(q[4]))
        clip_line(rational_line(q[3], q[4], q[5]), b, boost::none, out);
      else if (is_zero(q[5]))
        throw Backend_error("conic backend: the zero polynomial has no curve");
      return out;
    }
    const Rational &A = q[0], &B = q[1], &C = q[2], &D = q[3], &E = q[4], &F = q[5];
    // 8 det of the symmetric 3x3 matrix of the conic: zero iff it is degenerate.
    const Rational det = 2 * A * (4 * C * F - E * E) - B * (2 * B * F - D * E) +
                         D * (B * E - 2 * C * D);
    if (is_zero(det))
      clip_degenerate(q, b, out);
    else
      clip_smooth(q, b, out);
    return out;
  }

  static Sign sign_of(const std::array<Rational, 6>& q, const Point_2& p) {
    const Algebraic &x = p.x(), &y = p.y();
    const Algebraic m[6] = {x * x, x * y, y * y, x, y, Algebraic(1)};
    Algebraic v(0);
    for (int i = 0; i < 6; ++i) // skipping zero terms keeps the expression small
      if (!is_zero(q[i])) v += Algebraic(q[i]) * m[i];
    return CGAL::sign(v);
  }

  static Rat_box rat_box(const Box_2& b) {
    return {rational(b.xmin()), rational(b.xmax()), rational(b.ymin()), rational(b.ymax())};
  }

  static Line rational_line(const Rational& a, const Rational& b, const Rational& c) {
    return {Algebraic(a), Algebraic(b), Algebraic(c), std::array<Rational, 3>{{a, b, c}}};
  }

  static boost::optional<Rational> rational_sqrt(const Rational& v) {
    mpq_srcptr q = v.get_mp();
    if (!mpz_perfect_square_p(mpq_numref(q)) || !mpz_perfect_square_p(mpq_denref(q)))
      return boost::none;
    mpq_t r;
    mpq_init(r);
    mpz_sqrt(mpq_numref(r), mpq_numref(q)); // coprime numerator and denominator stay coprime
    mpz_sqrt(mpq_denref(r), mpq_denref(q));
    const Rational s(r);
    mpq_clear(r);
    return s;
  }

  /// sqrt(v) for v >= 0, as a rational when it is one (smaller expressions downstream).
  static Algebraic sqrt_of(const Rational& v) {
    const boost::optional<Rational> r = rational_sqrt(v);
    return r ? Algebraic(*r) : CGAL::sqrt(Algebraic(v));
  }

  /// The distinct real roots of A t^2 + B t + C (not all zero), increasing, when they are all
  /// rational; none when some are irrational.
  static boost::optional<std::vector<Rational>> rational_roots(const Rational& A,
                                                               const Rational& B,
                                                               const Rational& C) {
    if (is_zero(A)) {
      if (is_zero(B)) return std::vector<Rational>();
      return std::vector<Rational>{-C / B};
    }
    const Rational disc = B * B - 4 * A * C;
    const Sign s = CGAL::sign(disc);
    if (s == NEGATIVE) return std::vector<Rational>();
    if (s == ZERO) return std::vector<Rational>{-B / (2 * A)};
    const boost::optional<Rational> r = rational_sqrt(disc);
    if (!r) return boost::none;
    const Rational t1 = (-B - *r) / (2 * A), t2 = (-B + *r) / (2 * A);
    return t1 < t2 ? std::vector<Rational>{t1, t2} : std::vector<Rational>{t2, t1};
  }

  /// The distinct real roots of A t^2 + B t + C (not all zero), increasing.
  static std::vector<Algebraic> real_roots(const Rational& A, const Rational& B,
                                           const Rational& C) {
    if (const boost::optional<std::vector<Rational>> q = rational_roots(A, B, C))
      return std::vector<Algebraic>(q->begin(), q->end());
    const Algebraic r = CGAL::sqrt(Algebraic(B * B - 4 * A * C)),
                    t1 = (Algebraic(-B) - r) / Algebraic(2 * A),
                    t2 = (Algebraic(-B) + r) / Algebraic(2 * A);
    return t1 < t2 ? std::vector<Algebraic>{t1, t2} : std::vector<Algebraic>{t2, t1};
  }

  /// A rational strictly between lo < hi: the midpoint of approximations fine enough.
  static Rational rational_between(const Algebraic& lo, const Algebraic& hi) {
    for (long prec = 53;; prec *= 2) {
      const Rational m = (lo.approx(prec, prec).BigRatValue() +
                          hi.approx(prec, prec).BigRatValue()) / 2;
      const Algebraic am(m);
      if (lo < am && am < hi) return m;
    }
  }

  static Conic_id new_id() { return Conic_id(Arr_traits::get_index()); }

  X_monotone_curve_2 segment(const Rat_point_2& p, const Rat_point_2& q) const {
    return X_monotone_curve_2(Curve_2(typename Rat_kernel::Segment_2(p, q)), new_id());
  }

  template <class OutputIterator>
  static void emit(const X_monotone_curve_2& cv, OutputIterator& out) {
    *out++ = Curve_or_point(cv);
  }

  /*!
   * The ends of the chord of the closed box cut by the line a x + b y + c = 0 (NT is Rational
   * or Algebraic), lexicographically; none when the line misses the box, only touches it, or
   * runs along a side.
   */
  template <class NT>
  static std::vector<std::pair<NT, NT>> chord(const NT& a, const NT& b, const NT& c,
                                              const Rat_box& r) {
    const NT x0(r.x0), x1(r.x1), y0(r.y0), y1(r.y1);
    std::vector<std::pair<NT, NT>> p;
    if (CGAL::sign(b) != ZERO)
      for (const NT& x : {x0, x1}) {
        const NT y = -(a * x + c) / b;
        if (!(y < y0) && !(y1 < y)) p.emplace_back(x, y);
      }
    if (CGAL::sign(a) != ZERO)
      for (const NT& y : {y0, y1}) {
        const NT x = -(b * y + c) / a;
        if (x0 < x && x < x1) p.emplace_back(x, y); // the corners are already in
      }
    if (p.size() < 2) return {};
    std::sort(p.begin(), p.end());
    const std::pair<NT, NT> s = p.front(), t = p.back();
    if (s == t || ((s.first == x0 || s.first == x1) && s.first == t.first) ||
        ((s.second == y0 || s.second == y1) && s.second == t.second))
      return {};
    return {s, t};
  }

  /// The chord of a line, as one or two segments (split at `at` when it is strictly inside:
  /// the crossing of a line pair keeps its rational coordinates that way).
  template <class OutputIterator>
  void clip_line(const Line& l, const Rat_box& r,
                 const boost::optional<std::pair<Rational, Rational>>& at,
                 OutputIterator& out) const {
    if (l.rat) {
      const auto& c = *l.rat;
      std::vector<std::pair<Rational, Rational>> p = chord(c[0], c[1], c[2], r);
      if (p.empty()) return;
      if (at && p[0] < *at && *at < p[1]) p.insert(p.begin() + 1, *at);
      const Conic_id id = new_id();
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        emit(X_monotone_curve_2(Curve_2(typename Rat_kernel::Segment_2(
                                    Rat_point_2(p[i].first, p[i].second),
                                    Rat_point_2(p[i + 1].first, p[i + 1].second))),
                                id),
             out);
      return;
    }
    std::vector<std::pair<Algebraic, Algebraic>> p = chord(l.a, l.b, l.c, r);
    if (p.empty()) return;
    if (at) {
      const std::pair<Algebraic, Algebraic> m(Algebraic(at->first), Algebraic(at->second));
      if (p[0] < m && m < p[1]) p.insert(p.begin() + 1, m);
    }
    // Lines with irrational coefficients: the traits' "special segments".
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      emit(X_monotone_curve_2(l.a, l.b, l.c, Alg_point_2(p[i].first, p[i].second),
                              Alg_point_2(p[i + 1].first, p[i + 1].second)),
           out);
  }

  /// Line pairs (crossing or parallel), a double line, a single point or nothing.
  template <class OutputIterator>
  void clip_degenerate(const std::array<Rational, 6>& q, const Rat_box& r,
                       OutputIterator& out) const {
    const Rational &A = q[0], &B = q[1], &C = q[2], &D = q[3], &E = q[4], &F = q[5];
    const Rational delta = B * B - 4 * A * C;
    const Sign s = CGAL::sign(delta);
    if (s != ZERO) { // a centre: the point, or where the two lines cross
      const Rational x0 = (B * E - 2 * C * D) / -delta, y0 = (B * D - 2 * A * E) / -delta;
      if (s == NEGATIVE) {
        if (!(x0 < r.x0) && !(r.x1 < x0) && !(y0 < r.y0) && !(r.y1 < y0))
          *out++ = Curve_or_point(Point_2(Algebraic(x0), Algebraic(y0)));
        return;
      }
      const std::pair<Rational, Rational> centre(x0, y0);
      if (is_zero(C)) { // x (A x + B y) = 0 around the centre: one line is vertical
        clip_line(rational_line(1, 0, -x0), r, centre, out);
        clip_line(rational_line(A, B, -(A * x0 + B * y0)), r, centre, out);
        return;
      }
      // y - y0 = m (x - x0) with C m^2 + B m + A = 0
      if (const boost::optional<std::vector<Rational>> ms = rational_roots(C, B, A)) {
        for (const Rational& m : *ms) clip_line(rational_line(m, -1, y0 - m * x0), r, centre, out);
        return;
      }
      for (const Algebraic& m : real_roots(C, B, A))
        clip_line({m, Algebraic(-1), Algebraic(y0) - m * Algebraic(x0), boost::none}, r,
                  centre, out);
      return;
    }
    // A perfect square quadratic part: the lines x + beta y = v with A v^2 + D v + F = 0,
    // beta = B / 2A, or y = v with C v^2 + E v + F = 0 when A = 0 (then B = 0 and D = 0).
    const bool horizontal = is_zero(A);
    const Rational la = horizontal ? Rational(0) : Rational(1),
                   lb = horizontal ? Rational(1) : B / (2 * A);
    const Rational &a2 = horizontal ? C : A, &a1 = horizontal ? E : D;
    if (const boost::optional<std::vector<Rational>> vs = rational_roots(a2, a1, F)) {
      for (const Rational& v : *vs) clip_line(rational_line(la, lb, -v), r, boost::none, out);
      return;
    }
    for (const Algebraic& v : real_roots(a2, a1, F))
      clip_line({Algebraic(la), Algebraic(lb), -v, boost::none}, r, boost::none, out);
  }

  /// A non-degenerate conic: x-monotone pieces between consecutive critical x-values.
  template <class OutputIterator>
  void clip_smooth(const std::array<Rational, 6>& q, const Rat_box& r,
                   OutputIterator& out) const {
    const Rational &A = q[0], &B = q[1], &C = q[2], &D = q[3], &E = q[4], &F = q[5];
    const bool two_branches = !is_zero(C);
    // y on a branch (-1, +1 when C != 0, else 0) at a rational x where it is defined.
    // With C != 0 the discriminant in y is disc(x) = (B x + E)^2 - 4 C (A x^2 + D x + F).
    const Rational d2 = B * B - 4 * A * C, d1 = 2 * B * E - 4 * C * D, d0 = E * E - 4 * C * F;
    auto disc = [&](const Rational& x) { return (d2 * x + d1) * x + d0; };
    auto y_at = [&](int s, const Rational& x) -> Algebraic {
      if (!two_branches) return Algebraic(-((A * x + D) * x + F) / (B * x + E));
      return (Algebraic(-(B * x + E)) + Algebraic(s) * sqrt_of(disc(x))) / Algebraic(2 * C);
    };
    auto branch = [&](const Alg_point_2& p) {
      if (!two_branches) return 0;
      return int(CGAL::sign(Algebraic(2 * C) * p.y() + Algebraic(B) * p.x() + Algebraic(E)));
    };

    const Algebraic x0(r.x0), x1(r.x1), y0(r.y0), y1(r.y1);
    std::vector<Special> specials;
    auto add = [&](const Alg_point_2& p) { specials.push_back({p, branch(p)}); };
    std::vector<Algebraic> critical; // vertical tangencies (C != 0) or the asymptote (C == 0)
    for (const Rational& x : {r.x0, r.x1})
      for (const Algebraic& y : real_roots(C, B * x + E, (A * x + D) * x + F))
        if (!(y < y0) && !(y1 < y)) add(Alg_point_2(Algebraic(x), y));
    for (const Rational& y : {r.y0, r.y1})
      for (const Algebraic& x : real_roots(A, B * y + D, (C * y + E) * y + F))
        if (x0 < x && x < x1) add(Alg_point_2(x, Algebraic(y)));
    if (two_branches) {
      for (const Algebraic& x : real_roots(d2, d1, d0))
        if (x0 < x && x < x1) {
          add(Alg_point_2(x, -(Algebraic(B) * x + Algebraic(E)) / Algebraic(2 * C)));
          critical.push_back(x);
        }
    } else if (!is_zero(B)) {
      const Algebraic x(-E / B);
      if (x0 < x && x < x1) critical.push_back(x);
    }

    const Conic_id id = new_id();
    for (int s : two_branches ? std::vector<int>{-1, 1} : std::vector<int>{0}) {
      std::vector<Algebraic> xs = critical;
      xs.push_back(x0);
      xs.push_back(x1);
      for (const Special& sp : specials)
        if (sp.branch == 0 || sp.branch == s) xs.push_back(sp.p.x());
      std::sort(xs.begin(), xs.end());
      xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        // On (xs[i], xs[i+1]) the branch is defined everywhere or nowhere and stays inside
        // or outside the box: one rational sample decides.
        const Rational m = rational_between(xs[i], xs[i + 1]);
        if (two_branches && CGAL::sign(disc(m)) != POSITIVE) continue;
        const Algebraic y = y_at(s, m);
        if (!(y0 < y && y < y1)) continue;
        const Alg_point_2 p = end_point(specials, xs[i], s),
                          t = end_point(specials, xs[i + 1], s);
        const Orientation o =
            Alg_kernel().orientation_2_object()(p, Alg_point_2(Algebraic(m), y), t);
        if (o == COLLINEAR) throw Backend_error("conic backend: a flat arc on a smooth conic");
        const Arc_2 arc(q, o, p, t);
        if (!arc.is_valid())
          throw Backend_error("conic backend: Arr_conic_traits_2 rejected an arc of the conic");
        emit(X_monotone_curve_2(arc, id), out);
      }
    }
  }

  /// The special point at abscissa x on branch s: a piece inside the box ends at a crossing
  /// with the box boundary or at a vertical tangency.
  static Alg_point_2 end_point(const std::vector<Special>& specials, const Algebraic& x, int s) {
    for (const Special& sp : specials)
      if ((sp.branch == 0 || sp.branch == s) && sp.p.x() == x) return sp.p;
    throw Backend_error("conic backend: an arc inside the box has no computed end point");
  }

  Arr_traits traits_;
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
