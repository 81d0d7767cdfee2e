// The loose anisotropic Voronoi diagram of Section 7, built by the local incremental
// insertion of Section 8.
#ifndef CGAL_LOOSE_ANISOTROPIC_VORONOI_DIAGRAM_2_H
#define CGAL_LOOSE_ANISOTROPIC_VORONOI_DIAGRAM_2_H

#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Local_point_location.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Filter_control.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/arc_bounds.h>
#include <CGAL/Arr_observer.h>
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Surface_sweep_2/Arr_default_overlay_traits_base.h>
#include <CGAL/Arr_walk_along_line_point_location.h>

#include <boost/container/flat_map.hpp>
#include <boost/container/flat_set.hpp>
#include <boost/container/small_vector.hpp>
#include <boost/functional/hash.hpp>

#include <algorithm>
#include <chrono>
#include <unordered_map>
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
 * on it; overlay f with G by inserting, for each owner u of G, the pieces of the bisector of
 * s and u (clipped to the vertical slab of u's faces in G) that lie inside u's faces; give f
 * to s and remove the edges and vertices that became redundant. The search and the clipping
 * slabs are decided with certified intervals; every decision that shapes the diagram is exact.
 *
 * The queries are those of `Anisotropic_Voronoi_2::Voronoi_diagram_base_2`, as for the true
 * diagram `CGAL::Anisotropic_voronoi_diagram_2`, of which a loose diagram can be a copy.
 */
template <class K = Simple_cartesian<Gmpq>,
          class Backend = Anisotropic_Voronoi_2::Bisector_conic_backend<K>>
class Loose_anisotropic_voronoi_diagram_2
  : public Anisotropic_Voronoi_2::Voronoi_diagram_base_2<
        K, Backend, Arr_walk_along_line_point_location,
        Anisotropic_Voronoi_2::internal::Owner_arrangement_2<
            Anisotropic_Voronoi_2::Env_paraboloid_traits_3<Backend, K>>> {
  typedef Anisotropic_Voronoi_2::Voronoi_diagram_base_2<
      K, Backend, Arr_walk_along_line_point_location,
      Anisotropic_Voronoi_2::internal::Owner_arrangement_2<
          Anisotropic_Voronoi_2::Env_paraboloid_traits_3<Backend, K>>>
      Base;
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
  typedef typename Base::Arr_point_2 Arr_point_2;
  typedef typename Base::Arr_curve_2 Arr_curve_2;

  /// Work counters, summed over all insertions (for benchmarks and tests).
  struct Statistics {
    std::size_t insertions = 0;
    std::size_t faces_searched = 0; ///< faces in the sets G
    std::size_t bisectors = 0;      ///< bisector curves built and inserted
    std::size_t local_overlays = 0; ///< bisectors inserted at their cuts (Overlay::local)
    std::size_t zone_overlays = 0;  ///< bisectors inserted by a zone traversal
    std::size_t pencil_edges = 0;   ///< edges whose cuts came from an earlier owner's overlay
    std::size_t faces_merged = 0;   ///< faces given to new sites
    std::size_t bisector_sweeps = 0;  ///< sweeps of the kept bisectors of dead pairs
    std::size_t cached_bisectors = 0; ///< bisectors of pairs of sites kept now (not summed)
    std::size_t walks = 0; ///< point locations not answered near the faces an insertion works in
    std::size_t near_walks = 0; ///< locate_near() calls not answered near the faces it started at
    double search_seconds = 0, overlay_seconds = 0, merge_seconds = 0; ///< time in the 3 steps
  };

  /// An empty diagram of `box`: one face without owner, which the first site takes whole.
  explicit Loose_anisotropic_voronoi_diagram_2(const Box_2& box) : Base(box) {
    for (const auto& side : this->backend().box_sides(box))
      CGAL::insert(static_cast<Base_arrangement&>(*this->arr_), side.first);
    for (auto f = this->arr_->faces_begin(); f != this->arr_->faces_end(); ++f)
      f->set_data(Anisotropic_Voronoi_2::internal::no_owner);
    attach();
  }

  /// A copy of a true diagram (Section 9 starts from the diagram of the input vertices).
  explicit Loose_anisotropic_voronoi_diagram_2(const Anisotropic_voronoi_diagram_2<K, Backend>& d)
    : Base(d.box()) {
    // The same faces with their owners' indices: an overlay with an arrangement without
    // curves (the DCELs differ). On d's traits object, with the bisectors it keeps (the
    // arrangement made on the base's own traits goes first).
    this->arr_.reset();
    this->traits_ = d.envelope_traits();
    this->arr_ = std::make_unique<typename Base::Arrangement_2>(this->traits_.get());
    const typename Base::Arrangement_2 empty(this->traits_.get());
    Copy_owners copy;
    CGAL::overlay(d.arrangement(), empty, *this->arr_, copy);
    this->sites_ = d.sites();
    for (const Site_2& s : this->sites_) squared_distances_.push_back(squared_distance(s));
    attach();
    for (std::size_t i = 0; i < this->sites_.size(); ++i)
      observer_.add_anchor(this->arr_->non_const_handle(this->faces_at_site(i).at(0)));
  }

  Loose_anisotropic_voronoi_diagram_2(const Loose_anisotropic_voronoi_diagram_2&) = delete;
  Loose_anisotropic_voronoi_diagram_2& operator=(const Loose_anisotropic_voronoi_diagram_2&) = delete;

  ~Loose_anisotropic_voronoi_diagram_2() { observer_.detach(); }

  const Statistics& statistics() const { return stats_; }

  /*!
   * How step 2 inserts the bisector of the new site s and an owner u of G. `local` (the
   * default) cuts it where it meets the boundary of u's faces in G, splits those edges there
   * and inserts the pieces inside these faces between the cut vertices, never looking at
   * other faces. It hands the bisector to `zone` in the cases it does not handle: the
   * bisector overlaps an edge of these faces, or is a closed curve that meets no edge (a
   * small ellipse inside a face), or is a pair of lines that cross inside the box.
   * `zone` inserts the bisector clipped to a box around u's faces in G with CGAL::insert(),
   * a zone traversal through every face it crosses, and then removes its pieces inside faces
   * of other owners. Both give the same diagram; `zone` alone is there to cross-check.
   */
  enum class Overlay { local, zone };
  void set_overlay(Overlay o) { overlay_ = o; }

  /*!
   * Inserts s and returns its index. Throws Anisotropic_Voronoi_2::Invalid_site_error for a
   * site outside the box and Anisotropic_Voronoi_2::Duplicate_site_error for one at the point
   * of another site; the diagram is then unchanged. (A metric that is not positive definite
   * cannot become a Site_2: its constructor throws Invalid_metric_error.) An error of the
   * arrangement traits during the overlay (the conic backend may throw Backend_error) leaves
   * the diagram in an unspecified state. The rounding mode is the caller's again afterwards,
   * also when it throws (upward during the call if the backend allows, see any_rounding_mode).
   */
  std::size_t insert(const Site_2& s) { return insert_from(s, boost::none, {}); }

  /// The same, when the face that contains s (in its interior or on its boundary) is known,
  /// as a mesher knows it; the point location is then skipped.
  /// \pre the closure of `hint` contains s (checked unless preconditions are off: a wrong
  /// hint would give s a face elsewhere, and its duplicate check looks at the hint alone).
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
    Face_set start;
    for (std::size_t i : near) start.insert(observer_.anchor.at(i));
    const typename Base::Location::Type obj =
        this->locate_exact(p, Local_point_location(*this->arr_, start, *this->pl_, &stats_.near_walks));
    if (face) {
      const Face_const_handle* f = Base::Location::template assign<Face_const_handle>(&obj);
      *face = f ? boost::make_optional(*f) : boost::none;
    }
    return Base::visit(obj, [this](auto h) { return this->owners(h); });
  }

  /// Right after insert() returned i, the face it gave site i: the site's whole cell (a new
  /// site has one face). Later, a face at or beside the site, where locating near it starts.
  Face_const_handle face_of(std::size_t i) const { return observer_.anchor.at(i); }

protected:
  // From the site's anchor (orphans() asks for every site: a walk from the box's side would
  // cross half the diagram each time); by the base's point location for a site without one
  // yet (while the copy of a true diagram anchors its sites).
  std::vector<Face_const_handle> faces_around_site(std::size_t i) const override {
    if (i >= observer_.anchor.size()) return Base::faces_around_site(i);
    const Face_set start{observer_.anchor[i]};
    return this->faces_around(this->sites_[i].point,
                              Local_point_location(*this->arr_, start, *this->pl_));
  }

private:
  // The sets and maps an insertion works with hold a few dozen entries: sorted small vectors,
  // which allocate nothing at that size.
  template <class T, std::size_t N>
  using Small = boost::container::small_vector<T, N>;
  template <class T, std::size_t N = 16>
  using Set = boost::container::flat_set<T, std::less<T>, Small<T, N>>;
  template <class K1, class T, std::size_t N = 32>
  using Map = boost::container::flat_map<K1, T, std::less<K1>, Small<std::pair<K1, T>, N>>;
  typedef Set<Face_handle> Face_set;
  typedef Small<Interval_box, 4> Part_boxes;
  typedef Small<Arr_curve_2, 4> Curves; // the x-monotone parts of a clipped bisector
  typedef Map<std::pair<const void*, std::size_t>, Sign> Sign_cache;
  typedef Anisotropic_Voronoi_2::internal::Local_point_location<
      Base_arrangement, typename Base::Point_location, Face_set>
      Local_point_location;
  typedef typename Backend::Integer_coefficients Integer_coefficients;
  typedef Anisotropic_Voronoi_2::internal::Interval_conic Interval_conic;
  // A site's polynomial d^2 (its paraboloid), exactly (integers over a common denominator)
  // and in intervals.
  struct Squared_distance {
    Anisotropic_Voronoi_2::internal::Scaled_integer_conic exact;
    Interval_conic intervals;
  };
  // d_a^2 - d_u^2: in intervals (the difference of theirs, so that a bisector the filters
  // decide needs no exact numbers), and on first use exactly, as primitive integers (a
  // multiple of sign exact_sign_, whose first non-zero coefficient is positive: the same
  // curve, the integers that its Conic_2 shares, and no rational arithmetic).
  struct Bisector {
    std::size_t a, u;
    Interval_conic intervals;
    mutable boost::optional<Integer_coefficients> exact_;
    mutable Sign exact_sign_ = ZERO;
    bool separates = false; // (for forget_dead_bisectors(): an edge lies on it)
  };

  // One halfedge of h's edge, the same for both: an edge's key in the maps and sets below.
  static Halfedge_handle edge_of(Halfedge_handle h) { return &*h < &*h->twin() ? h : h->twin(); }
  static const void* edge_key(Halfedge_handle h) { return &*edge_of(h); }

  // The edges (by edge_key) that lie on the bisector of the new site and a site u.
  typedef Map<const void*, std::size_t> On_bisector;

  // What the local overlay of an owner u of G found, for the owners after it. On an edge
  // between faces of u and w, d_s - d_u and d_s - d_w vanish at the same points (the pencil
  // of s, u, w: d_s - d_w = (d_s - d_u) + (d_u - d_w)), so w's overlay takes its cuts there
  // from u's instead of intersecting the curves again. An edge is `complete` for u when
  // every point of it where d_s = d_u is one of its ends, and these ends are `cut` for u.
  struct Pencil {
    Map<const void*, std::size_t, 64> complete; // edge_key -> u (the edges of a few faces)
    boost::container::flat_multimap<const void*, std::size_t, std::less<const void*>,
                                    Small<std::pair<const void*, std::size_t>, 16>>
        cut; // vertex -> u
    bool is_cut(Vertex_handle v, std::size_t u) const {
      const auto r = cut.equal_range(&*v);
      return std::any_of(r.first, r.second, [u](const auto& c) { return c.second == u; });
    }
  };

  // The overlay that copies a true diagram: each face takes the owner of the true face it
  // lies in (the other arrangement has one face). The base does nothing for the vertices and
  // edges; it is the one CGAL's Arr_face_overlay_traits derives from (which would read
  // data() of the true diagram's faces, which have lists of surfaces instead).
  typedef Anisotropic_voronoi_diagram_2<K, Backend> True_diagram;
  struct Copy_owners
    : _Arr_default_overlay_traits_base<typename True_diagram::Arrangement_2,
                                       typename Base::Arrangement_2, typename Base::Arrangement_2> {
    void create_face(typename True_diagram::Face_const_handle t,
                     typename Base::Face_const_handle, Face_handle f) const {
      f->set_data(True_diagram::has_owner(t) ? True_diagram::owner(t)
                                             : Anisotropic_Voronoi_2::internal::no_owner);
    }
  };

  // Keeps the owner of a face that an inserted curve splits, records the faces that inserted
  // curves touch (a curve may also dangle in a face without splitting it), and the edges that
  // the bisector of the new site and `owner` is made of, pieces split from them included
  // (those of the bisector being inserted also in `fresh`); keeps these records (and the
  // sets of faces) true when edges are removed or merged.
  // Keeps `anchor`, a face at or beside each site for point location near it: the face that
  // held the site when it was inserted, or the part of it that a split kept, or the face it
  // merged into (and reanchor() moves it off faces that other sites take).
  struct Split_observer : Arr_observer<Base_arrangement> {
    Face_set* searched = nullptr; // G, and the faces it splits into
    Face_set* holding = nullptr;  // the faces that held s, and those they split into
    Face_set* touched = nullptr;
    On_bisector* on_bisector = nullptr;
    Pencil* pencil = nullptr;
    std::size_t owner = 0;
    std::vector<Halfedge_handle> fresh;
    Set<Vertex_handle> created; // the vertices created since it was last cleared
    std::vector<Face_handle> anchor;                           // by site
    // the sites a face is anchor of (hashed: looked up a few times an insertion; mostly one)
    std::unordered_map<const void*, Small<std::size_t, 1>> anchored;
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
      for (Face_set* faces : {searched, holding, touched})
        if (faces && faces->erase(f2)) faces->insert(f1);
      const auto it = anchored.find(&*f2); // f1 remains, f2 is deleted
      if (it == anchored.end()) return;
      const Small<std::size_t, 1> moving = std::move(it->second);
      anchored.erase(it);
      for (std::size_t i : moving) move_anchor(i, f1);
    }
    void after_split_face(Face_handle f, Face_handle nf, bool) override {
      nf->set_data(f->data());
      if (searched && searched->count(f)) searched->insert(nf);
      if (holding && holding->count(f)) holding->insert(nf);
      if (touched) touched->insert(nf);
    }
    void after_create_edge(Halfedge_handle e) override {
      if (touched) touched->insert(e->face());
      if (on_bisector) record(e, owner);
    }
    void after_split_edge(Halfedge_handle e1, Halfedge_handle e2) override {
      if (pencil) { // both pieces stay complete; the new vertex is no cut (none is inside)
        const auto it = pencil->complete.find(edge_key(e1));
        if (it != pencil->complete.end()) {
          const std::size_t u = it->second; // (inserting moves the entries)
          pencil->complete[edge_key(e2)] = u;
        }
      }
      if (!on_bisector) return;
      const auto it = on_bisector->find(edge_key(e1));
      if (it != on_bisector->end()) record(e2, it->second);
    }
    void before_remove_edge(Halfedge_handle e) override { forget(e); }
    void after_create_vertex(Vertex_handle v) override { created.insert(v); }
    void before_remove_vertex(Vertex_handle v) override {
      created.erase(v);
      if (!pencil) return;
      pencil->cut.erase(&*v);
    }
    void before_merge_edge(Halfedge_handle e1, Halfedge_handle e2,
                           const typename Base::Arr_curve_2&) override {
      forget(e2); // e1 remains, on the same curve
      if (pencil) pencil->complete.erase(edge_key(e1)); // nor is it complete unless both were
    }
    void record(Halfedge_handle e, std::size_t u) {
      (*on_bisector)[edge_key(e)] = u;
      if (u == owner) fresh.push_back(e);
    }
    void forget(Halfedge_handle e) {
      if (pencil) pencil->complete.erase(edge_key(e));
      if (on_bisector) on_bisector->erase(edge_key(e));
    }
  };

  void attach() {
    observer_.attach(static_cast<Base_arrangement&>(*this->arr_));
    this->attach_point_location();
  }

  std::size_t insert_from(const Site_2& s, boost::optional<Face_const_handle> hint,
                          const std::vector<std::size_t>& near) {
    // One switch of the rounding mode for the whole insertion, if the backend allows: its
    // filters then find it upward and leave it alone (a switch and its restore cost 7% of an
    // insertion when each filter made its own). Its other floating-point work only chooses
    // (clipping margins), never decides.
    const Anisotropic_Voronoi_2::internal::Upward_rounding_if<Backend::any_rounding_mode> upward;
    const std::size_t n = this->sites_.size();
    this->check_in_box(s, n);
    new_bisectors_.clear();
    observer_.created.clear();
    new_squared_distance_ = squared_distance(s);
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
    Face_set searched;
    Small<Face_handle, 32> queue; // (breadth first: the faces from queue[next] on are to visit)
    Face_set start; // near, else the last site, where mesh-like sequences go on
    for (std::size_t i : near) start.insert(observer_.anchor.at(i)); // (nothing changed yet)
    if (start.empty() && n > 0) start.insert(observer_.anchor.back());
    const Local_point_location near_start(*this->arr_, start, *this->pl_, &stats_.walks);
    Edge_boxes boxes; // (steps 1 and 2 ask for most of them twice)
    Face_set holding;
    // (the rest trusts the hint, the duplicate check below included)
    CGAL_precondition_msg(!hint || (*hint)->is_unbounded() || holds(*hint, s.point),
                          "insert(s, hint): the hint face does not contain s in its closure");
    for (Face_handle g : faces_at(s, hint, near_start)) {
      // A site at the point of s would own one of these: its point is inside its own cell
      // (d_u vanishes there only), and a loose diagram keeps a face of u there (Section 7).
      if (this->has_owner(g) && this->sites_[this->owner(g)].point == s.point)
        this->throw_duplicate(this->owner(g), n);
      holding.insert(g);
      if (searched.insert(g).second) queue.push_back(g);
    }
    for (std::size_t next = 0; next < queue.size(); ++next) {
      const Face_handle g = queue[next];
      const Interval_conic* d = // d_s^2 - d_owner^2 (none: s may take the face anywhere)
          this->has_owner(g) ? &bisector(ps.index, this->owner(g)).intervals : nullptr;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Face_handle g2 = h->twin()->face();
        if (!g2->is_unbounded() && !searched.count(g2) && may_be_nearer(d, h, boxes) &&
            searched.insert(g2).second)
          queue.push_back(g2);
      });
    }
    stats_.faces_searched += searched.size();
    stats_.search_seconds += lap(t);

    // Step 2: overlay. For each owner u in G, the bisector of s and u in a box around u's
    // faces of G: then d_s - d_u has one sign on every face that G splits into.
    Map<std::size_t, Interval_box, 16> around;
    for (Face_handle g : searched) {
      if (!this->has_owner(g)) continue;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Interval_box b = edge_box(h, boxes);
        auto it = around.find(this->owner(g));
        if (it == around.end()) around.emplace(this->owner(g), b);
        else it->second = it->second.join(b);
      });
    }
    Face_set touched;
    On_bisector on_bisector;
    Pencil pencil;
    const Local_point_location local(*this->arr_, searched, *this->pl_, &stats_.walks);
    {
      struct Watch { // the observer must not keep pointers to these sets if anything throws
        Split_observer& o;
        ~Watch() {
          o.searched = o.holding = nullptr;
          o.touched = nullptr;
          o.on_bisector = nullptr;
          o.pencil = nullptr;
        }
      } watch{observer_};
      observer_.searched = &searched;
      observer_.holding = &holding;
      observer_.touched = &touched;
      observer_.on_bisector = &on_bisector;
      observer_.pencil = &pencil;
      for (const auto& ub : around) {
        observer_.owner = ub.first;
        observer_.fresh.clear();
        const Bisector& b = bisector(ps.index, ub.first);
        bool isolated_points = false, done = false;
        Curves curves;
        if (overlay_ == Overlay::local) {
          // (the pencil needs every point of the clipped bisector on a part: none isolated)
          curves = clipped(b, clip_box(ub.second, true), isolated_points);
          done = overlay_locally(ps, ub.first, curves, searched, isolated_points ? nullptr : &pencil);
        }
        if (done) {
          ++stats_.local_overlays;
        } else {
          curves = clipped(b, clip_box(ub.second, false), isolated_points);
          for (const Arr_curve_2& cv : curves)
            CGAL::insert(static_cast<Base_arrangement&>(*this->arr_), cv, local);
          ++stats_.zone_overlays;
        }
        stats_.bisectors += curves.size();
        // Its pieces inside faces of other owners are redundant (d_s - d_w keeps one sign
        // across them, w's own bisector with s splits w's faces): removed now, the bisectors
        // inserted next do not meet them.
        Set<Halfedge_handle> foreign;
        for (Halfedge_handle h : observer_.fresh)
          if (has_one_owner(h) && this->owner(h->face()) != ub.first)
            foreign.insert(edge_of(h));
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
      const auto it = on_bisector.find(edge_key(h));
      if (it != on_bisector.end() && this->has_owner(g) && it->second == this->owner(g)) return ZERO;
      return this->edge_sign(ps, h, g, cache);
    };
    std::vector<Face_handle> f;
    Face_set in_f;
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
    for (Face_handle g : f) g->set_data(ps.index);
    for (Face_handle g : f) reanchor(g);
    stats_.faces_merged += f.size();
    observer_.add_anchor(f.front());
    remove_redundant(searched, touched);
    // A bisector that overlaps an edge of another pair (they lie on one line) leaves the
    // edge split where the bisector's clipped piece ends.
    merge_at(std::vector<Vertex_handle>(observer_.created.begin(), observer_.created.end()));
    stats_.merge_seconds += lap(t);

    this->sites_.push_back(s);
    squared_distances_.push_back(new_squared_distance_);
    bisectors_.merge(new_bisectors_); // now of a site (new keys: every node moves)
    forget_dead_bisectors();
    stats_.cached_bisectors = bisectors_.size();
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

  // Whether the closure of the bounded face f contains p (located from f).
  bool holds(Face_const_handle f, const Point_2& p) const {
    const Face_set from{this->arr_->non_const_handle(f)};
    const auto around = this->faces_around(p, Local_point_location(*this->arr_, from, *this->pl_));
    return std::find(around.begin(), around.end(), f) != around.end();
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

  // d_a^2 - d_u^2, for sites a > u (a may be the site being inserted). An insertion asks
  // for the same few bisectors at every edge and vertex it looks at, and for those of
  // neighbouring sites again in the next insertions: they are kept for good, those of the
  // site being inserted apart until the insertion succeeds.
  const Bisector& bisector(std::size_t a, std::size_t u) const {
    CGAL_precondition(a > u);
    Bisector_cache& cache = a == this->sites_.size() ? new_bisectors_ : bisectors_;
    const auto key = std::make_pair(a, u);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const Interval_conic &da = squared_distance_of(a).intervals,
                         &du = squared_distance_of(u).intervals;
    Bisector b{a, u, {}, boost::none};
    for (int i = 0; i < 6; ++i) b.intervals[i] = da[i] - du[i];
    return cache.emplace(key, std::move(b)).first->second;
  }

  // Drops the bisectors of the pairs of sites that no edge separates any more. An insertion
  // only removes or splits such edges (its new ones lie on bisectors of the new site), so
  // these are not asked for again: most of the pairs an insertion works with are cut apart
  // by later sites. Once the cache has doubled since the last sweep: a constant time per
  // insertion (1% of it in mesh-like sequences), and memory for the diagram's pairs only.
  void forget_dead_bisectors() {
    if (bisectors_.size() < 2 * live_bisectors_ + 64) return;
    ++stats_.bisector_sweeps;
    for (auto e = this->arr_->edges_begin(); e != this->arr_->edges_end(); ++e)
      if (const auto o = edge_owners(e)) {
        const auto it = bisectors_.find(*o);
        if (it != bisectors_.end()) it->second.separates = true;
      }
    for (auto it = bisectors_.begin(); it != bisectors_.end();) {
      if (!it->second.separates) {
        it = bisectors_.erase(it);
        continue;
      }
      it->second.separates = false; // (for the next sweep)
      ++it;
    }
    live_bisectors_ = bisectors_.size();
  }

  // The curve of b exactly (its signs up to exact_sign()).
  const Integer_coefficients& exact(const Bisector& b) const {
    if (!b.exact_)
      b.exact_ = Anisotropic_Voronoi_2::internal::primitive_difference(
          squared_distance_of(b.a).exact, squared_distance_of(b.u).exact, &b.exact_sign_);
    return *b.exact_;
  }
  Sign exact_sign(const Bisector& b) const {
    exact(b);
    return b.exact_sign_;
  }

  // Of site i, or of the site being inserted (i = number of sites).
  const Squared_distance& squared_distance_of(std::size_t i) const {
    return i == this->sites_.size() ? new_squared_distance_ : squared_distances_[i];
  }

  // The owners that the edge of h separates, the later first (the key of their bisector);
  // none for the box sides (segments) and for an edge with one owner on both sides (not
  // left by insert()).
  boost::optional<std::pair<std::size_t, std::size_t>> edge_owners(Halfedge_handle h) const {
    const Face_handle f = h->face(), g = h->twin()->face();
    if (!this->has_owner(f) || !this->has_owner(g) || this->owner(f) == this->owner(g))
      return boost::none;
    return std::make_pair((std::max)(this->owner(f), this->owner(g)),
                          (std::min)(this->owner(f), this->owner(g)));
  }

  // The bisector that the edge of h lies on, if it separates two owners, else null. Only its
  // curve counts here, not its sign.
  const Bisector* edge_bisector(Halfedge_handle h) const {
    const auto o = edge_owners(h);
    return o ? &bisector(o->first, o->second) : nullptr;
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
    return Anisotropic_Voronoi_2::internal::conic_arc_box(exact(*e), e->intervals, a, b,
                                                          this->backend().is_vertical(h->curve()));
  }

  // The same, kept in `boxes` (by the edge's first halfedge) while the arrangement does not
  // change.
  typedef Map<const void*, Interval_box, 64> Edge_boxes;
  Interval_box edge_box(Halfedge_handle h, Edge_boxes& boxes) const {
    const void* key = edge_key(h);
    auto it = boxes.find(key);
    if (it == boxes.end()) it = boxes.emplace(key, edge_box(h, edge_bisector(h))).first;
    return it->second;
  }

  // Can s be nearer than the owner of h's face somewhere on h's edge, given d = d_s^2 -
  // d_owner^2 in intervals (null for a face without owner)? (false only if certain: d is
  // positive on the part of the edge's box near its bisector)
  bool may_be_nearer(const Interval_conic* d, Halfedge_handle h, Edge_boxes& boxes) const {
    if (!d) return true;
    const Interval_conic& g = *d;
    // Certainly nearer at an end, as at the vertices that s takes: no need to look along the
    // edge (which would halve its box down to the full depth to say so).
    const auto p = this->backend().to_interval(h->source()->point()),
               q = this->backend().to_interval(h->target()->point());
    {
      using Anisotropic_Voronoi_2::internal::evaluate_upward;
      const Anisotropic_Voronoi_2::internal::Upward_rounding upward; // (one switch for both)
      for (const auto& end : {p, q})
        if (evaluate_upward(g, Interval_box{end[0], end[1]}).sup() < 0) return true;
    }
    const Bisector* e = edge_bisector(h);
    // (deep: a face searched in vain costs an overlay, much more than boxes of intervals)
    return Anisotropic_Voronoi_2::internal::may_be_negative_on(e ? &e->intervals : nullptr, g,
                                                               edge_box(h, boxes), 16, 256);
  }

  // The x-monotone parts of the bisector b in the box c; `isolated_points` tells whether
  // it also has points on none of them there.
  Curves clipped(const Bisector& b, const Box_2& c, bool& isolated_points) const {
    Small<typename Backend::Curve_or_point, 4> parts;
    this->backend().clip_integer_conic_to_box(exact(b), c, std::back_inserter(parts));
    Curves curves;
    for (const auto& part : parts)
      if (const auto* cv = boost::get<Arr_curve_2>(&part)) curves.push_back(*cv);
    isolated_points = curves.size() < parts.size();
    return curves;
  }

  // The rational box a clipping box of doubles stands for, inside the diagram's box, with
  // a margin: a side through a vertex of u's faces (their extreme points often are vertices)
  // would put an end of the bisector's part next to a cut there, which only an exact
  // resultant tells apart. With `slab`, the box spans the diagram's box vertically: a
  // bisector that is not steep leaves it at its vertical sides, where an x-monotone part
  // ends at a rational x, without the roots that a horizontal side costs (a zone traversal
  // takes the smaller box, which fewer faces meet).
  Box_2 clip_box(const Interval_box& b, bool slab) const {
    const Box_2& B = this->box_;
    const double m = (std::max)(b.x.sup() - b.x.inf(), b.y.sup() - b.y.inf()) / 32;
    typedef typename K::FT FT;
    // (the corners are in order: the constructor need not compare them)
    return Box_2(Point_2((std::max)(FT(b.x.inf() - m), B.xmin()),
                         slab ? B.ymin() : (std::max)(FT(b.y.inf() - m), B.ymin())),
                 Point_2((std::min)(FT(b.x.sup() + m), B.xmax()),
                         slab ? B.ymax() : (std::min)(FT(b.y.sup() + m), B.ymax())),
                 0);
  }

  // Sign of d_s - d_u at a vertex, u being the owner of a face around it: from the vertex's
  // interval box when that decides, else exactly (unless `filter_only`, then ZERO). The
  // exact path alone when Bisector_conic_filter says so (tests check it against the filter).
  Sign vertex_sign(const Paraboloid& ps, Vertex_handle v, std::size_t u, Sign_cache& cache,
                   bool filter_only = false) const {
    const auto key = std::make_pair(static_cast<const void*>(&*v), u);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const Bisector& f = bisector(ps.index, u);
    const auto p = this->backend().to_interval(v->point());
    const Interval r = Anisotropic_Voronoi_2::internal::evaluate(f.intervals, Interval_box{p[0], p[1]});
    const bool filtered = !Anisotropic_Voronoi_2::Bisector_conic_filter::exact_only();
    Sign sg = ZERO;
    if (filtered && r.inf() > 0) sg = POSITIVE;
    else if (filtered && r.sup() < 0) sg = NEGATIVE;
    else if (filter_only) return ZERO;
    else sg = exact_sign(f) * this->backend().sign_of_integer_conic_at(exact(f), v->point());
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

  // Where the bisector being inserted meets the boundary of its owner's faces: at a vertex,
  // or inside the edge of a halfedge of one of these faces.
  struct Cut {
    Arr_point_2 point;
    boost::optional<Vertex_handle> vertex;
    Halfedge_handle edge; // when inside an edge
  };
  // A piece of an x-monotone part of the bisector between cuts (index) or the part's ends (-1).
  struct Piece {
    Arr_curve_2 curve;
    int left, right;
    int inside; // in a face of the owner in G: 1, not: 0, unknown: -1
  };

  // Step 2 for the owner u, locally: the cuts of the clipped bisector (x-monotone `curves`)
  // with the boundary of u's faces in G split it into pieces that each lie inside one face
  // (no edge of these faces crosses them) or outside all of them. The edges are split at
  // the cuts, and the pieces inside are inserted between the cut vertices and the points
  // where two parts meet (vertical tangents). Every decision is taken before the first
  // change: false, with the arrangement untouched, when a case is not handled here.
  // With `pencil`, the cuts on edges that an earlier owner completed are taken from it, and
  // what this one completes is recorded there.
  bool overlay_locally(const Paraboloid& ps, std::size_t u, const Curves& curves,
                       const Face_set& searched, Pencil* pencil) {
    const auto& tr = *this->traits_;
    const auto equal = tr.equal_2_object();
    const auto left_end = tr.construct_min_vertex_2_object();
    const auto right_end = tr.construct_max_vertex_2_object();
    auto ours = [&](Face_handle f) {
      return this->has_owner(f) && this->owner(f) == u && searched.count(f) > 0;
    };
    // (small vectors: an insertion overlays a few bisectors, each with a few cuts and pieces)
    Small<Halfedge_handle, 32> boundary;
    for (Face_handle g : searched) {
      if (!ours(g)) continue;
      if (g->number_of_isolated_vertices() > 0) return false;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) { boundary.push_back(h); });
    }
    // The edges the bisector may cross: it keeps one sign near the others. One halving is
    // enough: a deeper test cost more than the exact intersections it saved.
    const Bisector& b = bisector(ps.index, u);
    Small<Cut, 8> cuts;
    Small<Small<int, 4>, 4> on_curve(curves.size());
    // Adds a cut on the part i (false if it contradicts one found before).
    auto add_cut = [&](const Cut& cut, std::size_t i) {
      int k = 0;
      while (k < int(cuts.size()) && !equal(cuts[k].point, cut.point)) ++k;
      if (k == int(cuts.size())) cuts.push_back(cut);
      else if (bool(cuts[k].vertex) != bool(cut.vertex) ||
               (cut.vertex ? *cuts[k].vertex != *cut.vertex
                           : cuts[k].edge != cut.edge && cuts[k].edge != cut.edge->twin()))
        return false;
      if (std::find(on_curve[i].begin(), on_curve[i].end(), k) == on_curve[i].end())
        on_curve[i].push_back(k);
      return true;
    };
    Small<Halfedge_handle, 16> crossed;
    Part_boxes part_boxes;
    for (Halfedge_handle h : boundary) {
      const Face_handle t = h->twin()->face();
      if (ours(t)) return false; // (not left by insert())
      // The search left t out of G: d_s > d_u holds on the whole edge (or on the edge it is
      // a piece of), so the bisector does not meet it.
      if (!t->is_unbounded() && !searched.count(t)) continue;
      if (pencil && this->has_owner(t)) { // (t is in G: the faces out of it were skipped)
        const auto it = pencil->complete.find(edge_key(h));
        if (it != pencil->complete.end() && it->second == this->owner(t)) {
          Small<std::pair<Vertex_handle, int>, 2> ends; // the cuts, by part
          for (Vertex_handle v : {h->source(), h->target()})
            if (pencil->is_cut(v, it->second))
              ends.emplace_back(v, part_through(b, curves, v, part_boxes));
          if (std::none_of(ends.begin(), ends.end(), [](const auto& e) { return e.second < 0; })) {
            for (const auto& e : ends)
              if (!add_cut(Cut{e.first->point(), e.first, h}, std::size_t(e.second))) return false;
            ++stats_.pencil_edges;
            continue;
          }
        }
      }
      const Bisector* e = edge_bisector(h);
      if (Anisotropic_Voronoi_2::internal::may_vanish_on(e ? &e->intervals : nullptr, b.intervals,
                                                         edge_box(h, e), 1, 3))
        crossed.push_back(h);
    }
    typedef std::pair<Arr_point_2, typename Base::Envelope_traits::Multiplicity> Crossing;
    typedef Small<boost::variant<Crossing, Arr_curve_2>, 4> Intersections;
    // The parts meet only at common ends, unless the bisector is a pair of crossing lines.
    for (std::size_t i = 0; i < curves.size(); ++i)
      for (std::size_t j = i + 1; j < curves.size(); ++j) {
        Intersections xs;
        tr.intersect_2_object()(curves[i], curves[j], std::back_inserter(xs));
        for (const auto& x : xs) {
          const Crossing* c = boost::get<Crossing>(&x);
          auto is_end = [&](const Arr_curve_2& cv) {
            return c && (equal(c->first, left_end(cv)) || equal(c->first, right_end(cv)));
          };
          if (!is_end(curves[i]) || !is_end(curves[j])) return false;
        }
      }
    for (std::size_t i = 0; i < curves.size(); ++i) {
      for (Halfedge_handle h : crossed) {
        Intersections xs;
        tr.intersect_2_object()(curves[i], h->curve(), std::back_inserter(xs));
        for (const auto& x : xs) {
          const Crossing* c = boost::get<Crossing>(&x);
          if (!c) return false; // an overlap
          Cut cut{c->first, boost::none, h};
          for (Vertex_handle v : {h->source(), h->target()})
            if (equal(c->first, v->point())) cut.vertex = v;
          if (!add_cut(cut, i)) return false;
        }
      }
    }
    // The pieces, and the face each enters at a cut.
    const auto compare_xy = tr.compare_xy_2_object();
    Small<Piece, 8> pieces;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      Small<int, 4>& on = on_curve[i];
      std::sort(on.begin(), on.end(), [&](int a, int c) {
        return compare_xy(cuts[a].point, cuts[c].point) == SMALLER;
      });
      Arr_curve_2 rest = curves[i];
      int from = -1;
      for (int k : on) {
        if (equal(cuts[k].point, left_end(rest))) { from = k; continue; }
        if (equal(cuts[k].point, right_end(rest))) break; // the last cut
        Arr_curve_2 c1, c2;
        tr.split_2_object()(rest, cuts[k].point, c1, c2);
        pieces.push_back(Piece{c1, from, k, -1});
        rest = c2;
        from = k;
      }
      const int to = !on.empty() && equal(cuts[on.back()].point, right_end(rest)) ? on.back() : -1;
      pieces.push_back(Piece{rest, from, to, -1});
    }
    for (Piece& p : pieces)
      for (bool from_left : {true, false}) {
        const int k = from_left ? p.left : p.right;
        if (p.inside >= 0 || k < 0) continue;
        const boost::optional<Face_handle> f =
            cuts[k].vertex ? face_entered_at(*cuts[k].vertex, p.curve, from_left)
                           : face_entered_inside(cuts[k].edge, p.curve, cuts[k].point, from_left);
        if (!f) return false;
        p.inside = ours(*f);
      }
    // Pieces that meet at an end of their parts lie in one face. A part's end where no other
    // part meets it is on the clipping slab (or on the box of the diagram), outside the
    // closure of u's faces unless it is a cut: its piece is outside.
    auto meets = [&](const Piece& p, const Piece& q, bool p_left) {
      const Arr_point_2& e = p_left ? left_end(p.curve) : right_end(p.curve);
      return (q.left < 0 && equal(e, left_end(q.curve))) || (q.right < 0 && equal(e, right_end(q.curve)));
    };
    auto free_end = [&](const Piece& p, bool at_left) {
      if ((at_left ? p.left : p.right) >= 0) return false;
      for (const Piece& q : pieces)
        if (&q != &p && meets(p, q, at_left)) return false;
      return true;
    };
    for (Piece& p : pieces)
      if (free_end(p, true) || free_end(p, false)) {
        if (p.inside == 1) return false; // inside at a cut, outside at an end: not trusted
        p.inside = 0;
      }
    for (bool changed = true; changed;) {
      changed = false;
      for (Piece& p : pieces)
        for (const Piece& q : pieces)
          if (p.inside < 0 && q.inside >= 0 && &p != &q &&
              ((p.left < 0 && meets(p, q, true)) || (p.right < 0 && meets(p, q, false)))) {
            p.inside = q.inside;
            changed = true;
          }
    }
    // A closed curve inside a face or outside them all, without cuts: to the zone.
    if (std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.inside < 0; }))
      return false;
    // The changes: split the edges at the cuts inside them where a piece inside ends (left
    // to right along each edge), then insert these pieces, each once one of its ends has a
    // vertex.
    Base_arrangement& arr = *this->arr_;
    Small<bool, 8> used(cuts.size(), false);
    for (const Piece& p : pieces)
      if (p.inside == 1)
        for (int k : {p.left, p.right})
          if (k >= 0) used[k] = true;
    if (pencil) { // the edges with no cut inside that stays a point are complete
      Small<const void*, 8> partial;
      for (std::size_t k = 0; k < cuts.size(); ++k)
        if (!used[k] && !cuts[k].vertex) partial.push_back(edge_key(cuts[k].edge));
      for (Halfedge_handle h : boundary)
        if (std::find(partial.begin(), partial.end(), edge_key(h)) == partial.end())
          pencil->complete[edge_key(h)] = u;
    }
    Small<Vertex_handle, 8> at(cuts.size());
    Small<std::pair<Halfedge_handle, int>, 8> by_edge; // the edge, left to right, and the cut
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      if (!used[k]) continue;
      if (cuts[k].vertex) {
        at[k] = *cuts[k].vertex;
        continue;
      }
      const Halfedge_handle h = cuts[k].edge;
      by_edge.emplace_back(h->direction() == ARR_LEFT_TO_RIGHT ? h : h->twin(), int(k));
    }
    // by edge, and along each edge from left to right
    std::sort(by_edge.begin(), by_edge.end(), [&](const auto& a, const auto& c) {
      if (a.first != c.first) return &*a.first < &*c.first;
      return compare_xy(cuts[a.second].point, cuts[c.second].point) == SMALLER;
    });
    for (std::size_t i = 0; i < by_edge.size();) {
      const Halfedge_handle edge = by_edge[i].first;
      for (Halfedge_handle e = edge; i < by_edge.size() && by_edge[i].first == edge; ++i) {
        const int k = by_edge[i].second;
        Arr_curve_2 c1, c2;
        tr.split_2_object()(e->curve(), cuts[k].point, c1, c2);
        e = arr.split_edge(e, c1, c2);
        at[k] = e->target();
        e = e->next(); // the part right of the cut
      }
    }
    Small<std::pair<Arr_point_2, Vertex_handle>, 4> joints;
    auto vertex_at = [&](const Piece& p, bool left) -> boost::optional<Vertex_handle> {
      const int k = left ? p.left : p.right;
      if (k >= 0) return at[k];
      const Arr_point_2& e = left ? left_end(p.curve) : right_end(p.curve);
      for (const auto& j : joints)
        if (equal(j.first, e)) return j.second;
      return boost::none;
    };
    Small<bool, 8> done(pieces.size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        if (done[i] || p.inside != 1) continue;
        const boost::optional<Vertex_handle> l = vertex_at(p, true), r = vertex_at(p, false);
        if (l && r) {
          arr.insert_at_vertices(p.curve, *l, *r);
        } else if (l) {
          joints.emplace_back(right_end(p.curve), arr.insert_from_left_vertex(p.curve, *l)->target());
        } else if (r) {
          joints.emplace_back(left_end(p.curve), arr.insert_from_right_vertex(p.curve, *r)->target());
        } else {
          continue;
        }
        done[i] = progress = true;
      }
    }
    CGAL_postcondition(std::none_of(pieces.begin(), pieces.end(), [&](const Piece& p) {
      return p.inside == 1 && !done[&p - &pieces[0]];
    }));
    if (pencil)
      for (std::size_t k = 0; k < cuts.size(); ++k)
        if (used[k] || cuts[k].vertex) {
          const Vertex_handle v = used[k] ? at[k] : *cuts[k].vertex;
          if (!pencil->is_cut(v, u)) pencil->cut.emplace(&*v, u);
        }
    return true;
  }

  // The part of the clipped bisector b (x-monotone `curves`) through the vertex v, which lies
  // on b inside the clipping slab: the only part whose box meets v's, or -1 if not certain.
  // `boxes` keeps the parts' boxes from call to call.
  int part_through(const Bisector& b, const Curves& curves, Vertex_handle v,
                   Part_boxes& boxes) const {
    if (curves.size() == 1) return 0;
    const auto& tr = *this->traits_;
    auto box = [this](const Arr_point_2& p) {
      const auto i = this->backend().to_interval(p);
      return Interval_box{i[0], i[1]};
    };
    if (boxes.empty())
      for (const Arr_curve_2& c : curves)
        boxes.push_back(Anisotropic_Voronoi_2::internal::conic_arc_box(
            exact(b), b.intervals, box(tr.construct_min_vertex_2_object()(c)),
            box(tr.construct_max_vertex_2_object()(c)), this->backend().is_vertical(c)));
    const Interval_box p = box(v->point());
    int r = -1;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Interval_box& c = boxes[i];
      if (c.x.sup() < p.x.inf() || p.x.sup() < c.x.inf() || c.y.sup() < p.y.inf() ||
          p.y.sup() < c.y.inf())
        continue;
      if (r >= 0) return -1;
      r = int(i);
    }
    return r;
  }

  // The face that the curve c enters at the vertex v, where it ends (at its left end if
  // from_left), found around v as the arrangement finds it. If c runs along an edge from v,
  // a face of that edge.
  boost::optional<Face_handle> face_entered_at(Vertex_handle v, const Arr_curve_2& c,
                                               bool from_left) const {
    typedef typename Base_arrangement::Traits_adaptor_2 Adaptor; // what the arrangement holds
    const auto between = static_cast<const Adaptor*>(this->arr_->geometry_traits())->is_between_cw_2_object();
    const Halfedge_handle first = v->incident_halfedges(); // the halfedges into v
    Halfedge_handle curr = first, next = curr->next()->twin();
    if (curr == next) return curr->face();
    bool equal_curr, equal_next;
    while (!between(c, from_left, curr->curve(), curr->direction() == ARR_RIGHT_TO_LEFT,
                    next->curve(), next->direction() == ARR_RIGHT_TO_LEFT, v->point(),
                    equal_curr, equal_next)) {
      if (equal_curr || equal_next) return (equal_curr ? curr : next)->face();
      curr = next;
      next = curr->next()->twin();
      if (curr == first) return boost::none;
    }
    return curr->face();
  }

  // The face that the curve c enters at the point p inside the edge of h, where c ends (at
  // its left end if from_left); none if they overlap there. A halfedge's face lies to its
  // left: above it when it runs left to right, west of it when it runs upwards.
  boost::optional<Face_handle> face_entered_inside(Halfedge_handle h, const Arr_curve_2& c,
                                                   const Arr_point_2& p, bool from_left) const {
    const auto& tr = *this->traits_;
    const bool vertical = tr.is_vertical_2_object()(c);
    bool above_or_west;
    if (tr.is_vertical_2_object()(h->curve())) {
      if (vertical) return boost::none;
      above_or_west = !from_left;
    } else if (vertical) { // up from its lower end
      above_or_west = from_left;
    } else {
      const Comparison_result r = from_left ? tr.compare_y_at_x_right_2_object()(c, h->curve(), p)
                                            : tr.compare_y_at_x_left_2_object()(c, h->curve(), p);
      if (r == EQUAL) return boost::none;
      above_or_west = r == LARGER;
    }
    return above_or_west == (h->direction() == ARR_LEFT_TO_RIGHT) ? h->face() : h->twin()->face();
  }

  // The sites anchored at g, which a new site took, move to a neighbour of g that they own
  // (the rest of their cell, across the new bisector), so that anchors do not drift away.
  void reanchor(Face_handle g) {
    const auto it = observer_.anchored.find(&*g);
    if (it == observer_.anchored.end()) return;
    Small<std::size_t, 1> stay;
    Small<std::pair<std::size_t, Face_handle>, 1> moves; // (made after `it`: they may rehash)
    for (std::size_t i : it->second) {
      boost::optional<Face_handle> to;
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        const Face_handle n = h->twin()->face();
        if (!to && this->has_owner(n) && this->owner(n) == i) to = n;
      });
      if (!to) stay.push_back(i);
      else moves.emplace_back(i, *to);
    }
    if (stay.empty()) observer_.anchored.erase(it);
    else it->second = stay;
    for (const auto& m : moves) observer_.move_anchor(m.first, m.second);
  }

  bool has_one_owner(Halfedge_handle h) const {
    const Face_handle a = h->face(), b = h->twin()->face();
    return this->has_owner(a) && this->has_owner(b) && this->owner(a) == this->owner(b);
  }

  // Removes the edges with one owner on both sides among the faces the insertion touched.
  void remove_redundant(const Face_set& searched, const Face_set& touched) {
    Set<Halfedge_handle> edges;
    auto collect = [&](Face_handle g) {
      for_each_boundary_halfedge(g, [&](Halfedge_handle h) {
        if (has_one_owner(h)) edges.insert(edge_of(h));
      });
    };
    for (Face_handle g : searched) collect(g);
    for (Face_handle g : touched) collect(g);
    remove_edges(edges);
  }

  // Removes the edges (one halfedge of each), with the vertices this leaves isolated, and
  // merges the edges at a vertex of degree two when they form one curve.
  void remove_edges(const Set<Halfedge_handle>& edges) {
    Base_arrangement& arr = *this->arr_;
    // remove_edge() also removes the ends it leaves isolated; track the ends that survive.
    Set<Vertex_handle> ends;
    for (Halfedge_handle e : edges) {
      for (Vertex_handle v : {e->source(), e->target()}) {
        if (v->degree() == 1) ends.erase(v);
        else ends.insert(v);
      }
      arr.remove_edge(e);
    }
    merge_at(std::vector<Vertex_handle>(ends.begin(), ends.end()));
  }

  // Merges the two edges at each of the vertices vs of degree two when they form one curve.
  void merge_at(const std::vector<Vertex_handle>& vs) {
    Base_arrangement& arr = *this->arr_;
    const auto& traits = *this->traits_;
    for (Vertex_handle v : vs) {
      if (v->degree() != 2) continue;
      const Halfedge_handle a = v->incident_halfedges(), b = std::next(v->incident_halfedges());
      if (!traits.are_mergeable_2_object()(a->curve(), b->curve())) continue;
      typename Base::Arr_curve_2 c;
      traits.merge_2_object()(a->curve(), b->curve(), c);
      arr.merge_edge(a, b, c);
    }
  }

  // (in integers from the site's rationals: the traits' rational coefficients would cost
  // a gcd per operation)
  static Squared_distance squared_distance(const Site_2& s) {
    using Anisotropic_Voronoi_2::internal::to_gmpq;
    Squared_distance r{Anisotropic_Voronoi_2::internal::scaled_squared_distance(
                           to_gmpq(s.metric.m11()), to_gmpq(s.metric.m12()),
                           to_gmpq(s.metric.m22()), to_gmpq(s.point.x()), to_gmpq(s.point.y())),
                       {}};
    for (int i = 0; i < 6; ++i)
      r.intervals[i] = Interval(
          Anisotropic_Voronoi_2::internal::to_interval(r.exact.p[i].mpz(), r.exact.d.mpz()));
    return r;
  }

  // The sites' polynomials d^2 (their paraboloids), and that of the site being inserted: a
  // site's bisectors are their differences.
  std::vector<Squared_distance> squared_distances_;
  Squared_distance new_squared_distance_;
  // (hashed: an insertion looks up a few hundred, among all the diagram's; references to
  // the elements stay valid as it grows)
  typedef std::unordered_map<std::pair<std::size_t, std::size_t>, Bisector,
                             boost::hash<std::pair<std::size_t, std::size_t>>>
      Bisector_cache;
  mutable Bisector_cache bisectors_, new_bisectors_;
  std::size_t live_bisectors_ = 0; // in bisectors_ after the last forget_dead_bisectors()
  Split_observer observer_;
  Overlay overlay_ = Overlay::local;
  mutable Statistics stats_; // locate_near() counts too
};

} // namespace CGAL

#endif
