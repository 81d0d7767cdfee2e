# Examples and the avd tool.
foreach(example avd avmesh exact_diagram)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Anisotropic_Voronoi_2 avd_warnings)
endforeach()
