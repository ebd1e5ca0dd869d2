# Public headers in include/edr/ (included as "edr/..."), sources in src/.
add_library(crashfit_edr src/correction.cpp src/scenario_correction.cpp src/position_map.cpp src/cfc_filter.cpp
            src/pulse.cpp)
target_include_directories(crashfit_edr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crashfit_edr PUBLIC crashfit_vehicle crashfit_scenario crashfit_geom)
set_target_properties(crashfit_edr PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
