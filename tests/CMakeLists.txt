# The test programs: one per module, from its test files (below).
find_package(GTest REQUIRED CONFIG)
# Property tests (<module>_<name>_property_test.cpp) also link rapidcheck (librapidcheck-dev).
find_package(rapidcheck REQUIRED CONFIG)
include(GoogleTest)

# Each build tree's tests write their scratch files under its own folder (std::filesystem's
# temp_directory_path() reads TMPDIR), so two builds of the project (a worktree, the sanitizer build)
# running their suites at once never share a file.
set(test_tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${test_tmp})

# Shared test support that needs a library (tests/support/): linked only to the tests that include its
# header, so that a test still builds only what it tests.
add_library(crashfit_test_mirror STATIC support/mirror.cpp)
target_link_libraries(crashfit_test_mirror PUBLIC crashfit_scenario)
target_include_directories(crashfit_test_mirror PUBLIC ${PROJECT_SOURCE_DIR})  # tests/support/

# Compile time (tools/test.sh builds the suite twice). A test program's own code (fixtures,
# assertions) is compiled at -O1, or at -O0 under the sanitizers: it checks the libraries, which keep
# the build type's optimisation. That halves the test files' share of the sanitizer build (a
# test file at -O0 compiles in 0.5-0.6 of the time at -O1 under ASan) at no cost to what the
# sanitizers find in the libraries. And every test reuses one precompiled header of GoogleTest,
# Eigen and the standard headers the tests use (crashfit_test_pch, REUSE_FROM): 2-3 s of parsing per
# test file.
if(CRASHFIT_SANITIZE OR CRASHFIT_FUZZ)
  set(crashfit_test_opt -O0)
else()
  set(crashfit_test_opt -O1)
endif()
# With the precompiled header GCC 12 reports its known false positives in libstdc++'s std::string
# (GCC bugs 105329, 105651: -Warray-bounds, -Wstringop-overflow/-overread, -Wrestrict in char_traits.h) at
# test code that joins strings; they are off for the test programs only, which ASan checks at run time.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND crashfit_test_opt -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread -Wno-restrict)
endif()
set(crashfit_test_definitions CRASHFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CRASHFIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_library(crashfit_test_pch OBJECT support/pch.cpp)
target_link_libraries(crashfit_test_pch PRIVATE GTest::gtest Eigen3::Eigen)
target_compile_definitions(crashfit_test_pch PRIVATE ${crashfit_test_definitions})
target_compile_options(crashfit_test_pch PRIVATE ${crashfit_test_opt})
target_precompile_headers(crashfit_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <algorithm> <array> <cmath> <cstdio> <cstdlib> <limits> <numbers> <optional>
  <random> <sstream> <string> <vector>)

# Shared test support that replaces the global operator new to count allocations
# (support/allocation_counter.h): an object library, so that the replacement is always linked.
add_library(crashfit_test_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(crashfit_test_allocation_counter PRIVATE ${PROJECT_SOURCE_DIR})

# One test program per module, crashfit_<module>_tests, from the module's test files
# <module>_<name>_test.cpp (one per source file). It links crashfit_<module> and through it the
# layers below, so a module's tests build only what they test. The files of a program compile as
# one unity translation unit: the suite is built twice (tools/test.sh), and one file per program
# instead of 95 parses GoogleTest's, Eigen's and nlohmann::json's templates and emits their code
# once per module instead of once per file, and links 13 programs instead of 95.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(test_modules "")
foreach(src IN LISTS test_sources)
  get_filename_component(file_name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z0-9]+" module ${file_name})
  list(APPEND test_modules ${module})
  list(APPEND test_sources_${module} ${src})
endforeach()
list(REMOVE_DUPLICATES test_modules)
foreach(module IN LISTS test_modules)
  set(name crashfit_${module}_tests)
  add_executable(${name} ${test_sources_${module}})
  target_link_libraries(${name} PRIVATE crashfit_${module} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # A test is part of its module: it may test the module's internal sources (<module>/src/).
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/src)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/${module}/src)
  endif()
  if(module STREQUAL "sim")
    target_link_libraries(${name} PRIVATE SUNDIALS::cvode)  # sim/src's internal headers include CVODE's
  endif()
  foreach(src IN LISTS test_sources_${module})
    file(STRINGS ${src} uses_mirror REGEX "#include \"tests/support/mirror.h\"")
    if(uses_mirror)
      target_link_libraries(${name} PRIVATE crashfit_test_mirror)
    endif()
    file(STRINGS ${src} counts_allocations REGEX "#include \"tests/support/allocation_counter.h\"")
    if(counts_allocations)
      target_link_libraries(${name} PRIVATE crashfit_test_allocation_counter)
    endif()
    if(src MATCHES "_property_test\\.cpp$")
      target_link_libraries(${name} PRIVATE rapidcheck_gtest)
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE ${crashfit_test_definitions})
  target_compile_options(${name} PRIVATE ${crashfit_test_opt})
  target_precompile_headers(${name} REUSE_FROM crashfit_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module} ENVIRONMENT "TMPDIR=${test_tmp}")
endforeach()

# No file includes another module's header through its include/ or src/ folder (include_hygiene.cmake).
add_test(NAME IncludeHygiene.NoPathsIntoModuleFolders
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_hygiene.cmake)
set_tests_properties(IncludeHygiene.NoPathsIntoModuleFolders PROPERTIES LABELS build)
