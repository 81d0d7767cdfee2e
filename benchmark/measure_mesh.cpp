// Measures a mesh written by a peer mesher as bench_mesher measures its own, so that every
// mesher in benchmark/RESULTS.md is judged by the same code:
//   measure_mesh [--mesher NAME] [--domain DOMAIN] [--max-radius R] [--seconds S] FILE METRIC
// FILE is Gmsh MSH 2.2 ascii (it starts with $MeshFormat; its triangles, type 2, are read) or
// FreeFem++'s .msh ("nv nt nbe", then nv lines "x y label", nt lines "i j k label" numbered
// from 1, then the boundary edges). METRIC is a make_metric_field() spec. Coordinates are read
// exactly as decimals. Prints bench_mesher's row: NAME, DOMAIN, METRIC, R, vertices, triangles,
// S (measured by the caller), the smallest angle in the metric sampled at the three vertices
// and the centroid of each triangle, the same at the centroids only, the largest circumradius
// in the metric over R, and "n/a" for completeness (peers guarantee no bound). On stderr: the
// mesh's area, to check that the peer meshed the same domain.
#include <CGAL/Anisotropic_mesh_criteria_2.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Anisotropic_Voronoi_2/metric_presets.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "table_cells.h"

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef CGAL::Anisotropic_mesh_criteria_2<K> Criteria;
typedef CGAL::Anisotropic_metric_2<K> Metric_2;

struct Mesh {
  std::vector<K::Point_2> vertices;
  std::vector<std::array<std::size_t, 3>> triangles; // 0-based
};

struct Reader {
  std::ifstream in;
  std::string file;
  std::string word() {
    std::string w;
    if (!(in >> w)) throw AV::Error(file + ": unexpected end of file");
    return w;
  }
  std::size_t count() {
    const std::string w = word();
    char* end = nullptr;
    const unsigned long n = std::strtoul(w.c_str(), &end, 10);
    if (*end != '\0' || w.empty()) throw AV::Error(file + ": expected a whole number, found '" + w + "'");
    return n;
  }
  K::FT number() {
    const std::string w = word();
    const boost::optional<CGAL::Gmpq> q = AV::IO::parse_decimal(w);
    if (!q) throw AV::Error(file + ": bad number '" + w + "'");
    return *q;
  }
  void expect(const std::string& w) {
    if (word() != w) throw AV::Error(file + ": expected " + w);
  }
};

Mesh read_gmsh(Reader& r) {
  Mesh m;
  const std::string version = r.word();
  if (version.compare(0, 2, "2.") != 0 || r.count() != 0)
    throw AV::Error(r.file + ": only MSH 2.2 ascii is read (Mesh.MshFileVersion = 2.2)");
  r.word(); // data size
  r.expect("$EndMeshFormat");
  r.expect("$Nodes");
  std::map<std::size_t, std::size_t> index; // node number -> vertex
  for (std::size_t i = 0, n = r.count(); i < n; ++i) {
    index[r.count()] = i;
    const K::FT x = r.number(), y = r.number();
    r.number();
    m.vertices.emplace_back(x, y);
  }
  r.expect("$EndNodes");
  r.expect("$Elements");
  for (std::size_t i = 0, n = r.count(); i < n; ++i) {
    r.count();
    const std::size_t type = r.count(), tags = r.count();
    for (std::size_t t = 0; t < tags; ++t) r.word();
    static const std::map<std::size_t, std::size_t> nodes_of{{15, 1}, {1, 2}, {2, 3}};
    const auto k = nodes_of.find(type);
    if (k == nodes_of.end()) throw AV::Error(r.file + ": element type " + std::to_string(type) + " in a 2D mesh");
    std::array<std::size_t, 3> t{};
    for (std::size_t j = 0; j < k->second; ++j) {
      const auto v = index.find(r.count());
      if (v == index.end()) throw AV::Error(r.file + ": element " + std::to_string(i + 1) + " uses an unknown node");
      if (type == 2) t[j] = v->second;
    }
    if (type == 2) m.triangles.push_back(t);
  }
  r.expect("$EndElements");
  return m;
}

Mesh read_freefem(Reader& r, std::size_t nv) {
  Mesh m;
  const std::size_t nt = r.count();
  r.count(); // boundary edges, not needed
  for (std::size_t i = 0; i < nv; ++i) {
    const K::FT x = r.number(), y = r.number();
    r.word();
    m.vertices.emplace_back(x, y);
  }
  for (std::size_t i = 0; i < nt; ++i) {
    std::array<std::size_t, 3> t;
    for (std::size_t& v : t) {
      v = r.count();
      if (v < 1 || v > nv) throw AV::Error(r.file + ": triangle " + std::to_string(i + 1) + " uses vertex " + std::to_string(v));
      --v;
    }
    r.word();
    m.triangles.push_back(t);
  }
  return m;
}

Mesh read_mesh(const std::string& file) {
  Reader r{std::ifstream(file), file};
  if (!r.in) throw AV::Error(file + ": cannot open");
  const std::string first = r.word();
  if (first == "$MeshFormat") return read_gmsh(r);
  char* end = nullptr;
  const unsigned long nv = std::strtoul(first.c_str(), &end, 10);
  if (*end != '\0') throw AV::Error(file + ": neither MSH 2.2 nor FreeFem++ .msh");
  return read_freefem(r, nv);
}

int main(int argc, char** argv) {
  std::string mesher = "peer", domain = "?", seconds = "?";
  double bound = 0;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mesher") && i + 1 < argc) mesher = argv[++i];
    else if (!std::strcmp(argv[i], "--domain") && i + 1 < argc) domain = argv[++i];
    else if (!std::strcmp(argv[i], "--max-radius") && i + 1 < argc) bound = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = argv[++i];
    else args.push_back(argv[i]);
  }
  if (args.size() != 2) {
    std::cerr << "usage: measure_mesh [--mesher NAME] [--domain DOMAIN] [--max-radius R] [--seconds S] FILE METRIC\n";
    return 2;
  }
  try {
    const Mesh m = read_mesh(args[0]);
    const CGAL::Any_metric_field_2<K> field = AV::make_metric_field<K>(args[1]);
    std::vector<Metric_2> at_vertex;
    for (const K::Point_2& p : m.vertices) at_vertex.push_back(field(p));
    double min_angle = 180, min_angle_centroid = 180, max_radius = 0, area = 0;
    for (const auto& t : m.triangles) {
      const Criteria::Triangle p{{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}};
      const K::Point_2 c((p[0].x() + p[1].x() + p[2].x()) / 3, (p[0].y() + p[1].y() + p[2].y()) / 3);
      // The mesher's sample_metrics(): M at the three vertices, then at the centroid.
      const std::vector<Metric_2> samples{at_vertex[t[0]], at_vertex[t[1]], at_vertex[t[2]], field(c)};
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const double a = Criteria::min_angle_degrees(samples[i], p);
        min_angle = (std::min)(min_angle, a);
        if (i == 3) min_angle_centroid = (std::min)(min_angle_centroid, a);
        max_radius = (std::max)(max_radius, Criteria::radius(samples[i], p));
      }
      area += std::abs(CGAL::to_double(CGAL::area(p[0], p[1], p[2])));
    }
    std::cerr << "measure_mesh: " << args[0] << ": area " << std::setprecision(6) << area << "\n";
    std::cout << "| " << mesher << " | " << domain << " | " << args[1] << " | "
              << (bound > 0 ? fixed(bound, 3) : "none") << " | " << m.vertices.size() << " | "
              << m.triangles.size() << " | " << seconds << " | " << angle_down(min_angle) << " | "
              << angle_down(min_angle_centroid) << " | "
              << (bound > 0 ? ratio_up(max_radius / bound) : "—") << " | n/a |" << std::endl;
  } catch (const AV::Error& e) {
    std::cerr << "measure_mesh: " << e.what() << "\n";
    return 1;
  }
}
