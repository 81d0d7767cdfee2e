// Metric fields for the mesher: constant, function (doubles in, exact out), determinant
// normalisation, type erasure, background meshes and their reader, and the --metric presets,
// the analytic ones checked against the formulas of shared/data/metrics.md written out again
// here in another form.
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Background_mesh_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/metric_presets.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::Point_2 Point;
typedef CGAL::Gmpq Q;
typedef CGAL::Anisotropic_metric_2<K> Metric;
namespace AV = CGAL::Anisotropic_Voronoi_2;

const std::string data_dir = std::string(AVD_IO_TEST_DATA_DIR) + "/background/";
const double pi = 3.14159265358979323846;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Entries (m11, m12, m22) of a metric, in double.
std::array<double, 3> entries(const Metric& m) {
  return {CGAL::to_double(m.m11()), CGAL::to_double(m.m12()), CGAL::to_double(m.m22())};
}

// Agreement relative to the largest entry (an entry such as m12 may be near zero).
void expect_close(const std::array<double, 3>& got, const std::array<double, 3>& want,
                  double rel, const std::string& where) {
  const double scale = std::max({std::abs(want[0]), std::abs(want[1]), std::abs(want[2])});
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], want[i], rel * scale) << where << ", entry " << i;
}

// R(t) diag(a, b) R(t)^T with R(t) = [[cos t, -sin t], [sin t, cos t]].
std::array<double, 3> rotated(double t, double a, double b) {
  const double c = std::cos(t), s = std::sin(t);
  return {a * c * c + b * s * s, (a - b) * c * s, a * s * s + b * c * c};
}

const std::vector<std::array<double, 2>> sample_points = {
    {0.1, 0.2}, {0.5, 0.5}, {0.75, 0.3}, {0.9, 0.95}, {0.25, 0.8}, {0.6, 0.05}, {1, 1}};

Point point(double x, double y) { return Point(Q(x), Q(y)); }

// The error message of the AV::Error (or subclass E) that f throws.
template <class E = AV::Error, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type";
  return "";
}

// ---------------------------------------------------------------------------------------------
// Constant, function, normalised and type-erased fields

TEST(ConstantField, ReturnsItsMetricExactly) {
  const Metric m(Q(3, 7), Q(-1, 5), Q(2));
  const CGAL::Constant_metric_field_2<K> f(m, "c");
  EXPECT_EQ(f(point(0, 0)), m);
  EXPECT_EQ(f(Point(Q(1, 3), Q(-5, 11))), m);
  EXPECT_EQ(f.name(), "c");
  EXPECT_EQ(CGAL::Constant_metric_field_2<K>()(point(2, 3)), Metric());
}

TEST(FunctionField, ConvertsTheDoublesExactly) {
  const CGAL::Function_metric_field_2<K> f(
      [](double x, double y) { return std::array<double, 3>{x + 0.1, 0.01 * y, 0.3}; }, "f");
  const Metric m = f(point(1, 2));
  EXPECT_EQ(m.m11(), Q(1 + 0.1)); // the double 1.1, exactly
  EXPECT_NE(m.m11(), Q(11, 10));
  EXPECT_EQ(m.m12(), Q(0.01 * 2));
  EXPECT_EQ(m.m22(), Q(0.3));
  EXPECT_EQ(f(point(1, 2)), m); // deterministic
  EXPECT_EQ(f.name(), "f");
  // The point goes through to_double: 1/3 is evaluated at the double nearest it.
  EXPECT_EQ(f(Point(Q(1, 3), Q(0))).m11(), Q(CGAL::to_double(Q(1, 3)) + 0.1));
}

TEST(FunctionField, ErrorsNameTheFieldAndThePoint) {
  const CGAL::Function_metric_field_2<K> indefinite(
      [](double, double) { return std::array<double, 3>{1, 2, 1}; }, "indefinite");
  const std::string what =
      error_of<AV::Invalid_metric_error>([&] { indefinite(point(0.5, -2)); });
  EXPECT_TRUE(contains(what, "metric field 'indefinite' at (0.5, -2): ")) << what;
  EXPECT_TRUE(contains(what, "not positive definite")) << what;

  const CGAL::Function_metric_field_2<K> infinite(
      [](double x, double) { return std::array<double, 3>{1 / x, 0, 1}; }, "inf");
  const std::string what2 = error_of<AV::Invalid_metric_error>([&] { infinite(point(0, 0.1)); });
  EXPECT_TRUE(contains(what2, "metric field 'inf' at (0, 0.1): ")) << what2;
  EXPECT_TRUE(contains(what2, "non-finite")) << what2;
}

TEST(NormalizedField, IsAnExactPositiveMultipleWithUnitDeterminant) {
  for (const char* spec : {"hypshock", "linear", "const:0.1,0.01,30", "polar1"}) {
    const CGAL::Any_metric_field_2<K> base = AV::make_metric_field<K>(spec);
    const CGAL::Determinant_normalized_metric_field_2<CGAL::Any_metric_field_2<K>> f(base);
    EXPECT_EQ(f.name(), "normalized(" + std::string(spec) + ")");
    EXPECT_EQ(f.field().name(), spec);
    for (const auto& xy : sample_points) {
      const Point p = point(xy[0], xy[1]);
      const Metric m = base(p), n = f(p);
      EXPECT_EQ(n.m11() * m.m12(), n.m12() * m.m11()) << spec;
      EXPECT_EQ(n.m11() * m.m22(), n.m22() * m.m11()) << spec;
      EXPECT_EQ(n.m12() * m.m22(), n.m22() * m.m12()) << spec;
      EXPECT_GT(n.m11() / m.m11(), 0) << spec;
      EXPECT_NEAR(CGAL::to_double(n.determinant()), 1.0, 1e-12) << spec << " at " << xy[0];
    }
  }
}

TEST(NormalizedField, ReportsADeterminantOutOfRange) {
  const Metric tiny(Q(1, 10) * Q(1e-200), Q(0), Q(1e-200)); // det ~ 1e-401 underflows
  const CGAL::Determinant_normalized_metric_field_2<CGAL::Constant_metric_field_2<K>> f(
      CGAL::Constant_metric_field_2<K>(tiny, "tiny"));
  const std::string what = error_of<AV::Invalid_metric_error>([&] { f(point(0, 0)); });
  EXPECT_TRUE(contains(what, "metric field 'normalized(tiny)' at (0, 0)")) << what;
}

TEST(AnyField, HoldsEveryModel) {
  const Metric m(Q(2), Q(1), Q(3));
  std::vector<CGAL::Any_metric_field_2<K>> fields = {
      CGAL::Constant_metric_field_2<K>(m, "c"),
      CGAL::Function_metric_field_2<K>(
          [](double, double) { return std::array<double, 3>{2, 1, 3}; }, "f"),
      CGAL::Determinant_normalized_metric_field_2<CGAL::Constant_metric_field_2<K>>(
          CGAL::Constant_metric_field_2<K>(m, "c")),
      AV::IO::read_background_mesh<K>(data_dir + "square0"),
      CGAL::Any_metric_field_2<K>([&](const Point&) { return m; }, "lambda")};
  EXPECT_EQ(fields[0](point(5, 5)), m);
  EXPECT_EQ(fields[1](point(5, 5)), m);
  EXPECT_NEAR(CGAL::to_double(fields[2](point(5, 5)).determinant()), 1, 1e-15);
  EXPECT_EQ(fields[3](point(0, 0)), Metric(Q(4), Q(1), Q(3)));
  EXPECT_EQ(fields[4](point(0, 0)), m);
  EXPECT_EQ(fields[2].name(), "normalized(c)");
  EXPECT_EQ(fields[3].name(), data_dir + "square0");
  EXPECT_EQ(fields[4].name(), "lambda");
  const CGAL::Any_metric_field_2<K> copy = fields[1];
  EXPECT_EQ(copy(point(0, 0)), m);
  EXPECT_EQ(CGAL::Any_metric_field_2<K>()(point(1, 2)), Metric());
  EXPECT_EQ(CGAL::Any_metric_field_2<K>().name(), "identity");
}

// ---------------------------------------------------------------------------------------------
// Presets

TEST(Presets, IdentityAndConstant) {
  EXPECT_EQ(AV::make_metric_field<K>("identity")(point(0.3, 7)), Metric());
  const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>("const:0.1,0.01,30");
  EXPECT_EQ(f.name(), "const:0.1,0.01,30");
  const Metric m = f(point(0, 0));
  EXPECT_EQ(f(point(0.7, 0.2)), m);
  // metrics.md M1: m11 = 2575, m22 = 7525, m12 = sin 30 cos 30 (100 - 10000) = -4286.8...
  EXPECT_NEAR(CGAL::to_double(m.m11()), 2575, 2575e-6);
  EXPECT_NEAR(CGAL::to_double(m.m22()), 7525, 7525e-6);
  EXPECT_NEAR(CGAL::to_double(m.m12()), -9900 * std::sqrt(3.0) / 4, 4286.8e-6);
  EXPECT_NEAR(CGAL::to_double(m.m12()), -4286.8, 0.03);
  EXPECT_GT(m.m11(), 0);
  EXPECT_GT(m.determinant(), 0);
  // size h1 along (cos 30, sin 30): e^T M e = 1/h1^2 = 100
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  const std::array<double, 3> e = entries(m);
  EXPECT_NEAR(e[0] * c * c + 2 * e[1] * c * s + e[2] * s * s, 100, 1e-9);
  // Exact, hence positive definite, even where double rounding would lose the determinant.
  const Metric thin = AV::make_metric_field<K>("const:1,1e-12,30")(point(0, 0));
  EXPECT_GT(thin.determinant(), 0);
  // theta = 0: diag(1/h1^2, 1/h2^2) exactly
  EXPECT_EQ(AV::make_metric_field<K>("const:0.5,0.25,0")(point(0, 0)),
            Metric(Q(4), Q(0), Q(16)));
}

TEST(Presets, LinearMatchesMetricsMd) {
  const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>("linear");
  for (const auto& xy : sample_points) {
    const double hy = 0.001 + 2 * (0.1 - 0.001) * std::abs(xy[1] - 0.5);
    const Metric m = f(point(xy[0], xy[1]));
    expect_close(entries(m), {1 / (0.1 * 0.1), 0, 1 / (hy * hy)}, 1e-12, "linear");
    EXPECT_EQ(m.m12(), 0);
  }
  // aspect ratio 100 on y = 0.5: sizes 0.1 and 0.001
  const std::array<double, 3> mid = entries(f(point(0.3, 0.5)));
  EXPECT_NEAR(mid[2] / mid[0], 1e4, 1e-6);
  const std::array<double, 3> h = entries(AV::make_metric_field<K>("linear:h0=0.002,hx=0.5")(
      point(0.3, 0.5)));
  EXPECT_NEAR(h[0], 4, 1e-12);
  EXPECT_NEAR(h[2], 1 / (0.002 * 0.002), 1e-6);
}

// h_r of metrics.md M3/M4.
double radial_size(double r) { return 0.001 + 2 * (0.1 - 0.001) * std::abs(r - 0.5); }

TEST(Presets, Polar1MatchesMetricsMd) {
  const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>("polar1");
  std::vector<std::array<double, 2>> points = sample_points;
  points.push_back({-0.3, 0.4});
  points.push_back({0.5, 0});
  for (const auto& xy : points) {
    const double r = std::hypot(xy[0], xy[1]), t = std::atan2(xy[1], xy[0]);
    const double hr = radial_size(r), ht = 0.1;
    expect_close(entries(f(point(xy[0], xy[1]))), rotated(t, 1 / (hr * hr), 1 / (ht * ht)),
                 1e-12, "polar1");
  }
  // On the wall r = 0.5 the radial size is h0: the radial direction (1, 0) at (0.5, 0).
  EXPECT_NEAR(entries(f(point(0.5, 0)))[0], 1e6, 1e-6);
  const std::array<double, 3> o = entries(AV::make_metric_field<K>("polar1:ht=0.2")(point(0, 0.5)));
  EXPECT_NEAR(o[0], 25, 1e-9); // tangential direction (1, 0) at (0, 0.5)
}

TEST(Presets, Polar2MatchesMetricsMd) {
  const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>("polar2");
  std::vector<std::array<double, 2>> points = sample_points;
  points.push_back({0.5, 0});  // d = 1: h_t = 0.025
  points.push_back({0.3, 0.4}); // r = 0.5
  points.push_back({0.4, 0.4}); // 0.5 < r < 0.6
  for (const auto& xy : points) {
    const double r = std::hypot(xy[0], xy[1]), t = std::atan2(xy[1], xy[0]);
    const double d = 10 * (0.6 - r), hr = radial_size(r);
    const double ht = d < 0 ? 0.1 : d / 40 + (1 - d) * 0.1;
    expect_close(entries(f(point(xy[0], xy[1]))), rotated(t, 1 / (hr * hr), 1 / (ht * ht)),
                 1e-12, "polar2");
  }
  EXPECT_NEAR(entries(f(point(0.5, 0)))[2], 1 / (0.025 * 0.025), 1e-9);
}

TEST(Presets, HypshockMatchesMetricsMd) {
  for (const double delta : {0.6, 0.2}) {
    const std::string spec = delta == 0.6 ? "hypshock" : "hypshock:delta=0.2,h=0.05";
    const double h = delta == 0.6 ? 0.1 : 0.05;
    const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>(spec);
    std::vector<std::array<double, 2>> points = sample_points;
    points.push_back({-0.7, -0.9});
    points.push_back({std::sin(5 * 0.3) / 2, 0.3}); // on the layer 2x = sin 5y
    for (const auto& xy : points) {
      const double x = xy[0], y = xy[1];
      // M = (1/h^2)(|g|^2 n n^T + n' n'^T), n = g/|g|, n' = n rotated by 90 degrees
      const double th = std::tanh((2 * x - std::sin(5 * y)) / delta);
      const double s = (1 - th * th) / delta;
      const double gx = 2 * s + 3 * x * x + y * y, gy = -5 * s * std::cos(5 * y) + 2 * x * y;
      const double g2 = gx * gx + gy * gy, nx = gx / std::sqrt(g2), ny = gy / std::sqrt(g2);
      const std::array<double, 3> want = {(g2 * nx * nx + ny * ny) / (h * h),
                                          (g2 * nx * ny - nx * ny) / (h * h),
                                          (g2 * ny * ny + nx * nx) / (h * h)};
      expect_close(entries(f(point(x, y))), want, 1e-12, spec);
    }
  }
}

TEST(Presets, PolarFieldsAreUndefinedAtTheOrigin) {
  for (const char* spec : {"polar1", "polar2"}) {
    const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>(spec);
    const std::string what = error_of<AV::Invalid_metric_error>([&] { f(point(0, 0)); });
    EXPECT_TRUE(contains(what, "metric field '" + std::string(spec) + "' at (0, 0): ")) << what;
  }
}

TEST(Presets, BadSpecsAreReported) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "metric '': unknown preset ''"},
      {"polar3", "metric 'polar3': unknown preset 'polar3' (identity, const,"},
      {"identity:1", "metric 'identity:1': identity takes no parameters"},
      {"const", "metric 'const': const needs 3 parameters H1,H2,THETA_DEG, found 0"},
      {"const:0.1,0.01", "metric 'const:0.1,0.01': const needs 3 parameters H1,H2,THETA_DEG, "
                         "found 2"},
      {"const:0.1,0.01,30,4", "found 4"},
      {"const:0.1,x,30", "metric 'const:0.1,x,30': bad number 'x' for H2"},
      {"const:0,0.01,30", "metric 'const:0,0.01,30': H1 must be a positive number"},
      {"const:1e999,1,0", "H1 must be a positive number in the range of double, found 1e999"},
      {"const:0.1,0.01,nan", "bad number 'nan' for THETA_DEG"},
      {"linear:h0", "metric 'linear:h0': expected KEY=VALUE, found 'h0' (linear takes h0, hx)"},
      {"linear:", "metric 'linear:': expected KEY=VALUE, found ''"},
      {"linear:h1=0.1", "metric 'linear:h1=0.1': unknown parameter 'h1' (linear takes h0, hx)"},
      {"linear:h0=-0.1", "h0 must be a positive number"},
      {"linear:h0=0.1,h0=0.2", "parameter 'h0' given twice"},
      {"polar2:ht=0.1", "unknown parameter 'ht' (polar2 takes h0)"},
      {"hypshock:delta=", "bad number '' for delta"},
      {"file:", "metric 'file:': file needs a BASENAME"},
  };
  for (const auto& c : cases) {
    const std::string what = error_of([&] { AV::make_metric_field<K>(c.first); });
    EXPECT_TRUE(contains(what, c.second)) << c.first << " -> " << what;
  }
}

TEST(Presets, FileReadsABackgroundMesh) {
  const CGAL::Any_metric_field_2<K> f = AV::make_metric_field<K>("file:" + data_dir + "square");
  EXPECT_EQ(f.name(), data_dir + "square");
  EXPECT_EQ(f(point(0.5, 0.5)), Metric(Q(100), Q(0), Q(1, 100)));
  const std::string what = error_of([&] { AV::make_metric_field<K>("file:/no/such/mesh"); });
  EXPECT_TRUE(contains(what, "/no/such/mesh.node: cannot open")) << what;
}

TEST(Presets, HelpNamesEveryPreset) {
  const std::string help = AV::metric_presets_help();
  for (const char* name : {"identity", "const:H1,H2,THETA_DEG", "linear", "polar1", "polar2",
                           "hypshock", "file:BASENAME"})
    EXPECT_TRUE(contains(help, name)) << name;
  EXPECT_EQ(help.back(), '\n');
}

// ---------------------------------------------------------------------------------------------
// Background meshes

// The vertex metrics of test/data/background/square.mtr.
const Metric M1(Q(4), Q(1), Q(3)), M2(Q(1), Q(0), Q(1)), M3(Q(5, 2), Q(-1, 2), Q(1)),
    M4(Q(1), Q(1, 4), Q(1, 2)), M5(Q(100), Q(0), Q(1, 100));

Metric combination(const Q& a, const Metric& A, const Q& b, const Metric& B, const Q& c,
                   const Metric& C) {
  return Metric(a * A.m11() + b * B.m11() + c * C.m11(), a * A.m12() + b * B.m12() + c * C.m12(),
                a * A.m22() + b * B.m22() + c * C.m22());
}

TEST(BackgroundMesh, InterpolatesExactly) {
  const auto f = AV::IO::read_background_mesh<K>(data_dir + "square");
  ASSERT_EQ(f.vertices().size(), 5u);
  ASSERT_EQ(f.triangles().size(), 4u);
  EXPECT_EQ(f.vertices()[4], Point(Q(1, 2), Q(1, 2)));
  // at the vertices
  EXPECT_EQ(f(point(0, 0)), M1);
  EXPECT_EQ(f(point(1, 0)), M2);
  EXPECT_EQ(f(point(1, 1)), M3);
  EXPECT_EQ(f(point(0, 1)), M4);
  EXPECT_EQ(f(point(0.5, 0.5)), M5);
  // edge midpoints: the average, whichever triangle is used for an interior edge
  EXPECT_EQ(f(point(0.5, 0)), combination(Q(1, 2), M1, Q(1, 2), M2, Q(0), M3));
  EXPECT_EQ(f(point(0.75, 0.75)), combination(Q(1, 2), M3, Q(1, 2), M5, Q(0), M1));
  EXPECT_EQ(f(point(0.25, 0.25)), combination(Q(1, 2), M1, Q(1, 2), M5, Q(0), M1));
  // (1/3, 1/10) in triangle (0,0) (1,0) (1/2,1/2): y = lambda5/2, x = lambda2 + lambda5/2,
  // so lambda5 = 1/5, lambda2 = 7/30, lambda1 = 17/30.
  EXPECT_EQ(f(Point(Q(1, 3), Q(1, 10))), combination(Q(17, 30), M1, Q(7, 30), M2, Q(1, 5), M5));
  // positive definite everywhere (a convex combination of positive definite matrices)
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const Metric m = f(Point(Q(i, 20), Q(j, 20)));
      EXPECT_GT(m.m11(), 0);
      EXPECT_GT(m.determinant(), 0);
    }
}

TEST(BackgroundMesh, PointsOutsideAreErrors) {
  const auto f = AV::IO::read_background_mesh<K>(data_dir + "square");
  EXPECT_EQ(error_of([&] { f(point(1.5, 0.5)); }),
            "point (1.5, 0.5) lies outside the background mesh '" + data_dir + "square'");
  EXPECT_TRUE(f.locate(point(1, 0.5)));
  // Just outside, closer than any double: the exact test decides, not the bucket grid.
  EXPECT_FALSE(f.locate(Point(Q(1) + Q(1e-30), Q(1, 2))));
  EXPECT_FALSE(f.locate(Point(Q(-1e-300), Q(0))));
  EXPECT_THROW(f(point(-5, -5)), AV::Error);
}

TEST(BackgroundMesh, ZeroBasedFilesAndShortHeaders) {
  const auto f = AV::IO::read_background_mesh<K>(data_dir + "square0");
  ASSERT_EQ(f.triangles().size(), 2u);
  EXPECT_EQ(f.triangles()[1], (std::array<std::size_t, 3>{0, 2, 3}));
  // (1/4, 3/4) in triangle 0 2 3: lambda = (1/4, 1/4, 1/2)
  EXPECT_EQ(f(Point(Q(1, 4), Q(3, 4))), combination(Q(1, 4), M1, Q(1, 4), M3, Q(1, 2), M4));
}

// An n x n grid of the unit square (2 n^2 triangles, so a grid of many buckets) whose vertex
// metrics are an affine function of the position: the interpolation reproduces it exactly.
TEST(BackgroundMesh, ReproducesAffineFieldsOnAFineMesh) {
  const auto affine = [](const Point& p) {
    return Metric(2 + p.x(), (p.x() - p.y()) / 4, 3 + p.y());
  };
  const int n = 17;
  std::vector<Point> vertices;
  std::vector<Metric> metrics;
  std::vector<std::array<std::size_t, 3>> triangles;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      vertices.emplace_back(Q(i, n), Q(j, n));
      metrics.push_back(affine(vertices.back()));
    }
  const auto id = [&](int i, int j) { return static_cast<std::size_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const AV::Background_mesh_metric_field_2<K> f(vertices, triangles, metrics, "grid");
  EXPECT_EQ(f.name(), "grid");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 1000);
  for (int k = 0; k < 300; ++k) {
    const Point p(Q(coordinate(rng), 1000), Q(coordinate(rng), 1000));
    EXPECT_EQ(f(p), affine(p)) << p;
  }
  for (const Point& v : vertices) EXPECT_EQ(f(v), affine(v));
  EXPECT_FALSE(f.locate(Point(Q(1, 2), Q(-1, 1000000))));
}

TEST(BackgroundMesh, ConstructorChecksItsInput) {
  const std::vector<Point> v = {point(0, 0), point(1, 0), point(0, 1)};
  const std::vector<Metric> m(3);
  typedef AV::Background_mesh_metric_field_2<K> Field;
  EXPECT_TRUE(contains(error_of([&] { Field(v, {}, m, "b"); }), "background mesh 'b': no triangles"));
  EXPECT_TRUE(contains(error_of([&] { Field(v, {{0, 1, 2}}, std::vector<Metric>(2), "b"); }),
                       "2 metrics for 3 vertices"));
  EXPECT_TRUE(contains(error_of([&] { Field(v, {{0, 1, 3}}, m, "b"); }),
                       "triangle 0 has vertex index 3 out of range"));
  EXPECT_TRUE(contains(error_of([&] { Field(v, {{0, 2, 1}}, m, "b"); }),
                       "triangle 0 is inverted or degenerate"));
}

// Writes the files of a background mesh named `name` in the temporary directory ("" = no file).
std::string write_mesh(const std::string& name, const std::string& node, const std::string& ele,
                       const std::string& mtr) {
  const std::string base = ::testing::TempDir() + "avd_metric_field_" + name;
  for (const auto& f : {std::make_pair(".node", node), std::make_pair(".ele", ele),
                        std::make_pair(".mtr", mtr)}) {
    std::remove((base + f.first).c_str());
    if (!f.second.empty()) std::ofstream(base + f.first) << f.second;
  }
  return base;
}

// Checks that reading `base` throws Parse_error at file `base+ext`, line `line`, with `what`.
void expect_parse_error(const std::string& base, const std::string& ext, std::size_t line,
                        const std::string& what) {
  try {
    AV::IO::read_background_mesh<K>(base);
    ADD_FAILURE() << "no Parse_error for " << base << ext;
  } catch (const AV::Parse_error& e) {
    EXPECT_EQ(e.file(), base + ext) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_TRUE(contains(e.what(), base + ext + ":" + std::to_string(line) + ": " + what))
        << e.what() << "\n  expected: " << what;
  }
}

const std::string node4 = "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n";
const std::string ele2 = "2 3 0\n0 0 1 2\n1 0 2 3\n";
const std::string mtr4 = "4 3\n1 0 1\n1 0 1\n1 0 1\n1 0 1\n";

TEST(BackgroundMeshReader, FilesInTheDataDirectory) {
  expect_parse_error(data_dir + "bad_number", ".node", 3, "bad number 'O.5'");
  expect_parse_error(data_dir + "inverted", ".ele", 3, "inverted triangle 1 (clockwise)");
  expect_parse_error(data_dir + "not_spd", ".mtr", 4,
                     "metric of vertex 2 is not positive definite");
  const std::string what = error_of([&] { AV::IO::read_background_mesh<K>(data_dir + "nothing"); });
  EXPECT_TRUE(contains(what, data_dir + "nothing.node: cannot open")) << what;
}

TEST(BackgroundMeshReader, NodeErrors) {
  expect_parse_error(write_mesh("node1", "4 2 0 0\n0 0 0\n1 1 0 7\n", ele2, mtr4), ".node", 3,
                     "expected 3 fields (index x y [attributes] [marker]), found 4");
  expect_parse_error(write_mesh("node2", "4 3 0 0\n", ele2, mtr4), ".node", 1,
                     "dimension must be 2, found 3");
  expect_parse_error(write_mesh("node3", "# nothing\n\n", ele2, mtr4), ".node", 2,
                     "missing the first line");
  expect_parse_error(write_mesh("node4", "4 2 0 0 9\n", ele2, mtr4), ".node", 1,
                     "expected 1 to 4 fields on the first line");
  expect_parse_error(write_mesh("node5", "x 2 0 0\n", ele2, mtr4), ".node", 1, "bad number 'x'");
  expect_parse_error(write_mesh("node6", "2.5 2 0 0\n", ele2, mtr4), ".node", 1,
                     "bad count '2.5' (expected a non-negative integer)");
  expect_parse_error(write_mesh("node7", "4 2 0 0\n2 0 0\n", ele2, mtr4), ".node", 2,
                     "the first vertex index must be 0 or 1, found 2");
  expect_parse_error(write_mesh("node8", "4 2 0 0\n0 0 0\n2 1 0\n", ele2, mtr4), ".node", 3,
                     "vertex index 2 out of sequence (expected 1)");
  expect_parse_error(write_mesh("node9", "4 2 0 0\n0 0 0\n1 1 0\n", ele2, mtr4), ".node", 3,
                     "the first line declares 4 vertices, found 2");
  expect_parse_error(write_mesh("node10", node4 + "4 5 5\n", ele2, mtr4), ".node", 6,
                     "more vertices than the 4 declared on the first line");
  expect_parse_error(write_mesh("node11", "1 2 1 2\n", ele2, mtr4), ".node", 1,
                     "#markers must be 0 or 1, found 2");
  expect_parse_error(write_mesh("node12", "1 2 1 1\n0 0 0 a 1 \n", ele2, mtr4), ".node", 2,
                     "bad number 'a'");
}

TEST(BackgroundMeshReader, EleErrors) {
  expect_parse_error(write_mesh("ele1", node4, "2 3 0\n0 0 1 2\n1 0 2 4\n", mtr4), ".ele", 3,
                     "vertex index 4 out of range (the vertices are numbered 0 to 3)");
  expect_parse_error(write_mesh("ele2", node4, "2 3 0\n0 0 1 2\n1 0 2 2\n", mtr4), ".ele", 3,
                     "degenerate triangle 1 (collinear vertices)");
  expect_parse_error(write_mesh("ele3", node4, "2 6 0\n", mtr4), ".ele", 1,
                     "nodes per triangle must be 3, found 6");
  expect_parse_error(write_mesh("ele4", node4, "0 3 0\n", mtr4), ".ele", 1, "no triangles");
  expect_parse_error(write_mesh("ele5", node4, "2 3 1\n0 0 1 2\n", mtr4), ".ele", 2,
                     "expected 5 fields (index v1 v2 v3 [attributes]), found 4");
  expect_parse_error(write_mesh("ele6", node4, "2 3 0\n0 0 1 2\n5 0 2 3\n", mtr4), ".ele", 3,
                     "triangle index 5 out of sequence (expected 1)");
  expect_parse_error(write_mesh("ele7", node4, "3 3 0\n0 0 1 2\n1 0 2 3\n", mtr4), ".ele", 3,
                     "the first line declares 3 triangles, found 2");
  expect_parse_error(write_mesh("ele8", node4, "1 3\n0 0 1 2\n1 0 2 3\n", mtr4), ".ele", 3,
                     "more triangles than the 1 declared on the first line");
}

TEST(BackgroundMeshReader, MtrErrors) {
  expect_parse_error(write_mesh("mtr1", node4, ele2, "5 3\n"), ".mtr", 1,
                     "declares 5 metrics for the 4 vertices of");
  expect_parse_error(write_mesh("mtr2", node4, ele2, "4\n"), ".mtr", 1,
                     "expected 2 fields on the first line (#vertices 3), found 1");
  expect_parse_error(write_mesh("mtr3", node4, ele2, "4 4\n"), ".mtr", 1,
                     "expected 3 entries per metric, found 4");
  expect_parse_error(write_mesh("mtr4", node4, ele2, "4 3\n1 0 1\n1 0\n"), ".mtr", 3,
                     "expected 3 fields (m11 m12 m22), found 2");
  expect_parse_error(write_mesh("mtr5", node4, ele2, "4 3\n1 0 1\n1 0 1\n1 0 inf\n"), ".mtr", 4,
                     "bad number 'inf'");
  expect_parse_error(write_mesh("mtr6", node4, ele2, "4 3\n1 0 1\n1 0 1\n1 0 1\n"), ".mtr", 4,
                     "the first line declares 4 metrics, found 3");
  expect_parse_error(write_mesh("mtr7", node4, ele2, mtr4 + "1 0 1\n"), ".mtr", 6,
                     "more metrics than the 4 declared on the first line");
  expect_parse_error(write_mesh("mtr8", node4, ele2, "4 3\n1 0 1\n-1 0 1\n1 0 1\n1 0 1\n"),
                     ".mtr", 3, "metric of vertex 1 is not positive definite");
  const std::string what =
      error_of([&] { AV::IO::read_background_mesh<K>(write_mesh("mtr9", node4, ele2, "")); });
  EXPECT_TRUE(contains(what, "avd_metric_field_mtr9.mtr: cannot open")) << what;
  // and the same files with a good .mtr are fine
  const auto f = AV::IO::read_background_mesh<K>(write_mesh("mtr10", node4, ele2, mtr4));
  EXPECT_EQ(f(point(0.3, 0.6)), Metric());
}

} // namespace
