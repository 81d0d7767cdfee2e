// Readers for Triangle's .poly, .node and .ele files
// (https://www.cs.cmu.edu/~quake/triangle.html), and the check that a planar straight-line
// graph can be meshed. Coordinates are decimal literals converted to exact rationals.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_READ_POLY_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_READ_POLY_H

#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Anisotropic_Voronoi_2/Pslg_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <fstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace IO {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The contents of a Triangle .node file.
 */
template <class K>
struct Node_file {
  std::vector<typename K::Point_2> vertices;
  std::vector<int> markers; ///< empty (no marker column) or one per vertex
  int first_number = 1;     ///< the file numbers its records from 0 or from 1
};

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The contents of a Triangle .ele file.
 */
struct Ele_file {
  std::vector<std::array<std::size_t, 3>> triangles; ///< 0-based vertex indices
  std::vector<double> attributes;                     ///< empty or one per triangle
};

namespace internal {

// The records (non-blank lines without comments) of a Triangle file, read one by one, and the
// checks on their fields. Every error names the file and the current line.
class Triangle_file {
public:
  explicit Triangle_file(const std::string& file) : file_(file), in_(open(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Parse_error(file_, line_ == 0 ? 1 : line_, what);
  }

  // Advances to the next record; false at the end of the file.
  bool advance() {
    for (std::string text; std::getline(in_, text);) {
      ++line_;
      fields(text, fields_);
      if (!fields_.empty()) return true;
    }
    if (in_.bad()) throw Error(file_ + ": read error");
    return false;
  }

  // The current record, which must have `min` or `max` fields.
  const std::vector<std::string>& current(std::size_t min, std::size_t max,
                                          const std::string& layout) const {
    if (fields_.size() < min || fields_.size() > max)
      fail("expected " + std::to_string(min) + (max == min ? "" : " or " + std::to_string(max)) +
           " fields (" + layout + "), found " + std::to_string(fields_.size()));
    return fields_;
  }

  // The next record, which must exist; `expected` says what it should be.
  const std::vector<std::string>& next(const std::string& expected, std::size_t min,
                                       std::size_t max, const std::string& layout) {
    if (!advance()) fail("unexpected end of file: expected " + expected);
    return current(min, max, layout);
  }

  long integer(const std::string& field, const std::string& what) const {
    const char* b = field.data() + (field[0] == '+' ? 1 : 0);
    const char* e = field.data() + field.size();
    long v = 0;
    const std::from_chars_result r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || (b != field.data() && *b == '-'))
      fail("bad " + what + " '" + field + "'");
    return v;
  }

  std::size_t count(const std::string& field, const std::string& what) const {
    const long v = integer(field, what);
    if (v < 0) fail("negative " + what + " " + field);
    return static_cast<std::size_t>(v);
  }

  // A 0-or-1 flag (the number of boundary-marker columns).
  bool flag(const std::string& field, const std::string& what) const {
    const long v = integer(field, what);
    if (v != 0 && v != 1) fail(what + " must be 0 or 1, found " + field);
    return v == 1;
  }

  Gmpq number(const std::string& field) const { return internal::number(field, file_, line_); }

  // Checks the number of record `i` (0-based) of a section against the file's numbering.
  void check_number(const std::string& field, const std::string& what, std::size_t i,
                    int first) const {
    const long v = integer(field, what + " number");
    if (v != long(i) + first)
      fail(what + " number " + field + " out of order, expected " + std::to_string(i + first));
  }

  // The 0-based index of a vertex given by its number in the file.
  std::size_t vertex(const std::string& field, const std::string& what, std::size_t n,
                     int first) const {
    const long v = integer(field, what);
    if (v < first || v >= long(n) + first)
      fail(what + " " + field + " is not a vertex" +
           (n == 0 ? " (there are none)"
                   : " (vertices are numbered " + std::to_string(first) + " to " +
                         std::to_string(long(n) - 1 + first) + ")"));
    return static_cast<std::size_t>(v - first);
  }

private:
  std::string file_;
  std::ifstream in_;
  std::size_t line_ = 0;
  std::vector<std::string> fields_;
};

// The vertex section shared by .node and .poly files: the header
// `#vertices 2 #attributes #markers` (already read) and `i x y [attributes] [marker]` lines.
// The first vertex number sets the file's numbering. Vertex attributes are checked and dropped.
// `header` is a copy: reading the next records overwrites the reader's fields.
template <class K>
Node_file<K> read_vertices(Triangle_file& in, std::vector<std::string> header) {
  typedef typename K::FT FT;
  Node_file<K> r;
  const std::size_t n = in.count(header[0], "vertex count");
  if (in.integer(header[1], "dimension") != 2) in.fail("dimension must be 2, found " + header[1]);
  const std::size_t attributes = in.count(header[2], "attribute count");
  const bool markers = in.flag(header[3], "number of boundary markers");
  const std::size_t width = 3 + attributes + (markers ? 1 : 0);
  const std::string layout =
      std::string("number x y") + (attributes ? " attributes" : "") + (markers ? " marker" : "");
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<std::string>& v = in.next(
        "vertex " + std::to_string(i + 1) + " of " + std::to_string(n), width, width, layout);
    if (i == 0) {
      const long first = in.integer(v[0], "vertex number");
      if (first != 0 && first != 1) in.fail("first vertex number must be 0 or 1, found " + v[0]);
      r.first_number = int(first);
    }
    in.check_number(v[0], "vertex", i, r.first_number);
    r.vertices.emplace_back(FT(in.number(v[1])), FT(in.number(v[2])));
    for (std::size_t a = 0; a < attributes; ++a) in.number(v[3 + a]);
    if (markers) r.markers.push_back(int(in.integer(v.back(), "boundary marker")));
  }
  return r;
}

inline void expect_end(Triangle_file& in, const std::string& last_section) {
  if (in.advance()) in.fail("unexpected record after the " + last_section);
}

// An attribute or area: checked as an exact decimal, stored as the nearest double.
inline double attribute(const Triangle_file& in, const std::string& field) {
  in.number(field);
  const char* b = field.data() + (field[0] == '+' ? 1 : 0);
  double v = 0;
  if (std::from_chars(b, field.data() + field.size(), v).ec != std::errc())
    in.fail("'" + field + "' is out of the range of double");
  return v;
}

} // namespace internal

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Reads a Triangle .node file: a header `#vertices 2 #attributes #markers` (markers 0 or 1),
 * then one `number x y [attributes...] [marker]` line per vertex, numbered consecutively from
 * 0 or 1 (the first line decides). `#` starts a comment, blank lines are skipped. Coordinates
 * are exact; vertex attributes are checked as numbers and dropped. Throws Parse_error
 * ("file:line: problem") for a malformed file, Error if it cannot be opened.
 */
template <class K>
Node_file<K> read_node(const std::string& file) {
  internal::Triangle_file in(file);
  const std::vector<std::string>& header =
      in.next("the header (#vertices 2 #attributes #markers)", 4, 4,
              "#vertices dimension #attributes #markers");
  Node_file<K> r = internal::read_vertices<K>(in, header);
  internal::expect_end(in, "vertices");
  return r;
}

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Reads a Triangle .ele file whose vertices are the `number_of_vertices` vertices of a .node
 * file numbered from `first_number`: a header `#triangles 3 #attributes` (at most one
 * attribute), then one `number a b c [attribute]` line per triangle, numbered like the
 * vertices. Throws Parse_error for a malformed file or a corner that is not a vertex, Error if
 * the file cannot be opened.
 */
inline Ele_file read_ele(const std::string& file, std::size_t number_of_vertices,
                         int first_number = 1) {
  internal::Triangle_file in(file);
  const std::vector<std::string> header =
      in.next("the header (#triangles 3 #attributes)", 3, 3,
              "#triangles nodes-per-triangle #attributes");
  const std::size_t n = in.count(header[0], "triangle count");
  if (in.integer(header[1], "number of nodes per triangle") != 3)
    in.fail("only triangles with 3 nodes are supported, found " + header[1]);
  const std::size_t attributes = in.count(header[2], "attribute count");
  if (attributes > 1) in.fail("at most one triangle attribute is supported, found " + header[2]);
  Ele_file r;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<std::string>& v =
        in.next("triangle " + std::to_string(i + 1) + " of " + std::to_string(n), 4 + attributes,
                4 + attributes, attributes ? "number a b c attribute" : "number a b c");
    in.check_number(v[0], "triangle", i, first_number);
    std::array<std::size_t, 3> t;
    for (int k = 0; k < 3; ++k)
      t[k] = in.vertex(v[1 + k], "triangle corner", number_of_vertices, first_number);
    r.triangles.push_back(t);
    if (attributes) r.attributes.push_back(internal::attribute(in, v[4]));
  }
  internal::expect_end(in, "triangles");
  return r;
}

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Reads a Triangle .poly file (https://www.cs.cmu.edu/~quake/triangle.poly.html):
 * - `#vertices 2 #attributes #markers` and the vertex lines, as in read_node(); with 0
 *   vertices they are read from the .node file of the same base name instead;
 * - `#segments #markers`, then `number a b [marker]` lines (a, b: vertex numbers);
 * - `#holes`, then `number x y` lines;
 * - optionally `#regions`, then `number x y attribute [max_area]` lines; as in Triangle, a
 *   missing max_area takes the attribute's value (the one number is an attribute with `-A`,
 *   an area constraint with `-a`).
 *
 * Every section numbers its records consecutively from the first vertex's number (0 or 1);
 * `first_number`, if given, receives it (for validate_pslg()'s messages). `#` starts a
 * comment, blank lines are skipped, nothing may follow the last section. Coordinates are
 * exact; attributes and areas are checked as exact decimals and stored as doubles. Throws
 * Parse_error ("file:line: problem") for a wrong field count, a bad or negative number, a
 * dimension other than 2, a record out of order, a segment endpoint that is not a vertex, an
 * unexpected end of file; Error if a file cannot be opened. The result is not validated: see
 * validate_pslg().
 */
template <class K>
Pslg_2<K> read_poly(const std::string& file, int* first_number = nullptr) {
  typedef typename K::FT FT;
  internal::Triangle_file in(file);
  Pslg_2<K> r;
  Node_file<K> nodes = internal::read_vertices<K>(
      in, in.next("the header (#vertices 2 #attributes #markers)", 4, 4,
                  "#vertices dimension #attributes #markers"));
  if (nodes.vertices.empty()) {
    const std::string ext = ".poly";
    const bool has_ext =
        file.size() >= ext.size() && file.compare(file.size() - ext.size(), ext.size(), ext) == 0;
    nodes = read_node<K>((has_ext ? file.substr(0, file.size() - ext.size()) : file) + ".node");
  }
  const int first = nodes.first_number;
  r.vertices = std::move(nodes.vertices);
  r.vertex_markers = std::move(nodes.markers);

  const std::vector<std::string>& sh =
      in.next("the segment header (#segments #markers)", 2, 2, "#segments #markers");
  const std::size_t segments = in.count(sh[0], "segment count");
  const bool markers = in.flag(sh[1], "number of boundary markers");
  for (std::size_t i = 0; i < segments; ++i) {
    const std::vector<std::string>& v =
        in.next("segment " + std::to_string(i + 1) + " of " + std::to_string(segments),
                markers ? 4 : 3, markers ? 4 : 3, markers ? "number a b marker" : "number a b");
    in.check_number(v[0], "segment", i, first);
    r.segments.push_back({in.vertex(v[1], "segment endpoint", r.vertices.size(), first),
                          in.vertex(v[2], "segment endpoint", r.vertices.size(), first)});
    if (markers) r.segment_markers.push_back(int(in.integer(v[3], "boundary marker")));
  }

  const std::size_t holes = in.count(in.next("the hole count (#holes)", 1, 1, "#holes")[0],
                                     "hole count");
  for (std::size_t i = 0; i < holes; ++i) {
    const std::vector<std::string>& v = in.next(
        "hole " + std::to_string(i + 1) + " of " + std::to_string(holes), 3, 3, "number x y");
    in.check_number(v[0], "hole", i, first);
    r.holes.emplace_back(FT(in.number(v[1])), FT(in.number(v[2])));
  }

  if (in.advance()) { // the optional regions
    const std::size_t regions = in.count(in.current(1, 1, "#regions")[0], "region count");
    for (std::size_t i = 0; i < regions; ++i) {
      const std::vector<std::string>& v =
          in.next("region " + std::to_string(i + 1) + " of " + std::to_string(regions), 4, 5,
                  "number x y attribute [max_area]");
      in.check_number(v[0], "region", i, first);
      typename Pslg_2<K>::Region region;
      region.point = typename K::Point_2(FT(in.number(v[1])), FT(in.number(v[2])));
      region.attribute = internal::attribute(in, v[3]);
      region.max_area = internal::attribute(in, v.back());
      r.regions.push_back(region);
    }
    internal::expect_end(in, "regions");
  }
  if (first_number) *first_number = first;
  return r;
}


} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
