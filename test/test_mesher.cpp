// Voronoi refinement (Section 9) checked against independent evidence: exact orientation,
// edge-to-edge adjacency and area sums, the angle and size bounds recomputed from the metric
// field with an independent circumcentre formula, the empty-circle property with CGAL's own
// predicate when M = I, and the dual of the true (envelope) diagram of the mesh's own sites.
#include <CGAL/Anisotropic_mesher_2.h>
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_poly.h>
#include <CGAL/Anisotropic_Voronoi_2/validate_pslg.h>
#include <CGAL/Anisotropic_Voronoi_2/metric_presets.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/encroachment_bound.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::FT FT;
typedef K::Point_2 Point;
typedef CGAL::Anisotropic_metric_2<K> Metric;
typedef CGAL::Anisotropic_Voronoi_2::Pslg_2<K> Pslg;
typedef CGAL::Anisotropic_Voronoi_2::Indexed_mesh_2<K> Mesh;

// A metric field given by a function of doubles (the test's own, independent of the package's
// field classes).
struct Field {
  typedef K Kernel;
  typedef Metric Metric_2;
  std::function<std::array<double, 3>(double, double)> f;
  Metric operator()(const Point& p) const {
    const auto m = f(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    return Metric::from_doubles(m[0], m[1], m[2]);
  }
  std::string name() const { return "test field"; }
};
typedef CGAL::Anisotropic_refinement_traits_2<Field> Traits;
typedef CGAL::Anisotropic_mesher_2<Traits> Mesher;
typedef CGAL::Anisotropic_mesh_criteria_2<K> Criteria;

Field constant(double a, double b, double c) {
  return Field{[=](double, double) { return std::array<double, 3>{{a, b, c}}; }};
}

Pslg polygon(const std::vector<Point>& pts) {
  Pslg X;
  X.vertices = pts;
  for (std::size_t i = 0; i < pts.size(); ++i) X.segments.push_back({{i, (i + 1) % pts.size()}});
  return X;
}

Pslg unit_square() { return polygon({Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)}); }

FT cross(const Point& a, const Point& b, const Point& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

Point centroid(const Mesh& m, const std::array<std::size_t, 3>& t) {
  const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  return Point((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
}

// A valid triangulation of a domain of exact area `area` whose input segments are unions of
// mesh edges: positive triangles, each directed edge used once, edges used in one direction
// only are mesh segments, exact area sum, and each input segment covered end to end.
void expect_valid_triangulation(const Mesh& m, const Pslg& X, const FT& area) {
  ASSERT_FALSE(m.triangles.empty());
  std::set<std::pair<std::size_t, std::size_t>> directed, segs;
  for (const auto& s : m.segments) segs.insert({std::min(s[0], s[1]), std::max(s[0], s[1])});
  FT sum = 0;
  for (const auto& t : m.triangles) {
    const FT c = cross(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    EXPECT_GT(c, 0) << "triangle " << t[0] << " " << t[1] << " " << t[2] << " is not counterclockwise";
    sum += c / 2;
    for (int i = 0; i < 3; ++i)
      EXPECT_TRUE(directed.insert({t[i], t[(i + 1) % 3]}).second) << "edge used twice in one direction";
  }
  EXPECT_EQ(sum, area) << "area " << CGAL::to_double(sum) << " instead of " << CGAL::to_double(area);
  for (const auto& e : directed) {
    if (directed.count({e.second, e.first})) continue;
    EXPECT_TRUE(segs.count({std::min(e.first, e.second), std::max(e.first, e.second)}))
      << "boundary edge " << e.first << "-" << e.second << " is not on an input segment";
  }
  for (const auto& s : m.segments)
    EXPECT_TRUE(directed.count({s[0], s[1]}) || directed.count({s[1], s[0]})) << "segment not a mesh edge";
  for (const auto& s : X.segments) { // the mesh segments on s chain from one end to the other
    const Point &A = X.vertices[s[0]], &B = X.vertices[s[1]];
    std::map<FT, FT> pieces; // parameter of one end -> the other
    for (const auto& e : m.segments) {
      const Point &p = m.vertices[e[0]], &q = m.vertices[e[1]];
      if (cross(A, B, p) != 0 || cross(A, B, q) != 0) continue;
      auto param = [&](const Point& r) {
        return B.x() != A.x() ? (r.x() - A.x()) / (B.x() - A.x()) : (r.y() - A.y()) / (B.y() - A.y());
      };
      const FT tp = param(p), tq = param(q);
      if (std::min(tp, tq) >= 0 && std::max(tp, tq) <= 1) pieces[std::min(tp, tq)] = std::max(tp, tq);
    }
    FT t = 0;
    while (pieces.count(t)) t = pieces[t];
    EXPECT_EQ(t, 1) << "input segment " << s[0] << "-" << s[1] << " is not covered by mesh edges";
  }
}

// The circumradius of t as measured by M, squared, from the M-circumcentre c (a linear system:
// (c-a)^T M (c-a) = (c-b)^T M (c-b) = (c-d)^T M (c-d)).
FT squared_circumradius(const Metric& M, const Point& a, const Point& b, const Point& d) {
  auto row = [&](const Point& p, const Point& q, FT r[3]) { // 2 (q-p)^T M c = |q|_M^2 - |p|_M^2
    const K::Vector_2 u = q - p;
    r[0] = 2 * (M.m11() * u.x() + M.m12() * u.y());
    r[1] = 2 * (M.m12() * u.x() + M.m22() * u.y());
    r[2] = M.squared_length(q - CGAL::ORIGIN) - M.squared_length(p - CGAL::ORIGIN);
  };
  FT r1[3], r2[3];
  row(a, b, r1);
  row(a, d, r2);
  const FT det = r1[0] * r2[1] - r1[1] * r2[0];
  const Point c((r1[2] * r2[1] - r1[1] * r2[2]) / det, (r1[0] * r2[2] - r1[2] * r2[0]) / det);
  return M.squared_distance(c, a);
}

// Every triangle that the mesher did not report as forced by the input meets the angle bound
// (and the size bound, if any) as measured at its vertices and its centroid.
void expect_quality(const Mesh& m, const Mesher& mesher, const Field& field, double degrees, double radius) {
  std::set<std::array<std::size_t, 3>> forced;
  for (auto t : mesher.report().forced_triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    forced.insert(t);
  }
  const double s = std::sin(degrees * M_PI / 180);
  const FT s2(s * s);
  CGAL::Anisotropic_voronoi_traits_2<K>::Has_angle_below_2 below;
  std::size_t skipped = 0;
  for (auto t : m.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    if (forced.count(t)) { ++skipped; continue; }
    const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    for (const Point& p : {a, b, c, centroid(m, t)}) {
      const Metric M = field(p);
      EXPECT_FALSE(below(M, a, b, c, s2)) << "angle below " << degrees << " at triangle " << t[0] << " "
                                          << t[1] << " " << t[2];
      if (radius > 0) {
        EXPECT_LE(squared_circumradius(M, a, b, c), FT(radius) * FT(radius));
      }
    }
  }
  EXPECT_EQ(skipped, forced.size());
}

TEST(Mesher, IsotropicSquareIsADelaunayRuppertMesh) {
  const Field field = constant(1, 0, 1);
  Mesher mesher(unit_square(), Traits(field), Criteria(20, 0.1));
  mesher.refine_mesh();
  ASSERT_TRUE(mesher.is_refinement_done());
  EXPECT_FALSE(mesher.report().budget_exhausted);
  EXPECT_FALSE(mesher.report().unresolved);
  EXPECT_EQ(mesher.report().rounding_failures, 0u);
  EXPECT_TRUE(mesher.report().input_angle_warnings.empty()); // 90 degrees
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, mesher.pslg(), FT(1));
  expect_quality(m, mesher, field, 20, 0.1);
  // Delaunay: no mesh vertex strictly inside a triangle's circumcircle (CGAL's predicate).
  for (const auto& t : m.triangles)
    for (const Point& p : m.vertices)
      EXPECT_NE(CGAL::side_of_oriented_circle(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], p),
                CGAL::ON_POSITIVE_SIDE);
}

TEST(Mesher, ConstantAnisotropicMetricMeetsTheBoundInTheMetric) {
  // Rotated by 30 degrees, sizes 0.3 and 0.1: the square's corners measure 90 degrees or more
  // only in the identity, so some may be reported as forced input angles.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), a = 1 / 0.09, b = 1 / 0.01;
  const Field field = constant(c * c * a + s * s * b, s * c * (a - b), s * s * a + c * c * b);
  Mesher mesher(unit_square(), Traits(field), Criteria(20, 0.5));
  mesher.refine_mesh();
  EXPECT_FALSE(mesher.report().budget_exhausted);
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, mesher.pslg(), FT(1));
  expect_quality(m, mesher, field, 20, 0.5);
}

TEST(Mesher, SmoothFieldOnASquareWithAHole) {
  // A boundary-layer field (sizes 0.2 by 0.2 - 0.15 |y - 1/2| ... ) on [0,1]^2 minus [0.4,0.6]^2.
  const Field field{[](double, double y) {
    const double hy = 0.05 + 0.3 * std::abs(y - 0.5);
    return std::array<double, 3>{{1 / 0.04, 0, 1 / (hy * hy)}};
  }};
  Pslg X = unit_square();
  const std::size_t n = X.vertices.size();
  for (const Point& p : {Point(FT(2, 5), FT(2, 5)), Point(FT(3, 5), FT(2, 5)), Point(FT(3, 5), FT(3, 5)),
                         Point(FT(2, 5), FT(3, 5))})
    X.vertices.push_back(p);
  for (std::size_t i = 0; i < 4; ++i) X.segments.push_back({{n + i, n + (i + 1) % 4}});
  X.holes.push_back(Point(FT(1, 2), FT(1, 2)));
  Mesher mesher(X, Traits(field), Criteria(20, 1));
  mesher.refine_mesh();
  EXPECT_FALSE(mesher.report().budget_exhausted);
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, X, FT(1) - FT(1, 25));
  expect_quality(m, mesher, field, 20, 1);
  for (const auto& t : m.triangles) { // the hole is empty
    const Point c = centroid(m, t);
    EXPECT_FALSE(c.x() > FT(2, 5) && c.x() < FT(3, 5) && c.y() > FT(2, 5) && c.y() < FT(3, 5));
  }
}

// The mesh is the dual of the envelope (true) diagram of its sites, built
// from scratch, restricted to Omega (Theorem 7): no orphan of it reaches into Omega (orphans
// outside are allowed), and the triangles are the duals of its Voronoi vertices in the closure
// of Omega whose centroids lie in Omega (the rule of mesh()). Every Voronoi arc and vertex in
// Omega is wedged.
void expect_dual_of_the_true_diagram(const Mesher& mesher, const Mesh& m) {
  const std::vector<CGAL::Anisotropic_site_2<K>>& sites = mesher.diagram().sites();
  const CGAL::Anisotropic_voronoi_diagram_2<K> truth(sites.begin(), sites.end(), mesher.diagram().box());
  for (auto f : truth.orphans()) {
    auto h = f->outer_ccb(), first = h;
    do {
      EXPECT_EQ(mesher.domain_side(h->source()->point()), CGAL::ON_UNBOUNDED_SIDE) << "orphan of " << truth.owner(f);
      EXPECT_EQ(mesher.domain_side(truth.backend().interior_point(h->curve())), CGAL::ON_UNBOUNDED_SIDE)
          << "orphan of " << truth.owner(f);
    } while (++h != first);
  }
  std::set<std::array<std::size_t, 3>> expected, got;
  auto canonical = [](std::array<std::size_t, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (auto v : truth.voronoi_vertices()) {
    if (mesher.domain_side(v->point()) == CGAL::ON_UNBOUNDED_SIDE) continue;
    const auto o = truth.owners_around(v);
    for (std::size_t i = 1; i + 1 < o.size(); ++i) {
      const std::array<std::size_t, 3> t{{o[0], o[i], o[i + 1]}};
      const Point c = centroid(m, t);
      if (mesher.domain().side(c) == CGAL::ON_BOUNDED_SIDE) expected.insert(canonical(t));
    }
  }
  for (const auto& t : m.triangles) got.insert(canonical(t));
  EXPECT_EQ(got, expected);
  // Every Voronoi arc (by an interior point) and vertex in Omega is wedged.
  const auto& d = mesher.diagram();
  const auto w = d.wedge_report();
  for (auto e : w.unwedged_arcs)
    EXPECT_EQ(mesher.domain_side(d.backend().interior_point(e->curve())), CGAL::ON_UNBOUNDED_SIDE);
  for (auto v : w.unwedged_vertices) EXPECT_EQ(mesher.domain_side(v->point()), CGAL::ON_UNBOUNDED_SIDE);
}

TEST(Mesher, MeshIsTheDualOfTheTrueDiagramOfItsSites) {
  const Field field{[](double x, double) { return std::array<double, 3>{{1 + 3 * x, 0.5 * x, 1}}; }};
  Mesher mesher(unit_square(), Traits(field), Criteria(20, 0.35));
  mesher.refine_mesh();
  expect_dual_of_the_true_diagram(mesher, mesher.mesh());
}

// Seeds placed front by front: inside Omega, no two nearer than `spacing` times the edge length
// the front aims at, the segments cut into equal pieces of at most that length, and Omega
// covered (every point of a grid within that length of a point), which a front that stops
// after its first row fails.
TEST(FrontalSeeds, SpacedInsideOmegaAlongEvenSegmentPieces) {
  namespace I = CGAL::Anisotropic_Voronoi_2::internal;
  const I::Sym M{{4, 1, 25}}; // sizes about 0.5 and 0.2, tilted
  const std::vector<I::Xy> vertices{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  const std::vector<std::array<std::size_t, 2>> segments{{{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 0}}};
  const double R = 0.05, ratio = 0.9, spacing = 0.8, length = std::sqrt(3.0) * ratio * R;
  const I::Frontal_seeds seeds = I::frontal_seeds(
      vertices, segments, R, ratio, spacing, std::size_t(-1), [&](double, double) { return M; },
      [](double x, double y) { return x > 0 && x < 1 && y > 0 && y < 1; });
  auto distance = [&](const I::Xy& a, const I::Xy& b) {
    return std::sqrt(I::squared_length(M, b[0] - a[0], b[1] - a[1]));
  };
  std::vector<I::Xy> all(vertices);
  ASSERT_EQ(seeds.on_segments.size(), 4u);
  for (std::size_t s = 0; s < 4; ++s) {
    const I::Xy &a = vertices[segments[s][0]], &b = vertices[segments[s][1]];
    const std::vector<double>& t = seeds.on_segments[s];
    const double n = static_cast<double>(t.size() + 1), ab = distance(a, b);
    EXPECT_GE(n, std::ceil(ab / length - 1e-9));
    for (std::size_t k = 0; k <= t.size(); ++k) {
      const double t0 = k ? t[k - 1] : 0, t1 = k < t.size() ? t[k] : 1;
      EXPECT_NEAR(ab * (t1 - t0), ab / n, 1e-9 * length) << "piece " << k;
      EXPECT_LE(ab * (t1 - t0), length * (1 + 1e-9));
      if (k < t.size()) all.push_back({{a[0] + t[k] * (b[0] - a[0]), a[1] + t[k] * (b[1] - a[1])}});
    }
  }
  for (const I::Xy& x : seeds.inside) {
    EXPECT_TRUE(x[0] > 0 && x[0] < 1 && x[1] > 0 && x[1] < 1);
    all.push_back(x);
  }
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      ASSERT_GE(distance(all[i], all[j]), spacing * length * (1 - 1e-9)) << i << " and " << j;
  double gap = 0;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) {
      double nearest = HUGE_VAL;
      for (const I::Xy& p : all) nearest = (std::min)(nearest, distance(p, {{i / 100.0, j / 100.0}}));
      gap = (std::max)(gap, nearest);
    }
  EXPECT_LT(gap, 1.2 * length);
  // About the vertices of a lattice of equilateral triangles of side `length` in M.
  const double lattice = std::sqrt(M[0] * M[2] - M[1] * M[1]) / (std::sqrt(3.0) / 2 * length * length);
  EXPECT_GT(all.size(), 0.8 * lattice);
  EXPECT_LT(all.size(), 1.6 * lattice);
}

// The intersection of two metrics measures every vector at least as long as both do, and
// somewhere exactly as long as the longer of the two.
TEST(FrontalSeeds, IntersectionOfMetricsIsTheSmallestCommonBound) {
  namespace I = CGAL::Anisotropic_Voronoi_2::internal;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0, M_PI), size(0.01, 1);
  auto random_metric = [&] {
    const double t = angle(rng), a = 1 / std::pow(size(rng), 2), b = 1 / std::pow(size(rng), 2);
    const double c = std::cos(t), s = std::sin(t);
    return I::Sym{{a * c * c + b * s * s, (a - b) * c * s, a * s * s + b * c * c}};
  };
  for (int k = 0; k < 200; ++k) {
    // Every tenth pair proportional, every tenth nearly equal (a field sampled at two points
    // a rounding apart): the reduction's eigenvectors are ill-determined there.
    const I::Sym A = random_metric();
    const double e = 1 + 1e-12 * (k % 7 + 1);
    const I::Sym B = k % 10 == 0 ? I::Sym{{2 * A[0], 2 * A[1], 2 * A[2]}}
                     : k % 10 == 5 ? I::Sym{{A[0] * e, A[1], A[2] / e}}
                                   : random_metric();
    const I::Sym M = I::intersection(A, B);
    ASSERT_TRUE(I::is_metric(M));
    double tightest = HUGE_VAL;
    for (int i = 0; i < 3600; ++i) {
      const double x = std::cos(i * M_PI / 3600), y = std::sin(i * M_PI / 3600);
      const double m = I::squared_length(M, x, y),
                   larger = (std::max)(I::squared_length(A, x, y), I::squared_length(B, x, y));
      ASSERT_GE(m, larger * (1 - 1e-9)) << k << ": direction " << i;
      // In the basis that makes both diagonal M takes the larger entries, so M <= A + B.
      ASSERT_LE(m, (I::squared_length(A, x, y) + I::squared_length(B, x, y)) * (1 + 1e-9)) << k << ": direction " << i;
      tightest = (std::min)(tightest, m / larger);
    }
    EXPECT_LT(tightest, 1 + 1e-4) << k; // touches the larger of the two somewhere (A + B does not)
  }
}

// Seeded, the mesh keeps every bound and its duality with fewer triangles than refinement
// from the input vertices alone; seeding stops at the budget, and needs a size bound.
TEST(Mesher, FrontalSeedsKeepTheBoundsWithFewerTriangles) {
  const Field field{[](double, double y) {
    const double hy = 0.1 + 0.3 * std::abs(y - 0.5);
    return std::array<double, 3>{{1 / 0.09, 0, 1 / (hy * hy)}};
  }};
  const double R = 0.58;
  Mesher plain(unit_square(), Traits(field), Criteria(20, R));
  plain.refine_mesh();
  Mesher seeded(unit_square(), Traits(field), Criteria(20, R));
  const std::size_t n = seeded.seed_frontally();
  EXPECT_EQ(n, seeded.report().seeds);
  EXPECT_GT(n, 20u);
  seeded.refine_mesh();
  EXPECT_FALSE(seeded.report().budget_exhausted);
  const Mesh m = seeded.mesh();
  expect_valid_triangulation(m, unit_square(), FT(1));
  expect_quality(m, seeded, field, 20, R);
  expect_dual_of_the_true_diagram(seeded, m);
  EXPECT_LT(m.triangles.size(), 0.85 * plain.mesh().triangles.size())
      << m.triangles.size() << " triangles seeded, " << plain.mesh().triangles.size() << " not";

  Mesher budget(unit_square(), Traits(field), Criteria(20, R), 12);
  EXPECT_EQ(budget.seed_frontally(), 8u);
  budget.refine_mesh();
  EXPECT_TRUE(budget.report().budget_exhausted);
  EXPECT_EQ(budget.report().sites, 12u);
  Mesher no_size(unit_square(), Traits(field), Criteria(20, 0));
  EXPECT_EQ(no_size.seed_frontally(), 0u);
}


// hypshock of metrics.md (delta 0.6) with sizes h and h/|g|: its long axis turns by 50 degrees
// within one element near the tip of the shock curve 2x = sin 5y.
Field shock(double h) {
  return Field{[h](double x, double y) {
    const double s = (1 - std::pow(std::tanh((2 * x - std::sin(5 * y)) / 0.6), 2)) / 0.6;
    const double gx = 2 * s + 3 * x * x + y * y, gy = -5 * s * std::cos(5 * y) + 2 * x * y;
    const double f = (1 - 1 / (gx * gx + gy * gy)) / (h * h);
    return std::array<double, 3>{{1 / (h * h) + f * gx * gx, f * gx * gy, 1 / (h * h) + f * gy * gy}};
  }};
}

// With a size bound R, a site's metric in the diagram is the intersection of M with M turned as
// the field turns at the two points look_ahead R unit lengths away along M's long axis: it holds
// no more than the three unit balls' common part and touches it, and a normalised traits class
// gives a multiple of it. Where M does not turn along that axis (a constant field, one that
// varies across the axis only, one whose sizes change along it), without a size bound or with
// no look-ahead, it is M's own.
TEST(RefinementTraits, LookAheadFollowsMTurnedAlongItsLongAxisAtMostTwiceAsFine) {
  const Field turning = shock(0.1);
  const Traits plain(turning, false), normalised(turning);
  const Point p(FT(1, 2), FT(5, 16)); // near the tip of the shock
  const Metric M = turning(p);
  const double R = 0.58;
  const Metric D = plain.diagram_metric(p, M, R);
  // Computed here from the eigenvectors: the long axis (smaller eigenvalue) of M, the two
  // points, and M turned by the angle between the eigenvectors of the larger eigenvalues.
  auto axis = [](const Metric& A, bool larger) {
    const double a = CGAL::to_double(A.m11()), b = CGAL::to_double(A.m12()), c = CGAL::to_double(A.m22());
    const double l = (a + c) / 2 + (larger ? 1 : -1) * std::sqrt((a - c) * (a - c) / 4 + b * b);
    const double ux = b, uy = l - a, n = std::hypot(ux, uy);
    return std::array<double, 3>{{ux / n, uy / n, l}};
  };
  const auto u = axis(M, false);
  const double reach = 0.8 * R / std::sqrt(u[2]);
  std::vector<std::array<double, 3>> bound{{{CGAL::to_double(M.m11()), CGAL::to_double(M.m12()), CGAL::to_double(M.m22())}}};
  for (double side : {-1.0, 1.0}) {
    const Metric B = turning(Point(0.5 + side * reach * u[0], 0.3125 + side * reach * u[1]));
    const auto a = axis(M, true), b = axis(B, true);
    const double t = std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]), c = std::cos(t), s = std::sin(t);
    const double m[2][2] = {{bound[0][0], bound[0][1]}, {bound[0][1], bound[0][2]}}, q[2][2] = {{c, -s}, {s, c}};
    double r[2][2] = {{0, 0}, {0, 0}}; // Q M Q^T
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k)
          for (int l = 0; l < 2; ++l) r[i][j] += q[i][k] * m[k][l] * q[j][l];
    bound.push_back({{r[0][0], r[0][1], r[1][1]}});
  }
  // The intersection of the three, brought back towards M until it is at most twice as fine
  // as M: D lies between M and 4 M (as quadratic forms), reaches 4 M in one direction, and
  // that is where the turned metrics exceed M most. The rounding of diagram_metric() (20
  // significant bits per entry) bounds how far the metrics compared here may differ in a
  // direction: relative 1e-4 for these aspect ratios.
  auto length = [](const std::array<double, 3>& A, double x, double y) { return A[0] * x * x + 2 * A[1] * x * y + A[2] * y * y; };
  const std::array<double, 3> d_entries{{CGAL::to_double(D.m11()), CGAL::to_double(D.m12()), CGAL::to_double(D.m22())}};
  double widest = 0, widest_turned = 0;
  int at = 0, at_turned = 0;
  for (int i = 0; i < 720; ++i) {
    const double x = std::cos(i * M_PI / 720), y = std::sin(i * M_PI / 720);
    const double d = length(d_entries, x, y), m = length(bound[0], x, y);
    const double larger = (std::max)({m, length(bound[1], x, y), length(bound[2], x, y)});
    ASSERT_GE(d, m * (1 - 1e-4)) << "direction " << i;
    ASSERT_LE(d, 4 * m * (1 + 1e-4)) << "direction " << i;
    if (d / m > widest) widest = d / m, at = i;
    if (larger / m > widest_turned) widest_turned = larger / m, at_turned = i;
  }
  EXPECT_GT(widest_turned, 4.5) << "the premise: M turns along its long axis here, far";
  EXPECT_GT(widest, 4 * (1 - 1e-3));
  EXPECT_LE((std::min)(std::abs(at - at_turned), 720 - std::abs(at - at_turned)), 40); // (10 degrees)
  const Metric Dn = normalised.diagram_metric(p, M, R);
  const double scale = CGAL::to_double(Dn.m11()) / CGAL::to_double(D.m11());
  EXPECT_NEAR(CGAL::to_double(Dn.m12()), scale * CGAL::to_double(D.m12()), 1e-5 * std::abs(CGAL::to_double(Dn.m11())));
  EXPECT_NEAR(CGAL::to_double(Dn.m22()), scale * CGAL::to_double(D.m22()), 1e-5 * CGAL::to_double(Dn.m22()));

  auto same = [](const Metric& A, const Metric& B) {
    return A.m11() == B.m11() && A.m12() == B.m12() && A.m22() == B.m22();
  };
  const Field across{[](double, double y) { // long axis x, sizes varying with y only
    const double hy = 0.001 + 0.2 * std::abs(y - 0.5);
    return std::array<double, 3>{{100, 0, 1 / (hy * hy)}};
  }};
  const Field along{[](double x, double) { // long axis x, its size varying along it
    const double hx = 0.1 + 0.5 * x;
    return std::array<double, 3>{{1 / (hx * hx), 0, 1e4}};
  }};
  for (const Field& f : {constant(2575, -4286.8, 7525), across, along}) {
    const Traits t(f);
    EXPECT_TRUE(same(t.diagram_metric(p, f(p), R), t.diagram_metric(f(p))));
  }
  EXPECT_TRUE(same(normalised.diagram_metric(p, M, 0), normalised.diagram_metric(M)));
  EXPECT_TRUE(same(Traits(turning, true, 0).diagram_metric(p, M, R), normalised.diagram_metric(M)));
}

// On a field that turns within an element (hypshock around the tip of its shock curve), the
// look-ahead keeps every bound and the duality with far fewer triangles than sites measuring
// with M alone (Section 9).
TEST(Mesher, LookAheadKeepsTheBoundsWithFewerTriangles) {
  const Field field = shock(0.1);
  const Pslg tip = polygon({Point(FT(2, 5), FT(1, 5)), Point(FT(3, 5), FT(1, 5)), Point(FT(3, 5), FT(2, 5)),
                            Point(FT(2, 5), FT(2, 5))});
  const double R = 0.58;
  std::size_t triangles[2];
  for (int ahead = 0; ahead < 2; ++ahead) {
    Mesher mesher(tip, Traits(field, true, ahead ? 0.8 : 0), Criteria(20, R));
    mesher.seed_frontally();
    mesher.refine_mesh();
    EXPECT_FALSE(mesher.report().budget_exhausted || mesher.report().unresolved);
    const Mesh m = mesher.mesh();
    triangles[ahead] = m.triangles.size();
    if (!ahead) continue;
    expect_valid_triangulation(m, tip, FT(1, 25));
    expect_quality(m, mesher, field, 20, R);
    expect_dual_of_the_true_diagram(mesher, m);
  }
  EXPECT_LT(triangles[1], 0.85 * triangles[0]) << triangles[1] << " triangles looking ahead, " << triangles[0] << " not";
}

TEST(Mesher, FreeFunctionGivesTheMesherSMesh) {
  const Field field = constant(1, 0, 1);
  Mesher mesher(unit_square(), Traits(field), Criteria(20, 0.3));
  mesher.refine_mesh();
  Mesher::Report report;
  const Mesh m = CGAL::refine_anisotropic_mesh_2(unit_square(), field, Criteria(20, 0.3), 0, &report);
  EXPECT_EQ(m.triangles, mesher.mesh().triangles);
  EXPECT_EQ(m.vertices, mesher.mesh().vertices);
  EXPECT_EQ(report.sites, mesher.report().sites);
}

TEST(Mesher, BudgetStopsRefinementAndSaysSo) {
  Mesher mesher(unit_square(), Traits(constant(1, 0, 1)), Criteria(20, 0.02), 40);
  std::size_t steps = 0;
  while (mesher.step_by_step_refine_mesh()) ++steps;
  EXPECT_TRUE(mesher.is_refinement_done());
  EXPECT_TRUE(mesher.report().budget_exhausted);
  EXPECT_EQ(mesher.diagram().sites().size(), 40u);
  EXPECT_EQ(steps, 36u); // one site per step
  EXPECT_FALSE(mesher.step_by_step_refine_mesh());
}

TEST(Mesher, SmallInputAngleTerminatesAndIsReported) {
  // A right triangle with an angle of atan(0.2) = 11.3 degrees at the origin.
  const Field field = constant(1, 0, 1);
  Mesher mesher(polygon({Point(0, 0), Point(1, 0), Point(1, FT(1, 5))}), Traits(field), Criteria(20, 0), 3000);
  mesher.refine_mesh();
  EXPECT_FALSE(mesher.report().budget_exhausted);
  ASSERT_FALSE(mesher.report().input_angle_warnings.empty());
  EXPECT_EQ(mesher.report().input_angle_warnings[0].vertex, 0u);
  EXPECT_NEAR(mesher.report().input_angle_warnings[0].degrees, 11.31, 0.01);
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, mesher.pslg(), FT(1, 10));
  expect_quality(m, mesher, field, 20, 0);
  EXPECT_FALSE(mesher.report().forced_triangles.empty());
}

// Input angles that are small only in the metric: 16 and 25 degrees in M at the 45-degree
// corners of this triangle, M being `avmesh --metric const:0.3,0.1,30` (size 0.3 along 30
// degrees, 0.1 across). Split points moved into the encroaching cell put each segment's
// split at the angle's cosine times the other's distance to the vertex, and the two segments
// split each other towards it without end (the budget was reached at 400 sites, every one a
// split); kept on the shells, they stop.
TEST(Mesher, SmallMetricInputAngleKeepsSplitsOnShellsAndTerminates) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), i1 = 1 / 0.09, i2 = 1 / 0.01;
  const Field field = constant(c * c * i1 + s * s * i2, s * c * (i1 - i2), s * s * i1 + c * c * i2);
  Mesher mesher(polygon({Point(0, 0), Point(1, 0), Point(0, 1)}), Traits(field), Criteria(20, 0), 400);
  mesher.refine_mesh();
  EXPECT_FALSE(mesher.report().budget_exhausted);
  EXPECT_FALSE(mesher.report().unresolved);
  ASSERT_EQ(mesher.report().input_angle_warnings.size(), 2u);
  for (const auto& w : mesher.report().input_angle_warnings) {
    EXPECT_NE(w.vertex, 0u);
    EXPECT_LT(w.degrees, 30);
  }
  EXPECT_GT(mesher.report().splits_on_small_angle_shells, 0u);
  EXPECT_LT(mesher.report().sites, 40u);
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, mesher.pslg(), FT(1, 2));
  expect_quality(m, mesher, field, 20, 0);
}

TEST(Mesher, GammaAndInputAngleBoundFollowTheorem11) {
  Mesher mesher(unit_square(), Traits(constant(1, 0, 1)), Criteria(10, 0));
  EXPECT_NEAR(mesher.report().gamma, 1.0629, 1e-4);
  EXPECT_NEAR(mesher.report().input_angle_bound_degrees,
              2 * std::asin(1.0629 * 1.0629 / 2) * 180 / M_PI, 0.02);
  EXPECT_THROW(Criteria(21, 0), CGAL::Anisotropic_Voronoi_2::Error);
  EXPECT_THROW(Criteria(20, -1), CGAL::Anisotropic_Voronoi_2::Error);
}

// Is_encroached_2 against exact sampling of the segment: at 257 rational points p of ab,
// d_w(p)^2 < min(d_a(p)^2, d_b(p)^2) in Gmpq. A sample that is nearer to w proves
// encroachment; where no sample is, the predicate may only say yes if the sampled margin is
// tiny (the dip lies between samples). Random sites and metrics decide in the interval filter;
// the two tangent cases (w's circle touches the diametral circle of ab at its midpoint, or
// misses it by 2^-40) make it fail, and the exact path must give "no" and "yes".
TEST(RefinementTraits, EncroachmentAgreesWithExactSampling) {
  typedef Traits::Site_2 Site;
  const Traits::Is_encroached_2 encroaches = Traits(constant(1, 0, 1)).is_encroached_2_object();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  auto random_site = [&] {
    const double l1 = 1 + 9 * U(rng), l2 = 1 + 9 * U(rng), t = M_PI * U(rng);
    const double c = std::cos(t), n = std::sin(t);
    return Site(Point(U(rng), U(rng)), Metric::from_doubles(l1 * c * c + l2 * n * n, (l1 - l2) * c * n, l1 * n * n + l2 * c * c));
  };
  int yes = 0, no = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Site a = random_site(), b = random_site(), w = random_site();
    bool sampled = false;
    double margin = 1e300; // min over samples of d_w^2 - min(d_a^2, d_b^2), relative
    for (int k = 0; k <= 256; ++k) {
      const FT t(k, 256);
      const Point p(a.point.x() + t * (b.point.x() - a.point.x()), a.point.y() + t * (b.point.y() - a.point.y()));
      const FT dw = w.metric.squared_distance(p, w.point),
               dn = (CGAL::min)(a.metric.squared_distance(p, a.point), b.metric.squared_distance(p, b.point));
      sampled = sampled || dw < dn;
      margin = (std::min)(margin, CGAL::to_double(dw - dn) / (1e-12 + CGAL::to_double(dn)));
    }
    const bool predicate = encroaches(w, a, b);
    if (sampled) {
      EXPECT_TRUE(predicate) << "trial " << trial;
    } else if (predicate) {
      EXPECT_LT(margin, 1e-2) << "trial " << trial;
    }
    (predicate ? yes : no) += 1;
  }
  EXPECT_GT(yes, 30);
  EXPECT_GT(no, 30);
  const Metric I(1, 0, 1);
  const Site a(Point(0, 0), I), b(Point(2, 0), I);
  EXPECT_FALSE(encroaches(Site(Point(1, 1), I), a, b)); // touches at (1, 0): not strictly nearer
  EXPECT_TRUE(encroaches(Site(Point(1, 1 - std::ldexp(1.0, -40)), I), a, b));
  EXPECT_FALSE(encroaches(Site(Point(1, 1 + std::ldexp(1.0, -40)), I), a, b));
}

// The mesher's floating-point pre-filter never rules out an encroachment that Is_encroached_2
// finds, on sites near random segments (offsets up to twice the length, metrics with
// eigenvalues from 1 to 10^4, at scales from 2^-30 to 1 and offsets from the origin up to
// 2^20), and it rules out most of the far ones. A bound without the eigenvalues (or with the
// wrong one) misses encroachments here.
TEST(RefinementTraits, EncroachmentPrefilterKeepsEveryEncroachment) {
  namespace I = CGAL::Anisotropic_Voronoi_2::internal;
  typedef Traits::Site_2 Site;
  const Traits::Is_encroached_2 encroaches = Traits(constant(1, 0, 1)).is_encroached_2_object();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(0, 1);
  auto metric = [&] {
    const double l1 = std::pow(10, 4 * U(rng)), l2 = std::pow(10, 4 * U(rng)), t = M_PI * U(rng);
    const double c = std::cos(t), n = std::sin(t);
    return Metric::from_doubles(l1 * c * c + l2 * n * n, (l1 - l2) * c * n, l1 * n * n + l2 * c * c);
  };
  int encroaching = 0, ruled_out = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = std::ldexp(1.0, -static_cast<int>(30 * U(rng))), origin = std::ldexp(U(rng), 20 * (trial % 2));
    auto at = [&](double x, double y) { return Point(origin + scale * x, origin + scale * y); };
    const double ax = U(rng), ay = U(rng), bx = U(rng), by = U(rng), t = U(rng), r = 2 * U(rng), phi = 2 * M_PI * U(rng);
    const double len = std::hypot(bx - ax, by - ay);
    const Site a(at(ax, ay), metric()), b(at(bx, by), metric()),
        w(at(ax + t * (bx - ax) + r * len * std::cos(phi), ay + t * (by - ay) + r * len * std::sin(phi)), metric());
    if (w.point == a.point || w.point == b.point || a.point == b.point) continue;
    const bool exact = encroaches(w, a, b);
    const bool may = I::may_encroach(I::site_reach(w), I::site_reach(a), I::site_reach(b));
    if (exact) {
      ++encroaching;
      EXPECT_TRUE(may) << "trial " << trial;
    }
    ruled_out += !may;
  }
  EXPECT_GT(encroaching, 300);
  EXPECT_GT(ruled_out, 300);
}

// Section 9's split point in the encroaching cell, against exact sampling of the subsegment:
// the parameter returned is the midpoint when that lies in {d_c < d_a, d_c < d_b}; otherwise it
// lies in that set and no sampled parameter of the set is nearer the midpoint by more than the
// sampling step and the documented margin (1/4096 of the subsegment).
TEST(RefinementTraits, SplitPointInTheEncroachingCellIsNearestTheMidpoint) {
  typedef Traits::Site_2 Site;
  const Traits traits(constant(1, 0, 1));
  const auto in_cells = traits.construct_split_parameter_in_cells_2_object();
  const auto midpoint = traits.construct_split_parameter_2_object();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  auto random_metric = [&] {
    const double l1 = 1 + 30 * U(rng), l2 = 1 + 30 * U(rng), t = M_PI * U(rng);
    const double c = std::cos(t), n = std::sin(t);
    return Metric::from_doubles(l1 * c * c + l2 * n * n, (l1 - l2) * c * n, l1 * n * n + l2 * c * c);
  };
  auto d2 = [](const Site& s, const Point& z) { // (z - s)^T M (z - s), written out
    const FT dx = z.x() - s.point.x(), dy = z.y() - s.point.y();
    return s.metric.m11() * dx * dx + 2 * s.metric.m12() * dx * dy + s.metric.m22() * dy * dy;
  };
  const Point A(0, 0), B(1, 0);
  const FT ta(1, 4), tb(3, 4); // a subsegment of AB
  const int N = 1024;
  int kept = 0, moved = 0, empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Site a(Point(ta, 0), random_metric()), b(Point(tb, 0), random_metric());
    const Site c(Point(FT(0.2 + 0.6 * U(rng)), FT(0.2 * U(rng) - 0.1)), random_metric());
    auto point_at = [&](const FT& t) { return Point(t, 0); };
    auto inside = [&](const FT& t) {
      const Point z = point_at(t);
      return ta < t && t < tb && d2(c, z) < d2(a, z) && d2(c, z) < d2(b, z);
    };
    const FT t0 = midpoint(a, b, ta, tb);
    const boost::optional<FT> r = in_cells({&c}, a, b, A, B, ta, tb, t0);
    double nearest = HUGE_VAL; // over the samples in the set, the distance to t0
    for (int k = 1; k < N; ++k) {
      const FT t = ta + (tb - ta) * FT(k, N);
      if (inside(t)) nearest = (std::min)(nearest, std::abs(CGAL::to_double(t - t0)));
    }
    if (r) {
      EXPECT_TRUE(inside(*r)) << "trial " << trial;
    }
    if (inside(t0)) {
      ++kept;
      EXPECT_TRUE(r && *r == t0) << "trial " << trial;
    } else if (nearest < HUGE_VAL) {
      ++moved;
      ASSERT_TRUE(bool(r)) << "trial " << trial;
      EXPECT_LE(std::abs(CGAL::to_double(*r - t0)), nearest + 0.5 / N + 0.5 / 4096) << "trial " << trial;
    } else {
      ++empty;
    }
  }
  EXPECT_GT(kept, 10);
  EXPECT_GT(moved, 10);
  EXPECT_GT(empty, 10);
}

// Sites met while meshing ugawg_cube_cylinder_z0 under polar2 at R = 0.58: a and b lie on y = 0
// with nearly equal (normalised) metrics, so their bisector is nearly the vertical line x = 0.5004,
// and a backend's box around the Voronoi vertex of a, b, c on it is narrow in x only. The box's
// centre then lay in d's cell: the violator could be treated neither at its rounded centre nor
// at that centre itself, and refinement ended unresolved. Approximate_voronoi_vertex_2 must give
// a point of the box that rounds into the closure of the cells of a, b, c (checked exactly).
TEST(RefinementTraits, VoronoiVertexOnANearlyVerticalArcIsFoundInItsBox) {
  typedef CGAL::Any_metric_field_2<K> Any;
  typedef CGAL::Anisotropic_refinement_traits_2<Any> Any_traits;
  const Any_traits traits(CGAL::Anisotropic_Voronoi_2::make_metric_field<K>("polar2"));
  std::vector<Any_traits::Site_2> sites;
  for (const Point& p : {Point(FT(1, 2), 0), Point(FT("1640959489509960367/3276800000000000000"), 0),
                         Point(FT(65505, 131072), FT(2025, 131072)), Point(FT(65591, 131072), FT(69, 4096))})
    sites.emplace_back(p, traits.diagram_metric(traits.size_metric(p)));
  Any_traits::Diagram d(Any_traits::Diagram::default_box(sites));
  // The zone insertion reaches the vertex through the curves that give it the wide box (the
  // local overlay through others, with a box 1e-4 wide).
  d.set_overlay(Any_traits::Diagram::Overlay::zone);
  for (const auto& s : sites) d.insert(s);
  bool found = false;
  for (auto v : d.voronoi_vertices()) {
    std::vector<std::size_t> o = d.owners_around(v);
    std::sort(o.begin(), o.end());
    if (o != std::vector<std::size_t>{0, 1, 2}) continue;
    found = true;
    const std::array<CGAL::Interval_nt<>, 2> box = d.backend().to_interval(v->point());
    EXPECT_GT(box[1].sup() - box[1].inf(), 1e-3) << "the premise: a box wide in y";
    const auto q = traits.approximate_voronoi_vertex_2_object()(box, sites[0], sites[1], sites[2]);
    EXPECT_TRUE(box[0].inf() <= q[0].inf() && q[0].sup() <= box[0].sup());
    EXPECT_TRUE(box[1].inf() <= q[1].inf() && q[1].sup() <= box[1].sup());
    const double scale = std::hypot(0.5 - q[0].inf(), q[1].inf());
    for (double s : {scale, 0.0}) {
      const Point p = traits.round_point_2_object()(q, s);
      const std::vector<std::size_t> at = d.locate(p);
      EXPECT_TRUE(std::includes(o.begin(), o.end(), at.begin(), at.end())) << "scale " << s;
    }
  }
  EXPECT_TRUE(found);
}

// Without the determinant normalisation a site whose metric dominates its neighbour's has an
// elliptic bisector. Here the input vertex c = (0.3, 0.3), measuring five times more finely than
// the square's corners, starts as an island in the cell of (0, 0): one closed arc, no Voronoi
// vertex, and the corners' dual (two right triangles) already meets 20 degrees. Only the wedge
// violators on that arc can bring c into the mesh, as Theorem 7 needs.
TEST(Mesher, IslandIsRefinedThroughItsUnwedgedArc) {
  const Field field{[](double x, double y) {
    const double k = 1 + 24 * std::exp(-((x - 0.3) * (x - 0.3) + (y - 0.3) * (y - 0.3)) / 0.01);
    return std::array<double, 3>{{k, 0, k}};
  }};
  Pslg X = unit_square();
  X.vertices.push_back(Point(FT(3, 10), FT(3, 10)));
  Mesher mesher(X, Traits(field, false), Criteria(20), 3000);
  {
    const auto& d = mesher.diagram();
    for (auto v : d.voronoi_vertices()) {
      const auto o = d.owners(v);
      EXPECT_FALSE(std::count(o.begin(), o.end(), 4)) << "c is not an island";
    }
    const auto unwedged = d.wedge_report().unwedged_arcs;
    ASSERT_FALSE(unwedged.empty());
    for (auto e : unwedged) EXPECT_EQ(d.owners(e), (std::vector<std::size_t>{0, 4}));
  }
  mesher.refine_mesh();
  const auto& report = mesher.report();
  EXPECT_FALSE(report.budget_exhausted);
  EXPECT_FALSE(report.unresolved);
  EXPECT_GT(report.arc_violators, 0u);
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, X, FT(1));
  expect_quality(m, mesher, field, 20, 0);
  std::set<std::size_t> used;
  for (const auto& t : m.triangles) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), m.vertices.size()) << "a site is not a vertex of any triangle";
  const auto& d = mesher.diagram();
  const auto w = d.wedge_report();
  for (auto e : w.unwedged_arcs)
    EXPECT_EQ(mesher.domain_side(d.backend().interior_point(e->curve())), CGAL::ON_UNBOUNDED_SIDE);
  for (auto v : w.unwedged_vertices) EXPECT_EQ(mesher.domain_side(v->point()), CGAL::ON_UNBOUNDED_SIDE);
}

// The exact area of Omega by an independent route: a constrained Delaunay triangulation of X
// whose faces are flooded from the infinite face and from the hole points without crossing
// constraints (Triangle's definition of the domain).
FT domain_area(const Pslg& X) {
  typedef CGAL::Triangulation_vertex_base_2<K> Vb;
  typedef CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<bool, K>> Fb;
  typedef CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>> Cdt;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> v;
  for (const Point& p : X.vertices) v.push_back(cdt.insert(p));
  for (const auto& s : X.segments) cdt.insert_constraint(v[s[0]], v[s[1]]);
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = true;
  auto flood = [&](Cdt::Face_handle start) {
    std::vector<Cdt::Face_handle> stack{start};
    while (!stack.empty()) {
      const Cdt::Face_handle f = stack.back();
      stack.pop_back();
      if (!f->info()) continue;
      f->info() = false;
      for (int i = 0; i < 3; ++i)
        if (!cdt.is_constrained({f, i})) stack.push_back(f->neighbor(i));
    }
  };
  flood(cdt.infinite_face());
  for (const Point& h : X.holes) flood(cdt.locate(h));
  FT area = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info()) area += cross(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) / 2;
  return area;
}

TEST(Mesher, RegionsInteriorSegmentsAndIsolatedVertices) {
  // The unit square cut by the segment x = 1/2, a region point on each side, a free vertex.
  Pslg X = polygon({Point(0, 0), Point(FT(1, 2), 0), Point(1, 0), Point(1, 1), Point(FT(1, 2), 1), Point(0, 1)});
  X.segments.push_back({{1, 4}});
  X.vertices.push_back(Point(FT(1, 4), FT(1, 2)));
  X.regions = {{Point(FT(1, 5), FT(1, 5)), 10, -1}, {Point(FT(4, 5), FT(4, 5)), 20, -1}};
  const Field field = constant(1, 0, 1);
  Mesher mesher(X, Traits(field), Criteria(20, 0.3));
  mesher.refine_mesh();
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, X, FT(1)); // includes: the interior segment is a union of edges
  expect_quality(m, mesher, field, 20, 0.3);
  ASSERT_EQ(m.triangle_attributes.size(), m.triangles.size());
  bool free_vertex_used = false;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    EXPECT_EQ(m.triangle_attributes[i], centroid(m, m.triangles[i]).x() < FT(1, 2) ? 10 : 20);
    for (std::size_t v : m.triangles[i]) free_vertex_used = free_vertex_used || v == 6;
  }
  EXPECT_TRUE(free_vertex_used);
}

TEST(Mesher, ConvexHullOfAPointSet) {
  Pslg X;
  X.vertices = {Point(0, 0), Point(3, 1), Point(2, 4), Point(-1, 3), Point(1, 2), Point(FT(1, 2), FT(1, 3))};
  X.convex_hull = true;
  const Field field = constant(1, 0, 1);
  Mesher mesher(X, Traits(field), Criteria(20, 0));
  mesher.refine_mesh();
  const Mesh m = mesher.mesh();
  std::vector<Point> hull;
  CGAL::convex_hull_2(X.vertices.begin(), X.vertices.end(), std::back_inserter(hull));
  FT area = 0;
  for (std::size_t i = 1; i + 1 < hull.size(); ++i) area += cross(hull[0], hull[i], hull[i + 1]) / 2;
  expect_valid_triangulation(m, X, area);
  expect_quality(m, mesher, field, 20, 0);
}

// The bundled domains (data/poly, from Triangle's and UGAWG's distributions) with the presets.
struct Bundled_case {
  const char* domain;
  const char* metric;
  double radius;
};

class BundledDomains : public ::testing::TestWithParam<Bundled_case> {};

TEST_P(BundledDomains, ValidMeshMeetingTheBounds) {
  typedef CGAL::Any_metric_field_2<K> Any;
  typedef CGAL::Anisotropic_mesher_2<CGAL::Anisotropic_refinement_traits_2<Any>> Any_mesher;
  const Bundled_case c = GetParam();
  const std::string file = std::string(AVD_TEST_DATA_DIR) + "/poly/" + c.domain;
  int first = 1;
  const Pslg X = CGAL::Anisotropic_Voronoi_2::IO::read_poly<K>(file, &first);
  CGAL::Anisotropic_Voronoi_2::validate_pslg(X, file, first);
  const Any field = CGAL::Anisotropic_Voronoi_2::make_metric_field<K>(c.metric);
  Any_mesher mesher(X, CGAL::Anisotropic_refinement_traits_2<Any>(field), Criteria(20, c.radius), 3000);
  mesher.refine_mesh();
  EXPECT_FALSE(mesher.report().budget_exhausted);
  EXPECT_FALSE(mesher.report().unresolved);
  // The violators each insertion brings are queued: the whole diagram is scanned only when
  // the queue runs dry (at the start, and to find that none is left).
  EXPECT_LE(mesher.report().scans, 3u) << mesher.report().sites << " sites";
  const Mesh m = mesher.mesh();
  expect_valid_triangulation(m, X, domain_area(X));
  std::set<std::array<std::size_t, 3>> forced;
  for (auto t : mesher.report().forced_triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    forced.insert(t);
  }
  const double sn = std::sin(20 * M_PI / 180);
  CGAL::Anisotropic_voronoi_traits_2<K>::Has_angle_below_2 below;
  for (auto t : m.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    if (forced.count(t)) continue;
    const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    for (const Point& p : {a, b, d, centroid(m, t)}) {
      EXPECT_FALSE(below(field(p), a, b, d, FT(sn * sn)));
      if (c.radius > 0) {
        EXPECT_LE(squared_circumradius(field(p), a, b, d), FT(c.radius) * FT(c.radius));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Mesher, BundledDomains, ::testing::Values(
  Bundled_case{"A.poly", "identity", 0},
  Bundled_case{"face.poly", "const:0.3,0.1,30", 0},
  // (input angles down to 4.1 degrees: with splits moved off the shells there, refinement
  // went past 3700 sites without end)
  Bundled_case{"la.poly", "identity", 0},
  Bundled_case{"double_hex3.poly", "identity", 0.1},
  Bundled_case{"ugawg_cube_cylinder_z0.poly", "polar2:h0=0.05", 0},
  Bundled_case{"unit_square.poly", "linear:h0=0.02,hx=0.3", 2}));

} // namespace
