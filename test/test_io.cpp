// The exact decimal parser and the site and point readers; and, by exact brute force, the
// expected --locate outputs the avd command-line tests compare against (test/data/*.expected).
#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include "brute_force.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_site_2<K> Site;
typedef K::Point_2 Point;
typedef CGAL::Gmpq Q;
namespace AV = CGAL::Anisotropic_Voronoi_2;
using AV::IO::parse_decimal;

const std::string data_dir = AVD_IO_TEST_DATA_DIR;

std::vector<Site> sites_from(const std::string& text, std::vector<std::size_t>* lines = nullptr) {
  std::istringstream in(text);
  return AV::IO::read_sites<K>(in, "in.txt", lines);
}

// The Parse_error that reading `text` throws.
AV::Parse_error parse_error(const std::string& text) {
  try {
    sites_from(text);
  } catch (const AV::Parse_error& e) {
    return e;
  }
  ADD_FAILURE() << "no Parse_error for:\n" << text;
  return AV::Parse_error("", 0, "");
}

TEST(ParseDecimal, IsExact) {
  EXPECT_EQ(*parse_decimal("0.1"), Q(1, 10));
  EXPECT_NE(*parse_decimal("0.1"), Q(0.1)); // not the double nearest to 0.1
  EXPECT_EQ(*parse_decimal("-1.25e-3"), Q(-1, 800));
  EXPECT_EQ(*parse_decimal("+.5"), Q(1, 2));
  EXPECT_EQ(*parse_decimal("5."), Q(5));
  EXPECT_EQ(*parse_decimal("1E3"), Q(1000));
  EXPECT_EQ(*parse_decimal("2.5e+2"), Q(250));
  EXPECT_EQ(*parse_decimal("-0"), Q(0));
  EXPECT_EQ(*parse_decimal("007.50"), Q(15, 2));
  Q big;
  mpq_set_str(big.mpq(), "123456789012345678901234567890123/1000", 10);
  mpq_canonicalize(big.mpq());
  EXPECT_EQ(*parse_decimal("123456789012345678901234567890.123"), big);
  Q tiny;
  mpq_set_str(tiny.mpq(), "1/1000000000000000000000000000000", 10);
  EXPECT_EQ(*parse_decimal("1e-30"), tiny);
  // Every power of ten, on both sides of those the parser keeps (below 10^64).
  Q p(1);
  for (int k = 0; k <= 80; ++k, p *= 10) {
    EXPECT_EQ(*parse_decimal("3e" + std::to_string(k)), 3 * p) << k;
    EXPECT_EQ(*parse_decimal("-7e-" + std::to_string(k)), Q(-7) / p) << k;
    EXPECT_EQ(*parse_decimal("0." + std::string(k, '0') + "25"), Q(1, 4) / p) << k;
  }
}

TEST(ParseDecimal, RejectsNonDecimals) {
  for (const char* s : {"", "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "0x1p3", "0x10",
                        "1e", "1e+", "1e-", ".", "-", "+", "1.2.3", "1,5", " 1", "1 ", "e5",
                        "--1", "+-1", "1d3", "1e99999", "1e1.5", "1/2", "1f"})
    EXPECT_FALSE(parse_decimal(s)) << "'" << s << "'";
  EXPECT_TRUE(parse_decimal("1e9999"));
}

TEST(ReadSites, CommentsBlankLinesAndExactValues) {
  std::vector<std::size_t> lines;
  const std::vector<Site> s = sites_from("# header\n"
                                         "\n"
                                         "0.1 -2 4 0.5 1   # trailing comment\n"
                                         "   \t\n"
                                         "\t1e-1 3.25 2 -1 2\r\n"
                                         "#0 0 1 0 1\n",
                                         &lines);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(lines, (std::vector<std::size_t>{3, 5}));
  EXPECT_EQ(s[0].point, Point(Q(1, 10), Q(-2)));
  EXPECT_EQ(s[0].metric.m12(), Q(1, 2));
  EXPECT_EQ(s[1].point, Point(Q(1, 10), Q(13, 4)));
  EXPECT_EQ(s[1].metric.m11(), Q(2));
  EXPECT_EQ(s[1].metric.m12(), Q(-1));
  EXPECT_TRUE(sites_from("").empty());
  EXPECT_TRUE(sites_from("# nothing\n\n").empty());
}

TEST(ReadSites, ErrorsNameFileLineAndProblem) {
  AV::Parse_error e = parse_error("0 0 1 0 1\n\n1 1 1 0\n");
  EXPECT_EQ(e.file(), "in.txt");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(std::string(e.what()), "in.txt:3: expected 5 fields (x y m11 m12 m22), found 4");

  e = parse_error("# c\n0 0 1 0 1 7\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(std::string(e.what()).find("found 6"), std::string::npos);

  e = parse_error("0 0 1 0 1\n1 inf 1 0 1\n");
  EXPECT_EQ(std::string(e.what()), "in.txt:2: bad number 'inf'");
  EXPECT_EQ(parse_error("1 2 3 0 abc\n").line(), 1u);

  e = parse_error("0 0 1 0 1\n# c\n1 1 1 2 1\n"); // det < 0
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(std::string(e.what()).rfind("in.txt:3: metric is not positive definite", 0), 0u)
      << e.what();
  EXPECT_EQ(parse_error("0 0 0 0 1\n").line(), 1u);  // m11 = 0
  EXPECT_EQ(parse_error("0 0 1 1 1\n").line(), 1u);  // singular
  EXPECT_EQ(parse_error("0 0 -1 0 -1\n").line(), 1u); // negative definite

  e = parse_error("0.5 0.25 1 0 1\n1 0 1 0 1\n\n5e-1 2.5E-1 2 0 2\n");
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(std::string(e.what()), "in.txt:4: duplicate site: same point as the site on line 1");
}

TEST(ReadPoints, FormatAndErrors) {
  std::istringstream in("# p\n0.5 -0.25\n\n1e1 0 # ten\n");
  std::vector<std::size_t> lines;
  const std::vector<Point> p = AV::IO::read_points<K>(in, "p.txt", &lines);
  EXPECT_EQ(p, (std::vector<Point>{Point(Q(1, 2), Q(-1, 4)), Point(10, 0)}));
  EXPECT_EQ(lines, (std::vector<std::size_t>{2, 4}));
  std::istringstream bad("0 0\n1 2 3\n");
  try {
    AV::IO::read_points<K>(bad, "p.txt");
    ADD_FAILURE() << "no Parse_error";
  } catch (const AV::Parse_error& e) {
    EXPECT_EQ(std::string(e.what()), "p.txt:2: expected 2 fields (x y), found 3");
  }
}

TEST(ReadSites, MissingFile) {
  try {
    AV::IO::read_sites<K>(data_dir + "/no_such_file.txt");
    ADD_FAILURE() << "no Error";
  } catch (const AV::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.txt: cannot open"), std::string::npos);
  }
  EXPECT_THROW(AV::IO::read_points<K>(data_dir + "/no_such_file.txt"), AV::Error);
}

// Each line of `name`.expected must list, comma-separated and ascending, exactly the sites
// nearest (each in its own metric) to the point on the same record of `name`_points.txt.
void expect_expected_file_is_brute_force(const std::string& name) {
  const std::vector<Site> s = AV::IO::read_sites<K>(data_dir + "/" + name + ".txt");
  const std::vector<Point> p = AV::IO::read_points<K>(data_dir + "/" + name + "_points.txt");
  std::ifstream in(data_dir + "/" + name + ".expected");
  std::size_t ties = 0;
  for (const Point& q : p) {
    std::string expected, owners;
    ASSERT_TRUE(std::getline(in, expected)) << name << ": too few expected lines";
    for (std::size_t i : brute_force_owners(s, q))
      owners += (owners.empty() ? "" : ",") + std::to_string(i);
    EXPECT_EQ(expected, owners) << name << " at " << q;
    ties += owners.find(',') != std::string::npos;
  }
  std::string extra;
  EXPECT_FALSE(std::getline(in, extra)) << name << ": too many expected lines";
  EXPECT_GT(ties, 0u) << name << " has no point on a bisector";
}

TEST(LocateExpectations, MatchExactBruteForce) {
  for (const char* name : {"square4", "orphan", "aniso"}) expect_expected_file_is_brute_force(name);
}

} // namespace
