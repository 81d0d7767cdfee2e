# Timed benchmark drivers (build with -DCMAKE_BUILD_TYPE=Release; never part of the tests).
foreach(driver bench_diagram bench_local_arrangement bench_mesher measure_mesh)
  add_executable(${driver} ${driver}.cpp)
  target_link_libraries(${driver} PRIVATE CGAL::Anisotropic_Voronoi_2 avd_warnings)
endforeach()
