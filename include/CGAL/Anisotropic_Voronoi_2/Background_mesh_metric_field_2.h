// A metric field given at the vertices of a background triangle mesh, interpolated linearly,
// and its reader (Triangle's .node and .ele files and a .mtr file of vertex metrics).
#ifndef CGAL_ANISOTROPIC_VORONOI_2_BACKGROUND_MESH_METRIC_FIELD_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_BACKGROUND_MESH_METRIC_FIELD_2_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Gmpq.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A metric field given by a background triangle mesh with one metric per vertex: at a point
 * \f$ p \f$ of the triangle \f$ abc \f$ it is \f$ \lambda_a M_a + \lambda_b M_b + \lambda_c M_c \f$,
 * the piecewise-linear interpolation of the metric <em>entries</em> with the barycentric
 * coordinates \f$ \lambda \f$ of \f$ p \f$. A model of `AnisotropicMetricField_2`.
 *
 * Everything is exact: the vertices, the vertex metrics and the query point are rationals, and
 * so are the barycentric coordinates and the result. The result is positive definite, since a
 * convex combination of symmetric positive definite matrices is symmetric positive definite.
 * A point on an edge or a vertex shared by several triangles may be located in any of them; the
 * interpolation agrees there, because it only depends on the metrics at the ends of the edge.
 *
 * Point location uses a uniform grid of buckets over the bounding box of the mesh; each
 * triangle is listed in the buckets its bounding box meets, and the triangles of the point's
 * bucket are tested exactly with `CGAL::orientation()`. The triangles must be counterclockwise
 * and should not overlap (if they do, the first one found, in index order, is used). A point
 * outside every triangle throws `CGAL::Anisotropic_Voronoi_2::Error`:
 * `point (x, y) lies outside the background mesh 'NAME'`.
 *
 * `CGAL::Anisotropic_Voronoi_2::IO::read_background_mesh()` reads one from files.
 */
template <class K>
class Background_mesh_metric_field_2 {
public:
  typedef K Kernel;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef typename K::Point_2 Point_2;
  typedef typename K::FT FT;
  /// Three vertex indices (from 0), counterclockwise.
  typedef std::array<std::size_t, 3> Triangle;

  /*!
   * The mesh of `vertices` and `triangles`, with `metrics[i]` at `vertices[i]`; `name` names it
   * in messages. Throws `CGAL::Anisotropic_Voronoi_2::Error` if there is no triangle, if the
   * number of metrics is not the number of vertices, or if a triangle has a vertex index out of
   * range or is not counterclockwise (clockwise or degenerate).
   */
  Background_mesh_metric_field_2(std::vector<Point_2> vertices, std::vector<Triangle> triangles,
                                 std::vector<Metric_2> metrics,
                                 const std::string& name = "background mesh")
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)),
      metrics_(std::move(metrics)), name_(name) {
    const std::string where = "background mesh '" + name_ + "': ";
    if (triangles_.empty()) throw Error(where + "no triangles");
    if (metrics_.size() != vertices_.size())
      throw Error(where + std::to_string(metrics_.size()) + " metrics for " +
                  std::to_string(vertices_.size()) + " vertices");
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const Triangle& tr = triangles_[t];
      for (std::size_t v : tr)
        if (v >= vertices_.size())
          throw Error(where + "triangle " + std::to_string(t) + " has vertex index " +
                      std::to_string(v) + " out of range");
      if (orientation(vertices_[tr[0]], vertices_[tr[1]], vertices_[tr[2]]) !=
          CGAL::COUNTERCLOCKWISE)
        throw Error(where + "triangle " + std::to_string(t) +
                    " is inverted or degenerate (not counterclockwise)");
    }
    build_grid();
  }

  /// The interpolated metric at `p`; throws `CGAL::Anisotropic_Voronoi_2::Error` if `p` lies
  /// outside every triangle.
  Metric_2 operator()(const Point_2& p) const {
    const std::optional<std::size_t> t = locate(p);
    if (!t)
      throw Error("point " + internal::point_to_string(p) + " lies outside the background mesh '" +
                  name_ + "'");
    const Triangle& tr = triangles_[*t];
    const Point_2 &a = vertices_[tr[0]], &b = vertices_[tr[1]], &c = vertices_[tr[2]];
    // Barycentric coordinates: ratios of signed areas, all with the same positive denominator.
    const FT la = area(b, c, p), lb = area(c, a, p), lc = area(a, b, p);
    const FT d = la + lb + lc;
    const Metric_2 &Ma = metrics_[tr[0]], &Mb = metrics_[tr[1]], &Mc = metrics_[tr[2]];
    return Metric_2((la * Ma.m11() + lb * Mb.m11() + lc * Mc.m11()) / d,
                    (la * Ma.m12() + lb * Mb.m12() + lc * Mc.m12()) / d,
                    (la * Ma.m22() + lb * Mb.m22() + lc * Mc.m22()) / d);
  }

  /// The index of a triangle that contains `p` (closed), or none.
  std::optional<std::size_t> locate(const Point_2& p) const {
    const std::size_t cell = cell_index(column(CGAL::to_double(p.x())),
                                        row(CGAL::to_double(p.y())));
    for (std::size_t i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
      const Triangle& tr = triangles_[cell_triangles_[i]];
      const Point_2 &a = vertices_[tr[0]], &b = vertices_[tr[1]], &c = vertices_[tr[2]];
      if (orientation(a, b, p) != CGAL::CLOCKWISE && orientation(b, c, p) != CGAL::CLOCKWISE &&
          orientation(c, a, p) != CGAL::CLOCKWISE)
        return cell_triangles_[i];
    }
    return std::nullopt;
  }

  std::string name() const { return name_; }
  const std::vector<Point_2>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const std::vector<Metric_2>& metrics() const { return metrics_; }

private:
  static CGAL::Orientation orientation(const Point_2& p, const Point_2& q, const Point_2& r) {
    return K().orientation_2_object()(p, q, r);
  }

  // Twice the signed area of pqr.
  static FT area(const Point_2& p, const Point_2& q, const Point_2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  }

  // Bucket coordinates are computed in double. That is safe: to_double and the floating-point
  // operations below are monotone, so a point inside a triangle's exact bounding box falls in a
  // bucket between those of the box's corners, where the triangle is listed. Only the exact
  // orientation tests decide containment.
  std::size_t column(double x) const { return clamp((x - xmin_) * sx_, nx_); }
  std::size_t row(double y) const { return clamp((y - ymin_) * sy_, ny_); }
  static std::size_t clamp(double t, std::size_t n) {
    if (!(t >= 0)) return 0; // also NaN
    if (t >= static_cast<double>(n)) return n - 1;
    return std::min(static_cast<std::size_t>(t), n - 1);
  }
  std::size_t cell_index(std::size_t i, std::size_t j) const { return j * nx_ + i; }

  void build_grid() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<std::array<double, 4>> boxes; // xmin, xmax, ymin, ymax per triangle
    boxes.reserve(triangles_.size());
    double xmax = -inf, ymax = -inf;
    xmin_ = ymin_ = inf;
    for (const Triangle& tr : triangles_) {
      std::array<double, 4> box = {inf, -inf, inf, -inf};
      for (std::size_t v : tr) {
        const double x = CGAL::to_double(vertices_[v].x()), y = CGAL::to_double(vertices_[v].y());
        box = {std::min(box[0], x), std::max(box[1], x), std::min(box[2], y), std::max(box[3], y)};
      }
      xmin_ = std::min(xmin_, box[0]);
      xmax = std::max(xmax, box[1]);
      ymin_ = std::min(ymin_, box[2]);
      ymax = std::max(ymax, box[3]);
      boxes.push_back(box);
    }
    // About one bucket per triangle, with square-ish buckets.
    const double w = xmax - xmin_, h = ymax - ymin_, n = static_cast<double>(triangles_.size());
    const double cap = std::ceil(std::sqrt(n)) * 4; // bounds the grid for very thin boxes
    nx_ = ny_ = 1;
    if (w > 0 && h > 0 && std::isfinite(w / h)) {
      nx_ = static_cast<std::size_t>(std::clamp(std::round(std::sqrt(n * w / h)), 1.0, cap));
      ny_ = static_cast<std::size_t>(std::clamp(std::round(n / nx_), 1.0, cap));
    }
    sx_ = w > 0 && std::isfinite(nx_ / w) ? nx_ / w : 0;
    sy_ = h > 0 && std::isfinite(ny_ / h) ? ny_ / h : 0;

    // Compressed rows: count, prefix sums, fill (triangles stay in index order in each bucket).
    const auto for_each_cell = [&](std::size_t t, auto f) {
      const std::array<double, 4>& b = boxes[t];
      for (std::size_t j = row(b[2]); j <= row(b[3]); ++j)
        for (std::size_t i = column(b[0]); i <= column(b[1]); ++i) f(cell_index(i, j));
    };
    cell_start_.assign(nx_ * ny_ + 1, 0);
    for (std::size_t t = 0; t < triangles_.size(); ++t)
      for_each_cell(t, [&](std::size_t c) { ++cell_start_[c + 1]; });
    for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
    cell_triangles_.resize(cell_start_.back());
    std::vector<std::size_t> next(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t t = 0; t < triangles_.size(); ++t)
      for_each_cell(t, [&](std::size_t c) { cell_triangles_[next[c]++] = t; });
  }

  std::vector<Point_2> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Metric_2> metrics_;
  std::string name_;
  double xmin_ = 0, ymin_ = 0, sx_ = 0, sy_ = 0;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::size_t> cell_start_;     // bucket c holds cell_triangles_[cell_start_[c] ..
  std::vector<std::size_t> cell_triangles_; //   cell_start_[c+1])
};

namespace IO {
namespace internal {
namespace background_mesh {

// The non-blank records of one file, with the line each comes from, for Parse_error.
class Record_reader {
public:
  explicit Record_reader(const std::string& file) : file_(file), in_(IO::internal::open(file)) {}

  // The next record, or false at the end of the file.
  bool next(std::vector<std::string>& v) {
    for (std::string text; std::getline(in_, text);) {
      ++line_;
      IO::internal::fields(text, v);
      if (!v.empty()) return true;
    }
    if (in_.bad()) throw Error(file_ + ": read error");
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Parse_error(file_, std::max<std::size_t>(line_, 1), what);
  }
  void expect_fields(const std::vector<std::string>& v, std::size_t n, const char* layout) const {
    if (v.size() != n)
      fail("expected " + std::to_string(n) + " fields (" + layout + "), found " +
           std::to_string(v.size()));
  }
  Gmpq number(const std::string& field) const { return IO::internal::number(field, file_, line_); }
  // A non-negative integer such as a count or an index.
  std::size_t integer(const std::string& field, const std::string& what) const {
    const Gmpq q = number(field);
    if (q.denominator() != 1 || q < 0 || q > Gmpq(std::numeric_limits<int>::max()))
      fail("bad " + what + " '" + field + "' (expected a non-negative integer)");
    return static_cast<std::size_t>(CGAL::to_double(q));
  }
  // Reads the header line: `n` counts, of which the first `required` must be present.
  std::vector<std::size_t> header(std::size_t n, std::size_t required, const char* layout,
                                  const std::vector<std::size_t>& defaults) {
    std::vector<std::string> v;
    if (!next(v)) fail(std::string("missing the first line (") + layout + ")");
    if (v.size() < required || v.size() > n)
      fail(std::string("expected ") + (required < n ? std::to_string(required) + " to " : "") +
           std::to_string(n) + " fields on the first line (" + layout + "), found " +
           std::to_string(v.size()));
    std::vector<std::size_t> r = defaults;
    for (std::size_t i = 0; i < v.size(); ++i) r[i] = integer(v[i], "count");
    return r;
  }
  // After `n` records: anything more is an error.
  void expect_end(std::size_t n, const char* items) {
    std::vector<std::string> v;
    if (next(v))
      fail("more " + std::string(items) + " than the " + std::to_string(n) +
           " declared on the first line");
  }
  // Before record k of n: the file must not end here.
  void next_record(std::vector<std::string>& v, std::size_t k, std::size_t n, const char* items) {
    if (!next(v))
      fail("the first line declares " + std::to_string(n) + " " + items + ", found " +
           std::to_string(k));
  }
private:
  std::string file_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

} // namespace background_mesh
} // namespace internal

/*!
 * Reads a background mesh from three files and returns it as a metric field named `basename`:
 *
 * - `basename.node`, Triangle's vertex file: a first line `#vertices 2 #attributes #markers`
 *   (the last three may be omitted and default to 2, 0, 0, as in Triangle), then one line
 *   `index x y [attributes] [marker]` per vertex. The first index is 0 or 1 and fixes the
 *   numbering of all three files; the following indices must be consecutive.
 * - `basename.ele`, Triangle's triangle file: a first line `#triangles 3 #attributes` (the last
 *   two may be omitted), then one line `index v1 v2 v3 [attributes]` per triangle, whose
 *   vertices must be counterclockwise (as Triangle writes them).
 * - `basename.mtr`, the metric at each vertex (the layout of BAMG's metric files): a first line
 *   `#vertices 3`, then one line `m11 m12 m22` per vertex, in the order of the .node file.
 *
 * In each file `#` starts a comment and blank lines are skipped. Numbers are decimal literals
 * converted exactly (`parse_decimal()`); coordinates and metrics are exact rationals.
 * A malformed file throws `CGAL::Anisotropic_Voronoi_2::Parse_error` ("file:line: problem"):
 * a bad number, a wrong number of fields, an index out of range or out of sequence, more or
 * fewer records than declared, a metric that is not positive definite at a vertex, an inverted
 * (clockwise) or degenerate triangle. A file that cannot be opened throws
 * `CGAL::Anisotropic_Voronoi_2::Error` ("file: cannot open (reason)"), as `read_sites()` does.
 */
template <class K>
Background_mesh_metric_field_2<K> read_background_mesh(const std::string& basename) {
  typedef Background_mesh_metric_field_2<K> Field;
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef internal::background_mesh::Record_reader Reader;
  std::vector<std::string> v;

  // .node
  Reader node(basename + ".node");
  const std::vector<std::size_t> nh =
      node.header(4, 1, "#vertices 2 #attributes #markers", {0, 2, 0, 0});
  const std::size_t nv = nh[0], node_attributes = nh[2], markers = nh[3];
  if (nh[1] != 2) node.fail("dimension must be 2, found " + std::to_string(nh[1]));
  if (markers > 1) node.fail("#markers must be 0 or 1, found " + std::to_string(markers));
  std::size_t base = 0;
  std::vector<Point_2> vertices;
  for (std::size_t i = 0; i < nv; ++i) {
    node.next_record(v, i, nv, "vertices");
    node.expect_fields(v, 3 + node_attributes + markers, "index x y [attributes] [marker]");
    const std::size_t index = node.integer(v[0], "vertex index");
    if (i == 0) {
      if (index > 1) node.fail("the first vertex index must be 0 or 1, found " + v[0]);
      base = index;
    } else if (index != base + i) {
      node.fail("vertex index " + v[0] + " out of sequence (expected " +
                std::to_string(base + i) + ")");
    }
    vertices.emplace_back(FT(node.number(v[1])), FT(node.number(v[2])));
    for (std::size_t k = 3; k < v.size(); ++k) node.number(v[k]); // checked, not used
  }
  node.expect_end(nv, "vertices");

  // .ele
  Reader ele(basename + ".ele");
  const std::vector<std::size_t> eh = ele.header(3, 1, "#triangles 3 #attributes", {0, 3, 0});
  const std::size_t nt = eh[0], ele_attributes = eh[2];
  if (nt == 0) ele.fail("no triangles");
  if (eh[1] != 3) ele.fail("nodes per triangle must be 3, found " + std::to_string(eh[1]));
  std::vector<typename Field::Triangle> triangles;
  for (std::size_t t = 0; t < nt; ++t) {
    ele.next_record(v, t, nt, "triangles");
    ele.expect_fields(v, 4 + ele_attributes, "index v1 v2 v3 [attributes]");
    if (ele.integer(v[0], "triangle index") != base + t)
      ele.fail("triangle index " + v[0] + " out of sequence (expected " +
               std::to_string(base + t) + ")");
    typename Field::Triangle tr;
    for (int k = 0; k < 3; ++k) {
      const std::size_t index = ele.integer(v[k + 1], "vertex index");
      if (index < base || index >= base + nv)
        ele.fail("vertex index " + v[k + 1] + " out of range (the vertices are numbered " +
                 std::to_string(base) + " to " + std::to_string(base + nv - 1) + ")");
      tr[k] = index - base;
    }
    for (std::size_t k = 4; k < v.size(); ++k) ele.number(v[k]);
    const CGAL::Orientation o =
        K().orientation_2_object()(vertices[tr[0]], vertices[tr[1]], vertices[tr[2]]);
    if (o != CGAL::COUNTERCLOCKWISE)
      ele.fail(std::string(o == CGAL::CLOCKWISE ? "inverted" : "degenerate") + " triangle " + v[0] +
               (o == CGAL::CLOCKWISE ? " (clockwise)" : " (collinear vertices)"));
    triangles.push_back(tr);
  }
  ele.expect_end(nt, "triangles");

  // .mtr
  Reader mtr(basename + ".mtr");
  const std::vector<std::size_t> mh = mtr.header(2, 2, "#vertices 3", {0, 3});
  if (mh[0] != nv)
    mtr.fail("declares " + std::to_string(mh[0]) + " metrics for the " + std::to_string(nv) +
             " vertices of " + basename + ".node");
  if (mh[1] != 3) mtr.fail("expected 3 entries per metric, found " + std::to_string(mh[1]));
  std::vector<Anisotropic_metric_2<K>> metrics;
  for (std::size_t i = 0; i < nv; ++i) {
    mtr.next_record(v, i, nv, "metrics");
    mtr.expect_fields(v, 3, "m11 m12 m22");
    const Gmpq m11 = mtr.number(v[0]), m12 = mtr.number(v[1]), m22 = mtr.number(v[2]);
    try {
      metrics.emplace_back(FT(m11), FT(m12), FT(m22),
                           "metric of vertex " + std::to_string(base + i));
    } catch (const Invalid_metric_error& e) {
      mtr.fail(e.what());
    }
  }
  mtr.expect_end(nv, "metrics");

  return Field(std::move(vertices), std::move(triangles), std::move(metrics), basename);
}

} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
