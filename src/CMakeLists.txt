# The pipeline of DESIGN.md section 1, one static library per stage, each linked to the
# stages below it only. Every stage's headers are reached through an include root of
# its own (build/stages/STAGE/STAGE -> src/STAGE), and a target sees only the roots of
# the stages it links, so an include that runs back up the pipeline, or sideways to a
# stage not below, fails to build (tests/layering/ shows it).

function(orchid_stage stage)
  cmake_parse_arguments(STAGE "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(orchid_${stage} STATIC ${STAGE_SOURCES})
  set(root ${CMAKE_BINARY_DIR}/stages/${stage})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${stage} ${root}/${stage} SYMBOLIC)
  target_include_directories(orchid_${stage} PUBLIC ${root})
  list(TRANSFORM STAGE_DEPENDS PREPEND orchid_)
  target_link_libraries(orchid_${stage} PUBLIC ${STAGE_DEPENDS})
endfunction()

# Problems with a place, source files, the version: what every stage may report with.
orchid_stage(base SOURCES base/source_file.cpp base/problems.cpp base/utf8.cpp base/quote.cpp base/input_file.cpp)
target_include_directories(orchid_base PUBLIC ${ORCHID_GENERATED}/version)  # version.h
# What a signal must undo (cli/signals.cpp), and errno texts that name the limit hit.
target_sources(orchid_base PRIVATE base/cleanup.cpp base/errno_text.cpp)

orchid_stage(geometry SOURCES
  geometry/polyline.cpp
  geometry/segment_grid.cpp
  geometry/ring_crossing.cpp
  geometry/mesh_adjacency.cpp
  geometry/mesh_normals.cpp
  geometry/sharp_edges.cpp
  geometry/ring_order.cpp)

# The only CGAL user. CGAL's compile definitions (CGAL_USE_GMPXX and the rest) and the
# -frounding-math GCC needs for its predicates stay private to this one unit.
orchid_stage(cgal SOURCES cgal/cgal.cpp DEPENDS geometry)
target_link_libraries(orchid_cgal PRIVATE CGAL::CGAL)
target_compile_options(orchid_cgal PRIVATE -frounding-math)

# The JSON Schema is a file of its own (readable, diffable) embedded at build time.
add_custom_command(
  OUTPUT ${ORCHID_GENERATED}/schema/schema_text.inc
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/src/document/schema.json
          -DOUT=${ORCHID_GENERATED}/schema/schema_text.inc -P ${CMAKE_SOURCE_DIR}/scripts/embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/src/document/schema.json ${CMAKE_SOURCE_DIR}/scripts/embed.cmake
  COMMENT "Embedding the JSON Schema")
orchid_stage(document SOURCES
  document/json_tree.cpp
  document/load_source.cpp
  document/input_budget.cpp
  document/units.cpp
  document/color.cpp
  document/component.cpp
  document/document_name.cpp
  document/field_reader.cpp
  document/join_outline.cpp
  document/read_component.cpp
  document/read_operation.cpp
  document/read_document.cpp
  document/schema.cpp
  document/svg_scanner.cpp
  document/svg_arc.cpp
  document/svg_flatten.cpp
  document/svg_path.cpp
  document/svg_transform.cpp
  document/svg_length.cpp
  document/component_rules.cpp
  document/xml_attributes.cpp
  document/svg_tree.cpp
  document/svg_units.cpp
  document/svg_style.cpp
  document/svg_shapes.cpp
  document/svg_orchid_attributes.cpp
  document/svg_walk.cpp
  document/svg_component.cpp
  document/json_in_svg.cpp
  document/svg_metadata_ops.cpp
  document/read_svg.cpp
  ${ORCHID_GENERATED}/schema/schema_text.inc
  DEPENDS base geometry)
target_include_directories(orchid_document PRIVATE ${ORCHID_GENERATED}/schema)  # schema_text.inc
target_link_libraries(orchid_document PRIVATE nlohmann_json::nlohmann_json)  # json_tree.cpp only
find_package(pugixml REQUIRED)
target_link_libraries(orchid_document PRIVATE pugixml::static)  # svg_tree.cpp only; static, so no start-up cost

# Documents written back: orchid/1 JSON and Inkscape SVG (`orchidc convert`).
orchid_stage(convert SOURCES
  convert/json_format.cpp
  convert/write_operation.cpp
  convert/write_json.cpp
  convert/write_svg.cpp
  DEPENDS base geometry document)

orchid_stage(preprocess SOURCES preprocess/outline.cpp preprocess/smooth_stroke.cpp preprocess/stroke_corners.cpp preprocess/stroke_roughness.cpp DEPENDS geometry cgal)

orchid_stage(cutout SOURCES
  cutout/lattice.cpp
  cutout/hinge_cut.cpp
  cutout/cutout_surface.cpp
  cutout/triangle_dual.cpp
  cutout/teddy_pruning.cpp
  cutout/fold_chains.cpp
  cutout/fold_axes.cpp
  cutout/fallback_axes.cpp
  cutout/foldable_areas.cpp
  cutout/fold_analysis.cpp
  DEPENDS base geometry cgal)

orchid_stage(surface SOURCES
  surface/bspline.cpp
  surface/stroke_curve.cpp
  surface/bspline_fit.cpp
  surface/petal_rows.cpp
  surface/petal.cpp
  surface/labellum.cpp
  surface/chordal_axis.cpp
  surface/ring_distance.cpp
  surface/column_layout.cpp
  surface/column.cpp
  DEPENDS geometry cgal cutout document)

orchid_stage(sculpt SOURCES
  sculpt/fold.cpp
  sculpt/snap.cpp
  sculpt/crease.cpp
  sculpt/curved_crease.cpp
  sculpt/hinge_flood.cpp
  sculpt/part.cpp
  sculpt/mesh_flood.cpp
  sculpt/fold_stretch.cpp
  sculpt/fold_targets.cpp
  sculpt/fold_plan.cpp
  sculpt/fold_part.cpp
  sculpt/pose.cpp
  sculpt/arrange.cpp
  DEPENDS geometry cutout document)

orchid_stage(flower SOURCES
  flower/part_names.cpp
  flower/layers.cpp
  flower/part_limits.cpp
  flower/work_budget.cpp
  flower/part_outline.cpp
  flower/new_part.cpp
  flower/cutout_part.cpp
  flower/column_part.cpp
  flower/three_stroke_part.cpp
  flower/profile_part.cpp
  flower/heading.cpp
  flower/flower.cpp
  DEPENDS base document preprocess cutout surface sculpt)

# Camera framing, views and render quality: shared by the POV-Ray scene writer, the
# renderer and the command line (and the glTF camera DESIGN.md section 4 asks for).
orchid_stage(scene SOURCES
  scene/view.cpp
  scene/quality.cpp
  scene/camera.cpp
  DEPENDS flower)

# tinygltf's header is included by gltf_writer.cpp and gltf_reader.cpp only.
orchid_stage(export SOURCES
  export/gltf_writer.cpp
  export/gltf_reader.cpp
  export/gltf_uris.cpp
  export/gltf_json_check.cpp
  export/pov_writer.cpp
  export/analysis_writer.cpp
  export/output_file.cpp
  DEPENDS base scene)
target_link_libraries(orchid_export PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

# Loads orchidc-imaging.so on demand: no OpenImageIO here (see the module below).
orchid_stage(imaging SOURCES imaging/image_header.cpp imaging/imaging.cpp DEPENDS base)
target_link_libraries(orchid_imaging PRIVATE ${CMAKE_DL_LIBS})

orchid_stage(render SOURCES
  render/png_chunks.cpp
  render/temp_dir.cpp
  render/child_process.cpp
  render/povray.cpp
  DEPENDS base scene)

orchid_stage(compare SOURCES compare/mesh_compare.cpp DEPENDS export)

# The whole library, for the executable, the tests and the benchmarks.
add_library(orchid INTERFACE)
target_link_libraries(orchid INTERFACE orchid_compare orchid_render orchid_export orchid_imaging orchid_convert)

# The image module: the only code that links OpenImageIO, dlopen'ed by orchidc when an
# image is first touched, so that a build to .glb or .pov never pays OpenImageIO's start-up.
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4, which only exists with
# OpenCV's headers installed; the library itself is all this module needs.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imagebuf.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(orchidc-imaging MODULE imaging/oiio_module.cpp)
set_target_properties(orchidc-imaging PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(orchidc-imaging PRIVATE ${CMAKE_BINARY_DIR}/stages/imaging ${OIIO_INCLUDE_DIR})
target_link_libraries(orchidc-imaging PRIVATE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
