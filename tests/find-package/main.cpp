// Writes a frame with kin::formats and reads it back through an installed kin.
#include <cstdio>

#include "kin/formats/format.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  kin::Frame f;
  f.resize(2);
  f.add_real("x")[1] = 0.1;
  f.add_real("y")[1] = 0.2;
  f.add_real("z")[1] = 0.3;
  auto w = kin::formats::open_writer(argv[1], kin::formats::Format::H5md);
  w->write(f);
  w->close();
  auto r = kin::formats::open_reader(argv[1]);
  kin::Frame g;
  if (!r->next(g) || !(g == f)) {
    std::puts("round trip through the installed kin failed");
    return 1;
  }
  std::puts("ok");
  return 0;
}
