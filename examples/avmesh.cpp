// avmesh: guaranteed-quality anisotropic meshing of a Triangle .poly file by Voronoi refinement
// (Section 9), in the spirit of `triangle -pq20`.
// Exit status: 0 success (also when --max-sites stops refinement: the report says so),
// 1 bad input (file contents, missing file, metric), 2 bad usage.
#include <CGAL/Anisotropic_mesher_2.h>
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_poly.h>
#include <CGAL/Anisotropic_Voronoi_2/validate_pslg.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/write_mesh.h>
#include <CGAL/Anisotropic_Voronoi_2/metric_presets.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef CGAL::Any_metric_field_2<K> Field;
typedef CGAL::Anisotropic_mesh_criteria_2<K> Criteria;
typedef std::chrono::steady_clock Clock;

const char* const usage =
    "usage: avmesh INPUT.poly [--metric SPEC] [--min-angle DEG] [--max-radius R]\n"
    "              [--max-sites N] [--output BASENAME] [--format node,vtu,msh,svg]\n"
    "              [--svg-diagram] [--convex-hull] [--no-normalize] [--no-seeds]\n"
    "              [--look-ahead K] [--backend bisector|algebraic]\n"
    "              [--quiet|--verbose]\n"
    "--min-angle: no angle below DEG degrees as measured by M at the vertices and centroid of\n"
    "             each triangle (default 20, at most 20.7); --max-radius: circumradius in M at\n"
    "             most R there (1/sqrt(3) ~ 0.58 gives unit edges). --max-sites: stop there and\n"
    "             say so. --output: default INPUT without .poly, plus .1. --format: default node,svg.\n"
    "--svg-diagram: draw the anisotropic Voronoi diagram under the mesh (like Figure 1).\n"
    "--convex-hull: mesh the convex hull of the input (triangle -c; without it, segments that\n"
    "             enclose no region give an empty mesh and a warning). --no-normalize: define the\n"
    "             diagram by M itself instead of (det M)^(-1/2) M (Section 9's variant).\n"
    "--no-seeds:  with --max-radius, do not place sites front by front from the boundary\n"
    "             before refinement (then every site is a split point or a Voronoi vertex).\n"
    "--look-ahead: with --max-radius, each site measures in the diagram with the intersection\n"
    "             of its M and M turned as the field turns K R unit lengths both ways along\n"
    "             M's long axis (default 0.8; 0: M alone, as in Section 9): fewer triangles\n"
    "             where M turns within an element.\n"
    "--backend: the arrangement traits of the diagram: this package's filtered conic traits\n"
    "             (default) or CGAL's algebraic segment traits (slower; see the manual).\n"
    "--metric SPEC (default identity):\n";

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string input, metric = "identity", output, formats = "node,svg", backend = "bisector";
  double min_angle = 20, max_radius = 0, look_ahead = 0.8;
  std::size_t max_sites = 0;
  bool convex_hull = false, normalize = true, seeds = true, svg_diagram = false, quiet = false, verbose = false,
       help = false;
};

double number(const std::string& option, const std::string& s) {
  std::size_t end = 0;
  double v = 0;
  try {
    v = std::stod(s, &end);
  } catch (const std::exception&) {
    end = 0;
  }
  if (end != s.size() || s.empty()) throw Usage_error(option + ": bad number '" + s + "'");
  return v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw Usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") o.help = true;
    else if (a == "--metric") o.metric = value(i);
    else if (a == "--min-angle") o.min_angle = number(a, value(i));
    else if (a == "--max-radius") o.max_radius = number(a, value(i));
    else if (a == "--look-ahead") {
      o.look_ahead = number(a, value(i));
      if (!(o.look_ahead >= 0) || !std::isfinite(o.look_ahead)) throw Usage_error("--look-ahead: needs a number >= 0");
    }
    else if (a == "--max-sites") {
      const double n = number(a, value(i));
      if (!(n >= 1) || n != static_cast<double>(static_cast<std::size_t>(n)))
        throw Usage_error("--max-sites: needs a positive whole number");
      o.max_sites = static_cast<std::size_t>(n);
    } else if (a == "--output") o.output = value(i);
    else if (a == "--backend") {
      o.backend = value(i);
      if (o.backend != "algebraic" && o.backend != "bisector")
        throw Usage_error("unknown backend '" + o.backend + "' (available: bisector, algebraic)");
    }
    else if (a == "--format") o.formats = value(i);
    else if (a == "--svg-diagram") o.svg_diagram = true;
    else if (a == "--convex-hull") o.convex_hull = true;
    else if (a == "--no-normalize") o.normalize = false;
    else if (a == "--no-seeds") o.seeds = false;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--verbose") o.verbose = true;
    else if (!a.empty() && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
    else if (o.input.empty()) o.input = a;
    else throw Usage_error("more than one input file ('" + o.input + "', '" + a + "')");
  }
  if (o.help) return o;
  if (o.input.empty()) throw Usage_error("no input .poly file given");
  if (o.output.empty()) { // Triangle's foo.1.*: foo.poly itself would be overwritten
    o.output = o.input;
    if (o.output.size() > 5 && o.output.compare(o.output.size() - 5, 5, ".poly") == 0)
      o.output.resize(o.output.size() - 5);
    o.output += ".1";
  }
  std::istringstream f(o.formats);
  for (std::string x; std::getline(f, x, ',');)
    if (x != "node" && x != "vtu" && x != "msh" && x != "svg")
      throw Usage_error("--format: unknown format '" + x + "' (available: node, vtu, msh, svg)");
  if (o.svg_diagram && o.formats.find("svg") == std::string::npos)
    throw Usage_error("--svg-diagram needs the svg format");
  return o;
}

bool wants(const Options& o, const std::string& format) {
  return ("," + o.formats + ",").find("," + format + ",") != std::string::npos;
}

// Progress on stderr, at most every two seconds.
struct Progress {
  bool on;
  Clock::time_point start = Clock::now(), last = start;
  template <class Mesher>
  void after_step(const Mesher& m) {
    if (!on || Clock::now() - last < std::chrono::seconds(2)) return;
    last = Clock::now();
    std::cerr << "avmesh: " << m.report().sites << " sites (" << m.report().seeds << " seeds, "
              << m.report().segment_splits << " segment splits), "
              << std::chrono::duration<double>(last - start).count() << " s\n";
  }
};

std::string point_text(const K::Point_2& p) {
  std::ostringstream os;
  os << "(" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ")";
  return os.str();
}

template <class Backend>
int run(const Options& o) {
  typedef CGAL::Anisotropic_refinement_traits_2<Field, Backend> Traits;
  typedef CGAL::Anisotropic_mesher_2<Traits, Criteria> Mesher;
  const Clock::time_point start = Clock::now();
  int first = 1;
  AV::Pslg_2<K> X = AV::IO::read_poly<K>(o.input, &first);
  AV::validate_pslg(X, o.input, first);
  X.convex_hull = o.convex_hull;
  if (X.vertices.empty()) throw AV::Error(o.input + ": no vertices");
  Field field;
  try {
    field = AV::make_metric_field<K>(o.metric);
  } catch (const AV::Error& e) {
    throw Usage_error(e.what());
  }
  const Criteria criteria = [&] {
    try {
      return Criteria(o.min_angle, o.max_radius);
    } catch (const AV::Error& e) {
      throw Usage_error(e.what());
    }
  }();
  std::unique_ptr<Mesher> mesher_ptr;
  try { // a metric that is not positive definite somewhere: name the input with the point
    mesher_ptr = std::make_unique<Mesher>(X, Traits(field, o.normalize, o.look_ahead), criteria, o.max_sites);
    const typename Mesher::Report& r = mesher_ptr->report();
    for (const auto& w : r.input_angle_warnings)
      std::cerr << "avmesh: warning: " << o.input << ": input angle of " << w.degrees
                << " degrees in the metric at vertex " << w.vertex + first << " "
                << point_text(X.vertices[w.vertex]) << ", below the " << r.input_angle_bound_degrees
                << " degrees Theorem 11 needs; small angles there are left as the input forces\n";
    const Progress progress{!o.quiet};
    if (o.seeds) mesher_ptr->seed_frontally(progress);
    mesher_ptr->refine_mesh(progress);
  } catch (const AV::Invalid_metric_error& e) {
    throw AV::Error(o.input + ": " + e.what());
  }
  Mesher& mesher = *mesher_ptr;
  const typename Mesher::Report& r = mesher.report();
  const AV::Indexed_mesh_2<K> m = mesher.mesh();
  if (wants(o, "node")) AV::IO::write_triangle_files(m, o.output);
  if (wants(o, "vtu")) AV::IO::write_vtu(m, o.output + ".vtu");
  if (wants(o, "msh")) AV::IO::write_gmsh(m, o.output + ".msh");
  if (wants(o, "svg")) {
    if (o.svg_diagram) AV::IO::write_mesh_svg(m, o.output + ".svg", AV::IO::Mesh_svg_options(), mesher.diagram());
    else AV::IO::write_mesh_svg(m, o.output + ".svg");
  }
  if (m.triangles.empty()) // (Triangle's own behaviour, but seldom what was meant)
    std::cerr << "avmesh: warning: " << o.input << ": the mesh is empty: no triangle lies inside "
              << "the segments and outside the holes (--convex-hull meshes the convex hull)\n";
  // The quality reached, measured as the criteria measure it (in double, for the report).
  double min_angle = 180, max_radius = 0;
  for (const auto& t : m.triangles) {
    const typename Criteria::Triangle p{{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}};
    for (const auto& M : mesher.sample_metrics(t)) {
      min_angle = std::min(min_angle, Criteria::min_angle_degrees(M, p));
      max_radius = std::max(max_radius, Criteria::radius(M, p));
    }
  }
  if (!o.quiet) {
    std::cout << "input:              " << o.input << " (" << X.vertices.size() << " vertices, "
              << X.segments.size() << " segments, " << X.holes.size() << " holes)\n"
              << "metric:             " << field.name() << (o.normalize ? " (diagram: det-normalised)" : "") << "\n"
              << "backend:            " << Backend::name() << "\n"
              << "sites:              " << r.sites << " (" << r.seeds << " seeds, " << r.segment_splits << " segment splits, "
              << r.violators_inserted << " violators (" << r.arc_violators << " on arcs), " << r.vetoed
              << " vetoed by encroachment)\n"
              << "splits off midpoint: " << r.splits_moved << " (into the encroaching cell), "
              << r.splits_outside_cells << " (no point of the cell found), " << r.splits_on_small_angle_shells
              << " (kept on shells at small input angles)\n"
              << "triangles:          " << m.triangles.size() << "\n"
              << "min angle (metric): ";
    if (m.triangles.empty()) std::cout << "none (no triangles)\n";
    else std::cout << min_angle << " degrees (bound " << o.min_angle << ")\n";
    if (o.max_radius > 0)
      std::cout << "max radius (metric): " << max_radius << " (bound " << o.max_radius << ")\n";
    std::cout << "forced by input:    " << r.forced_triangles.size() << " triangles\n";
    if (o.verbose)
      for (const auto& t : r.forced_triangles)
        std::cout << "  forced triangle " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    std::cout << "complete:           "
              << (r.budget_exhausted ? "no (--max-sites reached, violators left)"
                  : r.unresolved     ? "no (violators left that could not be treated)"
                                     : "yes")
              << "\n"
              << "time:               " << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
  }
  if (r.budget_exhausted)
    std::cerr << "avmesh: stopped at --max-sites " << o.max_sites << ": the mesh does not meet the bounds yet\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    if (o.help) {
      std::cout << usage << AV::metric_presets_help();
      return 0;
    }
    return o.backend == "algebraic" ? run<AV::Algebraic_segment_backend<K>>(o)
                                    : run<AV::Bisector_conic_backend<K>>(o);
  } catch (const Usage_error& e) {
    std::cerr << "avmesh: " << e.what() << " (avmesh --help for usage)\n";
    return 2;
  } catch (const AV::Error& e) { // messages start with the file (and line) they concern
    std::cerr << "avmesh: " << e.what() << "\n";
    return 1;
  }
}
