// The conditions a PSLG must meet before Voronoi refinement (Section 9) can mesh it, checked
// with exact predicates.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_VALIDATE_PSLG_H
#define CGAL_ANISOTROPIC_VORONOI_2_VALIDATE_PSLG_H

#include <CGAL/Anisotropic_Voronoi_2/Pslg_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Bbox_2.h>
#include <CGAL/intersections.h>
#include <CGAL/number_utils.h>

#include <boost/variant.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <numeric>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

namespace internal {

// Messages show coordinates with 15 significant digits, which hides the last-bit error of
// to_double() (0.2, not 0.19999999999999998).
inline std::string to_string(double x) {
  char buf[32];
  const std::to_chars_result r =
      std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 15);
  return std::string(buf, r.ptr);
}

template <class Point>
std::string to_string(const Point& p) {
  return "(" + to_string(CGAL::to_double(p.x())) + ", " + to_string(CGAL::to_double(p.y())) + ")";
}

} // namespace internal

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Checks that `pslg` can be meshed, by exact predicates. Throws Invalid_pslg_error, with a
 * message "file: problem" naming the items by their numbers in the file (records numbered
 * from `first_number`, as read_poly() reports it; 1 for a PSLG built in code), for the first
 * problem in this order:
 * - a segment endpoint that is not a vertex, or markers that do not match their items;
 * - two vertices at the same point;
 * - a segment whose endpoints are the same vertex;
 * - two segments joining the same two vertices;
 * - a vertex in the interior of a segment (a T-junction; two overlapping collinear segments
 *   always have one);
 * - two segments that cross;
 * - a hole or region point on a segment.
 *
 * Vertices and segments are swept in x order of their bounding boxes, so only pairs whose
 * boxes overlap are tested.
 */
template <class K>
void validate_pslg(const Pslg_2<K>& pslg, const std::string& file, int first_number = 1) {
  typedef typename K::Point_2 Point;
  typedef typename K::Segment_2 Segment;
  const std::vector<Point>& p = pslg.vertices;
  const auto& s = pslg.segments;
  auto fail = [&](const std::string& what) { throw Invalid_pslg_error(file + ": " + what); };
  auto num = [&](std::size_t i) { return std::to_string(i + first_number); };
  auto seg = [&](std::size_t i) {
    return "segment " + num(i) + " (vertices " + num(s[i][0]) + " and " + num(s[i][1]) + ")";
  };

  auto check_markers = [&](std::size_t markers, std::size_t items, const char* what) {
    if (markers != 0 && markers != items)
      fail(std::to_string(markers) + " " + what + " markers for " + std::to_string(items) + " " +
           what + "s");
  };
  check_markers(pslg.vertex_markers.size(), p.size(), "vertex");
  check_markers(pslg.segment_markers.size(), s.size(), "segment");
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t e : s[i])
      if (e >= p.size())
        fail("segment " + num(i) + " endpoint " + num(e) + " is not a vertex");

  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Comparison_result c = CGAL::compare_xy(p[a], p[b]);
    return c == SMALLER || (c == EQUAL && a < b);
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p[order[k - 1]] == p[order[k]])
      fail("vertices " + num(order[k - 1]) + " and " + num(order[k]) + " are at the same point " +
           internal::to_string(p[order[k]]));

  std::vector<std::pair<std::array<std::size_t, 2>, std::size_t>> ends; // sorted ends -> segment
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i][0] == s[i][1])
      fail("segment " + num(i) + " has both endpoints at vertex " + num(s[i][0]) +
           " (length zero)");
    ends.push_back({{(std::min)(s[i][0], s[i][1]), (std::max)(s[i][0], s[i][1])}, i});
  }
  std::sort(ends.begin(), ends.end());
  for (std::size_t k = 1; k < ends.size(); ++k)
    if (ends[k - 1].first == ends[k].first)
      fail("segments " + num(ends[k - 1].second) + " and " + num(ends[k].second) +
           " both join vertices " + num(ends[k].first[0]) + " and " + num(ends[k].first[1]));

  // The sweep: items are vertices (index < p.size()) and segments (p.size() + segment).
  const std::size_t nv = p.size();
  std::vector<Bbox_2> box(nv + s.size());
  for (std::size_t i = 0; i < nv; ++i) box[i] = p[i].bbox(); // to_interval: conservative
  for (std::size_t i = 0; i < s.size(); ++i) box[nv + i] = box[s[i][0]] + box[s[i][1]];
  std::vector<std::size_t> items(box.size());
  std::iota(items.begin(), items.end(), std::size_t(0));
  std::sort(items.begin(), items.end(),
            [&](std::size_t a, std::size_t b) { return box[a].xmin() < box[b].xmin(); });
  // The smallest (segment, vertex) T-junction and (segment, segment) crossing, so that the
  // message does not depend on the sweep order; `none` while there is none.
  typedef std::pair<std::size_t, std::size_t> Pair;
  const Pair none(std::size_t(-1), std::size_t(-1));
  Pair t_junction = none, crossing = none;
  auto keep = [](Pair& best, const Pair& c) { best = (std::min)(best, c); };
  auto vertex_in_segment = [&](std::size_t v, std::size_t i) {
    if (v != s[i][0] && v != s[i][1] && CGAL::collinear(p[s[i][0]], p[v], p[s[i][1]]) &&
        CGAL::collinear_are_strictly_ordered_along_line(p[s[i][0]], p[v], p[s[i][1]]))
      keep(t_junction, {i, v});
  };
  std::vector<std::size_t> active;
  for (std::size_t a : items) {
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t b) { return box[b].xmax() < box[a].xmin(); }),
                 active.end());
    for (std::size_t b : active) {
      if (!CGAL::do_overlap(box[a], box[b])) continue;
      if (a >= nv && b >= nv) {
        const std::size_t i = (std::min)(a, b) - nv, j = (std::max)(a, b) - nv;
        const bool share = s[i][0] == s[j][0] || s[i][0] == s[j][1] || s[i][1] == s[j][0] ||
                           s[i][1] == s[j][1];
        if (!share && CGAL::do_intersect(Segment(p[s[i][0]], p[s[i][1]]),
                                         Segment(p[s[j][0]], p[s[j][1]])))
          keep(crossing, {i, j});
      } else if (a >= nv || b >= nv) {
        vertex_in_segment((std::min)(a, b), (std::max)(a, b) - nv);
      }
    }
    active.push_back(a);
  }
  if (t_junction != none)
    fail("vertex " + num(t_junction.second) + " " + internal::to_string(p[t_junction.second]) +
         " lies in the interior of " + seg(t_junction.first));
  if (crossing != none) {
    // With no T-junction, two segments that meet away from shared vertices cross at a point.
    const Segment a(p[s[crossing.first][0]], p[s[crossing.first][1]]),
        b(p[s[crossing.second][0]], p[s[crossing.second][1]]);
    const auto x = CGAL::intersection(a, b);
    fail(seg(crossing.first) + " and " + seg(crossing.second) + " cross at " +
         internal::to_string(boost::get<Point>(*x)));
  }

  auto check_points = [&](const std::vector<Point>& q, const char* what) {
    for (std::size_t k = 0; k < q.size(); ++k)
      for (std::size_t i = 0; i < s.size(); ++i)
        if (CGAL::collinear(p[s[i][0]], q[k], p[s[i][1]]) &&
            CGAL::collinear_are_ordered_along_line(p[s[i][0]], q[k], p[s[i][1]]))
          fail(std::string(what) + " " + num(k) + " at " + internal::to_string(q[k]) +
               " lies on " + seg(i));
  };
  check_points(pslg.holes, "hole");
  std::vector<Point> region_points;
  for (const auto& region : pslg.regions) region_points.push_back(region.point);
  check_points(region_points, "region");
}

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
