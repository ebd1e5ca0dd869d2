# Public headers in include/vehicle/ (included as "vehicle/..."), sources in src/.
add_library(crashfit_vehicle src/inertia.cpp src/crush_profile.cpp src/outline.cpp src/wheels.cpp src/scenario_wheels.cpp src/inertia_accuracy.cpp src/validation.cpp src/validation_body.cpp src/validation_impact.cpp)
target_include_directories(crashfit_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crashfit_vehicle PUBLIC crashfit_scenario crashfit_geom)
target_link_libraries(crashfit_vehicle PRIVATE box2d::box2d)
set_target_properties(crashfit_vehicle PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
