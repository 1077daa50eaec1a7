add_library(kin
  src/affine.cpp
  src/axes.cpp
  src/block_average.cpp
  src/box.cpp
  src/correlation.cpp
  src/correlation_columns.cpp
  src/correlation_map.cpp
  src/defaults.cpp
  src/fft_grid.cpp
  src/frame.cpp
  src/table.cpp
  src/grains.cpp
  src/grid_average.cpp
  src/histogram.cpp
  src/memory.cpp
  src/moments.cpp
  src/neighbours.cpp
  src/pairs.cpp
  src/part.cpp
  src/number_format.cpp
  src/power_law.cpp
  src/rev.cpp
  src/statistic.cpp
  src/statistics/correlation.cpp
  src/statistics/pdf.cpp
  src/statistics/rev.cpp
  src/statistics/zones.cpp
  src/units.cpp
  src/velocity_gradient.cpp
  src/zones.cpp
)
add_library(kin::kin ALIAS kin)
target_compile_features(kin PUBLIC cxx_std_20)
target_include_directories(kin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(kin PROPERTIES EXPORT_NAME kin POSITION_INDEPENDENT_CODE ON)
target_link_libraries(kin PRIVATE Eigen3::Eigen GSL::gsl fmt::fmt OpenMP::OpenMP_CXX PkgConfig::FFTW3)
kin_set_warnings(kin)

install(TARGETS kin EXPORT kinTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
