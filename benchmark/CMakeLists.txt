# Timed benchmark drivers (build with -DCMAKE_BUILD_TYPE=Release; never part of the tests).
add_executable(bench_diagram bench_diagram.cpp)
target_link_libraries(bench_diagram PRIVATE CGAL::Anisotropic_Voronoi_2 avd_warnings)
