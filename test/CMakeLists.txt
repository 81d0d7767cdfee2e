# Few, deliberate translation units: each one that includes the arrangement code costs
# 20-40 s to compile on two cores.
find_package(GTest REQUIRED)
include(GoogleTest)

function(avd_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Anisotropic_Voronoi_2 avd_warnings
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    AVD_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

avd_add_test(test_geometry)
avd_add_test(test_diagram)
