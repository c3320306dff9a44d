// Deliberate layering violation for the self-test `layering_experiments_rules`: experiments may
// not include the app (the YAML loader is injected, experiments/hooks.h). Excluded from the real
// scan.
#include "experiments/bench.h"
#include "executor/command_binding.h"
#include "app/loader/yaml_loader.h"
