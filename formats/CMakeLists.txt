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
  src/h5md_reader.cpp
  src/h5md_writer.cpp
  src/hdf5_util.cpp
  src/lammps_dump_columns.cpp
  src/lammps_dump_reader.cpp
  src/lammps_dump_writer.cpp
  src/line_reader.cpp
  src/mercury_reader.cpp
  src/open.cpp
  src/output_check.cpp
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
target_link_libraries(formats PUBLIC kin::kin PRIVATE ZLIB::ZLIB hdf5::hdf5 OpenMP::OpenMP_CXX pugixml::pugixml PkgConfig::ZSTD)
target_compile_definitions(formats PRIVATE KIN_VERSION="${PROJECT_VERSION}")
