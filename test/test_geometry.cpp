// Metrics (Section 2), exact predicates (Sections 5-6) and the constants of Theorem 11,
// checked against hand-computed values, the paper's numbers and double-precision
// recomputations away from ties.
#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/termination.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/arc_bounds.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_voronoi_traits_2<K> Traits;
typedef Traits::Metric_2 Metric;
typedef Traits::Site_2 Site;
typedef K::Point_2 Point;
typedef K::FT FT;
namespace AV = CGAL::Anisotropic_Voronoi_2;

// A metric with eigenvalues l1, l2 and first eigenvector at angle t, rounded to 2^-10.
Metric random_metric(std::mt19937& rng, double max_ratio) {
  std::uniform_real_distribution<double> U(0, 1);
  const double l2 = 1 + 9 * U(rng), l1 = l2 * (1 + (max_ratio - 1) * U(rng)), t = M_PI * U(rng);
  const double c = std::cos(t), s = std::sin(t);
  auto r = [](double v) { return std::round(v * 1024) / 1024; };
  return Metric::from_doubles(r(c * c * l1 + s * s * l2), r(c * s * (l1 - l2)),
                              r(s * s * l1 + c * c * l2));
}

double angle_deg(const Metric& M, const Point& a, const Point& b, const Point& c) {
  const K::Vector_2 u = b - a, v = c - a;
  const double d = CGAL::to_double(M.inner_product(u, v));
  return std::acos(d / std::sqrt(CGAL::to_double(M.squared_length(u)) *
                                 CGAL::to_double(M.squared_length(v)))) * 180 / M_PI;
}

TEST(Metric, DoublesAreConvertedExactly) {
  const Metric M = Metric::from_doubles(0.1, 0.0, 0.3);
  EXPECT_EQ(M.m11(), FT(0.1));
  EXPECT_NE(M.m11(), FT(1) / FT(10)); // 0.1 is not 1/10 in binary: no silent rounding
  EXPECT_EQ(M.m22(), FT(0.3));
}

TEST(Metric, RejectsBadTensorsWithNamedItem) {
  EXPECT_THROW(Metric(FT(0), FT(0), FT(1)), AV::Invalid_metric_error);
  EXPECT_THROW(Metric(FT(1), FT(1), FT(1)), AV::Invalid_metric_error);   // det 0
  EXPECT_THROW(Metric(FT(-1), FT(0), FT(-1)), AV::Invalid_metric_error); // negative definite
  EXPECT_THROW(Metric::from_doubles(1, 0.5, 0.25, 1), AV::Invalid_metric_error); // asymmetric
  EXPECT_THROW(Metric::from_doubles(std::nan(""), 0, 1), AV::Invalid_metric_error);
  EXPECT_THROW(Metric::from_doubles(std::numeric_limits<double>::infinity(), 0, 1),
               AV::Invalid_metric_error);
  // Nearly singular, where no interval in doubles tells the sign of det = m22 - 1:
  // decided exactly, with the same answer as the rational determinant.
  const FT e = FT(1) / FT(1LL << 40) / FT(1LL << 40); // 2^-80
  EXPECT_NO_THROW(Metric(FT(1), FT(1), FT(1) + e));
  EXPECT_THROW(Metric(FT(1), FT(1), FT(1) - e), AV::Invalid_metric_error);
  EXPECT_THROW(Metric(FT(1) + e, FT(1) + e, FT(1) + e), AV::Invalid_metric_error); // det 0
  EXPECT_NO_THROW(Metric(e * e, FT(0), FT(1)));
  EXPECT_THROW(Metric(-e * e, FT(0), FT(1)), AV::Invalid_metric_error);
  try {
    Metric(FT(1), FT(2), FT(1), "metric of site 7");
    FAIL();
  } catch (const AV::Invalid_metric_error& e) {
    EXPECT_NE(std::string(e.what()).find("site 7"), std::string::npos);
  }
}

TEST(Metric, SquaredDistanceByHand) {
  const Metric M(FT(2), FT(1), FT(3));
  // (3,-1)^T M (3,-1) = 2*9 + 2*1*3*(-1) + 3*1 = 15
  EXPECT_EQ(M.squared_distance(Point(4, 1), Point(1, 2)), FT(15));
  EXPECT_EQ(M.determinant(), FT(5));
}

TEST(RelativeDistortion, ExactTestAgainstKnownValue) {
  const Metric I, D(FT(4), FT(0), FT(1)); // tau(I, D) = 2
  EXPECT_TRUE(CGAL::relative_distortion_at_most(I, D, FT(4)));
  EXPECT_FALSE(CGAL::relative_distortion_at_most(I, D, FT(399) / FT(100)));
  EXPECT_NEAR(CGAL::relative_distortion(I, D), 2.0, 1e-12);
  EXPECT_NEAR(CGAL::relative_distortion(D, I), 2.0, 1e-12);
  EXPECT_TRUE(CGAL::relative_distortion_at_most(D, D, FT(1)));
}

TEST(RelativeDistortion, ExactTestMatchesDoubleValue) {
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Metric A = random_metric(rng, 100), B = random_metric(rng, 100);
    const double t = CGAL::relative_distortion(A, B);
    ASSERT_GE(t, 1.0);
    EXPECT_TRUE(CGAL::relative_distortion_at_most(A, B, FT(t * t * (1 + 1e-9))));
    EXPECT_FALSE(CGAL::relative_distortion_at_most(A, B, FT(t * t * (1 - 1e-9))));
  }
}

TEST(Bisector, CoefficientsAgreeWithDistanceComparison) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  Traits tr;
  for (int i = 0; i < 200; ++i) {
    const Site u(Point(U(rng), U(rng)), random_metric(rng, 100)),
        v(Point(U(rng), U(rng)), random_metric(rng, 100));
    const auto c = tr.construct_bisector_coefficients_2_object()(u, v);
    const Point p(U(rng), U(rng));
    const FT x = p.x(), y = p.y();
    const FT f = c[0] * x * x + c[1] * x * y + c[2] * y * y + c[3] * x + c[4] * y + c[5];
    EXPECT_EQ(CGAL::sign(f), CGAL::sign(u.squared_distance(p) - v.squared_distance(p)));
    EXPECT_EQ(tr.compare_anisotropic_distance_2_object()(u, v, p),
              CGAL::Comparison_result(CGAL::sign(f)));
    // Each paraboloid's polynomial is the squared distance itself, exactly.
    const auto du = tr.construct_squared_distance_coefficients_2_object()(u);
    EXPECT_EQ(du[0] * x * x + du[1] * x * y + du[2] * y * y + du[3] * x + du[4] * y + du[5],
              u.squared_distance(p));
  }
}

// The loose diagram's exact bisectors: differences of paraboloids kept as integers over a
// common denominator, against the same differences in rationals.
TEST(IntegerConic, ContentIsTheGcd) {
  std::mt19937 rng(11);
  for (int i = 0; i < 20000; ++i) {
    AV::internal::Integer_conic_coefficients z;
    for (CGAL::Gmpz& x : z) { // zeros, signs, shared powers of two and odd factors
      const long v = rng() % 4 == 0 ? 0 : long(rng() % 2001) - 1000;
      x = CGAL::Gmpz(v) * CGAL::Gmpz(long(1) << (rng() % 40)) * CGAL::Gmpz(long(rng() % 3 + 1));
    }
    CGAL::Gmpz g(0);
    for (const CGAL::Gmpz& x : z) mpz_gcd(g.mpz(), g.mpz(), x.mpz());
    ASSERT_EQ(CGAL::Gmpz(AV::internal::content(z)), g);
    const AV::internal::Integer_conic_coefficients p = AV::internal::primitive(z);
    for (int k = 0; k < 6; ++k) ASSERT_EQ(g == 0 ? z[k] : p[k] * g, z[k]);
  }
}

// A rational with a dyadic, decimal or odd denominator.
FT random_rational(std::mt19937& rng) {
  const long n = long(rng() % 200001) - 100000;
  const long d[] = {1L << (rng() % 50), 1000, 3 * 7 * 11, 1L << 20};
  return FT(n) / FT(d[rng() % 4]);
}

TEST(IntegerConic, DifferencesAgreeWithRationalOnes) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-1, 1);
  Traits tr;
  for (int i = 0; i < 300; ++i) {
    std::array<FT, 6> u, v;
    if (i % 2 == 0) { // paraboloids of sites
      u = tr.construct_squared_distance_coefficients_2_object()(
          Site(Point(U(rng), U(rng)), random_metric(rng, 100)));
      v = tr.construct_squared_distance_coefficients_2_object()(
          Site(Point(U(rng), U(rng)), random_metric(rng, 100)));
    } else { // any rational conics, some coefficients equal or zero
      for (int k = 0; k < 6; ++k) {
        u[k] = rng() % 5 == 0 ? FT(0) : random_rational(rng);
        v[k] = rng() % 5 == 0 ? u[k] : random_rational(rng);
      }
      if (u == v) v[5] += 1;
    }
    const std::array<FT, 6> diff = tr.construct_bisector_coefficients_2_object()(u, v);
    const AV::internal::Integer_conic_coefficients z = AV::internal::primitive_difference(
        AV::internal::scaled_integer_conic(u), AV::internal::scaled_integer_conic(v));
    // Both primitive with the signs of u - v: the same integers.
    EXPECT_EQ(z, AV::internal::primitive_integer_coefficients(diff));
    EXPECT_EQ(CGAL::Gmpz(AV::internal::content(z)), 1);
    // Asked for its sign, the same integers times that sign, the first non-zero one positive.
    CGAL::Sign sign = CGAL::ZERO;
    const AV::internal::Integer_conic_coefficients w = AV::internal::primitive_difference(
        AV::internal::scaled_integer_conic(u), AV::internal::scaled_integer_conic(v), &sign);
    ASSERT_NE(sign, CGAL::ZERO);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(w[k], z[k] * int(sign));
    const auto first = std::find_if(w.begin(), w.end(), [](const CGAL::Gmpz& c) { return c != 0; });
    ASSERT_NE(first, w.end());
    EXPECT_GT(*first, 0);
    for (int j = 0; j < 5; ++j) { // and the same signs at points
      const FT x = random_rational(rng), y = random_rational(rng);
      const FT f = diff[0] * x * x + diff[1] * x * y + diff[2] * y * y + diff[3] * x +
                   diff[4] * y + diff[5];
      const FT g = FT(z[0]) * x * x + FT(z[1]) * x * y + FT(z[2]) * y * y + FT(z[3]) * x +
                   FT(z[4]) * y + FT(z[5]);
      EXPECT_EQ(CGAL::sign(g), CGAL::sign(f));
    }
  }
}

TEST(IntegerConic, SquaredDistanceAgreesWithTheTraits) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1, 1);
  Traits tr;
  for (int i = 0; i < 500; ++i) {
    const Site w = i % 2 == 0 ? Site(Point(U(rng), U(rng)), random_metric(rng, 100))
                              : Site(Point(random_rational(rng), random_rational(rng)),
                                     Metric(1 + CGAL::abs(random_rational(rng)),
                                            random_rational(rng) / (1 << 20),
                                            1 + CGAL::abs(random_rational(rng))));
    const std::array<FT, 6> c = tr.construct_squared_distance_coefficients_2_object()(w);
    const AV::internal::Scaled_integer_conic z = AV::internal::scaled_squared_distance(
        w.metric.m11(), w.metric.m12(), w.metric.m22(), w.point.x(), w.point.y());
    ASSERT_GT(z.d, 0);
    for (int k = 0; k < 6; ++k) {
      ASSERT_EQ(FT(z.p[k]) / FT(z.d), c[k]) << "coefficient " << k << " of site " << i;
      // an enclosure of n / d from the integers, as tight as from the rational (one ulp)
      const std::pair<double, double> v = AV::internal::to_interval(z.p[k].mpz(), z.d.mpz());
      EXPECT_LE(FT(v.first), c[k]);
      EXPECT_GE(FT(v.second), c[k]);
      EXPECT_TRUE(v.first == v.second || std::nextafter(v.first, v.second) == v.second);
      if (i % 2 == 0) { // dyadic
        EXPECT_EQ(v, AV::internal::to_interval(c[k]));
      }
    }
  }
}

// The wedge lines come from integers: positive multiples of the forms of Definition 2.
TEST(Wedge, LinesArePositiveMultiplesOfTheForms) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1, 1);
  auto site = [&](int i) {
    return i % 2 == 0 ? Site(Point(U(rng), U(rng)), random_metric(rng, 100))
                      : Site(Point(random_rational(rng), random_rational(rng)),
                             Metric(1 + CGAL::abs(random_rational(rng)),
                                    random_rational(rng) / (1 << 20),
                                    1 + CGAL::abs(random_rational(rng))));
  };
  const auto lines = Traits().construct_wedge_lines_2_object();
  for (int i = 0; i < 500; ++i) {
    const Site v = site(i), w = site(i / 2);
    if (v.point == w.point) continue;
    const auto l = lines(v, w);
    for (int k : {0, 1}) {
      const Site &a = k == 0 ? v : w, &b = k == 0 ? w : v;
      const FT dx = b.point.x() - a.point.x(), dy = b.point.y() - a.point.y();
      const FT gx = a.metric.m11() * dx + a.metric.m12() * dy,
               gy = a.metric.m12() * dx + a.metric.m22() * dy;
      const std::array<FT, 3> f = {{gx, gy, -(gx * a.point.x() + gy * a.point.y())}};
      const int j = f[0] != 0 ? 0 : 1; // (M is positive definite: g != 0)
      ASSERT_NE(f[j], 0);
      const FT lambda = l[k][j] / f[j];
      EXPECT_GT(lambda, 0) << "pair " << i;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(l[k][c], lambda * f[c]) << "pair " << i << " form " << k;
    }
  }
}

TEST(Bisector, TieIsEqual) {
  const Site u(Point(0, 0), Metric()), v(Point(2, 0), Metric(FT(4), FT(0), FT(4)));
  // d_u = |p|, d_v = 2|p - v|: at p = (4/3, 0), 4/3 = 2 * 2/3.
  EXPECT_EQ(Traits().compare_anisotropic_distance_2_object()(u, v, Point(FT(4) / 3, 0)),
            CGAL::EQUAL);
}

TEST(Wedge, OpenStripForIdentity) {
  const Site v(Point(0, 0), Metric()), w(Point(1, 0), Metric());
  Traits::Has_on_wedge_2 in = Traits().has_on_wedge_2_object();
  EXPECT_TRUE(in(v, w, Point(FT(1) / 2, 100)));
  EXPECT_FALSE(in(v, w, Point(FT(3) / 2, 0)));
  EXPECT_FALSE(in(v, w, Point(0, 5))); // the wedge is open
  EXPECT_FALSE(in(v, w, Point(1, -5)));
}

TEST(Wedge, AnisotropicAnglesAreMeasuredByEachSite) {
  // For v with M_v = diag(1, 4) the angle q v w is acute iff (q - v)^T M_v (w - v) > 0.
  const Site v(Point(0, 0), Metric(FT(1), FT(0), FT(4))), w(Point(1, 1), Metric());
  Traits::Has_on_wedge_2 in = Traits().has_on_wedge_2_object();
  // q = (5, -1): from v, (5,-1).M.(1,1) = 5 - 4 = 1 > 0; from w, (4,-2).(-1,-1) = -2 < 0.
  EXPECT_FALSE(in(v, w, Point(5, -1)));
  // q = (1, 0): from v, 1 > 0; from w, (0,-1).(-1,-1) = 1 > 0.
  EXPECT_TRUE(in(v, w, Point(1, 0)));
  // q = (4, -1) from v: 4 - 4 = 0, on the boundary line.
  EXPECT_FALSE(in(v, w, Point(4, -1)));
}

TEST(Orientation, MatchesKernel) {
  Traits::Orientation_2 o = Traits().orientation_2_object();
  EXPECT_EQ(o(Point(0, 0), Point(1, 0), Point(0, 1)), CGAL::LEFT_TURN);
  EXPECT_EQ(o(Point(0, 0), Point(0, 1), Point(1, 0)), CGAL::RIGHT_TURN);
  EXPECT_EQ(o(Point(0, 0), Point(1, 1), Point(3, 3)), CGAL::COLLINEAR);
}

TEST(Quality, EquilateralInTheMetric) {
  // Under M = diag(1, 3) the triangle (0,0), (2,0), (1,1) has three sides of squared length 4.
  Traits::Has_angle_below_2 below = Traits().has_angle_below_2_object();
  const Metric M(FT(1), FT(0), FT(3));
  const Point a(0, 0), b(2, 0), c(1, 1);
  const FT sin2_60 = FT(3) / 4, eps = FT(1) / 1000000;
  EXPECT_FALSE(below(M, a, b, c, sin2_60));      // the angles are exactly 60 degrees
  EXPECT_TRUE(below(M, a, b, c, sin2_60 + eps));
  // Under the identity the same triangle has angles 45, 45, 90.
  EXPECT_FALSE(below(Metric(), a, b, c, FT(1) / 2));
  EXPECT_TRUE(below(Metric(), a, b, c, FT(1) / 2 + eps));
  EXPECT_TRUE(below(Metric(), a, b, Point(4, 0), FT(0) + eps)); // degenerate
}

TEST(Quality, MatchesDoubleAnglesAwayFromTies) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  Traits::Has_angle_below_2 below = Traits().has_angle_below_2_object();
  const double bound = 20;
  const FT sin2(std::pow(std::sin(bound * M_PI / 180), 2));
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Metric M = random_metric(rng, 100);
    const Point a(U(rng), U(rng)), b(U(rng), U(rng)), c(U(rng), U(rng));
    const double m = std::min({angle_deg(M, a, b, c), angle_deg(M, b, c, a), angle_deg(M, c, a, b)});
    if (std::abs(m - bound) < 1e-6) continue;
    EXPECT_EQ(below(M, a, b, c, sin2), m < bound) << m;
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

TEST(Termination, PaperConstants) {
  EXPECT_NEAR(AV::gamma_from_angle_bound(0), 1.1278, 1e-4);
  EXPECT_NEAR(AV::gamma_from_angle_bound(10), 1.0629, 1e-4);
  EXPECT_NEAR(AV::gamma_from_angle_bound(20), 1.00385, 1e-5);
  EXPECT_NEAR(AV::max_angle_bound_degrees(), 20.7048, 1e-4);
  EXPECT_NEAR(AV::input_angle_bound_degrees(AV::gamma_from_angle_bound(0)), 78.99, 1e-2);
  EXPECT_NEAR(AV::input_angle_bound_degrees(AV::gamma_from_angle_bound(10)), 68.79, 1e-2);
  EXPECT_NEAR(AV::input_angle_bound_degrees(AV::gamma_from_angle_bound(20)), 60.51, 1e-2);
  // gamma is a root of Theorem 11's equation.
  for (double t : {0.0, 5.0, 10.0, 15.0, 20.0}) {
    const double g = AV::gamma_from_angle_bound(t), g4 = std::pow(g, 4);
    EXPECT_NEAR(g4 * g4 + 2 * g4 * std::sqrt(g * g + 1) * std::sin(t * M_PI / 180) - g4 - 1, 0,
                1e-12);
  }
  EXPECT_THROW(AV::gamma_from_angle_bound(21), AV::Error);
  EXPECT_THROW(AV::gamma_from_angle_bound(-1), AV::Error);
}

TEST(Termination, InputAngleConditionMatchesDoubleAngles) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1, 1);
  Traits::Satisfies_input_angle_condition_2 ok = Traits().satisfies_input_angle_condition_2_object();
  for (double theta : {0.0, 10.0, 20.0}) {
    const double g = AV::gamma_from_angle_bound(theta), need = AV::input_angle_bound_degrees(g);
    const FT g2(g * g);
    for (int i = 0; i < 1000; ++i) {
      const Metric M = random_metric(rng, 10);
      const Point o(0, 0), a(U(rng), U(rng)), b(U(rng), U(rng));
      const double angle = angle_deg(M, o, a, b);
      if (std::abs(angle - need) < 1e-6) continue;
      EXPECT_EQ(ok(M, o, a, b, g2), angle >= need) << angle << " vs " << need;
    }
  }
}

// The search of the loose diagram asks whether g < 0 somewhere on a curve inside a box.
// On the unit circle near (0.7, 0.7), x + y >= 1.4 in the box [0.6, 0.8]^2 although the
// box has corners where x + y = 1.2: only the curve's part of the box counts.
// A conic with random rational coefficients, and its exact value at (X, Y).
std::array<FT, 6> random_conic(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-10, 10);
  std::array<FT, 6> f;
  for (FT& c : f) c = FT(U(rng)) / 3;
  return f;
}
FT conic_value(const std::array<FT, 6>& f, const FT& X, const FT& Y) {
  return f[0] * X * X + f[1] * X * Y + f[2] * Y * Y + f[3] * X + f[4] * Y + f[5];
}

// The filters compute in Interval_nt<false> under an Upward_rounding: their enclosures must
// hold in whatever rounding mode the caller left, and that mode must come back.
TEST(ArcBounds, EnclosuresHoldInEveryRoundingMode) {
  namespace I = AV::internal;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-10, 10);
  int misses = 0, changed = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int k = 0; k < 2000; ++k) {
      const std::array<FT, 6> f = random_conic(rng);
      const I::Interval_conic fi = I::interval_conic(f);
      const double x = U(rng), y = U(rng);
      const FT exact = conic_value(f, FT(x), FT(y));
      CGAL::FPU_set_cw(mode);
      const I::Interval v = I::evaluate(fi, I::Interval_box{I::Interval(x), I::Interval(y)});
      if (CGAL::FPU_get_cw() != mode) ++changed;
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      if (!(FT(v.inf()) <= exact && exact <= FT(v.sup()))) ++misses;
    }
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(changed, 0);
}

// The same over boxes: the value at exact points of the box (corners, centre, random dyadic
// points) lies in the enclosure, in every rounding mode, and the enclosure is no wider than
// the Taylor form at the centre evaluated term by term in CGAL's own intervals.
TEST(ArcBounds, EnclosuresOverBoxesHoldAndAreTight) {
  namespace I = AV::internal;
  typedef CGAL::Interval_nt<true> CI;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-10, 10), W(0, 1);
  int misses = 0, wider = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int k = 0; k < 500; ++k) {
      const std::array<FT, 6> f = random_conic(rng);
      const I::Interval_conic fi = I::interval_conic(f);
      const double x = U(rng), y = U(rng), w = std::ldexp(W(rng), -(k % 30)), h = std::ldexp(W(rng), -(k % 7));
      const I::Interval_box b{I::Interval(x, x + w), I::Interval(y, y + h)};
      CGAL::FPU_set_cw(mode);
      const I::Interval v = I::evaluate(fi, b);
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      std::vector<std::pair<FT, FT>> points = {{FT(x), FT(y)}, {FT(x) + FT(w), FT(y)},
                                               {FT(x), FT(y) + FT(h)}, {FT(x) + FT(w), FT(y) + FT(h)}};
      for (int i = 0; i < 8; ++i) points.emplace_back(FT(x) + FT(w) * FT(W(rng)), FT(y) + FT(h) * FT(W(rng)));
      for (const auto& p : points) {
        const FT e = conic_value(f, p.first, p.second);
        if (!(FT(v.inf()) <= e && e <= FT(v.sup()))) ++misses;
      }
      const double x0 = (b.x.inf() + b.x.sup()) / 2, y0 = (b.y.inf() + b.y.sup()) / 2;
      const CI X(x0), Y(y0), dx = CI(b.x.inf(), b.x.sup()) - X, dy = CI(b.y.inf(), b.y.sup()) - Y;
      const CI A = fi[0], B = fi[1], C = fi[2], D = fi[3], E = fi[4], F = fi[5];
      const CI taylor = A * X * X + B * X * Y + C * Y * Y + D * X + E * Y + F +
                        (2 * A * X + B * Y + D) * dx + (B * X + 2 * C * Y + E) * dy +
                        A * CGAL::square(dx) + B * dx * dy + C * CGAL::square(dy);
      // (up to rounding: the two sum the same terms in different orders)
      const double slack = 1e-13 * (std::abs(taylor.inf()) + std::abs(taylor.sup()));
      if (v.sup() - v.inf() > (taylor.sup() - taylor.inf()) + slack) ++wider;
    }
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(wider, 0);
}

// internal::to_interval of a Gmpq (without MPFR) against CGAL's (MPFR, correctly rounded):
// both enclose q exactly, in every rounding mode, with the same width (a point exactly when q
// is a double, else one ulp), on doubles, thirds, sevenths of huge and tiny numbers, numbers
// beyond the normal doubles, and dyadic numbers of more than 53 bits (a double plus a much
// smaller one: no division).
TEST(ArcBounds, RationalIntervalsWithoutMpfrAreTight) {
  namespace I = AV::internal;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<int> E(-320, 320), D(1, 9);
  int points = 0, wide = 0, misses = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int k = 0; k < 3000; ++k) {
      FT q = FT(std::ldexp(U(rng), E(rng) / (k % 3 == 0 ? 1 : 4))) / D(rng) * (k % 5 == 0 ? FT(std::ldexp(1.0, 600)) : FT(1));
      if (k % 7 == 0) q = FT(std::ldexp(U(rng), E(rng) / 4)) * (1 + FT(std::ldexp(U(rng), -60)));
      CGAL::FPU_set_cw(mode);
      const std::pair<double, double> ours = I::to_interval(q);
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      const std::pair<double, double> cgal = CGAL::to_interval(q);
      if (!(FT(ours.first) <= q && q <= FT(ours.second))) ++misses;
      EXPECT_EQ(ours.first == ours.second, cgal.first == cgal.second) << q;
      if (cgal.first != cgal.second && std::isfinite(cgal.second) && cgal.first != 0 && cgal.second != 0) {
        EXPECT_LE(ours.second - ours.first, 2 * (cgal.second - cgal.first)) << q;
      }
      (ours.first == ours.second ? points : wide) += 1;
    }
  EXPECT_EQ(misses, 0);
  EXPECT_GT(points, 1000);
  EXPECT_GT(wide, 1000);
}

// sqrt_upward (no switch of the rounding mode): lo^2 <= x <= hi^2 exactly, with hi the
// rounded-up root and lo the double below it, on squares of doubles (exact roots), on
// doubles that are not squares, tiny and huge ones, and intervals reaching below 0.
TEST(ArcBounds, UpwardRoundingNestsPerThreadAndRestores) {
  namespace I = AV::internal;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD}) {
    CGAL::FPU_set_cw(mode);
    CGAL::FPU_CW_t inside, nested, after_nested, after_throw, in_thread, thread_after;
    {
      const I::Upward_rounding outer;
      inside = CGAL::FPU_get_cw();
      {
        const I::Upward_rounding inner;
        nested = CGAL::FPU_get_cw();
      }
      after_nested = CGAL::FPU_get_cw();
      try {
        const I::Upward_rounding inner;
        throw 1;
      } catch (int) {
      }
      after_throw = CGAL::FPU_get_cw();
      std::thread([&] { // another thread has its own scopes
        CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
        {
          const I::Upward_rounding own;
          in_thread = CGAL::FPU_get_cw();
        }
        thread_after = CGAL::FPU_get_cw();
      }).join();
    }
    const CGAL::FPU_CW_t restored = CGAL::FPU_get_cw();
    try {
      const I::Upward_rounding outer;
      throw 1;
    } catch (int) {
    }
    const CGAL::FPU_CW_t restored_after_throw = CGAL::FPU_get_cw();
    CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
    for (CGAL::FPU_CW_t m : {inside, nested, after_nested, after_throw, in_thread})
      EXPECT_EQ(m, CGAL_FE_UPWARD) << mode;
    EXPECT_EQ(thread_after, CGAL_FE_TONEAREST);
    EXPECT_EQ(restored, mode);
    EXPECT_EQ(restored_after_throw, mode);
  }
}

TEST(ArcBounds, SquareRootsWithoutSwitchingTheRoundingMode) {
  namespace I = AV::internal;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0, 1);
  std::uniform_int_distribution<int> E(-1000, 1000);
  int misses = 0, loose = 0;
  for (int k = 0; k < 20000; ++k) {
    double r = std::ldexp(U(rng), E(rng) / 2);
    const double x = k % 3 == 0 ? r * r : std::ldexp(U(rng), E(rng)); // (r * r rounded: a double)
    if (!(x > 0) || !std::isfinite(x)) continue;
    const double below = k % 5 == 0 ? -x : x / 2;
    I::Fast_interval s;
    {
      const I::Upward_rounding upward;
      s = I::sqrt_upward(I::Fast_interval(below, x));
    }
    const FT hi(s.sup()), lo(s.inf());
    if (!(hi * hi >= FT(x))) ++misses;
    if (below > 0 && !(lo * lo <= FT(below))) ++misses;
    if (below <= 0 && s.inf() != 0) ++misses;
    const double exact_hi = std::sqrt(x); // to nearest: within an ulp of the rounded-up root
    if (s.sup() != exact_hi && std::nextafter(exact_hi, 2 * exact_hi) != s.sup()) ++loose;
  }
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(loose, 0);
  EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
}

TEST(ArcBounds, NegativeOnTheCurveInsideABox) {
  using AV::internal::Interval;
  const AV::internal::Interval_conic circle = {{1, 0, 1, 0, 0, -1}};
  const AV::internal::Interval_box b{Interval(0.6, 0.8), Interval(0.6, 0.8)};
  auto line = [](double c) { return AV::internal::Interval_conic{{0, 0, 0, 1, 1, -c}}; };
  EXPECT_FALSE(AV::internal::may_be_negative_on(&circle, line(1.3), b));
  EXPECT_TRUE(AV::internal::may_be_negative_on(nullptr, line(1.3), b)); // the box alone
  EXPECT_TRUE(AV::internal::may_be_negative_on(&circle, line(1.41), b)); // (0.8, 0.6): 1.4
}

// A random circle (its squares exact in doubles), line g = gx x + gy y + gc and box, and the
// values of g at rational points of the circle in the box, for the tests of the filters.
struct Circle_line_box {
  double cx, cy, r, gx, gy, gc, x0, y0, w;
  AV::internal::Interval_conic circle, g;
  AV::internal::Interval_box b;
  explicit Circle_line_box(std::mt19937& rng) {
    using AV::internal::Interval;
    std::uniform_real_distribution<double> U(-1, 1);
    auto q = [](double v) { return std::round(v * 1024) / 1024; };
    cx = q(U(rng) / 4), cy = q(U(rng) / 4), r = q(0.5 + U(rng) / 4);
    gx = U(rng), gy = U(rng), gc = U(rng) / 2;
    x0 = U(rng), y0 = U(rng), w = (U(rng) + 1.5) / 4;
    circle = {{1, 0, 1, -2 * cx, -2 * cy, cx * cx + cy * cy - r * r}};
    g = {{0, 0, 0, gx, gy, gc}};
    b = {Interval(x0, x0 + w), Interval(y0, y0 + w)};
  }
  // Calls f with the exact value of g at each point p = (cx, cy) + r ((1 - t^2), 2t) / (1 + t^2)
  // (t = k / 100, |k| <= 400, and its mirror image in x) in the box, until f returns false.
  template <class F> void for_each_value_on_the_arc(F f) const {
    for (int k = -400; k <= 400; ++k)
      for (int sign : {1, -1}) {
        const FT t(k, 100), d = 1 + t * t;
        const FT px = FT(cx) + sign * FT(r) * (1 - t * t) / d, py = FT(cy) + FT(r) * 2 * t / d;
        if (px < FT(x0) || px > FT(x0 + w) || py < FT(y0) || py > FT(y0 + w)) continue;
        if (!f(FT(gx) * px + FT(gy) * py + FT(gc))) return;
      }
  }
};

// Against exact points of circles: where the test says "not negative", no rational point
// of the circle in the box has g < 0; and some answers are "not negative".
TEST(ArcBounds, NegativeOnTheCurveMatchesExactCirclePoints) {
  std::mt19937 rng(5);
  int certain = 0, wrong = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Circle_line_box c(rng);
    if (AV::internal::may_be_negative_on(&c.circle, c.g, c.b)) continue;
    ++certain;
    c.for_each_value_on_the_arc([&](const FT& v) {
      if (v >= 0) return true;
      ++wrong;
      return false;
    });
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(certain, 30);
}

// A long flat arc of the circle x^2 + (y + 10)^2 = 100 and a line below it across the arc's
// box: g > 0 on the arc, though not on the box. Only a member of the pencil tells (no halving
// at depth 0); a line that meets the arc in the box is certified for neither sign.
TEST(ArcBounds, PencilCertifiesALineBesideALongArc) {
  using AV::internal::Interval;
  const AV::internal::Interval_conic f = {{1, 0, 1, 0, 20, 0}};
  const AV::internal::Interval_box b{Interval(-1, 1), Interval(-0.0625, 0.015625)};
  auto below = [](double c) { return AV::internal::Interval_conic{{0, 0, 0, 0, 1, c}}; };
  const AV::internal::Upward_rounding upward;
  EXPECT_LT(AV::internal::evaluate_upward(below(0.0546875), b).inf(), 0);
  EXPECT_TRUE(AV::internal::pencil_certifies_upward(f, below(0.0546875), 1, b));
  EXPECT_FALSE(AV::internal::may_be_negative_on(&f, below(0.0546875), b, 0, 1));
  EXPECT_TRUE(AV::internal::may_be_negative_on(nullptr, below(0.0546875), b, 0, 1));
  for (int s : {1, -1})
    EXPECT_FALSE(AV::internal::pencil_certifies_upward(f, below(0.046875), s, b)) << s;
}

// Against exact points of circles: where the pencil certifies s g > 0, every rational point
// of the circle in the box has s g > 0; and it certifies boxes that g alone does not.
TEST(ArcBounds, PencilCertificatesMatchExactCirclePoints) {
  using AV::internal::Interval;
  std::mt19937 rng(11);
  int certified = 0, beyond_the_box = 0, wrong = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Circle_line_box c(rng);
    for (int s : {1, -1}) {
      bool yes, box;
      {
        const AV::internal::Upward_rounding upward;
        yes = AV::internal::pencil_certifies_upward(c.circle, c.g, s, c.b);
        const Interval v = AV::internal::evaluate_upward(c.g, c.b);
        box = s > 0 ? v.inf() > 0 : v.sup() < 0;
      }
      if (!yes) continue;
      ++certified;
      if (!box) ++beyond_the_box;
      c.for_each_value_on_the_arc([&](const FT& v) {
        if (s * v > 0) return true;
        ++wrong;
        return false;
      });
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(certified, 150);
  EXPECT_GT(beyond_the_box, 60);
}

// conic_arc_box against exact points of ellipse arcs (x-monotone upper halves, rationally
// parametrised): every point of the arc lies in the box, whose ends alone would miss the top
// when the arc passes it. Run in every rounding mode, which must come back unchanged.
TEST(ArcBounds, ArcBoxHoldsExactPointsOfEllipseArcs) {
  namespace I = AV::internal;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1, 1);
  auto q = [](double v) { return std::round(v * 1024) / 1024; };
  int over_the_top = 0, misses = 0, changed = 0;
  for (CGAL::FPU_CW_t mode : {CGAL_FE_TONEAREST, CGAL_FE_DOWNWARD, CGAL_FE_TOWARDZERO, CGAL_FE_UPWARD})
    for (int trial = 0; trial < 200; ++trial) {
      const FT cx(q(U(rng))), cy(q(U(rng))), r(q(0.6 + U(rng) / 2)), s(q(1.2 + U(rng)));
      // ((x - cx) / s)^2 + (y - cy)^2 = r^2, at (cx + s r (1 - t^2) / (1 + t^2), cy + 2 r t / (1 + t^2))
      const std::array<FT, 6> f = {{1 / (s * s), FT(0), FT(1), -2 * cx / (s * s), -2 * cy,
                                    cx * cx / (s * s) + cy * cy - r * r}};
      auto at = [&](const FT& t) {
        const FT d = 1 + t * t;
        return std::make_pair(cx + s * r * (1 - t * t) / d, cy + 2 * r * t / d);
      };
      auto box = [](const std::pair<FT, FT>& p) {
        return I::Interval_box{I::interval(p.first), I::interval(p.second)};
      };
      const int k1 = 1 + int(std::abs(U(rng)) * 150), k2 = k1 + 1 + int(std::abs(U(rng)) * 150);
      const FT t1(k1, 100), t2(k2, 100); // 0 < t1 < t2: the upper half, x decreasing
      if (t1 < 1 && t2 > 1) ++over_the_top;
      CGAL::FPU_set_cw(mode);
      const I::Interval_box b = I::conic_arc_box(f, I::interval_conic(f), box(at(t1)), box(at(t2)), false);
      if (CGAL::FPU_get_cw() != mode) ++changed;
      CGAL::FPU_set_cw(CGAL_FE_TONEAREST);
      for (int j = 0; j <= 50; ++j) {
        const std::pair<FT, FT> p = at(t1 + (t2 - t1) * FT(j, 50));
        if (p.first < FT(b.x.inf()) || p.first > FT(b.x.sup()) || p.second < FT(b.y.inf()) ||
            p.second > FT(b.y.sup()))
          ++misses;
      }
    }
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(changed, 0);
  EXPECT_GT(over_the_top, 100);
}

} // namespace
