// Entry point of the `cohabit` command-line program: builds the CLI11 app from the subcommands
// declared in app/commands.h, parses the command line and maps every outcome to an exit code of
// app/exit_codes.h (bad command lines exit 2, exceptions exit 1 with `cohabit: internal error`).
#include <CLI/CLI.hpp>

#include <malloc.h>

#include <exception>
#include <new>
#include <iostream>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace {

/// Builds the app, parses `argv` and runs the chosen subcommand.
int run(int argc, char** argv) {
  using namespace cohabit::app;
  CLI::App app{"cohabit: plans a robot's actions around a human's uncertain agenda", "cohabit"};
  app.require_subcommand(1);
  app.footer("Run `cohabit COMMAND --help` for the options of a command.\n"
             "Exit status: 0 done, 1 internal error, 2 bad input, 3 budget exhausted, 4 cannot write,\n"
             "5 an expectation failed (cohabit test).");
  int exit_code = kExitDone;
  register_check(app, exit_code);
  register_plan(app, exit_code);
  register_run(app, exit_code);
  register_generate(app, exit_code);
  register_bench(app, exit_code);
  register_sweep(app, exit_code);
  register_recognize(app, exit_code);
  register_test(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the parse error
    return code == 0 ? kExitDone : kExitBadInput;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // The planner's tables grow by doubling; with glibc's defaults every large block is a fresh
  // mmap whose pages fault in again, and freed blocks go back to the system. Keep them in the heap
  // and reuse them instead: this cut planning time by about a fifth (docs/experiments.md).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    // The last resort: every budget counts its own tables and should have stopped first.
    std::cerr << "cohabit: budget ran out: the memory of the process (an allocation failed; lower --max-memory "
                 "to stop in time, or give the process more memory)\n";
    return cohabit::app::kExitBudgetExhausted;
  } catch (const std::exception& e) {
    std::cerr << "cohabit: internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "cohabit: internal error: unknown exception\n";
  }
  return cohabit::app::kExitInternalError;
}
