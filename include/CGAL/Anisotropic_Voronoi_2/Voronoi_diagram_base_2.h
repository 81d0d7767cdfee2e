// The queries shared by the true diagram (Sections 3-5) and the loose diagram (Section 7):
// both are an arrangement whose bounded faces each name one owning site.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_VORONOI_DIAGRAM_BASE_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_VORONOI_DIAGRAM_BASE_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Env_paraboloid_traits_3.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Face_owners.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Linear_form_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Wedge_2.h>
#include <CGAL/Arr_trapezoid_ric_point_location.h>
#include <CGAL/envelope_3.h>

#include <boost/optional.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The part common to `CGAL::Anisotropic_voronoi_diagram_2` and
 * `CGAL::Loose_anisotropic_voronoi_diagram_2`: the sites, the box and an `Arrangement_2` of
 * exact curves in which every face inside the box names the one site that owns it (the
 * true diagram's `Envelope_diagram_2` stores its paraboloid, the loose diagram's arrangement
 * its index: `has_owner()` and `owner()` read both). Every query below reads only these face
 * owners, so it means the same for both diagrams: the owners of an edge or a vertex are the
 * owners of the faces around it. `PointLocation` is the %CGAL point-location class template the
 * queries use, `Arrangement` the arrangement (the true diagram's by default).
 *
 * \warning A diagram must not be used from several threads at once, not even through its
 * const queries: they keep what they compute on first use (the faces that hold the sites,
 * the Voronoi vertices, the wedge report), the exact points and curves of the bisector
 * backend fill caches of their own as they are compared (roots, polynomials, enclosures),
 * and the loose diagram's locate_near() counts its walks in statistics().
 */
template <class K, class Backend,
          template <class> class PointLocation = Arr_trapezoid_ric_point_location,
          class Arrangement = Envelope_diagram_2<Env_paraboloid_traits_3<Backend, K>>>
class Voronoi_diagram_base_2 {
public:
  typedef K Kernel;
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef typename K::Iso_rectangle_2 Box_2;
  typedef Anisotropic_voronoi_traits_2<K> Geom_traits;
  typedef typename Geom_traits::Site_2 Site_2;
  typedef typename Geom_traits::Metric_2 Metric_2;
  typedef Env_paraboloid_traits_3<Backend, K> Envelope_traits;
  /// The arrangement: its faces inside the box name their owner.
  typedef Arrangement Arrangement_2;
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

  const std::vector<Site_2>& sites() const { return sites_; }
  const Box_2& box() const { return box_; }
  const Arrangement_2& arrangement() const { return *arr_; }
  const Backend& backend() const { return traits_->backend(); }
  /// The traits object of the arrangement (shared by copies of the arrangement).
  const std::shared_ptr<Envelope_traits>& envelope_traits() const { return traits_; }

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

  /// Does the face lie inside the box (and so have an owner)?
  static bool has_owner(Face_const_handle f) {
    return internal::Face_owners<Arrangement_2>::has_owner(f);
  }

  /// The owner of a face inside the box. Precondition: has_owner(f).
  static std::size_t owner(Face_const_handle f) {
    CGAL_precondition(has_owner(f));
    return internal::Face_owners<Arrangement_2>::owner(f);
  }

  /// Indices (sorted) of the sites owning a face, or the faces around an edge or a vertex.
  std::vector<std::size_t> owners(Face_const_handle f) const {
    return has_owner(f) ? std::vector<std::size_t>{owner(f)} : std::vector<std::size_t>{};
  }
  // (one allocation each: the reports ask for the owners of every arc and vertex)
  std::vector<std::size_t> owners(Halfedge_const_handle h) const {
    std::vector<std::size_t> r;
    r.reserve(2);
    for (Face_const_handle f : {h->face(), h->twin()->face()})
      if (has_owner(f)) r.push_back(owner(f));
    return sorted_unique(std::move(r));
  }
  std::vector<std::size_t> owners(Vertex_const_handle v) const {
    if (v->is_isolated()) return owners(v->face());
    std::vector<std::size_t> r;
    r.reserve(v->degree());
    auto c = v->incident_halfedges(), start = c;
    do {
      if (has_owner(c->face())) r.push_back(owner(c->face()));
    } while (++c != start);
    return sorted_unique(std::move(r));
  }

  /// Faces inside the box (the Voronoi 2-faces).
  std::vector<Face_const_handle> voronoi_faces() const {
    std::vector<Face_const_handle> r;
    for (auto f = arr_->faces_begin(); f != arr_->faces_end(); ++f)
      if (has_owner(f)) r.push_back(f);
    return r;
  }

  /// A 2-face that does not contain its site (Section 3).
  bool is_orphan(Face_const_handle f) const { return has_owner(f) && !home_faces().count(f); }

  std::vector<Face_const_handle> orphans() const {
    std::vector<Face_const_handle> r;
    for (Face_const_handle f : voronoi_faces())
      if (is_orphan(f)) r.push_back(f);
    return r;
  }

  /// Is the vertex on the boundary of the box?
  bool on_box_boundary(Vertex_const_handle v) const {
    const auto b = backend().to_interval(v->point());
    for (const internal::Linear_form_2<FT>& side : box_sides_)
      if (side.sign_at(backend(), v->point(), b) == ZERO) return true;
    return false;
  }

  /// Is the edge one of the pieces of the box sides?
  static bool on_box_boundary(Halfedge_const_handle e) {
    return !has_owner(e->face()) || !has_owner(e->twin()->face());
  }

  /// Is v a Voronoi vertex: strictly inside the box, with three or more sites owning faces
  /// around it?
  bool is_voronoi_vertex(Vertex_const_handle v) const {
    return owners(v).size() >= 3 && !on_box_boundary(v);
  }

  /// The Voronoi vertices (found once until the diagram changes: the wedge report and the
  /// dual ask too).
  std::vector<Vertex_const_handle> voronoi_vertices() const {
    if (!voronoi_vertices_) {
      voronoi_vertices_.emplace();
      for (auto v = arr_->vertices_begin(); v != arr_->vertices_end(); ++v)
        if (is_voronoi_vertex(v)) voronoi_vertices_->push_back(v);
    }
    return *voronoi_vertices_;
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
    if (box_.has_on_unbounded_side(p)) throw Invalid_site_error("point outside the box");
    return visit(locate_exact(p), [this](auto h) { return owners(h); });
  }

  /// The face whose interior contains p; none when p lies on an arc or a vertex.
  boost::optional<Face_const_handle> locate_face(const Point_2& p) const {
    if (box_.has_on_unbounded_side(p)) throw Invalid_site_error("point outside the box");
    const typename Location::Type obj = locate_exact(p);
    if (const Face_const_handle* f = Location::template assign<Face_const_handle>(&obj)) return *f;
    return boost::none;
  }

  /*!
   * Checks Definition 3 on every Voronoi arc and vertex (is_wedged()) and lists the orphans;
   * once until the diagram changes (dual_triangulation() asks too).
   */
  Wedge_report wedge_report() const {
    if (!wedge_report_) {
      const internal::Upward_rounding_if<Backend::any_rounding_mode> upward; // (once for all)
      Wedge_report r;
      for (Halfedge_const_handle e : voronoi_arcs())
        if (!is_wedged(e)) r.unwedged_arcs.push_back(e);
      for (Vertex_const_handle v : voronoi_vertices())
        if (!is_wedged(v)) r.unwedged_vertices.push_back(v);
      r.orphans = orphans();
      wedge_report_ = std::move(r);
    }
    return *wedge_report_;
  }

  /// Is every point of the arc e inside wedge(u,v) of its owners u, v: neither line bounding
  /// the wedge meets its interior, and one interior point is inside? (Two sites with the same
  /// metric M have the line (q - (u+v)/2)^T M (v - u) = 0 as bisector, which the wedge
  /// contains.) The lines first: a form then has one sign on the interior, that at an end
  /// where intervals tell it (then no interior point needs constructing).
  bool is_wedged(Halfedge_const_handle e) const {
    const Backend& b = backend();
    boost::optional<Arr_point_2> q;
    bool ok = true;
    for_each_pair(owners(e), [&](std::size_t i, std::size_t j) {
      if (!ok || sites_[i].metric == sites_[j].metric) return;
      const Wedge w = wedge(i, j);
      boost::optional<typename Backend::Conic_coefficients> f; // (if the backend asks)
      auto bisector = [&]() -> const typename Backend::Conic_coefficients& {
        if (!f) f = Geom_traits().construct_bisector_coefficients_2_object()(sites_[i], sites_[j]);
        return *f;
      };
      for (int k : {0, 1})
        ok = ok && !b.line_meets_interior(
                       w.intervals(k), [&]() -> const std::array<FT, 3>& { return w.coefficients(k); },
                       e->curve(), bisector);
      for (int k = 0; ok && k < 2; ++k) {
        Sign s = w.sign_on(k, b.to_interval(e->source()->point()));
        if (s == ZERO) s = w.sign_on(k, b.to_interval(e->target()->point()));
        if (s == ZERO) {
          if (!q) q = b.interior_point(e->curve());
          s = w.sign_at(k, b, *q, b.to_interval(*q));
        }
        ok = s == POSITIVE;
      }
    });
    return ok;
  }

  /// Is the point of v inside wedge(u,w) for every pair u, w of its owners? (The point is on
  /// the bisector of each pair: inside the wedge of two sites with one metric, as above.)
  bool is_wedged(Vertex_const_handle v) const {
    const auto box = backend().to_interval(v->point());
    bool ok = true;
    for_each_pair(owners(v), [&](std::size_t i, std::size_t j) {
      ok = ok && (sites_[i].metric == sites_[j].metric ||
                  wedge(i, j).contains(backend(), v->point(), box));
    });
    return ok;
  }

  /// The owners of the cells around a Voronoi vertex, counterclockwise, each once.
  std::vector<std::size_t> owners_around(Vertex_const_handle v) const {
    std::vector<std::size_t> r;
    auto c = v->incident_halfedges(), start = c;
    do { // incident halfedges point into v and go clockwise; their faces are then ccw-ordered
      if (has_owner(c->face())) {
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

protected:
  // Point location and observers work on this one (what an envelope diagram derives from).
  typedef typename internal::Face_owners<Arrangement_2>::Base_arrangement Base_arrangement;
  typedef PointLocation<Base_arrangement> Point_location;
  typedef Arr_point_location_result<Base_arrangement> Location;

  ~Voronoi_diagram_base_2() = default; // (protected: a diagram is not deleted through its base)

  explicit Voronoi_diagram_base_2(const Box_2& box)
    : box_(box), box_sides_{{{FT(1), FT(0), -box.xmin()}, {FT(1), FT(0), -box.xmax()},
                             {FT(0), FT(1), -box.ymin()}, {FT(0), FT(1), -box.ymax()}}} {
    if (!(box_.xmin() < box_.xmax()) || !(box_.ymin() < box_.ymax()))
      throw Invalid_site_error("the bounding box is empty");
    traits_ = std::make_shared<Envelope_traits>(box_);
    arr_ = std::make_unique<Arrangement_2>(traits_.get());
  }

  /// Attaches point location once the arrangement exists; it then follows every change.
  void attach_point_location() {
    pl_ = std::make_unique<Point_location>(static_cast<Base_arrangement&>(*arr_));
  }

  typename Location::Type locate_exact(const Point_2& p) const { return locate_exact(p, *pl_); }
  template <class PL>
  typename Location::Type locate_exact(const Point_2& p, const PL& pl) const {
    return pl.locate(backend().point(p.x(), p.y()));
  }

  /// Calls f on the face, halfedge or vertex that a location result holds.
  template <class F>
  static auto visit(const typename Location::Type& obj, F f) {
    if (const Face_const_handle* h = Location::template assign<Face_const_handle>(&obj)) return f(*h);
    if (const Halfedge_const_handle* h = Location::template assign<Halfedge_const_handle>(&obj))
      return f(*h);
    return f(*Location::template assign<Vertex_const_handle>(&obj));
  }

  /// The faces whose closure contains p: the one containing it, or those around the arc or
  /// vertex it lies on (found by pl, a point location of the arrangement).
  std::vector<Face_const_handle> faces_around(const Point_2& p) const { return faces_around(p, *pl_); }
  template <class PL>
  std::vector<Face_const_handle> faces_around(const Point_2& p, const PL& pl) const {
    std::vector<Face_const_handle> r;
    const typename Location::Type obj = locate_exact(p, pl);
    if (const Face_const_handle* f = Location::template assign<Face_const_handle>(&obj)) {
      r.push_back(*f);
    } else if (const Halfedge_const_handle* h = Location::template assign<Halfedge_const_handle>(&obj)) {
      r = {(*h)->face(), (*h)->twin()->face()};
    } else {
      auto c = (*Location::template assign<Vertex_const_handle>(&obj))->incident_halfedges(), s = c;
      do r.push_back(c->face()); while (++c != s);
    }
    return r;
  }

  /// The faces whose closure contains the point of site i: by point location here; a diagram
  /// that knows where its sites are can find them near there.
  virtual std::vector<Face_const_handle> faces_around_site(std::size_t i) const {
    return faces_around(sites_[i].point);
  }

  /// The faces owned by site i that the site lies in or on the boundary of.
  std::vector<Face_const_handle> faces_at_site(std::size_t i) const {
    std::vector<Face_const_handle> r = faces_around_site(i);
    r.erase(std::remove_if(r.begin(), r.end(), [i](Face_const_handle f) {
              return !has_owner(f) || owner(f) != i;
            }), r.end());
    return r;
  }

  /// Throws unless site i lies in the box.
  void check_in_box(const Site_2& s, std::size_t i) const {
    if (box_.has_on_unbounded_side(s.point))
      throw Invalid_site_error("site " + std::to_string(i) + " lies outside the box");
  }
  /// For site i at the point of site j.
  [[noreturn]] static void throw_duplicate(std::size_t j, std::size_t i) {
    throw Duplicate_site_error("sites " + std::to_string(j) + " and " + std::to_string(i) +
                               " are at the same point");
  }

  /// Forget what was derived from the arrangement (after it changed).
  void invalidate() {
    home_.reset();
    voronoi_vertices_.reset();
    wedge_report_.reset();
  }

  std::vector<Site_2> sites_;
  Box_2 box_;
  std::array<internal::Linear_form_2<FT>, 4> box_sides_; // x - xmin, x - xmax, y - ymin, y - ymax
  std::shared_ptr<Envelope_traits> traits_;
  std::unique_ptr<Arrangement_2> arr_;
  std::unique_ptr<Point_location> pl_;

private:
  // A face is home to its site if it contains it (or, for a site on the boundary of its cell,
  // has it on its boundary). Every site has one: d_i vanishes only at the site, so no other
  // paraboloid is below there (and the loose diagram keeps a face there, Section 7). The one
  // face of a site that owns one is therefore home; only the sites of several faces are
  // located (locating all 1024 sites of a grid took 1.4 ms).
  const std::set<Face_const_handle>& home_faces() const {
    if (!home_) {
      home_.emplace();
      std::vector<std::size_t> faces(sites_.size(), 0);
      std::vector<Face_const_handle> last(sites_.size());
      for (auto f = arr_->faces_begin(); f != arr_->faces_end(); ++f)
        if (has_owner(f)) {
          ++faces[owner(f)];
          last[owner(f)] = f;
        }
      for (std::size_t i = 0; i < sites_.size(); ++i)
        if (faces[i] == 1)
          home_->insert(last[i]);
        else
          for (Face_const_handle f : faces_at_site(i)) home_->insert(f);
    }
    return *home_;
  }

  typedef internal::Wedge_2<K> Wedge;

  // (the sites' intervals are kept: a report makes a wedge for every arc and vertex)
  Wedge wedge(std::size_t i, std::size_t j) const {
    while (site_intervals_.size() < sites_.size()) // (sites are only ever appended)
      site_intervals_.push_back(Wedge::site_intervals(sites_[site_intervals_.size()]));
    return Wedge(sites_[i], sites_[j], site_intervals_[i], site_intervals_[j]);
  }

  static std::vector<std::size_t> sorted_unique(std::vector<std::size_t> r) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }

  template <class F>
  static void for_each_pair(const std::vector<std::size_t>& o, F f) {
    for (std::size_t i = 0; i < o.size(); ++i)
      for (std::size_t j = i + 1; j < o.size(); ++j) f(o[i], o[j]);
  }

  mutable boost::optional<std::set<Face_const_handle>> home_;
  mutable boost::optional<std::vector<Vertex_const_handle>> voronoi_vertices_;
  mutable boost::optional<Wedge_report> wedge_report_;
  mutable std::vector<typename Wedge::Site_intervals> site_intervals_; // by site
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
