/*!
\ingroup PkgAnisotropicVoronoi2Concepts
\cgalConcept

The geometry that `CGAL::Anisotropic_mesher_2` needs for Voronoi refinement (Section 9 of
Labelle and Shewchuk): a metric field, the diagram it refines, and exact predicates and
constructions for segment splitting and violator insertion. It refines
`AnisotropicVoronoiTraits_2` (orientation, wedges, angles in a metric).

\cgalRefines `AnisotropicVoronoiTraits_2`
\cgalHasModel `CGAL::Anisotropic_refinement_traits_2<MetricField, Backend>`
*/
class AnisotropicRefinementTraits_2 {
public:
  /// A kernel with an exact field number type.
  typedef unspecified_type Kernel;
  /// `CGAL::Anisotropic_metric_2<Kernel>`.
  typedef unspecified_type Metric_2;
  /// `CGAL::Anisotropic_site_2<Kernel>`.
  typedef unspecified_type Site_2;
  /// A model of `AnisotropicVoronoiBackend_2`.
  typedef unspecified_type Backend;
  /// The diagram refined: `CGAL::Loose_anisotropic_voronoi_diagram_2<Kernel, Backend>`.
  typedef unspecified_type Diagram;

  /// The metric M at p, which judges sizes and angles.
  Metric_2 size_metric(const Kernel::Point_2& p) const;
  /// The metric a site measures with in the diagram, given M at the site (M itself, or a
  /// positive multiple of it such as Section 9's (det M)^(-1/2) M).
  Metric_2 diagram_metric(const Metric_2& M) const;
  /// The metric a site at p measures with in the diagram, given M = `size_metric(p)` and the
  /// circumradius R in M that p's triangles are to have (0: no size bound): `diagram_metric(M)`,
  /// or that of a metric chosen from the field around p (the model's look-ahead intersects M
  /// with M turned as the field turns a little way along M's long axis). Any positive definite
  /// choice keeps the mesher's guarantee, since the criteria judge triangles with M.
  Metric_2 diagram_metric(const Kernel::Point_2& p, const Metric_2& M, double R) const;

  /// Intervals around a site's x, y, m11, m12, m22 (`std::array<Interval_nt<false>, 5>`):
  /// what the predicates' filters read, so that a mesher can compute them once per site.
  typedef unspecified_type Site_approximation;
  /// Functor: `Site_approximation operator()(const Site_2& s)`.
  typedef unspecified_type Approximate_site_2;
  /// Functor: `bool operator()(const Site_2& w, const Site_2& a, const Site_2& b)`, exact: is
  /// some point of the segment ab strictly closer to w than to a and b? Also
  /// `bool operator()(w, a, b, wi, ai, bi)` with the three sites' `Site_approximation`s.
  typedef unspecified_type Is_encroached_2;
  /// Functor: `Kernel::FT operator()(const Site_2& a, const Site_2& b, const Kernel::FT& ta, const Kernel::FT& tb)`,
  /// the parameter in (ta, tb), along the input segment, of the point that splits the
  /// subsegment ab (its anisotropic midpoint, rounded to a rational).
  typedef unspecified_type Construct_split_parameter_2;
  /// Functor: `boost::optional<Kernel::FT> operator()(const std::vector<const Site_2*>& cs, const Site_2& a, const Site_2& b, const Kernel::Point_2& A, const Kernel::Point_2& B, const Kernel::FT& ta, const Kernel::FT& tb, const Kernel::FT& t0)`:
  /// Section 9's split point in the cell of an encroaching site. The parameter t0 if the point
  /// A + t0 (B - A) of the subsegment ab (parameters ta, tb along AB) is strictly closer to some
  /// c in `cs` than to both a and b (checked exactly); else a rational parameter of such a
  /// point near the one nearest t0; none when it finds no such point.
  typedef unspecified_type Construct_split_parameter_in_cells_2;
  /// Functor: `Kernel::FT operator()(const Kernel::FT& t, const Kernel::FT& t_apex, double length, const Kernel::FT& ta, const Kernel::FT& tb)`,
  /// the parameter in (ta, tb) of a split point on a concentric shell around the input vertex
  /// at `t_apex` (the input segment has `length` in that vertex's metric), near `t`.
  typedef unspecified_type Construct_shell_parameter_2;
  /// Functor: `Kernel::Point_2 operator()(const std::array<Interval_nt<>, 2>& box, double scale)`,
  /// a rational point near the algebraic point in `box`, on a grid of step about `scale`/1024
  /// (`scale` > 0) or at the box's centre (`scale` = 0).
  typedef unspecified_type Round_point_2;
  /// Functor: `std::array<Interval_nt<>, 2> operator()(const std::array<Interval_nt<>, 2>& box, const Site_2& u, const Site_2& v, const Site_2& w)`:
  /// a box inside `box` (a degenerate one: a point, in the model) near the Voronoi vertex of
  /// u, v and w that `box` encloses, or `box` itself, for `Round_point_2` to round. Backends
  /// certify a vertex's box but need not make it tight.
  typedef unspecified_type Approximate_voronoi_vertex_2;

  Approximate_site_2 approximate_site_2_object() const;
  Is_encroached_2 is_encroached_2_object() const;
  Construct_split_parameter_2 construct_split_parameter_2_object() const;
  Construct_split_parameter_in_cells_2 construct_split_parameter_in_cells_2_object() const;
  Construct_shell_parameter_2 construct_shell_parameter_2_object() const;
  Round_point_2 round_point_2_object() const;
  Approximate_voronoi_vertex_2 approximate_voronoi_vertex_2_object() const;
};
