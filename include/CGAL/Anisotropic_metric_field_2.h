// Metric tensor fields: the metric M(p) a mesher asks for at each point (models of the
// concept AnisotropicMetricField_2).
#ifndef CGAL_ANISOTROPIC_METRIC_FIELD_2_H
#define CGAL_ANISOTROPIC_METRIC_FIELD_2_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

// A double in the fewest significant digits that read back as the same double, so that error
// messages show 0.1 rather than 0.10000000000000001.
inline std::string shortest_decimal(double x) {
  std::ostringstream os;
  for (int digits = 6; digits <= 17; ++digits) {
    os.str("");
    os << std::setprecision(digits) << x;
    if (!std::isfinite(x) || std::strtod(os.str().c_str(), nullptr) == x) break;
  }
  return os.str();
}

// "(x, y)", for reporting a query point in an error message.
template <class Point_2>
std::string point_to_string(const Point_2& p) {
  return "(" + shortest_decimal(CGAL::to_double(p.x())) + ", " +
         shortest_decimal(CGAL::to_double(p.y())) + ")";
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The same metric everywhere. A model of `AnisotropicMetricField_2`.
 */
template <class K>
class Constant_metric_field_2 {
public:
  typedef K Kernel;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef typename K::Point_2 Point_2;

  /// The field equal to `metric` everywhere; `name` names it in messages.
  explicit Constant_metric_field_2(const Metric_2& metric = Metric_2(),
                                   const std::string& name = "constant")
    : metric_(metric), name_(name) {}

  /// Returns the metric, whatever `p`.
  Metric_2 operator()(const Point_2& /*p*/) const { return metric_; }
  std::string name() const { return name_; }
  const Metric_2& metric() const { return metric_; }

private:
  Metric_2 metric_;
  std::string name_;
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A metric field given by a function of double coordinates returning the entries
 * \f$ (m_{11}, m_{12}, m_{22}) \f$ in double, such as the analytic fields of
 * `CGAL::Anisotropic_Voronoi_2::make_metric_field()`. A model of `AnisotropicMetricField_2`.
 *
 * Rounding rule: doubles in, exact rationals out. The query point is converted with
 * `CGAL::to_double()`, the function is evaluated in double, and its three results are
 * converted <em>exactly</em> to `FT` (`Anisotropic_metric_2::from_doubles()`). The field is
 * therefore a deterministic function of the point: the same point always gives the same exact
 * metric, so every predicate the mesher evaluates on it is exact and reproducible. Positive
 * definiteness is checked exactly on the converted entries.
 *
 * A non-finite or non positive definite result throws
 * `CGAL::Anisotropic_Voronoi_2::Invalid_metric_error` whose message names the field and the
 * point, e.g. `metric field 'polar1' at (0, 0): metric has a non-finite entry`.
 */
template <class K>
class Function_metric_field_2 {
public:
  typedef K Kernel;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef typename K::Point_2 Point_2;
  /// `(x, y) -> (m11, m12, m22)`.
  typedef std::function<std::array<double, 3>(double, double)> Function;

  /// The field `f`; `name` names it in error messages.
  Function_metric_field_2(Function f, const std::string& name)
    : f_(std::move(f)), name_(name) {}

  /// Returns the exact conversion of `f(to_double(p.x()), to_double(p.y()))`.
  Metric_2 operator()(const Point_2& p) const {
    const std::array<double, 3> m = f_(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    try {
      return Metric_2::from_doubles(m[0], m[1], m[2]);
    } catch (const Anisotropic_Voronoi_2::Invalid_metric_error& e) {
      // The message is built only on failure: evaluation is on the mesher's hot path.
      throw Anisotropic_Voronoi_2::Invalid_metric_error(
          "metric field '" + name_ + "' at " + Anisotropic_Voronoi_2::internal::point_to_string(p) +
          ": " + e.what());
    }
  }
  std::string name() const { return name_; }

private:
  Function f_;
  std::string name_;
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The field \f$ M'(p) = (\det M(p))^{-1/2} M(p) \f$ of Section 9 of Labelle and Shewchuk,
 * which keeps the directions and the angles of a field `Field` (a model of
 * `AnisotropicMetricField_2`) and gives every point the same area scale. A model of
 * `AnisotropicMetricField_2`.
 *
 * \f$ (\det M)^{-1/2} \f$ is irrational in general, so the factor is rounded, and only the
 * factor: \f$ c = 1/\sqrt{\det M} \f$ is computed in double from `CGAL::to_double()` of the
 * exact determinant, converted exactly to `FT`, and the result is \f$ c M \f$ computed exactly.
 * \f$ M' \f$ is thus exactly a positive multiple of \f$ M \f$ (the same angles, positive
 * definite), and \f$ \det M' = 1 \f$ up to the rounding of \f$ c \f$ (a few units in the last
 * place of a double). A determinant outside the range of double, for which \f$ c \f$ is zero or
 * infinite, throws `CGAL::Anisotropic_Voronoi_2::Invalid_metric_error`.
 */
template <class Field>
class Determinant_normalized_metric_field_2 {
public:
  typedef typename Field::Kernel Kernel;
  typedef Anisotropic_metric_2<Kernel> Metric_2;
  typedef typename Kernel::Point_2 Point_2;
  typedef typename Kernel::FT FT;

  explicit Determinant_normalized_metric_field_2(const Field& field = Field()) : field_(field) {}

  /// Returns \f$ c\,M(p) \f$ with \f$ c \f$ the double nearest \f$ (\det M(p))^{-1/2} \f$.
  Metric_2 operator()(const Point_2& p) const {
    const Metric_2 m = field_(p);
    const double c = 1.0 / std::sqrt(CGAL::to_double(m.determinant()));
    if (!(c > 0) || !std::isfinite(c))
      throw Anisotropic_Voronoi_2::Invalid_metric_error(
          "metric field '" + name() + "' at " + Anisotropic_Voronoi_2::internal::point_to_string(p) +
          ": determinant " + Anisotropic_Voronoi_2::internal::shortest_decimal(
                                 CGAL::to_double(m.determinant())) +
          " cannot be normalized in double");
    const FT cq(c);
    return Metric_2(cq * m.m11(), cq * m.m12(), cq * m.m22());
  }
  /// `normalized(NAME)`, with `NAME` the name of the wrapped field.
  std::string name() const { return "normalized(" + field_.name() + ")"; }
  /// The wrapped field \f$ M \f$.
  const Field& field() const { return field_; }

private:
  Field field_;
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A type-erased metric field: any model of `AnisotropicMetricField_2` on the kernel `K`, or a
 * function with a name, so that a program can choose the field at run time (see
 * `CGAL::Anisotropic_Voronoi_2::make_metric_field()`). Itself a model of
 * `AnisotropicMetricField_2`. Copies share nothing but what the wrapped field shares.
 */
template <class K>
class Any_metric_field_2 {
public:
  typedef K Kernel;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef typename K::Point_2 Point_2;
  typedef std::function<Metric_2(const Point_2&)> Function;

  /// The identity field, named `identity`.
  Any_metric_field_2() : f_(Constant_metric_field_2<K>()), name_("identity") {}

  /// The field `f`, named `name`.
  Any_metric_field_2(Function f, const std::string& name) : f_(std::move(f)), name_(name) {}

  /// Wraps a copy of `field`, a model of `AnisotropicMetricField_2` with the same kernel.
  template <class Field, class = std::enable_if_t<
                             !std::is_same<std::decay_t<Field>, Any_metric_field_2>::value>>
  Any_metric_field_2(const Field& field) : f_(field), name_(field.name()) {
    static_assert(std::is_same<typename Field::Metric_2, Metric_2>::value,
                  "the wrapped field must have the same kernel");
  }

  Metric_2 operator()(const Point_2& p) const { return f_(p); }
  std::string name() const { return name_; }

private:
  Function f_;
  std::string name_;
};

} // namespace CGAL

#endif
