# The bundled NHTSA table (data/nhtsa-inertia.csv), compiled in by cmake/embed.cmake and rewritten
# whenever the data file changes.
set(nhtsa_cpp ${CMAKE_CURRENT_BINARY_DIR}/nhtsa_inertia_csv.cpp)
add_custom_command(OUTPUT ${nhtsa_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/data/nhtsa-inertia.csv -DOUT=${nhtsa_cpp} -DSYMBOL=kNhtsaInertiaCsv
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/nhtsa-inertia.csv ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Compiling in data/nhtsa-inertia.csv")
add_library(crashfit_specs src/spec_table.cpp ${nhtsa_cpp})
target_include_directories(crashfit_specs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crashfit_specs PUBLIC crashfit_units)
