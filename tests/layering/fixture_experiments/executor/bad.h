// Deliberate layering violation for the self-test `layering_experiments_rules`: executor sits
// below experiments and may not include it. Excluded from the real scan.
#pragma once

#include "planner/search.h"
#include "experiments/generate.h"
