# The posterior of the event (issue 15): the fit's free parameters and targets as a Bayesian
# model on the full simulator, sampled by uncertainty/'s ensemble sampler; the EDR's corrected Δv
# as evidence with the Monte Carlo's spread as its σ. Above optimizer/ and uncertainty/, below report/.
find_package(TBB REQUIRED)
add_library(crashfit_inference src/event_posterior.cpp src/edr_evidence.cpp src/event_sbc.cpp)
target_include_directories(crashfit_inference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_inference PUBLIC crashfit_optimizer crashfit_uncertainty)
target_link_libraries(crashfit_inference PRIVATE TBB::tbb)
set_target_properties(crashfit_inference PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
