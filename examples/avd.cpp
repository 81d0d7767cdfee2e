// avd: the exact anisotropic Voronoi diagram of a site file, from the command line.
// Exit status: 0 success, 1 bad input (file contents, missing file), 2 bad usage.
#include <CGAL/Anisotropic_voronoi_diagram_2.h>
#include <CGAL/Loose_anisotropic_voronoi_diagram_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Algebraic_segment_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/write_svg.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::Point_2 Point;
typedef K::Iso_rectangle_2 Box;
typedef CGAL::Anisotropic_site_2<K> Site;
namespace AV = CGAL::Anisotropic_Voronoi_2;
typedef std::chrono::steady_clock Clock;

const char* const usage =
    "usage: avd SITES.txt [--box XMIN YMIN XMAX YMAX] [--backend bisector|algebraic|conic]\n"
    "           [--svg FILE] [--isocontours] [--dual] [--locate POINTS.txt]\n"
    "           [--method loose|envelope]\n"
    "SITES.txt: one site `x y m11 m12 m22` per line, `#` starts a comment.\n"
    "--method: loose (the default) inserts the sites one by one, in file order, into a loose\n"
    "          diagram (Section 8); envelope computes the true diagram at once (lower envelope).\n"
    "--locate: prints, per point `x y` of POINTS.txt, the index of the site owning it (all\n"
    "          tied indices, comma-separated, on an arc or a vertex); the summary then goes\n"
    "          to stderr.\n";

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string sites, svg, locate, backend = "bisector", method = "loose";
  boost::optional<Box> box;
  bool isocontours = false, dual = false, help = false;
};

Options parse_options(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw Usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--box") {
      CGAL::Gmpq c[4];
      for (CGAL::Gmpq& v : c) {
        const std::string s = value(i);
        const boost::optional<CGAL::Gmpq> q = AV::IO::parse_decimal(s);
        if (!q) throw Usage_error("--box: bad number '" + s + "'");
        v = *q;
      }
      if (!(c[0] < c[2]) || !(c[1] < c[3]))
        throw Usage_error("--box: empty box (needs XMIN < XMAX and YMIN < YMAX)");
      o.box = Box(Point(c[0], c[1]), Point(c[2], c[3]));
    } else if (a == "--backend") {
      o.backend = value(i);
      if (o.backend != "algebraic" && o.backend != "bisector" && o.backend != "conic")
        throw Usage_error("unknown backend '" + o.backend + "' (available: bisector, algebraic, conic)");
    } else if (a == "--method") {
      o.method = value(i);
      if (o.method != "envelope" && o.method != "loose")
        throw Usage_error("unknown method '" + o.method + "' (available: loose, envelope)");
    } else if (a == "--svg") {
      o.svg = value(i);
    } else if (a == "--locate") {
      o.locate = value(i);
    } else if (a == "--isocontours") {
      o.isocontours = true;
    } else if (a == "--dual") {
      o.dual = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw Usage_error("unknown option '" + a + "' (see avd --help)");
    } else if (o.sites.empty()) {
      o.sites = a;
    } else {
      throw Usage_error("unexpected argument '" + a + "' (one site file only)");
    }
  }
  if (o.help) return o;
  if (o.sites.empty()) throw Usage_error("no site file given (see avd --help)");
  if ((o.isocontours || o.dual) && o.svg.empty())
    throw Usage_error(std::string(o.isocontours ? "--isocontours" : "--dual") + " needs --svg");
  return o;
}

// The input, with the line of each item for error messages.
struct Input {
  std::vector<Site> sites;
  std::vector<std::size_t> site_lines;
  std::vector<Point> points;
  std::vector<std::size_t> point_lines;
  Box box;
};

// Reads everything and checks it against the box before the (long) construction starts.
Input read_input(const Options& o) {
  Input in;
  in.sites = AV::IO::read_sites<K>(o.sites, &in.site_lines);
  if (in.sites.empty()) throw AV::Error(o.sites + ": no sites");
  typedef CGAL::Anisotropic_voronoi_diagram_2<K> Default_diagram;
  in.box = o.box ? *o.box : Default_diagram::default_box(in.sites);
  for (std::size_t i = 0; i < in.sites.size(); ++i)
    if (in.box.has_on_unbounded_side(in.sites[i].point))
      throw AV::Parse_error(o.sites, in.site_lines[i], "site lies outside the box");
  if (!o.locate.empty()) {
    in.points = AV::IO::read_points<K>(o.locate, &in.point_lines);
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (in.box.has_on_unbounded_side(in.points[i]))
        throw AV::Parse_error(o.locate, in.point_lines[i], "point lies outside the box");
  }
  return in;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Locates the points, writes the picture and prints the summary; the same for both methods.
template <class Diagram>
void report(const Options& o, const Input& in, const Diagram& d, double construction,
            Clock::time_point start) {
  for (const Point& p : in.points) {
    const std::vector<std::size_t> owners = d.locate(p);
    for (std::size_t i = 0; i < owners.size(); ++i) std::cout << (i ? "," : "") << owners[i];
    std::cout << '\n';
  }

  const typename Diagram::Wedge_report wedges = d.wedge_report();
  const auto dual = d.dual_triangulation();
  if (!o.svg.empty()) {
    AV::IO::Svg_options svg;
    svg.isocontours = o.isocontours;
    if (o.dual && dual) svg.dual_triangles = *dual;
    AV::IO::write_svg(d, o.svg, svg);
  }

  std::ostream& s = o.locate.empty() ? std::cout : std::cerr;
  const auto& arr = d.arrangement();
  s << "sites:            " << in.sites.size() << " (" << o.sites << ")\n"
    << "backend:          " << d.backend().name() << "\n"
    << "method:           " << o.method << "\n"
    << "box:              [" << CGAL::to_double(in.box.xmin()) << ", "
    << CGAL::to_double(in.box.xmax()) << "] x [" << CGAL::to_double(in.box.ymin()) << ", "
    << CGAL::to_double(in.box.ymax()) << "]" << (o.box ? "" : " (default)") << "\n"
    << "arrangement:      V=" << arr.number_of_vertices() << " E=" << arr.number_of_edges()
    << " F=" << arr.number_of_faces() << "\n"
    << "Voronoi vertices: " << d.voronoi_vertices().size() << "\n"
    << "orphans:          " << wedges.orphans.size() << "\n"
    << "wedged:           ";
  if (wedges.unwedged_arcs.empty() && wedges.unwedged_vertices.empty())
    s << "yes\n";
  else
    s << "no (" << wedges.unwedged_arcs.size() << " unwedged arcs, "
      << wedges.unwedged_vertices.size() << " unwedged vertices)\n";
  s << "dual triangles:   ";
  if (dual)
    s << dual->size() << "\n";
  else
    s << "none (not a triangulation: orphans or unwedged arcs/vertices)\n";
  if (!o.svg.empty()) s << "svg:              " << o.svg << "\n";
  s << std::fixed << std::setprecision(3) << "wall time:        " << seconds_since(start)
    << " s (construction " << construction << " s)\n";
}

// The diagram is never freed: the process ends after the report, and freeing the arrangement
// record by record took a twentieth of a loose run.
template <class Backend>
void run(const Options& o, const Input& in, Clock::time_point start) {
  const Clock::time_point t0 = Clock::now();
  if (o.method == "loose") {
    auto& d = *new CGAL::Loose_anisotropic_voronoi_diagram_2<K, Backend>(in.box);
    const std::size_t n = in.sites.size(), every = n >= 2000 ? n / 10 : n + 1;
    for (std::size_t i = 0; i < n; ++i) {
      d.insert(in.sites[i]);
      if ((i + 1) % every == 0)
        std::cerr << "avd: inserted " << i + 1 << " of " << n << " sites, "
                  << std::setprecision(1) << std::fixed << seconds_since(t0) << " s\n";
    }
    report(o, in, d, seconds_since(t0), start);
  } else {
    const auto& d =
        *new CGAL::Anisotropic_voronoi_diagram_2<K, Backend>(in.sites.begin(), in.sites.end(), in.box);
    report(o, in, d, seconds_since(t0), start);
  }
}

// CGAL's failure messages span several lines; the tool reports one.
std::string one_line(std::string m) {
  while (!m.empty() && m.back() == '\n') m.pop_back();
  for (std::size_t i; (i = m.find('\n')) != std::string::npos;) m.replace(i, 1, "; ");
  return m;
}

} // namespace

int main(int argc, char** argv) {
  const Clock::time_point start = Clock::now();
  Options o;
  try {
    o = parse_options(argc, argv);
  } catch (const Usage_error& e) {
    std::cerr << "avd: " << e.what() << '\n';
    return 2;
  }
  if (o.help) {
    std::cout << usage;
    return 0;
  }
  try {
    const Input in = read_input(o);
    if (o.backend == "conic")
      run<AV::Conic_backend<K>>(o, in, start);
    else if (o.backend == "algebraic")
      run<AV::Algebraic_segment_backend<K>>(o, in, start);
    else
      run<AV::Bisector_conic_backend<K>>(o, in, start);
  } catch (const std::exception& e) {
    std::cerr << "avd: " << one_line(e.what()) << '\n';
    return 1;
  }
  return 0;
}
