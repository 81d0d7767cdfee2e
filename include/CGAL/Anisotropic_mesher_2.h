// Guaranteed-quality anisotropic meshing by Voronoi refinement (Section 9), composed like
// CGAL's Delaunay_mesher_2: an edge level (encroached subsegments) below a face level
// (violators), the edge level vetoing points that would encroach upon a subsegment.
#ifndef CGAL_ANISOTROPIC_MESHER_2_H
#define CGAL_ANISOTROPIC_MESHER_2_H

#include <CGAL/Anisotropic_mesh_criteria_2.h>
#include <CGAL/Anisotropic_refinement_traits_2.h>
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Domain_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Indexed_mesh_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Pslg_2.h>
#include <CGAL/Anisotropic_Voronoi_2/termination.h>
#include <CGAL/Anisotropic_Voronoi_2/validate_pslg.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/encroachment_bound.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/frontal_seeds.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/sample_arc.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The default order in which violators are treated: those of the largest triangles first, as
 * Ruppert's algorithm favours. A policy is a strict weak order on the key the mesher computes:
 * the squared distance from the Voronoi vertex to one of its owners as that owner's metric M
 * measures it (so sizes compare relative to the size M asks for, wherever in Omega they are).
 */
struct Largest_violator_first {
  bool operator()(double key_a, double key_b) const { return key_a > key_b; }
};

/// Violators by their owners (the sorted indices of the sites around them, compared
/// lexicographically), the order in which a scan of the diagram lists them: all keys tie.
struct Violators_in_scan_order {
  bool operator()(double, double) const { return false; }
};

/// A visitor that does nothing (the default of refine_mesh()).
struct Null_mesher_visitor {
  template <class Mesher>
  void after_step(const Mesher&) {}
};

} // namespace Anisotropic_Voronoi_2

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Voronoi refinement of a PSLG X under a metric field (Section 9), on a loose anisotropic
 * Voronoi diagram that starts as the loose diagram of the vertices of X, inserted in order.
 *
 * Edge level: a subsegment ab is encroached when a site w other than a and b is strictly
 * closer (as each measures) than a and b to some point of ab; it is split at its anisotropic
 * midpoint d_a(z) = d_b(z), rounded to a rational point on the segment
 * (Traits::Construct_split_parameter_2), or on a concentric shell around an input vertex where
 * segments meet (Traits::Construct_shell_parameter_2); moved into the encroaching cell when it
 * lies outside, unless it is on a shell around an input angle that fails Theorem 11's
 * condition (there the shells are what stops the segments from splitting each other).
 * Face level: a Voronoi vertex q in Omega is a violator when it is not wedged or its dual
 * triangle is inverted, has an angle below the bound or is too large, as measured by the
 * metric at the triangle's three vertices and its centroid. q is rounded to a rational point
 * (Traits::Round_point_2), which must lie in a cell of q's owners; if it would encroach upon
 * a subsegment it is not inserted and the subsegment is split instead, as in Mesh_2's levels.
 * Triangles whose small angle is an input angle between two segments (Theorem 11's condition
 * fails there) are left alone and reported.
 *
 * Refinement stops when no violator is left, or when the diagram has `max_sites` sites; the
 * report says which.
 */
template <class Traits, class Criteria = Anisotropic_mesh_criteria_2<typename Traits::Kernel>,
          class Policy = Anisotropic_Voronoi_2::Largest_violator_first>
class Anisotropic_mesher_2 {
public:
  typedef typename Traits::Kernel Kernel;
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_2 Point_2;
  typedef typename Traits::Metric_2 Metric_2;
  typedef typename Traits::Site_2 Site_2;
  typedef typename Traits::Diagram Diagram;
  typedef Anisotropic_Voronoi_2::Pslg_2<Kernel> Pslg;
  typedef Anisotropic_Voronoi_2::Indexed_mesh_2<Kernel> Mesh;
  typedef std::array<std::size_t, 3> Triangle;

  /// An input angle that fails Theorem 11's condition 2 arcsin(gamma^2/2).
  struct Input_angle_warning {
    std::size_t vertex;        ///< index in X
    std::size_t segments[2];   ///< the two adjoining segments
    double degrees;            ///< the angle as measured by the vertex's metric
  };

  /// How refinement went.
  struct Report {
    std::size_t input_vertices = 0, sites = 0;
    std::size_t seeds = 0;                 ///< placed by seed_frontally(), on segments or inside
    std::size_t segment_splits = 0, violators_inserted = 0, vetoed = 0;
    std::size_t arc_violators = 0;         ///< of those inserted, wedge violators on arcs
    std::size_t splits_moved = 0;          ///< split off the midpoint to lie in the encroaching cell
    std::size_t splits_outside_cells = 0;  ///< no point of the cell found: split at the midpoint
    std::size_t splits_on_small_angle_shells = 0; ///< kept on a shell around a warned input angle
    std::size_t stale_violators = 0;       ///< gone by the time they were treated
    std::size_t scans = 0;                 ///< scans of the whole diagram for violators
    std::size_t rounding_failures = 0;     ///< coarse rounding left the vertex's cells
    bool budget_exhausted = false;         ///< stopped by max_sites
    bool unresolved = false;               ///< violators remained that could not be treated
    double gamma = 1, input_angle_bound_degrees = 60;
    std::vector<Input_angle_warning> input_angle_warnings;
    std::vector<Triangle> forced_triangles; ///< small angles forced by the input, left alone
  };

  /*!
   * Prepares the refinement of X (checked by validate_pslg(), which throws
   * Invalid_pslg_error naming the offending items) under `criteria`, stopping at `max_sites`
   * sites (0: no budget). The metric field may throw Invalid_metric_error at a vertex.
   */
  Anisotropic_mesher_2(const Pslg& X, const Traits& traits = Traits(), const Criteria& criteria = Criteria(),
                       std::size_t max_sites = 0)
    : X_(with_hull(checked(X))), traits_(traits), criteria_(criteria), domain_(X_), max_sites_(max_sites) {
    std::vector<Site_2> sites;
    for (const Point_2& p : X_.vertices) {
      const Prepared_site c = prepare(p);
      keep(c);
      sites.push_back(c.site);
    }
    // Section 9: "The algorithm works equally well whether D is a true anisotropic Voronoi
    // diagram or a loose" one. A loose diagram of the box, with the vertices inserted in
    // order: lower_envelope_3 (CGAL 5.5) fails a precondition when bisectors share a line, as
    // those of mirror-image vertices share the mirror.
    diagram_ = std::make_unique<Diagram>(Diagram::default_box(sites));
    for (const Site_2& s : sites) diagram_->insert(s);
    report_.input_vertices = sites.size();
    report_.sites = sites.size();
    for (std::size_t i = 0; i < X_.vertices.size(); ++i)
      marker_.push_back(X_.vertex_markers.empty() ? 0 : X_.vertex_markers[i]);
    segments_at_.assign(X_.vertices.size(), 0);
    for (std::size_t s = 0; s < X_.segments.size(); ++s) {
      subs_.push_back({X_.segments[s][0], X_.segments[s][1], s, FT(0), FT(1)});
      ++segments_at_[X_.segments[s][0]];
      ++segments_at_[X_.segments[s][1]];
    }
    for (std::size_t i = 0; i < subs_.size(); ++i)
      if (encroached(subs_[i])) encroached_.push_back(i);
    check_input_angles();
  }

  const Diagram& diagram() const { return *diagram_; }
  /// The PSLG refined: the input, with the convex hull edges as segments when it asked for
  /// its convex hull (or had no segments).
  const Pslg& pslg() const { return X_; }
  const Anisotropic_Voronoi_2::Domain_2<Kernel>& domain() const { return domain_; }
  const Criteria& criteria() const { return criteria_; }
  const Traits& traits() const { return traits_; }
  const Report& report() const { return report_; }
  /// M at each site (the diagram uses Traits::diagram_metric(p, M, R) of it).
  const std::vector<Metric_2>& size_metrics() const { return size_metric_; }

  /*!
   * Optional, before the first refinement step, when the criteria bound the size: places sites
   * front by front from the boundary of Omega (internal::frontal_seeds, in floating point) for
   * near-equilateral triangles of circumradius `radius_ratio` R in M, R the size bound: first
   * on the segments, at equal metric lengths of at most sqrt(3) `radius_ratio` R, then inside
   * Omega, each at the apex of such a triangle on an edge of the front, and only where no site
   * is nearer than `spacing` times that length. Refinement then treats what the seeds leave
   * (where fronts meet, where M turns within an element) exactly as it treats its own sites;
   * the bounds and their guarantee are the same, with fewer triangles (the radii of
   * circumcentre insertion alone are 0.5 to 1.0 R). Returns the number of sites placed; stops
   * at `max_sites`. `visitor` is called after each insertion, as by refine_mesh().
   */
  template <class Visitor = Anisotropic_Voronoi_2::Null_mesher_visitor>
  std::size_t seed_frontally(Visitor visitor = Visitor(), double radius_ratio = 0.9, double spacing = 0.8) {
    CGAL_precondition(report_.sites == report_.input_vertices);
    if (!criteria_.has_size_bound()) return 0;
    typedef Anisotropic_Voronoi_2::internal::Xy Xy;
    std::vector<Xy> vertices;
    for (const Point_2& p : X_.vertices) vertices.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
    auto metric = [this](double x, double y) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (!std::isfinite(x) || !std::isfinite(y)) return Anisotropic_Voronoi_2::internal::Sym{{nan, nan, nan}};
      try {
        return Anisotropic_Voronoi_2::internal::to_sym(traits_.size_metric(Point_2(x, y)));
      } catch (const Anisotropic_Voronoi_2::Error&) { // no seed there (no metric, or outside the field)
        return Anisotropic_Voronoi_2::internal::Sym{{nan, nan, nan}};
      }
    };
    auto inside = [this](double x, double y) { return domain_.side(Point_2(x, y)) == ON_BOUNDED_SIDE; };
    const std::size_t budget = max_sites_ ? max_sites_ - (std::min)(max_sites_, report_.sites)
                                          : std::size_t(-1);
    const auto seeds = Anisotropic_Voronoi_2::internal::frontal_seeds(
        vertices, X_.segments, criteria_.size_bound(), radius_ratio, spacing, budget,
        metric, inside);
    const std::size_t before = report_.sites;
    insert_seeds(vertices, seeds, visitor);
    report_.seeds = report_.sites - before;
    return report_.seeds;
  }

  /// Refines until no violator is left or the budget is used up.
  template <class Visitor = Anisotropic_Voronoi_2::Null_mesher_visitor>
  void refine_mesh(Visitor visitor = Visitor()) {
    while (step_by_step_refine_mesh()) visitor.after_step(*this);
  }

  /// Inserts one site (a segment split or a violator); false when refinement is over.
  bool step_by_step_refine_mesh() {
    if (done_) return false;
    if (max_sites_ && diagram_->sites().size() >= max_sites_) {
      report_.budget_exhausted = done_ = true;
      return false;
    }
    while (!encroached_.empty()) { // edge level first
      const std::size_t i = encroached_.front();
      encroached_.pop_front();
      if (subs_[i].alive && encroached(subs_[i])) return split(i), true;
    }
    for (;;) { // face level
      if (violators_.empty()) {
        if (scanned_without_progress_) { // nothing treated since the last scan: stop, and say so
          report_.unresolved = true;
          return done_ = true, false;
        }
        scan();
        if (violators_.empty()) return done_ = true, false;
        scanned_without_progress_ = true;
      }
      const Violator v = *violators_.begin();
      violators_.erase(violators_.begin());
      if (treat(v)) return scanned_without_progress_ = false, true;
    }
  }

  bool is_refinement_done() const { return done_; }

  /*!
   * The dual of the diagram restricted to Omega (Theorem 7): one counterclockwise triangle per
   * Voronoi vertex in the closure of Omega (a fan for a vertex of degree above three) whose
   * centroid lies in Omega; the sites as vertices; the subsegments as segments; the region
   * attribute of each triangle when X has regions. Each triangle starts at its smallest
   * vertex index, and they are in lexicographic order.
   */
  Mesh mesh() const {
    Mesh m;
    for (const Site_2& s : diagram_->sites()) m.vertices.push_back(s.point);
    m.vertex_markers = marker_;
    for_each_voronoi_vertex_in_domain([&](Vertex, const std::vector<std::size_t>& o) {
      for (Triangle t : fan(o))
        if (domain_.side(centroid(t)) == ON_BOUNDED_SIDE) {
          std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
          m.triangles.push_back(t);
        }
    });
    // (in one order for one mesh: the diagram's vertex order is not, as in scan())
    std::sort(m.triangles.begin(), m.triangles.end());
    if (!X_.regions.empty())
      for (const Triangle& t : m.triangles)
        m.triangle_attributes.push_back(domain_.attribute(centroid(t)));
    for (const Subsegment& s : subs_)
      if (s.alive) {
        m.segments.push_back({{s.a, s.b}});
        m.segment_markers.push_back(X_.segment_markers.empty() ? 0 : X_.segment_markers[s.segment]);
      }
    return m;
  }

  /// The metrics a triangle is judged by: M at its three vertices and at its centroid.
  std::vector<Metric_2> sample_metrics(const Triangle& t) const {
    return {size_metric_[t[0]], size_metric_[t[1]], size_metric_[t[2]],
            traits_.size_metric(centroid(t))};
  }

  Point_2 point(std::size_t i) const { return diagram_->sites()[i].point; }

  /// Where a point of the diagram (say a Voronoi vertex, algebraic) lies with respect to Omega.
  Bounded_side domain_side(const typename Diagram::Arr_point_2& p) const {
    const auto box = diagram_->backend().to_interval(p);
    return domain_.side([&](const typename Anisotropic_Voronoi_2::Domain_2<Kernel>::Linear_form& l) {
      return l.sign_at(diagram_->backend(), p, box);
    });
  }

private:
  typedef typename Diagram::Vertex_const_handle Vertex;
  typedef typename Diagram::Halfedge_const_handle Halfedge;
  typedef typename Traits::Site_approximation Site_approximation;
  typedef Anisotropic_Voronoi_2::internal::Site_reach Reach;

  // What the filters keep of each site.
  struct Site_filter {
    Site_approximation approx;
    Reach reach;
  };

  // A site about to be inserted (or vetoed), with its size metric M and its filter.
  struct Prepared_site {
    Metric_2 size_metric;
    Site_2 site;
    Site_filter filter;
  };

  // `spacing`: the distance in M from p to its nearest site, which bounds the look-ahead
  // (Traits::diagram_metric) with the size bound: as refinement makes sites denser, their
  // metrics in the diagram return to M itself, and with them Section 9's termination argument.
  Prepared_site prepare(const Point_2& p, double spacing = 0) const {
    const Metric_2 M = traits_.size_metric(p);
    const double R = criteria_.has_size_bound() ? (std::min)(criteria_.size_bound(), spacing) : 0;
    const Site_2 s(p, traits_.diagram_metric(p, M, R));
    return {M, s, {traits_.approximate_site_2_object()(s), Anisotropic_Voronoi_2::internal::site_reach(s)}};
  }

  // Inserts the seeds (vertices: X's, in doubles) and calls visitor.after_step() after each.
  template <class Visitor>
  void insert_seeds(const std::vector<Anisotropic_Voronoi_2::internal::Xy>& vertices,
                    const Anisotropic_Voronoi_2::internal::Frontal_seeds& seeds, Visitor& visitor) {
    typedef Anisotropic_Voronoi_2::internal::Xy Xy;
    // Inserted in spatial_sort's order, whose rounds fill Omega coarse to fine, each round along
    // a curve: in the front's order, or along a segment, every new site would take a cell
    // reaching across the empty rest of Omega.
    typedef Simple_cartesian<double>::Point_2 Approximate_point;
    const std::size_t interior = std::size_t(-1);
    std::vector<Approximate_point> at;
    std::vector<std::pair<std::size_t, double>> on; // segment and parameter, or `interior`
    for (std::size_t s = 0; s < seeds.on_segments.size(); ++s)
      for (double t : seeds.on_segments[s]) {
        const Xy &a = vertices[X_.segments[s][0]], &b = vertices[X_.segments[s][1]];
        at.emplace_back(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
        on.emplace_back(s, t);
      }
    for (const Xy& x : seeds.inside) {
      at.emplace_back(x[0], x[1]);
      on.emplace_back(interior, 0.0);
    }
    std::vector<std::size_t> order(at.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    typedef Spatial_sort_traits_adapter_2<Simple_cartesian<double>,
                                          typename Pointer_property_map<Approximate_point>::type> Sort_traits;
    CGAL::spatial_sort(order.begin(), order.end(), Sort_traits(make_property_map(at)));
    // Each is located from the site nearest to it so far (in doubles, by a grid of them).
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    for (const Xy& v : vertices)
      xmin = (std::min)(xmin, v[0]), xmax = (std::max)(xmax, v[0]), ymin = (std::min)(ymin, v[1]), ymax = (std::max)(ymax, v[1]);
    const double cell = std::sqrt((xmax - xmin) * (ymax - ymin) / double(vertices.size() + at.size())) + 1e-300;
    const Anisotropic_Voronoi_2::internal::Sym euclidean{{1, 0, 1}};
    Anisotropic_Voronoi_2::internal::Seed_grid sites(cell);
    for (const Xy& v : vertices) sites.add(v, euclidean);
    std::vector<std::size_t> site_of(vertices.size());
    for (std::size_t i = 0; i < site_of.size(); ++i) site_of[i] = i;
    for (std::size_t k : order) {
      const Xy x{{at[k].x(), at[k].y()}};
      if (on[k].first != interior) { // (located from the subsegment's ends)
        const FT t(on[k].second);
        const std::size_t i = subsegment_at(on[k].first, t);
        if (i == subs_.size()) continue; // t rounded onto an end: no seed there
        split_at(i, t);
      } else {
        const Point_2 p(x[0], x[1]);
        if (on_a_segment(p)) continue; // it would be encroached upon for ever
        const std::ptrdiff_t nearest = sites.nearest_within(x, euclidean, 4 * cell);
        insert_site(prepare(p, criteria_.size_bound()), 0, boost::none,
                    {nearest >= 0 ? site_of[std::size_t(nearest)] : report_.sites - 1});
      }
      sites.add(x, euclidean);
      site_of.push_back(report_.sites - 1);
      visitor.after_step(*this);
    }
  }

  // Records what the mesher keeps of a site the diagram now has.
  void keep(const Prepared_site& c) {
    size_metric_.push_back(c.size_metric);
    filter_.push_back(c.filter);
  }

  struct Subsegment {
    std::size_t a, b, segment; // sites at the ends; the input segment it is part of
    FT ta, tb;                 // their parameters along the input segment
    bool alive = true;
  };

  struct Violator {
    std::array<Interval_nt<>, 2> box; // around the Voronoi vertex
    std::vector<std::size_t> owners;  // sorted
    double distance2;                 // squared Euclidean distance to an owner (rounding scale)
    double key;                       // the policy's: the same as that owner's M measures it
    bool on_arc = false;              // a wedge violator on an arc (else a Voronoi vertex)
  };

  bool encroached(const Subsegment& s) const {
    const auto& sites = diagram_->sites();
    for (std::size_t w = 0; w < sites.size(); ++w)
      if (w != s.a && w != s.b && encroaches(w, s)) return true;
    return false;
  }

  bool encroaches(std::size_t w, const Subsegment& s) const {
    return encroaches(diagram_->sites()[w], filter_[w], s);
  }
  bool encroaches(const Site_2& w, const Site_filter& wf, const Subsegment& s) const {
    const auto& sites = diagram_->sites();
    const Site_filter &af = filter_[s.a], &bf = filter_[s.b];
    return Anisotropic_Voronoi_2::internal::may_encroach(wf.reach, af.reach, bf.reach) &&
           traits_.is_encroached_2_object()(w, sites[s.a], sites[s.b], wf.approx, af.approx, bf.approx);
  }

  // Splits subsegment i at its rounded anisotropic midpoint, or on a concentric shell around
  // its end when that end is an input vertex where segments meet and the other end is not;
  // or, when that point is outside, at the point nearest it in the cell of a site that
  // encroaches upon the subsegment (Section 9): the cell `vetoed` would have (a violator not
  // inserted), else those of the sites of the diagram. Not around an input angle that fails
  // Theorem 11's condition: there the shell stays, as in Triangle. Moved into the cell of a
  // site on the other segment, the split would lie at a fixed fraction (the angle's cosine)
  // of that site's distance to the vertex, and the two segments would split each other
  // ever closer to it; on shells of equal radii neither encroaches upon the other.
  void split(std::size_t i, const Site_2* vetoed = nullptr) {
    Subsegment s = subs_[i];
    const auto& sites = diagram_->sites();
    const Point_2 &A = X_.vertices[X_.segments[s.segment][0]], &B = X_.vertices[X_.segments[s.segment][1]];
    FT t = traits_.construct_split_parameter_2_object()(sites[s.a], sites[s.b], s.ta, s.tb);
    const bool a_corner = is_corner(s.a), b_corner = is_corner(s.b);
    bool keep_shell = false;
    if (a_corner != b_corner) {
      const std::size_t apex = a_corner ? s.a : s.b;
      const double length = std::sqrt(CGAL::to_double(sites[apex].metric.squared_length(B - A)));
      t = traits_.construct_shell_parameter_2_object()(t, a_corner ? s.ta : s.tb, length, s.ta, s.tb);
      keep_shell = small_input_angle_at_[apex];
    }
    if (keep_shell) {
      ++report_.splits_on_small_angle_shells;
    } else {
      std::vector<const Site_2*> encroaching;
      if (vetoed) encroaching.push_back(vetoed);
      else
        for (std::size_t w = 0; w < sites.size(); ++w)
          if (w != s.a && w != s.b && encroaches(w, s)) encroaching.push_back(&sites[w]);
      const boost::optional<FT> in_cell = traits_.construct_split_parameter_in_cells_2_object()(
          encroaching, sites[s.a], sites[s.b], A, B, s.ta, s.tb, t);
      if (!in_cell) ++report_.splits_outside_cells;
      else if (*in_cell != t) ++report_.splits_moved, t = *in_cell;
    }
    split_at(i, t);
    ++report_.segment_splits;
  }

  // Splits subsegment i at the point of parameter t along its segment (ta < t < tb).
  void split_at(std::size_t i, const FT& t) {
    const Subsegment s = subs_[i];
    const Point_2 &A = X_.vertices[X_.segments[s.segment][0]], &B = X_.vertices[X_.segments[s.segment][1]];
    const Point_2 z(A.x() + t * (B.x() - A.x()), A.y() + t * (B.y() - A.y()));
    const int marker = X_.segment_markers.empty() ? 0 : X_.segment_markers[s.segment];
    subs_[i].alive = false;
    const double spacing = std::sqrt((std::min)(CGAL::to_double(size_metric_[s.a].squared_length(z - point(s.a))),
                                                CGAL::to_double(size_metric_[s.b].squared_length(z - point(s.b)))));
    const std::size_t iz = insert_site(prepare(z, spacing), marker, boost::none, {s.a, s.b});
    for (const Subsegment& half : {Subsegment{s.a, iz, s.segment, s.ta, t}, Subsegment{iz, s.b, s.segment, t, s.tb}}) {
      subs_.push_back(half);
      if (encroached(half)) encroached_.push_back(subs_.size() - 1);
    }
  }

  // Inserts c and queues the subsegments it encroaches upon; f is the face whose interior
  // holds it if known, else it is located from the cells of the sites `near`.
  std::size_t insert_site(const Prepared_site& c, int marker, const boost::optional<typename Diagram::Face_const_handle>& f,
                          const std::vector<std::size_t>& near) {
    const std::size_t i = f ? diagram_->insert(c.site, *f) : diagram_->insert(c.site, near);
    keep(c);
    marker_.push_back(marker);
    report_.sites = diagram_->sites().size();
    for (std::size_t j = 0; j < subs_.size(); ++j)
      if (subs_[j].alive && subs_[j].a != i && subs_[j].b != i && encroaches(i, subs_[j]))
        encroached_.push_back(j);
    if (report_.scans > 0) queue_violators_around(i);
    return i;
  }

  // The Voronoi vertices that site i brings are those on the boundary of its face (a new
  // site has one, and the other vertices keep their owners and points): their violators join
  // the queue, so that a scan of the whole diagram is needed only when the queue runs dry.
  void queue_violators_around(std::size_t i) {
    std::vector<Violator> found;
    auto ccb = [&](auto c) {
      const auto start = c;
      do
        if (diagram_->is_voronoi_vertex(c->target()))
          if_in_domain(c->target(), [&](Vertex v, const std::vector<std::size_t>& o) { examine(v, o, found, false); });
      while (++c != start);
    };
    const typename Diagram::Face_const_handle f = diagram_->face_of(i);
    if (!f->is_unbounded()) ccb(f->outer_ccb());
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) ccb(*h);
    violators_.insert(found.begin(), found.end());
  }

  // Treats a violator: false when it is stale or cannot be inserted.
  bool treat(const Violator& v) {
    // The rounded point must lie in the closure of a cell owned by the vertex's owners: else
    // the vertex is gone (a later site took its place) or the rounding left its cells. The
    // coarse rounding is tried first, then the full one.
    const typename Traits::Round_point_2 round = traits_.round_point_2_object();
    boost::optional<typename Diagram::Face_const_handle> face; // p's, for the insertion
    auto in_cells = [&](const Point_2& p) { // (a backend's box may be loose: p may even leave the box)
      if (diagram_->box().has_on_unbounded_side(p)) return false;
      const std::vector<std::size_t> at = diagram_->locate_near(p, v.owners, &face);
      return std::includes(v.owners.begin(), v.owners.end(), at.begin(), at.end());
    };
    Point_2 p = round(v.box, std::sqrt(v.distance2));
    if (!in_cells(p)) {
      p = round(v.box, 0);
      if (!in_cells(p)) {
        ++report_.stale_violators;
        return false;
      }
      ++report_.rounding_failures;
    }
    const Prepared_site c = prepare(p, std::sqrt(v.key));
    bool vetoed = false;
    for (std::size_t j = 0; j < subs_.size(); ++j)
      if (subs_[j].alive && encroaches(c.site, c.filter, subs_[j])) {
        encroached_.push_back(j);
        vetoed = true;
      }
    if (vetoed) { // the edge level splits instead (Section 9: z in s, as close to the midpoint)
      ++report_.vetoed;
      const std::size_t j = encroached_.front();
      encroached_.pop_front();
      split(j, &c.site);
      return true;
    }
    insert_site(c, 0, face, v.owners);
    ++report_.violators_inserted;
    if (v.on_arc) ++report_.arc_violators;
    return true;
  }

  // Calls f(vertex, its owners counterclockwise) for the Voronoi vertices in the closure of
  // Omega.
  template <class F>
  void for_each_voronoi_vertex_in_domain(F f) const {
    for (Vertex v : diagram_->voronoi_vertices()) if_in_domain(v, f);
  }

  // Calls f(v, its owners counterclockwise) if the Voronoi vertex v is in the closure of Omega.
  template <class F>
  void if_in_domain(Vertex v, F f) const {
    if (domain_side(v->point()) != ON_UNBOUNDED_SIDE) f(v, diagram_->owners_around(v));
  }

  // The dual triangles of a Voronoi vertex: a fan over its owners.
  static std::vector<Triangle> fan(const std::vector<std::size_t>& o) {
    std::vector<Triangle> r;
    for (std::size_t i = 1; i + 1 < o.size(); ++i) r.push_back(Triangle{{o[0], o[i], o[i + 1]}});
    return r;
  }

  // Finds the violators of the whole diagram (and the triangles the input forces).
  void scan() {
    ++report_.scans;
    std::vector<Violator> found;
    report_.forced_triangles.clear();
    for_each_voronoi_vertex_in_domain(
        [&](Vertex v, const std::vector<std::size_t>& o) { examine(v, o, found, true); });
    if (found.empty()) scan_arcs(found);
    violators_.insert(found.begin(), found.end());
  }

  // Adds the Voronoi vertex v, of owners o (counterclockwise), to `found` if it is a violator:
  // not wedged, or a triangle of its fan is bad and not forced by the input (those are
  // recorded in the report when `record_forced`).
  void examine(Vertex v, const std::vector<std::size_t>& o, std::vector<Violator>& found, bool record_forced) {
    bool violator = !diagram_->is_wedged(v);
    for (const Triangle& t : fan(o)) {
      const Mesh_2::Face_badness b = badness(t);
      if (b == Mesh_2::NOT_BAD) continue;
      if (b == Mesh_2::BAD && forced_by_input(t)) {
        if (record_forced) report_.forced_triangles.push_back(t);
      } else {
        violator = true;
      }
    }
    if (violator) found.push_back(violator_at(diagram_->backend().to_interval(v->point()), o, v));
  }

  // A violator in `box` (around the Voronoi vertex v, or else a point of an arc) owned by o,
  // its keys measured from the first owner. A vertex's box wide beside its distance to the
  // owners is made tight (on a steep arc its centre may lie in a fourth site's cell, and the
  // violator would be taken for stale at every scan), then Newton's point is taken in it.
  Violator violator_at(std::array<Interval_nt<>, 2> box, std::vector<std::size_t> o,
                       boost::optional<Vertex> v = boost::none) const {
    const std::size_t w = o.front();
    double dx, dy;
    auto offset = [&] {
      dx = CGAL::to_double(point(w).x()) - box[0].inf(), dy = CGAL::to_double(point(w).y()) - box[1].inf();
    };
    auto wide = [&] {
      offset();
      return (std::max)(box[0].sup() - box[0].inf(), box[1].sup() - box[1].inf()) >
             std::ldexp(std::sqrt(dx * dx + dy * dy), -20);
    };
    offset();
    if (v && wide()) box = diagram_->backend().tight_interval((*v)->point());
    if (v && wide()) {
      const auto& s = diagram_->sites();
      box = traits_.approximate_voronoi_vertex_2_object()(box, s[o[0]], s[o[1]], s[o[2]]);
      offset();
    }
    const Metric_2& M = size_metric_[w];
    const double key = CGAL::to_double(M.m11()) * dx * dx + 2 * CGAL::to_double(M.m12()) * dx * dy +
                       CGAL::to_double(M.m22()) * dy * dy;
    std::sort(o.begin(), o.end());
    return {box, std::move(o), dx * dx + dy * dy, key, !v};
  }

  // Wedge violators on the Voronoi arcs in Omega (Section 9), looked for when no Voronoi vertex
  // is a violator. The paper needs only the elliptic arcs, which bound islands and always have
  // violators; every arc that is not wedged (decided exactly) is searched here. Where on the arc
  // is a choice, made in floating point: the sample (internal::sample_arc) farthest outside
  // wedge(u, v) among those in Omega; none when the unwedged part lies outside Omega. treat()
  // rounds it and checks exactly that the point lies in a cell of u or v.
  void scan_arcs(std::vector<Violator>& found) const {
    for (Halfedge e : diagram_->voronoi_arcs()) {
      const std::vector<std::size_t> o = diagram_->owners(e);
      if (o.size() != 2 || diagram_->is_wedged(e)) continue;
      const auto& u = diagram_->sites()[o[0]];
      const auto& w = diagram_->sites()[o[1]];
      const auto lu = wedge_form(u, w), lw = wedge_form(w, u);
      double deepest = HUGE_VAL;
      boost::optional<Anisotropic_Voronoi_2::internal::Sample_point> at;
      for (const auto& q : Anisotropic_Voronoi_2::internal::sample_arc(*diagram_, e)) {
        const double depth = (std::min)(lu(q), lw(q));
        if (depth <= 0 && depth < deepest && domain_.side(Point_2(FT(q.first), FT(q.second))) != ON_UNBOUNDED_SIDE)
          deepest = depth, at = q;
      }
      if (at) found.push_back(violator_at({{Interval_nt<>(at->first), Interval_nt<>(at->second)}}, o));
    }
  }

  // (q - v)^T M_v (w - v) / |M_v (w - v)| in floating point: the signed Euclidean distance from
  // q to the line through v that bounds wedge(v, w) (Definition 2), positive on the wedge's
  // side, so that samples of different arcs compare by how far they leave the wedge.
  static auto wedge_form(const Site_2& v, const Site_2& w) {
    const double x = CGAL::to_double(v.point.x()), y = CGAL::to_double(v.point.y());
    const double ex = CGAL::to_double(w.point.x()) - x, ey = CGAL::to_double(w.point.y()) - y;
    const double a = CGAL::to_double(v.metric.m11()) * ex + CGAL::to_double(v.metric.m12()) * ey,
                 b = CGAL::to_double(v.metric.m12()) * ex + CGAL::to_double(v.metric.m22()) * ey, n = std::hypot(a, b);
    return [=](const Anisotropic_Voronoi_2::internal::Sample_point& q) {
      return (a * (q.first - x) + b * (q.second - y)) / n;
    };
  }

  // The criteria's verdict on t. A triangle's vertices and metrics never change, and most
  // triangles outlive many scans: each is judged once, under its rotation that starts at its
  // smallest index (which keeps its orientation).
  Mesh_2::Face_badness badness(const Triangle& t) {
    Triangle key = t;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    auto it = badness_.find(key);
    if (it == badness_.end()) {
      typename Criteria::Quality q;
      it = badness_.emplace(key, criteria_.is_bad_object()({{point(t[0]), point(t[1]), point(t[2])}},
                                                           sample_metrics(t), q)).first;
    }
    return it->second;
  }

  // Is t's small angle an input angle: two of its edges are subsegments meeting at an input
  // vertex v, and the angle at v is below the bound as v measures it?
  bool forced_by_input(const Triangle& t) const {
    for (int i = 0; i < 3; ++i) {
      const std::size_t v = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      if (v >= X_.vertices.size() || !is_subsegment(v, a) || !is_subsegment(v, b)) continue;
      const Metric_2& M = size_metric_[v];
      const auto u = point(a) - point(v), w = point(b) - point(v);
      const FT cross = u.x() * w.y() - u.y() * w.x();
      if (M.inner_product(u, w) > 0 && M.determinant() * cross * cross <
                                           criteria_.squared_sine_bound() * M.squared_length(u) * M.squared_length(w))
        return true;
    }
    return false;
  }

  // The subsegment of input segment s that has the point of parameter t in its interior (none:
  // subs_.size()).
  std::size_t subsegment_at(std::size_t s, const FT& t) const {
    for (std::size_t i = 0; i < subs_.size(); ++i)
      if (subs_[i].alive && subs_[i].segment == s && subs_[i].ta < t && t < subs_[i].tb) return i;
    return subs_.size();
  }

  bool on_a_segment(const Point_2& p) const {
    for (const auto& s : X_.segments) {
      const Point_2 &a = X_.vertices[s[0]], &b = X_.vertices[s[1]];
      if (CGAL::collinear(a, b, p) && CGAL::collinear_are_ordered_along_line(a, p, b)) return true;
    }
    return false;
  }

  // An input vertex where two or more input segments meet.
  bool is_corner(std::size_t v) const { return v < segments_at_.size() && segments_at_[v] >= 2; }

  bool is_subsegment(std::size_t a, std::size_t b) const {
    for (const Subsegment& s : subs_)
      if (s.alive && ((s.a == a && s.b == b) || (s.a == b && s.b == a))) return true;
    return false;
  }

  // Theorem 11's input-angle condition at every vertex of X, as its own metric measures.
  void check_input_angles() {
    const double theta = criteria_.angle_bound_degrees();
    report_.gamma = Anisotropic_Voronoi_2::gamma_from_angle_bound(theta);
    report_.input_angle_bound_degrees = Anisotropic_Voronoi_2::input_angle_bound_degrees(report_.gamma);
    const FT g2(report_.gamma * report_.gamma);
    std::vector<std::vector<std::size_t>> at(X_.vertices.size());
    small_input_angle_at_.assign(X_.vertices.size(), false);
    for (std::size_t s = 0; s < X_.segments.size(); ++s)
      for (std::size_t e : X_.segments[s]) at[e].push_back(s);
    typename Anisotropic_voronoi_traits_2<Kernel>::Satisfies_input_angle_condition_2 ok;
    for (std::size_t v = 0; v < at.size(); ++v)
      for (std::size_t i = 0; i < at[v].size(); ++i)
        for (std::size_t j = i + 1; j < at[v].size(); ++j) {
          const Point_2 a = other_end(at[v][i], v), b = other_end(at[v][j], v);
          if (!adjoining(v, a, b, at[v]) || ok(size_metric_[v], X_.vertices[v], a, b, g2)) continue;
          const Metric_2& M = size_metric_[v];
          const auto u = a - X_.vertices[v], w = b - X_.vertices[v];
          const double c = CGAL::to_double(M.inner_product(u, w)) /
                           std::sqrt(CGAL::to_double(M.squared_length(u)) * CGAL::to_double(M.squared_length(w)));
          report_.input_angle_warnings.push_back(
            {v, {at[v][i], at[v][j]}, std::acos((std::max)(-1.0, (std::min)(1.0, c))) * 180 / M_PI});
          small_input_angle_at_[v] = true;
        }
  }

  Point_2 other_end(std::size_t s, std::size_t v) const {
    return X_.vertices[X_.segments[s][0] == v ? X_.segments[s][1] : X_.segments[s][0]];
  }

  // Do the segments v-a and v-b adjoin: no other segment at v inside the angle between them?
  bool adjoining(std::size_t v, const Point_2& a, const Point_2& b, const std::vector<std::size_t>& segs) const {
    const Point_2& o = X_.vertices[v];
    const Orientation ab = CGAL::orientation(o, a, b);
    if (ab == COLLINEAR) return true; // a straight angle (180 degrees) never fails the condition
    for (std::size_t s : segs) {
      const Point_2 c = other_end(s, v);
      if (c == a || c == b) continue;
      // c strictly inside the convex angle aob
      if (CGAL::orientation(o, a, c) == ab && CGAL::orientation(o, c, b) == ab) return false;
    }
    return true;
  }

  static const Pslg& checked(const Pslg& X) {
    Anisotropic_Voronoi_2::validate_pslg(X, "the PSLG");
    return X;
  }

  // With `convex_hull` (or no segments at all) the hull edges become segments (marker 1, as
  // Triangle marks the hull), split at the input vertices that lie on them: they bound Omega,
  // so they must be protected from encroachment like any other segment.
  static Pslg with_hull(Pslg X) {
    if (!X.convex_hull && !X.segments.empty()) return X;
    std::vector<Point_2> hull;
    CGAL::convex_hull_2(X.vertices.begin(), X.vertices.end(), std::back_inserter(hull));
    std::set<std::pair<std::size_t, std::size_t>> present;
    for (const auto& s : X.segments) present.insert(std::minmax(s[0], s[1]));
    for (std::size_t h = 0; hull.size() > 2 && h < hull.size(); ++h) {
      const Point_2 &p = hull[h], &q = hull[(h + 1) % hull.size()];
      std::vector<std::pair<FT, std::size_t>> on; // input vertices on pq, by distance from p
      for (std::size_t i = 0; i < X.vertices.size(); ++i) {
        const Point_2& r = X.vertices[i];
        if (CGAL::collinear(p, q, r) && !CGAL::collinear_are_strictly_ordered_along_line(r, p, q) &&
            !CGAL::collinear_are_strictly_ordered_along_line(p, q, r))
          on.emplace_back(CGAL::squared_distance(p, r), i);
      }
      std::sort(on.begin(), on.end());
      for (std::size_t k = 0; k + 1 < on.size(); ++k)
        if (present.insert(std::minmax(on[k].second, on[k + 1].second)).second) {
          X.segments.push_back({{on[k].second, on[k + 1].second}});
          if (!X.segment_markers.empty()) X.segment_markers.push_back(1);
        }
    }
    X.convex_hull = false;
    return X;
  }

  Point_2 centroid(const Triangle& t) const {
    const Point_2 &a = point(t[0]), &b = point(t[1]), &c = point(t[2]);
    return Point_2((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
  }

  Pslg X_;
  Traits traits_;
  Criteria criteria_;
  Anisotropic_Voronoi_2::Domain_2<Kernel> domain_;
  std::size_t max_sites_;
  std::unique_ptr<Diagram> diagram_;
  std::vector<Metric_2> size_metric_;
  std::vector<Site_filter> filter_; // of each site
  std::vector<int> marker_;
  std::vector<Subsegment> subs_;
  std::vector<std::size_t> segments_at_; // input segments at each input vertex
  std::vector<bool> small_input_angle_at_; // an input vertex with an input-angle warning
  std::deque<std::size_t> encroached_;
  // The policy's order; ties by owners, then by the box: the order of the diagram's vertices
  // and arcs depends on the addresses its insertions met (so on what the process allocated
  // before), and the policy's ties would too. (One entry per vertex, however often queued.)
  struct Violator_order {
    bool operator()(const Violator& a, const Violator& b) const {
      if (Policy()(a.key, b.key)) return true;
      if (Policy()(b.key, a.key)) return false;
      if (a.owners != b.owners) return a.owners < b.owners;
      if (a.box[0].inf() != b.box[0].inf()) return a.box[0].inf() < b.box[0].inf();
      return a.box[1].inf() < b.box[1].inf();
    }
  };
  std::set<Violator, Violator_order> violators_;
  std::map<Triangle, Mesh_2::Face_badness> badness_; // of the triangles judged so far
  bool done_ = false, scanned_without_progress_ = false;
  Report report_;
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Refines X under `field` with `criteria` (Section 9) and returns the mesh, as
 * `refine_Delaunay_mesh_2()` does for `Mesh_2`. `report`, if given, receives how refinement went
 * (whether `max_sites` stopped it, the input angles and the triangles they force).
 */
template <class MetricField>
Anisotropic_Voronoi_2::Indexed_mesh_2<typename MetricField::Kernel> refine_anisotropic_mesh_2(
    const Anisotropic_Voronoi_2::Pslg_2<typename MetricField::Kernel>& X, const MetricField& field,
    const Anisotropic_mesh_criteria_2<typename MetricField::Kernel>& criteria =
        Anisotropic_mesh_criteria_2<typename MetricField::Kernel>(),
    std::size_t max_sites = 0,
    typename Anisotropic_mesher_2<Anisotropic_refinement_traits_2<MetricField>>::Report* report = nullptr) {
  typedef Anisotropic_refinement_traits_2<MetricField> Traits;
  Anisotropic_mesher_2<Traits> mesher(X, Traits(field), criteria, max_sites);
  mesher.refine_mesh();
  if (report) *report = mesher.report();
  return mesher.mesh();
}

} // namespace CGAL

#endif
