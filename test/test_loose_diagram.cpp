// The loose diagram (Sections 7-8) against the true diagram of the same sites, after every
// insertion, and its definition checked exactly: one home face per site, one owner per face,
// arcs and vertices on the bisectors of their owners.
#include <CGAL/Loose_anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/site_sets.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_voronoi_diagram_2<K> Diagram;
typedef CGAL::Loose_anisotropic_voronoi_diagram_2<K> Loose;
typedef CGAL::Loose_anisotropic_voronoi_diagram_2<K, CGAL::Anisotropic_Voronoi_2::Algebraic_segment_backend<K>>
    Algebraic_loose;
typedef Loose::Site_2 Site;
typedef Loose::Metric_2 Metric;
typedef K::Point_2 Point;
typedef K::FT FT;
typedef K::Iso_rectangle_2 Box;
namespace AV = CGAL::Anisotropic_Voronoi_2;

const Box unit(Point(0, 0), Point(1, 1));

FT grid(double v) { return FT(AV::internal::round_to_grid(v)); }

// A smooth field: sizes grow with x, the direction turns by 90 degrees across the square.
Metric smooth_metric(double x, double y) {
  const double h1 = 0.25 * (1 + x) * (1 + y / 2), h2 = h1 / 4;
  return AV::internal::rotated_metric<K>(1 / (h1 * h1), 1 / (h2 * h2), M_PI / 2 * x);
}

template <class D>
std::vector<std::vector<std::size_t>> vertex_owner_sets(const D& d) {
  std::vector<std::vector<std::size_t>> r;
  for (auto v = d.arrangement().vertices_begin(); v != d.arrangement().vertices_end(); ++v)
    r.push_back(d.owners(typename D::Vertex_const_handle(v)));
  std::sort(r.begin(), r.end());
  return r;
}

template <class D>
std::vector<std::size_t> face_owners(const D& d) {
  std::vector<std::size_t> r;
  for (auto f : d.voronoi_faces()) r.push_back(d.owner(f));
  std::sort(r.begin(), r.end());
  return r;
}

// What a user sees of a diagram: its sizes, its owners and the owners at sample points.
std::vector<std::vector<std::size_t>> signature(const Loose& d) {
  std::vector<std::vector<std::size_t>> r = vertex_owner_sets(d);
  r.push_back(face_owners(d));
  r.push_back({d.arrangement().number_of_vertices(), d.arrangement().number_of_edges()});
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) r.push_back(d.locate(Point(FT(i, 8), FT(j, 8))));
  return r;
}

// Section 7, exactly: every face inside the box has one owner; every site lies in a face it
// owns; the newest site owns exactly one face; the surface is continuous, i.e. every arc
// separates two sites and lies on their bisector, and every vertex is equidistant from the
// owners of the faces around it. And the arrangement is no larger than the subdivision: no
// vertex joins two edges of one curve.
void expect_loose_definition(const Loose& d) {
  const auto& b = d.backend();
  const Diagram::Geom_traits::Construct_bisector_coefficients_2 bisector;
  for (auto f = d.arrangement().faces_begin(); f != d.arrangement().faces_end(); ++f)
    if (!f->is_unbounded()) {
      ASSERT_TRUE(Loose::has_owner(f));
    }
  const std::size_t newest = d.sites().size() - 1;
  for (std::size_t i = 0; i < d.sites().size(); ++i) {
    const std::vector<std::size_t> o = d.locate(d.sites()[i].point);
    ASSERT_NE(std::find(o.begin(), o.end(), i), o.end()) << "site " << i << " is not home";
  }
  const std::vector<std::size_t> owners = face_owners(d);
  ASSERT_EQ(std::count(owners.begin(), owners.end(), newest), 1) << "the new site has an orphan";
  for (auto e : d.voronoi_arcs()) {
    const std::vector<std::size_t> o = d.owners(e);
    ASSERT_EQ(o.size(), 2u) << "an arc with one owner on both sides is left";
    ASSERT_EQ(b.sign_at(bisector(d.sites()[o[0]], d.sites()[o[1]]), b.interior_point(e->curve())),
              CGAL::ZERO);
  }
  const auto& traits = *d.envelope_traits();
  for (auto v = d.arrangement().vertices_begin(); v != d.arrangement().vertices_end(); ++v) {
    ASSERT_FALSE(v->is_isolated());
    if (v->degree() == 2) { // not in the middle of one curve: a diagram has no such vertex
      const auto h = v->incident_halfedges();
      ASSERT_FALSE(traits.are_mergeable_2_object()(h->curve(), std::next(h)->curve()))
          << "a redundant vertex at " << d.backend().to_double(v->point()).first << ", "
          << d.backend().to_double(v->point()).second;
    }
    const std::vector<std::size_t> o = d.owners(Loose::Vertex_const_handle(v));
    for (std::size_t i = 1; i < o.size(); ++i)
      ASSERT_EQ(b.sign_at(bisector(d.sites()[o[0]], d.sites()[o[i]]), v->point()), CGAL::ZERO);
  }
}

// Wherever the true diagram has a face that is not an orphan, the loose diagram has the same
// owner; without orphans the two are the same subdivision with the same owners.
void expect_agrees_with_true_diagram(const Loose& l, unsigned seed) {
  const Diagram t(l.sites().begin(), l.sites().end(), l.box());
  const bool no_orphans = t.orphans().empty();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const Box& b = l.box();
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    const FT tx = i < 1089 ? FT(i % 33, 32) : FT(std::round(U(rng) * 4096) / 4096);
    const FT ty = i < 1089 ? FT(i / 33, 32) : FT(std::round(U(rng) * 4096) / 4096);
    const Point p(b.xmin() + tx * (b.xmax() - b.xmin()), b.ymin() + ty * (b.ymax() - b.ymin()));
    const boost::optional<Diagram::Face_const_handle> f = t.locate_face(p);
    if (no_orphans || (f && !t.is_orphan(*f))) {
      ASSERT_EQ(l.locate(p), t.locate(p)) << "at " << p << " after " << l.sites().size() << " sites";
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
  if (!no_orphans) return;
  EXPECT_EQ(l.arrangement().number_of_vertices(), t.arrangement().number_of_vertices());
  EXPECT_EQ(l.arrangement().number_of_edges(), t.arrangement().number_of_edges());
  EXPECT_EQ(l.arrangement().number_of_faces(), t.arrangement().number_of_faces());
  EXPECT_EQ(face_owners(l), face_owners(t));
  EXPECT_EQ(vertex_owner_sets(l), vertex_owner_sets(t));
}

void insert_checked(Loose& d, const Site& s, unsigned seed) {
  d.insert(s);
  SCOPED_TRACE("after site " + std::to_string(d.sites().size() - 1));
  expect_loose_definition(d);
  expect_agrees_with_true_diagram(d, seed);
}

TEST(Loose, FirstSiteTakesTheWholeBox) {
  Loose d(unit);
  EXPECT_TRUE(d.voronoi_faces().empty());
  d.insert(Site(Point(FT(1, 3), FT(1, 2)), Metric()));
  EXPECT_EQ(d.voronoi_faces().size(), 1u);
  EXPECT_EQ(d.arrangement().number_of_edges(), 4u);
  EXPECT_EQ(d.locate(Point(1, 1)), std::vector<std::size_t>{0});
}

// Found by the mesher: a vertex at x = 3/40, which no double represents. CORE's to_interval
// returned the nearest double alone, the box clipping the new bisector y = 11/16 then stopped
// short of the arc x = 3/40, and site 1 lost its face to site 2.
TEST(Loose, CertifiedBoxesAtCoordinatesNoDoubleRepresents) {
  Loose d(Box(Point(FT(-1, 4), FT(-1, 4)), Point(FT(5, 4), FT(5, 4))));
  for (const Point& p : {Point(FT(3, 20), FT(3, 4)), Point(0, FT(3, 4)), Point(0, FT(5, 8))})
    insert_checked(d, Site(p, Metric()), 7);
  EXPECT_EQ(d.voronoi_vertices().size(), 1u);
}

TEST(Loose, RandomMetricsAfterEveryInsertion) {
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Loose d(unit);
    for (const Site& s : AV::random_sites<K>(12, seed, 30)) insert_checked(d, s, seed);
    EXPECT_EQ(d.statistics().insertions, 12u);
  }
}

TEST(Loose, SmoothMetricJitteredGridInRandomOrder) {
  std::vector<Site> s = AV::jittered_grid_sites<K>(16, 3);
  AV::reorder_sites(s, false, 3);
  Loose d(unit);
  for (const Site& v : s) insert_checked(d, v, 3);
}

// The insertion orders a mesher produces: a (rounded) Voronoi vertex, then the midpoint of
// the two sites of a Voronoi arc, with the metric of a smooth field at the new point.
TEST(Loose, MesherLikeOrder) {
  Loose d(unit);
  for (const Point& p : {Point(FT(1, 8), FT(1, 8)), Point(FT(7, 8), FT(1, 8)),
                         Point(FT(7, 8), FT(7, 8)), Point(FT(1, 8), FT(7, 8))})
    insert_checked(d, Site(p, smooth_metric(CGAL::to_double(p.x()), CGAL::to_double(p.y()))), 4);
  auto is_new = [&d](const Point& p) {
    for (const Site& s : d.sites())
      if (s.point == p) return false;
    return true;
  };
  for (int step = 0; step < 10; ++step) {
    Point p;
    if (step % 2 == 0) { // the Voronoi vertex farthest from its owners, rounded
      double best = -1;
      for (auto v : d.voronoi_vertices()) {
        const auto q = d.backend().to_double(v->point());
        const Site& o = d.sites()[d.owners(v).front()];
        const double dist = CGAL::to_double(o.squared_distance(Point(grid(q.first), grid(q.second))));
        const Point r(grid(q.first), grid(q.second));
        if (dist > best && is_new(r)) { best = dist; p = r; }
      }
    } else {             // the midpoint of the sites of the longest-separated arc
      FT best = -1;
      for (auto e : d.voronoi_arcs()) {
        const std::vector<std::size_t> o = d.owners(e);
        const Point &a = d.sites()[o[0]].point, &b = d.sites()[o[1]].point;
        if (CGAL::squared_distance(a, b) > best && is_new(CGAL::midpoint(a, b))) {
          best = CGAL::squared_distance(a, b);
          p = CGAL::midpoint(a, b);
        }
      }
    }
    SCOPED_TRACE("step " + std::to_string(step));
    insert_checked(d, Site(p, smooth_metric(CGAL::to_double(p.x()), CGAL::to_double(p.y()))), 5);
  }
}

// In a spatial order most sites lie in or near the face of the site before it (Morton order
// jumps now and then), and the left ends of the inserted bisectors in or beside the faces
// searched: point location seldom walks from the top of the box (it did 1.2 times per
// insertion before it looked around its candidates).
TEST(Loose, SpatialOrderSeldomWalks) {
  std::vector<Site> s = AV::jittered_grid_sites<K>(144, 11);
  AV::reorder_sites(s, true, 11);
  Loose d(unit);
  for (const Site& v : s) d.insert(v);
  EXPECT_LE(d.statistics().walks, s.size() / 4);
  expect_loose_definition(d);
  expect_agrees_with_true_diagram(d, 11);
}

// The bisectors kept for the edges' boxes are those of the pairs that edges still separate,
// and the newest: not those of every pair an insertion worked with, most of which later
// sites cut apart. Right after a sweep they are exactly the separated pairs (a sweep that
// kept a dead pair or dropped a live one would differ).
TEST(Loose, KeepsTheBisectorsOfNeighboursOnly) {
  std::vector<Site> s = AV::jittered_grid_sites<K>(400, 13);
  AV::reorder_sites(s, true, 13);
  Loose d(unit);
  std::size_t sweeps = 0;
  for (const Site& v : s) {
    d.insert(v);
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (auto e : d.voronoi_arcs()) {
      const std::vector<std::size_t> o = d.owners(e);
      if (o.size() == 2) pairs.insert({o[0], o[1]});
    }
    const Loose::Statistics& st = d.statistics();
    if (st.bisector_sweeps > sweeps) {
      EXPECT_EQ(st.cached_bisectors, pairs.size()) << "after site " << d.sites().size();
    }
    EXPECT_LE(st.cached_bisectors, 2 * pairs.size() + 64 + 16); // (16: one insertion's new)
    sweeps = st.bisector_sweeps;
  }
  EXPECT_GE(sweeps, 3u);
  expect_loose_definition(d);
}

// locate_near() answers as locate() and locate_face() from wherever it starts. Started at the
// owners of the point, as the mesher starts it, it seldom walks: each site's anchor face
// follows the splits and merges of the faces and moves off the faces other sites take (a
// drifting anchor would walk, a stale one crash).
TEST(Loose, LocateNearAgreesWithLocate) {
  std::vector<Site> s = AV::jittered_grid_sites<K>(144, 12);
  AV::reorder_sites(s, true, 12);
  const Diagram t(s.begin(), s.begin() + 4, unit);
  Loose d(t); // the first anchors come from a true diagram
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> U(0, 4096);
  std::size_t from_owners = 0, walks_from_owners = 0;
  for (std::size_t i = 4; i < s.size(); ++i) {
    d.insert(s[i]);
    for (int k = 0; k < 20; ++k) {
      const Point p(FT(U(rng), 4096), FT(U(rng), 4096));
      const std::vector<std::size_t> at = d.locate(p);
      boost::optional<Loose::Face_const_handle> face;
      const std::size_t walks = d.statistics().near_walks;
      ASSERT_EQ(d.locate_near(p, at, &face), at) << p;
      if (i >= s.size() / 2) { // cells then fit their metrics: few orphans
        walks_from_owners += d.statistics().near_walks - walks;
        ++from_owners;
      }
      ASSERT_TRUE(face == d.locate_face(p)) << p;
      ASSERT_EQ(d.locate_near(p, {std::size_t(U(rng)) % d.sites().size()}), at) << p;
    }
  }
  EXPECT_LE(walks_from_owners, from_owners / 20); // 29 of 1440 (240 if anchors drift)
  for (std::size_t i = 0; i < d.sites().size(); ++i)
    EXPECT_EQ(d.locate_near(d.sites()[i].point, {i}), std::vector<std::size_t>{i});
}

// The vertices as (owners, x, y), sorted; x and y rounded to doubles.
template <class D>
std::vector<std::pair<std::vector<std::size_t>, std::pair<double, double>>> vertex_positions(const D& d) {
  std::vector<std::pair<std::vector<std::size_t>, std::pair<double, double>>> r;
  for (auto v = d.arrangement().vertices_begin(); v != d.arrangement().vertices_end(); ++v)
    r.emplace_back(d.owners(typename D::Vertex_const_handle(v)), d.backend().to_double(v->point()));
  std::sort(r.begin(), r.end());
  return r;
}

// The insertion sequences of the tests above, on the default (bisector conic) traits and on
// CGAL's Arr_algebraic_segment_traits_2: the same subdivision, with the same owners at every
// exact sample point and the same vertices (owners, and positions to 1e-6: the doubles of the
// two kinds of algebraic points differ by up to 1e-7 in y; vertices lie exactly on the
// bisectors of their owners, as expect_loose_definition() checks).
TEST(Loose, SameDiagramWithTheAlgebraicSegmentTraits) {
  std::vector<std::vector<Site>> inputs = {AV::random_sites<K>(12, 1, 30), AV::random_sites<K>(12, 2, 30),
                                           AV::random_sites<K>(12, 7, 10),
                                           AV::jittered_grid_sites<K>(16, 3), AV::jittered_grid_sites<K>(64, 11)};
  AV::reorder_sites(inputs[3], false, 3);
  AV::reorder_sites(inputs[4], true, 11);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE("input " + std::to_string(k));
    Loose a(unit);
    Algebraic_loose b(unit);
    for (const Site& v : inputs[k]) {
      a.insert(v);
      b.insert(v);
    }
    expect_loose_definition(a);
    EXPECT_EQ(a.arrangement().number_of_vertices(), b.arrangement().number_of_vertices());
    EXPECT_EQ(a.arrangement().number_of_edges(), b.arrangement().number_of_edges());
    EXPECT_EQ(a.arrangement().number_of_faces(), b.arrangement().number_of_faces());
    EXPECT_EQ(face_owners(a), face_owners(b));
    const auto va = vertex_positions(a), vb = vertex_positions(b);
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
      EXPECT_EQ(va[i].first, vb[i].first);
      EXPECT_NEAR(va[i].second.first, vb[i].second.first, 1e-6);
      EXPECT_NEAR(va[i].second.second, vb[i].second.second, 1e-6);
    }
    std::mt19937 rng(static_cast<unsigned>(k));
    std::uniform_int_distribution<int> U(0, 4096);
    for (int i = 0; i < 2000; ++i) {
      const Point p = i < 1089 ? Point(FT(i % 33, 32), FT(i / 33, 32)) : Point(FT(U(rng), 4096), FT(U(rng), 4096));
      ASSERT_EQ(a.locate(p), b.locate(p)) << "at " << p;
    }
  }
}

TEST(Loose, StartsFromTheTrueDiagram) {
  const std::vector<Site> s = AV::random_sites<K>(12, 7, 10);
  const Diagram t(s.begin(), s.begin() + 6, unit);
  Loose d(t);
  EXPECT_EQ(d.arrangement().number_of_faces(), t.arrangement().number_of_faces());
  EXPECT_EQ(face_owners(d), face_owners(t));
  EXPECT_EQ(vertex_owner_sets(d), vertex_owner_sets(t));
  for (std::size_t i = 6; i < s.size(); ++i) insert_checked(d, s[i], 7);
}

TEST(Loose, StartsFromATrueDiagramThatDiesFirst) {
  const std::vector<Site> s = AV::random_sites<K>(5, 8, 10);
  std::unique_ptr<Diagram> t(new Diagram(s.begin(), s.begin() + 3, unit));
  Loose d(*t);
  t.reset(); // the loose diagram shares the arrangement's traits, it does not borrow them
  for (std::size_t i = 3; i < s.size(); ++i) insert_checked(d, s[i], 8);
}

TEST(Loose, BadInsertionsLeaveTheDiagramUnchanged) {
  Loose d(unit);
  for (const Site& s : AV::random_sites<K>(6, 9, 10)) d.insert(s);
  const auto before = signature(d);
  try {
    d.insert(Site(d.sites()[2].point, Metric(FT(3), FT(1), FT(2))));
    FAIL() << "duplicate accepted";
  } catch (const AV::Duplicate_site_error& e) {
    EXPECT_NE(std::string(e.what()).find("sites 2 and 6"), std::string::npos) << e.what();
  }
  EXPECT_THROW(d.insert(Site(Point(2, FT(1, 2)), Metric())), AV::Invalid_site_error);
  EXPECT_THROW(d.insert(Site(Point(FT(1, 2), FT(1, 3)), Metric(FT(1), FT(2), FT(1)))),
               AV::Invalid_metric_error);
  EXPECT_EQ(d.sites().size(), 6u);
  EXPECT_EQ(signature(d), before);
  d.insert(Site(Point(FT(1, 2), FT(1, 3)), Metric())); // still usable
  expect_loose_definition(d);
}

TEST(Loose, EveryDuplicateIsCaughtWhereverTheInsertionStarts) {
  // The check reads the owners of the faces where the new site lands. For every site (copied
  // from a true diagram or inserted, inside the box, on a side, at a corner): located from
  // the last site, from its own cell, from another's, and from the face it lies in.
  std::vector<Site> s = AV::random_sites<K>(10, 21, 10);
  s.push_back(Site(Point(0, FT(1, 3)), Metric(FT(2), FT(0), FT(1))));
  s.push_back(Site(Point(1, 1), Metric()));
  const Diagram t(s.begin(), s.begin() + 4, unit);
  Loose d(t);
  for (std::size_t i = 4; i < s.size(); ++i) d.insert(s[i]);
  const auto before = signature(d);
  const std::string n = std::to_string(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Site twin(s[i].point, Metric(FT(5), FT(1), FT(1)));
    auto expect_duplicate = [&](const char* how, auto insert) {
      try {
        insert();
        ADD_FAILURE() << "a duplicate of site " << i << " accepted, " << how;
      } catch (const AV::Duplicate_site_error& e) {
        EXPECT_NE(std::string(e.what()).find("sites " + std::to_string(i) + " and " + n),
                  std::string::npos) << e.what();
      }
    };
    expect_duplicate("located", [&] { d.insert(twin); });
    expect_duplicate("near itself", [&] { d.insert(twin, std::vector<std::size_t>{i}); });
    expect_duplicate("near another", [&] { d.insert(twin, std::vector<std::size_t>{(i + 3) % s.size()}); });
    boost::optional<Loose::Face_const_handle> face;
    d.locate_near(s[i].point, {i}, &face);
    EXPECT_EQ(bool(face), i < s.size() - 2) << i; // (those on the box are on its edges)
    if (face) expect_duplicate("in its face", [&] { d.insert(twin, *face); });
  }
  EXPECT_EQ(d.sites().size(), s.size());
  EXPECT_EQ(signature(d), before);
}

TEST(Loose, AHintThatDoesNotHoldTheSiteIsRefusedWherePreconditionsAreOn) {
#if defined(NDEBUG) || defined(CGAL_NO_PRECONDITIONS)
  GTEST_SKIP() << "preconditions are off in this build";
#else
  // The insertion trusts its hint (duplicates are looked for among the hint's owners): one
  // whose closure does not hold s is a precondition failure, before anything changes. The
  // twin of site 2 lies inside one face, of site 2; every other face is a wrong hint.
  const std::vector<Site> s = AV::random_sites<K>(8, 31, 10);
  Loose d(unit);
  for (const Site& v : s) d.insert(v);
  const auto before = signature(d);
  const Site twin(s[2].point, Metric(FT(3), FT(1), FT(2)));
  boost::optional<Loose::Face_const_handle> home;
  d.locate_near(twin.point, {2}, &home);
  ASSERT_TRUE(bool(home));
  EXPECT_THROW(d.insert(twin, *home), AV::Duplicate_site_error); // (the right hint)
  int wrong = 0;
  for (auto f = d.arrangement().faces_begin(); f != d.arrangement().faces_end(); ++f)
    if (!f->is_unbounded() && Loose::Face_const_handle(f) != *home) {
      ++wrong;
      EXPECT_THROW(d.insert(twin, f), CGAL::Precondition_exception);
    }
  EXPECT_GE(wrong, 7);
  EXPECT_EQ(d.sites().size(), s.size());
  EXPECT_EQ(signature(d), before);
  // A hint holding s on its boundary is right: the one face of a box with one site, for a
  // site at a corner.
  Loose one(unit);
  one.insert(s[0]);
  EXPECT_EQ(one.insert(Site(Point(0, 0), Metric()), one.face_of(0)), 1u);
#endif
}

TEST(Loose, InsertionLeavesTheRoundingModeAsItFoundIt) {
  // An insertion rounds upward throughout (for its filters) and restores the caller's mode,
  // also when it throws; the diagram does not depend on that mode.
  const std::vector<Site> s = AV::random_sites<K>(4, 12, 10);
  Loose reference(unit);
  for (const Site& v : s) reference.insert(v);
  for (const CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_UPWARD}) {
    const CGAL::FPU_CW_t caller = CGAL::FPU_get_cw();
    CGAL::FPU_set_cw(mode);
    Loose d(unit);
    for (const Site& v : s) d.insert(v);
    bool thrown = false;
    try {
      d.insert(s[3]);
    } catch (const AV::Duplicate_site_error&) {
      thrown = true;
    }
    const CGAL::FPU_CW_t after = CGAL::FPU_get_cw();
    CGAL::FPU_set_cw(caller);
    EXPECT_TRUE(thrown);
    EXPECT_EQ(after, mode);
    EXPECT_EQ(signature(d), signature(reference));
  }
}

TEST(Loose, HintedInsertionEqualsLocatedInsertion) {
  const std::vector<Site> s = AV::random_sites<K>(10, 10, 10);
  Loose a(unit), b(unit);
  for (const Site& v : s) {
    a.insert(v);
    const boost::optional<Loose::Face_const_handle> f = b.locate_face(v.point);
    if (f) b.insert(v, *f);
    else b.insert(v);
  }
  EXPECT_EQ(signature(a), signature(b));
}

// A grid of 25 sites with the identity metric, then points on their arcs and at their
// vertices, as a mesher finds them (midpoints of neighbours, then the corners of their
// cells), in scattered order: bisectors through vertices, cocircular sites.
std::pair<std::vector<Point>, std::vector<Point>> grid_arcs_and_corners() {
  std::vector<Point> grid, on_arcs, at_vertices;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) grid.emplace_back(FT(2 * i + 1, 10), FT(2 * j + 1, 10));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 5; ++j) {
      on_arcs.emplace_back(FT(2 * i + 2, 10), FT(2 * j + 1, 10));
      on_arcs.emplace_back(FT(2 * j + 1, 10), FT(2 * i + 2, 10));
      if (j < 4) at_vertices.emplace_back(FT(2 * i + 2, 10), FT(2 * j + 2, 10));
    }
  std::mt19937 rng(13);
  std::shuffle(on_arcs.begin(), on_arcs.end(), rng);
  std::shuffle(at_vertices.begin(), at_vertices.end(), rng);
  on_arcs.insert(on_arcs.end(), at_vertices.begin(), at_vertices.end());
  return {grid, on_arcs};
}

// The points of grid_arcs_and_corners(), inserted with the sites whose cells hold them, are
// located from those sites' faces, never by the walk, and the diagram is the one insert(s)
// builds, which locates them from the site before and walks.
TEST(Loose, InsertionNearSitesEqualsLocatedInsertion) {
  Loose a(unit), b(unit);
  const auto points = grid_arcs_and_corners();
  for (const Point& p : points.first)
    for (Loose* d : {&a, &b}) d->insert(Site(p, Metric()));
  std::size_t off_faces = 0;
  const std::size_t walks_a = a.statistics().walks, walks_b = b.statistics().walks;
  for (const Point& p : points.second) {
    SCOPED_TRACE(p);
    const std::vector<std::size_t> owners = b.locate(p);
    off_faces += !b.locate_face(p);
    a.insert(Site(p, Metric()));
    b.insert(Site(p, Metric()), owners);
    ASSERT_EQ(signature(a), signature(b));
  }
  EXPECT_GE(off_faces, points.second.size() / 2); // (each insertion moves some points into faces)
  EXPECT_EQ(b.statistics().walks, walks_b);
  EXPECT_GT(a.statistics().walks, walks_a + 10);
  expect_loose_definition(b);
}

// Step 2 inserts a bisector at its cuts with the boundary of its owner's faces, or (set_overlay)
// by a zone traversal of the arrangement: two independent paths to the same diagram, after
// every insertion of random metrics, of a smooth field in spatial order and of the degenerate
// points of grid_arcs_and_corners(). The local path does nearly all of the work: it hands
// a bisector to the zone only in cases it does not handle.
TEST(Loose, LocalOverlayEqualsZoneOverlay) {
  std::vector<std::vector<Site>> inputs = {AV::random_sites<K>(12, 1, 30), AV::random_sites<K>(12, 7, 10),
                                           AV::jittered_grid_sites<K>(144, 11), {}};
  AV::reorder_sites(inputs[2], true, 11);
  const auto points = grid_arcs_and_corners();
  for (const auto& part : {points.first, points.second})
    for (const Point& p : part) inputs[3].push_back(Site(p, Metric()));
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE("input " + std::to_string(k));
    Loose a(unit), b(unit);
    b.set_overlay(Loose::Overlay::zone);
    for (const Site& v : inputs[k]) {
      a.insert(v);
      b.insert(v);
      ASSERT_EQ(signature(a), signature(b)) << "after site " << a.sites().size() - 1;
    }
    expect_loose_definition(a);
    expect_loose_definition(b);
    expect_agrees_with_true_diagram(a, unsigned(k));
    const auto &sa = a.statistics(), &sb = b.statistics();
    EXPECT_EQ(sb.local_overlays, 0u);
    EXPECT_EQ(sa.local_overlays + sa.zone_overlays, sb.zone_overlays);
    EXPECT_LE(sa.zone_overlays * 50, sb.zone_overlays) << "the local path gave up too often";
    // The edges between two owners of G take their cuts from the first owner's overlay: at
    // least one per bisector here (so the local path computes each Voronoi vertex once).
    EXPECT_GE(sa.pencil_edges, sa.local_overlays) << "the pencil is rarely used";
    EXPECT_EQ(sb.pencil_edges, 0u);
  }
}

// With the filters off, every sign of a new site's bisector at a vertex is taken exactly
// (the filters leave it to the exact path only at vertices on or very near the bisector),
// and so are the traits' predicates: the same diagram after every insertion.
TEST(Loose, ExactSignsEqualFilteredOnes) {
  std::vector<std::vector<Site>> inputs = {AV::random_sites<K>(12, 1, 30),
                                           AV::jittered_grid_sites<K>(36, 5)};
  AV::reorder_sites(inputs[1], true, 5);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE("input " + std::to_string(k));
    Loose a(unit), b(unit);
    for (const Site& v : inputs[k]) {
      a.insert(v);
      AV::Bisector_conic_filter::set_exact_only(true);
      b.insert(v);
      AV::Bisector_conic_filter::set_exact_only(false);
      ASSERT_EQ(signature(a), signature(b)) << "after site " << a.sites().size() - 1;
    }
    expect_loose_definition(b);
  }
}

// The bisector of a site with a much finer metric than its neighbour's is a small circle
// around it, inside the neighbour's face: it meets no edge, and the zone inserts it.
TEST(Loose, ClosedBisectorInsideAFaceGoesToTheZone) {
  Loose d(unit);
  for (const Point& p : {Point(FT(1, 2), FT(1, 2)), Point(FT(1, 8), FT(1, 8)), Point(FT(7, 8), FT(1, 8)),
                         Point(FT(7, 8), FT(7, 8)), Point(FT(1, 8), FT(7, 8))})
    insert_checked(d, Site(p, Metric()), 14);
  const std::size_t zone = d.statistics().zone_overlays;
  insert_checked(d, Site(Point(FT(9, 16), FT(1, 2)), Metric(FT(64), FT(0), FT(64))), 14);
  EXPECT_EQ(d.statistics().zone_overlays, zone + 1);
  EXPECT_EQ(d.voronoi_faces().size(), 6u);
  EXPECT_EQ(d.owners(*d.locate_face(Point(FT(9, 16), FT(1, 2)))), std::vector<std::size_t>{5});
}

} // namespace
