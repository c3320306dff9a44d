#include "app/experiment_hooks.h"

#include "app/exit_codes.h"
#include "app/process.h"

namespace cohabit::app {

experiments::ToolRun run_tool(const std::vector<std::string>& argv, const std::string& cwd) {
  experiments::ToolRun run;
  if (argv.empty() || !find_on_path(argv.front())) return run;
  const ProcessResult r = run_process(argv, "", cwd);
  run.found = true;
  run.exit_code = r.exit_code;
  run.error_text = r.error_text;
  return run;
}

int exit_code(experiments::Outcome outcome) {
  switch (outcome) {
    case experiments::Outcome::Done:
      return kExitDone;
    case experiments::Outcome::BadInput:
      return kExitBadInput;
    case experiments::Outcome::BudgetExhausted:
      return kExitBudgetExhausted;
    case experiments::Outcome::OutputError:
      return kExitOutputError;
  }
  return kExitInternalError;
}

}  // namespace cohabit::app
