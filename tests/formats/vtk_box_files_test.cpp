// The box files beside VTK data: found by the names LIGGGHTS and kin give them, taken as boxes
// (not frames) among the inputs, and periodic only where a file says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "kin/formats/series.hpp"
#include "support/io.hpp"
#include "support/random_frame.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// dump_custom_vtk.cpp (LIGGGHTS-PUBLIC): 'post/dump*.vtp' writes post/dump1000.vtp and
// post/dumpboundingBox_1000.vtr ('u' for a triclinic box); without a '*', <stem>_boundingBox.
TEST(VtkBoxFiles, AreLookedForUnderLiggghtsAndKinNames) {
  const auto names = formats::vtk_box_file_names("post/dump1000.vtp");
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "post/dumpboundingBox_1000.vtr");
  EXPECT_TRUE(contains(names, "post/dumpboundingBox_1000.vtu"));
  EXPECT_TRUE(contains(names, "post/dump1000_boundingBox.vtr"));
  EXPECT_TRUE(contains(names, "post/dump1000_boundingBox.vtu"));
  // The '*' anywhere in the name: every run of digits is a candidate, the last first; a padded
  // step keeps its zeros; parallel files' boxes are .pvtr/.pvtu; legacy files keep .vtk.
  const auto two = formats::vtk_box_file_names("run2/shear7_0001000.pvtp");
  EXPECT_EQ(two.front(), "run2/shear7_boundingBox_0001000.pvtr");
  EXPECT_TRUE(contains(two, "run2/shearboundingBox_7_0001000.pvtu"));
  EXPECT_FALSE(contains(two, "run2/shear7_boundingBox_0001000.vtr"));
  EXPECT_EQ(formats::vtk_box_file_names("a/1000_particles.vtu").front(), "a/boundingBox_1000_particles.vtr");
  EXPECT_TRUE(contains(formats::vtk_box_file_names("p5.vtk"), "pboundingBox_5.vtk"));
  // (digits in a folder's name are not the step's)
  for (const auto& name : formats::vtk_box_file_names("run2/d.vtp"))
    EXPECT_EQ(name.find("runboundingBox_"), std::string::npos) << name;
  EXPECT_EQ(formats::vtk_box_file_names("run2/d.vtp").front(), "run2/d_boundingBox.vtr");
}

// YADE's VTKRecorder: <fileName>spheres.<iter>.vtu and its cell, <fileName>pericell.<iter>.vtu.
TEST(VtkBoxFiles, OfYadeAreItsCell) {
  EXPECT_EQ(formats::vtk_box_file_names("out/yade-spheres.900.vtu").front(), "out/yade-pericell.900.vtu");
  EXPECT_EQ(formats::box_file_stem("out/yade-pericell.900.vtu"), "out/yade-spheres.900");
  std::size_t dropped = 0;
  EXPECT_EQ(formats::without_box_files(
                {"y-spheres.0.vtu", "y-pericell.0.vtu", "y-spheres.100.vtu", "y-pericell.100.vtu"}, dropped),
            (std::vector<std::string>{"y-spheres.0.vtu", "y-spheres.100.vtu"}));
  EXPECT_FALSE(formats::box_file_stem("out/spheres.vtu"));
}

TEST(VtkBoxFiles, NameTheirDataFile) {
  EXPECT_EQ(formats::box_file_stem("post/dumpboundingBox_1000.vtr"), "post/dump1000");
  EXPECT_EQ(formats::box_file_stem("post/dump1000_boundingBox.vtu"), "post/dump1000");
  EXPECT_EQ(formats::box_file_stem("a/boundingBox_1000_particles.pvtr"), "a/1000_particles");
  EXPECT_FALSE(formats::box_file_stem("post/boundingBox_x.vtr"));
  EXPECT_FALSE(formats::box_file_stem("post/dump1000.vtp"));
  EXPECT_FALSE(formats::box_file_stem("boundingBox_1/dump.vtp"));
}

// A shell glob 'post/dump*' names the data and the box files: the boxes are not frames.
TEST(VtkBoxFiles, AmongTheInputsAreBoxesNotFrames) {
  std::size_t dropped = 0;
  const auto kept =
      formats::without_box_files({"post/dump1000.vtp", "post/dump2000.vtp", "post/dumpboundingBox_1000.vtr",
                                  "post/dumpboundingBox_2000.vtr", "post/dump2000_boundingBox.vtu"},
                                 dropped);
  EXPECT_EQ(kept, (std::vector<std::string>{"post/dump1000.vtp", "post/dump2000.vtp"}));
  EXPECT_EQ(dropped, 3U);
  // A box file whose data file is not given stays an input (and the reader says what it is).
  EXPECT_EQ(formats::without_box_files({"post/dumpboundingBox_3000.vtr"}, dropped).size(), 1U);
}

// kin writes the periodic axes into its VTK files (field pbc): they come back; the same file's
// box file alone (as LIGGGHTS writes it: extents) gives no periodic axis.
TEST(VtkBoxFiles, ArePeriodicOnlyWhereAFileSaysSo) {
  test::TempDir dir;
  Frame f = test::random_frame({.dim = 3, .tilted = false, .n = 30, .seed = 5});
  f.box.periodic = {true, false, true};
  const std::string path = dir.file("k1000.vtp");
  test::write_all(path, formats::Format::Vtk, {f});
  const auto back = test::read_all(path);
  ASSERT_EQ(back.size(), 1U);
  EXPECT_EQ(back[0].box.periodic, f.box.periodic);
  EXPECT_EQ(back[0].box.lengths, f.box.lengths);
  // The box file under LIGGGHTS's series name, beside a data file without kin's field.
  namespace fs = std::filesystem;
  fs::rename(dir.file("k1000_boundingBox.vtr"), dir.file("kboundingBox_1000.vtr"));
  std::string text = test::read_file(path);
  const auto at = text.find("Name=\"pbc\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "Name=\"xyz\"");
  {
    std::FILE* out = std::fopen(path.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
  }
  auto reader = formats::open_reader(path);
  Frame g;
  ASSERT_TRUE(reader->next(g));
  EXPECT_EQ(g.box.lengths, f.box.lengths);
  EXPECT_EQ(g.box.periodic, (std::array<bool, 3>{false, false, false}));
  ASSERT_FALSE(reader->notes().empty());
  EXPECT_NE(reader->notes().front().find("no axis is taken as periodic"), std::string::npos) << reader->notes().front();
}

}  // namespace
}  // namespace kin
