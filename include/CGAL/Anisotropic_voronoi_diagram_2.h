// The exact (true) anisotropic Voronoi diagram of Sections 3-5, restricted to a box.
#ifndef CGAL_ANISOTROPIC_VORONOI_DIAGRAM_2_H
#define CGAL_ANISOTROPIC_VORONOI_DIAGRAM_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Env_paraboloid_traits_3.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/cell_bounds.h>
#include <CGAL/Arr_trapezoid_ric_point_location.h>
#include <CGAL/envelope_3.h>

#include <boost/optional.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <vector>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The anisotropic Voronoi diagram of a set of sites (points with metrics), restricted to an
 * axis-parallel box, computed as the lower envelope of the paraboloids
 * z_v(p) = (p-v)^T M_v (p-v) with `CGAL::lower_envelope_3` and stored as the resulting
 * `CGAL::Envelope_diagram_2`: an `Arrangement_2` of exact curves whose faces, edges and
 * vertices know the sites that own them.
 *
 * `Backend` (a model of `AnisotropicVoronoiBackend_2`) chooses the arrangement traits:
 * `Anisotropic_Voronoi_2::Algebraic_segment_backend` (default) or
 * `Anisotropic_Voronoi_2::Conic_backend`.
 */
template <class K = Simple_cartesian<Gmpq>,
          class Backend = Anisotropic_Voronoi_2::Algebraic_segment_backend<K>>
class Anisotropic_voronoi_diagram_2 {
public:
  typedef K Kernel;
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef typename K::Iso_rectangle_2 Box_2;
  typedef Anisotropic_voronoi_traits_2<K> Geom_traits;
  typedef typename Geom_traits::Site_2 Site_2;
  typedef typename Geom_traits::Metric_2 Metric_2;
  typedef Anisotropic_Voronoi_2::Env_paraboloid_traits_3<Backend, K> Envelope_traits;
  /// The minimization diagram: an `Arrangement_2` whose faces, edges and vertices store the
  /// paraboloids (hence the sites) that are lowest there.
  typedef Envelope_diagram_2<Envelope_traits> Arrangement_2;
  typedef typename Arrangement_2::Point_2 Arr_point_2;
  typedef typename Arrangement_2::X_monotone_curve_2 Arr_curve_2;
  typedef typename Arrangement_2::Vertex_const_handle Vertex_const_handle;
  typedef typename Arrangement_2::Halfedge_const_handle Halfedge_const_handle;
  typedef typename Arrangement_2::Face_const_handle Face_const_handle;

  /// What keeps the dual from being a triangulation (Theorem 7), as found by wedge_report().
  struct Wedge_report {
    std::vector<Halfedge_const_handle> unwedged_arcs;
    std::vector<Vertex_const_handle> unwedged_vertices;
    std::vector<Face_const_handle> orphans;
    bool holds() const {
      return unwedged_arcs.empty() && unwedged_vertices.empty() && orphans.empty();
    }
  };

  /*!
   * Computes the diagram of [first, last) (value type Site_2) in `box`, or in the bounding box
   * of the sites enlarged by a quarter of its size on each side when no box is given.
   * Throws Anisotropic_Voronoi_2::Duplicate_site_error for two sites at one point and
   * Anisotropic_Voronoi_2::Invalid_site_error for a site outside the box or an empty input.
   */
  template <class InputIterator>
  Anisotropic_voronoi_diagram_2(InputIterator first, InputIterator last,
                                const boost::optional<Box_2>& box = boost::none)
    : sites_(first, last) {
    using namespace Anisotropic_Voronoi_2;
    if (sites_.empty()) throw Invalid_site_error("no sites");
    box_ = box ? *box : default_box(sites_);
    if (!(box_.xmin() < box_.xmax()) || !(box_.ymin() < box_.ymax()))
      throw Invalid_site_error("the bounding box is empty");
    check_sites();
    traits_ = std::make_unique<Envelope_traits>(box_);
    arr_ = std::make_unique<Arrangement_2>(traits_.get());
    const Anisotropic_Voronoi_2::internal::Cell_bounds<K> bounds(sites_, box_);
    std::vector<Paraboloid_3<K>> surfaces;
    for (std::size_t i = 0; i < sites_.size(); ++i)
      surfaces.push_back({i, sites_[i], bounds.rectangles()[i]});
    lower_envelope_3(surfaces.begin(), surfaces.end(), *arr_);
    pl_ = std::make_unique<Point_location>(static_cast<Base_arrangement&>(*arr_));
    mark_orphans();
  }

  const std::vector<Site_2>& sites() const { return sites_; }
  const Box_2& box() const { return box_; }
  const Arrangement_2& arrangement() const { return *arr_; }
  const Backend& backend() const { return traits_->backend(); }

  /// The box of the sites enlarged on every side by a quarter of its larger extent (by 1 for a
  /// single site).
  static Box_2 default_box(const std::vector<Site_2>& s) {
    FT x0 = s[0].point.x(), x1 = x0, y0 = s[0].point.y(), y1 = y0;
    for (const Site_2& v : s) {
      x0 = (std::min)(x0, v.point.x()); x1 = (std::max)(x1, v.point.x());
      y0 = (std::min)(y0, v.point.y()); y1 = (std::max)(y1, v.point.y());
    }
    FT m = (std::max)(x1 - x0, y1 - y0) / 4;
    if (m == 0) m = 1;
    return Box_2(Point_2(x0 - m, y0 - m), Point_2(x1 + m, y1 + m));
  }

  /// Indices of the sites owning a face, edge or vertex (the minimal paraboloids there).
  template <class Handle>
  std::vector<std::size_t> owners(Handle h) const {
    std::vector<std::size_t> r;
    for (auto it = h->surfaces_begin(); it != h->surfaces_end(); ++it) r.push_back(it->index);
    std::sort(r.begin(), r.end());
    return r;
  }

  /// The owner of a face inside the box. Precondition: the face is not the outer face.
  std::size_t owner(Face_const_handle f) const {
    CGAL_precondition(f->number_of_surfaces() > 0);
    return f->surfaces_begin()->index;
  }

  /// Faces inside the box (the Voronoi 2-faces).
  std::vector<Face_const_handle> voronoi_faces() const {
    std::vector<Face_const_handle> r;
    for (auto f = arr_->faces_begin(); f != arr_->faces_end(); ++f)
      if (f->number_of_surfaces() > 0) r.push_back(f);
    return r;
  }

  /// A 2-face that does not contain its site (Section 3).
  bool is_orphan(Face_const_handle f) const { return f->number_of_surfaces() > 0 && !home_.count(f); }

  std::vector<Face_const_handle> orphans() const {
    std::vector<Face_const_handle> r;
    for (Face_const_handle f : voronoi_faces())
      if (is_orphan(f)) r.push_back(f);
    return r;
  }

  /// Is the vertex on the boundary of the box?
  bool on_box_boundary(Vertex_const_handle v) const {
    // On the line x = c (coord 0) or y = c (coord 1): the linear form vanishes at the point.
    auto on = [&](const FT& c, int coord) {
      return backend().sign_at({FT(0), FT(0), FT(0), FT(coord == 0), FT(coord == 1), -c},
                               v->point()) == ZERO;
    };
    return on(box_.xmin(), 0) || on(box_.xmax(), 0) || on(box_.ymin(), 1) || on(box_.ymax(), 1);
  }

  /// Is the edge one of the pieces of the box sides?
  bool on_box_boundary(Halfedge_const_handle e) const {
    return e->face()->number_of_surfaces() == 0 || e->twin()->face()->number_of_surfaces() == 0;
  }

  /// Voronoi vertices: vertices strictly inside the box equidistant from three or more sites.
  std::vector<Vertex_const_handle> voronoi_vertices() const {
    std::vector<Vertex_const_handle> r;
    for (auto v = arr_->vertices_begin(); v != arr_->vertices_end(); ++v)
      if (v->number_of_surfaces() >= 3 && !on_box_boundary(Vertex_const_handle(v))) r.push_back(v);
    return r;
  }

  /// Voronoi arcs: edges inside the box (not on its sides), one halfedge each.
  std::vector<Halfedge_const_handle> voronoi_arcs() const {
    std::vector<Halfedge_const_handle> r;
    for (auto e = arr_->edges_begin(); e != arr_->edges_end(); ++e)
      if (!on_box_boundary(Halfedge_const_handle(e))) r.push_back(e);
    return r;
  }

  /*!
   * The sites whose cells contain p, by point location in the arrangement: one index inside a
   * face, all tied sites on an arc or a vertex. Throws Invalid_site_error outside the box.
   */
  std::vector<std::size_t> locate(const Point_2& p) const {
    if (box_.has_on_unbounded_side(p))
      throw Anisotropic_Voronoi_2::Invalid_site_error("point outside the box");
    typedef Arr_point_location_result<Base_arrangement> Result;
    const typename Result::Type obj = pl_->locate(backend().point(p.x(), p.y()));
    if (const Face_const_handle* f = Result::template assign<Face_const_handle>(&obj))
      return owners(*f);
    if (const Halfedge_const_handle* h = Result::template assign<Halfedge_const_handle>(&obj))
      return owners(*h);
    return owners(*Result::template assign<Vertex_const_handle>(&obj));
  }

  /*!
   * Checks Definition 3 on every Voronoi arc and vertex and lists the orphans. An arc owned by
   * u and v is wedged iff one interior point is in wedge(u,v) and neither line bounding the
   * wedge meets its interior; a vertex is wedged iff it lies in the wedge of every pair of its
   * owners (signs of linear forms at an algebraic point).
   */
  Wedge_report wedge_report() const {
    Wedge_report r;
    const Backend& b = backend();
    typename Geom_traits::Construct_wedge_lines_2 wedge_lines;
    const typename Envelope_traits::Has_on_wedge_2 in_wedge = traits_->has_on_wedge_2_object();
    for (Halfedge_const_handle e : voronoi_arcs()) {
      const std::vector<std::size_t> o = owners(e);
      const Arr_point_2 q = b.interior_point(e->curve());
      bool ok = true;
      for_each_pair(o, [&](std::size_t i, std::size_t j) {
        const auto f = Geom_traits().construct_bisector_coefficients_2_object()(sites_[i], sites_[j]);
        ok = ok && in_wedge(sites_[i], sites_[j], q);
        for (const auto& l : wedge_lines(sites_[i], sites_[j]))
          ok = ok && !b.line_meets_interior(l, e->curve(), f);
      });
      if (!ok) r.unwedged_arcs.push_back(e);
    }
    for (Vertex_const_handle v : voronoi_vertices())
      if (!is_wedged(v)) r.unwedged_vertices.push_back(v);
    r.orphans = orphans();
    return r;
  }

  /// Is the point of v inside wedge(u,w) for every pair u, w of its owners?
  bool is_wedged(Vertex_const_handle v) const {
    const typename Envelope_traits::Has_on_wedge_2 in_wedge = traits_->has_on_wedge_2_object();
    bool ok = true;
    for_each_pair(owners(v), [&](std::size_t i, std::size_t j) {
      ok = ok && in_wedge(sites_[i], sites_[j], v->point());
    });
    return ok;
  }

  /*!
   * The owners of the cells around a Voronoi vertex, counterclockwise, each once.
   */
  std::vector<std::size_t> owners_around(Vertex_const_handle v) const {
    std::vector<std::size_t> r;
    auto c = v->incident_halfedges(), start = c;
    do { // incident halfedges point into v and go clockwise; their faces are then ccw-ordered
      if (c->face()->number_of_surfaces() > 0) {
        const std::size_t o = owner(c->face());
        if (r.empty() || r.back() != o) r.push_back(o);
      }
    } while (--c != start);
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    return r;
  }

  /*!
   * When wedge_report() holds, the dual of the diagram in the box (Theorem 7): one
   * counterclockwise triangle (site indices) per Voronoi vertex of degree three, a fan over the
   * convex polygon of a vertex of higher degree. Vertices on the box sides are cut away, so
   * the triangles are those whose dual vertex lies inside the box. Otherwise none.
   */
  boost::optional<std::vector<std::array<std::size_t, 3>>> dual_triangulation() const {
    if (!wedge_report().holds()) return boost::none;
    std::vector<std::array<std::size_t, 3>> t;
    for (Vertex_const_handle v : voronoi_vertices()) {
      const std::vector<std::size_t> o = owners_around(v);
      for (std::size_t i = 1; i + 1 < o.size(); ++i) t.push_back({{o[0], o[i], o[i + 1]}});
    }
    return t;
  }

private:
  // Point location works on the arrangement the envelope diagram derives from.
  typedef typename Arrangement_2::Arrangement Base_arrangement;
  typedef Arr_trapezoid_ric_point_location<Base_arrangement> Point_location;

  template <class F>
  static void for_each_pair(const std::vector<std::size_t>& o, F f) {
    for (std::size_t i = 0; i < o.size(); ++i)
      for (std::size_t j = i + 1; j < o.size(); ++j) f(o[i], o[j]);
  }

  void check_sites() const {
    using namespace Anisotropic_Voronoi_2;
    std::vector<std::size_t> order(sites_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
      return sites_[a].point < sites_[b].point;
    });
    for (std::size_t i = 0; i + 1 < order.size(); ++i)
      if (sites_[order[i]].point == sites_[order[i + 1]].point)
        throw Duplicate_site_error("sites " + std::to_string((std::min)(order[i], order[i + 1])) +
                                   " and " + std::to_string((std::max)(order[i], order[i + 1])) +
                                   " are at the same point");
    for (std::size_t i = 0; i < sites_.size(); ++i)
      if (box_.has_on_unbounded_side(sites_[i].point))
        throw Invalid_site_error("site " + std::to_string(i) + " lies outside the box");
  }

  // A face is home to its site if it contains it (or, for a site on the box boundary or on
  // a vertex of the box, has it on its boundary).
  void mark_orphans() {
    typedef Arr_point_location_result<Base_arrangement> Result;
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      const typename Result::Type obj =
          pl_->locate(backend().point(sites_[i].point.x(), sites_[i].point.y()));
      if (const Face_const_handle* f = Result::template assign<Face_const_handle>(&obj)) {
        home_.insert(*f);
      } else if (const Halfedge_const_handle* h = Result::template assign<Halfedge_const_handle>(&obj)) {
        for (Face_const_handle f : {(*h)->face(), (*h)->twin()->face()})
          if (f->number_of_surfaces() > 0 && owner(f) == i) home_.insert(f);
      } else {
        const Vertex_const_handle v = *Result::template assign<Vertex_const_handle>(&obj);
        auto c = v->incident_halfedges(), start = c;
        do {
          if (c->face()->number_of_surfaces() > 0 && owner(c->face()) == i) home_.insert(c->face());
        } while (++c != start);
      }
    }
  }

  std::vector<Site_2> sites_;
  Box_2 box_;
  std::unique_ptr<Envelope_traits> traits_;
  std::unique_ptr<Arrangement_2> arr_;
  std::unique_ptr<Point_location> pl_;
  std::set<Face_const_handle> home_;
};

} // namespace CGAL

#endif
