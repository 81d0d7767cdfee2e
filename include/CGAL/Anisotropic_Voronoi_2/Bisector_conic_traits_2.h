// Exact, filtered arrangement traits for arcs of conics with integer coefficients (bisectors
// d_u^2 = d_v^2, lines) and segments: the geometry of issue 5.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_BISECTOR_CONIC_TRAITS_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_BISECTOR_CONIC_TRAITS_2_H

#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Point_and_arcs.h>
#include <CGAL/Arr_tags.h>
#include <CGAL/tags.h>

#include <boost/container/small_vector.hpp>
#include <boost/variant.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * \cgalModels `ArrangementTraits_2` (bounded curves: every side category is
 * `Arr_oblivious_side_tag`)
 *
 * Arrangement traits for pieces of conics a x^2 + b xy + c y^2 + d x + e y + f with integer
 * coefficients inside closed boxes, and for segments between rational points.
 *
 * A point keeps how it was made: its x is rational, or a root of the resultant of two curves
 * (degree at most 4) held in a certified bracket of doubles, or (where intervals could not
 * isolate it) an algebraic number of CGAL's univariate kernel on `Gmpz`; its y is the branch
 * of a curve through it, y = (u(x) + s sqrt(w(x))) / v(x). An x-monotone curve is a branch of
 * its conic between two points, or a vertical segment. Every predicate first compares cached
 * interval enclosures; only when they overlap does it decide exactly: two roots in
 * overlapping brackets are equal iff a common factor of their polynomials changes sign on the
 * overlap (without any exact polynomial when both pairs of curves span one pencil, as two
 * pairs of the three bisectors of a Voronoi vertex do), comparisons of y at one x become
 * signs of integer polynomials at the root, and
 * what remains goes to the kernel (`Compare_1`, `Sign_at_1`). No double is trusted.
 * `Bisector_conic_filter` switches the filter off and counts its failures.
 *
 * A conic that is a pair of rational lines is split into its lines, so that two distinct
 * supports never share a component; `Intersect_2` throws `Backend_error` if they still do
 * (it cannot happen with the curves of this package).
 */
class Bisector_conic_traits_2 {
  typedef internal::bisector_conic::Algebraic_x Algebraic_x;
  typedef internal::bisector_conic::Y_formula Y_formula;
  typedef internal::bisector_conic::Interval Interval;
  typedef internal::bisector_conic::Polynomial_1 Polynomial_1;

public:
  typedef internal::bisector_conic::Integer Integer;
  typedef internal::bisector_conic::Rational Rational;
  typedef internal::bisector_conic::Conic_2 Conic_2;
  typedef internal::bisector_conic::Point_2 Point_2;
  typedef internal::bisector_conic::X_monotone_curve_2 X_monotone_curve_2;
  typedef internal::bisector_conic::Curve_2 Curve_2;
  typedef unsigned int Multiplicity;

  typedef Tag_true Has_left_category;
  typedef Tag_true Has_merge_category;
  typedef Tag_false Has_do_intersect_category;
  typedef Arr_oblivious_side_tag Left_side_category;
  typedef Arr_oblivious_side_tag Bottom_side_category;
  typedef Arr_oblivious_side_tag Top_side_category;
  typedef Arr_oblivious_side_tag Right_side_category;

  struct Compare_x_2 {
    Comparison_result operator()(const Point_2& p, const Point_2& q) const {
      if (p.is_identical(q)) return EQUAL;
      return internal::bisector_conic::compare(p.x(), q.x());
    }
  };

  struct Compare_xy_2 {
    Comparison_result operator()(const Point_2& p, const Point_2& q) const {
      if (p.is_identical(q)) return EQUAL;
      const Comparison_result r = internal::bisector_conic::compare(p.x(), q.x());
      if (r != EQUAL) return r;
      // Two common points of one pencil above a simple root of its resultant: one point.
      if (!Bisector_conic_filter::exact_only() && p.is_simple_common_point() &&
          q.is_simple_common_point() && p.x().same_pencil(q.x()))
        return EQUAL;
      return internal::bisector_conic::compare_y(p.y(), q.y(), p.x());
    }
  };

  struct Construct_min_vertex_2 {
    const Point_2& operator()(const X_monotone_curve_2& cv) const { return cv.left(); }
  };
  struct Construct_max_vertex_2 {
    const Point_2& operator()(const X_monotone_curve_2& cv) const { return cv.right(); }
  };
  struct Is_vertical_2 {
    bool operator()(const X_monotone_curve_2& cv) const { return cv.is_vertical(); }
  };

  /// Precondition: p is in the closed x-range of cv.
  struct Compare_y_at_x_2 {
    Comparison_result operator()(const Point_2& p, const X_monotone_curve_2& cv) const {
      if (p.is_identical(cv.left()) || p.is_identical(cv.right())) return EQUAL;
      if (!cv.is_vertical()) {
        if (!Bisector_conic_filter::exact_only()) { // p's enclosure of its y is at hand
          const Interval c = cv.y()(p.x_interval());
          if (p.y_interval().sup() < c.inf()) return SMALLER;
          if (p.y_interval().inf() > c.sup()) return LARGER;
        }
        return internal::bisector_conic::compare_y(p.y(), cv.y(), p.x());
      }
      if (internal::bisector_conic::compare_y(p.y(), cv.left().y(), p.x()) == SMALLER)
        return SMALLER;
      if (internal::bisector_conic::compare_y(p.y(), cv.right().y(), p.x()) == LARGER)
        return LARGER;
      return EQUAL;
    }
  };

  /// Compares cv1 and cv2 just left of p, which both contain and both extend left of (a
  /// vertical curve with top end p counts as below the others).
  struct Compare_y_at_x_left_2 {
    Comparison_result operator()(const X_monotone_curve_2& cv1, const X_monotone_curve_2& cv2,
                                 const Point_2& p) const {
      return compare_beside(cv1, cv2, p, false);
    }
  };

  /// Compares cv1 and cv2 just right of p, which both contain and both extend right of (a
  /// vertical curve with bottom end p counts as above the others).
  struct Compare_y_at_x_right_2 {
    Comparison_result operator()(const X_monotone_curve_2& cv1, const X_monotone_curve_2& cv2,
                                 const Point_2& p) const {
      return compare_beside(cv1, cv2, p, true);
    }
  };

  struct Equal_2 {
    bool operator()(const Point_2& p, const Point_2& q) const {
      return Compare_xy_2()(p, q) == EQUAL;
    }
    bool operator()(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2) const {
      if (c1.is_vertical() != c2.is_vertical() || !(*this)(c1.left(), c2.left()) ||
          !(*this)(c1.right(), c2.right()))
        return false;
      if (c1.is_vertical() || c1.y().same_as(c2.y())) return true;
      // Distinct supports agree along a whole arc only on a common component.
      if (!internal::bisector_conic::is_zero(
              internal::bisector_conic::resultant_y(*c1.support(), *c2.support())))
        return false;
      const Algebraic_x q = internal::bisector_conic::x_between(c1.left().x(), c1.right().x());
      return internal::bisector_conic::compare_y(c1.y(), c2.y(), q) == EQUAL;
    }
  };

  /// Writes the x-monotone arcs and isolated points of the curve (variants of Point_2 and
  /// X_monotone_curve_2).
  struct Make_x_monotone_2 {
    template <class OutputIterator>
    OutputIterator operator()(const Curve_2& cv, OutputIterator oi) const {
      return make_x_monotone(cv, oi);
    }
  };

  struct Split_2 {
    void operator()(const X_monotone_curve_2& cv, const Point_2& p, X_monotone_curve_2& c1,
                    X_monotone_curve_2& c2) const {
      CGAL_precondition(Compare_xy_2()(cv.left(), p) == SMALLER &&
                        Compare_xy_2()(p, cv.right()) == SMALLER);
      c1 = cv.with_ends(cv.left(), p);
      c2 = cv.with_ends(p, cv.right());
    }
  };

  /// Writes the intersections in xy order: pairs of Point_2 and Multiplicity (0 when
  /// unknown, 1 for a crossing, the order of contact for a tangency), or overlapping
  /// X_monotone_curve_2.
  struct Intersect_2 {
    template <class OutputIterator>
    OutputIterator operator()(const X_monotone_curve_2& cv1, const X_monotone_curve_2& cv2,
                              OutputIterator oi) const {
      return intersect(cv1, cv2, oi);
    }
  };

  struct Are_mergeable_2 {
    bool operator()(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2) const {
      if (c1.is_vertical() != c2.is_vertical() || *c1.support() != *c2.support()) return false;
      if (c1.is_vertical() ? Compare_x_2()(c1.left(), c2.left()) != EQUAL
                           : !c1.y().same_as(c2.y()))
        return false;
      const Equal_2 eq;
      const Point_2* shared = eq(c1.right(), c2.left()) ? &c1.right()
                            : eq(c2.right(), c1.left()) ? &c2.right() : nullptr;
      if (shared == nullptr) return false;
      // Never across a point where the two branches of the conic meet.
      return c1.is_vertical() || c1.y().branch() == 0 ||
             internal::bisector_conic::sign_at(c1.support()->disc(), shared->x()) != ZERO;
    }
  };

  struct Merge_2 {
    void operator()(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2,
                    X_monotone_curve_2& c) const {
      CGAL_precondition(Are_mergeable_2()(c1, c2));
      c = Equal_2()(c1.right(), c2.left()) ? c1.with_ends(c1.left(), c2.right())
                                           : c1.with_ends(c2.left(), c1.right());
    }
  };

  Compare_x_2 compare_x_2_object() const { return {}; }
  Compare_xy_2 compare_xy_2_object() const { return {}; }
  Construct_min_vertex_2 construct_min_vertex_2_object() const { return {}; }
  Construct_max_vertex_2 construct_max_vertex_2_object() const { return {}; }
  Is_vertical_2 is_vertical_2_object() const { return {}; }
  Compare_y_at_x_2 compare_y_at_x_2_object() const { return {}; }
  Compare_y_at_x_left_2 compare_y_at_x_left_2_object() const { return {}; }
  Compare_y_at_x_right_2 compare_y_at_x_right_2_object() const { return {}; }
  Equal_2 equal_2_object() const { return {}; }
  Make_x_monotone_2 make_x_monotone_2_object() const { return {}; }
  Split_2 split_2_object() const { return {}; }
  Intersect_2 intersect_2_object() const { return {}; }
  Are_mergeable_2 are_mergeable_2_object() const { return {}; }
  Merge_2 merge_2_object() const { return {}; }

private:
  typedef std::pair<Point_2, Multiplicity> Intersection_point;
  typedef boost::variant<Intersection_point, X_monotone_curve_2> Intersection_result;
  typedef boost::variant<Point_2, X_monotone_curve_2> Make_x_monotone_result;

  static Comparison_result cmp_y(const Y_formula& a, const Y_formula& b, const Algebraic_x& x) {
    return internal::bisector_conic::compare_y(a, b, x);
  }
  static Comparison_result cmp(const Algebraic_x& a, const Algebraic_x& b) {
    return internal::bisector_conic::compare(a, b);
  }

  // (distinct supports never share a component, see rational_lines(): a fault of the traits)
  [[noreturn]] static void throw_common_component() {
    throw Backend_error("bisector conic traits: curves with a common component");
  }

  // x-candidates where two different non-vertical arcs may meet: the roots of their
  // resultant, or of the discriminant for the two branches of one conic.
  static Polynomial_1 meeting_polynomial(const X_monotone_curve_2& c1,
                                         const X_monotone_curve_2& c2) {
    if (*c1.support() == *c2.support()) return c1.support()->disc();
    const Polynomial_1 r = internal::bisector_conic::resultant_y(*c1.support(), *c2.support());
    if (internal::bisector_conic::is_zero(r))
      throw_common_component();
    return r;
  }

  static Comparison_result compare_beside(const X_monotone_curve_2& c1,
                                          const X_monotone_curve_2& c2, const Point_2& p,
                                          bool right) {
    // As for segments, a vertical curve has the largest slope: it is above the others right
    // of its bottom end and below them left of its top end.
    if (c1.is_vertical() || c2.is_vertical()) {
      if (c1.is_vertical() == c2.is_vertical()) return EQUAL;
      return (c1.is_vertical() == right) ? LARGER : SMALLER;
    }
    if (c1.y().same_as(c2.y())) return EQUAL;
    if (!Bisector_conic_filter::exact_only()) { // slopes -f_x / f_y at p
      const internal::Upward_rounding upward;
      auto slope = [&p](const Conic_2& f) {
        using internal::fast;
        const internal::Fast_interval x = fast(p.x_interval()), y = fast(p.y_interval());
        const internal::Fast_interval
            fx = 2 * fast(f.interval(0)) * x + fast(f.interval(1)) * y + fast(f.interval(3)),
            fy = fast(f.interval(1)) * x + 2 * fast(f.interval(2)) * y + fast(f.interval(4));
        const bool decided = fy.inf() > 0 || fy.sup() < 0;
        return std::make_pair(decided, decided ? internal::safe(-fx / fy) : Interval(0));
      };
      const auto s1 = slope(*c1.support()), s2 = slope(*c2.support());
      if (s1.first && s2.first) {
        if (s1.second.sup() < s2.second.inf()) return right ? SMALLER : LARGER;
        if (s1.second.inf() > s2.second.sup()) return right ? LARGER : SMALLER;
      }
    }
    Bisector_conic_filter::count_failure();
    // Compare at a rational x before the next meeting point and the nearer end.
    Algebraic_x limit = right ? (cmp(c1.right().x(), c2.right().x()) == SMALLER ? c1.right().x()
                                                                                : c2.right().x())
                              : (cmp(c1.left().x(), c2.left().x()) == LARGER ? c1.left().x()
                                                                             : c2.left().x());
    const Polynomial_1 m = meeting_polynomial(c1, c2);
    if (!internal::bisector_conic::is_zero(m))
      for (const auto& r : internal::bisector_conic::real_roots(m, right ? p.x() : limit,
                                                                right ? limit : p.x())) {
        const Comparison_result to_p = cmp(r.first, p.x());
        if (right && to_p == LARGER && cmp(r.first, limit) == SMALLER) { limit = r.first; break; }
        if (!right && to_p == SMALLER && cmp(r.first, limit) == LARGER) limit = r.first;
      }
    const Algebraic_x q = right ? internal::bisector_conic::x_between(p.x(), limit)
                                : internal::bisector_conic::x_between(limit, p.x());
    return cmp_y(c1.y(), c2.y(), q);
  }

  // Interval bounding box of an arc: x from its ends, y from the branch over that x-range.
  static std::array<Interval, 2> bbox(const X_monotone_curve_2& c) {
    const internal::Upward_rounding upward; // for the branch's enclosure
    const Interval x(c.left().x_interval().inf(), c.right().x_interval().sup());
    Interval y(std::min(c.left().y_interval().inf(), c.right().y_interval().inf()),
               std::max(c.left().y_interval().sup(), c.right().y_interval().sup()));
    if (!c.is_vertical()) {
      const Interval b = internal::safe(c.y().upward_at(internal::fast(x)));
      y = Interval(std::min(y.inf(), b.inf()), std::max(y.sup(), b.sup()));
    }
    return {{x, y}};
  }

  // At a simple root x of the resultant the two curves have exactly one common point above
  // x, a pair of their branches. If the intervals of every other pair of branches are
  // disjoint, that pair is (y1, y2) iff their intervals overlap: equality without the
  // exact path, which could never certify it.
  static bool unique_pair_overlaps(const Y_formula& y1, const Y_formula& y2, const Algebraic_x& x) {
    if (Bisector_conic_filter::exact_only()) return false;
    const internal::Upward_rounding upward; // for the branches' enclosures
    typedef std::array<std::pair<int, Interval>, 2> Branches;
    auto branches = [&x](const Y_formula& y, Branches& r) { // how many (none if unbounded)
      const int n = y.branch() == 0 ? 1 : 2;
      for (int i = 0; i < n; ++i) {
        const int s = n == 1 ? 0 : 1 - 2 * i;
        const Interval v =
            internal::safe(Y_formula(y.conic(), s).upward_at(internal::fast(x.interval)));
        if (!(v.inf() > -HUGE_VAL && v.sup() < HUGE_VAL)) return 0;
        r[i] = {s, v};
      }
      return n;
    };
    Branches b1, b2;
    const int n1 = branches(y1, b1), n2 = branches(y2, b2);
    int overlapping = 0;
    bool ours = false;
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n2; ++j) {
        const auto &u = b1[i], &v = b2[j];
        if (!(u.second.sup() < v.second.inf() || v.second.sup() < u.second.inf())) {
          ++overlapping;
          ours = u.first == y1.branch() && v.first == y2.branch();
        }
      }
    return overlapping == 1 && ours;
  }

  template <class OutputIterator>
  static OutputIterator output_point(const Point_2& p, Multiplicity m, OutputIterator oi) {
    *oi++ = Intersection_result(Intersection_point(p, m));
    return oi;
  }

  template <class OutputIterator>
  static OutputIterator intersect(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2,
                                  OutputIterator oi) {
    const Compare_xy_2 cxy;
    if (!Bisector_conic_filter::exact_only()) {
      const internal::Upward_rounding upward; // for all the enclosures below
      const auto b1 = bbox(c1), b2 = bbox(c2);
      for (int i : {0, 1})
        if (b1[i].sup() < b2[i].inf() || b2[i].sup() < b1[i].inf()) return oi;
      // A common point lies in both boxes, where both supports vanish: most pairs that a
      // zone traversal asks about end here, without a resultant.
      const internal::Interval_box common{
          Interval((std::max)(b1[0].inf(), b2[0].inf()), (std::min)(b1[0].sup(), b2[0].sup())),
          Interval((std::max)(b1[1].inf(), b2[1].inf()), (std::min)(b1[1].sup(), b2[1].sup()))};
      for (const X_monotone_curve_2* c : {&c1, &c2}) {
        const Interval v = c->support()->value_on(common);
        if (v.inf() > 0 || v.sup() < 0) return oi;
      }
    }
    auto overlap = [&](const X_monotone_curve_2& base) {
      const Point_2& lo = cxy(c1.left(), c2.left()) == LARGER ? c1.left() : c2.left();
      const Point_2& hi = cxy(c1.right(), c2.right()) == SMALLER ? c1.right() : c2.right();
      const Comparison_result r = cxy(lo, hi);
      if (r == SMALLER) *oi++ = Intersection_result(base.with_ends(lo, hi));
      else if (r == EQUAL) oi = output_point(lo, 0, oi);
    };
    if (c1.is_vertical() && c2.is_vertical()) {
      if (cmp(c1.left().x(), c2.left().x()) == EQUAL) overlap(c1);
      return oi;
    }
    if (c1.is_vertical() || c2.is_vertical()) {
      const X_monotone_curve_2& v = c1.is_vertical() ? c1 : c2;
      const X_monotone_curve_2& n = c1.is_vertical() ? c2 : c1;
      const Algebraic_x& x = v.left().x();
      const Comparison_result l = cmp(x, n.left().x()), r = cmp(x, n.right().x());
      if (l == SMALLER || r == LARGER) return oi;
      const Point_2 p = l == EQUAL ? n.left() : r == EQUAL ? n.right() : Point_2(x, n.y());
      if (cmp_y(p.y(), v.left().y(), x) == SMALLER || cmp_y(p.y(), v.right().y(), x) == LARGER)
        return oi;
      return output_point(p, 0, oi);
    }
    if (c1.y().same_as(c2.y())) {
      overlap(c1);
      return oi;
    }
    if (*c1.support() == *c2.support()) { // two branches meet only where both end
      for (const Point_2* p : {&c1.left(), &c1.right()})
        if (cxy(*p, c2.left()) == EQUAL || cxy(*p, c2.right()) == EQUAL) oi = output_point(*p, 0, oi);
      return oi;
    }
    const Algebraic_x& lo = cmp(c1.left().x(), c2.left().x()) == LARGER ? c1.left().x()
                                                                        : c2.left().x();
    const Algebraic_x& hi = cmp(c1.right().x(), c2.right().x()) == SMALLER ? c1.right().x()
                                                                           : c2.right().x();
    if (cmp(lo, hi) == LARGER) return oi;
    const Conic_2 &f = *c1.support(), &g = *c2.support();
    std::vector<std::pair<Algebraic_x, int>> roots;
    if (f.is_line() && g.is_line()) { // (one rational x, without a polynomial)
      using internal::bisector_conic::Line_pair;
      Rational q;
      switch (internal::bisector_conic::crossing_of_lines(f, g, q)) {
      case Line_pair::crossing: {
        const Algebraic_x x(q);
        if (cmp(x, lo) != SMALLER && cmp(x, hi) != LARGER) roots.emplace_back(x, 1);
        break;
      }
      case Line_pair::parallel: break;
      case Line_pair::coincident: throw_common_component();
      }
    } else {
      // The resultant in intervals first; exactly if that cannot isolate its roots, or if it
      // is linear (a rational root, on which later predicates are cheaper).
      auto make = [&](double a, double b, Sign s) { return Algebraic_x(c1.support(), c2.support(), a, b, s); };
      const std::vector<Interval> ri = internal::bisector_conic::resultant_y_interval(f, g);
      // An end of one arc on the other curve (a common end, a Voronoi vertex that the zone
      // traversal meets again through another bisector) is a common point: its x is a root.
      auto known = [&](double a, double b) -> const Algebraic_x* {
        for (const X_monotone_curve_2* c : {&c1, &c2}) {
          const X_monotone_curve_2& o = c == &c1 ? c2 : c1;
          for (const Point_2* e : {&c->left(), &c->right()}) {
            const Algebraic_x& x = e->x();
            if (x.interval.sup() < a || x.interval.inf() > b) continue;
            if ((e->is_identical(o.left()) || e->is_identical(o.right()) || e->vanishes(*o.support())) &&
                internal::bisector_conic::is_the_root_in(ri, a, b, x))
              return &x;
          }
        }
        return nullptr;
      };
      if (ri.size() <= 2 ||
          !internal::bisector_conic::certified_roots(ri, lo, hi, make, roots, known))
        roots = internal::bisector_conic::real_roots(meeting_polynomial(c1, c2), lo, hi);
    }
    for (const auto& r : roots) {
      Algebraic_x x = r.first;
      // (a bracket too wide for the branches is narrowed with the exact resultant first:
      // cheaper than the exact comparison, which it mostly spares; not when the arcs'
      // branches are apart over it, as at a common point of two other branches)
      if (!(r.second == 1 && unique_pair_overlaps(c1.y(), c2.y(), x))) {
        if (internal::bisector_conic::compare_y_filtered(c1.y(), c2.y(), x)) continue;
        x = internal::bisector_conic::narrowed(x);
        if (!(r.second == 1 && unique_pair_overlaps(c1.y(), c2.y(), x)) &&
            cmp_y(c1.y(), c2.y(), x) != EQUAL)
          continue;
      }
      const Point_2* end = nullptr;
      for (const Point_2* e : {&c1.left(), &c1.right(), &c2.left(), &c2.right()})
        if (cmp(e->x(), x) == EQUAL) end = e; // on both arcs at x, so the intersection
      // The resultant's multiplicity is the order of contact when the vertical line through
      // the point meets no other common point (first subresultant non-zero there).
      Multiplicity m = r.second == 1 ? 1 : 0;
      if (r.second > 1 &&
          (f.degree_in_y() < 2 || g.degree_in_y() < 2 ||
           internal::bisector_conic::sign_at(Polynomial_1(f.y2()) * g.y1() -
                                                 Polynomial_1(g.y2()) * f.y1(), x) != ZERO))
        m = Multiplicity(r.second);
      oi = output_point(end ? *end : Point_2(x, c1.y(), c1.support(), c2.support()), m, oi);
    }
    return oi;
  }

  // The lines of c y^2 + y1(x) y + y0(x) (c != 0) when they are rational, that is when its
  // discriminant is a square (p x + q)^2 of integers: 2c y + y1(x) -+ (p x + q) = 0 (one line
  // when p = q = 0). Splitting such a conic keeps every support irreducible, so that two
  // distinct supports never share a component: the bisector of two mirror-image sites
  // contains the mirror, and so do other bisectors and segments. (Irrational lines are
  // conjugate: a conic sharing one shares both, and is the same conic.)
  static std::vector<std::shared_ptr<const Conic_2>> rational_lines(const Conic_2& f) {
    using internal::bisector_conic::is_negative;
    using internal::bisector_conic::is_zero;
    const Polynomial_1& d = f.disc();
    Integer D[3] = {Integer(0), Integer(0), Integer(0)};
    if (!is_zero(d))
      for (int i = 0; i <= d.degree(); ++i) D[i] = d[i];
    if (is_negative(D[0]) || is_negative(D[2]) || D[1] * D[1] != 4 * D[0] * D[2] ||
        !mpz_perfect_square_p(D[0].mpz()) || !mpz_perfect_square_p(D[2].mpz()))
      return {};
    Integer p, q;
    mpz_sqrt(p.mpz(), D[2].mpz());
    mpz_sqrt(q.mpz(), D[0].mpz());
    if (is_zero(p) ? false : is_negative(D[1])) q = -q; // 2 p q = D1
    const std::array<Integer, 6>& k = f.coefficients(); // b = k[1], c = k[2], e = k[4]
    std::vector<std::shared_ptr<const Conic_2>> r;
    for (int s : {1, -1}) {
      r.push_back(std::make_shared<const Conic_2>(std::array<Integer, 6>{
          {Integer(0), Integer(0), Integer(0), k[1] - s * p, 2 * k[2], k[4] - s * q}}));
      if (is_zero(p) && is_zero(q)) break;
    }
    return r;
  }

  // The part of the non-vertical line g: d x + e y + f = 0 inside the box of cv, with
  // rational ends, as the general case below gives it: one segment (on a box side too), or
  // nothing when the line misses the box or only touches a corner. An end where the line
  // crosses the bottom or top side has that side's y: not computed again.
  template <class OutputIterator>
  static OutputIterator clip_line(const std::shared_ptr<const Conic_2>& g, const Curve_2& cv,
                                  OutputIterator oi) {
    using namespace internal::bisector_conic;
    const Integer &d = (*g)[3], &e = (*g)[4], &f = (*g)[5];
    auto x_at = [&](const Rational& y) { // -(e y + f) / d, written in place, canonicalised once
      Rational x;
      const mpz_ptr n = mpq_numref(x.mpq()), m = mpq_denref(x.mpq());
      mpz_mul(n, e.mpz(), mpq_numref(y.mpq()));
      mpz_addmul(n, f.mpz(), mpq_denref(y.mpq()));
      mpz_neg(n, n);
      mpz_mul(m, d.mpz(), mpq_denref(y.mpq()));
      mpq_canonicalize(x.mpq());
      return x;
    };
    Rational lo = cv.xmin(), hi = cv.xmax();
    const Rational *y_lo = nullptr, *y_hi = nullptr; // the ends' y, where known
    if (!is_zero(d)) { // where the line meets y = ymin and y = ymax
      Rational a = x_at(cv.ymin()), b = x_at(cv.ymax());
      const Rational *y_a = &cv.ymin(), *y_b = &cv.ymax();
      if (b < a) {
        std::swap(a, b);
        std::swap(y_a, y_b);
      }
      if (lo < a) lo = a, y_lo = y_a;
      if (b < hi) hi = b, y_hi = y_b;
    } else {
      const Rational y(-f, e);
      if (y < cv.ymin() || y > cv.ymax()) return oi;
    }
    if (!(lo < hi)) return oi;
    const Y_formula y(g, 0);
    auto end = [&y](const Rational& x, const Rational* known) {
      return known ? Point_2(x, *known) : Point_2(Algebraic_x(x), y);
    };
    *oi++ = Make_x_monotone_result(X_monotone_curve_2(y, end(lo, y_lo), end(hi, y_hi)));
    return oi;
  }

  template <class OutputIterator>
  static OutputIterator make_x_monotone(const Curve_2& cv, OutputIterator oi) {
    using namespace internal::bisector_conic;
    const std::shared_ptr<const Conic_2>& f = cv.conic();
    const Algebraic_x x0(cv.xmin()), x1(cv.xmax());
    auto vertical_at = [&](const Algebraic_x& x, const std::shared_ptr<const Conic_2>& line) {
      if (cmp(x, x0) == SMALLER || cmp(x, x1) == LARGER) return;
      const Point_2 b(x, Y_formula(cv.ymin()));
      if (cv.ymin() == cv.ymax()) *oi++ = Make_x_monotone_result(b);
      else *oi++ = Make_x_monotone_result(X_monotone_curve_2(line, b, Point_2(x, Y_formula(cv.ymax()))));
    };
    std::shared_ptr<const Conic_2> g = f; // the non-vertical part
    if (f->degree_in_y() == 0) {
      for (const auto& r : real_roots(f->y0())) vertical_at(r.first, f);
      return oi;
    }
    // (The tests read a = k[0] and b = k[1]: building y1() and y0() as polynomials only for
    // their degrees was a tenth of the allocations of a loose diagram of lines.)
    if (f->degree_in_y() == 1 && !is_zero((*f)[1])) {
      // (b x + e) y + y0(x): a vertical line x = -e/b is a component iff y0 vanishes there.
      const Rational pole(-(*f)[4], (*f)[1]);
      if (sign_at(f->y0(), pole) == ZERO) {
        const std::array<Integer, 6>& k = f->coefficients();
        vertical_at(Algebraic_x(pole), std::make_shared<const Conic_2>(std::array<Integer, 6>{
                                           {Integer(0), Integer(0), Integer(0), k[1], Integer(0), k[4]}}));
        // y0 = (b x + e)(q1 x + q0): the rest is the line y + q1 x + q0 = 0
        const Rational q1(k[0], k[1]), q0 = (Rational(k[3]) - q1 * Rational(k[4])) / Rational(k[1]);
        Integer l(1);
        mpz_lcm(l.mpz(), q1.denominator().mpz(), q0.denominator().mpz());
        g = std::make_shared<const Conic_2>(std::array<Integer, 6>{
            {Integer(0), Integer(0), Integer(0), q1.numerator() * (l / q1.denominator()), l,
             q0.numerator() * (l / q0.denominator())}});
      }
    }
    if (g->degree_in_y() == 2 && (Bisector_conic_filter::exact_only() || g->may_be_line_pair())) {
      // a pair of rational lines: each on its own
      const std::vector<std::shared_ptr<const Conic_2>> lines = rational_lines(*g);
      for (const auto& line : lines) make_x_monotone(Curve_2(line, cv.xmin(), cv.ymin(), cv.xmax(), cv.ymax()), oi);
      if (!lines.empty()) return oi;
    }
    if (g->is_line() && g->degree_in_y() == 1) // (not vertical)
      return clip_line(g, cv, oi); // the bisector of two sites with one metric
    if (cv.xmin() == cv.xmax()) return oi;
    typedef boost::container::small_vector<Algebraic_x, 6> Xs; // (no allocation, mostly)
    Xs base = {x0, x1};
    auto add_inside = [&](const std::vector<std::pair<Algebraic_x, int>>& roots, Xs& to) {
      for (const auto& r : roots)
        if (cmp(r.first, x0) == LARGER && cmp(r.first, x1) == SMALLER) to.push_back(r.first);
    };
    auto roots_of = [&](const Polynomial_1& p) {
      return is_zero(p) ? std::vector<std::pair<Algebraic_x, int>>() : real_roots(p, x0, x1);
    };
    // Intervals over the x-range first: most boxes meet no vertical tangent and only some of
    // their sides, and then these need no exact polynomial.
    const Interval xs_range(x0.interval.inf(), x1.interval.sup());
    auto certified = [](const Interval& v) { return v.inf() > 0 || v.sup() < 0; };
    const bool two = g->degree_in_y() == 2;
    const Interval disc_range = two ? g->disc_on(xs_range) : Interval(0);
    const bool disc_may_vanish = two && (Bisector_conic_filter::exact_only() || !certified(disc_range));
    std::vector<std::pair<Algebraic_x, int>> disc_roots;
    if (two) {
      if (disc_may_vanish) disc_roots = roots_of(g->disc());
      add_inside(disc_roots, base);
    } else {
      add_inside(roots_of(g->y1()), base); // the pole
    }
    Xs crossings[2];
    auto add_crossings = [&](const Rational& y, Xs& to) {
      if (!Bisector_conic_filter::exact_only() && certified(g->value_on_line(xs_range, to_ia(y)))) return;
      add_inside(roots_of(g->at_y(y)), to);
    };
    add_crossings(cv.ymin(), crossings[0]);
    if (cv.ymax() != cv.ymin()) add_crossings(cv.ymax(), crossings[1]);
    // The sign of disc at x, intervals first (the curve's own enclosures, not the
    // polynomial's).
    auto disc_sign = [&](const Algebraic_x& x) {
      if (!disc_may_vanish) return CGAL::sign(disc_range.inf());
      if (!Bisector_conic_filter::exact_only()) {
        const Interval d = g->disc(x.interval);
        if (d.inf() > 0 || d.sup() < 0) return CGAL::sign(d.inf());
      }
      return sign_at(g->disc(), x);
    };
    const Y_formula bottom(cv.ymin()), top(cv.ymax());
    boost::container::small_vector<int, 2> branches;
    if (!two) branches = {0};
    else if (disc_may_vanish && is_zero(g->disc())) branches = {1}; // a double line: one branch
    else branches = {1, -1};
    // A point where g crosses a side y = c of the box lies on the line y - c = 0 too: made as
    // a common point of both, an intersection with a box side on that line knows it as the
    // root it is (rather than comparing it exactly with the resultant's).
    std::shared_ptr<const Conic_2> levels[2];
    auto level_through = [&](const Algebraic_x& x) -> const std::shared_ptr<const Conic_2>* {
      for (int i : {0, 1})
        for (const Algebraic_x& c : crossings[i])
          if (c.shares_root(x)) {
            if (!levels[i]) {
              const Rational& y = i == 0 ? cv.ymin() : cv.ymax(); // d y - n = 0 for y = n / d
              levels[i] = std::make_shared<const Conic_2>(std::array<Integer, 6>{
                  {Integer(0), Integer(0), Integer(0), Integer(0), y.denominator(), -y.numerator()}});
            }
            return &levels[i];
          }
      return nullptr;
    };
    // Points where both branches meet are shared by their arcs.
    std::vector<std::pair<Algebraic_x, Point_2>> meeting;
    auto point_at = [&](const Algebraic_x& x, const Y_formula& y) {
      if (disc_may_vanish && disc_sign(x) == ZERO) {
        for (const auto& m : meeting)
          if (cmp(m.first, x) == EQUAL) return m.second;
        meeting.emplace_back(x, Point_2(x, y));
        return meeting.back().second;
      }
      if (const auto* line = level_through(x)) return Point_2(x, y, g, *line);
      return Point_2(x, y);
    };
    // At a crossing x of the level y = c, (x, c) is on g: on the one branch if there is one,
    // else on branch s when the other branch's interval misses c (no exact test needed).
    auto crosses = [&](int s, const Y_formula& level, const Algebraic_x& x) {
      const Y_formula y(g, s);
      if (!Bisector_conic_filter::exact_only()) {
        if (branches.size() == 1) return true;
        const Interval c = level(x.interval), other = Y_formula(g, -s)(x.interval);
        if (other.sup() < c.inf() || other.inf() > c.sup()) return true;
      }
      return cmp_y(y, level, x) == EQUAL;
    };
    for (int s : branches) {
      const Y_formula y(g, s);
      Xs xs = base;
      for (int i : {0, 1})
        for (const Algebraic_x& x : crossings[i])
          if (crosses(s, i == 0 ? bottom : top, x)) xs.push_back(x);
      std::sort(xs.begin(), xs.end(),
                [](const Algebraic_x& a, const Algebraic_x& b) { return cmp(a, b) == SMALLER; });
      xs.erase(std::unique(xs.begin(), xs.end(),
                           [](const Algebraic_x& a, const Algebraic_x& b) { return cmp(a, b) == EQUAL; }),
               xs.end());
      boost::optional<Point_2> previous; // the right end of the last arc, shared by the next
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        const Algebraic_x q = x_between(xs[i], xs[i + 1]);
        if (two && disc_sign(q) != (branches.size() == 1 ? ZERO : POSITIVE)) continue;
        if (cmp_y(y, bottom, q) == SMALLER || cmp_y(y, top, q) == LARGER) { previous = boost::none; continue; }
        const Point_2 l = previous && cmp(previous->x(), xs[i]) == EQUAL ? *previous : point_at(xs[i], y);
        const Point_2 r = point_at(xs[i + 1], y);
        *oi++ = Make_x_monotone_result(X_monotone_curve_2(y, l, r));
        previous = r;
      }
    }
    // Isolated points: double roots of a discriminant negative on both sides.
    for (const auto& r : disc_roots)
      if (r.second == 2 && is_negative(g->disc().lcoeff())) {
        const Y_formula y(g, 1);
        if (cmp_y(y, bottom, r.first) != SMALLER && cmp_y(y, top, r.first) != LARGER)
          *oi++ = Make_x_monotone_result(Point_2(r.first, y));
      }
    return oi;
  }
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
