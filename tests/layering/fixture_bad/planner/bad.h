// Deliberate layering violation: the self-test `layering_detects_violation`
// expects cmake/check_layering.cmake to reject this file (planner may not
// include sim). Excluded from the real scan.
#pragma once

#include "sim/world.h"
