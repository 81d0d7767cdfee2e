// The exact anisotropic Voronoi diagram of four sites: who owns a point, the orphans, and
// whether the dual is a triangulation (Theorem 7).
#include <CGAL/Anisotropic_voronoi_diagram_2.h>

#include <iostream>
#include <vector>

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_voronoi_diagram_2<K> Diagram;
typedef Diagram::Site_2 Site;
typedef Diagram::Metric_2 Metric;
typedef K::Point_2 Point;

int main() {
  // Each site measures distances with its own metric M = [[m11, m12], [m12, m22]]: the
  // squared distance from site v to p is (p - v)^T M_v (p - v). Entries are exact rationals.
  const std::vector<Site> sites = {
      Site(Point(0, 0), Metric(1, 0, 1)),                 // Euclidean
      Site(Point(2, 0), Metric(4, 0, 1)),                 // short along x
      Site(Point(1, 2), Metric(2, 1, 2)),                 // sheared
      Site(Point(CGAL::Gmpq(1, 2), 1), Metric(9, 0, 1))}; // very short along x
  const Diagram diagram(sites.begin(), sites.end(),
                        K::Iso_rectangle_2(Point(-2, -2), Point(4, 4)));

  // One owner inside a cell; every tied site on an arc or at a vertex: (4/3, 0) is as far
  // from site 0 as from site 1, each measuring with its own metric.
  for (const Point& p : {Point(1, 0), Point(CGAL::Gmpq(4, 3), 0)}) {
    std::cout << "owners of (" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << "):";
    for (std::size_t i : diagram.locate(p)) std::cout << ' ' << i;
    std::cout << "\n";
  }

  // Orphans: faces that do not contain their site.
  for (Diagram::Face_const_handle f : diagram.orphans())
    std::cout << "orphan face of site " << diagram.owner(f) << "\n";

  if (const auto triangles = diagram.dual_triangulation()) {
    std::cout << "the dual is a triangulation:";
    for (const auto& t : *triangles) std::cout << " (" << t[0] << ' ' << t[1] << ' ' << t[2] << ')';
    std::cout << "\n";
  } else {
    const Diagram::Wedge_report r = diagram.wedge_report();
    std::cout << "no dual triangulation: " << r.orphans.size() << " orphans, "
              << r.unwedged_arcs.size() << " unwedged arcs, " << r.unwedged_vertices.size()
              << " unwedged vertices\n";
  }
  return 0;
}
