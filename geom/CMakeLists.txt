# The base layer under every module: frames and rotations, planar cross products, angles, polygons,
# the unset marker, standard gravity, SHA-256, and the special functions (normal, gamma, beta). Public headers in include/geom/ (included as
# "geom/..."), sources in src/. Needs nothing but Eigen.
add_library(crashfit_geom src/angle.cpp src/polygon.cpp src/sha256.cpp src/special_functions.cpp)
target_include_directories(crashfit_geom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crashfit_geom PUBLIC Eigen3::Eigen)
