// Sites placed before Voronoi refinement, front by front from the boundary of Omega, so that a
// size-bounded mesh is not left with the radii of 0.5 to 1.0 R that circumcentre insertion
// gives (about twice the triangles a mesh of near-equilateral triangles of radius R needs).
// Everything here is a choice of points, made in floating point: the refinement that follows
// judges every triangle exactly, as it judges those of its own sites.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_FRONTAL_SEEDS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_FRONTAL_SEEDS_H

#include <CGAL/Anisotropic_Voronoi_2/internal/metric_intersection.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

typedef std::array<double, 2> Xy;

// Where the seeds go: points along each segment (by increasing parameter in (0, 1)), then
// points inside Omega, in the order they were found.
struct Frontal_seeds {
  std::vector<std::vector<double>> on_segments;
  std::vector<Xy> inside;
};

// The points already placed, with their metrics, found by a uniform grid.
class Seed_grid {
public:
  explicit Seed_grid(double cell) : cell_(cell) {}

  void add(const Xy& p, const Sym& M) {
    points_.push_back({p, M});
    cells_[key(index(p[0]), index(p[1]))].push_back(points_.size() - 1);
  }

  // The point nearest to p among those nearer than r (by the mean of the lengths p's metric M
  // and that point's own give), if any.
  std::ptrdiff_t nearest_within(const Xy& p, const Sym& M, double r) const {
    std::ptrdiff_t best = -1;
    double nearest = 2 * r;
    auto visit = [&](std::size_t k) {
      const double d = distance(points_[k], p, M);
      if (d < nearest) nearest = d, best = static_cast<std::ptrdiff_t>(k);
    };
    // The box around {v : v^T M v <= r^2} has half-widths r sqrt(M^-1_11), r sqrt(M^-1_22);
    // the other points' metrics are not bounded, so this looks where M sees the ball.
    const double det = M[0] * M[2] - M[1] * M[1];
    const double wx = r * std::sqrt(M[2] / det), wy = r * std::sqrt(M[0] / det);
    const long x0 = index(p[0] - wx), x1 = index(p[0] + wx), y0 = index(p[1] - wy), y1 = index(p[1] + wy);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4 * static_cast<long>(cells_.size()) + 16) {
      for (std::size_t k = 0; k < points_.size(); ++k) visit(k);
      return best;
    }
    for (long i = x0; i <= x1; ++i)
      for (long j = y0; j <= y1; ++j) {
        const auto it = cells_.find(key(i, j));
        if (it != cells_.end())
          for (std::size_t k : it->second) visit(k);
      }
    return best;
  }

private:
  struct Point {
    Xy p;
    Sym M;
  };
  static double distance(const Point& q, const Xy& p, const Sym& M) {
    const double dx = q.p[0] - p[0], dy = q.p[1] - p[1];
    return std::sqrt(squared_length(M, dx, dy)) + std::sqrt(squared_length(q.M, dx, dy));
  }
  long index(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long key(long i, long j) { return (static_cast<long long>(i) << 32) ^ (j & 0xffffffffLL); }

  double cell_;
  std::vector<Point> points_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

// The circumradius of pqx as M measures it.
inline double circumradius(const Sym& M, const Xy& p, const Xy& q, const Xy& x) {
  const double a = std::sqrt(squared_length(M, q[0] - p[0], q[1] - p[1])),
               b = std::sqrt(squared_length(M, x[0] - q[0], x[1] - q[1])),
               c = std::sqrt(squared_length(M, p[0] - x[0], p[1] - x[1]));
  const double area = std::sqrt(M[0] * M[2] - M[1] * M[1]) *
                      std::abs((q[0] - p[0]) * (x[1] - p[1]) - (q[1] - p[1]) * (x[0] - p[0])) / 2;
  return a * b * c / (4 * area);
}

/*
 * Seeds for edges of metric length `length` = sqrt(3) `ratio` R (the edge of an equilateral
 * triangle of circumradius `ratio` R). Each segment gets the points that cut it into pieces of
 * (nearly) equal metric length, at most `length` (the metric integrated by the midpoint rule).
 * Then every front edge pq, first the pieces of the segments (both ways), proposes the apex x
 * on its left of the triangle pqx that is equilateral (isosceles, with legs `length`, when pq
 * is not of that length) in the intersection of the metrics at p, at q and half-way up,
 * lowered while one of the metrics at p, q, x and the centroid finds its circumradius above
 * 0.98 R. If x lies inside Omega and no point placed so far, input vertices included, is
 * nearer than `spacing` * `length` (the mean of the lengths x's and that point's metrics
 * give), x is kept and px, xq join the front; if the nearest such point y makes a fair
 * triangle pqy, py and yq join it instead. The front is treated first in, first out, each
 * directed edge once. `metric(x, y)` gives M in double (NaN where the field has none: no seed
 * is placed there); `inside(x, y)` tells whether a point lies in the interior of Omega. At
 * most `budget` points are placed.
 */
template <class Metric, class Inside>
Frontal_seeds frontal_seeds(const std::vector<Xy>& vertices,
                            const std::vector<std::array<std::size_t, 2>>& segments, double R,
                            double ratio, double spacing, std::size_t budget, Metric metric,
                            Inside inside) {
  const double length = std::sqrt(3.0) * ratio * R, bound = 0.98 * R;
  Frontal_seeds r;
  std::vector<Xy> P(vertices);
  std::vector<Sym> Ms;
  for (const Xy& v : P) Ms.push_back(metric(v[0], v[1]));
  std::deque<std::pair<std::size_t, std::size_t>> front;
  std::size_t placed = 0;
  double euclidean = 0; // the pieces' Euclidean lengths, for the grid's cell
  std::size_t pieces = 0;
  for (const auto& s : segments) {
    const Xy &a = vertices[s[0]], &b = vertices[s[1]];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const int steps = 64;
    std::vector<double> at(steps + 1, 0.0); // metric length from a to step i
    for (int i = 0; i < steps; ++i) {
      const double t = (i + 0.5) / steps;
      at[i + 1] = at[i] + std::sqrt(squared_length(metric(a[0] + t * dx, a[1] + t * dy), dx, dy)) / steps;
    }
    const std::size_t n = std::isfinite(at[steps]) ? static_cast<std::size_t>(std::ceil(at[steps] / length - 1e-9)) : 1;
    std::vector<double> ts;
    for (std::size_t k = 1; k < n && placed < budget; ++k, ++placed) { // the parameter at k/n of the length
      const double target = at[steps] * k / n;
      const int i = static_cast<int>(std::upper_bound(at.begin(), at.end(), target) - at.begin()) - 1;
      ts.push_back((i + (target - at[i]) / (at[i + 1] - at[i])) / steps);
    }
    std::size_t previous = s[0];
    for (std::size_t k = 0; k <= ts.size(); ++k) {
      std::size_t next = s[1];
      if (k < ts.size()) {
        P.push_back({a[0] + ts[k] * dx, a[1] + ts[k] * dy});
        Ms.push_back(metric(P.back()[0], P.back()[1]));
        next = P.size() - 1;
      }
      front.emplace_back(previous, next);
      front.emplace_back(next, previous);
      previous = next;
    }
    euclidean += std::hypot(dx, dy);
    pieces += ts.size() + 1;
    r.on_segments.push_back(std::move(ts));
  }
  Seed_grid grid(pieces ? euclidean / pieces : 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) grid.add(P[i], Ms[i]);
  const double height = length * std::sqrt(3.0) / 2;
  std::set<std::pair<std::size_t, std::size_t>> seen(front.begin(), front.end()); // front edges so far
  while (!front.empty() && placed < budget) {
    const auto e = front.front();
    front.pop_front();
    const Xy &p = P[e.first], &q = P[e.second];
    const double mx = (p[0] + q[0]) / 2, my = (p[1] + q[1]) / 2, ex = q[0] - p[0], ey = q[1] - p[1];
    // The apex by the metrics at p, q and the midpoint of pq, then (twice) half-way up.
    Xy x{mx, my};
    double nx = 0, ny = 0, h = 0; // the metric's unit normal to pq on its left, the height
    bool valid = true;
    for (int k = 0; k < 3 && valid; ++k) {
      const Sym Mm = metric((mx + x[0]) / 2, (my + x[1]) / 2);
      valid = is_metric(Mm);
      if (!valid) break;
      const Sym M = intersection(intersection(Mm, Ms[e.first]), Ms[e.second]);
      valid = is_metric(M);
      if (!valid) break;
      const double det = M[0] * M[2] - M[1] * M[1];
      // M^-1 J (q - p), J the quarter turn, is normal to pq in M.
      const double jx = -ey, jy = ex;
      nx = (M[2] * jx - M[1] * jy) / det, ny = (M[0] * jy - M[1] * jx) / det;
      const double n = std::sqrt(squared_length(M, nx, ny));
      nx /= n, ny /= n;
      h = std::sqrt((std::max)(length * length - squared_length(M, ex, ey) / 4, height * height / 3));
      x = {mx + h * nx, my + h * ny};
    }
    // Lower while the triangle is too large for the metric at one of its corners or its
    // centroid, as refinement will judge it.
    Sym Mx = metric(x[0], x[1]);
    for (double f = 0.9; valid && f > 0.55; f -= 0.1) {
      const Xy c{(p[0] + q[0] + x[0]) / 3, (p[1] + q[1] + x[1]) / 3};
      const Sym Mc = metric(c[0], c[1]);
      valid = is_metric(Mx) && is_metric(Mc);
      double r = 0;
      for (const Sym& M : {Ms[e.first], Ms[e.second], Mx, Mc}) r = (std::max)(r, circumradius(M, p, q, x));
      if (r <= bound) break;
      x = {mx + f * h * nx, my + f * h * ny};
      Mx = metric(x[0], x[1]);
    }
    if (!valid || !is_metric(Mx) || !std::isfinite(x[0]) || !std::isfinite(x[1]) || !inside(x[0], x[1]))
      continue;
    const std::ptrdiff_t y = grid.nearest_within(x, Mx, spacing * length);
    if (y >= 0) { // the front closes on y, if pqy is a fair triangle
      const std::size_t k = static_cast<std::size_t>(y);
      const Xy& Y = P[k];
      if (k == e.first || k == e.second || ex * (Y[1] - p[1]) - ey * (Y[0] - p[0]) <= 0) continue;
      const Sym M = metric(mx, my);
      const double lp = std::sqrt(squared_length(M, Y[0] - p[0], Y[1] - p[1])),
                   lq = std::sqrt(squared_length(M, Y[0] - q[0], Y[1] - q[1]));
      if (lp < length / 2 || lq < length / 2 || lp > 2 * length || lq > 2 * length) continue;
      for (const auto& f : {std::make_pair(e.first, k), std::make_pair(k, e.second)})
        if (seen.insert(f).second) front.push_back(f);
      continue;
    }
    P.push_back(x);
    Ms.push_back(Mx);
    grid.add(x, Mx);
    r.inside.push_back(x);
    ++placed;
    for (const auto& f : {std::make_pair(e.first, P.size() - 1), std::make_pair(P.size() - 1, e.second)})
      if (seen.insert(f).second) front.push_back(f);
  }
  return r;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
