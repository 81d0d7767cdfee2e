// The output of the mesher: an indexed triangulation of Omega with its subsegments.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INDEXED_MESH_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_INDEXED_MESH_2_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * A triangle mesh by indices: exact vertex positions, counterclockwise triangles, and the mesh
 * edges that lie on input segments (with the marker of the segment they came from).
 */
template <class K>
struct Indexed_mesh_2 {
  typedef typename K::Point_2 Point_2;
  std::vector<Point_2> vertices;
  std::vector<int> vertex_markers;                   ///< empty or one per vertex (0 inside)
  std::vector<std::array<std::size_t, 3>> triangles;  ///< counterclockwise
  std::vector<double> triangle_attributes;           ///< empty or one per triangle (regions)
  std::vector<std::array<std::size_t, 2>> segments;   ///< subsegments of input segments
  std::vector<int> segment_markers;                  ///< empty or one per subsegment
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
