// The conic backend against independent evidence: hand-computed crossings, tangencies and
// signs for its functors, and, for whole diagrams, the default algebraic backend and exact
// brute-force nearest-site sampling.
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/site_sets.h>

#include <gtest/gtest.h>

#include "brute_force.h"

#include <algorithm>
#include <random>
#include <string>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::FT FT;
typedef K::Point_2 Point;
namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef AV::Conic_backend<K> Backend;
typedef Backend::Point_2 CPoint;
typedef Backend::X_monotone_curve_2 Arc;
typedef Backend::Conic_coefficients Conic;
typedef CORE::Expr Expr;
typedef CGAL::Anisotropic_voronoi_diagram_2<K, CGAL::Anisotropic_Voronoi_2::Algebraic_segment_backend<K>> Algebraic_diagram;
typedef CGAL::Anisotropic_voronoi_diagram_2<K, Backend> Conic_diagram;
typedef Algebraic_diagram::Site_2 Site;
typedef Algebraic_diagram::Metric_2 Metric;

const Backend backend{};
const K::Iso_rectangle_2 box(Point(0, 0), Point(4, 4));

Expr sqrt_of(int v) { return CGAL::sqrt(Expr(v)); }
CPoint pt(const Expr& x, const Expr& y) { return CPoint(x, y); }

std::vector<Backend::Curve_or_point> clip(const Conic& c) {
  std::vector<Backend::Curve_or_point> r;
  backend.clip_to_box(c, box, std::back_inserter(r));
  return r;
}

std::vector<Arc> arcs(const Conic& c) {
  std::vector<Arc> r;
  for (const auto& x : clip(c)) {
    const Arc* a = boost::get<Arc>(&x);
    EXPECT_TRUE(a != nullptr) << "unexpected isolated point";
    if (a) r.push_back(*a);
  }
  return r;
}

bool strictly_inside(const CPoint& p) {
  return Expr(0) < p.x() && p.x() < Expr(4) && Expr(0) < p.y() && p.y() < Expr(4);
}

// The arcs of c, which must be exactly the expected (left, right) end pairs, each on c with
// an interior point strictly inside the box.
std::vector<Arc> expect_arcs(const Conic& c,
                             const std::vector<std::pair<CPoint, CPoint>>& expected) {
  const std::vector<Arc> a = arcs(c);
  EXPECT_EQ(a.size(), expected.size());
  std::vector<bool> used(a.size(), false);
  for (const auto& e : expected) {
    bool found = false;
    for (std::size_t i = 0; i < a.size() && !found; ++i)
      if (!used[i] && a[i].left() == e.first && a[i].right() == e.second) used[i] = found = true;
    EXPECT_TRUE(found) << "no arc from " << backend.to_double(e.first).first << ","
                       << backend.to_double(e.first).second << " to "
                       << backend.to_double(e.second).first << ","
                       << backend.to_double(e.second).second;
  }
  for (const Arc& x : a) {
    const CPoint p = backend.interior_point(x);
    EXPECT_EQ(backend.sign_at(c, x.left()), CGAL::ZERO);
    EXPECT_EQ(backend.sign_at(c, x.right()), CGAL::ZERO);
    EXPECT_EQ(backend.sign_at(c, p), CGAL::ZERO);
    EXPECT_TRUE(strictly_inside(p));
    if (x.is_vertical())
      EXPECT_TRUE(x.left().y() < p.y() && p.y() < x.right().y());
    else
      EXPECT_TRUE(x.left().x() < p.x() && p.x() < x.right().x());
  }
  return a;
}

const Arc& arc_above(const std::vector<Arc>& a, const Expr& y) {
  for (const Arc& x : a)
    if (y < backend.interior_point(x).y()) return x;
  throw std::logic_error("no arc above");
}

TEST(ConicBackend, Name) { EXPECT_EQ(std::string(Backend::name()), "conic"); }

TEST(ConicBackend, BoxSides) {
  const auto s = backend.box_sides(box);
  ASSERT_EQ(s.size(), 4u);
  const CPoint ll = backend.point(0, 0), lr = backend.point(4, 0), ur = backend.point(4, 4),
               ul = backend.point(0, 4);
  EXPECT_TRUE(s[0].first.left() == ll && s[0].first.right() == lr);
  EXPECT_EQ(s[0].second, CGAL::ON_POSITIVE_SIDE); // the box is above the bottom side
  EXPECT_TRUE(s[1].first.left() == ul && s[1].first.right() == ur);
  EXPECT_EQ(s[1].second, CGAL::ON_NEGATIVE_SIDE);
  EXPECT_TRUE(s[2].first.is_vertical() && s[2].first.left() == ll && s[2].first.right() == ul);
  EXPECT_EQ(s[2].second, CGAL::ON_NEGATIVE_SIDE); // the box is right of the left side
  EXPECT_TRUE(s[3].first.is_vertical() && s[3].first.left() == lr && s[3].first.right() == ur);
  EXPECT_EQ(s[3].second, CGAL::ON_POSITIVE_SIDE);
}

TEST(ConicBackend, ClipCircle) {
  // (x-2)^2 + (y-2)^2 = 1: split at its vertical tangents (1,2) and (3,2).
  const Conic c = {1, 0, 1, -4, -4, 7};
  const std::vector<Arc> a = expect_arcs(c, {{pt(1, 2), pt(3, 2)}, {pt(1, 2), pt(3, 2)}});
  EXPECT_TRUE(backend.interior_point(a[0]).y() < Expr(2) ||
              backend.interior_point(a[1]).y() < Expr(2)); // one above, one below
  EXPECT_TRUE(Expr(2) < backend.interior_point(a[0]).y() ||
              Expr(2) < backend.interior_point(a[1]).y());
  // (x-2)^2 + (y-2)^2 = 4 touches the four sides, where it is split.
  expect_arcs({1, 0, 1, -4, -4, 4}, {{pt(0, 2), pt(2, 4)},
                                     {pt(2, 4), pt(4, 2)},
                                     {pt(0, 2), pt(2, 0)},
                                     {pt(2, 0), pt(4, 2)}});
  // x^2 + y^2 = 5 crosses the box sides at irrational points.
  expect_arcs({1, 0, 1, 0, 0, -5}, {{pt(0, sqrt_of(5)), pt(sqrt_of(5), 0)}});
}

TEST(ConicBackend, ClipEllipseTangentToSides) {
  // (x-2)^2/4 + (y-2)^2 = 1 touches the left and right sides.
  expect_arcs({FT(1, 4), 0, 1, -1, -4, 4}, {{pt(0, 2), pt(4, 2)}, {pt(0, 2), pt(4, 2)}});
  // X^2 + XY + Y^2 = 3 (X = x-2, Y = y-2) is inscribed in the box: vertical tangents at (0,3)
  // and (4,1) on the sides, horizontal ones at (1,4) and (3,0), where the arcs are split.
  expect_arcs({1, 1, 1, -6, -6, 9}, {{pt(0, 3), pt(1, 4)},
                                     {pt(1, 4), pt(4, 1)},
                                     {pt(0, 3), pt(3, 0)},
                                     {pt(3, 0), pt(4, 1)}});
}

TEST(ConicBackend, ClipHyperbolas) {
  // (x-2)(y-2) = 1/2: no y^2 term, a vertical asymptote x = 2 inside the box.
  expect_arcs({0, 1, 0, -2, -2, FT(7, 2)},
              {{pt(0, Expr(7) / 4), pt(Expr(7) / 4, 0)},
               {pt(Expr(9) / 4, 4), pt(4, Expr(9) / 4)}});
  // (x-2)^2 - (y-2)^2 = 1: vertical tangents (1,2), (3,2); x = 0, 4 at y = 2 -/+ sqrt 3.
  const Expr r3 = sqrt_of(3);
  expect_arcs({1, 0, -1, -4, 4, -1}, {{pt(0, 2 - r3), pt(1, 2)},
                                      {pt(0, 2 + r3), pt(1, 2)},
                                      {pt(3, 2), pt(4, 2 - r3)},
                                      {pt(3, 2), pt(4, 2 + r3)}});
}

// X^2 + XY - Y^2 = 1 (X = x-2, Y = y-2), a rotated hyperbola: CGAL 5.5's own branch test is
// wrong for it (see Conic_backend::Arc_2). Vertical tangents at X = +/-2/sqrt5, Y = X/2.
TEST(ConicBackend, ClipRotatedHyperbola) {
  const Conic c = {1, 1, -1, -6, 2, 3};
  const Expr r5 = sqrt_of(5), r6 = sqrt_of(6);
  const CPoint tr = pt(2 + 2 / r5, 2 + 1 / r5), tl = pt(2 - 2 / r5, 2 - 1 / r5);
  const std::vector<Arc> a = expect_arcs(
      c, {{tr, pt(1 + r6, 4)}, {tr, pt(4, 1)}, {pt(0, 3), tl}, {pt(3 - r6, 0), tl}});
  // Each arc holds its own points, and none of the points of the other branch.
  for (const Arc& x : a) {
    const bool right = tr == x.left();
    for (int i = 1; i < 8; ++i) {
      const Expr xi = x.left().x() + (x.right().x() - x.left().x()) * i / 8;
      const CPoint p(x.point_at_x(CPoint(xi, Expr(0))));
      EXPECT_EQ(backend.sign_at(c, p), CGAL::ZERO);
      EXPECT_TRUE(x.contains_point(p));
    }
    for (const Arc& y : a)
      if ((tr == y.left()) != right) {
        EXPECT_FALSE(x.contains_point(y.left()));
        EXPECT_FALSE(x.contains_point(y.right()));
        EXPECT_FALSE(x.contains_point(backend.interior_point(y)));
      }
  }
}

TEST(ConicBackend, ClipParabolas) {
  // y = (x-2)^2 touches the bottom side at (2,0); x = (y-2)^2 has its vertical tangent on
  // the left side.
  expect_arcs({1, 0, 0, -4, -1, 4}, {{pt(0, 4), pt(2, 0)}, {pt(2, 0), pt(4, 4)}});
  expect_arcs({0, 0, 1, -1, -4, 4}, {{pt(0, 2), pt(4, 0)}, {pt(0, 2), pt(4, 4)}});
}

TEST(ConicBackend, ClipLines) {
  expect_arcs({0, 0, 0, 1, 1, -3}, {{pt(0, 3), pt(3, 0)}});
  expect_arcs({0, 0, 0, 0, 2, -2}, {{pt(0, 1), pt(4, 1)}});
  const std::vector<Arc> v = expect_arcs({0, 0, 0, 1, 0, -1}, {{pt(1, 0), pt(1, 4)}});
  EXPECT_TRUE(backend.is_vertical(v[0]));
  EXPECT_TRUE(clip({0, 0, 0, 1, 0, 0}).empty());  // the left side
  EXPECT_TRUE(clip({0, 0, 0, 0, 1, -4}).empty()); // the top side
  EXPECT_TRUE(clip({0, 0, 0, 1, 1, 0}).empty());  // touches the corner (0,0) only
  EXPECT_TRUE(clip({0, 0, 0, 1, 0, -5}).empty()); // misses the box
  expect_arcs({0, 0, 0, 1, 1, -4}, {{pt(0, 4), pt(4, 0)}}); // corner to corner
}

TEST(ConicBackend, ClipLinePairs) {
  // (x-1)^2 = 2 (y-1)^2: two lines with irrational slopes, split where they cross.
  const Expr h = 1 / sqrt_of(2);
  expect_arcs({1, 0, -2, -2, 4, -1}, {{pt(0, 1 - h), pt(1, 1)},
                                      {pt(1, 1), pt(4, 1 + 3 * h)},
                                      {pt(0, 1 + h), pt(1, 1)},
                                      {pt(1, 1), pt(1 + sqrt_of(2), 0)}});
  // (x-1)(y-2) = 0: a vertical and a horizontal line.
  expect_arcs({0, 1, 0, -2, -1, 2}, {{pt(1, 0), pt(1, 2)},
                                     {pt(1, 2), pt(1, 4)},
                                     {pt(0, 2), pt(1, 2)},
                                     {pt(1, 2), pt(4, 2)}});
  // (x+y)^2 = 2: parallel lines x + y = +/-sqrt 2, one of them in the box.
  expect_arcs({1, 2, 1, 0, 0, -2}, {{pt(0, sqrt_of(2)), pt(sqrt_of(2), 0)}});
  // x^2 = 2: parallel vertical lines at irrational abscissae.
  const std::vector<Arc> v = expect_arcs({1, 0, 0, 0, 0, -2}, {{pt(sqrt_of(2), 0),
                                                                pt(sqrt_of(2), 4)}});
  EXPECT_TRUE(backend.is_vertical(v[0]));
  // (x-y)^2 = 0: a double line, the diagonal.
  expect_arcs({1, -2, 1, 0, 0, 0}, {{pt(0, 0), pt(4, 4)}});
}

TEST(ConicBackend, ClipPointsAndEmptyConics) {
  const auto p = clip({1, 0, 1, -2, -2, 2}); // (x-1)^2 + (y-1)^2 = 0
  ASSERT_EQ(p.size(), 1u);
  ASSERT_TRUE(boost::get<CPoint>(&p[0]) != nullptr);
  EXPECT_TRUE(boost::get<CPoint>(p[0]) == pt(1, 1));
  EXPECT_TRUE(clip({1, 0, 1, -10, 0, 25}).empty()); // the point (5,0), outside
  EXPECT_TRUE(clip({1, 0, 1, 0, 0, 1}).empty());    // x^2 + y^2 = -1
  EXPECT_THROW(clip({0, 0, 0, 0, 0, 0}), AV::Backend_error);
}

TEST(ConicBackend, SignAt) {
  const Conic circle = {1, 0, 1, -4, -4, 7};
  EXPECT_EQ(backend.sign_at(circle, backend.point(2, 3)), CGAL::ZERO);
  EXPECT_EQ(backend.sign_at(circle, backend.point(2, 2)), CGAL::NEGATIVE);
  EXPECT_EQ(backend.sign_at(circle, backend.point(0, 0)), CGAL::POSITIVE);
  // (5/2, 2 + sqrt(3)/2) is on the circle, and 0.866 < sqrt(3)/2 < 0.867.
  EXPECT_EQ(backend.sign_at(circle, backend.point(FT(5, 2), FT(2) + FT(866, 1000))),
            CGAL::NEGATIVE);
  EXPECT_EQ(backend.sign_at(circle, backend.point(FT(5, 2), FT(2) + FT(867, 1000))),
            CGAL::POSITIVE);
  // At (0, sqrt 5) the value of x^2 + y^2 - 5 - e is -e exactly, however small e is.
  const CPoint p = pt(0, sqrt_of(5));
  const FT e(1, 1000000000);
  EXPECT_EQ(backend.sign_at({1, 0, 1, 0, 0, -5}, p), CGAL::ZERO);
  EXPECT_EQ(backend.sign_at({1, 0, 1, 0, 0, FT(-5) - e * e * e}, p), CGAL::NEGATIVE);
  EXPECT_EQ(backend.sign_at({1, 0, 1, 0, 0, FT(-5) + e * e * e}, p), CGAL::POSITIVE);
  EXPECT_EQ(backend.sign_at({1, 1, -1, -6, 2, 3}, pt(2 + 2 / sqrt_of(5), 2 + 1 / sqrt_of(5))),
            CGAL::ZERO);
  EXPECT_EQ(backend.to_double(backend.point(FT(1, 4), -3)), std::make_pair(0.25, -3.0));
}

// The integer entry points of a backend against its rational ones, on a multiple of the
// conic's integers (not primitive): the same pieces, compared exactly, and the same signs.
template <class B>
void expect_integer_entry_points_agree() {
  const B b{};
  const auto equal = b.arr_traits().equal_2_object();
  const std::vector<Conic> conics = {
      {1, 0, 1, -4, -4, 7}, {1, 1, -1, -6, 2, 3}, {1, 0, -1, 0, 0, 0}, {0, 0, 0, 1, -2, 1},
      {1, 0, 0, -4, -1, 4}, {1, 0, 1, -2, -2, 2},
      {FT(1, 3), FT(2, 7), FT(5, 2), FT(-3, 4), FT(-9, 5), FT(1, 10)}};
  std::mt19937 rng(4);
  for (const Conic& c : conics) {
    AV::internal::Integer_conic_coefficients z = AV::internal::primitive_integer_coefficients(c);
    const CGAL::Gmpz k(long(rng() % 6 + 2));
    for (CGAL::Gmpz& x : z) x = x * k;
    std::vector<typename B::Curve_or_point> p, q;
    b.clip_to_box(c, box, std::back_inserter(p));
    b.clip_integer_conic_to_box(z, box, std::back_inserter(q));
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto *cp = boost::get<typename B::X_monotone_curve_2>(&p[i]),
                 *cq = boost::get<typename B::X_monotone_curve_2>(&q[i]);
      ASSERT_EQ(cp == nullptr, cq == nullptr);
      typedef typename B::Point_2 P;
      if (cp) EXPECT_TRUE(equal(*cp, *cq));
      else EXPECT_TRUE(equal(boost::get<P>(p[i]), boost::get<P>(q[i])));
    }
    for (int j = 0; j < 20; ++j) {
      const typename B::Point_2 at = b.point(FT(int(rng() % 41), 10), FT(int(rng() % 41), 10));
      EXPECT_EQ(b.sign_of_integer_conic_at(z, at), b.sign_at(c, at));
    }
    EXPECT_EQ(b.sign_of_integer_conic_at(z, b.point(2, 3)), b.sign_at(c, b.point(2, 3)));
  }
}

TEST(Backends, IntegerEntryPointsAgreeWithRationalOnes) {
  expect_integer_entry_points_agree<Backend>();
  expect_integer_entry_points_agree<AV::Algebraic_segment_backend<K>>();
  expect_integer_entry_points_agree<AV::Bisector_conic_backend<K>>();
}

TEST(ConicBackend, LineMeetsInterior) {
  typedef std::array<FT, 3> Line;
  auto meets = [](const Line& l, const Arc& a, const Conic& c) {
    const std::array<CGAL::Interval_nt<>, 3> approx = {{CGAL::Interval_nt<>(CGAL::to_interval(l[0])),
                                                         CGAL::Interval_nt<>(CGAL::to_interval(l[1])),
                                                         CGAL::Interval_nt<>(CGAL::to_interval(l[2]))}};
    return backend.line_meets_interior(approx, [&l]() -> const Line& { return l; }, a,
                                       [&c]() -> const Conic& { return c; });
  };
  const Conic circle = {1, 0, 1, -4, -4, 7};
  const std::vector<Arc> halves = arcs(circle);
  const Arc& top = arc_above(halves, 2); // (1,2) -> (3,2) through (2,3)
  EXPECT_TRUE(meets(Line{0, 1, -3}, top, circle));  // tangent at (2,3)
  EXPECT_FALSE(meets(Line{0, 1, -4}, top, circle));
  EXPECT_FALSE(meets(Line{0, 1, -2}, top, circle)); // the two ends
  EXPECT_TRUE(meets(Line{1, 0, -2}, top, circle));
  EXPECT_FALSE(meets(Line{1, 0, -1}, top, circle)); // an end
  EXPECT_FALSE(meets(Line{1, 0, 0}, top, circle));
  EXPECT_TRUE(meets(Line{1, -1, 1}, top, circle));  // (1,2) and (2,3)
  EXPECT_FALSE(meets(Line{1, 1, -3}, top, circle)); // (1,2) only

  const Conic diagonal = {0, 0, 0, 1, 1, -3};
  const Arc seg = arcs(diagonal).at(0); // (0,3) -> (3,0)
  EXPECT_TRUE(meets(Line{1, -1, 0}, seg, diagonal));
  EXPECT_TRUE(meets(Line{2, 2, -6}, seg, diagonal)); // its own line
  EXPECT_FALSE(meets(Line{1, 1, -1}, seg, diagonal));
  EXPECT_FALSE(meets(Line{1, 0, -3}, seg, diagonal));
  EXPECT_TRUE(meets(Line{1, 0, -1}, seg, diagonal));

  const Conic vertical = {0, 0, 0, 1, 0, -1};
  const Arc v = arcs(vertical).at(0); // (1,0) -> (1,4)
  EXPECT_TRUE(meets(Line{0, 1, -2}, v, vertical));
  EXPECT_FALSE(meets(Line{0, 1, 0}, v, vertical));
  EXPECT_FALSE(meets(Line{0, 1, -5}, v, vertical));
  EXPECT_TRUE(meets(Line{1, 0, -1}, v, vertical));

  // A segment with irrational slope: (1,1) -> (4, 1 + 3/sqrt 2) meets y = 2 at x = 1 + sqrt 2.
  const Conic pair = {1, 0, -2, -2, 4, -1};
  const std::vector<Arc> p = arcs(pair);
  const auto s = std::find_if(p.begin(), p.end(), [](const Arc& x) {
    return x.left() == pt(1, 1) && x.right().x() == Expr(4);
  });
  ASSERT_TRUE(s != p.end());
  EXPECT_TRUE(meets(Line{0, 1, -2}, *s, pair));
  EXPECT_FALSE(meets(Line{1, 0, -1}, *s, pair));
  EXPECT_FALSE(meets(Line{0, 1, -4}, *s, pair));
}

// CGAL 5.5 reports the crossing of x = sqrt 2 (a special segment) with y = x^2 - 1 as a
// tangency; the backend's traits report it with unknown multiplicity.
TEST(ConicBackend, SpecialSegmentIntersectionMultiplicity) {
  const Arc line = arcs({1, 0, 0, 0, 0, -2}).at(0);
  const Arc parabola = arcs({1, 0, 0, 0, -1, -1}).at(0); // (1,0) -> (sqrt 5, 4)
  typedef std::pair<CPoint, unsigned int> Intersection_point;
  std::vector<boost::variant<Intersection_point, Arc>> xs;
  Backend::Arr_traits().intersect_2_object()(line, parabola, std::back_inserter(xs));
  ASSERT_EQ(xs.size(), 1u);
  const Intersection_point* ip = boost::get<Intersection_point>(&xs[0]);
  ASSERT_TRUE(ip != nullptr);
  EXPECT_TRUE(ip->first == pt(sqrt_of(2), 1));
  EXPECT_EQ(ip->second, 0u);
}

// --- Whole diagrams ---------------------------------------------------------------------

Site site(const FT& x, const FT& y, const FT& a, const FT& b, const FT& c) {
  return Site(Point(x, y), Metric(a, b, c));
}

// Both backends on the same sites: the same arrangement sizes, Voronoi elements and wedge
// report, and the same owners as brute force at a 17 x 17 grid (which hits arcs and vertices
// of simple inputs), the sites, and 100 random points of a 2^-12 grid.
void compare_backends(const std::vector<Site>& s,
                      const boost::optional<K::Iso_rectangle_2>& b = boost::none) {
  const Algebraic_diagram a(s.begin(), s.end(), b);
  const Conic_diagram c(s.begin(), s.end(), b);
  EXPECT_EQ(c.arrangement().number_of_vertices(), a.arrangement().number_of_vertices());
  EXPECT_EQ(c.arrangement().number_of_edges(), a.arrangement().number_of_edges());
  EXPECT_EQ(c.arrangement().number_of_faces(), a.arrangement().number_of_faces());
  EXPECT_EQ(c.voronoi_vertices().size(), a.voronoi_vertices().size());
  EXPECT_EQ(c.voronoi_arcs().size(), a.voronoi_arcs().size());
  EXPECT_EQ(c.orphans().size(), a.orphans().size());
  EXPECT_EQ(c.wedge_report().holds(), a.wedge_report().holds());
  const K::Iso_rectangle_2& r = c.box();
  std::vector<Point> ps;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j)
      ps.emplace_back(r.xmin() + (r.xmax() - r.xmin()) * FT(i, 16),
                      r.ymin() + (r.ymax() - r.ymin()) * FT(j, 16));
  for (const Site& v : s) ps.push_back(v.point);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> U(0, 4096);
  for (int i = 0; i < 100; ++i)
    ps.emplace_back(r.xmin() + (r.xmax() - r.xmin()) * FT(U(rng), 4096),
                    r.ymin() + (r.ymax() - r.ymin()) * FT(U(rng), 4096));
  for (const Point& p : ps) {
    const std::vector<std::size_t> bf = brute_force_owners(s, p);
    ASSERT_EQ(c.locate(p), bf) << "conic backend at " << p;
    ASSERT_EQ(a.locate(p), bf) << "algebraic backend at " << p;
  }
}

TEST(ConicDiagram, IdentityMetrics) {
  // A square of sites around a centre: four-fold Voronoi vertices, line bisectors only.
  compare_backends({site(0, 0, 1, 0, 1), site(1, 0, 1, 0, 1), site(0, 1, 1, 0, 1),
                    site(1, 1, 1, 0, 1), site(FT(1, 2), FT(1, 2), 2, 0, 2)});
  // Collinear sites: parallel bisectors.
  compare_backends({site(0, 0, 1, 0, 1), site(1, 0, 1, 0, 1), site(2, 0, 1, 0, 1),
                    site(3, 0, 1, 0, 1)});
  // A bisector from corner to corner of the given box, all three meeting at its centre.
  compare_backends({site(0, 0, 1, 0, 1), site(2, 2, 1, 0, 1), site(2, 0, 1, 0, 1)},
                   K::Iso_rectangle_2(Point(0, 0), Point(2, 2)));
}

TEST(ConicDiagram, DiagonalMetrics) {
  compare_backends({site(0, 0, 1, 0, 1), site(1, 0, 2, 0, 1), site(FT(1, 2), 1, 1, 0, 3)});
  compare_backends({site(0, 0, 1, 0, 2), site(1, 1, 2, 0, 1), site(2, 2, 1, 0, 2),
                    site(3, 3, 2, 0, 1)}); // has orphans
  compare_backends({site(FT(3, 8), FT(5, 4), FT(3, 2), 0, FT(5, 8)),
                    site(FT(13, 8), FT(1, 4), FT(9, 8), 0, FT(21, 8)),
                    site(FT(7, 8), FT(1, 8), FT(1, 2), 0, FT(1, 2)),
                    site(FT(3, 2), FT(15, 8), 3, 0, FT(3, 4)),
                    site(FT(1, 4), FT(1, 2), FT(5, 4), 0, FT(7, 4))});
}

TEST(ConicDiagram, FullMetrics) {
  compare_backends({site(0, 0, 1, 0, 1), site(1, 0, 2, FT(1, 2), 1),
                    site(FT(1, 2), 1, 1, FT(-1, 4), 3)});
  compare_backends({site(0, 0, 16, 0, FT(1, 16)), site(1, 0, FT(1, 16), 0, 16),
                    site(0, 1, 4, 3, 4), site(1, 1, 1, 0, 1),
                    site(FT(1, 2), FT(1, 2), 10, -9, 10)}); // strong anisotropy, orphans
  compare_backends({site(FT(1, 4), FT(7, 4), FT(3, 2), FT(-3, 4), 2),
                    site(FT(3, 2), FT(3, 8), FT(5, 8), FT(1, 4), FT(9, 8)),
                    site(FT(15, 8), FT(13, 8), 2, FT(7, 8), FT(3, 2)),
                    site(FT(5, 8), FT(5, 8), FT(11, 8), FT(1, 2), FT(3, 4)),
                    site(1, FT(5, 4), FT(3, 4), FT(-1, 8), FT(13, 8)),
                    site(FT(1, 8), 0, 1, FT(3, 8), 1)});
}

TEST(ConicDiagram, DegenerateBisectors) {
  // Pairs whose bisector is a line pair, with a third site crossing it.
  compare_backends({site(FT(5, 4), 1, FT(1, 2), FT(-1, 2), 1),
                    site(FT(1, 4), FT(1, 2), 2, FT(-1, 2), 1),
                    site(1, FT(3, 2), 1, 0, 1)}); // x = (1 +/- sqrt 28)/12, vertical
  compare_backends({site(FT(1, 4), FT(1, 4), FT(3, 2), 1, FT(3, 2)),
                    site(0, FT(5, 4), 2, -1, 2),
                    site(1, 1, 1, 0, 1)}); // crossing lines with slopes 4 +/- sqrt 15
  compare_backends({site(FT(7, 4), 0, FT(3, 2), 1, 2),
                    site(FT(3, 4), 0, FT(3, 2), FT(-1, 2), FT(3, 2)),
                    site(1, 1, 1, 0, 1)}); // rational crossing lines
  compare_backends({site(0, FT(5, 4), FT(1, 2), 0, 1), site(1, FT(5, 4), 2, 0, 1),
                    site(FT(1, 2), 0, 1, 0, 1)}); // parallel lines x = 2/3, x = 2
}

// Inputs in the style of the rest of the suite (coordinates on a 2^-20 grid, eigenvalue
// ratios up to 100, or a mesh-like grid): 5-10 times slower here than with the default backend.
TEST(ConicDiagram, RandomSites) {
  compare_backends(AV::random_sites<K>(4, 1, 100));
  compare_backends(AV::jittered_grid_sites<K>(9, 1));
}

} // namespace
