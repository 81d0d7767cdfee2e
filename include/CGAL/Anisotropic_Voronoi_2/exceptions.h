// Typed errors of the Anisotropic_Voronoi_2 package. Every message names the offending item.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_EXCEPTIONS_H
#define CGAL_ANISOTROPIC_VORONOI_2_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

/// Base of every error the package throws.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A metric tensor that is not finite, not symmetric or not positive definite.
struct Invalid_metric_error : Error {
  using Error::Error;
};

/// Two sites at the same point (their paraboloids would be tangent or equal).
struct Duplicate_site_error : Error {
  using Error::Error;
};

/// A site outside the bounding box, an empty box, or a non-finite coordinate.
struct Invalid_site_error : Error {
  using Error::Error;
};

/// A malformed input file; the message starts with "file:line: ".
struct Parse_error : Error {
  Parse_error(const std::string& file, std::size_t line, const std::string& what)
    : Error(file + ":" + std::to_string(line) + ": " + what), file_(file), line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
private:
  std::string file_;
  std::size_t line_;
};

/// A planar straight-line graph that cannot be meshed: crossing or duplicate segments, a
/// vertex inside a segment, a segment of length zero, duplicate vertices.
struct Invalid_pslg_error : Error {
  using Error::Error;
};

/// A backend (arrangement traits) that cannot handle the input it was given.
struct Backend_error : Error {
  using Error::Error;
};

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
