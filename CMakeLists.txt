cmake_minimum_required(VERSION 3.16)
project(Anisotropic_Voronoi_2 VERSION 0.1.0 LANGUAGES CXX)

# Header-only package on CGAL's kernels (CGAL 5.5 with its Core component for CORE::BigInt).
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)

option(AVD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AVD_BUILD_EXAMPLES "Build the examples and the avd tool" ON)
option(AVD_BUILD_BENCHMARKS "Build the timed benchmark drivers" ON)
option(AVD_BUILD_DOC "Build the Doxygen manual (fails on warnings)" OFF)

add_library(Anisotropic_Voronoi_2 INTERFACE)
add_library(CGAL::Anisotropic_Voronoi_2 ALIAS Anisotropic_Voronoi_2)
target_include_directories(Anisotropic_Voronoi_2 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Anisotropic_Voronoi_2 INTERFACE CGAL::CGAL CGAL::CGAL_Core)
target_compile_features(Anisotropic_Voronoi_2 INTERFACE cxx_std_17)

# Warnings for everything built here (not exported to users).
add_library(avd_warnings INTERFACE)
target_compile_options(avd_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter
  -Wno-deprecated-declarations -Wno-maybe-uninitialized
  -Wno-use-after-free -Wno-uninitialized) # these fire inside CGAL's own templates

include(GNUInstallDirs)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Anisotropic_Voronoi_2 EXPORT Anisotropic_Voronoi_2Targets)
install(EXPORT Anisotropic_Voronoi_2Targets NAMESPACE CGAL::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Anisotropic_Voronoi_2)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_Voronoi_2Config.cmake
  "include(CMakeFindDependencyMacro)\nfind_dependency(CGAL COMPONENTS Core)\n"
  "include(\${CMAKE_CURRENT_LIST_DIR}/Anisotropic_Voronoi_2Targets.cmake)\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_Voronoi_2Config.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Anisotropic_Voronoi_2)

if(AVD_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(AVD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(AVD_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(AVD_BUILD_DOC)
  add_subdirectory(doc)
endif()
