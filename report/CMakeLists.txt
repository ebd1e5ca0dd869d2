# The case report's style sheet and script (report/assets/), compiled in by cmake/embed.cmake and
# rewritten whenever the file changes (report/src/assets.h).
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
add_library(crashfit_report src/correct_report.cpp src/impact_report.cpp src/simulate_report.cpp src/plan_view.cpp src/mc_report.cpp src/table.cpp
            src/format.cpp src/provenance.cpp src/mc_json.cpp src/mc_histogram.cpp
            src/html_parts.cpp src/html_summary.cpp src/html_plan.cpp src/html_stages.cpp src/html_studies.cpp src/html_provenance.cpp
            src/assets.cpp src/svg.cpp ${report_assets}
            src/html_report.cpp src/map_report.cpp src/pulse_report.cpp src/markup.cpp src/posterior_report.cpp
            src/vehicles_report.cpp src/cuts_report.cpp src/fit_report.cpp src/posterior_plots.cpp src/case_run.cpp)
target_include_directories(crashfit_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_report PUBLIC crashfit_sim crashfit_edr crashfit_uncertainty crashfit_optimizer crashfit_inference
                                             nlohmann_json::nlohmann_json)
crashfit_precompile_headers(crashfit_report <nlohmann/json.hpp>)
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
set_source_files_properties(src/map_report.cpp src/mc_histogram.cpp src/posterior_plots.cpp src/pulse_report.cpp src/cuts_report.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
