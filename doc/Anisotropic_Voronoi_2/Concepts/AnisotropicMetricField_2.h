/*!
\ingroup PkgAnisotropicVoronoi2Concepts
\cgalConcept

The concept `AnisotropicMetricField_2` describes a metric tensor field: a function that gives
every point \f$ p \f$ of the domain a symmetric positive definite metric \f$ M(p) \f$, the metric
an anisotropic mesh generator asks for when it inserts a vertex at \f$ p \f$ (Labelle and
Shewchuk, Sections 2 and 9). A mesh conforms to the field when its edges have length about 1 as
measured by the metric, \f$ \sqrt{v^T M(p) v} \f$.

The metric returned is exact (entries of the kernel's field type `FT`), so that every predicate
evaluated on it is exact. A field must be a function: the same point always gives the same
metric. Where a model computes in double, as `CGAL::Function_metric_field_2<K>` does, it
evaluates at the double nearest the point and converts the result exactly to `FT`.

A model throws `CGAL::Anisotropic_Voronoi_2::Error`, or a class derived from it, for a point
where the field is not defined; the message names the field and the point.
`CGAL::Anisotropic_Voronoi_2::Invalid_metric_error` reports a result that is not finite or not
positive definite.

\cgalHasModel `CGAL::Constant_metric_field_2<K>`
\cgalHasModel `CGAL::Function_metric_field_2<K>`
\cgalHasModel `CGAL::Determinant_normalized_metric_field_2<Field>`
\cgalHasModel `CGAL::Any_metric_field_2<K>`
\cgalHasModel `CGAL::Anisotropic_Voronoi_2::Background_mesh_metric_field_2<K>`

\sa `CGAL::Anisotropic_metric_2<K>`
\sa `CGAL::Anisotropic_Voronoi_2::make_metric_field()`
*/
class AnisotropicMetricField_2 {
public:

/// \name Types
/// @{

/*!
A model of the %CGAL concept `Kernel` whose field number type `FT` is exact
(for instance `CGAL::Simple_cartesian<CGAL::Gmpq>`).
*/
typedef unspecified_type Kernel;

/*!
The metric type, `CGAL::Anisotropic_metric_2<Kernel>`.
*/
typedef unspecified_type Metric_2;

/// @}

/// \name Operations
/// @{

/*!
Returns the metric \f$ M(p) \f$ at the point `p` of type `Kernel::Point_2`. Throws
`CGAL::Anisotropic_Voronoi_2::Error` if the field is not defined at `p`.
*/
Metric_2 operator()(const Kernel::Point_2& p) const;

/*!
Returns the name of the field, used in error messages.
*/
std::string name() const;

/// @}

}; /* end AnisotropicMetricField_2 */
