// Bisector_conic_traits_2 against values worked out by hand, against exact rational brute
// force, and, for whole arrangements and diagrams, against Arr_algebraic_segment_traits_2.
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_traits_2.h>
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Loose_anisotropic_voronoi_diagram_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "brute_force.h"
#include "test_sites.h"

namespace {

namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef AV::Bisector_conic_traits_2 Traits;
typedef Traits::Point_2 Point;
typedef Traits::X_monotone_curve_2 Arc;
typedef Traits::Curve_2 Curve;
typedef Traits::Conic_2 Conic;
typedef Traits::Rational Q;
typedef Traits::Integer Z;
typedef std::pair<Point, Traits::Multiplicity> Crossing;

const Traits traits{};

std::shared_ptr<const Conic> conic(int a, int b, int c, int d, int e, int f) {
  return std::make_shared<const Conic>(std::array<Z, 6>{{Z(a), Z(b), Z(c), Z(d), Z(e), Z(f)}});
}

Curve in_box(const std::shared_ptr<const Conic>& c, const Q& x0, const Q& y0, const Q& x1,
             const Q& y1) {
  return Curve(c, x0, y0, x1, y1);
}

std::vector<Arc> arcs_of(const Curve& c, std::vector<Point>* points = nullptr) {
  std::vector<boost::variant<Point, Arc>> parts;
  traits.make_x_monotone_2_object()(c, std::back_inserter(parts));
  std::vector<Arc> r;
  for (const auto& p : parts) {
    if (const Arc* a = boost::get<Arc>(&p)) r.push_back(*a);
    else if (points) points->push_back(boost::get<Point>(p));
  }
  return r;
}

Arc segment(const Q& px, const Q& py, const Q& qx, const Q& qy) {
  const std::vector<Arc> a = arcs_of(Curve::segment(px, py, qx, qy));
  EXPECT_EQ(a.size(), 1u);
  return a.front();
}

std::vector<boost::variant<Crossing, Arc>> intersections(const Arc& a, const Arc& b) {
  std::vector<boost::variant<Crossing, Arc>> r;
  traits.intersect_2_object()(a, b, std::back_inserter(r));
  return r;
}

Point rational(const Q& x, const Q& y) { return Point(x, y); }

TEST(BisectorConicTraits, CompareRationalPoints) {
  const auto cx = traits.compare_x_2_object();
  const auto cxy = traits.compare_xy_2_object();
  EXPECT_EQ(cx(rational(1, 5), rational(2, -1)), CGAL::SMALLER);
  EXPECT_EQ(cxy(rational(1, 5), rational(1, 2)), CGAL::LARGER);
  EXPECT_EQ(cxy(rational(Q(1, 3), 0), rational(Q(2, 6), 0)), CGAL::EQUAL);
}

const Point& pt(const Crossing& c) { return c.first; }
const Crossing& crossing(const boost::variant<Crossing, Arc>& v) { return boost::get<Crossing>(v); }
bool eq(const Point& p, const Point& q) { return traits.equal_2_object()(p, q); }
CGAL::Comparison_result cmp_x(const Point& p, const Q& x) {
  return traits.compare_x_2_object()(p, rational(x, 0));
}

// x^2 + y^2 = 1 in a box: the two branches, cut by the box sides.
TEST(BisectorConicTraits, MakeXMonotoneCircle) {
  const auto circle = conic(1, 0, 1, 0, 0, -1);
  std::vector<Arc> a = arcs_of(in_box(circle, -2, -2, 2, 2));
  ASSERT_EQ(a.size(), 2u);
  for (const Arc& x : a) {
    EXPECT_FALSE(traits.is_vertical_2_object()(x));
    EXPECT_TRUE(eq(traits.construct_min_vertex_2_object()(x), rational(-1, 0)));
    EXPECT_TRUE(eq(traits.construct_max_vertex_2_object()(x), rational(1, 0)));
  }
  const auto cy = traits.compare_y_at_x_2_object();
  const Arc& upper = cy(rational(0, 0), a[0]) == CGAL::SMALLER ? a[0] : a[1];
  const Arc& lower = &upper == &a[0] ? a[1] : a[0];
  EXPECT_EQ(cy(rational(0, 1), upper), CGAL::EQUAL);
  EXPECT_EQ(cy(rational(0, -1), lower), CGAL::EQUAL);
  EXPECT_EQ(cy(rational(0, Q(1, 2)), upper), CGAL::SMALLER);
  EXPECT_EQ(cy(rational(Q(3, 5), Q(4, 5)), upper), CGAL::EQUAL); // 3-4-5
  EXPECT_EQ(cy(rational(Q(3, 5), Q(-4, 5)), upper), CGAL::SMALLER);
  EXPECT_EQ(cy(rational(Q(3, 5), Q(-4, 5)), lower), CGAL::EQUAL);
  EXPECT_EQ(cy(rational(1, 0), lower), CGAL::EQUAL);

  a = arcs_of(in_box(circle, 0, 0, 2, 2)); // a quarter
  ASSERT_EQ(a.size(), 1u);
  EXPECT_TRUE(eq(a[0].left(), rational(0, 1)));
  EXPECT_TRUE(eq(a[0].right(), rational(1, 0)));

  a = arcs_of(in_box(circle, -2, Q(1, 2), 2, 2)); // cut at x = +-sqrt(3)/2
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(cmp_x(a[0].right(), Q(8660, 10000)), CGAL::LARGER);
  EXPECT_EQ(cmp_x(a[0].right(), Q(8661, 10000)), CGAL::SMALLER);
  EXPECT_EQ(cmp_x(a[0].left(), Q(-8661, 10000)), CGAL::LARGER);
  EXPECT_EQ(cy(a[0].left(), segment(-2, Q(1, 2), 2, Q(1, 2))), CGAL::EQUAL);

  EXPECT_TRUE(arcs_of(in_box(circle, 2, 2, 3, 3)).empty());
  EXPECT_EQ(arcs_of(in_box(circle, Q(-1, 2), -2, Q(1, 2), 2)).size(), 2u);
}

// Where a branch crosses a side of the box, its y equals the side's exactly, which intervals
// cannot certify; the point is on the conic, so it is on the branch when the other branch's
// interval misses the side. The arcs are those of the exact path.
TEST(BisectorConicTraits, CrossingsOfTheBoxSidesWithoutTheExactPath) {
  const auto circle = conic(1, 0, 1, 0, 0, -1), ellipse = conic(5, 4, 3, -1, 0, -2);
  for (const Curve& c : {in_box(circle, -2, Q(1, 2), 2, 2), in_box(circle, Q(-1, 3), Q(-1, 2), 2, Q(2, 3)),
                         in_box(ellipse, Q(-1, 2), Q(-1, 2), Q(1, 2), Q(1, 2))}) {
    AV::Bisector_conic_filter::reset_failures();
    const std::vector<Arc> filtered = arcs_of(c);
    EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u);
    AV::Bisector_conic_filter::set_exact_only(true);
    const std::vector<Arc> exact = arcs_of(c);
    AV::Bisector_conic_filter::set_exact_only(false);
    EXPECT_GE(filtered.size(), 1u);
    ASSERT_EQ(filtered.size(), exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      EXPECT_TRUE(eq(filtered[i].left(), exact[i].left()));
      EXPECT_TRUE(eq(filtered[i].right(), exact[i].right()));
    }
  }
}

// Where a curve crosses a side y = c of its box, its arc ends on the line y = c as a common
// point of both: an intersection with that side then knows the root. Only there: the end on
// a vertical side of the box is not on that line.
TEST(BisectorConicTraits, AnEndOnAHorizontalSideIsACommonPointWithItsLine) {
  const auto circle = conic(1, 0, 1, 0, 0, -1), bottom = conic(0, 0, 0, 0, 2, -1); // y = 1/2
  const std::vector<Arc> arcs = arcs_of(in_box(circle, 0, Q(1, 2), 2, 2));
  ASSERT_EQ(arcs.size(), 1u); // the upper branch from (0, 1) to (sqrt(3)/2, 1/2)
  const Arc& a = arcs.front();
  EXPECT_TRUE(eq(a.left(), rational(0, 1)));
  EXPECT_FALSE(a.left().vanishes(*bottom));
  EXPECT_TRUE(a.right().vanishes(*bottom));
  EXPECT_NEAR(a.right().to_double().first, std::sqrt(0.75), 1e-12);
  const auto xs = intersections(a, segment(0, Q(1, 2), 2, Q(1, 2)));
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_TRUE(pt(crossing(xs.front())).is_identical(a.right()));
}

TEST(BisectorConicTraits, MakeXMonotoneHyperbolaAndDegenerateConics) {
  // xy = 1: a graph with a pole at x = 0
  std::vector<Arc> a = arcs_of(in_box(conic(0, 1, 0, 0, 0, -1), -2, -2, 2, 2));
  ASSERT_EQ(a.size(), 2u);
  std::sort(a.begin(), a.end(), [](const Arc& u, const Arc& v) {
    return traits.compare_xy_2_object()(u.left(), v.left()) == CGAL::SMALLER;
  });
  EXPECT_TRUE(eq(a[0].left(), rational(-2, Q(-1, 2))));
  EXPECT_TRUE(eq(a[0].right(), rational(Q(-1, 2), -2)));
  EXPECT_TRUE(eq(a[1].left(), rational(Q(1, 2), 2)));
  EXPECT_TRUE(eq(a[1].right(), rational(2, Q(1, 2))));
  // x^2 - 2 y^2: two lines through the origin, four arcs meeting there
  a = arcs_of(in_box(conic(1, 0, -2, 0, 0, 0), -1, -1, 1, 1));
  ASSERT_EQ(a.size(), 4u);
  int at_origin = 0;
  for (const Arc& x : a)
    at_origin += eq(x.left(), rational(0, 0)) + eq(x.right(), rational(0, 0));
  EXPECT_EQ(at_origin, 4);
  // x^2 + y^2 = 0: one isolated point
  std::vector<Point> points;
  EXPECT_TRUE(arcs_of(in_box(conic(1, 0, 1, 0, 0, 0), -1, -1, 1, 1), &points).empty());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(eq(points[0], rational(0, 0)));
  // x (y + 1): the vertical line x = 0 and the line y = -1
  a = arcs_of(in_box(conic(0, 1, 0, 1, 0, 0), -2, -2, 2, 2));
  ASSERT_EQ(a.size(), 2u);
  const Arc& v = a[0].is_vertical() ? a[0] : a[1];
  const Arc& h = a[0].is_vertical() ? a[1] : a[0];
  EXPECT_TRUE(v.is_vertical() && !h.is_vertical());
  EXPECT_TRUE(eq(v.left(), rational(0, -2)) && eq(v.right(), rational(0, 2)));
  EXPECT_TRUE(eq(h.left(), rational(-2, -1)) && eq(h.right(), rational(2, -1)));
  EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(0, 1), v), CGAL::EQUAL);
  EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(0, 3), v), CGAL::LARGER);
}

// A non-vertical line d x + e y + f = 0 in a box is one segment (or nothing): the part of
// the line in the closed box, checked at every rational x of a 1/64 grid (and at its ends:
// a line through a corner that leaves the box gives nothing). Lines are the bisectors of
// sites with one metric, which take a shortcut of their own.
TEST(BisectorConicTraits, LinesClippedToTheBoxAtRationalEnds) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> U(-4, 4);
  int segments = 0, missed = 0;
  for (int i = 0; i < 400; ++i) {
    const int d = U(rng), e = U(rng), f = U(rng);
    if (e == 0) continue;
    const Q x0(U(rng), 2), y0(U(rng), 2), x1 = x0 + Q(1 + (i % 3), 2), y1 = y0 + Q(1 + (i % 4), 2);
    const std::vector<Arc> a = arcs_of(in_box(conic(0, 0, 0, d, e, f), x0, y0, x1, y1));
    ASSERT_LE(a.size(), 1u);
    auto y_at = [&](const Q& x) { return -(Q(d) * x + Q(f)) / Q(e); };
    for (int k = 0; k <= 64; ++k) {
      const Q x = x0 + (x1 - x0) * Q(k, 64), y = y_at(x);
      const bool in = y0 <= y && y <= y1;
      const bool on_arc = !a.empty() && a[0].left().x().rational_value() <= x &&
                          x <= a[0].right().x().rational_value();
      if (on_arc) {
        EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(x, y), a[0]), CGAL::EQUAL);
      }
      // a point of the line in the box off the arc is a lone touching point
      if (in != on_arc) {
        EXPECT_TRUE(in && a.empty()) << d << " " << e << " " << f << " at " << x;
      }
    }
    if (a.empty()) ++missed;
    else {
      ++segments;
      EXPECT_TRUE(traits.compare_x_2_object()(a[0].left(), a[0].right()) == CGAL::SMALLER);
      for (const Point* end : {&a[0].left(), &a[0].right()}) {
        const Q x = end->x().rational_value(), y = y_at(x);
        EXPECT_TRUE(x0 <= x && x <= x1 && y0 <= y && y <= y1);
        EXPECT_TRUE(eq(*end, rational(x, y)));
      }
    }
  }
  EXPECT_GT(segments, 100);
  EXPECT_GT(missed, 30);
  // Through the corner (0, 0) of [0, 1]^2 only: nothing. Along the bottom side: all of it.
  EXPECT_TRUE(arcs_of(in_box(conic(0, 0, 0, 1, 1, 0), 0, 0, 1, 1)).empty());
  const std::vector<Arc> side = arcs_of(in_box(conic(0, 0, 0, 0, 1, 0), 0, 0, 1, 1));
  ASSERT_EQ(side.size(), 1u);
  EXPECT_TRUE(eq(side[0].left(), rational(0, 0)) && eq(side[0].right(), rational(1, 0)));
}

Arc upper_circle() {
  for (const Arc& a : arcs_of(in_box(conic(1, 0, 1, 0, 0, -1), -2, -2, 2, 2)))
    if (traits.compare_y_at_x_2_object()(rational(0, 0), a) == CGAL::SMALLER) return a;
  ADD_FAILURE();
  return Arc();
}

TEST(BisectorConicTraits, IntersectCrossingAndTangency) {
  const Arc up = upper_circle();
  // y = x meets the upper half circle at (sqrt(2)/2, sqrt(2)/2), crossing
  const Arc diag = segment(-2, -2, 2, 2);
  auto xs = intersections(up, diag);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(crossing(xs[0]).second, 1u);
  EXPECT_EQ(cmp_x(pt(crossing(xs[0])), Q(7071, 10000)), CGAL::LARGER);
  EXPECT_EQ(cmp_x(pt(crossing(xs[0])), Q(7072, 10000)), CGAL::SMALLER);
  EXPECT_EQ(traits.compare_y_at_x_2_object()(pt(crossing(xs[0])), diag), CGAL::EQUAL);
  EXPECT_EQ(traits.compare_y_at_x_right_2_object()(up, diag, pt(crossing(xs[0]))), CGAL::SMALLER);
  EXPECT_EQ(traits.compare_y_at_x_left_2_object()(up, diag, pt(crossing(xs[0]))), CGAL::LARGER);
  // y = 1 touches it at (0, 1): multiplicity 2, below on both sides
  const Arc top = segment(-2, 1, 2, 1);
  xs = intersections(up, top);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_TRUE(eq(pt(crossing(xs[0])), rational(0, 1)));
  EXPECT_EQ(crossing(xs[0]).second, 2u);
  AV::Bisector_conic_filter::reset_failures();
  EXPECT_EQ(traits.compare_y_at_x_right_2_object()(up, top, rational(0, 1)), CGAL::SMALLER);
  EXPECT_EQ(traits.compare_y_at_x_left_2_object()(up, top, rational(0, 1)), CGAL::SMALLER);
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u); // equal slopes: decided exactly
  EXPECT_TRUE(intersections(up, segment(-2, 2, 2, 2)).empty());
  // (x-1)^2 + y^2 = 1: both meeting points at x = 1/2, on different branches
  const std::vector<Arc> c2 = arcs_of(in_box(conic(1, 0, 1, -2, 0, 0), -2, -2, 2, 2));
  ASSERT_EQ(c2.size(), 2u);
  int found = 0;
  for (const Arc& b : c2) {
    xs = intersections(up, b);
    for (const auto& x : xs) {
      const Point& p = pt(crossing(x));
      if (eq(p, rational(0, 0)) || eq(p, rational(2, 0))) continue; // shared or far ends
      ++found;
      EXPECT_EQ(cmp_x(p, Q(1, 2)), CGAL::EQUAL);
      EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(Q(1, 2), Q(866, 1000)), b),
                CGAL::SMALLER);
    }
  }
  EXPECT_EQ(found, 1);
}

TEST(BisectorConicTraits, LinesCrossWhereExactSegmentsDo) {
  // Two lines cross at a rational x (Cramer's rule, no resultant polynomial): against CGAL's
  // exact segments, for random pairs of segments with ends on a grid of quarters; the first
  // of each pair also against a parallel copy of itself (shifted up by a quarter) and against
  // the segment from its second end to the other's first end.
  typedef CGAL::Simple_cartesian<Q> EK;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(-8, 8);
  int crossing_pairs = 0, apart = 0, parallel = 0;
  for (int i = 0; i < 300; ++i) {
    Q v[8];
    for (Q& q : v) q = Q(c(rng), 4);
    if (v[0] == v[2] || v[4] == v[6]) continue; // (vertical: another branch of intersect)
    auto check = [&](const Q* a, const Q* b) {
      const EK::Segment_2 s(EK::Point_2(a[0], a[1]), EK::Point_2(a[2], a[3])),
          t(EK::Point_2(b[0], b[1]), EK::Point_2(b[2], b[3]));
      if (s.supporting_line() == t.supporting_line() ||
          s.supporting_line() == t.supporting_line().opposite())
        return; // (one support: an overlap, another branch)
      const auto xs = intersections(segment(a[0], a[1], a[2], a[3]), segment(b[0], b[1], b[2], b[3]));
      const auto r = CGAL::intersection(s, t);
      if (!r) {
        EXPECT_TRUE(xs.empty()) << i;
        ++apart;
        return;
      }
      const EK::Point_2& p = boost::get<EK::Point_2>(*r);
      ASSERT_EQ(xs.size(), 1u) << i;
      EXPECT_TRUE(eq(pt(crossing(xs[0])), rational(p.x(), p.y()))) << i;
      EXPECT_EQ(crossing(xs[0]).second, 1u) << i;
      ++crossing_pairs;
    };
    check(v, v + 4);
    const Q copy[4] = {v[0], v[1] + Q(1, 4), v[2], v[3] + Q(1, 4)};
    const int before = apart;
    check(v, copy);
    parallel += apart - before;
    const Q shared[4] = {v[2], v[3], v[4], v[5]};
    if (v[2] != v[4]) check(v, shared);
  }
  EXPECT_GT(crossing_pairs, 100);
  EXPECT_GT(apart, 100);
  EXPECT_GT(parallel, 100);
}

TEST(BisectorConicTraits, VerticalSegments) {
  const Arc up = upper_circle();
  const Arc v = segment(Q(1, 2), -2, Q(1, 2), 2);
  EXPECT_TRUE(traits.is_vertical_2_object()(v));
  auto xs = intersections(v, up);
  ASSERT_EQ(xs.size(), 1u);
  const Point p = pt(crossing(xs[0]));
  EXPECT_EQ(cmp_x(p, Q(1, 2)), CGAL::EQUAL);
  EXPECT_EQ(traits.compare_xy_2_object()(p, rational(Q(1, 2), Q(8660, 10000))), CGAL::LARGER);
  EXPECT_EQ(traits.compare_xy_2_object()(p, rational(Q(1, 2), Q(8661, 10000))), CGAL::SMALLER);
  EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(Q(1, 2), 0), v), CGAL::EQUAL);
  EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(Q(1, 2), 3), v), CGAL::LARGER);
  // overlapping vertical segments
  xs = intersections(v, segment(Q(1, 2), 1, Q(1, 2), 5));
  ASSERT_EQ(xs.size(), 1u);
  const Arc& o = boost::get<Arc>(xs[0]);
  EXPECT_TRUE(eq(o.left(), rational(Q(1, 2), 1)) && eq(o.right(), rational(Q(1, 2), 2)));
}

TEST(BisectorConicTraits, SplitMergeAndOverlap) {
  const Arc up = upper_circle();
  Arc l, r, m;
  traits.split_2_object()(up, rational(0, 1), l, r);
  EXPECT_TRUE(eq(l.right(), rational(0, 1)) && eq(r.left(), rational(0, 1)));
  EXPECT_TRUE(traits.are_mergeable_2_object()(l, r));
  EXPECT_TRUE(traits.are_mergeable_2_object()(r, l));
  traits.merge_2_object()(r, l, m);
  EXPECT_TRUE(traits.equal_2_object()(m, up));
  EXPECT_FALSE(traits.equal_2_object()(l, up));
  // two branches meeting at a vertical tangent are never merged
  std::vector<Arc> both = arcs_of(in_box(conic(1, 0, 1, 0, 0, -1), -2, -2, 2, 2));
  EXPECT_FALSE(traits.are_mergeable_2_object()(both[0], both[1]));
  // overlap of two pieces of one branch
  auto xs = intersections(up, l);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_TRUE(traits.equal_2_object()(boost::get<Arc>(xs[0]), l));
  // pieces sharing only an end meet there
  xs = intersections(l, r);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_TRUE(eq(pt(crossing(xs[0])), rational(0, 1)));
}

// Compare_y_at_x_2 at rational points against exact rational arithmetic: the sign of
// y - (-y1 + s sqrt(D)) / 2c is that of (t - s sqrt(D)) / 2c with t = 2 c y + y1.
int brute_force_side(const std::array<int, 6>& k, int s, const Q& x, const Q& y) {
  const Q y1 = k[1] * x + k[4], y0 = (k[0] * x + k[3]) * x + k[5], D = y1 * y1 - 4 * k[2] * y0;
  const Q t = 2 * k[2] * y + y1;
  int r; // sign of t - s sqrt(D)
  if (s > 0) r = t < 0 ? -1 : CGAL::sign(t * t - D);
  else r = t > 0 ? 1 : -CGAL::sign(t * t - D);
  return r * (k[2] > 0 ? 1 : -1);
}

TEST(BisectorConicTraits, CompareYAtXMatchesRationalBruteForce) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coef(-6, 6);
  int checked = 0;
  for (int round = 0; round < 200; ++round) {
    std::array<int, 6> k;
    for (int& v : k) v = coef(rng);
    if (k[2] == 0) continue;
    const auto c = conic(k[0], k[1], k[2], k[3], k[4], k[5]);
    for (const Arc& a : arcs_of(in_box(c, -3, -3, 3, 3))) {
      // normalisation may negate the coefficients, and so the branch
      const int s = a.y().branch() * (CGAL::sign(c->y2()) == CGAL::sign(k[2]) ? 1 : -1);
      for (int i = 0; i <= 8; ++i) {
        const Q x = a.left().x_interval().inf() +
                    (a.right().x_interval().sup() - a.left().x_interval().inf()) * i / 8;
        const Point p0(x, 0);
        if (traits.compare_x_2_object()(p0, a.left()) != CGAL::LARGER ||
            traits.compare_x_2_object()(p0, a.right()) != CGAL::SMALLER)
          continue;
        for (int j = -12; j <= 12; ++j) {
          const Q y(j, 4);
          const int expected = brute_force_side(k, s, x, y);
          ASSERT_EQ(int(traits.compare_y_at_x_2_object()(Point(x, y), a)), expected)
              << round << " " << x << " " << y;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(BisectorConicTraits, ExactOnlyModeGivesTheSameAnswers) {
  AV::Bisector_conic_filter::set_exact_only(true);
  AV::Bisector_conic_filter::reset_failures();
  const Arc up = upper_circle();
  const auto xs = intersections(up, segment(-2, -2, 2, 2));
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(cmp_x(pt(crossing(xs[0])), Q(7071, 10000)), CGAL::LARGER);
  EXPECT_EQ(traits.compare_y_at_x_2_object()(rational(0, Q(1, 2)), up), CGAL::SMALLER);
  EXPECT_EQ(traits.compare_y_at_x_right_2_object()(up, segment(-2, 1, 2, 1), rational(0, 1)),
            CGAL::SMALLER);
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 5u);
  AV::Bisector_conic_filter::set_exact_only(false);
}

// ---- certified roots (interval isolation, exact only on failure) ----

namespace BC = AV::internal::bisector_conic;
typedef BC::Polynomial_1 Poly;

Poly linear(int a, int b) { return Poly(Z(-b), Z(a)); } // a x - b
Z power_of_two(unsigned k) {
  Z z(1);
  mpz_mul_2exp(z.mpz(), z.mpz(), k);
  return z;
}

// Every root the interval path finds in [lo, hi] is a root of the kernel's, in the same order
// and with the same multiplicity, and no kernel root in [lo, hi] is missing.
void expect_same_roots(const Poly& p, const Q& lo, const Q& hi) {
  const BC::Algebraic_x a(lo), b(hi);
  const auto filtered = BC::real_roots(p, a, b);
  std::vector<std::pair<BC::Algebraic_x, int>> kernel;
  for (const auto& r : BC::real_roots(p))
    if (r.first.exact().compare(lo) != CGAL::SMALLER && r.first.exact().compare(hi) != CGAL::LARGER)
      kernel.push_back(r);
  ASSERT_EQ(filtered.size(), kernel.size()) << p;
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    EXPECT_EQ(filtered[i].second, kernel[i].second) << p;
    EXPECT_EQ(BC::compare(filtered[i].first, kernel[i].first), CGAL::EQUAL) << p;
    EXPECT_EQ(CGAL::Algebraic_kernel_d_1<Z>::Compare_1()(filtered[i].first.exact(),
                                                          kernel[i].first.exact()),
              CGAL::EQUAL) << p;
    EXPECT_EQ(BC::sign_at(p, filtered[i].first), CGAL::ZERO) << p;
    if (i > 0) {
      EXPECT_EQ(BC::compare(filtered[i - 1].first, filtered[i].first), CGAL::SMALLER);
    }
  }
}

TEST(CertifiedRoots, AgreeWithTheKernelOnRandomPolynomials) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> small(-9, 9), positive(1, 9);
  AV::Bisector_conic_filter::reset_failures();
  for (int n = 0; n < 300; ++n) {
    Poly p(Z(1));
    const int factors = 2 + n % 3;
    for (int i = 0; i < factors; ++i)
      p *= (n % 2) ? linear(positive(rng), small(rng)) // rational roots, some repeated
                   : Poly(Z(small(rng)), Z(small(rng)), Z(positive(rng))); // maybe irrational
    if (CGAL::is_zero(p) || p.degree() < 2) continue;
    expect_same_roots(p, Q(-3, 2), Q(3, 2));
    expect_same_roots(p, Q(small(rng), 7), Q(small(rng), 7) + 2);
  }
  // Repeated factors (p(x) = (2x - 1)^2 (x^2 - 2) and the like) defeat the filter.
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u);
}

TEST(CertifiedRoots, NearlyDoubleRootsAndRootsAtTheEnds) {
  AV::Bisector_conic_filter::reset_failures();
  const Z big = power_of_two(45); // (x - 1/3)(x - 1/3 - 2^-45): roots closer than doubles separate
  const Poly close = Poly(Z(-1), Z(3)) * Poly(-(big + 3), 3 * big);
  expect_same_roots(close, Q(0), Q(1));
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u);
  // Roots exactly at the ends of the range belong to it (closed range).
  const Poly ends = linear(1, 0) * linear(2, 1) * linear(1, 1); // 0, 1/2, 1
  expect_same_roots(ends, Q(0), Q(1));
  expect_same_roots(ends, Q(1, 2), Q(1, 2));
  EXPECT_EQ(BC::real_roots(ends, BC::Algebraic_x(Q(0)), BC::Algebraic_x(Q(1))).size(), 3u);
}

// The bisection's enclosures of p and p' on a range (centred at its midpoint) contain the
// exact values at points of the range, in every rounding mode the caller may have left.
TEST(CertifiedRoots, CentredEnclosuresContainTheValues) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> coefficient(-1000, 1000), degree(2, 8);
  std::uniform_real_distribution<double> U(-3, 3);
  int misses = 0, tight = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_UPWARD})
    for (int n = 0; n < 300; ++n) {
      std::vector<Z> c(degree(rng) + 1);
      for (Z& z : c) z = Z(coefficient(rng));
      if (c.back() == 0) c.back() = 1;
      std::vector<Z> d;
      for (std::size_t i = 1; i < c.size(); ++i) d.push_back(Z(int(i)) * c[i]);
      const Poly p(c.begin(), c.end()), dp(d.begin(), d.end());
      double a = U(rng), b = U(rng);
      if (a > b) std::swap(a, b);
      if (n % 3 == 0) b = std::nextafter(a, 4.0) + std::ldexp(std::abs(a), -30); // a narrow one
      BC::Interval value, slope;
      CGAL::FPU_set_cw(mode);
      BC::centred_enclosures(BC::to_ia(p), a, b, value, slope);
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      for (int k = 0; k <= 16; ++k) {
        const Q x = Q(a) + (Q(b) - Q(a)) * Q(k, 16);
        const Q px = BC::evaluate(p, x), dpx = BC::evaluate(dp, x);
        if (!(Q(value.inf()) <= px && px <= Q(value.sup()))) ++misses;
        if (!(Q(slope.inf()) <= dpx && dpx <= Q(slope.sup()))) ++misses;
      }
      tight += value.inf() > 0 || value.sup() < 0;
    }
  EXPECT_EQ(misses, 0);
  EXPECT_GT(tight, 100); // and they are not the whole line
}

// Four roots 2^-10 apart near 1/2 (not doubles), as the resultants of thin bisectors have
// them: Horner's rule on a range around them overestimates by the size of the coefficients,
// so the bisection could neither discard nor certify its pieces before its budget ran out
// (checked: it fails so); centred at each piece's midpoint, the enclosures separate the roots
// in the filter.
TEST(CertifiedRoots, ClusteredRootsAwayFromZeroStayInTheFilter) {
  Poly p(Z(1));
  for (int k = 0; k < 4; ++k) p *= linear(3 * 1024, 3 * (512 + k) + 1);
  AV::Bisector_conic_filter::reset_failures();
  const auto roots = BC::real_roots(p, BC::Algebraic_x(Q(0)), BC::Algebraic_x(Q(1)));
  EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u);
  ASSERT_EQ(roots.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NE(roots[k].first.certified_polynomial(), nullptr); // isolated in the filter
    EXPECT_EQ(BC::compare(roots[k].first, Q(3 * (512 + k) + 1, 3 * 1024)), CGAL::EQUAL);
  }
  expect_same_roots(p, Q(0), Q(1));
}

TEST(CertifiedRoots, EqualityWithoutTheKernel) {
  const Poly two = Poly(Z(-2), Z(0), Z(1)); // sqrt 2 is a root of both p and q
  const Poly p = two * linear(1, 3), q = two * linear(1, -5);
  const BC::Algebraic_x lo(Q(1)), hi(Q(2));
  const auto rp = BC::real_roots(p, lo, hi), rq = BC::real_roots(q, lo, hi);
  ASSERT_EQ(rp.size(), 1u);
  ASSERT_EQ(rq.size(), 1u);
  ASSERT_NE(rp[0].first.certified_polynomial(), nullptr);
  AV::Bisector_conic_filter::reset_failures();
  EXPECT_EQ(BC::compare(rp[0].first, rq[0].first), CGAL::EQUAL);        // through gcd(p, q)
  EXPECT_EQ(BC::sign_at(q * linear(1, 1), rp[0].first), CGAL::ZERO);    // through gcd too
  EXPECT_EQ(BC::compare(rp[0].first, Q(1414213562, 1000000000)), CGAL::LARGER);
  EXPECT_EQ(BC::compare(rp[0].first, Q(1414213563, 1000000000)), CGAL::SMALLER);
  EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u);
  // A root 2^-60 away from sqrt 2 has an overlapping bracket and no common factor: only the
  // kernel can order them, and it must.
  const Z big = power_of_two(60);
  const Poly near = Poly(-(2 * big + 1), Z(0), big); // x^2 = 2 + 2^-60
  const auto rn = BC::real_roots(near, lo, hi);
  ASSERT_EQ(rn.size(), 1u);
  EXPECT_EQ(BC::compare(rp[0].first, rn[0].first), CGAL::SMALLER);
  EXPECT_EQ(BC::compare(rn[0].first, rq[0].first), CGAL::LARGER);
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u);
}

// Polynomial evaluation, conic values and branches compute in Interval_nt<false> under an
// Upward_rounding: their enclosures must hold in whatever rounding mode the caller left, and
// that mode must come back.
TEST(CertifiedRoots, EnclosuresHoldInEveryRoundingMode) {
  namespace B = AV::internal::bisector_conic;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> D(-1000000, 1000000);
  int misses = 0, changed = 0, branches = 0, decided = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int k = 0; k < 1000; ++k) {
      std::array<Z, 6> c;
      for (Z& z : c) z = Z(D(rng));
      if (c[2] == 0) c[2] = 1;
      const Conic f(c);
      const Q x(D(rng), 3 * 1000000), y(D(rng), 7 * 1000000);
      const B::Interval ix = B::to_ia(x), iy = B::to_ia(y);
      // c y^2 + y1(x) y + y0(x), over the scale 2^k of f's intervals: compare signs only
      const Q value = Q(f[2]) * y * y + B::evaluate(f.y1(), x) * y + B::evaluate(f.y0(), x);
      const Q y0 = B::evaluate(f.y0(), x), disc = B::evaluate(f.disc(), x);
      // over a range of x (at its ends and middle) and on the line y = const
      const Q x2 = x + Q(std::abs(D(rng)), 1000000);
      const B::Interval range(ix.inf(), B::to_ia(x2).sup());
      std::vector<std::pair<Q, Q>> on_range; // disc and the value on the line
      for (const Q& t : {x, (x + x2) / 2, x2})
        on_range.emplace_back(B::evaluate(f.disc(), t),
                              Q(f[2]) * y * y + B::evaluate(f.y1(), t) * y + B::evaluate(f.y0(), t));
      CGAL::FPU_set_cw(mode);
      const B::Interval v = f.value(ix, iy), p = B::evaluate(B::to_ia(f.y0()), ix);
      const B::Interval up = B::Y_formula(std::make_shared<const Conic>(c), 1)(ix);
      const B::Interval disc_on = f.disc_on(range), line = f.value_on_line(range, iy);
      if (CGAL::FPU_get_cw() != mode) ++changed;
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      auto has_sign_of = [](const B::Interval& i, const Q& q) {
        return !((q > 0 && !(i.sup() > 0)) || (q < 0 && !(i.inf() < 0)));
      };
      for (const auto& dv : on_range) {
        if (!has_sign_of(disc_on, dv.first) || !has_sign_of(line, dv.second)) ++misses;
        if (disc_on.inf() > 0 || disc_on.sup() < 0) ++decided;
      }
      if ((value > 0 && !(v.sup() > 0)) || (value < 0 && !(v.inf() < 0))) ++misses;
      if (!(Q(p.inf()) <= y0 && y0 <= Q(p.sup()))) ++misses;
      if (disc > 0) { // the upper branch satisfies the conic: f(x, y) = 0 inside its enclosure
        ++branches;
        const B::Interval at = f.value(ix, up);
        if (!(at.inf() <= 0 && at.sup() >= 0)) ++misses;
      }
    }
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(changed, 0);
  EXPECT_GT(branches, 100);
  EXPECT_GT(decided, 1000); // the range enclosures decide often enough to be worth it
}

// A pair of lines is never ruled out by the interval test; most other conics are.
TEST(CertifiedRoots, LinePairsAreNeverRuledOut) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> D(-1000, 1000);
  int ruled_out = 0;
  for (int k = 0; k < 500; ++k) {
    const Z p = D(rng), q = D(rng) | 1, r = D(rng), s = D(rng), t = D(rng) | 1, u = D(rng);
    // (p x + q y + r)(s x + t y + u)
    const Conic pair(std::array<Z, 6>{{p * s, p * t + q * s, q * t, p * u + r * s, q * u + r * t, r * u}});
    EXPECT_TRUE(pair.may_be_line_pair()) << p << " " << q << " " << r << " " << s << " " << t << " " << u;
    std::array<Z, 6> c;
    for (Z& z : c) z = Z(D(rng));
    if (c[2] == 0) c[2] = 1;
    if (!Conic(c).may_be_line_pair()) ++ruled_out;
  }
  EXPECT_GT(ruled_out, 450);
}

// The resultant in intervals encloses the exact one up to a positive scale: at random
// rational x its interval sign, where decided, is the exact sign, in every rounding mode;
// for pairs of degrees 2 and 2, 2 and 1, 1 and 2, 1 and 1 in y.
TEST(CertifiedRoots, IntervalResultantHasTheExactSigns) {
  namespace B = AV::internal::bisector_conic;
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> D(-1000, 1000);
  int decided = 0, wrong = 0, changed = 0, total = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int k = 0; k < 400; ++k) {
      std::array<Z, 6> a, b;
      for (Z& z : a) z = Z(D(rng));
      for (Z& z : b) z = Z(D(rng));
      a[2] = (k % 4 < 2) ? Z(D(rng) | 1) : Z(0); // c = 0: degree 1 in y (e = a[4] != 0 then)
      b[2] = (k % 2 == 0) ? Z(D(rng) | 1) : Z(0);
      a[4] = a[4] == 0 ? Z(1) : a[4];
      b[4] = b[4] == 0 ? Z(1) : b[4];
      const Conic f(a), g(b);
      const B::Polynomial_1 exact = B::resultant_y(f, g);
      if (f.degree_in_y() == 1 && g.degree_in_y() == 1) { // (written out from the coefficients)
        ASSERT_EQ(exact, B::resultant_y(1, 1, B::Polynomial_1(f.y2()), f.y1(), f.y0(),
                                        B::Polynomial_1(g.y2()), g.y1(), g.y0()))
            << "k " << k;
      }
      CGAL::FPU_set_cw(mode);
      const std::vector<B::Interval> ri = B::resultant_y_interval(f, g);
      if (CGAL::FPU_get_cw() != mode) ++changed;
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      ASSERT_EQ(int(ri.size()) - 1, exact.degree()) << "k " << k;
      for (int j = 0; j < 20; ++j) {
        const Q x(D(rng), 97);
        const CGAL::Sign s = CGAL::sign(B::evaluate(exact, x));
        const B::Interval v = B::evaluate(ri, B::to_ia(x));
        ++total;
        if (v.inf() > 0 || v.sup() < 0) {
          ++decided;
          if ((v.inf() > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE) != s) ++wrong;
        }
      }
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(changed, 0);
  EXPECT_GT(decided, total * 9 / 10);
}

// narrowed() tightens a certified root's bracket with its exact polynomial: on random pairs
// of conics, from a bracket 1/16 of its distance to the nearest other root wide (as a
// bracket certified from interval coefficients can be), the root stays inside, the bracket
// only shrinks, the representation is shared, and the width comes down to a few ulps.
TEST(CertifiedRoots, NarrowedKeepsTheRootInATighterBracket) {
  namespace B = AV::internal::bisector_conic;
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> D(-1000, 1000);
  int roots = 0, tight = 0;
  for (int k = 0; k < 300; ++k) {
    std::array<Z, 6> a, b;
    for (Z& z : a) z = Z(D(rng));
    for (Z& z : b) z = Z(D(rng));
    a[2] = Z(D(rng) | 1);
    b[2] = Z(D(rng) | 1);
    const auto f = std::make_shared<const Conic>(a), g = std::make_shared<const Conic>(b);
    const B::Polynomial_1 p = B::resultant_y(*f, *g);
    if (p.degree() < 1) continue;
    std::vector<std::pair<B::Algebraic_real, int>> z;
    B::Algebraic_kernel::Solve_1()(p, std::back_inserter(z));
    auto approx = [](const B::Algebraic_real& v) {
      const B::Interval e = B::Algebraic_x(v).interval;
      return 0.5 * e.inf() + 0.5 * e.sup();
    };
    for (std::size_t i = 0; i < z.size(); ++i) {
      if (z[i].second != 1) continue;
      const double r = approx(z[i].first);
      double gap = 1;
      for (std::size_t j = 0; j < z.size(); ++j)
        if (j != i) gap = std::min(gap, std::abs(approx(z[j].first) - r));
      const double lo = r - gap / 16, hi = r + gap / 16;
      const CGAL::Sign s = CGAL::sign(B::evaluate(p, Q(lo)));
      if (s == CGAL::ZERO || CGAL::sign(B::evaluate(p, Q(hi))) != -s) continue;
      const B::Algebraic_x x(f, g, lo, hi, s);
      const B::Algebraic_x n = B::narrowed(x);
      ++roots;
      EXPECT_TRUE(n.shares_root(x));
      EXPECT_GE(n.interval.inf(), lo);
      EXPECT_LE(n.interval.sup(), hi);
      EXPECT_EQ(z[i].first.compare(Q(n.interval.inf())), CGAL::LARGER) << "k " << k;
      EXPECT_EQ(z[i].first.compare(Q(n.interval.sup())), CGAL::SMALLER) << "k " << k;
      if (n.interval.sup() - n.interval.inf() <= 1e-12 * std::max(1.0, std::abs(r))) ++tight;
    }
  }
  EXPECT_GT(roots, 200);
  EXPECT_GT(tight, roots * 9 / 10);
  const B::Algebraic_x q(Q(1, 3)); // not a certified root: as it is
  EXPECT_EQ(B::narrowed(q).interval.inf(), q.interval.inf());
  EXPECT_EQ(B::narrowed(q).interval.sup(), q.interval.sup());
}

TEST(CertifiedRoots, HugeCoefficientsStayInTheFilter) {
  // 2^1100 (x^2 + y^2) - (2^1100 + 1) = 0: a circle of radius just above 1 whose primitive
  // coefficients overflow doubles. Scaled intervals keep every decision in the filter.
  const Z big = power_of_two(1100);
  const auto c = std::make_shared<const Conic>(
      std::array<Z, 6>{{big, Z(0), big, Z(0), Z(0), -(big + 1)}});
  const std::vector<Arc> arcs = arcs_of(in_box(c, -2, -2, 2, 2));
  ASSERT_EQ(arcs.size(), 2u);
  const Arc line = segment(-2, -1, 2, 1); // y = x / 2 meets it at x = +-sqrt(4/5) (1 + 2^-1101)
  AV::Bisector_conic_filter::reset_failures();
  int crossings = 0;
  for (const Arc& a : arcs)
    for (const auto& r : intersections(a, line)) {
      ++crossings;
      EXPECT_EQ(crossing(r).second, 1u);
      EXPECT_NEAR(std::abs(pt(crossing(r)).to_double().first), std::sqrt(0.8), 1e-12);
      EXPECT_EQ(cmp_x(pt(crossing(r)), Q(8944271, 10000000)) == CGAL::LARGER ||
                    cmp_x(pt(crossing(r)), Q(-8944271, 10000000)) == CGAL::SMALLER,
                true);
    }
  EXPECT_EQ(crossings, 2);
  EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u);
}

// h is a combination of f and g (independent) iff the 3 x 6 matrix of their coefficients has
// rank 2: all its 3 x 3 minors vanish. An oracle that shares nothing with is_combination().
bool rank_two(const Conic& h, const Conic& f, const Conic& g) {
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      for (int k = j + 1; k < 6; ++k) {
        const Z m = h[i] * (f[j] * g[k] - f[k] * g[j]) - h[j] * (f[i] * g[k] - f[k] * g[i]) +
                    h[k] * (f[i] * g[j] - f[j] * g[i]);
        if (m != 0) return false;
      }
  return true;
}

TEST(CertifiedRoots, IsCombinationMatchesTheRankOfTheCoefficients) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coefficient(-50, 50), factor(-9, 9);
  auto conic = [](const std::array<Z, 6>& k) { return Conic(k); };
  int combinations = 0, others = 0;
  for (unsigned scale : {0u, 90u, 1100u}) { // small, beyond doubles' precision, beyond their range
    for (int trial = 0; trial < 300; ++trial) {
      std::array<Z, 6> f, g, h;
      for (int i = 0; i < 6; ++i) {
        f[i] = Z(coefficient(rng)) * power_of_two(scale) + Z(coefficient(rng));
        g[i] = Z(coefficient(rng)) * power_of_two(scale) + Z(coefficient(rng));
      }
      if (std::all_of(f.begin(), f.end(), [](const Z& z) { return z == 0; }) ||
          std::all_of(g.begin(), g.end(), [](const Z& z) { return z == 0; }))
        continue;
      const Z a(factor(rng)), b(factor(rng));
      for (int i = 0; i < 6; ++i) h[i] = a * f[i] + b * g[i];
      // off the pencil by one unit in one coefficient: below doubles' precision at scale 90
      if (trial % 2) h[trial % 6] += 1;
      if (std::all_of(h.begin(), h.end(), [](const Z& z) { return z == 0; })) continue;
      const Conic cf = conic(f), cg = conic(g), ch = conic(h);
      const bool independent = cf != cg;
      const bool expected = independent ? rank_two(ch, cf, cg) : ch == cf;
      for (bool exact_only : {false, true}) {
        AV::Bisector_conic_filter::set_exact_only(exact_only);
        EXPECT_EQ(BC::is_combination(ch, cf, cg), expected) << "scale " << scale << " trial " << trial;
      }
      AV::Bisector_conic_filter::set_exact_only(false);
      ++(expected ? combinations : others);
    }
  }
  EXPECT_GT(combinations, 300);
  EXPECT_GT(others, 300);
  // One curve twice: h is a combination iff it is that curve.
  const Conic c = conic({{Z(1), Z(0), Z(1), Z(0), Z(0), Z(-1)}});
  EXPECT_TRUE(BC::is_combination(c, c, c));
  EXPECT_FALSE(BC::is_combination(conic({{Z(1), Z(0), Z(1), Z(0), Z(0), Z(-2)}}), c, c));
}

// ---- whole arrangements and diagrams against the algebraic backend ----

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::FT FT;
typedef K::Point_2 KPoint;
typedef CGAL::Anisotropic_voronoi_diagram_2<K, AV::Algebraic_segment_backend<K>> Algebraic_diagram;
typedef CGAL::Anisotropic_voronoi_diagram_2<K, AV::Bisector_conic_backend<K>> Conic_diagram;
typedef Algebraic_diagram::Site_2 Site;
typedef Algebraic_diagram::Metric_2 Metric;

using avd_test::grid_sites;
using avd_test::metric;
using avd_test::r10;
using avd_test::random_sites;

template <class Backend>
std::array<std::size_t, 3> local_arrangement(const std::vector<Site>& s, const K::Iso_rectangle_2& box) {
  typedef typename Backend::Arr_traits Tr;
  const Backend backend;
  CGAL::Arrangement_2<Tr> arr(&backend.arr_traits());
  std::vector<typename Backend::X_monotone_curve_2> curves;
  std::vector<typename Backend::Point_2> points;
  for (const auto& side : backend.box_sides(box)) curves.push_back(side.first);
  const auto bis = CGAL::Anisotropic_voronoi_traits_2<K>().construct_bisector_coefficients_2_object();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      std::vector<typename Backend::Curve_or_point> parts;
      backend.clip_to_box(bis(s[i], s[j]), box, std::back_inserter(parts));
      for (const auto& p : parts) {
        if (const auto* c = boost::get<typename Backend::X_monotone_curve_2>(&p)) curves.push_back(*c);
        else points.push_back(boost::get<typename Backend::Point_2>(p));
      }
    }
  CGAL::insert(arr, curves.begin(), curves.end());
  for (const auto& p : points) CGAL::insert_point(arr, p);
  EXPECT_TRUE(arr.is_valid());
  return {{arr.number_of_vertices(), arr.number_of_edges(), arr.number_of_faces()}};
}

// The x-monotone arcs of the bisector of s[a] and s[b] in a box around the sites.
std::vector<Arc> bisector_arcs(const std::vector<Site>& s, int a, int b) {
  const AV::Bisector_conic_backend<K> backend;
  const auto bis = CGAL::Anisotropic_voronoi_traits_2<K>().construct_bisector_coefficients_2_object();
  const K::Iso_rectangle_2 box(KPoint(-4, -4), KPoint(5, 5));
  std::vector<AV::Bisector_conic_backend<K>::Curve_or_point> parts;
  backend.clip_to_box(bis(s[a], s[b]), box, std::back_inserter(parts));
  std::vector<Arc> r;
  for (const auto& p : parts)
    if (const Arc* c = boost::get<Arc>(&p)) r.push_back(*c);
  return r;
}

// The backend leaves out the parts of a conic on the box's sides, and only those: conics
// with a horizontal side's line as a component (b != 0 or b = d = 0; the exact test on the
// coefficients decides which conics are looked at), and for contrast lines near a side.
TEST(BisectorConicBackend, PartsOnAHorizontalSideAreLeftOut) {
  const AV::Bisector_conic_backend<K> backend;
  const K::Iso_rectangle_2 box(KPoint(0, 0), KPoint(4, 4));
  typedef AV::Bisector_conic_backend<K>::Conic_coefficients C;
  auto ends = [&](const C& c) {
    std::vector<AV::Bisector_conic_backend<K>::Curve_or_point> parts;
    backend.clip_to_box(c, box, std::back_inserter(parts));
    std::vector<std::array<double, 4>> r;
    for (const auto& p : parts) {
      const Arc& a = boost::get<Arc>(p);
      r.push_back({{a.left().to_double().first, a.left().to_double().second,
                    a.right().to_double().first, a.right().to_double().second}});
    }
    std::sort(r.begin(), r.end());
    return r;
  };
  typedef std::vector<std::array<double, 4>> Ends;
  EXPECT_EQ(ends({0, 1, 0, 0, -1, 0}), (Ends{{{1, 0, 1, 4}}}));          // y (x - 1): x = 1 only
  EXPECT_EQ(ends({0, 1, 1, -4, -7, 12}), (Ends{{{0, 3, 3, 0}}}));        // (y - 4)(x + y - 3)
  EXPECT_EQ(ends({0, 0, 1, 0, -2, 0}), (Ends{{{0, 2, 4, 2}}}));          // y (y - 2)
  EXPECT_EQ(ends({0, 0, 0, 0, 1, -4}), Ends{});                          // y = 4
  EXPECT_EQ(ends({0, 0, 0, 0, 1, FT(-255, 64)}), (Ends{{{0, 255. / 64, 4, 255. / 64}}}));
  EXPECT_EQ(ends({0, 1, 0, 0, FT(-1, 64), 0}), (Ends{{{1. / 64, 0, 1. / 64, 4}}})); // y (x - 1/64)
  EXPECT_EQ(ends({0, 2, 0, -1, 0, 0}), (Ends{{{0, 0.5, 4, 0.5}}}));       // x (2 y - 1)
}

// tight_interval() encloses a point tightly even when its cheap box is wide, as a Voronoi
// vertex's can be (a bracket certified from a resultant's interval coefficients, and a steep
// branch over it; the mesher rounds such a vertex to a site): on the crossings of random
// conics, rebuilt with a bracket 1/16 of the distance to the nearest other root wide, the
// tight box holds the exact point, is 2^-40 wide (relative) in x and narrow in y. Half the
// pairs cross in pairs of points 1e-7 apart (g = f + 10^14 L^2 - 1 for a line L), where the
// resultant is too flat for intervals to narrow the bracket that far.
TEST(BisectorConicBackend, TightIntervalEnclosesAWidelyBracketedPointTightly) {
  namespace B = AV::internal::bisector_conic;
  const AV::Bisector_conic_backend<K> backend;
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> D(-1000, 1000), d(-9, 9);
  int points = 0, wide = 0, tight_y = 0, close = 0;
  for (int k = 0; k < 400 && points < 300; ++k) {
    std::array<Z, 6> a, b;
    for (Z& z : a) z = Z(D(rng));
    for (Z& z : b) z = Z(D(rng));
    a[2] = Z(D(rng) | 1);
    b[2] = Z(D(rng) | 1);
    if (k % 2) { // b = a + M (l0 x + l1 y + l2)^2 - 1
      const Z l0(d(rng)), l1(d(rng) | 1), l2(d(rng)), M("100000000000000");
      b = {{a[0] + M * l0 * l0, a[1] + M * 2 * l0 * l1, a[2] + M * l1 * l1, a[3] + M * 2 * l0 * l2,
            a[4] + M * 2 * l1 * l2, a[5] + M * l2 * l2 - 1}};
    }
    const auto f = std::make_shared<const Conic>(a), g = std::make_shared<const Conic>(b);
    const B::Polynomial_1 p = B::resultant_y(*f, *g);
    if (p.degree() < 1) continue;
    std::vector<std::pair<B::Algebraic_real, int>> z;
    B::Algebraic_kernel::Solve_1()(p, std::back_inserter(z));
    std::vector<double> roots;
    for (const auto& r : z) {
      const B::Interval e = B::Algebraic_x(r.first).interval;
      roots.push_back(0.5 * e.inf() + 0.5 * e.sup());
    }
    for (const Arc& u : arcs_of(in_box(f, -4, -4, 4, 4)))
      for (const Arc& v : arcs_of(in_box(g, -4, -4, 4, 4)))
        for (const auto& x : intersections(u, v)) {
          const Crossing* c = boost::get<Crossing>(&x);
          if (!c || c->first.x().rational || c->second != 1) continue;
          const Point& q = c->first;
          const double r = 0.5 * q.x_interval().inf() + 0.5 * q.x_interval().sup();
          double gap = 1;
          for (double o : roots)
            if (std::abs(o - r) > 1e-9 * (1 + std::abs(r))) gap = std::min(gap, std::abs(o - r));
          const double lo = r - gap / 16, hi = r + gap / 16;
          const CGAL::Sign s = CGAL::sign(B::evaluate(p, Q(lo)));
          if (s == CGAL::ZERO || CGAL::sign(B::evaluate(p, Q(hi))) != -s) continue;
          const Point w(B::Algebraic_x(f, g, lo, hi, s), q.y());
          const auto t = backend.tight_interval(w), cheap = backend.to_interval(w);
          ++points;
          if (k % 2 && gap < 1e-6) ++close;
          EXPECT_EQ(B::compare(q.x(), Q(t[0].inf())), CGAL::LARGER) << "k " << k;
          EXPECT_EQ(B::compare(q.x(), Q(t[0].sup())), CGAL::SMALLER) << "k " << k;
          EXPECT_NE(B::compare_y(q.y(), B::Y_formula(Q(t[1].inf())), q.x()), CGAL::SMALLER) << "k " << k;
          EXPECT_NE(B::compare_y(q.y(), B::Y_formula(Q(t[1].sup())), q.x()), CGAL::LARGER) << "k " << k;
          const double wx = t[0].sup() - t[0].inf();
          EXPECT_LE(wx, std::ldexp(std::abs(r), -40) + std::ldexp(1.0, -62)) << "k " << k;
          if (cheap[0].sup() - cheap[0].inf() > 1e6 * wx) ++wide;
          const double y = 0.5 * t[1].inf() + 0.5 * t[1].sup();
          if (t[1].sup() - t[1].inf() <= 1e-9 * (1 + std::abs(y))) ++tight_y;
        }
  }
  EXPECT_GT(points, 100);
  EXPECT_GT(close, 20);
  EXPECT_GT(wide, points / 3); // (the cheap boxes of the wide brackets that are not close)
  EXPECT_GT(tight_y, points * 9 / 10);
  // A resultant too flat at its root for intervals: u (10^9 u^2 + 9), u = 3x - 1, has the one
  // real root 1/3, where intervals cannot tell its sign closer than 1e-7; its exact root,
  // made from the wide bracket (as the diagram's exact comparisons make it), has a wide
  // isolating interval, in which a double enclosure stops at 1e-6 (as a Voronoi vertex of the
  // cube-cylinder under polar1 did): exact bisection goes on.
  typedef B::Polynomial_1 P;
  const P u(Z(-1), Z(3));
  const auto flat = std::make_shared<const P>(u * (P(Z(1000000000)) * u * u + P(Z(9))));
  const B::Algebraic_x x(flat, 0.3, 0.4, CGAL::sign(B::evaluate(*flat, Q(3, 10))));
  EXPECT_GT(B::narrowed(x).interval.sup() - B::narrowed(x).interval.inf(), 1e-9);
  x.exact();
  const auto t = backend.tight_interval(Point(x, B::Y_formula(Q(0))));
  EXPECT_LT(Q(t[0].inf()), Q(1, 3));
  EXPECT_GT(Q(t[0].sup()), Q(1, 3));
  EXPECT_LE(t[0].sup() - t[0].inf(), std::ldexp(1.0 / 3, -40));
}

// A point of a graph y = -y0(x)/y1(x) (c = 0: a line, or a hyperbola) at a rational x keeps
// y as a formula, whose cheap enclosure can be a few ulps wide; the backend's to_interval()
// gives y as its rational value would (internal::to_interval): a point when y is a double,
// though the fraction's denominator is no power of two, else one ulp. The mesher rounds
// Voronoi vertices from these boxes (at a dyadic vertex of an isotropic mesh, a wider box
// took a stale violator's site an ulp off the vertex). Lines and hyperbolas through dyadic
// and non-dyadic points, at dyadic x and at thirds.
TEST(BisectorConicBackend, RationalPointsOfGraphsAreEnclosedAsTheirRationalY) {
  namespace B = AV::internal::bisector_conic;
  const AV::Bisector_conic_backend<K> backend;
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> D(-1000, 1000), S(0, 40);
  int doubles = 0, others = 0, wider = 0;
  for (int k = 0; k < 3000; ++k) {
    const Q x = Q(D(rng)) / (k % 4 == 3 ? Q(3) : Q(std::ldexp(1.0, S(rng))));
    Q y = Q(D(rng)) / Q(std::ldexp(1.0, S(rng)));
    if (k % 2) y += Q(1) / Q(3 * D(rng) | 1); // (seldom a double)
    // a x^2 + b x y + d x + e y + f = 0 through (x, y), e not a power of two
    const Q a = k % 3 ? Q(0) : Q(D(rng)), b = k % 3 ? Q(0) : Q(D(rng)), d(D(rng)), e(3 * (D(rng) | 1));
    if (b * x + e == 0) continue;
    const Q f = -(a * x * x + b * x * y + d * x + e * y);
    const Q l(f.denominator());
    auto z = [&l](const Q& v) { return (v * l).numerator(); };
    const std::array<Z, 6> c{{z(a), z(b), Z(0), z(d), z(e), z(f)}};
    const Point p(B::Algebraic_x(x), B::Y_formula(std::make_shared<const Conic>(c), 0));
    const std::pair<double, double> exact = AV::internal::to_interval(y);
    const auto t = backend.to_interval(p);
    EXPECT_EQ(std::make_pair(t[1].inf(), t[1].sup()), exact) << "k " << k;
    EXPECT_LE(Q(p.y_interval().inf()), y) << "k " << k;
    EXPECT_GE(Q(p.y_interval().sup()), y) << "k " << k;
    (exact.first == exact.second ? doubles : others) += 1;
    if (p.y_interval().sup() - p.y_interval().inf() > exact.second - exact.first) ++wider;
  }
  EXPECT_GT(doubles, 500);
  EXPECT_GT(others, 500);
  EXPECT_GT(wider, 500); // (else the test says nothing)
}

// The interval test that most lines fail (they keep one sign along the arc) agrees with the
// exact path: on the bisector arcs of random sites, for the wedge lines of each pair (with the
// enclosures of the wedge's rational forms, of which the lines are positive multiples), lines
// through a rational point next to an interior point of the arc (most of them cross it there),
// a line through a rational point next to its left end, and random lines (these with the
// enclosures of the line divided by 7). The exact line is asked only when the enclosures do
// not decide.
TEST(BisectorConicBackend, LineMeetsInteriorAgreesWithTheExactPath) {
  const AV::Bisector_conic_backend<K> backend;
  const std::vector<Site> s = random_sites(11, 8);
  const auto wedge_lines = CGAL::Anisotropic_voronoi_traits_2<K>().construct_wedge_lines_2_object();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> small(-9, 9);
  typedef std::array<FT, 3> Line;
  typedef std::array<CGAL::Interval_nt<>, 3> Enclosure;
  auto seventh = [](const Line& l) {
    Enclosure r;
    for (int i = 0; i < 3; ++i) r[i] = CGAL::Interval_nt<>(CGAL::to_interval(l[i] / 7));
    return r;
  };
  int cases = 0, meeting = 0, missing = 0, asked = 0, decided = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (const Arc& arc : bisector_arcs(s, a, b)) {
        if (arc.is_vertical()) continue; // (the filter is for curved arcs)
        std::vector<std::pair<Line, Enclosure>> lines;
        const AV::internal::Wedge_2<K> wedge(s[a], s[b]);
        for (int k : {0, 1}) lines.emplace_back(wedge_lines(s[a], s[b])[k], wedge.intervals(k));
        const Point q = backend.interior_point(arc); // rational x, and a y of q's branch
        const FT qx(q.x().rational_value()), qy(Q(q.y_interval().inf()));
        auto add = [&](const Line& l) { lines.emplace_back(l, seventh(l)); };
        for (int k = 0; k < 4; ++k) {
          const FT u(small(rng)), v(small(rng) | 1); // (v != 0: not vertical)
          add({u, v, -(u * qx + v * qy)}); // through (qx, qy), next to q
          add({FT(small(rng)), FT(small(rng)), FT(small(rng))});
        }
        const Point& e = arc.left();
        const FT ex(Q(e.x_interval().inf())), ey(Q(e.y_interval().sup()));
        add({FT(1), FT(1), -(ex + ey)}); // next to the left end
        auto no_conic = []() -> const std::array<FT, 6>& {
          ADD_FAILURE() << "the bisector backend asked for the conic";
          static const std::array<FT, 6> none{};
          return none;
        };
        for (const auto& le : lines) {
          const Line& l = le.first;
          if (l[0] == 0 && l[1] == 0) continue;
          auto line = [&]() -> const Line& { ++asked; return l; };
          AV::Bisector_conic_filter::set_exact_only(true);
          const bool exact = backend.line_meets_interior(le.second, line, arc, no_conic);
          AV::Bisector_conic_filter::set_exact_only(false);
          asked = 0;
          const bool filtered = backend.line_meets_interior(le.second, line, arc, no_conic);
          EXPECT_EQ(filtered, exact)
              << "sites " << a << ", " << b << ": line " << l[0] << " " << l[1] << " " << l[2];
          if (!filtered && asked == 0) ++decided;
          ++cases;
          ++(exact ? meeting : missing);
        }
      }
  EXPECT_GT(cases, 500);
  EXPECT_GT(meeting, 100);
  EXPECT_GT(missing, 100);
  EXPECT_GT(decided, missing / 2); // (most lines that miss it are told by the enclosures)
}

// Lines nearly parallel to a long arc, a little off it (as the sides of a wedge are to the
// Voronoi arc between its sites): the enclosures tell those that miss it without the exact
// path, where halving the arc's x-range alone would need pieces as narrow as their distance,
// far more than its 64; and a line that crosses it once, by its signs at the ends. One that
// crosses it twice goes to the exact path. All agree with the exact path.
TEST(BisectorConicBackend, LinesAlongAnArcAreToldByTheEnclosures) {
  const AV::Bisector_conic_backend<K> backend;
  typedef AV::Bisector_conic_backend<K>::Conic_coefficients C;
  typedef std::array<FT, 3> Line;
  const K::Iso_rectangle_2 box(KPoint(0, 0), KPoint(4, 4));
  auto arc = [&](const C& c) {
    std::vector<AV::Bisector_conic_backend<K>::Curve_or_point> parts;
    backend.clip_to_box(c, box, std::back_inserter(parts));
    EXPECT_EQ(parts.size(), 1u);
    return boost::get<Arc>(parts.at(0));
  };
  const FT d(1, 1000), e(1, 100);
  struct Case {
    C conic;
    Line line;
    bool meets, told; // (told: by the enclosures)
  };
  const C straight = {{0, 0, 0, -1, 3, FT(-1, 2)}}; // y = (x + 1/2) / 3, across the box
  const C circle = {{1, 0, 1, -4, 20, -17}};        // (x - 2)^2 + (y + 10)^2 = 121, y in [0.81, 1]
  const Line tangent = {{FT(913, 10000), 1, FT(-12284, 10000)}}; // near it at x = 3
  const std::vector<Case> cases = {
      {straight, {{-1, 3, FT(-1, 2) + d}}, false, true}, // parallel, on either side
      {straight, {{-1, 3, FT(-1, 2) - d}}, false, true},
      {straight, {{-1, FT(3) + d, FT(2) - (FT(3) + d) * FT(5, 6)}}, true, true}, // turned about (2, 5/6)
      {circle, {{tangent[0], 1, tangent[2] - d}}, false, true}, // above the arc: misses it
      {circle, {{tangent[0], 1, tangent[2] + e}}, true, false}, // lower: crosses it twice
  };
  auto no_conic = []() -> const std::array<FT, 6>& {
    ADD_FAILURE() << "the bisector backend asked for the conic";
    static const std::array<FT, 6> none{};
    return none;
  };
  for (const Case& c : cases) {
    const Arc a = arc(c.conic);
    std::array<CGAL::Interval_nt<>, 3> approx;
    for (int i = 0; i < 3; ++i) approx[i] = CGAL::Interval_nt<>(CGAL::to_interval(c.line[i]));
    int asked = 0;
    auto line = [&]() -> const Line& { ++asked; return c.line; };
    AV::Bisector_conic_filter::set_exact_only(true);
    EXPECT_EQ(backend.line_meets_interior(approx, line, a, no_conic), c.meets);
    AV::Bisector_conic_filter::set_exact_only(false);
    asked = 0;
    EXPECT_EQ(backend.line_meets_interior(approx, line, a, no_conic), c.meets);
    EXPECT_EQ(asked == 0, c.told) << "line " << c.line[0] << " " << c.line[1] << " " << c.line[2];
  }
}

// A Voronoi vertex of three sites, made as a crossing of the bisectors of (0, 1) and (1, 2),
// lies on the bisector of (0, 2), their sum: its sign there is zero without the exact path,
// and the exact path agrees.
TEST(BisectorConicTraits, ThirdBisectorVanishesAtAVertexWithoutTheExactPath) {
  const AV::Bisector_conic_backend<K> backend;
  const auto bis = CGAL::Anisotropic_voronoi_traits_2<K>().construct_bisector_coefficients_2_object();
  int vertices = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const std::vector<Site> s = random_sites(seed, 3);
    for (const Arc& a : bisector_arcs(s, 0, 1))
      for (const Arc& b : bisector_arcs(s, 1, 2))
        for (const auto& x : intersections(a, b)) {
          const Point& p = pt(crossing(x));
          if (p.x().rational) continue; // rational vertices are cheap anyway
          ++vertices;
          AV::Bisector_conic_filter::reset_failures();
          EXPECT_EQ(backend.sign_at(bis(s[0], s[2]), p), CGAL::ZERO);
          EXPECT_EQ(backend.sign_at(bis(s[2], s[0]), p), CGAL::ZERO);
          EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u) << "seed " << seed;
          AV::Bisector_conic_filter::set_exact_only(true);
          EXPECT_EQ(backend.sign_at(bis(s[0], s[2]), p), CGAL::ZERO);
          AV::Bisector_conic_filter::set_exact_only(false);
          EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u);
        }
  }
  EXPECT_GT(vertices, 3);
}

// The common points of the arcs of bisectors (i, j) and (k, l) of the sites s.
std::vector<Point> vertices_of(const std::vector<Site>& s, int i, int j, int k, int l) {
  std::vector<Point> r;
  for (const Arc& a : bisector_arcs(s, i, j))
    for (const Arc& b : bisector_arcs(s, k, l))
      for (const auto& x : intersections(a, b))
        if (!pt(crossing(x)).x().rational) r.push_back(pt(crossing(x)));
  return r;
}

// A Voronoi vertex of sites 0, 1, 2 reached through bisectors (0, 1) and (1, 2), and through
// (0, 2) and (0, 1): one pencil of conics, so one point without the exact path.
TEST(BisectorConicTraits, OneVertexThroughTwoPairsOfItsBisectorsWithoutTheExactPath) {
  int pairs = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const std::vector<Site> s = random_sites(seed, 3);
    const std::vector<Point> a = vertices_of(s, 0, 1, 1, 2), b = vertices_of(s, 0, 2, 0, 1);
    EXPECT_EQ(a.size(), b.size()) << "seed " << seed;
    for (const Point& p : a)
      for (const Point& q : b) {
        if (p.x_interval().sup() < q.x_interval().inf() || q.x_interval().sup() < p.x_interval().inf())
          continue;
        ++pairs;
        AV::Bisector_conic_filter::reset_failures();
        EXPECT_TRUE(p.x().same_pencil(q.x()));
        EXPECT_EQ(traits.compare_x_2_object()(p, q), CGAL::EQUAL) << "seed " << seed;
        EXPECT_EQ(traits.compare_xy_2_object()(q, p), CGAL::EQUAL) << "seed " << seed;
        EXPECT_EQ(AV::Bisector_conic_filter::failures(), 0u) << "seed " << seed;
        AV::Bisector_conic_filter::set_exact_only(true);
        EXPECT_EQ(traits.compare_xy_2_object()(p, q), CGAL::EQUAL) << "seed " << seed;
        AV::Bisector_conic_filter::set_exact_only(false);
        EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u);
      }
  }
  EXPECT_GT(pairs, 3);
}

// As a zone traversal meets it: the vertex p of sites 0, 1, 2 found on (0, 1) and (1, 2) ends
// a piece of the arc of (1, 2); the arcs of (0, 2) cross that piece at p (p's curves span
// (0, 2)): the crossing is p itself, found without the exact path, as the exact path finds it.
// With site 3 = site 2 moved by 2^-60, the vertex of (0, 1) and (1, 3) ending a piece of
// (1, 3) is not on (0, 2), although a crossing lies within 2^-60 of it: never taken for it.
TEST(BisectorConicTraits, AVertexMetAgainThroughAThirdBisector) {
  const FT tiny = FT(1) / FT(std::ldexp(1.0, 60));
  int met = 0, near = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::vector<Site> s = random_sites(seed, 3);
    s.push_back(Site(KPoint(s[2].point.x() + tiny, s[2].point.y()), s[2].metric));
    for (const Arc& a : bisector_arcs(s, 0, 1))
      for (const Arc& b : bisector_arcs(s, 1, 3))
        for (const auto& x : intersections(a, b)) {
          const Point p = pt(crossing(x));
          if (p.x().rational) continue;
          Arc left, right;
          traits.split_2_object()(b, p, left, right);
          for (const Arc& c : bisector_arcs(s, 0, 2)) {
            const auto found = intersections(c, left);
            for (const auto& y : found) {
              if (pt(crossing(y)).x_interval().sup() >= p.x_interval().inf() &&
                  pt(crossing(y)).x_interval().inf() <= p.x_interval().sup())
                ++near;
              EXPECT_NE(traits.compare_xy_2_object()(pt(crossing(y)), p), CGAL::EQUAL) << "seed " << seed;
            }
            AV::Bisector_conic_filter::set_exact_only(true);
            EXPECT_EQ(intersections(c, left).size(), found.size()) << "seed " << seed;
            AV::Bisector_conic_filter::set_exact_only(false);
          }
        }
    for (const Arc& a : bisector_arcs(s, 0, 1))
      for (const Arc& b : bisector_arcs(s, 1, 2))
        for (const auto& x : intersections(a, b)) {
          const Point p = pt(crossing(x));
          if (p.x().rational) continue;
          Arc left, right;
          traits.split_2_object()(b, p, left, right); // left ends at p
          for (const Arc& c : bisector_arcs(s, 0, 2)) {
            AV::Bisector_conic_filter::reset_failures();
            const auto found = intersections(c, left);
            const std::size_t failures = AV::Bisector_conic_filter::failures();
            for (const auto& y : found) {
              const Point& q = pt(crossing(y));
              if (traits.compare_xy_2_object()(q, p) != CGAL::EQUAL) continue;
              ++met;
              EXPECT_TRUE(q.x().shares_root(p.x())) << "seed " << seed;
              EXPECT_EQ(failures, 0u) << "seed " << seed;
              AV::Bisector_conic_filter::set_exact_only(true);
              int exact = 0;
              for (const auto& z : intersections(c, left))
                if (traits.compare_xy_2_object()(pt(crossing(z)), p) == CGAL::EQUAL) ++exact;
              AV::Bisector_conic_filter::set_exact_only(false);
              EXPECT_EQ(exact, 1) << "seed " << seed;
            }
          }
        }
  }
  EXPECT_GT(met, 3);
  EXPECT_GT(near, 3);
}

// Moving site 2 by 2^-60 makes a vertex of another pencil, with an x in an overlapping
// bracket: it must not be taken for the first one.
TEST(BisectorConicTraits, AVertexOfAnotherPencilIsAnotherPoint) {
  int pairs = 0;
  const FT tiny = FT(1) / FT(std::ldexp(1.0, 60));
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::vector<Site> s = random_sites(seed, 3);
    s.push_back(Site(KPoint(s[2].point.x() + tiny, s[2].point.y()), s[2].metric));
    const std::vector<Point> a = vertices_of(s, 0, 1, 1, 2), b = vertices_of(s, 0, 1, 1, 3);
    for (const Point& p : a)
      for (const Point& q : b) {
        if (p.x_interval().sup() < q.x_interval().inf() || q.x_interval().sup() < p.x_interval().inf())
          continue;
        ++pairs;
        EXPECT_FALSE(p.x().same_pencil(q.x()));
        const CGAL::Comparison_result c = traits.compare_x_2_object()(p, q);
        EXPECT_NE(c, CGAL::EQUAL) << "seed " << seed;
        AV::Bisector_conic_filter::set_exact_only(true);
        EXPECT_EQ(traits.compare_x_2_object()(p, q), c) << "seed " << seed;
        AV::Bisector_conic_filter::set_exact_only(false);
      }
  }
  EXPECT_GT(pairs, 3);
}

TEST(BisectorConicArrangement, AllBisectorsOfFewSitesMatchAlgebraicTraits) {
  const K::Iso_rectangle_2 box(KPoint(0, 0), KPoint(1, 1));
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Site> s = random_sites(seed, 4);
    const auto a = local_arrangement<AV::Algebraic_segment_backend<K>>(s, box);
    const auto b = local_arrangement<AV::Bisector_conic_backend<K>>(s, box);
    EXPECT_EQ(a, b) << "seed " << seed;
    EXPECT_GT(a[0], 4u);
  }
  const std::vector<Site> g = grid_sites(4, 3);
  EXPECT_EQ(local_arrangement<AV::Algebraic_segment_backend<K>>(g, box),
            local_arrangement<AV::Bisector_conic_backend<K>>(g, box));
}

template <class D>
std::array<std::size_t, 3> vef(const D& d) {
  return {{d.arrangement().number_of_vertices(), d.arrangement().number_of_edges(),
           d.arrangement().number_of_faces()}};
}

// Same V/E/F, same owners at exact sample points (on a 2^-10 grid, so some land on arcs),
// which are also the brute-force owners.
void expect_same_diagram(const std::vector<Site>& s, const boost::optional<K::Iso_rectangle_2>& box,
                         int samples = 300) {
  const Algebraic_diagram a(s.begin(), s.end(), box);
  const Conic_diagram b(s.begin(), s.end(), box);
  EXPECT_EQ(vef(a), vef(b));
  EXPECT_EQ(a.voronoi_vertices().size(), b.voronoi_vertices().size());
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> U(0, 1024);
  const K::Iso_rectangle_2& bb = a.box();
  for (int i = 0; i < samples; ++i) {
    const KPoint p(bb.xmin() + FT(U(rng), 1024) * (bb.xmax() - bb.xmin()),
                   bb.ymin() + FT(U(rng), 1024) * (bb.ymax() - bb.ymin()));
    const std::vector<std::size_t> o = b.locate(p);
    ASSERT_EQ(o, a.locate(p)) << p;
    ASSERT_EQ(o, brute_force_owners(s, p)) << p;
  }
}

TEST(BisectorConicDiagram, RandomMetrics) {
  for (unsigned seed : {1u, 2u}) expect_same_diagram(random_sites(seed, 16), boost::none);
}

TEST(BisectorConicDiagram, SmoothGridMetric) {
  expect_same_diagram(grid_sites(4, 6), K::Iso_rectangle_2(KPoint(0, 0), KPoint(1, 1)));
}

TEST(BisectorConicDiagram, MultiplicativelyWeighted) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Site> s;
  for (int i = 0; i < 12; ++i) {
    const FT c(r10(1 + 15 * U(rng)));
    s.emplace_back(KPoint(r10(U(rng)), r10(U(rng))), Metric(c, FT(0), c));
  }
  expect_same_diagram(s, boost::none);
}

TEST(BisectorConicDiagram, IdentityAndConstantMetricsGiveLineBisectors) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Site> id, aff;
  for (int i = 0; i < 20; ++i) {
    const KPoint p(r10(U(rng)), r10(U(rng)));
    id.emplace_back(p, Metric());
    aff.emplace_back(p, Metric(FT(4), FT(2), FT(2)));
  }
  expect_same_diagram(id, K::Iso_rectangle_2(KPoint(-1, -1), KPoint(2, 2)));
  expect_same_diagram(aff, K::Iso_rectangle_2(KPoint(-1, -1), KPoint(2, 2)));
}

// Mirror-image sites (p, M) and (sigma p, sigma M sigma) for the mirror y = x have a line pair
// for bisector, one line being the mirror: here (x - y)(3(x + y) - 8) and (x - y)(8(x + y) - 36),
// two curves with a common component (the bundled cube-cylinder domain has such pairs). The
// traits split each pair into its lines, so the two bisectors overlap along the mirror. (The
// true diagram of these sites cannot be built: lower_envelope_3 fails a precondition of
// Envelope_pm_dcel.h in CGAL 5.5, with either backend.) The loose diagram by insertion is
// checked against exact brute force on a 2^-6 grid, many samples on the mirror, where
// x + y < 2: beyond 3(x + y) = 8 sites 0 and 1 have orphans (the far quadrants of their line
// pair, which touch their cells at one point), which a loose diagram need not have.
TEST(BisectorConicDiagram, BisectorsSharingALine) {
  const std::vector<Site> s = {Site(KPoint(1, 0), Metric(FT(4), FT(0), FT(1))),
                               Site(KPoint(0, 1), Metric(FT(1), FT(0), FT(4))),
                               Site(KPoint(2, 0), Metric(FT(9), FT(0), FT(1))),
                               Site(KPoint(0, 2), Metric(FT(1), FT(0), FT(9)))};
  const AV::Bisector_conic_backend<K> backend;
  const Traits traits;
  auto bisector = [&](const Site& u, const Site& v) {
    std::vector<Traits::X_monotone_curve_2> parts;
    std::vector<AV::Bisector_conic_backend<K>::Curve_or_point> pieces;
    backend.clip_to_box(CGAL::Anisotropic_voronoi_traits_2<K>::Construct_bisector_coefficients_2()(u, v),
                        K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)), std::back_inserter(pieces));
    for (const auto& p : pieces)
      if (const auto* c = boost::get<Traits::X_monotone_curve_2>(&p)) parts.push_back(*c);
    return parts;
  };
  int overlaps = 0;
  for (const auto& a : bisector(s[0], s[1]))
    for (const auto& b : bisector(s[2], s[3])) {
      std::vector<boost::variant<std::pair<Traits::Point_2, Traits::Multiplicity>, Traits::X_monotone_curve_2>> r;
      traits.intersect_2_object()(a, b, std::back_inserter(r));
      for (const auto& x : r) overlaps += boost::get<Traits::X_monotone_curve_2>(&x) != nullptr;
    }
  EXPECT_EQ(overlaps, 1); // the mirror, from (-1, -1) to (3, 3)
  CGAL::Loose_anisotropic_voronoi_diagram_2<K> d(K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)));
  for (const Site& x : s) d.insert(x);
  int ties = 0;
  for (int i = 0; i <= 256; ++i)
    for (int j = 0; j <= 256; j += 4) {
      const KPoint p(FT(i, 64) - 1, FT(j, 64) - 1);
      if (p.x() + p.y() >= 2) continue;
      const std::vector<std::size_t> o = brute_force_owners(s, p);
      ASSERT_EQ(d.locate(p), o) << p;
      ties += o.size() > 1;
    }
  EXPECT_GT(ties, 20);
  EXPECT_EQ(d.locate(KPoint(FT(1, 2), FT(1, 2))), (std::vector<std::size_t>{0, 1}));
}

TEST(BisectorConicDiagram, DegenerateConfigurations) {
  // a circumcentre, four cocircular sites (a vertex of degree four), collinear sites
  // (parallel arcs), sites on the box boundary
  expect_same_diagram({Site(KPoint(0, 0), Metric()), Site(KPoint(2, 0), Metric()),
                       Site(KPoint(0, 2), Metric())},
                      K::Iso_rectangle_2(KPoint(-3, -3), KPoint(5, 5)));
  const std::vector<Site> square = {Site(KPoint(0, 0), Metric()), Site(KPoint(2, 0), Metric()),
                                    Site(KPoint(2, 2), Metric()), Site(KPoint(0, 2), Metric())};
  expect_same_diagram(square, K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)));
  const Conic_diagram d(square.begin(), square.end(), K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)));
  ASSERT_EQ(d.voronoi_vertices().size(), 1u);
  EXPECT_EQ(d.locate(KPoint(1, 1)), (std::vector<std::size_t>{0, 1, 2, 3}));
  std::vector<Site> line;
  for (int i = 0; i < 5; ++i) line.emplace_back(KPoint(i, 0), Metric());
  expect_same_diagram(line, K::Iso_rectangle_2(KPoint(-1, -1), KPoint(5, 1)));
  expect_same_diagram({Site(KPoint(0, 0), Metric(FT(1), FT(0), FT(9))),
                       Site(KPoint(1, FT(1, 2)), Metric()),
                       Site(KPoint(FT(1, 2), 1), Metric(FT(4), FT(1), FT(1)))},
                      K::Iso_rectangle_2(KPoint(0, 0), KPoint(1, 1)));
}

TEST(BisectorConicDiagram, ExactOnlyModeGivesTheSameDiagram) {
  const std::vector<Site> s = random_sites(1, 10);
  const Conic_diagram filtered(s.begin(), s.end());
  AV::Bisector_conic_filter::set_exact_only(true);
  AV::Bisector_conic_filter::reset_failures();
  const Conic_diagram exact(s.begin(), s.end());
  AV::Bisector_conic_filter::set_exact_only(false);
  EXPECT_GT(AV::Bisector_conic_filter::failures(), 1000u);
  EXPECT_EQ(vef(filtered), vef(exact));
  const Algebraic_diagram reference(s.begin(), s.end());
  EXPECT_EQ(vef(filtered), vef(reference));
  for (int i = 0; i <= 16; ++i) {
    const KPoint p(FT(i, 16), FT(16 - i, 16));
    EXPECT_EQ(filtered.locate(p), exact.locate(p));
  }
}

// Three sites around a point that is almost (2^-40 away from) a vertex of degree four, and
// the exactly degenerate configuration: the filter must fail and the answer stay exact.
TEST(BisectorConicDiagram, NearDegenerateInputsFallBackToExact) {
  const FT eps = FT(1) / FT(1099511627776.0); // 2^-40
  for (const FT& e : {FT(0), eps, -eps}) {
    const std::vector<Site> s = {Site(KPoint(0, 0), Metric()), Site(KPoint(2, 0), Metric()),
                                 Site(KPoint(2, 2 + e), Metric()),
                                 Site(KPoint(0, 2), Metric(FT(1) + e, FT(0), FT(1)))};
    AV::Bisector_conic_filter::reset_failures();
    expect_same_diagram(s, K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)), 100);
    EXPECT_GT(AV::Bisector_conic_filter::failures(), 0u) << e;
    const Conic_diagram d(s.begin(), s.end(), K::Iso_rectangle_2(KPoint(-1, -1), KPoint(3, 3)));
    EXPECT_EQ(d.voronoi_vertices().size(), e == 0 ? 1u : 2u) << e;
  }
}

}  // namespace
