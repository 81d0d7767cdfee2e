// Point location among a few candidate faces and the faces around them, for the points an
// insertion of Section 8 looks for: its own site (near the site inserted before it in
// mesh-like sequences) and the left ends of the curves it inserts (in or beside the faces it
// works in). A walk from the top of the box crosses about sqrt(n) faces; the candidates and
// their neighbours hold the point in almost every case, and the walk answers the rest.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_LOCAL_POINT_LOCATION_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_LOCAL_POINT_LOCATION_H

#include <CGAL/Arr_point_location_result.h>

#include <boost/container/flat_set.hpp>
#include <boost/container/small_vector.hpp>

#include <cstddef>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/*!
 * A model of CGAL's `ArrangementPointLocation_2` (`locate()` only) that tests the bounded
 * faces of `candidates`, then their neighbours across edges ring by ring, up to
 * `max_extra_faces` more faces, and calls `fallback` when none of them holds the point in its
 * closure. A face holds p in its interior iff a vertical ray up from p crosses its boundary
 * an odd number of times, counting an arc if p's x is in the half-open range [left, right)
 * of its ends and p is below it: a ray through a vertex then counts the arcs that leave it
 * to the right, which is right whether the boundary crosses the ray there or only touches it;
 * vertical arcs count for nothing, and an arc with the face on both sides counts twice. All
 * tests are the arrangement traits' exact predicates. `Face_set` is a sorted range of
 * `Arrangement::Face_handle`.
 */
template <class Arrangement, class Fallback, class Face_set>
class Local_point_location {
  typedef Arr_point_location_result<Arrangement> Result;
  typedef typename Arrangement::Face_handle Face_handle;
  typedef typename Arrangement::Face_const_handle Face_const_handle;
  typedef typename Arrangement::Halfedge_const_handle Halfedge_const_handle;
  typedef typename Arrangement::Vertex_const_handle Vertex_const_handle;

public:
  typedef typename Arrangement::Point_2 Point_2;
  typedef typename Result::Type result_type;

  /// `candidates` is read at every call (it may grow between calls); `fallbacks`, if given,
  /// counts the calls that the fallback answered.
  Local_point_location(const Arrangement& arr, const Face_set& candidates,
                       const Fallback& fallback, std::size_t* fallbacks = nullptr,
                       std::size_t max_extra_faces = 32)
    : arr_(arr), candidates_(candidates), fallback_(fallback), fallbacks_(fallbacks),
      max_extra_(max_extra_faces) {}

  result_type locate(const Point_2& p) const {
    boost::container::flat_set<Face_const_handle, std::less<Face_const_handle>,
                               boost::container::small_vector<Face_const_handle, 64>>
        seen(candidates_.begin(), candidates_.end());
    const std::size_t limit = seen.size() + max_extra_;
    boost::container::small_vector<Face_const_handle, 32> ring(seen.begin(), seen.end()), next;
    while (!ring.empty()) {
      for (Face_const_handle f : ring) {
        result_type r;
        if (!f->is_unbounded() && holds(f, p, r)) return r;
      }
      next.clear();
      for (Face_const_handle f : ring)
        for_each_neighbour(f, [&](Face_const_handle g) {
          if (seen.size() < limit && !g->is_unbounded() && seen.insert(g).second) next.push_back(g);
        });
      ring.swap(next);
    }
    if (fallbacks_) ++*fallbacks_;
    return fallback_.locate(p);
  }

private:
  template <class F>
  static void for_each_neighbour(Face_const_handle f, F visit) {
    auto ccb = [&](typename Arrangement::Ccb_halfedge_const_circulator c) {
      const auto start = c;
      do visit(c->twin()->face()); while (++c != start);
    };
    if (!f->is_unbounded()) ccb(f->outer_ccb());
    for (auto it = f->inner_ccbs_begin(); it != f->inner_ccbs_end(); ++it) ccb(*it);
  }

  // Whether the closure of f holds p; r is then p's face, arc or vertex.
  bool holds(Face_const_handle f, const Point_2& p, result_type& r) const {
    const auto& traits = *arr_.geometry_traits();
    const auto cmp_x = traits.compare_x_2_object();
    const auto cmp_xy = traits.compare_xy_2_object();
    const auto cmp_y_at_x = traits.compare_y_at_x_2_object();
    const auto is_vertical = traits.is_vertical_2_object();
    for (auto v = f->isolated_vertices_begin(); v != f->isolated_vertices_end(); ++v)
      if (cmp_xy(p, v->point()) == EQUAL) {
        r = Result::make_result(Vertex_const_handle(v));
        return true;
      }
    bool inside = false, on_boundary = false;
    auto visit = [&](Halfedge_const_handle h) {
      const bool forward = h->direction() == ARR_LEFT_TO_RIGHT;
      const Vertex_const_handle left = forward ? h->source() : h->target();
      const Vertex_const_handle right = forward ? h->target() : h->source();
      const Comparison_result cl = cmp_x(p, left->point());
      if (cl == SMALLER) return;
      const Comparison_result cr = cmp_x(p, right->point());
      if (cr == LARGER) return;
      const Comparison_result c = cmp_y_at_x(p, h->curve());
      if (c == EQUAL) {
        on_boundary = true;
        if (cmp_xy(p, left->point()) == EQUAL) r = Result::make_result(left);
        else if (cmp_xy(p, right->point()) == EQUAL) r = Result::make_result(right);
        else r = Result::make_result(h);
        return;
      }
      if (c == SMALLER && cr == SMALLER && !is_vertical(h->curve())) inside = !inside;
    };
    auto ccb = [&](typename Arrangement::Ccb_halfedge_const_circulator c) {
      const auto start = c;
      do visit(c); while (!on_boundary && ++c != start);
    };
    ccb(f->outer_ccb());
    for (auto it = f->inner_ccbs_begin(); !on_boundary && it != f->inner_ccbs_end(); ++it) ccb(*it);
    if (on_boundary) return true;
    if (inside) r = Result::make_result(f);
    return inside;
  }

  const Arrangement& arr_;
  const Face_set& candidates_;
  const Fallback& fallback_;
  std::size_t* fallbacks_;
  std::size_t max_extra_;
};

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
