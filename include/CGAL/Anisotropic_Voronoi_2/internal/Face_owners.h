// How the faces of a diagram's arrangement name the site that owns them: the true diagram's
// Envelope_diagram_2 stores the owner's paraboloid, the loose diagram's arrangement its index.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_FACE_OWNERS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_FACE_OWNERS_H

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/envelope_3.h>

#include <cstddef>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/// The owner of the faces outside the box (and of the box of an empty loose diagram).
constexpr std::size_t no_owner = std::size_t(-1);

/// An arrangement whose faces store the index of their owner: the plain DCEL, without the
/// envelope's lists of surfaces and flags on every vertex, halfedge and face (half the size).
template <class Traits>
using Owner_arrangement_2 = Arrangement_2<Traits, Arr_face_extended_dcel<Traits, std::size_t>>;

template <class Arrangement>
struct Face_owners;

template <class Traits, class Dcel>
struct Face_owners<Envelope_diagram_2<Traits, Dcel>> {
  /// The arrangement that observers and point location work on.
  typedef typename Envelope_diagram_2<Traits, Dcel>::Arrangement Base_arrangement;
  template <class Face_handle>
  static bool has_owner(Face_handle f) { return f->number_of_surfaces() > 0; }
  template <class Face_handle>
  static std::size_t owner(Face_handle f) { return f->surfaces_begin()->index; }
};

template <class Traits>
struct Face_owners<Owner_arrangement_2<Traits>> {
  typedef Owner_arrangement_2<Traits> Base_arrangement;
  template <class Face_handle>
  static bool has_owner(Face_handle f) { return f->data() != no_owner; }
  template <class Face_handle>
  static std::size_t owner(Face_handle f) { return f->data(); }
};

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
