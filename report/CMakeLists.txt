# The case report's style sheet and script (report/assets/), compiled in by cmake/embed.cmake and
# rewritten whenever the file changes (report/assets.h).
set(report_assets)
foreach(asset IN ITEMS css js)
  set(asset_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_${asset}.cpp)
  string(TOUPPER ${asset} asset_upper)
  string(SUBSTRING ${asset_upper} 0 1 first)
  string(TOLOWER ${asset} rest)
  string(SUBSTRING ${rest} 1 -1 rest)
  add_custom_command(OUTPUT ${asset_cpp}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.${asset} -DOUT=${asset_cpp}
            -DSYMBOL=kReport${first}${rest} -DNAMESPACE=crashfit::report::detail -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.${asset} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
    COMMENT "Compiling in report/assets/report.${asset}")
  list(APPEND report_assets ${asset_cpp})
endforeach()
add_library(crashfit_report correct_report.cpp impact_report.cpp simulate_report.cpp plan_view.cpp mc_report.cpp table.cpp
            format.cpp provenance.cpp mc_json.cpp mc_histogram.cpp
            html_parts.cpp html_summary.cpp html_plan.cpp html_stages.cpp html_studies.cpp html_provenance.cpp
            assets.cpp svg.cpp ${report_assets}
            html_report.cpp map_report.cpp pulse_report.cpp markup.cpp posterior_report.cpp)
target_sources(crashfit_report PRIVATE vehicles_report.cpp)  # crashfit vehicles: report/vehicles_report.cpp
target_sources(crashfit_report PRIVATE cuts_report.cpp)  # crashfit cuts, mc --cuts: report/cuts_report.cpp
target_include_directories(crashfit_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crashfit_report PUBLIC crashfit_sim crashfit_edr crashfit_uncertainty nlohmann_json::nlohmann_json)
target_sources(crashfit_report PRIVATE fit_report.cpp)  # crashfit fit: report/fit_report.cpp
target_link_libraries(crashfit_report PUBLIC crashfit_optimizer crashfit_inference)
crashfit_precompile_headers(crashfit_report <nlohmann/json.hpp>)
target_sources(crashfit_report PRIVATE posterior_plots.cpp)  # the posterior's corner and trace plots: report/posterior_plots.cpp
# Under the sanitizers the text and picture formatting compiles at -O0, as the test programs do
# (tests/CMakeLists.txt): at -O1 with ASan this library was a third of the sanitizer build's
# compile time (134 of 440 processor-seconds of the libraries, measured 2026-12-22), and -O0
# compiles a report source in about 0.6 of the time. The sanitizers check every line either way;
# the numerical libraries keep the build type's optimisation.
if(CRASHFIT_SANITIZE)
  target_compile_options(crashfit_report PRIVATE -O0)
endif()
# One translation unit for the library: its sources share nlohmann/json, Eigen and the report's own
# headers, which each source parsed again (the report was the largest library of the build).
set_target_properties(crashfit_report PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# Sources whose file-local helpers share a name with another's (num: the SVG numbers at each
# picture's own precision; percent) compile on their own.
set_source_files_properties(map_report.cpp mc_histogram.cpp posterior_plots.cpp pulse_report.cpp cuts_report.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
