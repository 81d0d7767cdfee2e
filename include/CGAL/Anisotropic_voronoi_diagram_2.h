// The exact (true) anisotropic Voronoi diagram of Sections 3-5, restricted to a box.
#ifndef CGAL_ANISOTROPIC_VORONOI_DIAGRAM_2_H
#define CGAL_ANISOTROPIC_VORONOI_DIAGRAM_2_H

#include <CGAL/Anisotropic_Voronoi_2/Bisector_conic_backend.h>
#include <CGAL/Anisotropic_Voronoi_2/Voronoi_diagram_base_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/cell_bounds.h>

#include <boost/optional.hpp>

#include <map>
#include <vector>

namespace CGAL {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The anisotropic Voronoi diagram of a set of sites (points with metrics), restricted to an
 * axis-parallel box, computed as the lower envelope of the paraboloids
 * z_v(p) = (p-v)^T M_v (p-v) with `CGAL::lower_envelope_3` and stored as the resulting
 * `CGAL::Envelope_diagram_2`: an `Arrangement_2` of exact curves whose faces know the sites
 * that own them. The queries are those of `Anisotropic_Voronoi_2::Voronoi_diagram_base_2`.
 *
 * `Backend` (a model of `AnisotropicVoronoiBackend_2`) chooses the arrangement traits:
 * `Anisotropic_Voronoi_2::Bisector_conic_backend` (the default, on our own traits),
 * `Anisotropic_Voronoi_2::Algebraic_segment_backend` or `Anisotropic_Voronoi_2::Conic_backend`
 * (on CGAL's traits; include their headers).
 */
template <class K = Simple_cartesian<Gmpq>,
          class Backend = Anisotropic_Voronoi_2::Bisector_conic_backend<K>>
class Anisotropic_voronoi_diagram_2
  : public Anisotropic_Voronoi_2::Voronoi_diagram_base_2<K, Backend> {
  typedef Anisotropic_Voronoi_2::Voronoi_diagram_base_2<K, Backend> Base;

public:
  typedef typename Base::Site_2 Site_2;
  typedef typename Base::Box_2 Box_2;
  typedef typename Base::Point_2 Point_2;

  /*!
   * Computes the diagram of [first, last) (value type Site_2) in `box`, or in the bounding box
   * of the sites enlarged by a quarter of its size on each side when no box is given.
   * Throws Anisotropic_Voronoi_2::Duplicate_site_error for two sites at one point and
   * Anisotropic_Voronoi_2::Invalid_site_error for a site outside the box or an empty input.
   */
  template <class InputIterator>
  Anisotropic_voronoi_diagram_2(InputIterator first, InputIterator last,
                                const boost::optional<Box_2>& box = boost::none)
    : Anisotropic_voronoi_diagram_2(std::vector<Site_2>(first, last), box) {}

private:
  Anisotropic_voronoi_diagram_2(std::vector<Site_2> sites, const boost::optional<Box_2>& box)
    : Base(box_of(sites, box)) {
    std::map<Point_2, std::size_t> taken;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      this->check_in_box(sites[i], i);
      const auto ins = taken.emplace(sites[i].point, i);
      if (!ins.second) this->throw_duplicate(ins.first->second, i);
    }
    this->sites_ = std::move(sites);
    const Anisotropic_Voronoi_2::internal::Cell_bounds<K> bounds(this->sites_, this->box_);
    std::vector<Anisotropic_Voronoi_2::Paraboloid_3<K>> surfaces;
    for (std::size_t i = 0; i < this->sites_.size(); ++i)
      surfaces.push_back({i, this->sites_[i], bounds.rectangles()[i]});
    lower_envelope_3(surfaces.begin(), surfaces.end(), *this->arr_);
    this->attach_point_location();
  }

  static Box_2 box_of(const std::vector<Site_2>& sites, const boost::optional<Box_2>& box) {
    if (sites.empty()) throw Anisotropic_Voronoi_2::Invalid_site_error("no sites");
    return box ? *box : Base::default_box(sites);
  }
};

} // namespace CGAL

#endif
