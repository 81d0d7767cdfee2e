// SVG drawing of an anisotropic Voronoi diagram. Drawing only: the exact arcs are sampled in
// double, nothing here feeds back into the computation.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_SVG_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_SVG_H

#include <CGAL/Anisotropic_Voronoi_2/IO/write_atomically.h>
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
  static constexpr int samples_per_half = 24;

  template <class Site>
  static P site_point(const Site& s) {
    return {CGAL::to_double(s.point.x()), CGAL::to_double(s.point.y())};
  }
  P pixel(const P& p) const { return page_.pixel(p); }
  P point(typename Diagram::Vertex_const_handle v) const {
    return d_.backend().to_double(v->point());
  }

  /*!
   * The curve of h from its source to its target. A Voronoi arc lies on the bisector conic of
   * its first two owners; its y at a sampled x is the root of the quadratic nearest the
   * previous sample, marching from an interior point of the arc towards both ends. An
   * x-monotone arc can only become vertical at an end, where y changes like the square root
   * of the distance in x: the x steps shrink quadratically towards the ends so that the
   * samples stay evenly spread along the arc there. Box sides, lines and vertical arcs are
   * straight.
   */
  Ring sample(Halfedge h) const {
    const P s = point(h->source()), t = point(h->target());
    const std::vector<std::size_t> o = d_.owners(h);
    if (d_.on_box_boundary(h) || o.size() < 2 || d_.backend().is_vertical(h->curve()))
      return {s, t};
    const auto f = typename Diagram::Geom_traits().construct_bisector_coefficients_2_object()(
        d_.sites()[o[0]], d_.sites()[o[1]]);
    if (f[0] == 0 && f[1] == 0 && f[2] == 0) return {s, t}; // equal metrics: a line
    std::array<double, 6> c;
    for (int i = 0; i < 6; ++i) c[i] = CGAL::to_double(f[i]);
    const P q = d_.backend().to_double(d_.backend().interior_point(h->curve()));
    Ring r = march(c, q, s);
    std::reverse(r.begin(), r.end());
    r.push_back(q);
    const Ring r2 = march(c, q, t);
    r.insert(r.end(), r2.begin(), r2.end());
    return r;
  }

  // Samples from q (excluded) to the end e (included).
  static Ring march(const std::array<double, 6>& c, const P& q, const P& e) {
    Ring r;
    double y = q.second;
    for (int k = 1; k < samples_per_half; ++k) {
      const double u = 1 - double(k) / samples_per_half;
      const double x = e.first + (q.first - e.first) * u * u;
      y = nearest_root(c, x, y);
      r.push_back({x, y});
    }
    r.push_back(e);
    return r;
  }

  // The root in y of c2 y^2 + (c1 x + c4) y + (c0 x^2 + c3 x + c5) nearest to y_prev, by the
  // cancellation-free formula; a slightly negative discriminant (rounding at a vertical
  // tangent) counts as zero.
  static double nearest_root(const std::array<double, 6>& c, double x, double y_prev) {
    const double A = c[2], B = c[1] * x + c[4], C = (c[0] * x + c[3]) * x + c[5];
    if (A == 0) return B == 0 ? y_prev : -C / B;
    const double q = -0.5 * (B + std::copysign(std::sqrt((std::max)(0.0, B * B - 4 * A * C)), B));
    const double r1 = q / A, r2 = q != 0 ? C / q : r1;
    return std::abs(r1 - y_prev) <= std::abs(r2 - y_prev) ? r1 : r2;
  }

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
