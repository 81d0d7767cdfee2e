// SVG drawing of an anisotropic Voronoi diagram. Drawing only: the exact arcs are sampled in
// double (internal/sample_arc.h), nothing here feeds back into the computation.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_SVG_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_SVG_H

#include <CGAL/Anisotropic_Voronoi_2/IO/write_atomically.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/sample_arc.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <locale>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace IO {

struct Svg_options {
  /// Width of the box in pixels; the height follows its aspect ratio.
  double width = 800;
  /// Draw the isocontours d_v(p) = k * step of each face's owner v, clipped to the face
  /// (Figure 3 of Labelle & Shewchuk).
  bool isocontours = false;
  /// Spacing of the isocontours in metric distance; 0 picks one from the cell sizes.
  double isocontour_step = 0;
  /// Triangles (site indices) drawn as segments between sites, e.g. dual_triangulation().
  std::vector<std::array<std::size_t, 3>> dual_triangles;
};

namespace internal {

typedef std::pair<double, double> Svg_point;

// The page of a drawing: the rectangle [xmin, xmax] x [ymin, ymax] scaled to `width` pixels,
// y axis up, inside a margin.
class Svg_page {
public:
  static constexpr double margin = 10;

  Svg_page(double xmin, double ymin, double xmax, double ymax, double width)
    : x0_(xmin), y1_(ymax), width_(width), scale_(width / (xmax - xmin)),
      height_(scale_ * (ymax - ymin)) {}

  double scale() const { return scale_; }

  Svg_point pixel(const Svg_point& p) const {
    return {margin + (p.first - x0_) * scale_, margin + (y1_ - p.second) * scale_};
  }

  // Sets the number format, opens the <svg> element and paints the rectangle white.
  void begin(std::ostream& os) const {
    os.imbue(std::locale::classic());
    os.setf(std::ios::fixed);
    os.precision(2);
    const double m = margin;
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ + 2 * m
       << "\" height=\"" << height_ + 2 * m << "\" viewBox=\"0 0 " << width_ + 2 * m << ' '
       << height_ + 2 * m << "\">\n"
       << "<rect x=\"" << m << "\" y=\"" << m << "\" width=\"" << width_ << "\" height=\""
       << height_ << "\" fill=\"white\"/>\n";
  }

  static void end(std::ostream& os) { os << "</svg>\n"; }

  // Path data of a polyline in pixels.
  void append(std::ostream& os, const std::vector<Svg_point>& r, bool closed) const {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Svg_point p = pixel(r[i]);
      os << (i == 0 ? 'M' : 'L') << p.first << ' ' << p.second;
    }
    if (closed) os << 'Z';
  }

private:
  double x0_, y1_, width_, scale_, height_;
};

// Draws a diagram: write() as a page of its own, write_layers() onto a page shared with
// other drawings (write_mesh_svg()).
template <class Diagram>
class Svg_writer {
public:
  typedef Svg_point P;
  typedef std::vector<P> Ring;
  typedef typename Diagram::Halfedge_const_handle Halfedge;
  typedef typename Diagram::Face_const_handle Face;

  // The page of the diagram's box, `width` pixels wide.
  static Svg_page page(const Diagram& d, double width) {
    const auto& b = d.box();
    return Svg_page(CGAL::to_double(b.xmin()), CGAL::to_double(b.ymin()),
                    CGAL::to_double(b.xmax()), CGAL::to_double(b.ymax()), width);
  }

  Svg_writer(const Diagram& d, const Svg_options& o) : Svg_writer(d, o, page(d, o.width)) {}

  Svg_writer(const Diagram& d, const Svg_options& o, const Svg_page& page)
    : d_(d), o_(o), page_(page) {}

  void write(std::ostream& os) const {
    page_.begin(os);
    write_layers(os);
    Svg_page::end(os);
  }

  // Orphan faces, isocontours, arcs, the box, the dual triangles and the sites.
  void write_layers(std::ostream& os) const {
    const std::vector<Face> faces = d_.voronoi_faces();
    std::vector<std::vector<Ring>> boundaries;
    for (Face f : faces) boundaries.push_back(boundary(f));

    os << "<g id=\"orphans\" fill=\"#f6b26b\" fill-rule=\"evenodd\" stroke=\"none\">\n";
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (d_.is_orphan(faces[i])) {
        os << "<path d=\"";
        for (const Ring& r : boundaries[i]) append(os, r, true);
        os << "\"/>\n";
      }
    os << "</g>\n";

    if (o_.isocontours) write_isocontours(os, faces, boundaries);

    os << "<path id=\"arcs\" fill=\"none\" stroke=\"black\" stroke-width=\"1.2\" "
          "stroke-linejoin=\"round\" d=\"";
    for (Halfedge h : d_.voronoi_arcs()) append(os, sample(h), false);
    const auto& b = d_.box();
    const P lo = pixel({CGAL::to_double(b.xmin()), CGAL::to_double(b.ymin())}),
            hi = pixel({CGAL::to_double(b.xmax()), CGAL::to_double(b.ymax())});
    os << "\"/>\n<rect id=\"box\" x=\"" << lo.first << "\" y=\"" << hi.second << "\" width=\""
       << hi.first - lo.first << "\" height=\"" << lo.second - hi.second
       << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";

    if (!o_.dual_triangles.empty()) write_dual(os);

    os << "<g id=\"sites\" fill=\"black\">\n";
    for (const auto& s : d_.sites()) {
      const P p = pixel(site_point(s));
      os << "<circle cx=\"" << p.first << "\" cy=\"" << p.second << "\" r=\"2.5\"/>\n";
    }
    os << "</g>\n";
  }

private:
  template <class Site>
  static P site_point(const Site& s) {
    return {CGAL::to_double(s.point.x()), CGAL::to_double(s.point.y())};
  }
  P pixel(const P& p) const { return page_.pixel(p); }
  // The curve of h from its source to its target (drawing only).
  Ring sample(Halfedge h) const { return CGAL::Anisotropic_Voronoi_2::internal::sample_arc(d_, h); }

  // The sampled outer boundary and holes of a face, each a closed ring.
  std::vector<Ring> boundary(Face f) const {
    std::vector<Ring> rings;
    auto add = [&](typename Diagram::Arrangement_2::Ccb_halfedge_const_circulator c) {
      Ring r;
      auto e = c;
      do {
        const Ring s = sample(e);
        r.insert(r.end(), s.begin(), s.end() - 1);
      } while (++e != c);
      rings.push_back(r);
    };
    add(f->outer_ccb());
    for (auto it = f->inner_ccbs_begin(); it != f->inner_ccbs_end(); ++it) add(*it);
    return rings;
  }

  void append(std::ostream& os, const Ring& r, bool closed) const { page_.append(os, r, closed); }

  template <class Site>
  static double distance(const Site& s, const P& p) {
    const double dx = p.first - CGAL::to_double(s.point.x()),
                 dy = p.second - CGAL::to_double(s.point.y());
    return std::sqrt(CGAL::to_double(s.metric.m11()) * dx * dx +
                     2 * CGAL::to_double(s.metric.m12()) * dx * dy +
                     CGAL::to_double(s.metric.m22()) * dy * dy);
  }

  // Per face, the owner's ellipses between the smallest and largest distance the face
  // reaches (on its boundary, or 0 at the owner's own site), clipped to the face.
  void write_isocontours(std::ostream& os, const std::vector<Face>& faces,
                         const std::vector<std::vector<Ring>>& boundaries) const {
    std::vector<std::pair<double, double>> range(faces.size());
    std::vector<double> home_max;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& site = d_.sites()[d_.owner(faces[i])];
      double lo = HUGE_VAL, hi = 0;
      for (const Ring& r : boundaries[i])
        for (const P& p : r) {
          const double v = distance(site, p);
          lo = (std::min)(lo, v);
          hi = (std::max)(hi, v);
        }
      if (!d_.is_orphan(faces[i])) {
        lo = 0;
        home_max.push_back(hi);
      }
      range[i] = {lo, hi};
    }
    double step = o_.isocontour_step;
    if (!(step > 0)) { // a fifth of the median reach of a cell from its site
      if (home_max.empty()) return;
      std::nth_element(home_max.begin(), home_max.begin() + home_max.size() / 2, home_max.end());
      step = home_max[home_max.size() / 2] / 5;
      if (!(step > 0)) return;
    }
    os << "<g id=\"isocontours\" fill=\"none\" stroke=\"#6d9eeb\" stroke-width=\"0.6\">\n";
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& site = d_.sites()[d_.owner(faces[i])];
      const double a = CGAL::to_double(site.metric.m11()), b = CGAL::to_double(site.metric.m12()),
                   c = CGAL::to_double(site.metric.m22());
      // Eigen-decomposition: lambda_max along the angle theta.
      const double h = std::hypot((a - c) / 2, b), l_max = (a + c) / 2 + h,
                   l_min = (a * c - b * b) / l_max, theta = 0.5 * std::atan2(2 * b, a - c);
      const P ctr = pixel(site_point(site));
      os << "<clipPath id=\"face" << i << "\"><path clip-rule=\"evenodd\" d=\"";
      for (const Ring& r : boundaries[i]) append(os, r, true);
      os << "\"/></clipPath>\n<g clip-path=\"url(#face" << i << ")\">\n";
      for (long k = std::max(1L, long(std::ceil(range[i].first / step)));
           k * step <= range[i].second; ++k)
        os << "<ellipse cx=\"" << ctr.first << "\" cy=\"" << ctr.second << "\" rx=\""
           << page_.scale() * k * step / std::sqrt(l_max) << "\" ry=\""
           << page_.scale() * k * step / std::sqrt(l_min) << "\" transform=\"rotate("
           << -theta * 180 / M_PI << ' ' << ctr.first << ' ' << ctr.second << ")\"/>\n";
      os << "</g>\n";
    }
    os << "</g>\n";
  }

  void write_dual(std::ostream& os) const {
    std::set<std::pair<std::size_t, std::size_t>> edges;
    for (const auto& t : o_.dual_triangles)
      for (int i = 0; i < 3; ++i)
        edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
    os << "<path id=\"dual\" fill=\"none\" stroke=\"#cc0000\" stroke-width=\"0.8\" d=\"";
    for (const auto& e : edges)
      append(os, {site_point(d_.sites()[e.first]), site_point(d_.sites()[e.second])}, false);
    os << "\"/>\n";
  }

  const Diagram& d_;
  const Svg_options& o_;
  Svg_page page_;
};

} // namespace internal

/*!
 * Writes an SVG drawing of `d` (a `CGAL::Anisotropic_voronoi_diagram_2`) to `file`, y axis up:
 * the box, the Voronoi arcs, the sites as dots, orphan faces filled, and optionally the
 * isocontours and dual triangles of `o`. The file is written as `file.tmp` and renamed at the
 * end, so an existing `file` survives a failure. Throws Error when the file cannot be written.
 */
template <class Diagram>
void write_svg(const Diagram& d, const std::string& file, const Svg_options& o = Svg_options()) {
  internal::write_atomically(file,
                             [&](std::ostream& os) { internal::Svg_writer<Diagram>(d, o).write(os); });
}

} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
