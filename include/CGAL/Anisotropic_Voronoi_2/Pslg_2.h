// A planar straight-line graph (Section 9's input X) as Triangle's .poly format describes it.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_PSLG_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_PSLG_2_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * Vertices (exact points), segments between them, hole points and regional attributes. The
 * domain Omega is the union of the bounded regions the segments enclose, minus the regions that
 * contain a hole point (Triangle's `-p`); with `convex_hull` the convex hull of the vertices
 * is added to the segments (Triangle's `-c`).
 */
template <class K>
struct Pslg_2 {
  typedef typename K::Point_2 Point_2;
  struct Region {
    Point_2 point;          ///< any point strictly inside the region
    double attribute = 0;   ///< copied to every triangle of the region
    double max_area = -1;   ///< Triangle's area constraint; negative when absent
  };
  std::vector<Point_2> vertices;
  std::vector<int> vertex_markers;                 ///< empty or one per vertex
  std::vector<std::array<std::size_t, 2>> segments; ///< indices into vertices
  std::vector<int> segment_markers;                ///< empty or one per segment
  std::vector<Point_2> holes;
  std::vector<Region> regions;
  bool convex_hull = false;
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
