#pragma once
// What a tool that reads frames includes: its input options, the frame loop, the filter
// pipeline and the physical options.
#include "common/filter.hpp"
#include "common/frame_loop.hpp"
#include "common/input_options.hpp"
#include "common/outputs.hpp"
#include "common/physics_options.hpp"
