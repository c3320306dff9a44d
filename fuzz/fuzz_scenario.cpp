// libFuzzer harness: the scenario loader (app/loader/scenario_loader.h), its sensors and recognizer
// sections, and the check of the sensors against the home the scenario names.
//
// The bytes are a scenario file that sits in scenarios/peis-home/ (never written:
// load_scenario_text), so `home: ../homes/peis-home.yaml` names the real home. When the scenario
// loads and its home does too, the sensors are checked against it (check_scenario_sensors). The
// problem it names is not grounded here (fuzz_problem covers that). Diagnostics are normal; a
// crash, a sanitizer report or an escaping exception is a finding.
#include <cstdint>
#include <string>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "fuzz/mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cohabit::planner::Diagnostics diags;
  const auto scenario =
      cohabit::app::load_scenario_text(COHABIT_SOURCE_DIR "/scenarios/peis-home/fuzz-input.yaml", text, diags);
  if (!scenario) return 0;
  cohabit::planner::Diagnostics home_diags;
  if (const auto home = cohabit::app::load_home_file(scenario->home, home_diags))
    (void)cohabit::app::check_scenario_sensors(*scenario, *home, diags);
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return cohabit::fuzz::custom_mutate(data, size, max_size, seed, true);
}
