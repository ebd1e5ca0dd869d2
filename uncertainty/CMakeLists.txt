# The Monte Carlo of the EDR correction (issue 6): sampled inputs, the Δv corridor, mergeable
# statistics and a shard's partial result (mc_shard.cpp, the file `crashfit merge` reads); the selection cuts from post-impact simulation
# (cuts.cpp, on the trajectory module). oneTBB for the threads.
# The posterior of the event (issue 15), model-independent: the ensemble sampler, its partial
# results (JSON for shards), the diagnostics, simulation-based calibration (docs/posterior-design.md).
find_package(TBB REQUIRED)
add_library(crashfit_uncertainty src/monte_carlo.cpp src/corridor.cpp src/histogram.cpp src/cuts.cpp
  src/mcmc_diagnostics.cpp src/kde_proposal.cpp src/ensemble_sampler.cpp src/posterior_part.cpp src/sbc.cpp src/mc_shard.cpp src/study.cpp)
target_include_directories(crashfit_uncertainty PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_uncertainty PUBLIC crashfit_sim crashfit_edr crashfit_vehicle crashfit_scenario Eigen3::Eigen)
# The shard file's interface (mc_shard.h) is JSON.
target_link_libraries(crashfit_uncertainty PUBLIC nlohmann_json::nlohmann_json)
target_link_libraries(crashfit_uncertainty PRIVATE TBB::tbb)
set_target_properties(crashfit_uncertainty PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
set_source_files_properties(src/mc_shard.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
