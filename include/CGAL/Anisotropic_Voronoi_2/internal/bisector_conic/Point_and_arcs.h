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
  };

public:
  Point_2() : rep_(origin()) {}
  Point_2(const Rational& x, const Rational& y)
    : rep_(std::make_shared<const Rep>(Rep{Algebraic_x(x), Y_formula(y), to_ia(y)})) {}
  /// The point (x, y(x)). A graph y = -y0/y1 at a rational x gives a rational point.
  Point_2(const Algebraic_x& x, const Y_formula& y) {
    if (x.rational && !y.is_constant() && y.branch() == 0) {
      const Rational xq = x.rational_value();
      const Rational yq = -evaluate(y.conic()->y0(), xq) / evaluate(y.conic()->y1(), xq);
      rep_ = std::make_shared<const Rep>(Rep{x, Y_formula(yq), to_ia(yq)});
    } else {
      rep_ = std::make_shared<const Rep>(Rep{x, y, y(x.interval)});
    }
  }

  const Algebraic_x& x() const { return rep_->x; }
  const Y_formula& y() const { return rep_->y; }
  const Interval& x_interval() const { return rep_->x.interval; }
  const Interval& y_interval() const { return rep_->iy; }
  /// The same representation (hence the same point).
  bool is_identical(const Point_2& o) const { return rep_ == o.rep_; }
  std::pair<double, double> to_double() const {
    return {CGAL::to_double(rep_->x.interval), CGAL::to_double(rep_->iy)};
  }

private:
  static const std::shared_ptr<const Rep>& origin() {
    static const std::shared_ptr<const Rep> o =
        std::make_shared<const Rep>(Rep{Algebraic_x(Rational(0)), Y_formula(Rational(0)), Interval(0)});
    return o;
  }
  std::shared_ptr<const Rep> rep_;
};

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
