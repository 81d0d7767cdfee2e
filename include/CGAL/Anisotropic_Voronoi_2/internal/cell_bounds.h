// A cheap first guess of where each paraboloid can be lowest: for every site v, a rectangle
// R_v that provably contains the whole closed cell Vor(v) in the box (orphans included).
// The envelope then only relates sites whose rectangles overlap, and clips their bisectors to
// the overlap.
//
// Proof obligation: every point of the box outside R_v is strictly closer to another site.
// A quadtree over the box is searched per site; a node Q is discarded when one site w
// satisfies z_v - z_w > 0 on all of the closed rectangle Q. A quadratic's minimum over a
// rectangle is attained at a corner, at the vertex of its restriction to an edge, or at its
// stationary point, so a lower bound of the minimum is the minimum over those candidates
// evaluated in interval arithmetic (Interval_nt encloses every rounding; candidates that are
// not certainly outside Q are kept, which can only lower the bound). Anything not certified
// stays in R_v, so a failed filter costs time, never correctness.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_CELL_BOUNDS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_CELL_BOUNDS_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

template <class K>
class Cell_bounds {
  typedef Interval_nt<false> I;
  typedef typename K::Iso_rectangle_2 Box_2;
  typedef typename K::FT FT;
  typedef Anisotropic_site_2<K> Site_2;

  struct Interval_site { I x, y, m11, m12, m22; };
  struct Rect { I x0, y0, x1, y1; };
  // a x^2 + b xy + c y^2 + d x + e y + f
  typedef std::array<I, 6> Quadratic;

public:
  /// Computes one rectangle per site, in input order.
  Cell_bounds(const std::vector<Site_2>& sites, const Box_2& box) : box_(box) {
    Protect_FPU_rounding<true> upward; // Interval_nt<false> needs it
    for (const Site_2& s : sites)
      sites_.push_back({to_i(s.point.x()), to_i(s.point.y()), to_i(s.metric.m11()),
                        to_i(s.metric.m12()), to_i(s.metric.m22())});
    // 2^depth tiles per side, a few per site, each tile knowing (in double) who owns its centre.
    depth_ = 0;
    while ((std::size_t(1) << (2 * depth_)) < 4 * sites.size() && depth_ < 10) ++depth_;
    const std::size_t t = std::size_t(1) << depth_;
    owner_.resize(t * t);
    for (std::size_t i = 0; i < t; ++i)
      for (std::size_t j = 0; j < t; ++j) {
        const double x = lerp_d(box_.xmin(), box_.xmax(), (i + 0.5) / t),
                     y = lerp_d(box_.ymin(), box_.ymax(), (j + 0.5) / t);
        std::size_t best = 0;
        double bd = HUGE_VAL;
        for (std::size_t k = 0; k < sites_.size(); ++k) {
          const double d = value_d(sites_[k], x, y);
          if (d < bd) { bd = d; best = k; }
        }
        owner_[i * t + j] = best;
      }
    for (std::size_t v = 0; v < sites.size(); ++v) rects_.push_back(bound(v, sites[v]));
  }

  const std::vector<Box_2>& rectangles() const { return rects_; }

private:
  static I to_i(const FT& v) { return I(internal::to_interval(v)); }
  static double lerp_d(const FT& a, const FT& b, double t) {
    return CGAL::to_double(a) + (CGAL::to_double(b) - CGAL::to_double(a)) * t;
  }
  static double value_d(const Interval_site& s, double x, double y) {
    const double dx = x - s.x.inf(), dy = y - s.y.inf();
    return s.m11.inf() * dx * dx + 2 * s.m12.inf() * dx * dy + s.m22.inf() * dy * dy;
  }

  // Tile coordinates of a node: [i0, i1) x [j0, j1) at the finest level.
  FT coord(const FT& a, const FT& b, std::size_t i) const {
    return a + (b - a) * FT(int(i)) / FT(int(std::size_t(1) << depth_));
  }

  static Quadratic difference(const Interval_site& v, const Interval_site& w) {
    Quadratic q;
    const Interval_site* s[2] = {&v, &w};
    for (int k = 0; k < 6; ++k) q[k] = I(0);
    for (int k = 0; k < 2; ++k) {
      const Interval_site& u = *s[k];
      const I sg = k == 0 ? I(1) : I(-1);
      q[0] += sg * u.m11; q[1] += sg * 2 * u.m12; q[2] += sg * u.m22;
      q[3] += sg * -2 * (u.m11 * u.x + u.m12 * u.y);
      q[4] += sg * -2 * (u.m12 * u.x + u.m22 * u.y);
      q[5] += sg * (u.m11 * u.x * u.x + 2 * u.m12 * u.x * u.y + u.m22 * u.y * u.y);
    }
    return q;
  }
  static I eval(const Quadratic& q, const I& x, const I& y) {
    return q[0] * x * x + q[1] * x * y + q[2] * y * y + q[3] * x + q[4] * y + q[5];
  }
  static bool maybe_inside(const I& t, const I& lo, const I& hi) {
    return !(t.sup() < lo.inf()) && !(t.inf() > hi.sup());
  }
  // Certainly q > 0 on the closed rectangle r?
  static bool positive_on(const Quadratic& q, const Rect& r) {
    I lo = eval(q, r.x0, r.y0);
    auto take = [&lo](const I& v) { lo = I((std::min)(lo.inf(), v.inf()), (std::max)(lo.sup(), v.sup())); };
    take(eval(q, r.x1, r.y0)); take(eval(q, r.x0, r.y1)); take(eval(q, r.x1, r.y1));
    if (!(lo.inf() > 0)) return false;
    for (const I& x : {r.x0, r.x1}) { // vertical edges: c y^2 + (b x + e) y + ...
      if (q[2].sup() <= 0) continue;  // concave or linear along the edge: minimum at the ends
      const I y = -(q[1] * x + q[4]) / (2 * q[2]);
      if (maybe_inside(y, r.y0, r.y1)) take(eval(q, x, y));
    }
    for (const I& y : {r.y0, r.y1}) {
      if (q[0].sup() <= 0) continue;
      const I x = -(q[1] * y + q[3]) / (2 * q[0]);
      if (maybe_inside(x, r.x0, r.x1)) take(eval(q, x, y));
    }
    const I det = 4 * q[0] * q[2] - q[1] * q[1];
    if (det.sup() > 0 && q[0].sup() > 0) { // the stationary point may be a minimum
      const I x = (q[1] * q[4] - 2 * q[2] * q[3]) / det, y = (q[1] * q[3] - 2 * q[0] * q[4]) / det;
      if (maybe_inside(x, r.x0, r.x1) && maybe_inside(y, r.y0, r.y1)) take(eval(q, x, y));
    }
    return lo.inf() > 0;
  }

  Box_2 bound(std::size_t v, const Site_2& site) const {
    const std::size_t t = std::size_t(1) << depth_;
    std::size_t lo_i = t, hi_i = 0, lo_j = t, hi_j = 0; // kept tiles' range
    std::vector<std::array<std::size_t, 4>> stack = {{{0, t, 0, t}}};
    while (!stack.empty()) {
      const std::array<std::size_t, 4> n = stack.back();
      stack.pop_back();
      if (n[0] >= lo_i && n[1] <= hi_i && n[2] >= lo_j && n[3] <= hi_j) continue; // inside already
      if (!contains_site(n, site) && dominated(v, n)) continue;
      if (n[1] - n[0] == 1) {
        lo_i = (std::min)(lo_i, n[0]); hi_i = (std::max)(hi_i, n[1]);
        lo_j = (std::min)(lo_j, n[2]); hi_j = (std::max)(hi_j, n[3]);
        continue;
      }
      const std::size_t mi = (n[0] + n[1]) / 2, mj = (n[2] + n[3]) / 2;
      stack.push_back({{n[0], mi, n[2], mj}}); stack.push_back({{mi, n[1], n[2], mj}});
      stack.push_back({{n[0], mi, mj, n[3]}}); stack.push_back({{mi, n[1], mj, n[3]}});
    }
    // Widen by a site-specific amount so that no two rectangles share a side line inside the
    // box: CGAL 5.5's envelope mislabels faces when domain sides of different surfaces
    // partially overlap there (seen on jittered grids; all domains equal to the box is fine).
    const FT ex = (box_.xmax() - box_.xmin()) * FT(int(v + 1)) / FT(1 << 30),
             ey = (box_.ymax() - box_.ymin()) * FT(int(v + 1)) / FT(1 << 30);
    auto cx = [&](const FT& x) { return (std::min)(box_.xmax(), (std::max)(box_.xmin(), x)); };
    auto cy = [&](const FT& y) { return (std::min)(box_.ymax(), (std::max)(box_.ymin(), y)); };
    return Box_2(typename K::Point_2(cx(coord(box_.xmin(), box_.xmax(), lo_i) - ex),
                                     cy(coord(box_.ymin(), box_.ymax(), lo_j) - ey)),
                 typename K::Point_2(cx(coord(box_.xmin(), box_.xmax(), hi_i) + ex),
                                     cy(coord(box_.ymin(), box_.ymax(), hi_j) + ey)));
  }

  bool contains_site(const std::array<std::size_t, 4>& n, const Site_2& s) const {
    return coord(box_.xmin(), box_.xmax(), n[0]) <= s.point.x() &&
           s.point.x() <= coord(box_.xmin(), box_.xmax(), n[1]) &&
           coord(box_.ymin(), box_.ymax(), n[2]) <= s.point.y() &&
           s.point.y() <= coord(box_.ymin(), box_.ymax(), n[3]);
  }

  // Is one of the owners of the node's centre and corner tiles certainly lower than v on it?
  bool dominated(std::size_t v, const std::array<std::size_t, 4>& n) const {
    const std::size_t t = std::size_t(1) << depth_;
    const Rect r = {to_i(coord(box_.xmin(), box_.xmax(), n[0])), to_i(coord(box_.ymin(), box_.ymax(), n[2])),
                    to_i(coord(box_.xmin(), box_.xmax(), n[1])), to_i(coord(box_.ymin(), box_.ymax(), n[3]))};
    const std::size_t ci = (n[0] + n[1]) / 2, cj = (n[2] + n[3]) / 2;
    const std::size_t tiles[5][2] = {{(std::min)(ci, t - 1), (std::min)(cj, t - 1)}, {n[0], n[2]},
                                     {n[1] - 1, n[2]}, {n[0], n[3] - 1}, {n[1] - 1, n[3] - 1}};
    for (const auto& tile : tiles) {
      const std::size_t w = owner_[tile[0] * t + tile[1]];
      if (w != v && positive_on(difference(sites_[v], sites_[w]), r)) return true;
    }
    return false;
  }

  Box_2 box_;
  std::vector<Interval_site> sites_;
  std::size_t depth_;
  std::vector<std::size_t> owner_;
  std::vector<Box_2> rects_;
};

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
