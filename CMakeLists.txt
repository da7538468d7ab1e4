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
if(ORCHID_FUZZ)
  # Every library the fuzz targets reach is instrumented, for libFuzzer's coverage and
  # for ASan/UBSan to see inside it, not just the target's own file.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

set(ORCHID_GENERATED ${CMAKE_BINARY_DIR}/generated)
configure_file(src/version.h.in ${ORCHID_GENERATED}/version/version.h @ONLY)

add_subdirectory(src)

add_executable(orchidc
  cli/main.cpp
  cli/report.cpp
  cli/build.cpp
  cli/check.cpp
  cli/render.cpp
  cli/analyze.cpp
  cli/compare.cpp
  cli/convert.cpp
  cli/schema.cpp
  cli/load_flower.cpp
  cli/outputs.cpp
  cli/render_png.cpp
)
target_link_libraries(orchidc PRIVATE orchid CLI11::CLI11)
# Signals and outputs that would overwrite an input (DESIGN.md section 5).
target_sources(orchidc PRIVATE cli/signals.cpp cli/same_file.cpp cli/standard_output.cpp)

add_dependencies(orchidc orchidc-imaging)

if(ORCHID_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORCHID_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
