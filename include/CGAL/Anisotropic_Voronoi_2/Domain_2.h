// The domain Omega of Section 9: the regions a PSLG's segments enclose, minus its holes.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_DOMAIN_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_DOMAIN_2_H

#include <CGAL/Anisotropic_Voronoi_2/Pslg_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Linear_form_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/convex_hull_2.h>

#include <boost/optional.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Omega as Triangle's `-p` defines it: the bounded faces of the arrangement of the input
 * segments (with the convex hull edges added for `-c`), except the faces that contain a hole
 * point. Each face of Omega carries the attribute of the region point inside it (0 when none).
 * Point membership is exact, for rational points and for the algebraic points of a Voronoi
 * diagram alike: it is a parity count of crossings with the boundary edges (those with Omega on
 * one side only), so it needs nothing but the signs of linear forms at the point.
 */
template <class K>
class Domain_2 {
public:
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef internal::Linear_form_2<FT> Linear_form; ///< a x + b y + c

  explicit Domain_2(const Pslg_2<K>& pslg) {
    std::vector<typename Traits::X_monotone_curve_2> curves;
    for (const auto& s : pslg.segments)
      curves.emplace_back(pslg.vertices[s[0]], pslg.vertices[s[1]]);
    if (pslg.convex_hull || pslg.segments.empty()) {
      std::vector<Point_2> hull;
      CGAL::convex_hull_2(pslg.vertices.begin(), pslg.vertices.end(), std::back_inserter(hull));
      for (std::size_t i = 0; hull.size() > 1 && i < hull.size(); ++i)
        curves.emplace_back(hull[i], hull[(i + 1) % hull.size()]);
    }
    CGAL::insert(arr_, curves.begin(), curves.end());
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f)
      f->set_data(Face_info{!f->is_unbounded(), 0});
    const Arr_naive_point_location<Arrangement> pl(arr_);
    for (const Point_2& h : pslg.holes)
      if (auto f = face_at(pl, h)) arr_.non_const_handle(*f)->set_data(Face_info{false, 0});
    for (const auto& r : pslg.regions)
      if (auto f = face_at(pl, r.point))
        arr_.non_const_handle(*f)->set_data(Face_info{(*f)->data().inside, r.attribute});
    for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
      const bool a = e->face()->data().inside, b = e->twin()->face()->data().inside;
      const Point_2 &p = e->source()->point(), &q = e->target()->point();
      if (a || b) closure_edges_.push_back(closure_edge(p, q));
      if (a != b && p.y() != q.y()) boundary_edges_.push_back(boundary_edge(p, q));
    }
  }

  /*!
   * Where the point lies: ON_BOUNDED_SIDE (inside Omega), ON_BOUNDARY (on a segment that bounds
   * or crosses Omega), ON_UNBOUNDED_SIDE. `sign_at(l)` must return the exact sign of the linear
   * form l at the point; the point itself is never needed.
   */
  template <class SignAt>
  Bounded_side side(const SignAt& sign_at) const {
    for (const Closure_edge& e : closure_edges_)
      if (sign_at(e.line) == ZERO && sign_at(e.x_lo) != NEGATIVE && sign_at(e.x_hi) != POSITIVE &&
          sign_at(e.y_lo) != NEGATIVE && sign_at(e.y_hi) != POSITIVE)
        return ON_BOUNDARY;
    bool odd = false; // crossings of the ray towards +x, counting edges half-open in y
    for (const Boundary_edge& e : boundary_edges_)
      if (sign_at(e.y_lo) != NEGATIVE && sign_at(e.y_hi) == NEGATIVE &&
          sign_at(e.left) == POSITIVE) // strictly left of the upward edge
        odd = !odd;
    return odd ? ON_BOUNDED_SIDE : ON_UNBOUNDED_SIDE;
  }

  /// The same for a rational point.
  Bounded_side side(const Point_2& p) const {
    return side([&p](const Linear_form& l) { return l.sign_at(p.x(), p.y()); });
  }

  /// The attribute of the region of Omega containing p (0 outside every region point's face).
  double attribute(const Point_2& p) const {
    const Arr_naive_point_location<Arrangement> pl(arr_);
    const auto f = face_at(pl, p);
    return f ? (*f)->data().attribute : 0;
  }

private:
  struct Face_info {
    bool inside;
    double attribute;
  };
  typedef Arr_segment_traits_2<K> Traits;
  typedef Arrangement_2<Traits, Arr_face_extended_dcel<Traits, Face_info>> Arrangement;

  // The face whose interior contains p, if any (hole and region points must not lie on segments).
  template <class PL>
  static boost::optional<typename Arrangement::Face_const_handle> face_at(const PL& pl, const Point_2& p) {
    const auto obj = pl.locate(p);
    if (const auto* f = boost::get<typename Arrangement::Face_const_handle>(&obj)) return *f;
    return boost::none;
  }

  // x = c (coord 0) or y = c (coord 1), as the form coordinate - c.
  static Linear_form axis(int coord, const FT& c) {
    return coord == 0 ? Linear_form(FT(1), FT(0), -c) : Linear_form(FT(0), FT(1), -c);
  }
  // Positive to the left of p -> q.
  static Linear_form line(const Point_2& p, const Point_2& q) {
    const FT dx = q.x() - p.x(), dy = q.y() - p.y();
    return Linear_form(-dy, dx, dy * p.x() - dx * p.y());
  }

  // A segment of the closure of Omega: its line and the forms of its bounding box.
  struct Closure_edge {
    Linear_form line, x_lo, x_hi, y_lo, y_hi;
  };
  static Closure_edge closure_edge(const Point_2& p, const Point_2& q) {
    return {line(p, q), axis(0, (std::min)(p.x(), q.x())), axis(0, (std::max)(p.x(), q.x())),
            axis(1, (std::min)(p.y(), q.y())), axis(1, (std::max)(p.y(), q.y()))};
  }
  // A non-horizontal edge of Omega's boundary, oriented upwards.
  struct Boundary_edge {
    Linear_form y_lo, y_hi, left;
  };
  static Boundary_edge boundary_edge(const Point_2& p, const Point_2& q) {
    const bool up = p.y() < q.y();
    const Point_2 &lo = up ? p : q, &hi = up ? q : p;
    return {axis(1, lo.y()), axis(1, hi.y()), line(lo, hi)};
  }

  Arrangement arr_;
  std::vector<Closure_edge> closure_edges_;
  std::vector<Boundary_edge> boundary_edges_; // the horizontal ones cross no ray towards +x
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
