add_library(crashfit_report correct_report.cpp impact_report.cpp simulate_report.cpp plan_view.cpp mc_report.cpp table.cpp
            format.cpp provenance.cpp mc_json.cpp mc_histogram.cpp
            html_report.cpp map_report.cpp pulse_report.cpp markup.cpp posterior_report.cpp)
target_sources(crashfit_report PRIVATE vehicles_report.cpp)  # crashfit vehicles: report/vehicles_report.cpp
target_sources(crashfit_report PRIVATE cuts_report.cpp)  # crashfit cuts, mc --cuts: report/cuts_report.cpp
target_include_directories(crashfit_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crashfit_report PUBLIC crashfit_sim crashfit_edr crashfit_uncertainty nlohmann_json::nlohmann_json)
target_sources(crashfit_report PRIVATE fit_report.cpp)  # crashfit fit: report/fit_report.cpp
target_link_libraries(crashfit_report PUBLIC crashfit_optimizer crashfit_inference)
crashfit_precompile_headers(crashfit_report <nlohmann/json.hpp>)
target_sources(crashfit_report PRIVATE posterior_plots.cpp)  # the posterior's corner and trace plots: report/posterior_plots.cpp
