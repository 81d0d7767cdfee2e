// Timed driver (issue 5): the local arrangement of one site of a jittered k x k grid and the
// bisectors with its 8 neighbours, clipped to a box of 1.5 grid spacings around the site,
// built with Bisector_conic_traits_2 and with Arr_algebraic_segment_traits_2<CORE::BigInt>
// on the same inputs in the same run.
//   bench_local_arrangement [K [SITES]]     (defaults: K = 16, every interior site up to 80)
// Prints per traits: sites, mean ms per site, total V/E/F (which must agree), then the ratio
// and the filter failures of Bisector_conic_traits_2 per site.
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_voronoi_traits_2<K> Geometry;
typedef Geometry::Site_2 Site;
typedef Geometry::Metric_2 Metric;
typedef K::Point_2 Point;
typedef std::chrono::steady_clock Clock;
namespace AV = CGAL::Anisotropic_Voronoi_2;

double r20(double v) { return std::round(v * 1048576) / 1048576; }

// The smooth metric of the diagram tests: sizes follow the spacing, the direction turns by 90
// degrees across the square.
std::vector<Site> grid(int k) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  std::vector<Site> s;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double x = (i + 0.5 + U(rng)) / k, y = (j + 0.5 + U(rng)) / k;
      const double h1 = 1.5 * (1 + x / 2) / k, h2 = h1 / 3, t = M_PI / 2 * x;
      const double l1 = 1 / (h1 * h1), l2 = 1 / (h2 * h2), c = std::cos(t), sn = std::sin(t);
      s.emplace_back(Point(r20(x), r20(y)),
                     Metric::from_doubles(r20(c * c * l1 + sn * sn * l2), r20(c * sn * (l1 - l2)),
                                          r20(sn * sn * l1 + c * c * l2)));
    }
  return s;
}

template <class Backend>
std::array<std::size_t, 3> local(const Backend& backend, const std::vector<Site>& s, int k,
                                 int i, int j) {
  typedef typename Backend::Arr_traits Traits;
  const Site& u = s[i * k + j];
  const K::FT h(1.5 / k);
  const K::Iso_rectangle_2 box(Point(u.point.x() - h, u.point.y() - h),
                               Point(u.point.x() + h, u.point.y() + h));
  std::vector<typename Backend::X_monotone_curve_2> curves;
  for (const auto& side : backend.box_sides(box)) curves.push_back(side.first);
  std::vector<typename Backend::Point_2> points;
  const auto bisector = Geometry().construct_bisector_coefficients_2_object();
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      if (di == 0 && dj == 0) continue;
      std::vector<typename Backend::Curve_or_point> parts;
      backend.clip_to_box(bisector(u, s[(i + di) * k + j + dj]), box, std::back_inserter(parts));
      for (const auto& p : parts) {
        if (const auto* c = boost::get<typename Backend::X_monotone_curve_2>(&p)) curves.push_back(*c);
        else points.push_back(boost::get<typename Backend::Point_2>(p));
      }
    }
  CGAL::Arrangement_2<Traits> arr(&backend.arr_traits());
  CGAL::insert(arr, curves.begin(), curves.end());
  for (const auto& p : points) CGAL::insert_point(arr, p);
  return {{arr.number_of_vertices(), arr.number_of_edges(), arr.number_of_faces()}};
}

template <class Backend>
double run(const char* name, const std::vector<Site>& s, int k, int sites,
           std::array<std::size_t, 3>& total) {
  const Backend backend;
  total = {{0, 0, 0}};
  int n = 0;
  const Clock::time_point t0 = Clock::now();
  for (int i = 1; i + 1 < k && n < sites; ++i)
    for (int j = 1; j + 1 < k && n < sites; ++j, ++n) {
      const auto v = local(backend, s, k, i, j);
      for (int c = 0; c < 3; ++c) total[c] += v[c];
    }
  const double ms = 1000 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
  std::cout << name << ": " << n << " sites, " << ms << " ms per site, V=" << total[0]
            << " E=" << total[1] << " F=" << total[2] << "\n";
  return ms;
}

int main(int argc, char** argv) {
  const int k = argc > 1 ? std::atoi(argv[1]) : 16;
  const int sites = argc > 2 ? std::atoi(argv[2]) : 80;
  const std::vector<Site> s = grid(k);
  std::array<std::size_t, 3> a, b;
  AV::Bisector_conic_filter::reset_failures();
  const double ours = run<AV::Bisector_conic_backend<K>>("bisector ", s, k, sites, a);
  const std::size_t failures = AV::Bisector_conic_filter::failures();
  const double theirs = run<AV::Algebraic_segment_backend<K>>("algebraic", s, k, sites, b);
  std::cout << "ratio (algebraic / bisector): " << theirs / ours << "\n"
            << "filter failures: " << failures << " in total\n"
            << (a == b ? "same V/E/F\n" : "V/E/F DIFFER\n");
  return a == b ? 0 : 1;
}
