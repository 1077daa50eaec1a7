find_package(GTest REQUIRED)
include(GoogleTest)

add_library(kin_test_support INTERFACE)
target_include_directories(kin_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The test programs are not beside kin's H5MD reader process (the tools are): told where it is.
set(KIN_TEST_ENVIRONMENT "KIN_H5MD_READER=${PROJECT_BINARY_DIR}/tools/kin-h5md-reader")

# One test program per module, tests discovered into ctest.
function(kin_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE kin::kin kin::formats kin_test_support GTest::gtest_main hdf5::hdf5 ZLIB::ZLIB)
  kin_set_warnings(${name})
  add_dependencies(${name} kin-h5md-reader)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT "${KIN_TEST_ENVIRONMENT}")
endfunction()

kin_unit_test(libkin_tests
  libkin/affine_test.cpp
  libkin/axes_test.cpp
  libkin/block_average_test.cpp
  libkin/box_test.cpp
  libkin/frame_check_test.cpp
  libkin/correlation_test.cpp
  libkin/frame_test.cpp
  libkin/moments_test.cpp
  libkin/msd_test.cpp
  libkin/neighbours_test.cpp
  libkin/number_format_test.cpp
  libkin/part_test.cpp
  libkin/power_law_test.cpp
  libkin/rev_test.cpp
  libkin/statistics_test.cpp
  libkin/strain_test.cpp
  libkin/tracking_test.cpp
  libkin/vacf_test.cpp
  libkin/velocity_gradient_test.cpp
  libkin/zones_test.cpp)
kin_unit_test(sim_tests
  sim/collision_test.cpp
  sim/shear_test.cpp)
target_link_libraries(sim_tests PRIVATE kin::sim OpenMP::OpenMP_CXX)

# The DEM's frames whichever build of its step loops the CPU runs: the same program against
# kin_sim and compiled with the sim sources and the generic loops only.
add_executable(sim_frames sim/frames_main.cpp)
target_link_libraries(sim_frames PRIVATE kin::sim)
get_target_property(kin_sim_sources kin_sim SOURCES)
list(TRANSFORM kin_sim_sources PREPEND ${PROJECT_SOURCE_DIR}/sim/)
add_executable(sim_frames_generic sim/frames_main.cpp ${kin_sim_sources})
target_include_directories(sim_frames_generic PRIVATE ${PROJECT_SOURCE_DIR}/sim/include)
target_compile_definitions(sim_frames_generic PRIVATE KIN_GENERIC_LOOPS_ONLY)
target_compile_options(sim_frames_generic PRIVATE -ffp-contract=off)
target_link_libraries(sim_frames_generic PRIVATE kin::kin OpenMP::OpenMP_CXX ZLIB::ZLIB)
add_test(NAME sim.same_frames_on_every_instruction_set
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/instruction_sets_test.sh $<TARGET_FILE:sim_frames>
                 $<TARGET_FILE:sim_frames_generic>)
set_tests_properties(sim.same_frames_on_every_instruction_set PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
target_link_libraries(libkin_tests PRIVATE OpenMP::OpenMP_CXX PkgConfig::FFTW3)
kin_unit_test(formats_tests
  formats/lammps_dump_test.cpp
  formats/extxyz_test.cpp
  formats/h5md_test.cpp
  formats/h5md_process_test.cpp
  formats/roundtrip_test.cpp
  formats/bad_input_test.cpp
  formats/stream_test.cpp
  formats/kin_stream_test.cpp
  formats/column_selection_test.cpp
  formats/mercury_test.cpp
  formats/table_test.cpp
  formats/vtk_box_files_test.cpp
  formats/output_stage_test.cpp
  formats/wide_files_test.cpp)

# End-to-end tests of the tools: shell scripts given the build's tool folder, and pipelines
# checked against the library.
set(KIN_TOOLS_DIR $<TARGET_FILE_DIR:kin-convert>)
add_executable(tools_pipeline_tests tools/pipeline_test.cpp)
target_link_libraries(tools_pipeline_tests PRIVATE kin::kin kin::formats kin_test_support GTest::gtest_main)
target_compile_definitions(tools_pipeline_tests PRIVATE KIN_TOOLS_DIR="${KIN_TOOLS_DIR}")
add_dependencies(tools_pipeline_tests kin-convert kin-nonaffine kin-gradient kin-pdf)
gtest_discover_tests(tools_pipeline_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools ENVIRONMENT "${KIN_TEST_ENVIRONMENT}")
foreach(script kin_convert_test kin_info_test kinematics_test kin_shear_test kin_rev_test kin_merge_test kin_meta_test kin_blocks_test kin_stats_test kin_table_test kin_msd_test kin_strain_test kin_stream_test tables_test kin_fields_test
               kin_filters_test)
  add_test(NAME tools.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/${script}.sh ${KIN_TOOLS_DIR})
  set_tests_properties(tools.${script} PROPERTIES LABELS tools SKIP_RETURN_CODE 77)
endforeach()

# Interoperability with other programs' files; skipped (77) where the program is absent.
add_test(NAME interop.lammps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/lammps_test.sh ${KIN_TOOLS_DIR})
add_test(NAME interop.lammps3d COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/lammps3d_test.sh ${KIN_TOOLS_DIR})
add_test(NAME interop.lammps_msd COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/lammps_msd_test.sh ${KIN_TOOLS_DIR})
add_test(NAME interop.liggghts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/liggghts_test.sh ${KIN_TOOLS_DIR})
add_test(NAME interop.yade COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/yade_test.sh ${KIN_TOOLS_DIR})
# YADE listens on localhost ports 9000 and 21000 while it runs: one YADE at a time.
set_tests_properties(interop.yade PROPERTIES RESOURCE_LOCK yade)
foreach(script ase_test h5md_readers_test vtk_files_test mdanalysis_msd_test)
  add_test(NAME interop.${script} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interop/${script}.py ${KIN_TOOLS_DIR})
endforeach()
set_tests_properties(interop.lammps interop.lammps3d interop.lammps_msd interop.liggghts interop.yade interop.ase_test interop.h5md_readers_test interop.vtk_files_test interop.mdanalysis_msd_test PROPERTIES LABELS interop SKIP_RETURN_CODE 77)

# kin's frame stream read by a Python reader written from DESIGN.md alone (numpy).
add_test(NAME formats.kin_stream_python COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/kin_stream_reader.py ${KIN_TOOLS_DIR})
set_tests_properties(formats.kin_stream_python PROPERTIES LABELS tools SKIP_RETURN_CODE 77)

# examples/cluster for real: a one-node Slurm cluster (as root) and GNU parallel; skipped (77)
# where they cannot run.
foreach(script slurm_test parallel_test)
  add_test(NAME cluster.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/${script}.sh ${KIN_TOOLS_DIR})
  set_tests_properties(cluster.${script} PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# find_package(kin) from an outside project against an install in a temporary prefix.
add_test(NAME find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/find-package/run.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/find-package ${CMAKE_COMMAND})
set_tests_properties(find_package PROPERTIES LABELS install)

# The paper reproduction's Makefile on its tiny profile, end to end.
add_test(NAME paper.tiny COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper/run.sh ${KIN_TOOLS_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(paper.tiny PROPERTIES LABELS paper SKIP_RETURN_CODE 77 TIMEOUT 900)
# The same with the flows from LAMMPS on 2 MPI ranks (examples/paper/lammps), and the LAMMPS
# contact law's restitution in a binary collision. (The agreement of LAMMPS's and kin-shear's
# flows at the quick size over 30 strains takes 40 minutes: make -C examples/paper agreement, not a
# test.)
add_test(NAME paper.tiny_lammps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper/run.sh ${KIN_TOOLS_DIR} ${PROJECT_SOURCE_DIR} lammps)
set_tests_properties(paper.tiny_lammps PROPERTIES LABELS paper SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2)
add_test(NAME lammps.collision COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/collision_test.sh)
set_tests_properties(lammps.collision PROPERTIES LABELS interop SKIP_RETURN_CODE 77)

# Golden outputs of the tools and the DEM's reference frames, byte for byte (`make golden`
# rewrites them when a change means to move them).
foreach(cases tools dem)
  add_test(NAME golden.${cases} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/run.sh ${KIN_TOOLS_DIR}
                                        ${CMAKE_CURRENT_SOURCE_DIR}/golden/${cases}.cases)
  set_tests_properties(golden.${cases} PROPERTIES LABELS golden)
endforeach()

# Hostile input and faults: malformed and contradictory files, absurd options, damaged
# checkpoints, signals, outputs onto devices and pipes.
foreach(script outputs_test data_loss_test crashes_test silent_test traps_test checkpoint_test readers_test options_test analyses_test
               frames_test rates_test merges_test output_rules_test time_axis_test)
  add_test(NAME hostile.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile/${script}.sh ${KIN_TOOLS_DIR})
  set_tests_properties(hostile.${script} PROPERTIES LABELS tools)
endforeach()
add_test(NAME hostile.h5md_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile/h5md_test.py ${KIN_TOOLS_DIR})
set_tests_properties(hostile.h5md_test PROPERTIES LABELS tools SKIP_RETURN_CODE 77)

# The Python module (label python: the AddressSanitizer build has no module), pytest over it
# against the tools as built, each file a test; and its install into a temporary prefix.
if(TARGET kin_python)
  foreach(file test_frames test_analyses test_statistics test_shear test_examples)
    add_test(NAME python.${file} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}.py)
    set_tests_properties(python.${file} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KIN_TOOLS=${KIN_TOOLS_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  add_test(NAME python.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/install_test.sh ${CMAKE_BINARY_DIR}
           ${CMAKE_COMMAND} ${KIN_PYTHON_INSTALL_DIR})
  set_tests_properties(python.install PROPERTIES LABELS "python;install")
endif()
