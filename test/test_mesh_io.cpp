// The mesher's files: Triangle .poly/.node/.ele input with exact coordinates, PSLG validation
// by exact predicates, and the .node/.ele/.poly, .vtu, .msh and .svg writers read back.
#include <CGAL/Anisotropic_Voronoi_2/IO/read_poly.h>
#include <CGAL/Anisotropic_Voronoi_2/validate_pslg.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/write_mesh.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <mpfr.h>

#include <stdlib.h> // mkdtemp

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef K::Point_2 Point;
typedef CGAL::Gmpq Q;
typedef CGAL::Anisotropic_Voronoi_2::Pslg_2<K> Pslg;
typedef CGAL::Anisotropic_Voronoi_2::Indexed_mesh_2<K> Mesh;
namespace AV = CGAL::Anisotropic_Voronoi_2;
namespace IO = CGAL::Anisotropic_Voronoi_2::IO;

const std::string poly_dir = std::string(AVD_TEST_DATA_DIR) + "/poly/";
const std::string bad_dir = std::string(AVD_IO_TEST_DATA_DIR) + "/poly_bad/";

// The message of the exception of type E that f() throws.
template <class E, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing thrown";
  return "";
}

std::string parse_error(const std::string& name) {
  return error_of<AV::Parse_error>([&] { IO::read_poly<K>(bad_dir + name); });
}

std::string pslg_error(const Pslg& g, int first_number = 1) {
  return error_of<AV::Invalid_pslg_error>([&] { validate_pslg(g, "in", first_number); });
}

// The double nearest to q, which a correctly rounded reader makes of a decimal. (CGAL's
// to_double(Gmpq) is mpq_get_d, which truncates.)
double nearest(const Q& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.mpq(), MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

bool exists(const std::string& file) { return std::filesystem::exists(file); }

// A fresh directory for the files a test writes, removed with them at the end.
struct Scratch {
  Scratch() : dir(::testing::TempDir() + "avd_mesh_io_XXXXXX") {
    if (!::mkdtemp(&dir[0])) throw std::runtime_error("mkdtemp failed");
    dir += '/';
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string dir;
};

// The unit square 1-2-3-4 (counterclockwise from the origin) with its four sides.
Pslg square() {
  Pslg g;
  g.vertices = {Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)};
  g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  return g;
}

// ---------------------------------------------------------------------------------------------
// The bundled files.

struct Counts {
  const char* file;
  std::size_t vertices, segments, holes, regions;
};

// The counts of data/poly/SOURCES.md.
const Counts bundled[] = {
    {"A.poly", 29, 29, 1, 0},        {"box.poly", 8, 5, 1, 0},
    {"double_hex3.poly", 16, 16, 2, 0}, {"face.poly", 26, 22, 3, 0},
    {"la.poly", 141, 148, 0, 6},     {"ugawg_cube_cylinder_z0.poly", 18, 18, 0, 0},
    {"unit_square.poly", 4, 4, 0, 0}, {"drawing_ewco.poly", 19, 15, 0, 0},
    {"spiral.poly", 15, 0, 0, 0}};

TEST(ReadPoly, BundledFilesHaveTheDocumentedCountsAndAreValid) {
  for (const Counts& c : bundled) {
    SCOPED_TRACE(c.file);
    int first = -1;
    const Pslg g = IO::read_poly<K>(poly_dir + c.file, &first);
    EXPECT_EQ(first, 1);
    EXPECT_EQ(g.vertices.size(), c.vertices);
    EXPECT_EQ(g.segments.size(), c.segments);
    EXPECT_EQ(g.holes.size(), c.holes);
    EXPECT_EQ(g.regions.size(), c.regions);
    if (std::string(c.file) != "drawing_ewco.poly") {
      EXPECT_NO_THROW(validate_pslg(g, c.file, first));
    }
  }
}

TEST(ReadPoly, DrawingEwcoHasTheDocumentedTJunction) {
  const std::string file = poly_dir + "drawing_ewco.poly";
  int first = 0;
  const Pslg g = IO::read_poly<K>(file, &first);
  EXPECT_EQ(error_of<AV::Invalid_pslg_error>([&] { validate_pslg(g, file, first); }),
            file + ": vertex 2 (0.2, 0.7) lies in the interior of segment 1 (vertices 1 and 3)");
}

TEST(ReadPoly, ExactValuesMarkersAndRegions) {
  const Pslg a = IO::read_poly<K>(poly_dir + "A.poly"); // one vertex attribute, dropped
  EXPECT_EQ(a.vertices[0], Point(Q(1, 5), Q(-7764, 10000)));
  EXPECT_TRUE(a.vertex_markers.empty());
  EXPECT_EQ(a.holes[0], Point(Q(47, 100), Q(-1, 2)));

  const Pslg box = IO::read_poly<K>(poly_dir + "box.poly");
  EXPECT_EQ(box.vertex_markers, (std::vector<int>{0, 0, 0, 33, 0, 0, 0, 0}));
  EXPECT_EQ(box.segment_markers, (std::vector<int>{5, 0, 0, 10, 0}));
  EXPECT_EQ(box.segments[0], (std::array<std::size_t, 2>{0, 1}));
  EXPECT_EQ(box.segments[1], (std::array<std::size_t, 2>{4, 6}));

  const Pslg la = IO::read_poly<K>(poly_dir + "la.poly"); // "0.418893E+02", "-.000000E+00"
  EXPECT_EQ(la.vertices[1], Point(Q(418893, 10000), Q(0)));
  EXPECT_EQ(la.regions[0].point, Point(Q(6), Q(-1, 5)));
  EXPECT_EQ(la.regions[0].attribute, 0.05);
  EXPECT_EQ(la.regions[0].max_area, 0.05); // a 4-field region line: Triangle's rule
  EXPECT_EQ(la.regions[5].attribute, 3);

  const Pslg ugawg = IO::read_poly<K>(poly_dir + "ugawg_cube_cylinder_z0.poly");
  EXPECT_EQ(ugawg.vertices[1],
            Point(*IO::parse_decimal("0.490392640201615"), *IO::parse_decimal("0.0975451610080639")));
}

TEST(ReadPoly, ZeroBasedFileWithAttributesMarkersAndRegion) {
  int first = -1;
  const Pslg g = IO::read_poly<K>(bad_dir + "zero_based.poly", &first);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(g.vertices, (std::vector<Point>{Point(0, 0), Point(1, 0), Point(0, 1)}));
  EXPECT_EQ(g.vertex_markers, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(g.segments[2], (std::array<std::size_t, 2>{2, 0}));
  EXPECT_EQ(g.segment_markers, (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(g.holes, (std::vector<Point>{Point(-1, -1)}));
  ASSERT_EQ(g.regions.size(), 1u);
  EXPECT_EQ(g.regions[0].point, Point(Q(1, 4), Q(1, 4)));
  EXPECT_EQ(g.regions[0].attribute, 3);
  EXPECT_NO_THROW(validate_pslg(g, "zero_based.poly", first));
}

TEST(ReadPoly, VerticesFromTheNodeFile) {
  const Pslg g = IO::read_poly<K>(bad_dir + "from_node.poly");
  EXPECT_EQ(g.vertices, (std::vector<Point>{Point(0, 0), Point(2, 0), Point(2, Q(3, 2)),
                                            Point(0, Q(3, 2))}));
  EXPECT_EQ(g.vertex_markers, (std::vector<int>{1, 1, 1, 0}));
  EXPECT_EQ(g.segments.size(), 4u);
  EXPECT_NO_THROW(validate_pslg(g, "from_node.poly"));
  EXPECT_EQ(error_of<AV::Error>([] { IO::read_poly<K>(bad_dir + "missing_node.poly"); }),
            bad_dir + "missing_node.node: cannot open (No such file or directory)");
}

TEST(ReadPoly, MalformedFilesGiveFileLineMessages) {
  auto at = [](const std::string& name, const std::string& what) { return bad_dir + name + what; };
  EXPECT_EQ(parse_error("dimension.poly"), at("dimension.poly", ":2: dimension must be 2, found 3"));
  EXPECT_EQ(parse_error("fields.poly"),
            at("fields.poly", ":4: expected 4 fields (number x y marker), found 3"));
  EXPECT_EQ(parse_error("number.poly"), at("number.poly", ":3: bad number 'nan'"));
  EXPECT_EQ(parse_error("order.poly"),
            at("order.poly", ":4: vertex number 4 out of order, expected 3"));
  EXPECT_EQ(parse_error("endpoint.poly"),
            at("endpoint.poly",
               ":8: segment endpoint 4 is not a vertex (vertices are numbered 1 to 3)"));
  EXPECT_EQ(parse_error("truncated.poly"),
            at("truncated.poly", ":10: unexpected end of file: expected segment 3 of 4"));
  EXPECT_EQ(parse_error("negative.poly"), at("negative.poly", ":5: negative segment count -1"));
  EXPECT_EQ(parse_error("first.poly"),
            at("first.poly", ":2: first vertex number must be 0 or 1, found 2"));
  EXPECT_EQ(parse_error("markers.poly"),
            at("markers.poly", ":1: number of boundary markers must be 0 or 1, found 2"));
  EXPECT_EQ(parse_error("region.poly"),
            at("region.poly",
               ":11: expected 4 or 5 fields (number x y attribute [max_area]), found 3"));
  EXPECT_EQ(parse_error("trailing.poly"),
            at("trailing.poly", ":11: unexpected record after the regions"));
  EXPECT_EQ(error_of<AV::Error>([] { IO::read_poly<K>(bad_dir + "no_such_file.poly"); }),
            bad_dir + "no_such_file.poly: cannot open (No such file or directory)");
}

TEST(ReadPoly, MissingSectionsAndCounts) {
  const Scratch scratch;
  const std::string dir = scratch.dir;
  auto error = [&](const std::string& text) {
    std::ofstream(dir + "t.poly") << text;
    return error_of<AV::Parse_error>([&] { IO::read_poly<K>(dir + "t.poly"); });
  };
  const std::string tri = "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  EXPECT_EQ(error(""), dir + "t.poly:1: unexpected end of file: expected the header "
                             "(#vertices 2 #attributes #markers)");
  EXPECT_EQ(error("# nothing\n"), dir + "t.poly:1: unexpected end of file: expected the header "
                                        "(#vertices 2 #attributes #markers)");
  EXPECT_EQ(error(tri), dir + "t.poly:4: unexpected end of file: expected the segment header "
                              "(#segments #markers)");
  EXPECT_EQ(error(tri + "0 0\n"),
            dir + "t.poly:5: unexpected end of file: expected the hole count (#holes)");
  EXPECT_EQ(error(tri + "0 0\n2\n1 0.1 0.1\n"),
            dir + "t.poly:7: unexpected end of file: expected hole 2 of 2");
  EXPECT_EQ(error("3 2 -1 0\n"), dir + "t.poly:1: negative attribute count -1");
  EXPECT_EQ(error("three 2 0 0\n"), dir + "t.poly:1: bad vertex count 'three'");
  EXPECT_EQ(error("+-3 2 0 0\n"), dir + "t.poly:1: bad vertex count '+-3'");
  EXPECT_EQ(error(tri + "0 0\n0\n1\n1 0.1 0.1 1e9999\n"),
            dir + "t.poly:8: '1e9999' is out of the range of double");
  EXPECT_EQ(error("3 2 0\n"), dir + "t.poly:1: expected 4 fields (#vertices dimension "
                                    "#attributes #markers), found 3");
  EXPECT_EQ(error(tri + "1 0\n1 1 2.0\n"), dir + "t.poly:6: bad segment endpoint '2.0'");
  EXPECT_EQ(error(tri + "1 0\n2 1 2\n"), dir + "t.poly:6: segment number 2 out of order, expected 1");
  EXPECT_EQ(error(tri + "0 0\n0\n-2\n"), dir + "t.poly:7: negative region count -2");
  std::ofstream(dir + "t.poly") << "+3 +2 0 0\n1 0 0\n2 1 0\n3 0 1\n+1 0\n+1 1 +2\n0\n1\n1 0.1 0.1 +1e-300\n";
  const Pslg g = IO::read_poly<K>(dir + "t.poly");
  EXPECT_EQ(g.segments, (std::vector<std::array<std::size_t, 2>>{{0, 1}}));
  EXPECT_EQ(g.regions[0].attribute, 1e-300); // the nearest double
  EXPECT_EQ(g.regions[0].max_area, 1e-300);
}

TEST(ReadNodeEle, CornersAndHeaders) {
  const IO::Node_file<K> n = IO::read_node<K>(bad_dir + "from_node.node");
  EXPECT_EQ(n.vertices.size(), 4u);
  EXPECT_EQ(n.first_number, 1);
  EXPECT_EQ(error_of<AV::Parse_error>([&] { IO::read_ele(bad_dir + "corner.ele", 4); }),
            bad_dir + "corner.ele:4: triangle corner 5 is not a vertex (vertices are numbered 1 to 4)");
  const IO::Ele_file e = IO::read_ele(bad_dir + "corner.ele", 5);
  EXPECT_EQ(e.triangles.back(), (std::array<std::size_t, 3>{0, 2, 4}));
  EXPECT_TRUE(e.attributes.empty());
  EXPECT_EQ(error_of<AV::Parse_error>([&] { IO::read_ele(bad_dir + "corner.ele", 5, 0); }),
            bad_dir + "corner.ele:2: triangle number 1 out of order, expected 0");
}

// ---------------------------------------------------------------------------------------------
// Validation.

TEST(ValidatePslg, TheSquareIsValid) { EXPECT_NO_THROW(validate_pslg(square(), "in")); }

TEST(ValidatePslg, DuplicateVertices) {
  Pslg g = square();
  g.vertices.push_back(Point(Q(2, 2), Q(3, 3)));
  EXPECT_EQ(pslg_error(g), "in: vertices 3 and 5 are at the same point (1, 1)");
  EXPECT_EQ(pslg_error(g, 0), "in: vertices 2 and 4 are at the same point (1, 1)");
}

TEST(ValidatePslg, ZeroLengthAndDuplicateSegments) {
  Pslg g = square();
  g.segments.push_back({2, 2});
  EXPECT_EQ(pslg_error(g), "in: segment 5 has both endpoints at vertex 3 (length zero)");
  g.segments.back() = {2, 1};
  EXPECT_EQ(pslg_error(g), "in: segments 2 and 5 both join vertices 2 and 3");
  g.segments.back() = {1, 4};
  EXPECT_EQ(pslg_error(g), "in: segment 5 endpoint 5 is not a vertex");
}

TEST(ValidatePslg, TJunctionsExactly) {
  Pslg g = square();
  g.vertices.push_back(Point(Q(1, 2), 0));
  EXPECT_EQ(pslg_error(g), "in: vertex 5 (0.5, 0) lies in the interior of segment 1 (vertices 1 and 2)");
  // A diagonal through (1/3, 1/3): on it exactly, and 10^-30 away from it.
  g = square();
  g.segments.push_back({0, 2});
  g.vertices.push_back(Point(Q(1, 3), Q(1, 3)));
  EXPECT_EQ(pslg_error(g),
            "in: vertex 5 (0.333333333333333, 0.333333333333333) lies in the interior of "
            "segment 5 (vertices 1 and 3)");
  g.vertices.back() = Point(Q(1, 3), Q(1, 3) + *IO::parse_decimal("1e-30"));
  EXPECT_NO_THROW(validate_pslg(g, "in"));
}

TEST(ValidatePslg, CrossingAndOverlappingSegments) {
  Pslg g = square();
  g.segments.push_back({0, 2});
  g.segments.push_back({1, 3});
  EXPECT_EQ(pslg_error(g), "in: segment 5 (vertices 1 and 3) and segment 6 (vertices 2 and 4) "
                           "cross at (0.5, 0.5)");
  // Collinear overlap 1-2 / 3-4 on the x axis: vertex 3 lies inside segment 1.
  Pslg line;
  line.vertices = {Point(0, 0), Point(2, 0), Point(1, 0), Point(3, 0)};
  line.segments = {{0, 1}, {2, 3}};
  EXPECT_EQ(pslg_error(line), "in: vertex 3 (1, 0) lies in the interior of segment 1 (vertices 1 and 2)");
  // Segments that touch only at a shared vertex are fine, at any angle.
  line.segments = {{0, 2}, {2, 1}, {1, 3}};
  EXPECT_NO_THROW(validate_pslg(line, "in"));
}

TEST(ValidatePslg, HolesAndRegionsOffSegments) {
  const std::string file = bad_dir + "hole_on_segment.poly";
  EXPECT_EQ(error_of<AV::Invalid_pslg_error>([&] { validate_pslg(IO::read_poly<K>(file), file); }),
            file + ": hole 1 at (0.5, 0) lies on segment 1 (vertices 1 and 2)");
  Pslg g = square();
  g.regions.resize(2);
  g.regions[0].point = Point(Q(1, 2), Q(1, 2));
  g.regions[1].point = Point(0, 0);
  EXPECT_EQ(pslg_error(g), "in: region 2 at (0, 0) lies on segment 1 (vertices 1 and 2)");
}

TEST(ValidatePslg, MarkerCounts) {
  Pslg g = square();
  g.segment_markers = {1, 2};
  EXPECT_EQ(pslg_error(g), "in: 2 segment markers for 4 segments");
}

TEST(ValidatePslg, ThousandsOfSegmentsQuickly) {
  // A comb: a zigzag of 4000 segments above a long base segment, then one tooth too long.
  Pslg g;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) g.vertices.push_back(Point(i, 1 + i % 2));
  for (int i = 0; i < n; ++i) g.segments.push_back({std::size_t(i), std::size_t(i + 1)});
  g.vertices.push_back(Point(0, 0));
  g.vertices.push_back(Point(n, 0));
  g.segments.push_back({std::size_t(n + 1), std::size_t(n + 2)});
  EXPECT_NO_THROW(validate_pslg(g, "comb"));
  g.vertices[n / 2] = Point(n / 2, Q(-1, 2)); // now teeth 2000 and 2001 cross the base
  EXPECT_EQ(pslg_error(g), "in: segment 2000 (vertices 2000 and 2001) and segment 4001 "
                           "(vertices 4002 and 4003) cross at (1999.8, 0)");
}

// ---------------------------------------------------------------------------------------------
// Writers.

// Four counterclockwise triangles around an interior vertex, with rational coordinates.
Mesh small_mesh() {
  Mesh m;
  m.vertices = {Point(0, Q(1, 3) / Q(100000000000LL) / Q(1000000000)), Point(Q(10, 3), 0),
                Point(Q(10, 3), Q(1, 7)), Point(0, Q(1, 7)), Point(Q(1, 3), Q(1, 21))};
  m.vertex_markers = {1, 1, 2, 2, 0};
  m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  m.triangle_attributes = {1, 2.5, 1, -3};
  m.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  m.segment_markers = {4, 5, 6, 7};
  return m;
}

TEST(WriteTriangleFiles, RoundTrip) {
  const Scratch scratch;
  const std::string base = scratch.dir + "mesh";
  const Mesh m = small_mesh();
  IO::write_triangle_files(m, base);

  const IO::Node_file<K> n = IO::read_node<K>(base + ".node");
  ASSERT_EQ(n.vertices.size(), m.vertices.size());
  EXPECT_EQ(n.first_number, 1);
  EXPECT_EQ(n.markers, m.vertex_markers);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    EXPECT_EQ(nearest(n.vertices[i].x()), CGAL::to_double(m.vertices[i].x())) << i;
    EXPECT_EQ(nearest(n.vertices[i].y()), CGAL::to_double(m.vertices[i].y())) << i;
  }
  EXPECT_NE(n.vertices[1].x(), m.vertices[1].x()); // 10/3 itself cannot be written

  const IO::Ele_file e = IO::read_ele(base + ".ele", n.vertices.size(), n.first_number);
  EXPECT_EQ(e.triangles, m.triangles);
  EXPECT_EQ(e.attributes, m.triangle_attributes);

  int first = 0;
  const Pslg g = IO::read_poly<K>(base + ".poly", &first); // vertices from mesh.node
  EXPECT_EQ(first, 1);
  EXPECT_EQ(g.vertices, n.vertices);
  EXPECT_EQ(g.segments, m.segments);
  EXPECT_EQ(g.segment_markers, m.segment_markers);
  EXPECT_TRUE(g.holes.empty());
  EXPECT_NO_THROW(validate_pslg(g, base + ".poly"));
  EXPECT_FALSE(exists(base + ".node.tmp"));
}

TEST(WriteTriangleFiles, NoMarkersNoAttributes) {
  const Scratch scratch;
  const std::string base = scratch.dir + "bare";
  Mesh m = small_mesh();
  m.vertex_markers.clear();
  m.triangle_attributes.clear();
  m.segment_markers.clear();
  IO::write_triangle_files(m, base);
  EXPECT_EQ(slurp(base + ".ele").substr(0, 7), "4 3 0\n1");
  EXPECT_EQ(slurp(base + ".poly"), "0 2 0 0\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  const IO::Node_file<K> n = IO::read_node<K>(base + ".node");
  EXPECT_TRUE(n.markers.empty());
  EXPECT_TRUE(IO::read_ele(base + ".ele", 5).attributes.empty());
}

// The whitespace-separated values of the DataArray named `name` of a .vtu file.
std::vector<std::string> vtu_array(const std::string& vtu, const std::string& name) {
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
  std::istringstream in(vtu.substr(begin, end - begin));
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

TEST(WriteVtu, CountsAndArrays) {
  const Scratch scratch;
  const std::string file = scratch.dir + "m.vtu";
  const Mesh m = small_mesh();
  IO::write_vtu(m, file);
  const std::string vtu = slurp(file);
  EXPECT_NE(vtu.find("<Piece NumberOfPoints=\"5\" NumberOfCells=\"4\">"), std::string::npos);
  const std::vector<std::string> points = vtu_array(vtu, "Points");
  ASSERT_EQ(points.size(), 15u);
  EXPECT_EQ(std::strtod(points[3].c_str(), nullptr), CGAL::to_double(Q(10, 3)));
  EXPECT_EQ(points[5], "0");
  EXPECT_EQ(vtu_array(vtu, "connectivity"),
            (std::vector<std::string>{"0", "1", "4", "1", "2", "4", "2", "3", "4", "3", "0", "4"}));
  EXPECT_EQ(vtu_array(vtu, "offsets"), (std::vector<std::string>{"3", "6", "9", "12"}));
  EXPECT_EQ(vtu_array(vtu, "types"), (std::vector<std::string>(4, "5")));
  EXPECT_EQ(vtu_array(vtu, "attribute"), (std::vector<std::string>{"1", "2.5", "1", "-3"}));
  EXPECT_EQ(vtu_array(vtu, "marker"), (std::vector<std::string>{"1", "1", "2", "2", "0"}));

  Mesh bare = m;
  bare.triangle_attributes.clear();
  bare.vertex_markers.clear();
  IO::write_vtu(bare, file);
  EXPECT_EQ(slurp(file).find("CellData"), std::string::npos);
  EXPECT_EQ(slurp(file).find("PointData"), std::string::npos);
}

TEST(WriteGmsh, SectionsAndTags) {
  const Scratch scratch;
  const std::string file = scratch.dir + "m.msh";
  const Mesh m = small_mesh();
  IO::write_gmsh(m, file);
  std::istringstream in(slurp(file));
  std::string word;
  in >> word;
  EXPECT_EQ(word, "$MeshFormat");
  double version;
  int ascii, size;
  in >> version >> ascii >> size >> word;
  EXPECT_EQ(version, 2.2);
  EXPECT_EQ(ascii, 0);
  EXPECT_EQ(size, 8);
  EXPECT_EQ(word, "$EndMeshFormat");
  std::size_t n;
  in >> word >> n;
  EXPECT_EQ(word, "$Nodes");
  ASSERT_EQ(n, 5u);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t number;
    double x, y, z;
    in >> number >> x >> y >> z;
    EXPECT_EQ(number, i + 1);
    EXPECT_EQ(x, CGAL::to_double(m.vertices[i].x()));
    EXPECT_EQ(y, CGAL::to_double(m.vertices[i].y()));
    EXPECT_EQ(z, 0);
  }
  in >> word >> word >> n;
  EXPECT_EQ(word, "$Elements");
  ASSERT_EQ(n, 8u);
  std::vector<int> types, tags;
  std::vector<std::vector<std::size_t>> nodes;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t number;
    int type, ntags, physical, elementary;
    in >> number >> type >> ntags >> physical >> elementary;
    EXPECT_EQ(number, i + 1);
    EXPECT_EQ(ntags, 2);
    EXPECT_EQ(physical, elementary);
    types.push_back(type);
    tags.push_back(physical);
    nodes.emplace_back(type == 1 ? 2 : 3);
    for (std::size_t& v : nodes.back()) in >> v;
  }
  in >> word;
  EXPECT_EQ(word, "$EndElements");
  EXPECT_EQ(types, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2}));
  EXPECT_EQ(tags, (std::vector<int>{4, 5, 6, 7, 1, 3, 1, -3})); // 2.5 rounds to 3
  EXPECT_EQ(nodes[0], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(nodes[5], (std::vector<std::size_t>{2, 3, 5}));
}

TEST(WriteMeshSvg, OnePolygonPerTriangle) {
  const Scratch scratch;
  const std::string file = scratch.dir + "m.svg";
  const Mesh m = small_mesh();
  IO::write_mesh_svg(m, file);
  std::string svg = slurp(file);
  EXPECT_EQ(svg.substr(0, 5), "<?xml");
  EXPECT_EQ(occurrences(svg, "<polygon "), 4u);
  EXPECT_EQ(occurrences(svg, "<circle "), 5u);
  EXPECT_EQ(occurrences(svg, "hsl("), 4u);
  const std::size_t seg = svg.find("id=\"segments\"");
  ASSERT_NE(seg, std::string::npos);
  EXPECT_EQ(occurrences(svg.substr(seg, svg.find("/>", seg) - seg), "M"), 4u);
  // y axis up: vertex 3 (top left) is drawn above vertex 0 (bottom left).
  EXPECT_NE(svg.find("<circle cx=\"10.00\" cy=\"10.00\""), std::string::npos);

  IO::Mesh_svg_options o;
  o.draw_vertices = false;
  o.fill_by_attribute = false;
  IO::write_mesh_svg(m, file, o);
  svg = slurp(file);
  EXPECT_EQ(occurrences(svg, "<polygon "), 4u);
  EXPECT_EQ(occurrences(svg, "<circle "), 0u);
  EXPECT_EQ(occurrences(svg, "hsl("), 0u);
}

TEST(WriteMesh, UnwritablePathsLeaveNoFile) {
  const Scratch scratch;
  const std::string dir = scratch.dir;
  const Mesh m = small_mesh();
  const std::string missing = dir + "no_such_dir/x";
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_mesh_svg(m, missing + ".svg"); }),
            missing + ".svg.tmp: cannot open for writing (No such file or directory)");
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_triangle_files(m, missing); }),
            missing + ".node.tmp: cannot open for writing (No such file or directory)");
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_vtu(m, missing + ".vtu"); }),
            missing + ".vtu.tmp: cannot open for writing (No such file or directory)");
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_gmsh(m, missing + ".msh"); }),
            missing + ".msh.tmp: cannot open for writing (No such file or directory)");
  EXPECT_FALSE(exists(dir + "no_such_dir"));
  // The temporary file is written, but cannot replace a directory: it is removed.
  ASSERT_TRUE(std::filesystem::create_directory(dir + "d.vtu"));
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_vtu(m, dir + "d.vtu"); }),
            dir + "d.vtu: cannot rename " + dir + "d.vtu.tmp (Is a directory)");
  EXPECT_FALSE(exists(dir + "d.vtu.tmp"));
  // A mesh whose indices are not vertices is not written, and the old file stays.
  IO::write_gmsh(m, dir + "m.msh");
  const std::string old = slurp(dir + "m.msh");
  Mesh bad = m;
  bad.triangles[2][1] = 9;
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_gmsh(bad, dir + "m.msh"); }),
            dir + "m.msh: triangle 2 uses vertex 9, but there are 5");
  EXPECT_EQ(slurp(dir + "m.msh"), old);
  bad = m;
  bad.segment_markers.pop_back();
  EXPECT_EQ(error_of<AV::Error>([&] { IO::write_mesh_svg(bad, dir + "m.svg"); }),
            dir + "m.svg: 3 segment markers for 4 items");
  EXPECT_FALSE(exists(dir + "m.svg"));
}

} // namespace
