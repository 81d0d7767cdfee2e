/*!
\ingroup PkgAnisotropicVoronoi2Concepts
\cgalConcept

The concept `AnisotropicVoronoiTraits_2` lists the exact geometric predicates and
constructions on <em>sites</em>, that is points with a metric tensor (Labelle and Shewchuk,
Sections 2, 3, 5, 6 and 10), that the package uses: the comparison of anisotropic distances,
the bisector conic of two sites (Proposition 2), the wedge of two sites (Definition 2), the
smallest angle of a triangle as seen by a metric (Section 6, Theorem 11), the relative
distortion test \f$ \tau(p,q) \le \gamma \f$ (Section 2) and the input-angle condition of
Theorem 11.

Every predicate is decided exactly: its answer is the sign of a polynomial in the input
rationals (coordinates and metric entries). No square root is taken; where a bound is an
irrational function of an angle or of \f$ \gamma \f$, the caller passes its square
(\f$ \sin^2\theta \f$, \f$ \gamma^2 \f$) as a rational.

Notation: a site \f$ v \f$ has the point \f$ v \f$ and the symmetric positive definite metric
\f$ M_v \f$; it measures \f$ d_v(p)^2 = (p-v)^T M_v (p-v) \f$.

\cgalHasModel `CGAL::Anisotropic_voronoi_traits_2<K>`

\sa `CGAL::Anisotropic_metric_2<K>`
\sa `CGAL::Anisotropic_site_2<K>`
*/
class AnisotropicVoronoiTraits_2 {
public:

/// \name Types
/// @{

/*!
A model of the %CGAL concept `Kernel` whose field number type `FT` is exact
(for instance `CGAL::Simple_cartesian<CGAL::Gmpq>`).
*/
typedef unspecified_type Kernel;

/*!
The exact field number type, `Kernel::FT`.
*/
typedef unspecified_type FT;

/*!
`Kernel::Point_2`.
*/
typedef unspecified_type Point_2;

/*!
`Kernel::Vector_2`.
*/
typedef unspecified_type Vector_2;

/*!
A symmetric positive definite \f$ 2\times 2 \f$ metric tensor with entries of type `FT`,
such as `CGAL::Anisotropic_metric_2<Kernel>`. It provides `m11()`, `m12()`, `m22()`,
`determinant()`, `inner_product(u, v)` \f$ = u^T M v \f$ and `squared_length(u)`.
*/
typedef unspecified_type Metric_2;

/*!
A site: a public member `point` of type `Point_2`, a public member `metric` of type
`Metric_2`, and `squared_distance(q)` \f$ = d_v(q)^2 \f$, such as
`CGAL::Anisotropic_site_2<Kernel>`.
*/
typedef unspecified_type Site_2;

/*!
The coefficients \f$ (a, b, c, d, e, f) \f$ of the quadratic polynomial
\f$ a x^2 + b xy + c y^2 + d x + e y + f \f$, as a `std::array<FT, 6>`.
*/
typedef unspecified_type Conic_coefficients;

/// @}

/// \name Functor Types
/// @{

/*!
A function object with the operator
`Comparison_result operator()(const Site_2& u, const Site_2& v, const Point_2& p)`,
which returns the sign of \f$ d_u(p)^2 - d_v(p)^2 \f$: `SMALLER` if \f$ u \f$ is closer to
\f$ p \f$ (each site measuring with its own metric), `EQUAL` if \f$ p \f$ is on their bisector,
`LARGER` otherwise (Definition 1).
*/
typedef unspecified_type Compare_anisotropic_distance_2;

/*!
A function object with the operator
`Conic_coefficients operator()(const Site_2& w)`,
which returns the polynomial \f$ d_w(p)^2 = (p-w)^T M_w (p-w) \f$ of \f$ p \f$, whose graph is
the paraboloid of \f$ w \f$ (Section 3).
*/
typedef unspecified_type Construct_squared_distance_coefficients_2;

/*!
A function object with the operators
`Conic_coefficients operator()(const Site_2& u, const Site_2& v)`,
which returns the bisector polynomial \f$ d_u(p)^2 - d_v(p)^2 \f$, negative where \f$ u \f$ is
closer, and `Conic_coefficients operator()(const Conic_coefficients& du, const Conic_coefficients& dv)`,
the same from the two sites' squared-distance polynomials (so that a caller which builds many
bisectors of a site computes its polynomial once). Its zero set is a conic, or a line when
\f$ M_u = M_v \f$ (Proposition 2).
*/
typedef unspecified_type Construct_bisector_coefficients_2;

/*!
A function object with the operator
`std::array<std::array<FT, 3>, 2> operator()(const Site_2& v, const Site_2& w)`,
which returns the two linear forms \f$ (a, b, c) \f$, meaning \f$ a x + b y + c \f$, whose
positivity defines \f$ \mathrm{wedge}(v,w) \f$ (Definition 2): positive multiples of
\f$ (q-v)^T M_v (w-v) \f$ and \f$ (q-w)^T M_w (v-w) \f$.
*/
typedef unspecified_type Construct_wedge_lines_2;

/*!
A function object with the operator
`bool operator()(const Site_2& v, const Site_2& w, const Point_2& q)`,
which returns whether \f$ q \f$ lies in the open wedge \f$ \mathrm{wedge}(v,w) \f$, that is
whether both linear forms of `Construct_wedge_lines_2` are positive at \f$ q \f$ (Definition 2).
*/
typedef unspecified_type Has_on_wedge_2;

/*!
A function object with the operator
`Orientation operator()(const Point_2& a, const Point_2& b, const Point_2& c)`,
the orientation of three points. It does not depend on any metric, since a deformation
tensor has a positive determinant (Section 2, Equation (1)).
*/
typedef unspecified_type Orientation_2;

/*!
A function object with the operator
`bool operator()(const Metric_2& M, const Point_2& a, const Point_2& b, const Point_2& c, const FT& squared_sine_bound)`,
which returns whether the triangle \f$ abc \f$, with angles measured by \f$ M \f$ (Section 2),
has an angle smaller than \f$ \theta \f$, where `squared_sine_bound` is
\f$ \sin^2\theta \f$ and \f$ \theta \le 90^\circ \f$. A degenerate triangle always has one.
This is the quality test of Sections 6 and 9 (a triangle is poorly shaped if it has an angle
less than \f$ \theta_{bound} \f$ as measured by some point of the triangle).
*/
typedef unspecified_type Has_angle_below_2;

/*!
A function object with the operator
`bool operator()(const Metric_2& Mp, const Metric_2& Mq, const FT& gamma_squared)`,
which returns whether the relative distortion \f$ \tau(p,q) \f$ of Section 2 is at most
\f$ \gamma \f$, where `gamma_squared` is \f$ \gamma^2 \f$. Equivalently, both
\f$ \gamma^2 M_p - M_q \f$ and \f$ \gamma^2 M_q - M_p \f$ are positive semidefinite.
*/
typedef unspecified_type Relative_distortion_at_most_2;

/*!
A function object with the operator
`bool operator()(const Metric_2& M, const Point_2& o, const Point_2& a, const Point_2& b, const FT& gamma_squared)`,
which returns whether the angle \f$ \angle aob \f$ measured by \f$ M \f$ is at least
\f$ 2 \arcsin(\gamma^2/2) \f$, the input-angle condition of Theorem 11 for two segments
\f$ oa \f$ and \f$ ob \f$ that meet at \f$ o \f$ (with \f$ M = M_o \f$).
*/
typedef unspecified_type Satisfies_input_angle_condition_2;

/// @}

/// \name Operations
/// @{

/// Returns a `Compare_anisotropic_distance_2` function object.
Compare_anisotropic_distance_2 compare_anisotropic_distance_2_object() const;

/// Returns a `Construct_squared_distance_coefficients_2` function object.
Construct_squared_distance_coefficients_2 construct_squared_distance_coefficients_2_object() const;

/// Returns a `Construct_bisector_coefficients_2` function object.
Construct_bisector_coefficients_2 construct_bisector_coefficients_2_object() const;

/// Returns a `Construct_wedge_lines_2` function object.
Construct_wedge_lines_2 construct_wedge_lines_2_object() const;

/// Returns a `Has_on_wedge_2` function object.
Has_on_wedge_2 has_on_wedge_2_object() const;

/// Returns a `Orientation_2` function object.
Orientation_2 orientation_2_object() const;

/// Returns a `Has_angle_below_2` function object.
Has_angle_below_2 has_angle_below_2_object() const;

/// Returns a `Relative_distortion_at_most_2` function object.
Relative_distortion_at_most_2 relative_distortion_at_most_2_object() const;

/// Returns a `Satisfies_input_angle_condition_2` function object.
Satisfies_input_angle_condition_2 satisfies_input_angle_condition_2_object() const;

/// @}

}; /* end AnisotropicVoronoiTraits_2 */
