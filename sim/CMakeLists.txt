kin_library(kin_sim EXPORT_NAME sim SOURCES
  src/checkpoint.cpp
  src/particles.cpp
  src/plane_shear.cpp
  src/simulation.cpp
)
target_link_libraries(kin_sim PUBLIC kin::kin PRIVATE OpenMP::OpenMP_CXX ZLIB::ZLIB)
# No fused multiply-adds: the step's loops are also built for AVX2 (simulation.cpp) and must
# give the generic build's bits.
target_compile_options(kin_sim PRIVATE -ffp-contract=off)
