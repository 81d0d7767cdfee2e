// Writers for the mesher's output: Triangle's .node/.ele/.poly files, VTK's .vtu, Gmsh's
// .msh 2.2, and SVG drawings. Coordinates leave the exact world here, as doubles.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_MESH_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_MESH_H

#include <CGAL/Anisotropic_Voronoi_2/IO/write_atomically.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/write_svg.h>
#include <CGAL/Anisotropic_Voronoi_2/Indexed_mesh_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Bbox_2.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace IO {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * How write_mesh_svg() draws a mesh.
 */
struct Mesh_svg_options {
  /// Width of the drawing in pixels; the height follows its aspect ratio.
  double width = 800;
  /// Draw the mesh vertices as dots.
  bool draw_vertices = true;
  /// Fill the triangles with a pale colour per distinct attribute (regions), if they have any.
  bool fill_by_attribute = true;
  /// How the diagram drawn underneath, if any, is drawn (its `width` is not used).
  Svg_options diagram;
};

namespace internal {

// Throws Error unless every index of `m` names a vertex and every marker or attribute list is
// empty or has one entry per item: a writer must not produce a file that reads back wrong.
template <class K>
void check_mesh(const Indexed_mesh_2<K>& m, const std::string& file) {
  auto sizes = [&](std::size_t values, std::size_t items, const std::string& what) {
    if (values != 0 && values != items)
      throw Error(file + ": " + std::to_string(values) + " " + what + " for " +
                  std::to_string(items) + " items");
  };
  sizes(m.vertex_markers.size(), m.vertices.size(), "vertex markers");
  sizes(m.triangle_attributes.size(), m.triangles.size(), "triangle attributes");
  sizes(m.segment_markers.size(), m.segments.size(), "segment markers");
  auto corners = [&](const auto& cells, const char* what) {
    for (std::size_t i = 0; i < cells.size(); ++i)
      for (std::size_t v : cells[i])
        if (v >= m.vertices.size())
          throw Error(file + ": " + what + " " + std::to_string(i) + " uses vertex " +
                      std::to_string(v) + ", but there are " + std::to_string(m.vertices.size()));
  };
  corners(m.triangles, "triangle");
  corners(m.segments, "segment");
}

// Writes `file` after checking `m`, with numbers in 17 significant digits: every double reads
// back exactly through a correctly rounded decimal conversion (strtod, Triangle, ParaView, Gmsh).
template <class K, class Writer>
void write_mesh_file(const Indexed_mesh_2<K>& m, const std::string& file, Writer writer) {
  check_mesh(m, file);
  write_atomically(file, [&](std::ostream& os) {
    os.precision(17);
    writer(os);
  });
}

template <class Point>
void write_xy(std::ostream& os, const Point& p) {
  os << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y());
}

} // namespace internal

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Writes `m` in Triangle's formats, numbered from 1: `basename.node` (vertices, with a marker
 * column if `m` has vertex markers), `basename.ele` (triangles, with an attribute column if
 * `m` has triangle attributes) and `basename.poly` (no vertices, as Triangle writes it: they
 * are in the .node file; the subsegments as segments, with their markers; no holes).
 * Coordinates have 17 significant digits, so a correctly rounded reader gets back exactly
 * `CGAL::to_double` of the exact ones. Each file is written as `file.tmp` and renamed. Throws
 * Error if a file cannot be written or `m` has an index that is not a vertex.
 */
template <class K>
void write_triangle_files(const Indexed_mesh_2<K>& m, const std::string& basename) {
  const bool vertex_markers = !m.vertex_markers.empty();
  internal::write_mesh_file(m, basename + ".node", [&](std::ostream& os) {
    os << m.vertices.size() << " 2 0 " << vertex_markers << "\n";
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      os << i + 1 << ' ';
      internal::write_xy(os, m.vertices[i]);
      if (vertex_markers) os << ' ' << m.vertex_markers[i];
      os << '\n';
    }
  });
  internal::write_mesh_file(m, basename + ".ele", [&](std::ostream& os) {
    const bool attributes = !m.triangle_attributes.empty();
    os << m.triangles.size() << " 3 " << attributes << "\n";
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const auto& t = m.triangles[i];
      os << i + 1 << ' ' << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1;
      if (attributes) os << ' ' << m.triangle_attributes[i];
      os << '\n';
    }
  });
  internal::write_mesh_file(m, basename + ".poly", [&](std::ostream& os) {
    const bool markers = !m.segment_markers.empty();
    os << "0 2 0 " << vertex_markers << "\n" << m.segments.size() << ' ' << markers << "\n";
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
      os << i + 1 << ' ' << m.segments[i][0] + 1 << ' ' << m.segments[i][1] + 1;
      if (markers) os << ' ' << m.segment_markers[i];
      os << '\n';
    }
    os << "0\n";
  });
}

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Writes `m` as a VTK XML unstructured grid (ASCII): the vertices at z = 0, the triangles
 * (cell type 5), a point array `marker` if `m` has vertex markers and a cell array `attribute`
 * if it has triangle attributes. Subsegments are not written. Written as `file.tmp` and
 * renamed; throws Error if the file cannot be written.
 */
template <class K>
void write_vtu(const Indexed_mesh_2<K>& m, const std::string& file) {
  internal::write_mesh_file(m, file, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
       << m.vertices.size() << "\" NumberOfCells=\"" << m.triangles.size() << "\">\n";
    auto array = [&](const char* type, const char* name, int components, auto values) {
      os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
         << components << "\" format=\"ascii\">\n";
      values();
      os << "</DataArray>\n";
    };
    os << "<Points>\n";
    array("Float64", "Points", 3, [&] {
      for (const auto& p : m.vertices) {
        internal::write_xy(os, p);
        os << " 0\n";
      }
    });
    os << "</Points>\n<Cells>\n";
    array("Int64", "connectivity", 1, [&] {
      for (const auto& t : m.triangles) os << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    });
    array("Int64", "offsets", 1, [&] {
      for (std::size_t i = 1; i <= m.triangles.size(); ++i) os << 3 * i << '\n';
    });
    array("UInt8", "types", 1, [&] {
      for (std::size_t i = 0; i < m.triangles.size(); ++i) os << "5\n";
    });
    os << "</Cells>\n";
    if (!m.vertex_markers.empty()) {
      os << "<PointData Scalars=\"marker\">\n";
      array("Int32", "marker", 1, [&] {
        for (int v : m.vertex_markers) os << v << '\n';
      });
      os << "</PointData>\n";
    }
    if (!m.triangle_attributes.empty()) {
      os << "<CellData Scalars=\"attribute\">\n";
      array("Float64", "attribute", 1, [&] {
        for (double a : m.triangle_attributes) os << a << '\n';
      });
      os << "</CellData>\n";
    }
    os << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  });
}

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Writes `m` in Gmsh's MSH 2.2 ASCII format: the vertices (numbered from 1, z = 0), then the
 * subsegments as lines (element type 1) and the triangles (type 2). Each element has two tags,
 * physical and elementary, both the segment's marker or the triangle's attribute rounded to an
 * integer (0 when `m` has none). Written as `file.tmp` and renamed; throws Error if the file
 * cannot be written.
 */
template <class K>
void write_gmsh(const Indexed_mesh_2<K>& m, const std::string& file) {
  internal::write_mesh_file(m, file, [&](std::ostream& os) {
    os << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.vertices.size() << '\n';
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      os << i + 1 << ' ';
      internal::write_xy(os, m.vertices[i]);
      os << " 0\n";
    }
    os << "$EndNodes\n$Elements\n" << m.segments.size() + m.triangles.size() << '\n';
    std::size_t number = 0;
    auto element = [&](int type, long tag, const auto& corners) {
      os << ++number << ' ' << type << " 2 " << tag << ' ' << tag;
      for (std::size_t v : corners) os << ' ' << v + 1;
      os << '\n';
    };
    for (std::size_t i = 0; i < m.segments.size(); ++i)
      element(1, m.segment_markers.empty() ? 0 : m.segment_markers[i], m.segments[i]);
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      element(2, m.triangle_attributes.empty() ? 0 : std::lround(m.triangle_attributes[i]),
              m.triangles[i]);
    os << "$EndElements\n";
  });
}

namespace internal {

// The page around the mesh vertices and the rectangle `extra`, if any; degenerate extents are
// widened so that the scale stays finite.
template <class K>
Svg_page mesh_page(const Indexed_mesh_2<K>& m, double width, const Bbox_2* extra) {
  Bbox_2 b = extra ? *extra : Bbox_2();
  for (const auto& p : m.vertices)
    b += Bbox_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.x()),
                CGAL::to_double(p.y()));
  if (b.xmin() > b.xmax()) b = Bbox_2(0, 0, 1, 1); // nothing to draw
  double d = (std::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  if (!(d > 0)) d = 1; // a single point
  const double px = b.xmax() > b.xmin() ? 0 : d / 2, py = b.ymax() > b.ymin() ? 0 : d / 2;
  return Svg_page(b.xmin() - px, b.ymin() - py, b.xmax() + px, b.ymax() + py, width);
}

// Draws `m` on `page` over what `underlay(os)` draws.
template <class K, class Underlay>
void write_mesh_svg(const Indexed_mesh_2<K>& m, const std::string& file,
                    const Mesh_svg_options& o, const Svg_page& page, Underlay underlay) {
  typedef std::vector<Svg_point> Ring;
  auto point = [&](std::size_t v) {
    return Svg_point(CGAL::to_double(m.vertices[v].x()), CGAL::to_double(m.vertices[v].y()));
  };
  check_mesh(m, file);
  // Distinct attributes, in increasing order, get hues far apart (golden angle).
  std::map<double, int> hue;
  if (o.fill_by_attribute)
    for (double a : m.triangle_attributes) hue.emplace(a, 0);
  int k = 0;
  for (auto& h : hue) h.second = int(std::fmod(137.508 * k++, 360.0));
  write_atomically(file, [&](std::ostream& os) {
    page.begin(os);
    underlay(os);
    os << "<g id=\"triangles\" fill=\"none\" stroke=\"#3c78d8\" stroke-width=\"0.5\" "
          "stroke-linejoin=\"round\""
       << (hue.empty() ? "" : " fill-opacity=\"0.6\"") << ">\n";
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      os << "<polygon points=\"";
      for (int c = 0; c < 3; ++c) {
        const Svg_point p = page.pixel(point(m.triangles[i][c]));
        os << (c ? " " : "") << p.first << ',' << p.second;
      }
      os << '"';
      if (!hue.empty())
        os << " fill=\"hsl(" << hue[m.triangle_attributes[i]] << ", 70%, 85%)\"";
      os << "/>\n";
    }
    os << "</g>\n<path id=\"segments\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" "
          "stroke-linecap=\"round\" d=\"";
    for (const auto& s : m.segments) page.append(os, Ring{point(s[0]), point(s[1])}, false);
    os << "\"/>\n";
    if (o.draw_vertices) {
      os << "<g id=\"vertices\" fill=\"#1c4587\">\n";
      for (std::size_t v = 0; v < m.vertices.size(); ++v) {
        const Svg_point p = page.pixel(point(v));
        os << "<circle cx=\"" << p.first << "\" cy=\"" << p.second << "\" r=\"1.5\"/>\n";
      }
      os << "</g>\n";
    }
    Svg_page::end(os);
  });
}

} // namespace internal

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Writes an SVG drawing of `m` to `file`, y axis up: the triangles as thin outlines (filled by
 * attribute if `o.fill_by_attribute`), the subsegments bold, the vertices as dots if
 * `o.draw_vertices`. Written as `file.tmp` and renamed; throws Error if the file cannot be
 * written.
 */
template <class K>
void write_mesh_svg(const Indexed_mesh_2<K>& m, const std::string& file,
                    const Mesh_svg_options& o = Mesh_svg_options()) {
  internal::write_mesh_svg(m, file, o, internal::mesh_page(m, o.width, nullptr),
                           [](std::ostream&) {});
}

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * As above, over a drawing of the anisotropic Voronoi diagram `d` (any diagram write_svg()
 * accepts, e.g. of the mesh vertices, as in Figure 1 of Labelle & Shewchuk), drawn as
 * write_svg() draws it with the options `o.diagram`. The page covers the diagram's box and
 * the mesh.
 */
template <class K, class Diagram>
void write_mesh_svg(const Indexed_mesh_2<K>& m, const std::string& file,
                    const Mesh_svg_options& o, const Diagram& d) {
  const auto& b = d.box();
  const Bbox_2 box(CGAL::to_double(b.xmin()), CGAL::to_double(b.ymin()),
                   CGAL::to_double(b.xmax()), CGAL::to_double(b.ymax()));
  const internal::Svg_page page = internal::mesh_page(m, o.width, &box);
  const internal::Svg_writer<Diagram> diagram(d, o.diagram, page);
  internal::write_mesh_svg(m, file, o, page,
                           [&](std::ostream& os) { diagram.write_layers(os); });
}

} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
