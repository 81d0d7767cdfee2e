// A linear form a x + b y + c with rational coefficients, kept with their intervals, and its
// exact sign at a point: a Voronoi vertex is algebraic, so the sign comes from the point's
// interval box when that decides it and from the arrangement backend otherwise. The
// coefficients are converted to intervals once: the mesher asks the same forms (the domain's
// edges) of every Voronoi vertex at every scan.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_LINEAR_FORM_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_LINEAR_FORM_2_H

#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>

#include <array>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/// The sign of a x + b y + c, (a, b, c) in the intervals l, on the whole box if the
/// enclosures tell it, else ZERO.
inline Sign sign_on_box(const std::array<Interval_nt<>, 3>& l,
                        const std::array<Interval_nt<>, 2>& box) {
  const Upward_rounding upward;
  const Fast_interval r = fast(l[0]) * fast(box[0]) + fast(l[1]) * fast(box[1]) + fast(l[2]);
  return r.inf() > 0 ? POSITIVE : r.sup() < 0 ? NEGATIVE : ZERO;
}

template <class FT>
class Linear_form_2 {
public:
  Linear_form_2(const FT& a, const FT& b, const FT& c)
    : exact_{{a, b, c}},
      approx_{{Interval_nt<>(internal::to_interval(a)), Interval_nt<>(internal::to_interval(b)),
               Interval_nt<>(internal::to_interval(c))}} {}
  explicit Linear_form_2(const std::array<FT, 3>& l) : Linear_form_2(l[0], l[1], l[2]) {}

  const std::array<FT, 3>& coefficients() const { return exact_; }

  /// The sign at the rational point (x, y).
  Sign sign_at(const FT& x, const FT& y) const {
    return CGAL::sign(exact_[0] * x + exact_[1] * y + exact_[2]);
  }

  /// The sign at a point p of the backend's arrangement whose interval box is `box`.
  template <class Backend>
  Sign sign_at(const Backend& backend, const typename Backend::Point_2& p,
               const std::array<Interval_nt<>, 2>& box) const {
    const Sign s = sign_on_box(approx_, box);
    if (s != ZERO) return s;
    return backend.sign_at({{FT(0), FT(0), FT(0), exact_[0], exact_[1], exact_[2]}}, p);
  }

private:
  std::array<FT, 3> exact_;
  std::array<Interval_nt<>, 3> approx_;
};

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
