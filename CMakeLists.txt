cmake_minimum_required(VERSION 3.25)
project(orchidc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ORCHID_WERROR "Treat warnings as errors" OFF)
option(ORCHID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ORCHID_TESTS "Build the tests" ON)
option(ORCHID_BENCHMARKS "Build the benchmarks" ON)
option(ORCHID_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wshadow -Wnon-virtual-dtor)
if(ORCHID_WERROR)
  add_compile_options(-Werror)
endif()
if(ORCHID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

# The JSON Schema is a file of its own (readable, diffable) embedded at build time.
set(ORCHID_GENERATED ${CMAKE_BINARY_DIR}/generated)
configure_file(src/version.h.in ${ORCHID_GENERATED}/version.h @ONLY)
add_custom_command(
  OUTPUT ${ORCHID_GENERATED}/schema_text.inc
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/src/document/schema.json
          -DOUT=${ORCHID_GENERATED}/schema_text.inc -P ${CMAKE_SOURCE_DIR}/scripts/embed.cmake
  DEPENDS src/document/schema.json scripts/embed.cmake
  COMMENT "Embedding the JSON Schema")

# The pipeline, in the order of DESIGN.md section 1.
add_library(orchid STATIC
  src/geometry/polyline.cpp
  src/geometry/segment_grid.cpp
  src/geometry/ring_crossing.cpp
  src/geometry/mesh_adjacency.cpp
  src/geometry/mesh_normals.cpp
  src/geometry/ring_order.cpp
  src/document/source.cpp
  src/document/json_tree.cpp
  src/document/document.cpp
  src/document/read_document.cpp
  src/document/schema.cpp
  ${ORCHID_GENERATED}/schema_text.inc
  src/preprocess/outline.cpp
  src/cutout/triangulate.cpp   # the only CGAL translation unit
  src/cutout/lattice.cpp
  src/cutout/cutout_surface.cpp
  src/cutout/triangle_dual.cpp
  src/cutout/teddy_pruning.cpp
  src/cutout/fold_chains.cpp
  src/cutout/fold_axes.cpp
  src/cutout/fallback_axes.cpp
  src/cutout/foldable_areas.cpp
  src/cutout/fold_analysis.cpp
  src/surface/bspline.cpp
  src/surface/petal.cpp
  src/surface/labellum.cpp
  src/surface/chordal_axis.cpp
  src/surface/ring_distance.cpp
  src/surface/column_layout.cpp
  src/surface/column.cpp
  src/sculpt/fold.cpp
  src/sculpt/snap.cpp
  src/flower/flower.cpp
  src/flower/pose.cpp
  src/export/gltf_writer.cpp   # tinygltf's header: here and in gltf_reader.cpp only
  src/export/gltf_reader.cpp
  src/export/pov_writer.cpp
  src/export/analysis_writer.cpp
  src/export/output_file.cpp
  src/render/camera.cpp
  src/render/png_chunks.cpp
  src/render/povray.cpp
  src/compare/mesh_compare.cpp
  src/imaging/imaging.cpp      # loads orchidc-imaging.so on demand: no OpenImageIO here
)
target_include_directories(orchid PUBLIC src ${ORCHID_GENERATED})
target_link_libraries(orchid PRIVATE CGAL::CGAL TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# CGAL asks for -frounding-math with GCC; it only matters to the CGAL unit.
set_source_files_properties(src/cutout/triangulate.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math")

add_executable(orchidc
  cli/main.cpp
  cli/report.cpp
  cli/build.cpp
  cli/check.cpp
  cli/render.cpp
  cli/analyze.cpp
  cli/compare.cpp
  cli/schema.cpp
)
target_link_libraries(orchidc PRIVATE orchid CLI11::CLI11)

# The image module: the only code that links OpenImageIO, dlopen'ed by orchidc when an
# image is first touched, so that a build to .glb or .pov never pays OpenImageIO's start-up.
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4, which only exists with
# OpenCV's headers installed; the library itself is all this module needs.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imagebuf.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(orchidc-imaging MODULE src/imaging/oiio_module.cpp)
set_target_properties(orchidc-imaging PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(orchidc-imaging PRIVATE src ${OIIO_INCLUDE_DIR})
target_link_libraries(orchidc-imaging PRIVATE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
add_dependencies(orchidc orchidc-imaging)

if(ORCHID_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORCHID_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
