// Timed driver: the exact diagram for n sites, random or mesh-like, with one backend.
//   bench_diagram [--backend algebraic|conic] [--input random|mesh] [--order file|random|morton] N...
// Sites lie in the unit square (coordinates and metric entries on a 2^-20 grid, see
// site_sets.h), the diagram is computed in the unit square.
// Prints one line per N: input, n, backend, seconds, V, E, F, orphans.
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/site_sets.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;

template <class Backend>
void run(const std::string& input, const std::string& order, int n, const char* name) {
  namespace AV = CGAL::Anisotropic_Voronoi_2;
  std::vector<CGAL::Anisotropic_site_2<K>> s =
      input == "mesh" ? AV::jittered_grid_sites<K>(n, 1) : AV::random_sites<K>(n, 1, 100.0);
  if (order != "file") AV::reorder_sites<K>(s, order == "morton", 1);
  const auto t0 = std::chrono::steady_clock::now();
  const CGAL::Anisotropic_voronoi_diagram_2<K, Backend> d(
      s.begin(), s.end(), K::Iso_rectangle_2(K::Point_2(0, 0), K::Point_2(1, 1)));
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << input << " " << order << " n=" << s.size() << " " << name << " " << sec << " s  V "
            << d.arrangement().number_of_vertices() << " E " << d.arrangement().number_of_edges()
            << " F " << d.arrangement().number_of_faces() << " orphans " << d.orphans().size()
            << std::endl;
}

int main(int argc, char** argv) {
  std::string backend = "algebraic", input = "mesh", order = "file";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--backend") && i + 1 < argc) backend = argv[++i];
    else if (!std::strcmp(argv[i], "--input") && i + 1 < argc) input = argv[++i];
    else if (!std::strcmp(argv[i], "--order") && i + 1 < argc) order = argv[++i];
    else {
      const int n = std::atoi(argv[i]);
      if (backend == "algebraic")
        run<CGAL::Anisotropic_Voronoi_2::Algebraic_segment_backend<K>>(input, order, n, "algebraic");
      else if (backend == "conic")
        run<CGAL::Anisotropic_Voronoi_2::Conic_backend<K>>(input, order, n, "conic");
      else {
        std::cerr << "bench_diagram: unknown backend " << backend << "\n";
        return 2;
      }
    }
  }
}
