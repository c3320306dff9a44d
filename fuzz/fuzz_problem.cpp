// libFuzzer harness: the problem loader (app/loader/yaml_loader.h) and grounding.
//
// The bytes are a problem file that sits in scenarios/vacuum/ (it is never written: the loader
// takes the text, load_problem_text), so `include: domain.yaml` pulls in the real vacuum domain
// and the seeds reach grounding. A loaded spec is grounded (planner/grounding.h). Diagnostics are
// the loader's and the grounder's answer to bad input and are normal; anything else (a crash, a
// sanitizer report, an exception escaping the loader, which promises never to throw) is a finding.
#include <cstdint>
#include <string>

#include "app/loader/yaml_loader.h"
#include "fuzz/mutator.h"
#include "planner/grounding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cohabit::planner::Diagnostics diags;
  const auto spec = cohabit::app::load_problem_text(COHABIT_SOURCE_DIR "/scenarios/vacuum/fuzz-input.yaml", text, diags);
  if (spec) (void)cohabit::planner::ground(*spec, diags);
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return cohabit::fuzz::custom_mutate(data, size, max_size, seed, true);
}
