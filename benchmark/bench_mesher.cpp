// Timed driver: the anisotropic mesher on bundled domains and metrics, and CGAL's
// Delaunay_mesher_2 on the same domains for the isotropic case.
//   bench_mesher [--data DIR] [--max-sites N] [--no-seeds|--seeds] [--look-ahead K] [--header] CASE...
//   bench_mesher [--data DIR] [--header] --mesh2 R DOMAIN...
// A CASE is DOMAIN:METRIC[:MAX_RADIUS[:MIN_ANGLE]]: DIR/DOMAIN.poly (default DIR data/poly),
// a make_metric_field() spec (it may contain ':' itself; the trailing plain numbers are the
// bounds), the circumradius bound in the metric (default none) and the angle bound (default 20).
// Each case prints one markdown row: mesher, domain, metric, radius bound, sites, triangles,
// seconds (mesher construction, refinement and mesh()), the smallest angle in the metric sampled
// at the three vertices and the centroid of every triangle (Criteria::min_angle_degrees on the
// mesher's sample_metrics), the same at the centroids only, the largest circumradius in the
// metric over the bound, and whether refinement completed. --header prints the table's header.
// Options apply to the cases after them (--max-sites 0: no budget; with a radius bound the
// mesher seeds Omega frontally first, as avmesh does, unless --no-seeds; --look-ahead is the
// traits' look_ahead, 0.8 by default, as in avmesh). CGAL's modular gcd may also
// print "UNLUCKY PRIME !!" on stdout; run_mesher.sh keeps the rows only.
//
// --mesh2 R: Delaunay_mesher_2 (Epick, criteria B = 0.125, i.e. 20.7 degrees) with the edge bound
// R sqrt(3), the edge of the equilateral triangle of circumradius R, so that its size matches a
// circumradius bound R; the identity metric measures it.
#include <CGAL/Anisotropic_mesher_2.h>
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_poly.h>
#include <CGAL/Anisotropic_Voronoi_2/metric_presets.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <list>
#include <sstream>
#include <string>
#include <vector>

#include "table_cells.h"

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef CGAL::Any_metric_field_2<K> Field;
typedef CGAL::Anisotropic_refinement_traits_2<Field> Traits;
typedef CGAL::Anisotropic_mesh_criteria_2<K> Criteria;
typedef CGAL::Anisotropic_mesher_2<Traits, Criteria> Mesher;
typedef CGAL::Anisotropic_metric_2<K> Metric_2;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Triangulation_vertex_base_2<Epick> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<Epick> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<Epick, Tds> CDT;
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Mesh2_criteria;

typedef std::chrono::steady_clock Clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The quality columns, accumulated triangle by triangle.
struct Quality {
  double min_angle = 180, min_angle_centroid = 180, max_radius = 0;
  // samples: the metrics at the three vertices, then at the centroid.
  void add(const Criteria::Triangle& t, const std::vector<Metric_2>& samples) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double a = Criteria::min_angle_degrees(samples[i], t);
      min_angle = (std::min)(min_angle, a);
      if (i == 3) min_angle_centroid = (std::min)(min_angle_centroid, a);
      max_radius = (std::max)(max_radius, Criteria::radius(samples[i], t));
    }
  }
};

void print_row(const std::string& mesher, const std::string& domain, const std::string& metric,
               double bound, std::size_t sites, std::size_t triangles, double seconds,
               const Quality& q, const std::string& complete) {
  std::cout << "| " << mesher << " | " << domain << " | " << metric << " | "
            << (bound > 0 ? fixed(bound, 3) : "none") << " | " << sites << " | " << triangles
            << " | " << std::setprecision(3) << seconds << " | " << angle_down(q.min_angle) << " | "
            << angle_down(q.min_angle_centroid) << " | "
            << (bound > 0 ? ratio_up(q.max_radius / bound) : "—") << " | " << complete << " |"
            << std::endl;
}

// The bundled domains are valid PSLGs (test_mesh_io checks them), so they are not re-validated.
AV::Pslg_2<K> read_domain(const std::string& dir, const std::string& domain) {
  return AV::IO::read_poly<K>(dir + "/" + domain + ".poly");
}

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && s.find_first_of(",=") == std::string::npos;
}

struct Case {
  std::string domain, metric;
  double max_radius = 0, min_angle = 20;
};

// DOMAIN:METRIC[:MAX_RADIUS[:MIN_ANGLE]], the metric spec keeping its own ':'s.
Case parse_case(const std::string& arg) {
  std::vector<std::string> f = AV::internal::metric_presets::split(arg, ':');
  if (f.size() < 2) throw AV::Error("case '" + arg + "': expected DOMAIN:METRIC[:R[:ANGLE]]");
  std::vector<double> bounds;
  while (f.size() > 2 && bounds.size() < 2 && is_number(f.back())) {
    bounds.insert(bounds.begin(), std::strtod(f.back().c_str(), nullptr));
    f.pop_back();
  }
  Case c;
  c.domain = f[0];
  for (std::size_t i = 1; i < f.size(); ++i) c.metric += (i > 1 ? ":" : "") + f[i];
  if (!bounds.empty()) c.max_radius = bounds[0];
  if (bounds.size() > 1) c.min_angle = bounds[1];
  return c;
}

// Progress on stderr every 10 seconds: long runs are otherwise silent for minutes.
struct Progress {
  std::string name;
  Clock::time_point start = Clock::now(), last = start;
  void after_step(const Mesher& m) {
    if (Clock::now() - last < std::chrono::seconds(10)) return;
    last = Clock::now();
    std::cerr << "bench_mesher: " << name << ": " << m.report().sites << " sites, "
              << std::setprecision(3) << since(start) << " s" << std::endl;
  }
};

void run_mesher(const std::string& dir, const std::string& arg, std::size_t max_sites, bool seeds, double look_ahead) {
  const Case c = parse_case(arg);
  const AV::Pslg_2<K> X = read_domain(dir, c.domain);
  const Field field = AV::make_metric_field<K>(c.metric);
  const Criteria criteria(c.min_angle, c.max_radius);
  AV::Bisector_conic_filter::reset_failures();
  const Clock::time_point t0 = Clock::now();
  Mesher mesher(X, Traits(field, true, look_ahead), criteria, max_sites);
  const Progress progress{arg};
  if (seeds) mesher.seed_frontally(progress);
  mesher.refine_mesh(progress);
  const AV::Indexed_mesh_2<K> m = mesher.mesh();
  const double seconds = since(t0);
  Quality q;
  for (const auto& t : m.triangles)
    q.add({{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}}, mesher.sample_metrics(t));
  const Mesher::Report& r = mesher.report();
  std::string complete = r.budget_exhausted ? "no (max sites " + std::to_string(max_sites) + ")"
                         : r.unresolved     ? "no (unresolved)"
                                            : "yes";
  if (!r.forced_triangles.empty())
    complete += ", " + std::to_string(r.forced_triangles.size()) + " forced by input";
  print_row("Anisotropic_mesher_2 " + fixed(c.min_angle, 1) + "°" + (r.seeds ? ", seeded" : "") +
                (look_ahead != 0.8 ? ", look-ahead " + fixed(look_ahead, 2) : ""), c.domain, c.metric,
            c.max_radius, r.sites, m.triangles.size(), seconds, q, complete);
  std::cerr << arg << ": " << AV::Bisector_conic_filter::failures()
            << " filter failures in the bisector conic traits" << std::endl;
}

void run_mesh2(const std::string& dir, const std::string& domain, double R) {
  const AV::Pslg_2<K> X = read_domain(dir, domain);
  std::vector<Epick::Point_2> points;
  for (const K::Point_2& p : X.vertices) points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  std::list<Epick::Point_2> seeds;
  for (const K::Point_2& h : X.holes) seeds.emplace_back(CGAL::to_double(h.x()), CGAL::to_double(h.y()));
  const Clock::time_point t0 = Clock::now();
  CDT cdt;
  std::vector<CDT::Vertex_handle> v;
  for (const Epick::Point_2& p : points) v.push_back(cdt.insert(p));
  for (const auto& s : X.segments) cdt.insert_constraint(v[s[0]], v[s[1]]);
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Mesh2_criteria(0.125, R * std::sqrt(3.0)), false);
  const double seconds = since(t0);
  Quality q;
  std::size_t triangles = 0;
  const std::vector<Metric_2> identity(4, Metric_2());
  const auto exact = [](const Epick::Point_2& p) { return K::Point_2(p.x(), p.y()); };
  for (CDT::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) {
      ++triangles;
      q.add({{exact(f->vertex(0)->point()), exact(f->vertex(1)->point()), exact(f->vertex(2)->point())}}, identity);
    }
  print_row("Mesh_2 (B 0.125, edge ≤ R√3)", domain, "identity", R, cdt.number_of_vertices(), triangles,
            seconds, q, "yes");
}

int main(int argc, char** argv) {
  std::string dir = "data/poly";
  std::size_t max_sites = 0;
  double mesh2 = 0;
  bool seeds = true;
  double look_ahead = 0.8;
  try {
    for (int i = 1; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--data") && i + 1 < argc) dir = argv[++i];
      else if (!std::strcmp(argv[i], "--max-sites") && i + 1 < argc) max_sites = std::strtoul(argv[++i], nullptr, 10);
      else if (!std::strcmp(argv[i], "--mesh2") && i + 1 < argc) mesh2 = std::atof(argv[++i]);
      else if (!std::strcmp(argv[i], "--no-seeds")) seeds = false;
      else if (!std::strcmp(argv[i], "--seeds")) seeds = true;
      else if (!std::strcmp(argv[i], "--look-ahead") && i + 1 < argc) look_ahead = std::atof(argv[++i]);
      else if (!std::strcmp(argv[i], "--header"))
        std::cout << "| mesher | domain | metric | max radius R | sites | triangles | seconds | "
                     "min angle (°), vertices + centroid | min angle (°), centroid | max radius / R | complete |\n"
                     "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|"
                  << std::endl;
      else if (argv[i][0] == '-') {
        std::cerr << "bench_mesher: unknown option " << argv[i] << "\n";
        return 2;
      } else if (mesh2 > 0) run_mesh2(dir, argv[i], mesh2);
      else run_mesher(dir, argv[i], max_sites, seeds, look_ahead);
    }
  } catch (const AV::Error& e) {
    std::cerr << "bench_mesher: " << e.what() << "\n";
    return 1;
  }
}
