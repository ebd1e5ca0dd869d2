# The version, from git at every build (cmake/version.cmake).
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version/version.cpp)
add_custom_target(crashfit_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp.in
          -DOUT=${version_cpp} -DFALLBACK=${PROJECT_VERSION}-unknown -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "crashfit version from git describe")
add_library(crashfit_app src/cli.cpp src/command.cpp src/correct_command.cpp src/impact_command.cpp src/simulate_command.cpp src/mc_command.cpp
            src/map_command.cpp src/pulse_command.cpp)
target_sources(crashfit_app PRIVATE src/report_command.cpp src/fit_command.cpp src/cuts_command.cpp src/vehicles_command.cpp src/posterior_command.cpp ${version_cpp})
add_dependencies(crashfit_app crashfit_version)
# One translation unit for the commands: each includes CLI11, whose header defines its validators as
# globals with constructors, so every file that includes it compiles them again (9.9 s of the ASan
# build per file, 2.9 s without ASan, against 1.8 s to parse it).
set_target_properties(crashfit_app PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(crashfit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_app PUBLIC crashfit_report CLI11::CLI11)

# The CLI is a thin executable over crashfit_app, so the tests can drive the same code in-process.
add_executable(crashfit src/main.cpp)
target_link_libraries(crashfit PRIVATE crashfit_app)
# At the top of the build tree, where the README runs it: build/crashfit.
set_target_properties(crashfit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Under the sanitizers the commands compile at -O0, as report/ does (report/CMakeLists.txt).
if(CRASHFIT_SANITIZE)
  target_compile_options(crashfit_app PRIVATE -O0)
endif()
