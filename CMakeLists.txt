cmake_minimum_required(VERSION 3.25)
project(crashfit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CRASHFIT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRASHFIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CRASHFIT_BUILD_BENCH "Build the Google Benchmark programs" ON)

# -Werror=switch: a switch over an enumeration lists every enumerator (no default), so a new
# enumerator fails to compile wherever it is not handled (DEVELOPERS.md, Names).
add_compile_options(-Wall -Wextra -Wpedantic -Werror=switch)
if(CRASHFIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/): every library is instrumented for coverage and built with ASan+UBSan,
# and only the fuzz executables link libFuzzer's main. Needs clang (CMAKE_CXX_COMPILER=clang++).
option(CRASHFIT_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(CRASHFIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRASHFIT_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The four design dependencies (see ../shared/notes/dependencies.md for the pitfalls behind these lines).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(NLopt 2.7 REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
find_package(box2d 2.4 REQUIRED CONFIG)
# Input and output.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Modules, lowest layer first. Each is one library target; a module links only the layers below it:
# app -> report -> (optimizer, uncertainty) -> sim -> (vehicle, tire, edr) -> scenario -> specs -> units -> geom.
# (geom, the base layer of frames, angles, polygons and SHA-256, needs nothing but Eigen.)
# Precompiled headers for the modules with many sources: the standard headers and Eigen's core
# (and, where given, nlohmann/json) are parsed once per library instead of once per source. In the
# fuzz build (CMAKE_DISABLE_PRECOMPILE_HEADERS=ON, tools/test.sh) every source compiles on its own
# includes, so a missing #include still fails a build.
function(crashfit_precompile_headers target)
  target_precompile_headers(${target} PRIVATE <algorithm> <cmath> <optional> <string> <vector> <Eigen/Core> ${ARGN})
endfunction()

add_subdirectory(geom)
add_subdirectory(units)
add_subdirectory(specs)
add_subdirectory(scenario)
add_subdirectory(vehicle)
add_subdirectory(tire)
add_subdirectory(edr)
add_subdirectory(sim)
add_subdirectory(optimizer)
add_subdirectory(uncertainty)
add_subdirectory(inference)
add_subdirectory(report)
add_subdirectory(app)

if(CRASHFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CRASHFIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(CRASHFIT_FUZZ)
  add_subdirectory(fuzz)
endif()
