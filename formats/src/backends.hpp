#pragma once
// The format backends behind open_reader / open_writer; each lives in its own file.
#include <memory>
#include <string>
#include <vector>

#include "kin/formats/format.hpp"
#include "line_reader.hpp"

namespace kin::formats {

std::unique_ptr<Reader> make_lammps_dump_reader(std::unique_ptr<LineReader> in);
std::unique_ptr<Writer> make_lammps_dump_writer(const std::string& path);
std::unique_ptr<Reader> make_extxyz_reader(std::unique_ptr<LineReader> in);
std::unique_ptr<Writer> make_extxyz_writer(const std::string& path);
std::unique_ptr<Reader> make_table_reader(std::unique_ptr<LineReader> in);
// H5MD reads a file on disk, or an in-memory image (name used in messages).
std::unique_ptr<Reader> make_h5md_reader(const std::string& path);
std::unique_ptr<Reader> make_h5md_reader_from_memory(std::string bytes, const std::string& name);
std::unique_ptr<Writer> make_h5md_writer(const std::string& path);
// VTK XML: the bytes of the file sniffed (read whole) and its path (for the files beside it).
std::unique_ptr<Reader> make_vtk_reader(std::string bytes, const std::string& name);
std::unique_ptr<Writer> make_vtk_writer(const std::string& path);
// A text input's lines, gzip or zstd undone ('-' is stdin).
std::unique_ptr<LineReader> open_text_lines(const std::string& path);
std::unique_ptr<LineReader> open_text_lines_from_memory(std::string bytes, const std::string& name);
std::unique_ptr<Reader> make_mercury_reader(std::unique_ptr<LineReader> in);
bool looks_like_mercury(std::string_view first_line);
// The files beside a VTK data file that hold its box (<stem>_boundingBox.vtr, then .vtu).
std::vector<std::string> vtk_box_file_names(const std::string& data_path);
// The .restart beside a MercuryDPM .data file (run.data and run.data.N: run.restart).
std::string mercury_restart_path(const std::string& data_path);

}  // namespace kin::formats
