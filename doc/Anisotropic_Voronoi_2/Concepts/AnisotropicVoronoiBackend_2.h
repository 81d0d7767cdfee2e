/*!
\ingroup PkgAnisotropicVoronoi2Concepts
\cgalConcept

The concept `AnisotropicVoronoiBackend_2` describes how the diagram is represented exactly:
which arrangement traits class carries the Voronoi arcs (pieces of bisector conics,
Proposition 2) and the box sides, and the few exact operations on its points and curves that
the envelope traits `CGAL::Anisotropic_Voronoi_2::Env_paraboloid_traits_3` and the diagram
`CGAL::Anisotropic_voronoi_diagram_2` need beyond the arrangement traits: building exact
points from rationals, clipping a conic to a box, the sign of a polynomial at an exact
point, a point inside a curve and the wedge test of an arc.

A conic is given by its rational coefficients `Conic_coefficients`
\f$ (a, b, c, d, e, f) \f$, that is the polynomial
\f$ a x^2 + b xy + c y^2 + d x + e y + f \f$; a line by `std::array<FT, 3>`
\f$ (a, b, c) \f$, that is \f$ a x + b y + c \f$. All the operations below are exact; only
`to_double()` rounds.

A model is default constructible and copyable; the diagram keeps one copy.

\cgalHasModel `CGAL::Anisotropic_Voronoi_2::Bisector_conic_backend<K>` (the default)
\cgalHasModel `CGAL::Anisotropic_Voronoi_2::Algebraic_segment_backend<K>`
\cgalHasModel `CGAL::Anisotropic_Voronoi_2::Conic_backend<K>`

\sa `AnisotropicVoronoiTraits_2`
\sa \ref avd_backends "Backends" in the user manual
*/
class AnisotropicVoronoiBackend_2 {
public:

/// \name Types
/// @{

/*!
The arrangement traits: a model of the %CGAL concept `ArrangementXMonotoneTraits_2`
whose curves can represent pieces of conics and axis-parallel segments with exact algebraic
endpoints, and which `CGAL::lower_envelope_3()` and
`CGAL::Arr_trapezoid_ric_point_location` accept.
`CGAL::Anisotropic_Voronoi_2::Env_paraboloid_traits_3` derives from it.
*/
typedef unspecified_type Arr_traits;

/*!
`Arr_traits::Point_2`, an exact point (with algebraic coordinates).
*/
typedef unspecified_type Point_2;

/*!
`Arr_traits::X_monotone_curve_2`.
*/
typedef unspecified_type X_monotone_curve_2;

/*!
`Arr_traits::Curve_2`.
*/
typedef unspecified_type Curve_2;

/*!
`K::FT`, the exact field number type of the kernel `K` the sites use.
*/
typedef unspecified_type FT;

/*!
`K::Iso_rectangle_2`, the box the diagram is restricted to.
*/
typedef unspecified_type Box_2;

/*!
`std::array<FT, 6>`: the coefficients of \f$ a x^2 + b xy + c y^2 + d x + e y + f \f$.
*/
typedef unspecified_type Conic_coefficients;

/*!
`std::array<CGAL::Gmpz, 6>`: the same with integer coefficients. Differences of paraboloids
kept over a common denominator come as integers: the loose diagram hands its bisectors over
in this form, which saves the rational arithmetic of `Conic_coefficients`.
*/
typedef unspecified_type Integer_coefficients;

/*!
`boost::variant<X_monotone_curve_2, Point_2>`: one piece of a clipped conic, an
\f$ x \f$-monotone curve or an isolated point.
*/
typedef unspecified_type Curve_or_point;

/// @}

/// \name Operations
/// @{

/*!
A short name of the backend, as the `avd` tool accepts it after `--backend`
(`"bisector"`, `"algebraic"`, `"conic"`).
*/
static const char* name();

/*!
Whether every operation of the backend and of its arrangement traits is correct in any
rounding mode (interval code setting the mode it needs, exact arithmetic that does not depend
on it). A loose insertion and a wedge report then run under one upward-rounding scope, so
that the filters inside need not switch the mode; otherwise each filter switches it itself.
*/
static constexpr bool any_rounding_mode;

/*!
The arrangement traits object the backend uses.
*/
const Arr_traits& arr_traits() const;

/*!
The exact point \f$ (x, y) \f$.
*/
Point_2 point(const FT& x, const FT& y) const;

/*!
An approximation of `p` in double, for drawing and reporting only.
*/
std::pair<double, double> to_double(const Point_2& p) const;

/*!
Intervals certified to contain the coordinates of `p`. The loose diagram filters with them
(which faces a new site can reach), so they must enclose the exact values; tightness affects
speed, and the mesher's choice of sites, since it rounds a Voronoi vertex from the centre of
its box (the bisector backend gives a coordinate that is a double as that point).
*/
std::array<Interval_nt<>, 2> to_interval(const Point_2& p) const;

/*!
The same, tight (the models: to a relative \f$ 2^{-40} \f$ or better), for a point that is
to be rounded to a site, such as a Voronoi vertex the mesher inserts: a box that is
certified but wide on a steep arc has its centre in another site's cell. May cost more than
`to_interval()`.
*/
std::array<Interval_nt<>, 2> tight_interval(const Point_2& p) const;

/*!
The four sides of `b` as \f$ x \f$-monotone curves, each with the side of it where the box
lies: `ON_POSITIVE_SIDE` if the box is above a horizontal side or to the left of a vertical
one, `ON_NEGATIVE_SIDE` otherwise (the convention of `Construct_projected_boundary_2` in
the %CGAL concept `EnvelopeTraits_3`).
*/
std::vector<std::pair<X_monotone_curve_2, Oriented_side>> box_sides(const Box_2& b) const;

/*!
Writes the zero set of the conic `c` inside the closed box `b` to `out` (value type
`Curve_or_point`): bounded \f$ x \f$-monotone curves, cut at the box sides, and isolated
points. Pieces that lie on a side of the box are left out, since the side is already an edge
of the diagram. Returns the past-the-end iterator. A model may throw
`CGAL::Anisotropic_Voronoi_2::Backend_error` for a conic it cannot represent.
*/
template <class OutputIterator>
OutputIterator clip_to_box(const Conic_coefficients& c, const Box_2& b, OutputIterator out) const;

/*!
The same as `clip_to_box()` for the conic with integer coefficients `z`.
*/
template <class OutputIterator>
OutputIterator clip_integer_conic_to_box(const Integer_coefficients& z, const Box_2& b,
                                         OutputIterator out) const;

/*!
The exact sign of the polynomial `c` at the point `p`. This is the one predicate the
envelope computation reduces to: which of two paraboloids
\f$ z_v(p) = (p-v)^T M_v (p-v) \f$ is lower at `p` is the sign of their bisector polynomial
there (Section 3).
*/
Sign sign_at(const Conic_coefficients& c, const Point_2& p) const;

/*!
The same as `sign_at()` for the conic with integer coefficients `z`.
*/
Sign sign_of_integer_conic_at(const Integer_coefficients& z, const Point_2& p) const;

/*!
A point in the relative interior of the bounded \f$ x \f$-monotone curve `cv`.
*/
Point_2 interior_point(const X_monotone_curve_2& cv) const;

/*!
Whether `cv` is a vertical segment.
*/
bool is_vertical(const X_monotone_curve_2& cv) const;

/*!
Whether the line \f$ l_0 x + l_1 y + l_2 = 0 \f$, with `l = line()` (a
`const std::array<FT, 3>&`), meets the relative interior of `cv` (a tangency counts). `approx`
holds intervals enclosing the coefficients of a positive multiple of `l` (the same line with
the same sides): a model may decide from them alone, and should then not call `line()`, which
makes the exact coefficients. `conic()` returns the `Conic_coefficients` of the conic that
`cv` lies on (computing them costs rational arithmetic: call it only if needed); a model may
use it to find the candidate meeting points as the roots of the conic restricted to the line.
With `sign_at()` at `interior_point()`, this decides whether a whole Voronoi arc is wedged
(Definition 3): the arc lies in the open wedge iff one interior point does and neither line
bounding the wedge meets its interior.
*/
template <class LineFunction, class ConicFunction>
bool line_meets_interior(const std::array<Interval_nt<>, 3>& approx, const LineFunction& line,
                         const X_monotone_curve_2& cv, const ConicFunction& conic) const;

/// @}

}; /* end AnisotropicVoronoiBackend_2 */
