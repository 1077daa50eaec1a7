#pragma once
// A run's several outputs put in place together (DESIGN.md, "Errors and data"): kin-merge
// --into writes a table a name, kin-stats a table a statistic and block. Were each renamed into
// place as it is made, a run failing on its third table would have replaced the first two.
#include <memory>

namespace kin::formats {

// While an OutputStage lives, a file written whole (a table, a frame writer's file, a VTK
// collection's pieces) is written and closed under its temporary name when its writer closes
// it, and stays there: commit() renames every one into place, in the order they were closed,
// removes what they replace (a VTK box file of the other kind), then writes the tables held
// for stdout or a pipe. Destroyed without commit() (the run failed), it removes the
// temporaries and writes nothing: every earlier file stays as it was, and stdout gets no
// table. What streams as it is made (frames to a pipe, a table over 1 MB) goes out as it
// comes. One stage at a time, on the thread that closes the writers.
class OutputStage {
 public:
  OutputStage();  // throws std::logic_error while another lives
  ~OutputStage();
  OutputStage(const OutputStage&) = delete;
  OutputStage& operator=(const OutputStage&) = delete;
  // Puts everything held in place; throws kin::Error on the first that fails (those before it
  // are in place, those after it removed).
  void commit();

  struct Held;

 private:
  std::unique_ptr<Held> held_;
};

}  // namespace kin::formats
