// Envelope_3 traits for the paraboloids z_v(p) = (p-v)^T M_v (p-v) over a bounding box.
// Their lower envelope projects to the anisotropic Voronoi diagram (Section 3).
#ifndef CGAL_ANISOTROPIC_VORONOI_2_ENV_PARABOLOID_TRAITS_3_H
#define CGAL_ANISOTROPIC_VORONOI_2_ENV_PARABOLOID_TRAITS_3_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Object.h>

#include <boost/optional.hpp>

#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/// The paraboloid of one site over `domain`, a rectangle of the box that contains the site's
/// whole cell (see internal::Cell_bounds). `index` is the site's position in the input; it is
/// how faces of the diagram name their owner.
template <class K>
struct Paraboloid_3 {
  typedef Anisotropic_site_2<K> Site_2;
  std::size_t index;
  Site_2 site;
  typename K::Iso_rectangle_2 domain;
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `EnvelopeTraits_3`
 *
 * Envelope traits on top of a backend (model of
 * `AnisotropicVoronoiBackend_2`), from whose arrangement traits it derives. Every question the
 * envelope algorithm asks reduces to the sign of a bisector polynomial
 * f = z_1 - z_2 = d_1^2 - d_2^2 at an exact point of the arrangement:
 * - at a point or over a curve: the sign of f there (over a curve: at an interior point, since
 *   a curve that is not part of the bisector never meets it in its interior);
 * - just above (or left of) a curve on the bisector: f is quadratic, so
 *   f(p + e t) = f(p) + e (grad f . t) + e^2 (t^T H t / 2) exactly, and the sign is that of the
 *   first non-zero term with t = (0,1) above, (-1,0) left (CGAL's "above" for vertical curves).
 */
template <class Backend, class K>
class Env_paraboloid_traits_3 : public Backend::Arr_traits {
public:
  typedef typename Backend::Arr_traits Base;
  typedef Env_paraboloid_traits_3<Backend, K> Self;
  typedef typename Base::Point_2 Point_2;
  typedef typename Base::X_monotone_curve_2 X_monotone_curve_2;
  typedef typename Base::Multiplicity Multiplicity;
  typedef typename K::FT FT;
  typedef typename K::Iso_rectangle_2 Box_2;
  typedef Anisotropic_voronoi_traits_2<K> Geometry;
  typedef typename Geometry::Conic_coefficients Conic_coefficients;
  typedef Paraboloid_3<K> Surface_3;
  typedef Paraboloid_3<K> Xy_monotone_surface_3;

  Env_paraboloid_traits_3() : box_(typename K::Point_2(0, 0), typename K::Point_2(1, 1)) {}
  Env_paraboloid_traits_3(const Box_2& box, const Backend& backend = Backend())
    : box_(box), backend_(backend) {}

  const Box_2& box() const { return box_; }
  const Backend& backend() const { return backend_; }

  /// d_1^2 - d_2^2: negative where s1 is lower.
  static Conic_coefficients bisector(const Surface_3& s1, const Surface_3& s2) {
    return Geometry().construct_bisector_coefficients_2_object()(s1.site, s2.site);
  }

  /// A paraboloid over a box is already xy-monotone.
  struct Make_xy_monotone_3 {
    template <class OutputIterator>
    OutputIterator operator()(const Surface_3& s, bool, OutputIterator o) const {
      *o++ = s;
      return o;
    }
  };

  /// The sides of the surface's domain, which lies on their positive (above / left) or
  /// negative side.
  struct Construct_projected_boundary_2 {
    const Self* t;
    template <class OutputIterator>
    OutputIterator operator()(const Xy_monotone_surface_3& s, OutputIterator o) const {
      for (const auto& side : t->backend_.box_sides(s.domain)) *o++ = make_object(side);
      return o;
    }
  };

  /// The bisector clipped to the common domain. Multiplicity 0 means "unknown": the envelope
  /// algorithm then asks which surface is lower on either side. The envelope algorithm asks
  /// again for a pair in every face where the two meet, so answers are cached.
  struct Construct_projected_intersections_2 {
    const Self* t;
    template <class OutputIterator>
    OutputIterator operator()(const Xy_monotone_surface_3& s1, const Xy_monotone_surface_3& s2,
                              OutputIterator o) const {
      const std::pair<std::size_t, std::size_t> key((std::min)(s1.index, s2.index),
                                                    (std::max)(s1.index, s2.index));
      auto it = t->intersections_->find(key);
      if (it == t->intersections_->end()) {
        std::vector<CGAL::Object> objs;
        const boost::optional<Box_2> common = overlap(s1.domain, s2.domain);
        std::vector<typename Backend::Curve_or_point> parts;
        if (common) t->backend_.clip_to_box(bisector(s1, s2), *common, std::back_inserter(parts));
        for (const auto& part : parts) {
          if (const X_monotone_curve_2* cv = boost::get<X_monotone_curve_2>(&part))
            objs.push_back(make_object(std::make_pair(*cv, Multiplicity(0))));
          else
            objs.push_back(make_object(boost::get<Point_2>(part)));
        }
        it = t->intersections_->emplace(key, std::move(objs)).first;
      }
      return std::copy(it->second.begin(), it->second.end(), o);
    }
  };

  struct Compare_z_at_xy_3 {
    const Self* t;
    Comparison_result operator()(const Point_2& p, const Surface_3& s1, const Surface_3& s2) const {
      return Comparison_result(t->backend_.sign_at(bisector(s1, s2), p));
    }
    Comparison_result operator()(const X_monotone_curve_2& cv, const Surface_3& s1,
                                 const Surface_3& s2) const {
      return (*this)(t->backend_.interior_point(cv), s1, s2);
    }
    /// Surfaces whose projections do not meet inside their common domain: compare at a point of
    /// it where they differ.
    Comparison_result operator()(const Surface_3& s1, const Surface_3& s2) const {
      const Conic_coefficients f = bisector(s1, s2);
      const Box_2 b = overlap(s1.domain, s2.domain).value_or(t->box_);
      for (int i = 1; i < 8; ++i) {
        const FT x = b.xmin() + (b.xmax() - b.xmin()) * FT(i) / FT(8);
        const Sign s = t->backend_.sign_at(f, t->backend_.point(x, (b.ymin() + b.ymax()) / 2));
        if (s != ZERO) return Comparison_result(s);
      }
      return EQUAL;
    }
  };

  struct Compare_z_at_xy_above_3 {
    const Self* t;
    Comparison_result operator()(const X_monotone_curve_2& cv, const Surface_3& s1,
                                 const Surface_3& s2) const {
      return t->compare_beside(cv, s1, s2, true);
    }
  };

  struct Compare_z_at_xy_below_3 {
    const Self* t;
    Comparison_result operator()(const X_monotone_curve_2& cv, const Surface_3& s1,
                                 const Surface_3& s2) const {
      return t->compare_beside(cv, s1, s2, false);
    }
  };

  Make_xy_monotone_3 make_xy_monotone_3_object() const { return {}; }
  Construct_projected_boundary_2 construct_projected_boundary_2_object() const { return {this}; }
  Construct_projected_intersections_2 construct_projected_intersections_2_object() const {
    return {this};
  }
  Compare_z_at_xy_3 compare_z_at_xy_3_object() const { return {this}; }
  Compare_z_at_xy_above_3 compare_z_at_xy_above_3_object() const { return {this}; }
  Compare_z_at_xy_below_3 compare_z_at_xy_below_3_object() const { return {this}; }

  /// The common part of two domains, when it has an interior.
  static boost::optional<Box_2> overlap(const Box_2& a, const Box_2& b) {
    const FT x0 = (std::max)(a.xmin(), b.xmin()), x1 = (std::min)(a.xmax(), b.xmax()),
             y0 = (std::max)(a.ymin(), b.ymin()), y1 = (std::min)(a.ymax(), b.ymax());
    if (!(x0 < x1) || !(y0 < y1)) return boost::none;
    return Box_2(typename K::Point_2(x0, y0), typename K::Point_2(x1, y1));
  }

private:
  // The sign of f just above (left of, for vertical curves) or below (right of) cv.
  Comparison_result compare_beside(const X_monotone_curve_2& cv, const Surface_3& s1,
                                   const Surface_3& s2, bool above) const {
    const Conic_coefficients f = bisector(s1, s2);
    const FT& a = f[0]; const FT& b = f[1]; const FT& c = f[2];
    const Point_2 p = backend_.interior_point(cv);
    Conic_coefficients derivative; // grad f . t, a linear polynomial
    FT second;                     // t^T H t / 2
    if (backend_.is_vertical(cv)) { // t = (-1, 0) left, (1, 0) right: -/+ f_x
      const FT s = above ? FT(-1) : FT(1);
      derivative = {FT(0), FT(0), FT(0), s * 2 * a, s * b, s * f[3]};
      second = a;
    } else {                        // t = (0, +/-1): +/- f_y
      const FT s = above ? FT(1) : FT(-1);
      derivative = {FT(0), FT(0), FT(0), s * b, s * 2 * c, s * f[4]};
      second = c;
    }
    const Sign d = backend_.sign_at(derivative, p);
    return Comparison_result(d != ZERO ? d : CGAL::sign(second));
  }

  Box_2 box_;
  Backend backend_;
  // Shared: the envelope algorithm copies its traits into every sub-algorithm.
  typedef std::map<std::pair<std::size_t, std::size_t>, std::vector<CGAL::Object>> Cache;
  std::shared_ptr<Cache> intersections_ = std::make_shared<Cache>();
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
