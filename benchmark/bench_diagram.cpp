// Timed driver: the exact diagram for n sites, random or mesh-like, with one backend, either
// at once (envelope) or by insertion into a loose diagram of the unit square (loose).
//   bench_diagram [--backend bisector|algebraic|conic] [--input random|mesh|iso|const]
//                 [--order file|random|morton] [--method envelope|loose] N...
//   bench_diagram --input mesh --write-sites FILE N    (the same sites in avd's format)
// mesh, iso and const are jittered grids whose metric follows the spacing (site_sets.h,
// Grid_metric): turning, isotropic, constant anisotropic (the last two: bisectors are lines).
// Sites lie in the unit square (coordinates and metric entries on a 2^-20 grid, see
// site_sets.h), the diagram is computed in the unit square.
// Prints one line per N: input, n, backend, seconds, V, E, F, orphans, the time of the wedge
// report (Definition 3 on every arc and vertex, as in avd's summary); for loose also the mean
// time of the last tenth of the insertions (into a diagram of 0.9n-n sites), and the faces
// searched and bisectors inserted per insertion. The filter failures are those of the
// bisector backend (its decisions left to the exact path) in the construction.
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Loose_anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/site_sets.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <iostream>
#include <sstream>
#include <string>

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;

typedef std::chrono::steady_clock Clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

template <class Diagram>
void print(const std::string& input, const std::string& order, const std::string& method,
           const Diagram& d, const char* name, double sec) {
  const std::size_t failures = CGAL::Anisotropic_Voronoi_2::Bisector_conic_filter::failures();
  const Clock::time_point t = Clock::now();
  const auto wedges = d.wedge_report(); // (what avd's summary asks for)
  const double report = since(t);
  std::cout << input << " " << order << " " << method << " n=" << d.sites().size() << " " << name
            << " " << sec << " s  V " << d.arrangement().number_of_vertices() << " E "
            << d.arrangement().number_of_edges() << " F " << d.arrangement().number_of_faces()
            << " orphans " << wedges.orphans.size() << "  wedge report " << report * 1e3
            << " ms (" << wedges.unwedged_arcs.size() << " unwedged arcs)  filter failures "
            << failures;
}

std::vector<CGAL::Anisotropic_site_2<K>> sites(const std::string& input, int n) {
  namespace AV = CGAL::Anisotropic_Voronoi_2;
  if (input == "random") return AV::random_sites<K>(n, 1, 100.0);
  if (input == "mesh") return AV::jittered_grid_sites<K>(n, 1, AV::Grid_metric::turning);
  if (input == "iso") return AV::jittered_grid_sites<K>(n, 1, AV::Grid_metric::isotropic);
  if (input == "const") return AV::jittered_grid_sites<K>(n, 1, AV::Grid_metric::constant);
  throw std::invalid_argument("unknown input " + input);
}

template <class Backend>
void run(const std::string& input, const std::string& order, const std::string& method, int n,
         const char* name) {
  namespace AV = CGAL::Anisotropic_Voronoi_2;
  std::vector<CGAL::Anisotropic_site_2<K>> s = sites(input, n);
  if (order != "file") AV::reorder_sites<K>(s, order == "morton", 1);
  AV::Bisector_conic_filter::reset_failures();
  const K::Iso_rectangle_2 unit(K::Point_2(0, 0), K::Point_2(1, 1));
  const auto t0 = Clock::now();
  if (method == "loose") {
    CGAL::Loose_anisotropic_voronoi_diagram_2<K, Backend> d(unit);
    const std::size_t tail = s.size() - s.size() / 10;
    Clock::time_point t1 = t0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i == tail) t1 = Clock::now();
      d.insert(s[i]);
    }
    const double sec = since(t0), last = since(t1) / double(s.size() - tail);
    print(input, order, method, d, name, sec);
    const auto& st = d.statistics();
    std::cout << "  last tenth " << last * 1e3 << " ms/insertion (" << 1 / last
              << " /s)  per insertion: faces searched " << double(st.faces_searched) / st.insertions
              << " bisectors " << double(st.bisectors) / st.insertions << " walks "
              << double(st.walks) / st.insertions << " (overlays: " << st.local_overlays
              << " local, " << st.zone_overlays << " zone)  time in search "
              << st.search_seconds << " s, overlay " << st.overlay_seconds << " s, merge "
              << st.merge_seconds << " s" << std::endl;
  } else {
    const CGAL::Anisotropic_voronoi_diagram_2<K, Backend> d(s.begin(), s.end(), unit);
    print(input, order, method, d, name, since(t0));
    std::cout << std::endl;
  }
}

// k / 2^m written exactly in decimal (k 5^m / 10^m), so that avd reads back the same rational.
std::string exact_decimal(const CGAL::Gmpq& q) {
  CGAL::Gmpz d = q.denominator(), n = q.numerator();
  std::size_t m = 0;
  while (d > 1) {
    if (mpz_odd_p(d.mpz())) throw std::runtime_error("not a dyadic rational");
    d /= 2; n *= 5; ++m;
  }
  const bool neg = n < 0;
  std::ostringstream os;
  os << (neg ? -n : n);
  std::string digits = os.str();
  if (digits.size() <= m) digits.insert(0, m + 1 - digits.size(), '0');
  if (m > 0) digits.insert(digits.size() - m, ".");
  return (neg ? "-" : "") + digits;
}

void write_sites(const std::string& input, int n, const std::string& file) {
  namespace AV = CGAL::Anisotropic_Voronoi_2;
  const auto s = sites(input, n);
  std::ofstream out(file);
  out << "# bench_diagram --input " << input << " --write-sites " << file << " " << n << "\n";
  for (const auto& v : s)
    out << exact_decimal(v.point.x()) << " " << exact_decimal(v.point.y()) << " "
        << exact_decimal(v.metric.m11()) << " " << exact_decimal(v.metric.m12()) << " "
        << exact_decimal(v.metric.m22()) << "\n";
}

int main(int argc, char** argv) try {
  std::string backend = "bisector", input = "mesh", order = "file", method = "envelope";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--backend") && i + 1 < argc) backend = argv[++i];
    else if (!std::strcmp(argv[i], "--input") && i + 1 < argc) input = argv[++i];
    else if (!std::strcmp(argv[i], "--order") && i + 1 < argc) order = argv[++i];
    else if (!std::strcmp(argv[i], "--method") && i + 1 < argc) method = argv[++i];
    else if (!std::strcmp(argv[i], "--write-sites") && i + 2 < argc) {
      write_sites(input, std::atoi(argv[i + 2]), argv[i + 1]);
      return 0;
    }
    else {
      const int n = std::atoi(argv[i]);
      if (backend == "bisector")
        run<CGAL::Anisotropic_Voronoi_2::Bisector_conic_backend<K>>(input, order, method, n, "bisector");
      else if (backend == "algebraic")
        run<CGAL::Anisotropic_Voronoi_2::Algebraic_segment_backend<K>>(input, order, method, n,
                                                                       "algebraic");
      else if (backend == "conic")
        run<CGAL::Anisotropic_Voronoi_2::Conic_backend<K>>(input, order, method, n, "conic");
      else {
        std::cerr << "bench_diagram: unknown backend " << backend << "\n";
        return 2;
      }
    }
  }
} catch (const std::exception& e) {
  std::cerr << "bench_diagram: " << e.what() << "\n";
  return 2;
}
