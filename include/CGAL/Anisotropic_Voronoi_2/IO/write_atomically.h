// Writing an output file so that a failure never leaves a partial file behind.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_ATOMICALLY_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_WRITE_ATOMICALLY_H

#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <locale>
#include <string>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace IO {
namespace internal {

/*
 * Calls writer(os) on a stream (classic locale) to `file.tmp` and renames that to `file` at the
 * end, so an existing `file` survives a failure; the temporary file is removed on any error.
 * Throws Error when the file cannot be written, and rethrows what `writer` throws.
 */
template <class Writer>
void write_atomically(const std::string& file, Writer writer) {
  const std::string tmp = file + ".tmp";
  try {
    std::ofstream os(tmp);
    if (!os) throw Error(tmp + ": cannot open for writing (" + std::strerror(errno) + ")");
    os.imbue(std::locale::classic());
    writer(os);
    os.close();
    if (!os) throw Error(tmp + ": write error");
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      throw Error(file + ": cannot rename " + tmp + " (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

} // namespace internal
} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
