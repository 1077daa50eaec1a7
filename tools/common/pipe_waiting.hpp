#pragma once
// How a tool's idle threads wait when it is one stage of a pipeline.

namespace kin::tools {

// When stdin or stdout is a pipe and OMP_WAIT_POLICY is unset, the tool starts again (the
// same program and arguments) with OMP_WAIT_POLICY=passive: libgomp reads it once, when it is
// loaded, before main. Returns only if it did not (no pipe, the user chose a policy, or the
// exec failed, in which case the tool runs as it is).
void wait_passively_in_pipelines(char** argv);

}  // namespace kin::tools
