# Doxygen manual: the user manual, the package description and the concepts under
# doc/Anisotropic_Voronoi_2, and the reference pages from the doc comments of include/CGAL.
# Plain Doxygen (Debian 12 ships 1.9.4). WARN_AS_ERROR=YES in Doxyfile.in: any warning
# (a broken \ref, an unknown command, a missing example or figure) fails the `doc` target,
# and with it the test command, which configures with -DAVD_BUILD_DOC=ON.
find_package(Doxygen REQUIRED)

set(AVD_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Anisotropic_Voronoi_2")
set(AVD_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

# Always out of date (a custom target): Doxygen takes a few seconds and a glob of the inputs
# would miss files added later.
add_custom_target(doc ALL
  COMMAND "${DOXYGEN_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Doxygen: HTML manual in ${CMAKE_CURRENT_BINARY_DIR}/html (warnings are errors)"
  VERBATIM)
