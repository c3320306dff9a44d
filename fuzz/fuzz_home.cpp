// libFuzzer harness: the home loader (app/loader/home_loader.h: YAML floor plan, sim::validate).
//
// The bytes are a home file (never written: load_home_text). Diagnostics are the loader's answer
// to bad input and are normal; a crash, a sanitizer report or an escaping exception (the loader
// promises never to throw) is a finding.
#include <cstdint>
#include <string>

#include "app/loader/home_loader.h"
#include "fuzz/mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cohabit::planner::Diagnostics diags;
  (void)cohabit::app::load_home_text(COHABIT_SOURCE_DIR "/scenarios/homes/fuzz-input.yaml", text, diags);
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return cohabit::fuzz::custom_mutate(data, size, max_size, seed, true);
}
