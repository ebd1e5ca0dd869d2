add_library(crashfit_optimizer src/fit_problem.cpp src/fit.cpp)
target_include_directories(crashfit_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_optimizer PUBLIC crashfit_sim)
target_link_libraries(crashfit_optimizer PRIVATE NLopt::nlopt_cxx)
find_package(TBB REQUIRED)  # oneTBB: the profiles in parallel
target_link_libraries(crashfit_optimizer PRIVATE TBB::tbb)
set_target_properties(crashfit_optimizer PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
