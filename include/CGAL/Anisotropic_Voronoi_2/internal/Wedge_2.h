// The wedge of two sites (Definition 2) for exact tests at points of the arrangement. A
// diagram's wedge report tests every Voronoi arc and vertex, and an interval box of the point
// mostly decides: the wedge encloses its two forms in interval arithmetic from the sites and
// makes the exact forms (Construct_wedge_lines_2, integers) only for a test that the
// enclosures leave open. That is cheap enough to make one for each test, without a cache.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_WEDGE_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_WEDGE_2_H

#include <CGAL/Anisotropic_voronoi_traits_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Linear_form_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>

#include <boost/optional.hpp>

#include <array>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

template <class K>
class Wedge_2 {
public:
  typedef typename K::FT FT;
  typedef Anisotropic_voronoi_traits_2<K> Geom_traits;
  typedef typename Geom_traits::Site_2 Site_2;
  typedef std::array<Interval_nt<>, 3> Form_intervals;

  /// Enclosures of a site's x, y, m11, m12 and m22.
  typedef std::array<Interval_nt<>, 5> Site_intervals;
  static Site_intervals site_intervals(const Site_2& s) {
    auto I = [](const FT& x) { return Interval_nt<>(internal::to_interval(x)); };
    return {{I(s.point.x()), I(s.point.y()), I(s.metric.m11()), I(s.metric.m12()),
             I(s.metric.m22())}};
  }

  /// wedge(v, w): form 0 is (q - v)^T M_v (w - v), form 1 is (q - w)^T M_w (v - w). The
  /// wedge refers to the sites: they must outlive it.
  Wedge_2(const Site_2& v, const Site_2& w) : Wedge_2(v, w, site_intervals(v), site_intervals(w)) {}
  /// The same, given the site_intervals() of v and w (a diagram keeps those of its sites).
  Wedge_2(const Site_2& v, const Site_2& w, const Site_intervals& iv, const Site_intervals& iw)
    : v_(v), w_(w) {
    const Upward_rounding upward; // for all the enclosures
    approx_ = {{enclose(iv, iw), enclose(iw, iv)}};
  }

  /// Enclosures of the coefficients (a, b, c) of form k, a x + b y + c; of a positive multiple
  /// of coefficients(k), so with the same sign everywhere.
  const Form_intervals& intervals(int k) const { return approx_[k]; }

  /// The exact coefficients of form k, made on the first call.
  const std::array<FT, 3>& coefficients(int k) const { return exact()[k].coefficients(); }

  /// The sign of form k at a point p of the backend's arrangement with interval box `box`.
  template <class Backend>
  Sign sign_at(int k, const Backend& backend, const typename Backend::Point_2& p,
               const std::array<Interval_nt<>, 2>& box) const {
    const Sign s = sign_on(k, box);
    return s != ZERO ? s : exact()[k].sign_at(backend, p, box);
  }

  /// The sign of form k on the whole of `box` if the enclosures tell it, else ZERO.
  Sign sign_on(int k, const std::array<Interval_nt<>, 2>& box) const {
    return sign_on_box(approx_[k], box);
  }

  /// Is p inside the open wedge?
  template <class Backend>
  bool contains(const Backend& backend, const typename Backend::Point_2& p,
                const std::array<Interval_nt<>, 2>& box) const {
    return sign_at(0, backend, p, box) == POSITIVE && sign_at(1, backend, p, box) == POSITIVE;
  }

private:
  // (q - v)^T M_v (w - v) = a x + b y + c with (a, b) = M_v (w - v), c = -(a, b) . v; while
  // an Upward_rounding is alive.
  static Form_intervals enclose(const Site_intervals& v, const Site_intervals& w) {
    const Fast_interval vx = fast(v[0]), vy = fast(v[1]), dx = fast(w[0]) - vx,
                        dy = fast(w[1]) - vy, m12 = fast(v[3]), a = fast(v[2]) * dx + m12 * dy,
                        b = m12 * dx + fast(v[4]) * dy;
    return {{safe(a), safe(b), safe(-(a * vx + b * vy))}};
  }

  const std::array<Linear_form_2<FT>, 2>& exact() const {
    if (!exact_) {
      const std::array<std::array<FT, 3>, 2> l =
          Geom_traits().construct_wedge_lines_2_object()(v_, w_);
      exact_.emplace(std::array<Linear_form_2<FT>, 2>{{Linear_form_2<FT>(l[0]), Linear_form_2<FT>(l[1])}});
    }
    return *exact_;
  }

  const Site_2 &v_, &w_;
  std::array<Form_intervals, 2> approx_;
  mutable boost::optional<std::array<Linear_form_2<FT>, 2>> exact_;
};

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
