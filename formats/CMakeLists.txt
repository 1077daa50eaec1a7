kin_library(formats EXPORT_NAME formats OUTPUT_NAME kin_formats SOURCES
  src/backend_table.cpp
  src/atomic_file.cpp
  src/box_codec.cpp
  src/box_override.cpp
  src/byte_sink.cpp
  src/byte_source.cpp
  src/extxyz_header.cpp
  src/extxyz_reader.cpp
  src/extxyz_writer.cpp
  src/h5md_child_reader.cpp
  src/h5md_reader.cpp
  src/h5md_writer.cpp
  src/hdf5_util.cpp
  src/helper_process.cpp
  src/kin_stream_reader.cpp
  src/kin_stream_writer.cpp
  src/lammps_dump_columns.cpp
  src/lammps_dump_reader.cpp
  src/lammps_dump_writer.cpp
  src/line_reader.cpp
  src/mercury_reader.cpp
  src/open.cpp
  src/output_check.cpp
  src/output_stage.cpp
  src/row_parser.cpp
  src/frame_source.cpp
  src/series.cpp
  src/table_header.cpp
  src/table_reader.cpp
  src/table_text.cpp
  src/temporaries.cpp
  src/text_file.cpp
  src/text_cells.cpp
  src/vector_names.cpp
  src/vtk_data.cpp
  src/vtk_reader.cpp
  src/vtk_writer.cpp
  src/zstd_source.cpp
)
target_link_libraries(formats PUBLIC kin::kin ${CMAKE_DL_LIBS} PRIVATE ZLIB::ZLIB hdf5::hdf5 OpenMP::OpenMP_CXX pugixml::pugixml PkgConfig::ZSTD)
target_compile_definitions(formats PRIVATE KIN_VERSION="${PROJECT_VERSION}" KIN_INSTALL_BINDIR="${CMAKE_INSTALL_FULL_BINDIR}")

# kin's H5MD reader process (formats/src/h5md_channel.hpp): H5MD is read in it, so that libhdf5's
# crashes and loops on damaged files are an error about the file. Built beside the tools and
# installed with them; the Python module keeps a copy beside itself (python/CMakeLists.txt).
add_executable(kin-h5md-reader helper/kin-h5md-reader.cpp)
target_include_directories(kin-h5md-reader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kin-h5md-reader PRIVATE formats)
target_compile_definitions(kin-h5md-reader PRIVATE KIN_VERSION="${PROJECT_VERSION}")
set_target_properties(kin-h5md-reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
kin_set_warnings(kin-h5md-reader)
install(TARGETS kin-h5md-reader RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
