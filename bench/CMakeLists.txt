# Google Benchmark programs, one per file bench/<module>_<name>_bench.cpp, linking crashfit_<module>.
# Each reports its hot path beside a baseline measured in the same run, so the ratio, not the
# machine, is what is compared.
find_package(benchmark REQUIRED CONFIG)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z0-9]+" module ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE crashfit_${module} benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
  # The bundled scenarios, by absolute path (as the tests find them): __FILE__ is relative under a
  # compiler cache that rewrites paths (ccache's base_dir).
  target_compile_definitions(${name} PRIVATE CRASHFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
