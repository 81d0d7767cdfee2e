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
avd_add_test(test_io)
avd_add_test(test_loose_diagram)
avd_add_test(test_metric_field)
avd_add_test(test_mesher)
avd_add_test(test_mesh_io)
foreach(t test_io test_metric_field test_mesh_io)
  target_compile_definitions(${t} PRIVATE AVD_IO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()

# The avd tool on the small files of test/data, through avd_cli.cmake. The expected --locate
# outputs (*.expected) are checked against exact brute force by test_io.
if(TARGET avd)
  function(avd_cli_test name rc)
    add_test(NAME avd_${name}
             COMMAND ${CMAKE_COMMAND} -DAVD=$<TARGET_FILE:avd>
                     -DWORKDIR=${CMAKE_CURRENT_SOURCE_DIR}/data -DRC=${rc} ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/avd_cli.cmake)
  endfunction()
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  avd_cli_test(locate_square 0 "-DARGS=square4.txt|--locate|square4_points.txt"
               -DSTDOUT_FILE=square4.expected "-DSTDERR_REGEX=dual triangles: +2")
  # aniso.txt's true diagram has an orphan, which the loose diagram (the default) need not
  # have: these answers are the true diagram's.
  avd_cli_test(locate_aniso 0 "-DARGS=aniso.txt|--method|envelope|--locate|aniso_points.txt"
               -DSTDOUT_FILE=aniso.expected "-DSTDERR_REGEX=orphans: +1")
  # The default backend is bisector; CGAL's algebraic segment traits give the same answers.
  avd_cli_test(locate_aniso_algebraic 0 "-DARGS=aniso.txt|--method|envelope|--backend|algebraic|--locate|aniso_points.txt"
               -DSTDOUT_FILE=aniso.expected "-DSTDERR_REGEX=backend: +algebraic")
  avd_cli_test(default_algebraic 0 "-DARGS=${PROJECT_SOURCE_DIR}/data/default_sites.txt|--backend|algebraic"
               "-DSTDOUT_REGEX=arrangement: +V=113 E=161 F=50.*Voronoi vertices: +76")
  avd_cli_test(locate_aniso_conic 0 "-DARGS=aniso.txt|--method|envelope|--backend|conic|--locate|aniso_points.txt"
               -DSTDOUT_FILE=aniso.expected "-DSTDERR_REGEX=backend: +conic")
  avd_cli_test(locate_square_loose 0 "-DARGS=square4.txt|--method|loose|--locate|square4_points.txt"
               -DSTDOUT_FILE=square4.expected "-DSTDERR_REGEX=method: +loose.*dual triangles: +2")
  avd_cli_test(svg_loose 0 "-DARGS=square4.txt|--method|loose|--svg|${out}/square4_loose.svg|--dual"
               "-DSTDOUT_REGEX=wedged: +yes.*dual triangles: +2" -DSVG=${out}/square4_loose.svg
               "-DSVG_REGEX=id=\"dual\"[^>]* d=\"M")
  # The bundled default input, both ways: the same arrangement.
  set(default_sites ${PROJECT_SOURCE_DIR}/data/default_sites.txt)
  avd_cli_test(default_envelope 0 "-DARGS=${default_sites}|--method|envelope"
               "-DSTDOUT_REGEX=method: +envelope.*arrangement: +V=113 E=161 F=50.*Voronoi vertices: +76")
  avd_cli_test(default_loose 0 "-DARGS=${default_sites}"
               "-DSTDOUT_REGEX=method: +loose.*arrangement: +V=113 E=161 F=50.*Voronoi vertices: +76")
  avd_cli_test(locate_orphan 0 "-DARGS=orphan.txt|--box|-1|-2|4|2|--locate|orphan_points.txt"
               -DSTDOUT_FILE=orphan.expected "-DSTDERR_REGEX=orphans: +1")
  avd_cli_test(svg_dual 0
               "-DARGS=square4.txt|--svg|${out}/square4.svg|--isocontours|--dual|--method|envelope"
               "-DSTDOUT_REGEX=wedged: +yes.*dual triangles: +2" -DSVG=${out}/square4.svg
               "-DSVG_REGEX=<ellipse .*id=\"dual\"")
  avd_cli_test(svg_orphan 0 "-DARGS=orphan.txt|--box|-1|-2|4|2|--svg|${out}/orphan.svg"
               -DSVG=${out}/orphan.svg "-DSVG_REGEX=id=\"orphans\"[^>]*>.<path d=\"M")
  avd_cli_test(bad_fields 1 -DARGS=bad_fields.txt
               "-DSTDERR_REGEX=^avd: bad_fields.txt:3: expected 5 fields")
  avd_cli_test(bad_number 1 -DARGS=bad_number.txt
               "-DSTDERR_REGEX=^avd: bad_number.txt:2: bad number 'nan'")
  avd_cli_test(bad_metric 1 -DARGS=bad_metric.txt
               "-DSTDERR_REGEX=^avd: bad_metric.txt:4: metric is not positive definite")
  avd_cli_test(duplicate_site 1 -DARGS=duplicate.txt
               "-DSTDERR_REGEX=^avd: duplicate.txt:5: duplicate site: .* line 2")
  avd_cli_test(no_sites 1 -DARGS=empty.txt "-DSTDERR_REGEX=^avd: empty.txt: no sites")
  avd_cli_test(missing_file 1 -DARGS=no_such_file.txt
               "-DSTDERR_REGEX=^avd: no_such_file.txt: cannot open")
  avd_cli_test(site_outside_box 1 "-DARGS=square4.txt|--box|0|0|1|1"
               "-DSTDERR_REGEX=^avd: square4.txt:4: site lies outside the box")
  avd_cli_test(bad_point 1 "-DARGS=square4.txt|--locate|bad_points.txt"
               "-DSTDERR_REGEX=^avd: bad_points.txt:3: bad number 'x'")
  avd_cli_test(point_outside_box 1 "-DARGS=orphan.txt|--locate|outside_points.txt"
               "-DSTDERR_REGEX=^avd: outside_points.txt:2: point lies outside the box")
  avd_cli_test(unwritable_svg 1 "-DARGS=square4.txt|--svg|${out}/no_such_dir/x.svg"
               "-DSTDERR_REGEX=^avd: .*x.svg.tmp: cannot open for writing")
  avd_cli_test(unknown_option 2 "-DARGS=square4.txt|--frobnicate"
               "-DSTDERR_REGEX=^avd: unknown option '--frobnicate'")
  avd_cli_test(unknown_method 2 "-DARGS=square4.txt|--method|voronoi"
               "-DSTDERR_REGEX=^avd: unknown method 'voronoi'")
  avd_cli_test(unknown_backend 2 "-DARGS=square4.txt|--backend|exotic"
               "-DSTDERR_REGEX=^avd: unknown backend 'exotic'")
  avd_cli_test(bad_box 2 "-DARGS=square4.txt|--box|0|0|1|1e"
               "-DSTDERR_REGEX=^avd: --box: bad number '1e'")
  avd_cli_test(empty_box 2 "-DARGS=square4.txt|--box|0|0|0|1" "-DSTDERR_REGEX=^avd: --box: empty")
  avd_cli_test(missing_value 2 "-DARGS=square4.txt|--svg" "-DSTDERR_REGEX=^avd: --svg needs a value")
  avd_cli_test(no_arguments 2 -DARGS= "-DSTDERR_REGEX=^avd: no site file given")
  avd_cli_test(isocontours_without_svg 2 "-DARGS=square4.txt|--isocontours"
               "-DSTDERR_REGEX=^avd: --isocontours needs --svg")
endif()
avd_add_test(test_conic_backend)
avd_add_test(test_bisector_conic_traits)

# The avmesh tool on bundled domains (data/poly) and small files of test/data.
if(TARGET avmesh)
  function(avmesh_cli_test name rc)
    add_test(NAME avmesh_${name}
             COMMAND ${CMAKE_COMMAND} -DAVD=$<TARGET_FILE:avmesh>
                     -DWORKDIR=${CMAKE_CURRENT_SOURCE_DIR}/data -DRC=${rc} ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/avd_cli.cmake)
  endfunction()
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  set(poly ${PROJECT_SOURCE_DIR}/data/poly)
  avmesh_cli_test(square 0
    "-DARGS=${poly}/unit_square.poly|--max-radius|0.2|--output|${out}/square|--format|node,vtu,msh,svg"
    "-DSTDOUT_REGEX=triangles: +[0-9]+.*min angle \\(metric\\): +(2[0-9]|[3-9][0-9])[.0-9]* degrees.*complete: +yes"
    -DSVG=${out}/square.svg "-DSVG_REGEX=<polygon")
  avmesh_cli_test(rotated 0
    "-DARGS=${poly}/unit_square.poly|--metric|const:0.3,0.1,30|--max-radius|0.58|--output|${out}/rotated|--format|svg|--svg-diagram"
    "-DSTDOUT_REGEX=complete: +yes" -DSVG=${out}/rotated.svg "-DSVG_REGEX=<path")
  avmesh_cli_test(small_angle 0 "-DARGS=thin.poly|--output|${out}/thin|--format|node"
    "-DSTDERR_REGEX=warning: thin.poly: input angle of 11.3[0-9]* degrees in the metric at vertex 1 "
    "-DSTDOUT_REGEX=forced by input: +[1-9][0-9]* triangles.*complete: +yes")
  avmesh_cli_test(budget 0 "-DARGS=${poly}/unit_square.poly|--max-radius|0.01|--max-sites|50|--output|${out}/budget"
    "-DSTDOUT_REGEX=sites: +50 .*complete: +no \\(--max-sites" "-DSTDERR_REGEX=stopped at --max-sites 50")
  avmesh_cli_test(background_mesh 0
    "-DARGS=${poly}/unit_square.poly|--metric|file:background/square|--output|${out}/bg|--format|vtu"
    "-DSTDOUT_REGEX=metric: +background/square.*complete: +yes")
  # Without --output, foo.poly gives foo.1.* (as Triangle does), never foo.poly over the input.
  configure_file(${poly}/unit_square.poly ${out}/default_output.poly COPYONLY)
  avmesh_cli_test(default_output 0 "-DARGS=${out}/default_output.poly|--format|node,svg"
    "-DSTDOUT_REGEX=complete: +yes" -DSVG=${out}/default_output.1.svg "-DSVG_REGEX=<polygon")
  avmesh_cli_test(convex_hull 0 "-DARGS=${poly}/box.poly|--convex-hull|--output|${out}/box|--format|node"
    "-DSTDOUT_REGEX=input: .*8 vertices, 5 segments, 1 holes.*complete: +yes")
  # Without it the box's one side encloses nothing: an empty mesh, said so.
  avmesh_cli_test(empty_domain 0 "-DARGS=${poly}/box.poly|--output|${out}/box_empty|--format|node"
    "-DSTDOUT_REGEX=triangles: +0[^0-9]+min angle \\(metric\\): none"
    "-DSTDERR_REGEX=warning: .*box.poly: the mesh is empty")
  # Both backends build the same mesh (an independent cross-check of the two traits classes).
  foreach(backend algebraic bisector)
    avmesh_cli_test(face_${backend} 0
      "-DARGS=${poly}/face.poly|--metric|const:0.3,0.1,30|--backend|${backend}|--output|${out}/face_${backend}|--format|node"
      "-DSTDOUT_REGEX=backend: +${backend}.*sites: +104 .*triangles: +124.*complete: +yes")
  endforeach()
  avmesh_cli_test(missing_file 1 -DARGS=no_such.poly "-DSTDERR_REGEX=^avmesh: no_such.poly: cannot open")
  avmesh_cli_test(bad_number 1 -DARGS=poly_bad/number.poly
    "-DSTDERR_REGEX=^avmesh: poly_bad/number.poly:3: bad number 'nan'")
  avmesh_cli_test(t_junction 1 -DARGS=${poly}/drawing_ewco.poly "-DSTDERR_REGEX=^avmesh: .*drawing_ewco.poly: vertex 2 ")
  avmesh_cli_test(metric_not_spd 1 "-DARGS=${poly}/unit_square.poly|--metric|polar1"
    "-DSTDERR_REGEX=^avmesh: .*unit_square.poly: metric field 'polar1' at \\(0, 0\\)")
  avmesh_cli_test(unknown_metric 2 "-DARGS=thin.poly|--metric|bogus" "-DSTDERR_REGEX=^avmesh: metric 'bogus'")
  avmesh_cli_test(unreachable_angle 2 "-DARGS=thin.poly|--min-angle|25" "-DSTDERR_REGEX=^avmesh: angle bound 25.* unreachable")
  avmesh_cli_test(unknown_option 2 "-DARGS=thin.poly|--quality" "-DSTDERR_REGEX=^avmesh: unknown option '--quality'")
  avmesh_cli_test(unknown_format 2 "-DARGS=thin.poly|--format|stl" "-DSTDERR_REGEX=^avmesh: --format: unknown format 'stl'")
endif()
