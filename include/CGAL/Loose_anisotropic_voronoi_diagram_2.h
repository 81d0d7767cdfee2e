// The loose anisotropic Voronoi diagram of Section 7, built by the local incremental
// insertion of Section 8.
#ifndef CGAL_LOOSE_ANISOTROPIC_VORONOI_DIAGRAM_2_H
#define CGAL_LOOSE_ANISOTROPIC_VORONOI_DIAGRAM_2_H

#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Local_point_location.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/arc_bounds.h>
#include <CGAL/Arr_observer.h>
#include <CGAL/Arr_walk_along_line_point_location.h>

#include <chrono>
#include <deque>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A loose anisotropic Voronoi diagram (Section 7): a subdivision of the box into faces, each
 * owned by one site, such that every site owns exactly one face that contains it and the
 * owners' paraboloids form a continuous surface. Other faces of a site (orphans) may remain.
 * It grows by insert(), the three steps of Section 8: locate the new site s; find the faces G
 * that the face f of s's paraboloid below the current surface meets, by a search across
 * shared edges that crosses an edge only if s may be nearer than the edge's owners somewhere
 * on it; overlay f with G by inserting, for each owner u of G, the bisector of s and u clipped
 * to a box around u's faces in G, less its pieces inside faces of other owners; give f to s
 * and remove the edges and vertices that became redundant. The search and the clipping boxes
 * are decided with certified intervals; every decision that shapes the diagram is exact.
 *
 * The queries are those of `Anisotropic_Voronoi_2::Voronoi_diagram_base_2`, as for the true
 * diagram `CGAL::Anisotropic_voronoi_diagram_2`, of which a loose diagram can be a copy.
 */
template <class K = Simple_cartesian<Gmpq>,
          class Backend = Anisotropic_Voronoi_2::Bisector_conic_backend<K>>
class Loose_anisotropic_voronoi_diagram_2
  : public Anisotropic_Voronoi_2::Voronoi_diagram_base_2<K, Backend,
                                                         Arr_walk_along_line_point_location> {
  typedef Anisotropic_Voronoi_2::Voronoi_diagram_base_2<K, Backend,
                                                        Arr_walk_along_line_point_location> Base;
  typedef typename Base::Base_arrangement Base_arrangement;
  typedef typename Base_arrangement::Face_handle Face_handle;
  typedef typename Base_arrangement::Halfedge_handle Halfedge_handle;
  typedef typename Base_arrangement::Vertex_handle Vertex_handle;
  typedef Anisotropic_Voronoi_2::Paraboloid_3<K> Paraboloid;
  typedef Anisotropic_Voronoi_2::internal::Interval_box Interval_box;
  typedef Anisotropic_Voronoi_2::internal::Interval Interval;

public:
  typedef typename Base::Site_2 Site_2;
  typedef typename Base::Box_2 Box_2;
  typedef typename Base::Point_2 Point_2;
  typedef typename Base::Face_const_handle Face_const_handle;

  /// Work counters, summed over all insertions (for benchmarks and tests).
  struct Statistics {
    std::size_t insertions = 0;
    std::size_t faces_searched = 0; ///< faces in the sets G
    std::size_t bisectors = 0;      ///< bisector curves built and inserted
    std::size_t faces_merged = 0;   ///< faces given to new sites
    std::size_t walks = 0; ///< point locations not answered near the faces an insertion works in
    std::size_t near_walks = 0; ///< locate_near() calls not answered near the faces it started at
    double search_seconds = 0, overlay_seconds = 0, merge_seconds = 0; ///< time in the 3 steps
  };

  /// An empty diagram of `box`: one face without owner, which the first site takes whole.
  explicit Loose_anisotropic_voronoi_diagram_2(const Box_2& box) : Base(box) {
    for (const auto& side : this->backend().box_sides(box))
      CGAL::insert(static_cast<Base_arrangement&>(*this->arr_), side.first);
    attach();
  }

  /// A copy of a true diagram (Section 9 starts from the diagram of the input vertices).
  explicit Loose_anisotropic_voronoi_diagram_2(const Anisotropic_voronoi_diagram_2<K, Backend>& d)
    : Base(d.box()) {
    this->arr_->assign(d.arrangement()); // which then uses d's traits object: share it
    this->traits_ = d.envelope_traits();
    this->sites_ = d.sites();
    for (std::size_t i = 0; i < this->sites_.size(); ++i) {
      taken_.emplace(this->sites_[i].point, i);
      paraboloids_.push_back(squared_distance(this->sites_[i]));
    }
    attach();
    for (std::size_t i = 0; i < this->sites_.size(); ++i)
      observer_.add_anchor(this->arr_->non_const_handle(this->faces_at_site(i).at(0)));
  }

  Loose_anisotropic_voronoi_diagram_2(const Loose_anisotropic_voronoi_diagram_2&) = delete;
  Loose_anisotropic_voronoi_diagram_2& operator=(const Loose_anisotropic_voronoi_diagram_2&) = delete;

  ~Loose_anisotropic_voronoi_diagram_2() { observer_.detach(); }

  const Statistics& statistics() const { return stats_; }

  /*!
   * Inserts s and returns its index. Throws Anisotropic_Voronoi_2::Invalid_site_error for a
   * site outside the box and Anisotropic_Voronoi_2::Duplicate_site_error for one at the point
   * of another site; the diagram is then unchanged. (A metric that is not positive definite
   * cannot become a Site_2: its constructor throws Invalid_metric_error.) An error of the
   * arrangement traits during the overlay (the conic backend may throw Backend_error) leaves
   * the diagram in an unspecified state.
   */
  std::size_t insert(const Site_2& s) { return insert_from(s, boost::none, {}); }

  /// The same, when the face that contains s (in its interior or on its boundary) is known,
  /// as a mesher knows it; the point location is then skipped.
  std::size_t insert(const Site_2& s, Face_const_handle hint) { return insert_from(s, hint, {}); }

  /// The same, when s lies in or beside the faces of the sites `near`, as for locate_near()
  /// (say a point that a mesher found on an arc or a vertex of their cells): the point
  /// location starts there.
  std::size_t insert(const Site_2& s, const std::vector<std::size_t>& near) {
    return insert_from(s, boost::none, near);
  }

  /*!
   * The sites whose cells contain p, as locate(p) answers; `face`, if given, receives the
   * face whose interior holds p (none when p lies on an arc or a vertex), as locate_face(p).
   * The search starts at the faces of the sites `near`, where p is expected (say the owners
   * of a Voronoi vertex beside p, or the ends of a segment that p splits), and falls back to
   * the walk of locate().
   */
  std::vector<std::size_t> locate_near(const Point_2& p, const std::vector<std::size_t>& near,
                                       boost::optional<Face_const_handle>* face = nullptr) const {
    if (this->box_.has_on_unbounded_side(p))
      throw Anisotropic_Voronoi_2::Invalid_site_error("point outside the box");
    std::set<Face_handle> start;
    for (std::size_t i : near) start.insert(observer_.anchor.at(i));
    const typename Base::Location::Type obj =
        this->locate_exact(p, Local_point_location(*this->arr_, start, *this->pl_, &stats_.near_walks));
    if (face) {
      const Face_const_handle* f = Base::Location::template assign<Face_const_handle>(&obj);
      *face = f ? boost::make_optional(*f) : boost::none;
    }
    return Base::visit(obj, [this](auto h) { return this->owners(h); });
  }

private:
  typedef std::map<std::pair<const void*, std::size_t>, Sign> Sign_cache;
  typedef Anisotropic_Voronoi_2::internal::Local_point_location<Base_arrangement,
                                                                typename Base::Point_location>
      Local_point_location;
  typedef typename Base::Geom_traits::Conic_coefficients Conic_coefficients;
  typedef Anisotropic_Voronoi_2::internal::Interval_conic Interval_conic;
  struct Bisector { // d_a^2 - d_u^2, exactly and in intervals
    Conic_coefficients exact;
    Interval_conic intervals;
  };

  // The halfedges (both of each edge) that lie on the bisector of the new site and a site u.
  typedef std::map<const void*, std::size_t> On_bisector;

  // Keeps the owner of a face that an inserted curve splits, records the faces that inserted
  // curves touch (a curve may also dangle in a face without splitting it), and the edges that
  // the bisector of the new site and `owner` is made of, pieces split from them included
  // (those of the bisector being inserted also in `fresh`); keeps these records (and the
  // sets of faces) true when edges are removed or merged.
  // Keeps `anchor`, a face at or beside each site for point location near it: the face that
  // held the site when it was inserted, or the part of it that a split kept, or the face it
  // merged into (and reanchor() moves it off faces that other sites take).
  struct Split_observer : Arr_observer<Base_arrangement> {
    std::set<Face_handle>* searched = nullptr; // G, and the faces it splits into
    std::set<Face_handle>* holding = nullptr;  // the faces that held s, and those they split into
    std::set<Face_handle>* touched = nullptr;
    On_bisector* on_bisector = nullptr;
    std::size_t owner = 0;
    std::vector<Halfedge_handle> fresh;
    std::vector<Face_handle> anchor;                           // by site
    std::map<const void*, std::vector<std::size_t>> anchored; // the sites a face is anchor of
    void add_anchor(Face_handle f) { // of the next site
      anchor.push_back(f);
      anchored[&*f].push_back(anchor.size() - 1);
    }
    // Anchors site i at f (the caller drops i from the list of its former anchor).
    void move_anchor(std::size_t i, Face_handle f) {
      anchor[i] = f;
      anchored[&*f].push_back(i);
    }
    void before_merge_face(Face_handle f1, Face_handle f2, Halfedge_handle) override {
      for (std::set<Face_handle>* faces : {searched, holding, touched})
        if (faces && faces->erase(f2)) faces->insert(f1);
      const auto it = anchored.find(&*f2); // f1 remains, f2 is deleted
      if (it == anchored.end()) return;
      const std::vector<std::size_t> moving = std::move(it->second);
      anchored.erase(it);
      for (std::size_t i : moving) move_anchor(i, f1);
    }
    void after_split_face(Face_handle f, Face_handle nf, bool) override {
      nf->set_data(f->surfaces_begin(), f->surfaces_end());
      if (searched && searched->count(f)) searched->insert(nf);
      if (holding && holding->count(f)) holding->insert(nf);
      if (touched) touched->insert(nf);
    }
    void after_create_edge(Halfedge_handle e) override {
      if (touched) touched->insert(e->face());
      if (on_bisector) record(e, owner);
    }
    void after_split_edge(Halfedge_handle e1, Halfedge_handle e2) override {
      if (!on_bisector) return;
      const auto it = on_bisector->find(&*e1);
      if (it != on_bisector->end()) record(e2, it->second);
    }
    void before_remove_edge(Halfedge_handle e) override { forget(e); }
    void before_merge_edge(Halfedge_handle, Halfedge_handle e2,
                           const typename Base::Arr_curve_2&) override {
      forget(e2); // e1 remains, on the same curve
    }
    void record(Halfedge_handle e, std::size_t u) {
      (*on_bisector)[&*e] = u;
      (*on_bisector)[&*e->twin()] = u;
      if (u == owner) fresh.push_back(e);
    }
    void forget(Halfedge_handle e) {
      if (!on_bisector) return;
      on_bisector->erase(&*e);
      on_bisector->erase(&*e->twin());
    }
  };

  void attach() {
    observer_.attach(static_cast<Base_arrangement&>(*this->arr_));
    this->attach_point_location();
  }

  std::size_t insert_from(const Site_2& s, boost::optional<Face_const_handle> hint,
                          const std::vector<std::size_t>& near) {
    const std::size_t n = this->sites_.size();
    this->check_new_site(s, n, taken_);
    new_bisectors_.clear();
    new_paraboloid_ = squared_distance(s);
    const Paraboloid ps{n, s, this->box_};

    typedef std::chrono::steady_clock Clock;
    auto lap = [](Clock::time_point& t) {
      const Clock::time_point now = Clock::now();
      const double d = std::chrono::duration<double>(now - t).count();
      t = now;
      return d;
    };
    Clock::time_point t = Clock::now();
    // Step 1: the faces G that f may meet.
    std::set<Face_handle> searched;
    std::deque<Face_handle> queue;
    std::set<Face_handle> start; // near, else the last site, where mesh-like sequences go on
    for (std::size_t i : near) start.insert(observer_.anchor.at(i)); // (nothing changed yet)
    if (start.empty() && n > 0) start.insert(observer_.anchor.back());
    const Local_point_location near_start(*this->arr_, start, *this->pl_, &stats_.walks);
    std::set<Face_handle> holding;
    for (Face_handle g : faces_at(s, hint, near_start)) {
      holding.insert(g);
      if (searched.insert(g).second) queue.push_back(g);
    }
    while (!queue.empty()) {
      const Face_handle g = queue.front();
      queue.pop_front();
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Face_handle g2 = h->twin()->face();
        if (!g2->is_unbounded() && !searched.count(g2) && may_be_nearer(ps, h) &&
            searched.insert(g2).second)
          queue.push_back(g2);
      });
    }
    stats_.faces_searched += searched.size();
    stats_.search_seconds += lap(t);

    // Step 2: overlay. For each owner u in G, the bisector of s and u in a box around u's
    // faces of G: then d_s - d_u has one sign on every face that G splits into.
    std::map<std::size_t, Interval_box> around;
    for (Face_handle g : searched) {
      if (!this->has_owner(g)) continue;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Interval_box b = edge_box(h, edge_bisector(h));
        auto it = around.find(this->owner(g));
        if (it == around.end()) around.emplace(this->owner(g), b);
        else it->second = it->second.join(b);
      });
    }
    std::set<Face_handle> touched;
    On_bisector on_bisector;
    const Local_point_location local(*this->arr_, searched, *this->pl_, &stats_.walks);
    {
      struct Watch { // the observer must not keep pointers to these sets if anything throws
        Split_observer& o;
        ~Watch() {
          o.searched = o.holding = nullptr;
          o.touched = nullptr;
          o.on_bisector = nullptr;
        }
      } watch{observer_};
      observer_.searched = &searched;
      observer_.holding = &holding;
      observer_.touched = &touched;
      observer_.on_bisector = &on_bisector;
      for (const auto& ub : around) {
        observer_.owner = ub.first;
        observer_.fresh.clear();
        std::vector<typename Backend::Curve_or_point> parts;
        this->backend().clip_to_box(bisector(ps, ub.first).exact, clip_box(ub.second),
                                    std::back_inserter(parts));
        for (const auto& part : parts)
          if (const auto* cv = boost::get<typename Base::Arr_curve_2>(&part)) {
            CGAL::insert(static_cast<Base_arrangement&>(*this->arr_), *cv, local);
            ++stats_.bisectors;
          }
        // Its pieces inside faces of other owners are redundant (d_s - d_w keeps one sign
        // across them, w's own bisector with s splits w's faces): removed now, the bisectors
        // inserted next do not meet them.
        std::set<Halfedge_handle> foreign;
        for (Halfedge_handle h : observer_.fresh)
          if (has_one_owner(h) && this->owner(h->face()) != ub.first)
            foreign.insert(&*h < &*h->twin() ? h : h->twin());
        observer_.fresh.clear();
        remove_edges(foreign);
      }
    }
    stats_.overlay_seconds += lap(t);

    // Step 3: f is the component, around s, of the faces of G where s is nearer, connected
    // across edges where s is nearer too. Give it to s.
    Sign_cache cache;
    // On an edge of the bisector of s and u, d_s - d_u is zero: no need to ask the traits.
    auto edge_sign = [&](Halfedge_handle h, Face_handle g) {
      const auto it = on_bisector.find(&*h);
      if (it != on_bisector.end() && this->has_owner(g) && it->second == this->owner(g)) return ZERO;
      return this->edge_sign(ps, h, g, cache);
    };
    std::vector<Face_handle> f;
    std::set<Face_handle> in_f;
    // s is in one of the faces that held it before the overlay, split or not.
    const Local_point_location near_s(*this->arr_, holding, *this->pl_, &stats_.walks);
    for (Face_handle g : faces_at(s, boost::none, near_s))
      if (in_f.insert(g).second) f.push_back(g);
    for (std::size_t i = 0; i < f.size(); ++i)
      for_each_boundary_halfedge(f[i], [&](Halfedge_handle h) {
        const Face_handle g2 = h->twin()->face();
        if (searched.count(g2) && !in_f.count(g2) && edge_sign(h, f[i]) == NEGATIVE &&
            face_sign(ps, g2, cache) == NEGATIVE) {
          in_f.insert(g2);
          f.push_back(g2);
        }
      });
    for (Face_handle g : f) g->set_data(ps);
    for (Face_handle g : f) reanchor(g);
    stats_.faces_merged += f.size();
    observer_.add_anchor(f.front());
    remove_redundant(searched, touched);
    stats_.merge_seconds += lap(t);

    this->sites_.push_back(s);
    paraboloids_.push_back(new_paraboloid_);
    taken_.emplace(s.point, n);
    bisectors_.insert(new_bisectors_.begin(), new_bisectors_.end()); // now of a site
    new_bisectors_.clear();
    this->invalidate();
    ++stats_.insertions;
    return n;
  }

  // The bounded faces whose closure contains the point of s: the hint, or by the point
  // location pl (a hint outside the box cannot hold s).
  template <class PL>
  std::vector<Face_handle> faces_at(const Site_2& s, boost::optional<Face_const_handle> hint,
                                    const PL& pl) const {
    std::vector<Face_handle> r;
    const std::vector<Face_const_handle> around =
        hint && !(*hint)->is_unbounded() ? std::vector<Face_const_handle>{*hint}
                                         : this->faces_around(s.point, pl);
    for (Face_const_handle f : around)
      if (!f->is_unbounded()) r.push_back(this->arr_->non_const_handle(f));
    return r;
  }

  template <class F>
  static void for_each_boundary_halfedge(Face_handle g, F f) {
    auto ccb = [&](typename Base_arrangement::Ccb_halfedge_circulator c) {
      auto start = c;
      do f(Halfedge_handle(c)); while (++c != start);
    };
    if (!g->is_unbounded()) ccb(g->outer_ccb());
    for (auto it = g->inner_ccbs_begin(); it != g->inner_ccbs_end(); ++it) ccb(*it);
  }

  // d_a^2 - d_u^2. An insertion asks for the same few bisectors at every edge and vertex it
  // looks at, and for those of neighbouring sites again in the next insertions: they are kept
  // for good, those of the site being inserted apart until the insertion succeeds.
  const Bisector& bisector(const Paraboloid& a, std::size_t u) const {
    std::map<std::pair<std::size_t, std::size_t>, Bisector>& cache =
        a.index == this->sites_.size() ? new_bisectors_ : bisectors_;
    const auto key = std::make_pair(a.index, u);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Bisector b;
    const auto reverse = bisectors_.find(std::make_pair(u, a.index));
    if (reverse != bisectors_.end()) { // d_a^2 - d_u^2 = -(d_u^2 - d_a^2)
      for (int i = 0; i < 6; ++i) {
        b.exact[i] = -reverse->second.exact[i];
        b.intervals[i] = -reverse->second.intervals[i];
      }
    } else {
      auto paraboloid = [this](std::size_t i) -> const Conic_coefficients& {
        return i == this->sites_.size() ? new_paraboloid_ : paraboloids_[i];
      };
      b.exact = typename Base::Geom_traits::Construct_bisector_coefficients_2()(paraboloid(a.index),
                                                                                paraboloid(u));
      b.intervals = Anisotropic_Voronoi_2::internal::interval_conic(b.exact);
    }
    return cache.emplace(key, std::move(b)).first->second;
  }

  // The bisector that the edge of h lies on, if it separates two owners; null for the box
  // sides (segments) and for an edge with one owner on both sides (not left by insert()).
  const Bisector* edge_bisector(Halfedge_handle h) const {
    const Face_handle f = h->face(), g = h->twin()->face();
    if (!this->has_owner(f) || !this->has_owner(g) || this->owner(f) == this->owner(g))
      return nullptr;
    return &bisector(Paraboloid{this->owner(f), this->sites_[this->owner(f)], this->box_},
                     this->owner(g));
  }

  // A certified box around the edge of h, given its bisector e (edge_bisector(h)).
  Interval_box edge_box(Halfedge_handle h, const Bisector* e) const {
    const auto p = this->backend().to_interval(h->source()->point());
    const auto q = this->backend().to_interval(h->target()->point());
    const Interval_box a{p[0], p[1]}, b{q[0], q[1]};
    const Face_handle f = h->face(), g = h->twin()->face();
    if (!e && this->has_owner(f) && this->has_owner(g)) { // one owner: the whole box is safe
      const Box_2& B = this->box_;
      using Anisotropic_Voronoi_2::internal::interval;
      return {Interval(interval(B.xmin()).inf(), interval(B.xmax()).sup()),
              Interval(interval(B.ymin()).inf(), interval(B.ymax()).sup())};
    }
    if (!e) return a.join(b);
    return Anisotropic_Voronoi_2::internal::conic_arc_box(e->exact, e->intervals, a, b,
                                                          this->backend().is_vertical(h->curve()));
  }

  // Can s be nearer than the owner of h's face somewhere on h's edge? (false only if certain:
  // d_s^2 - d_owner^2 is positive on the part of the edge's box near its bisector)
  bool may_be_nearer(const Paraboloid& ps, Halfedge_handle h) const {
    if (!this->has_owner(h->face())) return true;
    const Bisector* e = edge_bisector(h);
    return Anisotropic_Voronoi_2::internal::may_be_negative_on(
        e ? &e->intervals : nullptr, bisector(ps, this->owner(h->face())).intervals, edge_box(h, e));
  }

  // The rational box a clipping box of doubles stands for, inside the diagram's box.
  Box_2 clip_box(const Interval_box& b) const {
    const Box_2& B = this->box_;
    return Box_2(Point_2((std::max)(typename K::FT(b.x.inf()), B.xmin()),
                         (std::max)(typename K::FT(b.y.inf()), B.ymin())),
                 Point_2((std::min)(typename K::FT(b.x.sup()), B.xmax()),
                         (std::min)(typename K::FT(b.y.sup()), B.ymax())));
  }

  // Sign of d_s - d_u at a vertex, u being the owner of a face around it: from the vertex's
  // interval box when that decides, else exactly (unless `filter_only`, then ZERO).
  Sign vertex_sign(const Paraboloid& ps, Vertex_handle v, std::size_t u, Sign_cache& cache,
                   bool filter_only = false) const {
    const auto key = std::make_pair(static_cast<const void*>(&*v), u);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const Bisector& f = bisector(ps, u);
    const auto p = this->backend().to_interval(v->point());
    const Interval r = Anisotropic_Voronoi_2::internal::evaluate(f.intervals, Interval_box{p[0], p[1]});
    Sign sg = ZERO;
    if (r.inf() > 0) sg = POSITIVE;
    else if (r.sup() < 0) sg = NEGATIVE;
    else if (filter_only) return ZERO;
    else sg = this->backend().sign_at(f.exact, v->point());
    cache.emplace(key, sg);
    return sg;
  }

  // Sign of d_s - d_owner on a face of G after the overlay (it has one sign there): at a
  // vertex of its boundary where it is not zero, else along an edge, else just beside one
  // that lies on the bisector.
  Sign face_sign(const Paraboloid& ps, Face_handle g, Sign_cache& cache) const {
    if (!this->has_owner(g)) return NEGATIVE;
    const std::size_t u = this->owner(g);
    Sign r = ZERO;
    for (bool filter_only : {true, false})
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        if (r == ZERO) r = vertex_sign(ps, h->target(), u, cache, filter_only);
      });
    if (r != ZERO) return r;
    const Paraboloid pu{u, this->sites_[u], this->box_};
    const Halfedge_handle h = g->is_unbounded() ? *g->inner_ccbs_begin() : g->outer_ccb();
    r = Sign(this->traits_->compare_z_at_xy_3_object()(h->curve(), ps, pu));
    if (r != ZERO) return r;
    return h->direction() == ARR_LEFT_TO_RIGHT
               ? Sign(this->traits_->compare_z_at_xy_above_3_object()(h->curve(), ps, pu))
               : Sign(this->traits_->compare_z_at_xy_below_3_object()(h->curve(), ps, pu));
  }

  // Sign of d_s - d_owner(g) in the interior of the edge of h (g is one of its faces): it has
  // one sign there, that of an end where it is not zero.
  Sign edge_sign(const Paraboloid& ps, Halfedge_handle h, Face_handle g, Sign_cache& cache) const {
    if (!this->has_owner(g)) return NEGATIVE;
    const std::size_t u = this->owner(g);
    for (bool filter_only : {true, false})
      for (Vertex_handle v : {h->source(), h->target()}) {
        const Sign r = vertex_sign(ps, v, u, cache, filter_only);
        if (r != ZERO) return r;
      }
    return Sign(this->traits_->compare_z_at_xy_3_object()(
        h->curve(), ps, Paraboloid{u, this->sites_[u], this->box_}));
  }

  // The sites anchored at g, which a new site took, move to a neighbour of g that they own
  // (the rest of their cell, across the new bisector), so that anchors do not drift away.
  void reanchor(Face_handle g) {
    const auto it = observer_.anchored.find(&*g);
    if (it == observer_.anchored.end()) return;
    std::vector<std::size_t> stay;
    for (std::size_t i : it->second) {
      boost::optional<Face_handle> to;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Face_handle n = h->twin()->face();
        if (!to && this->has_owner(n) && this->owner(n) == i) to = n;
      });
      if (!to) stay.push_back(i);
      else observer_.move_anchor(i, *to);
    }
    if (stay.empty()) observer_.anchored.erase(it);
    else it->second = stay;
  }

  bool has_one_owner(Halfedge_handle h) const {
    const Face_handle a = h->face(), b = h->twin()->face();
    return this->has_owner(a) && this->has_owner(b) && this->owner(a) == this->owner(b);
  }

  // Removes the edges with one owner on both sides among the faces the insertion touched.
  void remove_redundant(const std::set<Face_handle>& searched, const std::set<Face_handle>& touched) {
    std::set<Halfedge_handle> edges;
    auto collect = [&](Face_handle g) {
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        if (has_one_owner(h)) edges.insert(&*h < &*h->twin() ? h : h->twin());
      });
    };
    for (Face_handle g : searched) collect(g);
    for (Face_handle g : touched) collect(g);
    remove_edges(edges);
  }

  // Removes the edges (one halfedge of each), with the vertices this leaves isolated, and
  // merges the edges at a vertex of degree two when they form one curve.
  void remove_edges(const std::set<Halfedge_handle>& edges) {
    Base_arrangement& arr = *this->arr_;
    // remove_edge() also removes the ends it leaves isolated; track the ends that survive.
    std::set<Vertex_handle> ends;
    for (Halfedge_handle e : edges) {
      for (Vertex_handle v : {e->source(), e->target()}) {
        if (v->degree() == 1) ends.erase(v);
        else ends.insert(v);
      }
      arr.remove_edge(e);
    }
    // Two edges on one curve through a vertex of degree two become one.
    const auto& traits = *this->traits_;
    for (Vertex_handle v : ends) {
      if (v->degree() != 2) continue;
      const Halfedge_handle a = v->incident_halfedges(), b = std::next(v->incident_halfedges());
      if (!traits.are_mergeable_2_object()(a->curve(), b->curve())) continue;
      typename Base::Arr_curve_2 c;
      traits.merge_2_object()(a->curve(), b->curve(), c);
      arr.merge_edge(a, b, c);
    }
  }

  static Conic_coefficients squared_distance(const Site_2& s) {
    return typename Base::Geom_traits::Construct_squared_distance_coefficients_2()(s);
  }

  std::map<Point_2, std::size_t> taken_;
  // The sites' polynomials d^2 (their paraboloids), and that of the site being inserted: a
  // site's bisectors are their differences.
  std::vector<Conic_coefficients> paraboloids_;
  Conic_coefficients new_paraboloid_;
  mutable std::map<std::pair<std::size_t, std::size_t>, Bisector> bisectors_, new_bisectors_;
  Split_observer observer_;
  mutable Statistics stats_; // locate_near() counts too
};

} // namespace CGAL

#endif
