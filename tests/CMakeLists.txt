find_package(GTest REQUIRED)
include(GoogleTest)

add_library(orchid_test_support STATIC support/shapes.cpp support/mesh_checks.cpp support/json_text.cpp
            support/scratch_dir.cpp support/written.cpp support/documents.cpp support/fold_strip.cpp
            support/same_document.cpp)
target_include_directories(orchid_test_support PUBLIC support)
target_link_libraries(orchid_test_support PUBLIC orchid GTest::gtest)

# Unit tests mirror src/.
add_executable(orchid_tests
  base/source_file_test.cpp
  base/problems_test.cpp
  base/utf8_test.cpp
  base/quote_test.cpp
  base/cleanup_test.cpp
  base/input_file_test.cpp
  geometry/polyline_test.cpp
  geometry/segment_grid_test.cpp
  geometry/ring_crossing_test.cpp
  geometry/ring_index_test.cpp
  geometry/mesh_adjacency_test.cpp
  geometry/mesh_normals_test.cpp
  geometry/sharp_edges_test.cpp
  geometry/ring_order_test.cpp
  cgal/triangulate_test.cpp
  document/units_test.cpp
  document/component_test.cpp
  document/document_name_test.cpp
  document/json_tree_test.cpp
  document/json_in_svg_test.cpp
  document/load_source_test.cpp
  document/input_budget_test.cpp
  document/color_test.cpp
  document/field_reader_test.cpp
  document/join_outline_test.cpp
  convert/write_json_test.cpp
  convert/write_svg_test.cpp
  document/read_component_test.cpp
  document/read_operation_test.cpp
  document/read_document_test.cpp
  document/read_svg_test.cpp
  document/xml_attributes_test.cpp
  document/svg_style_test.cpp
  document/schema_test.cpp
  document/svg_path_test.cpp
  document/svg_transform_test.cpp
  document/svg_length_test.cpp
  document/svg_scanner_test.cpp
  document/svg_arc_test.cpp
  preprocess/outline_test.cpp
  preprocess/smooth_stroke_test.cpp
  preprocess/stroke_corners_test.cpp
  preprocess/stroke_roughness_test.cpp

  cutout/jittery_strokes_test.cpp
  cutout/lattice_test.cpp
  cutout/cutout_surface_test.cpp
  cutout/hinge_cut_test.cpp
  cutout/triangle_dual_test.cpp
  cutout/teddy_pruning_test.cpp
  cutout/fold_chains_test.cpp
  cutout/fold_axes_test.cpp
  cutout/fallback_axes_test.cpp
  cutout/foldable_areas_test.cpp
  cutout/fold_analysis_test.cpp
  surface/bspline_test.cpp
  surface/bspline_fit_test.cpp
  surface/petal_rows_test.cpp
  surface/petal_test.cpp
  surface/labellum_test.cpp
  surface/chordal_axis_test.cpp
  surface/ring_distance_test.cpp
  surface/column_layout_test.cpp
  surface/column_test.cpp
  sculpt/snap_test.cpp
  sculpt/fold_test.cpp
  sculpt/crease_test.cpp
  sculpt/curved_crease_test.cpp
  sculpt/part_test.cpp
  sculpt/mesh_flood_test.cpp
  sculpt/fold_stretch_test.cpp
  sculpt/fold_plan_test.cpp
  sculpt/fold_part_test.cpp
  sculpt/pose_test.cpp
  sculpt/arrange_test.cpp
  flower/part_names_test.cpp
  flower/layers_test.cpp
  flower/part_limits_test.cpp
  flower/work_budget_test.cpp
  flower/part_outline_test.cpp
  flower/new_part_test.cpp
  flower/cutout_part_test.cpp
  flower/cutout_hinges_test.cpp
  flower/column_part_test.cpp
  flower/three_stroke_part_test.cpp
  flower/profile_part_test.cpp
  flower/heading_test.cpp
  flower/flower_test.cpp
  export/gltf_writer_test.cpp
  export/pov_writer_test.cpp
  export/output_file_test.cpp
  export/gltf_reader_test.cpp
  export/gltf_uris_test.cpp
  export/analysis_writer_test.cpp
  scene/view_test.cpp
  scene/quality_test.cpp
  scene/camera_test.cpp
  imaging/image_header_test.cpp
  imaging/imaging_test.cpp
  render/png_chunks_test.cpp
  render/temp_dir_test.cpp
  render/child_process_test.cpp
  render/povray_test.cpp
  compare/mesh_compare_test.cpp
)
target_link_libraries(orchid_tests PRIVATE orchid_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
# The image module is not beside the test executable: its tests are told where it is,
# and where a module of another version (a stand-in built here) is.
add_library(orchid_test_wrong_abi_module MODULE support/wrong_abi_module.cpp)
target_include_directories(orchid_test_wrong_abi_module PRIVATE ${CMAKE_SOURCE_DIR}/src)
set_target_properties(orchid_test_wrong_abi_module PROPERTIES PREFIX "")
add_dependencies(orchid_tests orchidc-imaging orchid_test_wrong_abi_module)
target_compile_definitions(orchid_tests PRIVATE
  ORCHID_TEST_SAMPLES_DIR="${CMAKE_SOURCE_DIR}/samples"
  ORCHID_TEST_IMAGING_MODULE="$<TARGET_FILE:orchidc-imaging>"
  ORCHID_TEST_WRONG_ABI_MODULE="$<TARGET_FILE:orchid_test_wrong_abi_module>")
gtest_discover_tests(orchid_tests DISCOVERY_TIMEOUT 60)

# Whole-program tests: the real executable, the samples, the goldens, real clients.
set(ORCHIDC $<TARGET_FILE:orchidc>)
add_test(NAME cli COMMAND ${CMAKE_SOURCE_DIR}/tests/cli_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME golden COMMAND ${CMAKE_SOURCE_DIR}/tests/golden_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME gltf_validator COMMAND ${CMAKE_SOURCE_DIR}/tests/validator_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME schema_accepts_samples COMMAND ${CMAKE_SOURCE_DIR}/tests/schema_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME assimp_imports COMMAND ${CMAKE_SOURCE_DIR}/tests/assimp_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME threejs_imports COMMAND ${CMAKE_SOURCE_DIR}/tests/threejs_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME render COMMAND ${CMAKE_SOURCE_DIR}/tests/render_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME compare COMMAND ${CMAKE_SOURCE_DIR}/tests/compare_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME signals COMMAND ${CMAKE_SOURCE_DIR}/tests/signals_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME hostile_inputs COMMAND ${CMAKE_SOURCE_DIR}/tests/hostile_inputs_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME outputs COMMAND ${CMAKE_SOURCE_DIR}/tests/outputs_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME convert COMMAND ${CMAKE_SOURCE_DIR}/tests/convert_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})
add_test(NAME inkscape_opens COMMAND ${CMAKE_SOURCE_DIR}/tests/inkscape_test.sh ${ORCHIDC} ${CMAKE_SOURCE_DIR})

# Every reader has a fuzz target; here its corpus (samples, known-bad inputs, past
# crashes, goldens) is replayed on every test run, and scripts/fuzz runs it under libFuzzer.
foreach(target fuzz_document fuzz_svg fuzz_gltf fuzz_png fuzz_build fuzz_svg_path)
  add_executable(${target}_replay fuzz/${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE orchid)
  if(ORCHID_FUZZ)
    add_executable(${target} fuzz/${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE orchid)
  endif()
endforeach()
add_test(NAME fuzz_document_corpus COMMAND fuzz_document_replay ${CMAKE_SOURCE_DIR}/samples
         ${CMAKE_SOURCE_DIR}/tests/data/bad ${CMAKE_SOURCE_DIR}/tests/data/fuzz ${CMAKE_SOURCE_DIR}/tests/data/svg)
add_test(NAME fuzz_svg_corpus COMMAND fuzz_svg_replay ${CMAKE_SOURCE_DIR}/tests/data/svg)
add_test(NAME fuzz_gltf_corpus COMMAND fuzz_gltf_replay ${CMAKE_SOURCE_DIR}/golden ${CMAKE_SOURCE_DIR}/tests/data/hostile)
add_test(NAME fuzz_svg_path_corpus COMMAND fuzz_svg_path_replay ${CMAKE_SOURCE_DIR}/tests/data/fuzz/svg_path)
add_test(NAME fuzz_png_corpus COMMAND fuzz_png_replay ${CMAKE_SOURCE_DIR}/golden/renders ${CMAKE_SOURCE_DIR}/tests/data/hostile)
add_test(NAME fuzz_build_corpus COMMAND fuzz_build_replay ${CMAKE_SOURCE_DIR}/samples
         ${CMAKE_SOURCE_DIR}/tests/data/bad ${CMAKE_SOURCE_DIR}/tests/data/fuzz ${CMAKE_SOURCE_DIR}/tests/data/budgets
         ${CMAKE_SOURCE_DIR}/tests/data/svg)

# The stages' order, as the build enforces it, and the include graph as a newcomer reads it.
add_subdirectory(layering)
add_test(NAME include_graph COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/include_graph_test.py ${CMAKE_SOURCE_DIR})
