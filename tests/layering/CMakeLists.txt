# The build enforces the pipeline's order: a stage can include the headers of the stages
# it links and no other. Each probe compiles tests/layering/probe.cpp as if it were a file
# of STAGE including HEADER; the ones running back up or sideways must fail to compile.
function(layering_probe name stage header expect)
  # A probe of a header that is not there at all would pass for the wrong reason.
  if(NOT EXISTS ${CMAKE_SOURCE_DIR}/src/${header})
    message(FATAL_ERROR "layering probe ${name}: no src/${header}")
  endif()
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_link_libraries(layering_${name} PRIVATE orchid_${stage})
  target_compile_definitions(layering_${name} PRIVATE "ORCHID_PROBE_HEADER=\"${header}\"")
  set(build_it "${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name}")
  if(expect STREQUAL "fails")
    # It must fail for the right reason: the header is not there to be found.
    add_test(NAME layering_${name} COMMAND sh -c "${build_it} 2>&1 | grep -q '${header}: No such file'")
  else()
    add_test(NAME layering_${name} COMMAND sh -c "${build_it}")
  endif()
  # Probes share the build directory: one at a time.
  set_tests_properties(layering_${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()

# Down the pipeline: compiles.
layering_probe(cutout_sees_cgal cutout cgal/triangulate.h builds)
layering_probe(flower_sees_surface flower surface/petal.h builds)
layering_probe(render_sees_scene render scene/quality.h builds)
# Back up, or sideways: does not.
layering_probe(geometry_cannot_see_flower geometry flower/flower.h fails)
layering_probe(preprocess_cannot_see_cutout preprocess cutout/fold_analysis.h fails)
layering_probe(cutout_cannot_see_surface cutout surface/petal.h fails)
layering_probe(document_cannot_see_sculpt document sculpt/fold.h fails)
layering_probe(export_cannot_see_render export render/povray.h fails)
layering_probe(base_cannot_see_geometry base geometry/vec.h fails)
layering_probe(document_cannot_see_convert document convert/write_json.h fails)
