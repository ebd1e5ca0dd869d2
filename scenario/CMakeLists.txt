# Public headers in include/scenario/ (included as "scenario/..."): one per section of the file, with
# scenario.h as the umbrella, and names.h, the spelling of every choice. Sources and the internal
# headers in src/: the typed TOML reader (the only file that includes toml++'s header besides the
# section readers, none of them public), the messages and one reader per section.
add_library(crashfit_scenario src/messages.cpp src/toml_reader.cpp src/names.cpp src/scenario.cpp src/vehicles.cpp
            src/vehicle_spec.cpp src/impact.cpp src/evidence.cpp src/road.cpp src/trajectory_settings.cpp
            src/uncertainty.cpp src/cuts.cpp src/fit.cpp)
target_include_directories(crashfit_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_scenario PUBLIC crashfit_specs crashfit_units crashfit_geom Eigen3::Eigen
                                        PRIVATE tomlplusplus::tomlplusplus)
# Compile time: each source would parse Eigen (the schema's Vec2) and toml++ again, about 3 s of a
# 4-5 s file at -O3, so the library is one translation unit (CMake's unity build, as crashfit_app):
# 13 files compile in about the time the one scenario.cpp took. Their file-local helpers have
# names of their own for that reason.
set_target_properties(crashfit_scenario PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
