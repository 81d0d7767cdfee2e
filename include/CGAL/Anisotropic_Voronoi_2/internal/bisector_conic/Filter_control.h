// The switch that forces the exact path of the bisector conic traits, and the count of
// predicates the interval filter could not decide.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_FILTER_CONTROL_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_FILTER_CONTROL_H

#include <atomic>
#include <cstddef>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Global control of the interval filters of `Bisector_conic_traits_2` (and of the signs
 * that `Loose_anisotropic_voronoi_diagram_2` takes at vertices). Defining
 * `CGAL_AVD_BISECTOR_CONIC_EXACT_ONLY` before the first inclusion makes the exact path the
 * default; `set_exact_only()` switches at run time. `failures()` counts the decisions that
 * the filter left to the exact path (every one of them in exact-only mode).
 */
struct Bisector_conic_filter {
  static bool exact_only() { return exact_only_flag(); }
  static void set_exact_only(bool b) { exact_only_flag() = b; }
  static std::size_t failures() { return counter().load(std::memory_order_relaxed); }
  static void reset_failures() { counter().store(0, std::memory_order_relaxed); }
  /// Called by every exact fallback.
  static void count_failure() { counter().fetch_add(1, std::memory_order_relaxed); }

private:
  static bool& exact_only_flag() {
#ifdef CGAL_AVD_BISECTOR_CONIC_EXACT_ONLY
    static bool b = true;
#else
    static bool b = false;
#endif
    return b;
  }
  static std::atomic<std::size_t>& counter() {
    static std::atomic<std::size_t> n{0};
    return n;
  }
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
