#pragma once
// What frames a statistic holds (DESIGN.md: frames are identified by what they hold, not by the
// file they came from), so that a merge refuses the same frames met twice: a table given twice, a
// copy, the same part through stdin, a run's extended XYZ beside its .kinf, a Float32 VTK copy of
// a text dump. Parts of one run split by --frames or --shard hold other frames and merge; so do
// runs of other seeds over the same steps (their grains are elsewhere).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "kin/frame.hpp"

namespace kin {

// One frame as its content identifies it: step, time, grain count, a hash of its ids (the same
// whatever the rows' order; 0 for a frame without ids) and the positions of four grains (those
// whose ids hash lowest, so that a wall of fixed grains numbered first is not what is compared;
// a frame without positions gives its first real columns' values; a frame without ids, a
// table read as frames, four rows spread over it of its first six real columns).
// Two witnesses are of the same frame when step, count and ids are equal and the time (unless
// either frame has none) and positions agree to 1e-6 relative: a copy in single precision is
// the frame, a replica of another seed is not.
struct FrameWitness {
  std::int64_t step = 0;
  double time = std::numeric_limits<double>::quiet_NaN();
  std::int64_t count = 0;
  std::uint64_t ids = 0;
  std::vector<double> values;

  static FrameWitness of(const Frame& frame);
  bool same_frame(const FrameWitness& other) const;
};

class PartRecord {
 public:
  // A frame taken, in the order the frames come: consecutive frames whose steps advance by the
  // same stride make one run (a whole trajectory is one; frames of one step repeated, one run
  // too), recorded by its steps and the witnesses of its first frame and of the four steps whose
  // hash is lowest (a sample that two parts over overlapping steps likely share).
  void add(const Frame& frame);
  void add(const FrameWitness& witness);
  // Adds other's runs; throws kin::Error when both hold a frame: a step of both of runs of the
  // same grains (count and ids) whose witnesses at a step of both agree, or where no step of both
  // is witnessed (then they cannot be told apart, and are refused rather than counted twice).
  void merge(const PartRecord& other);
  bool empty() const { return runs_.empty(); }
  std::int64_t frames() const;

  // "FIRST:LAST:STRIDE[*FRAMES] [STEP t=TIME n=COUNT ids=HEX r=V/V/...] [...] | ..." (runs in
  // order; a stride of 0 is one step repeated, FRAMES times); "" when empty.
  // from_text throws kin::Error on a malformed record.
  std::string to_text() const;
  static PartRecord from_text(const std::string& text);

  friend bool operator==(const PartRecord&, const PartRecord&);

 private:
  struct Run {
    std::int64_t first = 0, last = 0, stride = 1;  // stride 0: the step `first` repeated
    std::int64_t repeats = 1;                      // with stride 0, the frames
    std::vector<FrameWitness> witnesses;           // the first frame's, then the sampled steps'
    std::int64_t frames() const { return stride == 0 ? repeats : (last - first) / stride + 1; }
  };
  // Why runs a (this part's) and b (another's) hold the same frames, or "" when they do not.
  static std::string overlap(const Run& a, const Run& b);
  std::vector<Run> runs_;
};

}  // namespace kin
