find_package(benchmark REQUIRED)
add_executable(orchid_bench
  preprocess_bench.cpp
  triangulate_bench.cpp
  pov_bench.cpp
  fold_bench.cpp
  surface_bench.cpp
  labellum_bench.cpp
  flower_bench.cpp
  json_tree_bench.cpp
  svg_path_bench.cpp
)
target_link_libraries(orchid_bench PRIVATE orchid benchmark::benchmark_main)
target_compile_definitions(orchid_bench PRIVATE ORCHID_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(pov_scene pov_scene.cpp)
target_link_libraries(pov_scene PRIVATE orchid)
