// The exact anisotropic Voronoi diagram against independent evidence: exact brute-force
// nearest-site sampling, CGAL's Delaunay triangulation (M = I and its affine images), the
// multiplicatively weighted special case, and hand-made degenerate configurations.
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/sample_arc.h>
#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/bounding_box.h>

#include <gtest/gtest.h>

#include "brute_force.h"
#include "test_sites.h"

#include <cmath>
#include <random>
#include <set>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_voronoi_diagram_2<K> Diagram;
typedef Diagram::Site_2 Site;
typedef Diagram::Metric_2 Metric;
typedef K::Point_2 Point;
typedef K::FT FT;
typedef std::array<std::size_t, 3> Triangle;
namespace AV = CGAL::Anisotropic_Voronoi_2;

using avd_test::grid_sites;
using avd_test::metric;
using avd_test::r10;
using avd_test::random_sites;

// Points in the diagram's box, on a 2^-12 grid so that a few land on arcs of simple inputs.
void expect_locate_matches_brute_force(const Diagram& d, unsigned seed, int samples) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const K::Iso_rectangle_2& b = d.box();
  for (int i = 0; i < samples; ++i) {
    const FT tx(std::round(U(rng) * 4096) / 4096), ty(std::round(U(rng) * 4096) / 4096);
    const Point p(b.xmin() + tx * (b.xmax() - b.xmin()), b.ymin() + ty * (b.ymax() - b.ymin()));
    ASSERT_EQ(d.locate(p), brute_force_owners(d.sites(), p)) << "at " << p;
  }
}

std::set<Triangle> normalized(const std::vector<Triangle>& ts) {
  std::set<Triangle> r;
  for (Triangle t : ts) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    r.insert(t);
  }
  return r;
}

// Finite faces of the Delaunay triangulation of the points, counterclockwise, as indices.
std::set<Triangle> delaunay(const std::vector<Point>& pts) {
  typedef CGAL::Delaunay_triangulation_2<K> DT;
  DT dt;
  std::map<Point, std::size_t> index;
  for (std::size_t i = 0; i < pts.size(); ++i) { dt.insert(pts[i]); index[pts[i]] = i; }
  std::vector<Triangle> ts;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    ts.push_back({{index[f->vertex(0)->point()], index[f->vertex(1)->point()],
                   index[f->vertex(2)->point()]}});
  return normalized(ts);
}

// A box containing every Delaunay circumcentre, so that every triangle has its dual vertex.
K::Iso_rectangle_2 box_around_circumcentres(const std::vector<Point>& pts) {
  typedef CGAL::Delaunay_triangulation_2<K> DT;
  DT dt(pts.begin(), pts.end());
  std::vector<Point> all(pts);
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    all.push_back(CGAL::circumcenter(f->vertex(0)->point(), f->vertex(1)->point(),
                                     f->vertex(2)->point()));
  const K::Iso_rectangle_2 b = CGAL::bounding_box(all.begin(), all.end());
  return K::Iso_rectangle_2(Point(b.xmin() - 1, b.ymin() - 1), Point(b.xmax() + 1, b.ymax() + 1));
}

TEST(Diagram, RandomMetricsMatchBruteForce) {
  for (unsigned seed : {1u, 2u}) {
    const std::vector<Site> s = random_sites(seed, 16);
    const Diagram d(s.begin(), s.end());
    expect_locate_matches_brute_force(d, seed, 1500);
  }
}

TEST(Diagram, SmoothGridMetricMatchesBruteForce) {
  const std::vector<Site> s = grid_sites(4, 6);
  const Diagram d(s.begin(), s.end(),
                  K::Iso_rectangle_2(Point(0, 0), Point(1, 1)));
  expect_locate_matches_brute_force(d, 4, 2000);
}

TEST(Diagram, MultiplicativelyWeightedMatchesBruteForce) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Site> s;
  for (int i = 0; i < 12; ++i) {
    const FT c(r10(1 + 15 * U(rng)));
    s.emplace_back(Point(r10(U(rng)), r10(U(rng))), Metric(c, FT(0), c));
  }
  const Diagram d(s.begin(), s.end());
  expect_locate_matches_brute_force(d, 8, 2000);
}

TEST(Diagram, IdentityMetricDualIsDelaunay) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Point> pts;
  for (int i = 0; i < 25; ++i) pts.emplace_back(r10(U(rng)), r10(U(rng)));
  std::vector<Site> s;
  for (const Point& p : pts) s.emplace_back(p, Metric());
  const Diagram d(s.begin(), s.end(), box_around_circumcentres(pts));
  EXPECT_TRUE(d.wedge_report().holds()); // M = I: everything is wedged (Section 5)
  EXPECT_TRUE(d.orphans().empty());
  const auto dual = d.dual_triangulation();
  ASSERT_TRUE(bool(dual));
  EXPECT_EQ(normalized(*dual), delaunay(pts));
}

TEST(Diagram, ConstantMetricDualIsAffineDelaunay) {
  // M = F^T F with F = [[2,1],[0,1]]: bisectors are lines, the diagram is the preimage of the
  // Euclidean one of F p.
  const Metric M(FT(4), FT(2), FT(2));
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Point> pts, image;
  std::vector<Site> s;
  for (int i = 0; i < 20; ++i) {
    const Point p(r10(U(rng)), r10(U(rng)));
    pts.push_back(p);
    image.emplace_back(2 * p.x() + p.y(), p.y());
    s.emplace_back(p, M);
  }
  const K::Iso_rectangle_2 ib = box_around_circumcentres(image);
  // Preimage of the image box's corners bounds the preimage of the box.
  std::vector<Point> corners;
  for (int i = 0; i < 4; ++i) {
    const Point c = ib.vertex(i);
    corners.emplace_back((c.x() - c.y()) / 2, c.y());
  }
  const Diagram d(s.begin(), s.end(), CGAL::bounding_box(corners.begin(), corners.end()));
  EXPECT_TRUE(d.orphans().empty());
  const auto dual = d.dual_triangulation();
  ASSERT_TRUE(bool(dual));
  EXPECT_EQ(normalized(*dual), delaunay(image));
  expect_locate_matches_brute_force(d, 22, 500);
}

TEST(Diagram, TiesLandOnArcsAndVertices) {
  const std::vector<Site> s = {Site(Point(0, 0), Metric()), Site(Point(2, 0), Metric()),
                               Site(Point(0, 2), Metric())};
  const Diagram d(s.begin(), s.end(), K::Iso_rectangle_2(Point(-3, -3), Point(5, 5)));
  EXPECT_EQ(d.locate(Point(1, 1)), (std::vector<std::size_t>{0, 1, 2})); // circumcentre
  EXPECT_EQ(d.locate(Point(1, -2)), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(d.locate(Point(-2, 1)), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(d.locate(Point(FT(1, 3), FT(1, 5))), (std::vector<std::size_t>{0}));
  ASSERT_EQ(d.voronoi_vertices().size(), 1u);
  EXPECT_EQ(d.owners(d.voronoi_vertices().front()), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(d.voronoi_arcs().size(), 3u);
}

TEST(Diagram, CocircularSitesMeetAtOneVertex) {
  // Four sites on a circle under M = I: one vertex of degree four, dual = two triangles.
  const std::vector<Site> s = {Site(Point(0, 0), Metric()), Site(Point(2, 0), Metric()),
                               Site(Point(2, 2), Metric()), Site(Point(0, 2), Metric())};
  const Diagram d(s.begin(), s.end(), K::Iso_rectangle_2(Point(-1, -1), Point(3, 3)));
  ASSERT_EQ(d.voronoi_vertices().size(), 1u);
  EXPECT_EQ(d.locate(Point(1, 1)), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(d.owners_around(d.voronoi_vertices().front()),
            (std::vector<std::size_t>{0, 1, 2, 3})) ; // counterclockwise from site 0
  const auto dual = d.dual_triangulation();
  ASSERT_TRUE(bool(dual));
  EXPECT_EQ(dual->size(), 2u);
}

TEST(Diagram, CollinearSitesGiveParallelArcs) {
  std::vector<Site> s;
  for (int i = 0; i < 5; ++i) s.emplace_back(Point(i, 0), Metric());
  const Diagram d(s.begin(), s.end(), K::Iso_rectangle_2(Point(-1, -1), Point(5, 1)));
  EXPECT_TRUE(d.voronoi_vertices().empty());
  EXPECT_EQ(d.voronoi_arcs().size(), 4u);
  EXPECT_EQ(d.voronoi_faces().size(), 5u);
  EXPECT_EQ(d.locate(Point(FT(3, 2), FT(1, 3))), (std::vector<std::size_t>{1, 2}));
  const auto dual = d.dual_triangulation();
  ASSERT_TRUE(bool(dual));
  EXPECT_TRUE(dual->empty());
}

TEST(Diagram, SitesOnTheBoxBoundaryAreHome) {
  const std::vector<Site> s = {Site(Point(0, 0), Metric(FT(1), FT(0), FT(9))),
                               Site(Point(1, FT(1, 2)), Metric()),
                               Site(Point(FT(1, 2), 1), Metric(FT(4), FT(1), FT(1)))};
  const Diagram d(s.begin(), s.end(), K::Iso_rectangle_2(Point(0, 0), Point(1, 1)));
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::vector<std::size_t> o = d.locate(s[i].point);
    EXPECT_EQ(o, (std::vector<std::size_t>{i}));
  }
  // Every site has a face that is home; orphans, if any, belong to sites that have one too.
  std::set<std::size_t> with_face;
  for (auto f : d.voronoi_faces())
    if (!d.is_orphan(f)) with_face.insert(d.owner(f));
  EXPECT_EQ(with_face.size(), s.size());
  expect_locate_matches_brute_force(d, 9, 1000);
}

TEST(Diagram, OrphansAreFacesAwayFromTheirSite) {
  // Cross-check the orphan query with a second point-location strategy.
  typedef CGAL::Arr_naive_point_location<Diagram::Arrangement_2::Arrangement> Naive;
  typedef CGAL::Arr_point_location_result<Diagram::Arrangement_2::Arrangement> Result;
  const std::vector<Site> s = random_sites(3, 12);
  const Diagram d(s.begin(), s.end());
  Naive naive(d.arrangement());
  std::set<Diagram::Face_const_handle> home;
  for (const Site& v : s) {
    const auto obj = naive.locate(d.backend().point(v.point.x(), v.point.y()));
    const Diagram::Face_const_handle* f = Result::assign<Diagram::Face_const_handle>(&obj);
    ASSERT_TRUE(f != nullptr); // sites lie strictly inside their cell
    home.insert(*f);
  }
  std::size_t orphans = 0;
  for (auto f : d.voronoi_faces()) {
    EXPECT_EQ(d.is_orphan(f), home.count(f) == 0);
    orphans += home.count(f) == 0;
  }
  EXPECT_EQ(orphans, d.orphans().size());
  EXPECT_EQ(home.size(), s.size());
}

// The form of wedge(a, b) at a (Definition 2) in doubles, (q - a)^T M_a (b - a), at q.
double wedge_form(const Site& a, const Site& b, const std::pair<double, double>& q) {
  const double dx = CGAL::to_double(b.point.x() - a.point.x()),
               dy = CGAL::to_double(b.point.y() - a.point.y());
  const double qx = q.first - CGAL::to_double(a.point.x()),
               qy = q.second - CGAL::to_double(a.point.y());
  const double m11 = CGAL::to_double(a.metric.m11()), m12 = CGAL::to_double(a.metric.m12()),
               m22 = CGAL::to_double(a.metric.m22());
  return m11 * qx * dx + m12 * (qx * dy + qy * dx) + m22 * qy * dy;
}

TEST(Diagram, StrongAnisotropyBreaksTheWedgeConditions) {
  const std::vector<Site> s = random_sites(1, 16);
  const Diagram d(s.begin(), s.end());
  const Diagram::Wedge_report r = d.wedge_report();
  EXPECT_FALSE(r.holds());
  EXPECT_FALSE(bool(d.dual_triangulation()));
  // A vertex is wedged iff its double-precision position is inside every wedge, when it is
  // not too close to a wedge boundary.
  for (auto v : d.voronoi_vertices()) {
    const auto q = d.backend().to_double(v->point());
    const std::vector<std::size_t> o = d.owners(v);
    bool inside = true, clear = true;
    for (std::size_t i : o)
      for (std::size_t j : o) {
        if (i == j) continue;
        const double val = wedge_form(s[i], s[j], q);
        if (std::abs(val) < 1e-9) clear = false;
        if (val <= 0) inside = false;
      }
    if (clear) {
      EXPECT_EQ(d.is_wedged(v), inside);
    }
  }
}

TEST(Diagram, WedgedArcsAgreeWithSamplesAlongThem) {
  // An arc is wedged iff all its points are inside the wedge of its owners: checked on
  // double samples along it (both ends included), where every sample is clear of both
  // wedge lines. Strong anisotropy, so that both answers occur.
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Site> s = random_sites(seed, 16);
    const Diagram d(s.begin(), s.end());
    int wedged = 0, unwedged = 0;
    for (auto e : d.voronoi_arcs()) {
      const std::vector<std::size_t> o = d.owners(e);
      if (o.size() != 2 || s[o[0]].metric == s[o[1]].metric) continue;
      bool inside = true, clear = true;
      for (const auto& q : AV::internal::sample_arc(d, e, 32))
        for (int k : {0, 1}) {
          const double val = wedge_form(s[o[k]], s[o[1 - k]], q);
          if (std::abs(val) < 1e-6) clear = false;
          if (val <= 0) inside = false;
        }
      if (!clear) continue;
      EXPECT_EQ(d.is_wedged(e), inside) << "seed " << seed;
      (inside ? wedged : unwedged)++;
    }
    EXPECT_GT(wedged, 5) << "seed " << seed;
    EXPECT_GT(unwedged, 0) << "seed " << seed;
  }
}

TEST(Diagram, WedgeAtExactPointsAgreesWithRationalPredicate) {
  // is_wedged() decides wedge membership at arrangement points (Voronoi vertices, points of
  // arcs) by the signs of the wedge's linear forms, from the point's interval box or the
  // backend; at rational points this must match the rational predicate of the geometric traits.
  const std::vector<Site> s = random_sites(5, 6);
  Diagram::Envelope_traits traits(K::Iso_rectangle_2(Point(0, 0), Point(1, 1)));
  auto exact = [&](const Site& v, const Site& w, const Diagram::Arr_point_2& q) {
    return CGAL::Anisotropic_Voronoi_2::internal::Wedge_2<K>(v, w).contains(
        traits.backend(), q, traits.backend().to_interval(q));
  };
  const auto rational = Diagram::Geom_traits().has_on_wedge_2_object();
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> U(-1, 2);
  int inside = 0;
  for (int i = 0; i < 300; ++i) {
    const Point q(r10(U(rng)), r10(U(rng)));
    const Site &v = s[i % 6], &w = s[(i / 6 + 1 + i % 6) % 6];
    if (&v == &w) continue;
    const bool r = rational(v, w, q);
    EXPECT_EQ(exact(v, w, traits.backend().point(q.x(), q.y())), r);
    inside += r;
  }
  EXPECT_GT(inside, 10);
  // On a wedge boundary line (the open wedge excludes it).
  const Site a(Point(0, 0), Metric()), b(Point(1, 0), Metric());
  EXPECT_FALSE(exact(a, b, traits.backend().point(FT(0), FT(3))));
  EXPECT_TRUE(exact(a, b, traits.backend().point(FT(1, 3), FT(3))));
}

TEST(Diagram, BadInputGivesTypedErrors) {
  std::vector<Site> s = {Site(Point(0, 0), Metric()), Site(Point(1, 0), Metric()),
                         Site(Point(0, 0), Metric(FT(2), FT(0), FT(2)))};
  try {
    Diagram d(s.begin(), s.end());
    FAIL() << "duplicate accepted";
  } catch (const AV::Duplicate_site_error& e) {
    EXPECT_NE(std::string(e.what()).find("sites 0 and 2"), std::string::npos) << e.what();
  }
  s.pop_back();
  EXPECT_THROW(Diagram(s.begin(), s.end(), K::Iso_rectangle_2(Point(0, 0), Point(FT(1, 2), 1))),
               AV::Invalid_site_error);
  std::vector<Site> none;
  EXPECT_THROW(Diagram(none.begin(), none.end()), AV::Invalid_site_error);
  const Diagram d(s.begin(), s.end());
  EXPECT_THROW(d.locate(Point(100, 100)), AV::Invalid_site_error);
}

} // namespace
