# The Python module: the extension kin._kin (pybind11) and the package kin around it, laid out in
# ${build}/python/kin so that PYTHONPATH=build/python imports it, and installed by `make install`
# into Debian's interpreter's site folder under the prefix (lib/python3.X/dist-packages).

set(kin_python_dir ${CMAKE_BINARY_DIR}/python/kin)
# NO_EXTRAS: without pybind11's link-time optimisation (the library code the module calls is in
# kin's static libraries, built without it; it made the link serial and slow).
pybind11_add_module(kin_python MODULE NO_EXTRAS
  src/analyses.cpp
  src/errors.cpp
  src/frames.cpp
  src/io.cpp
  src/module.cpp
  src/shear.cpp
  src/statistics.cpp
  src/strain.cpp
  src/tables.cpp)
set_target_properties(kin_python PROPERTIES OUTPUT_NAME _kin LIBRARY_OUTPUT_DIRECTORY ${kin_python_dir})
target_link_libraries(kin_python PRIVATE kin::kin kin::formats kin::sim)
target_compile_definitions(kin_python PRIVATE KIN_VERSION="${PROJECT_VERSION}")
kin_set_warnings(kin_python)
# HDF5's shared library, not the static one the tools link (top-level CMakeLists.txt): Debian's
# libhdf5.a is not position-independent and cannot go into a shared module. Named first, kept
# whether or not it looks needed there, it defines HDF5's symbols before kin_formats asks for them,
# so that no member of libhdf5.a is taken.
get_filename_component(kin_hdf5_dir ${HDF5_C_LIBRARY_hdf5} DIRECTORY)
find_library(KIN_HDF5_SHARED NAMES libhdf5.so libhdf5_serial.so PATHS ${kin_hdf5_dir} NO_DEFAULT_PATH REQUIRED)
target_link_options(kin_python BEFORE PRIVATE "LINKER:--push-state,--no-as-needed" ${KIN_HDF5_SHARED}
                    "LINKER:--pop-state")

configure_file(kin/__init__.py ${kin_python_dir}/__init__.py COPYONLY)

# kin's H5MD reader process beside the module, where the module finds it (formats/src/
# helper_process.cpp): the package is whole wherever it is put.
add_custom_target(kin_python_h5md_reader ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:kin-h5md-reader> ${kin_python_dir}/
  DEPENDS kin-h5md-reader)
add_dependencies(kin_python kin_python_h5md_reader)

set(KIN_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `make install` puts the package kin, under the prefix")
install(TARGETS kin_python LIBRARY DESTINATION ${KIN_PYTHON_INSTALL_DIR}/kin COMPONENT python)
install(FILES kin/__init__.py DESTINATION ${KIN_PYTHON_INSTALL_DIR}/kin COMPONENT python)
install(TARGETS kin-h5md-reader RUNTIME DESTINATION ${KIN_PYTHON_INSTALL_DIR}/kin COMPONENT python)
