# The Monte Carlo of the EDR correction (issue 6): sampled inputs, the Δv corridor, mergeable
# statistics; the selection cuts from post-impact simulation
# (cuts.cpp, on the trajectory module). oneTBB for the threads.
# The posterior of the event (issue 15), model-independent: the ensemble sampler, its partial
# results (JSON for shards), the diagnostics, simulation-based calibration (docs/posterior-design.md).
find_package(TBB REQUIRED)
add_library(crashfit_uncertainty monte_carlo.cpp corridor.cpp histogram.cpp cuts.cpp
  mcmc_diagnostics.cpp ensemble_sampler.cpp posterior_part.cpp sbc.cpp)
target_include_directories(crashfit_uncertainty PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crashfit_uncertainty PUBLIC crashfit_sim crashfit_edr crashfit_vehicle crashfit_scenario Eigen3::Eigen)
target_link_libraries(crashfit_uncertainty PRIVATE TBB::tbb nlohmann_json::nlohmann_json)
