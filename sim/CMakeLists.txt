# Public headers in include/sim/ (included as "sim/..."); sources and the internal headers (the
# CVODE session, the fast N_Vector operations) in src/, which no other module sees.
add_library(crashfit_sim src/impulse.cpp src/impact_stage.cpp src/fixed_object.cpp src/contact.cpp src/trajectory.cpp src/event.cpp
            src/finite_impact.cpp src/pulse_shape.cpp src/synthetic_pulse.cpp src/approximation_error.cpp
            src/scenario_trajectory.cpp src/cvode_session.cpp src/fast_nvector.cpp src/rest_difference.cpp)
target_include_directories(crashfit_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_sim PUBLIC crashfit_edr crashfit_vehicle crashfit_tire crashfit_geom)
target_link_libraries(crashfit_sim PRIVATE box2d::box2d)
target_link_libraries(crashfit_sim PRIVATE SUNDIALS::cvode)
set_target_properties(crashfit_sim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
