// Fast interval arithmetic for the hot loops of the interval filters. CGAL's Interval_nt<true>
// sets and restores the rounding mode at every operation, which costs about nine times the
// arithmetic itself (measured here on polynomial evaluation); Interval_nt<false> does not, and
// is correct only while the rounding mode is upward.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_UPWARD_ROUNDING_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_UPWARD_ROUNDING_H

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <cstdint>
#include <cstring>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/// Interval arithmetic for use only while an Upward_rounding is alive. Values of this type
/// never leave the function that made them: they are converted to and from Interval_nt<true>
/// (by `fast` and `safe`) at its boundary.
typedef Interval_nt<false> Fast_interval;

/// Sets the rounding mode upward for its lifetime, if it is not upward already: a nested one
/// costs a read of the control register, not a switch.
class Upward_rounding {
public:
  Upward_rounding() : old_(FPU_get_cw()) {
    if (old_ != CGAL_FE_UPWARD) FPU_set_cw(CGAL_FE_UPWARD);
  }
  ~Upward_rounding() {
    if (old_ != CGAL_FE_UPWARD) FPU_set_cw(old_);
  }
  Upward_rounding(const Upward_rounding&) = delete;
  Upward_rounding& operator=(const Upward_rounding&) = delete;

private:
  FPU_CW_t old_;
};

/// An Upward_rounding if `enabled` (a backend's any_rounding_mode), else nothing.
template <bool enabled>
struct Upward_rounding_if : Upward_rounding {};
template <>
struct Upward_rounding_if<false> {
  Upward_rounding_if() {} // (user-provided: an unused scope is no warning)
};

/// The square root of [max(0, lo), hi], hi >= 0, while the rounding is upward. CGAL's sqrt() switches to
/// downward rounding for the lower end and back (two writes of the control register, which
/// cost more than the roots): here the lower end is the double below the rounded-up root.
inline Fast_interval sqrt_upward(const Fast_interval& d) {
  const double hi = IA_sqrt_up(d.sup());
  if (!(d.inf() > 0)) return Fast_interval(0, hi);
  const double r = IA_sqrt_up(d.inf()); // the root < r + ulp, and r > 0: r - ulp < the root
  std::uint64_t bits;
  std::memcpy(&bits, &r, sizeof r);
  --bits; // (the next double toward 0, exactly)
  double lo;
  std::memcpy(&lo, &bits, sizeof lo);
  return Fast_interval(lo, hi);
}

inline Fast_interval fast(const Interval_nt<true>& i) { return Fast_interval(i.inf(), i.sup()); }
inline Interval_nt<true> safe(const Fast_interval& i) { return Interval_nt<true>(i.inf(), i.sup()); }

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
