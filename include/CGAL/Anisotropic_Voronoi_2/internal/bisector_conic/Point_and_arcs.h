// The point, x-monotone arc and curve types of Bisector_conic_traits_2.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_POINT_AND_ARCS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_POINT_AND_ARCS_H

#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Y_formula.h>

#include <memory>
#include <utility>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace bisector_conic {

/*!
 * An exact point: its x is a real algebraic number (rational, or a root of a resultant of
 * two of our curves, of degree <= 4), its y a `Y_formula` of x (the branch of a curve it lies
 * on). Enclosing intervals of both are cached. Copies share one representation.
 */
class Point_2 {
  struct Rep {
    Algebraic_x x;
    Y_formula y;
    Interval iy;
    std::shared_ptr<const Conic_2> f, g; // two curves through the point, if known
    mutable boost::optional<Interval> tight_iy; // (on first use)
  };

public:
  Point_2() : rep_(origin()) {}
  Point_2(const Rational& x, const Rational& y) : rep_(rational_rep(x, y)) {}
  /// The point (x, y(x)). On a graph y = -y0/y1 at a rational x, y is rational but stays a
  /// formula: canonicalising that fraction of some hundred bits cost a sixth of a loose
  /// diagram of one metric (lines for bisectors), and only exact fallbacks need y.
  Point_2(const Algebraic_x& x, const Y_formula& y) : Point_2(x, y, nullptr, nullptr) {}
  /// The same, for a common point of the curves f and g (so that conics through all their
  /// common points are recognised: see vanishes()).
  Point_2(const Algebraic_x& x, const Y_formula& y, std::shared_ptr<const Conic_2> f,
          std::shared_ptr<const Conic_2> g)
    : rep_(std::make_shared<const Rep>(Rep{x, y, y(x.interval), std::move(f), std::move(g), boost::none})) {}

  const Algebraic_x& x() const { return rep_->x; }
  const Y_formula& y() const { return rep_->y; }
  const Interval& x_interval() const { return rep_->x.interval; }
  const Interval& y_interval() const { return rep_->iy; }
  /// The same, as tight as y's rational value would give it (a point when y is a double)
  /// where x is rational on a graph, made on first use: for the diagrams and the mesher,
  /// which round Voronoi vertices (the filters above take y_interval()).
  const Interval& tight_y_interval() const {
    if (!rep_->tight_iy) rep_->tight_iy = tight_enclosure();
    return *rep_->tight_iy;
  }
  /// Whether h vanishes here because it is a combination of two curves through the point:
  /// at a Voronoi vertex of sites u, v, w on the bisectors of (u, v) and (v, w), the third
  /// bisector d_u^2 - d_w^2 is their sum. (False says nothing.)
  bool vanishes(const Conic_2& h) const { return rep_->f && is_combination(h, *rep_->f, *rep_->g); }
  /// Whether this is the common point of its two curves above its x, a certified simple root
  /// of their resultant (as `Intersect_2` makes it): then the only common point there.
  bool is_simple_common_point() const {
    const auto c = rep_->x.curves();
    return rep_->f && c.first == rep_->f.get() && c.second == rep_->g.get();
  }
  /// The same representation (hence the same point).
  bool is_identical(const Point_2& o) const { return rep_ == o.rep_; }
  std::pair<double, double> to_double() const {
    return {CGAL::to_double(rep_->x.interval), CGAL::to_double(rep_->iy)};
  }

private:
  Interval tight_enclosure() const {
    const Algebraic_x& x = rep_->x;
    const Y_formula& y = rep_->y;
    if (!x.rational || y.is_constant() || y.branch() != 0) return rep_->iy;
    Integer a, b;
    y.fraction_at(x.rational_value(), a, b);
    if (is_negative(b)) {
      a = -a;
      b = -b;
    }
    return Interval(internal::to_interval_exact(a.mpz(), b.mpz()));
  }
  static std::shared_ptr<const Rep> rational_rep(const Rational& x, const Rational& y) {
    const Y_formula c(y);
    const Interval iy = c(Interval(0)); // (the constant's enclosure, made once)
    return std::make_shared<const Rep>(Rep{Algebraic_x(x), c, iy, nullptr, nullptr, iy});
  }
  static const std::shared_ptr<const Rep>& origin() {
    static const std::shared_ptr<const Rep> o =
        std::make_shared<const Rep>(Rep{Algebraic_x(Rational(0)), Y_formula(Rational(0)), Interval(0), nullptr, nullptr, Interval(0)});
    return o;
  }
  std::shared_ptr<const Rep> rep_;
};

/// Exact sign of the conic f at p: intervals first, then zero if p.vanishes(f), then exactly.
inline Sign sign_of_conic_at(const Conic_2& f, const Point_2& p) {
  if (!Bisector_conic_filter::exact_only()) {
    const Interval v = f.value(p.x_interval(), p.y_interval());
    if (v.inf() > 0) return POSITIVE;
    if (v.sup() < 0) return NEGATIVE;
    if (p.vanishes(f)) return ZERO;
  }
  Bisector_conic_filter::count_failure();
  Polynomial_1 u, v, w;
  int s;
  p.y().polynomials(u, v, w, s);
  // v^2 f(x, y) = [c (u^2 + s^2 w) + y1 u v + y0 v^2] + s sqrt(w) [2 c u + y1 v]
  const Polynomial_1 c(f.y2());
  const Polynomial_1 a = c * (u * u + Polynomial_1(Integer(s * s)) * w) + f.y1() * u * v +
                         f.y0() * v * v;
  const Polynomial_1 b = Polynomial_1(Integer(s)) * (Polynomial_1(2) * c * u + f.y1() * v);
  return sign_sqrt(a, b, w, p.x());
}

inline std::ostream& operator<<(std::ostream& os, const Point_2& p) {
  return os << "(" << p.to_double().first << ", " << p.to_double().second << ")";
}

/*!
 * An x-monotone arc: a branch of its supporting conic between two points (left() before
 * right() in xy order), or a vertical segment on a vertical line of its support.
 */
class X_monotone_curve_2 {
public:
  X_monotone_curve_2() = default;
  /// The branch y of its conic between left and right.
  X_monotone_curve_2(const Y_formula& y, const Point_2& left, const Point_2& right)
    : support_(y.conic()), y_(y), vertical_(false), left_(left), right_(right) {}
  /// A vertical segment of a vertical line contained in support.
  X_monotone_curve_2(std::shared_ptr<const Conic_2> support, const Point_2& bottom,
                     const Point_2& top)
    : support_(std::move(support)), vertical_(true), left_(bottom), right_(top) {}

  const std::shared_ptr<const Conic_2>& support() const { return support_; }
  /// The branch (not for vertical arcs).
  const Y_formula& y() const { return y_; }
  bool is_vertical() const { return vertical_; }
  const Point_2& left() const { return left_; }
  const Point_2& right() const { return right_; }
  X_monotone_curve_2 with_ends(const Point_2& l, const Point_2& r) const {
    X_monotone_curve_2 c(*this);
    c.left_ = l;
    c.right_ = r;
    return c;
  }

private:
  std::shared_ptr<const Conic_2> support_;
  Y_formula y_;
  bool vertical_ = false;
  Point_2 left_, right_;
};

inline std::ostream& operator<<(std::ostream& os, const X_monotone_curve_2& c) {
  return os << c.left() << " -- " << c.right();
}

/*!
 * A curve: the zero set of a conic inside a closed axis-parallel box (a segment is the line
 * through its ends inside their bounding box).
 */
class Curve_2 {
public:
  Curve_2() = default;
  Curve_2(std::shared_ptr<const Conic_2> conic, const Rational& xmin, const Rational& ymin,
          const Rational& xmax, const Rational& ymax)
    : conic_(std::move(conic)), xmin_(xmin), ymin_(ymin), xmax_(xmax), ymax_(ymax) {
    CGAL_precondition(xmin <= xmax && ymin <= ymax);
  }
  /// The segment [p, q] of rational points, p != q.
  static Curve_2 segment(const Rational& px, const Rational& py, const Rational& qx,
                         const Rational& qy) {
    CGAL_precondition(px != qx || py != qy);
    // (qy - py)(x - px) - (qx - px)(y - py) = 0, scaled to integers
    const Rational d = qy - py, e = px - qx, f = -(d * px + e * py);
    Integer l(1);
    for (const Rational* r : {&d, &e, &f}) mpz_lcm(l.mpz(), l.mpz(), r->denominator().mpz());
    auto z = [&l](const Rational& r) { return r.numerator() * (l / r.denominator()); };
    return Curve_2(std::make_shared<const Conic_2>(std::array<Integer, 6>{
                       {Integer(0), Integer(0), Integer(0), z(d), z(e), z(f)}}),
                   (std::min)(px, qx), (std::min)(py, qy), (std::max)(px, qx), (std::max)(py, qy));
  }

  const std::shared_ptr<const Conic_2>& conic() const { return conic_; }
  const Rational& xmin() const { return xmin_; }
  const Rational& ymin() const { return ymin_; }
  const Rational& xmax() const { return xmax_; }
  const Rational& ymax() const { return ymax_; }

private:
  std::shared_ptr<const Conic_2> conic_;
  Rational xmin_, ymin_, xmax_, ymax_;
};

} // namespace bisector_conic
} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
