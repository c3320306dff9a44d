// `cohabit plan PROBLEM.yaml`: load, ground and solve a problem; print the conditional plan and the
// search's figures; optionally write the policy as JSON, DOT, or an SVG/PNG picture (Graphviz).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/exit_codes.h"
#include "experiments/file_io.h"
#include "app/policy_picture.h"
#include "app/loader/yaml_loader.h"
#include "planner/explain.h"
#include "planner/policy.h"
#include "planner/search.h"

namespace cohabit::app {

namespace {

struct PlanArgs {
  std::string file;
  std::string control = "none";
  double succ = -1;
  std::string json;
  std::string dot;
  std::string svg;
  std::string png;
  std::uint64_t max_nodes = 0;
  double max_seconds = 0;
  double max_memory_mb = 0;
  bool brute_force = false;
  bool explain = false;
};


int run_plan(const PlanArgs& args) {
  // One set of budgets for grounding and search: memory counts the grounded problem and the
  // search's tables together, time runs from the start of grounding.
  const planner::Termination budget = command_budget(args.max_nodes, args.max_seconds, args.max_memory_mb);
  const auto start = std::chrono::steady_clock::now();
  planner::Diagnostics diags;
  const std::unique_ptr<planner::Problem> problem = load_grounded_problem_within(args.file, diags, budget);
  if (!problem || !diags.ok()) return report_load_failure("cohabit plan", diags);
  planner::SearchOptions opt;
  opt.use_control = args.control == "domain";
  opt.prune = !args.brute_force;
  if (args.succ >= 0) opt.success_threshold = args.succ;
  else opt.success_threshold = problem->success_threshold;
  planner::Search search(*problem, opt);
  const double grounding_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const planner::SearchStatus status =
      search.solve(remaining_budget(budget, problem->bytes_estimate(), grounding_seconds));
  const planner::Policy policy = planner::extract_policy(search);

  // An empty policy after a budget stop is no dead end: no choice at the start was finished.
  const bool none_found = policy.nodes.empty() && status == planner::SearchStatus::Budget;
  if (none_found) std::cout << "no policy found: the budget ran out before any choice at the start was evaluated\n";
  else std::cout << planner::format_plan(policy, search.space());
  char line[256];
  if (policy.nodes.empty()) {
    // No policy (a dead-end start, D6): no value or cost to give, as the JSON's null.
    std::snprintf(line, sizeof line, "value: none\ncost: none\n");
  } else {
    std::snprintf(line, sizeof line, "value: %.6f\ncost: %.6f\n", policy.root().value, policy.root().cost);
  }
  std::cout << line;
  std::snprintf(line, sizeof line, "expanded: %llu\nseconds: %.6f\nstatus: %s\n",
                static_cast<unsigned long long>(search.stats().expanded), search.stats().seconds,
                planner::to_string(status));
  std::cout << line;
  // Why the value is below the best conceivable, always (silent at the best value).
  // Within what is left of the budgets (at least a tenth of each): re-expanding costs what the
  // search did, so an unbounded diagnosis could take longer, and more memory, than the search.
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const planner::ExplainOptions within = planner::explain_within(budget, spent, problem->bytes_estimate() + search.stats().peak_bytes);
  const planner::Explanation why = none_found ? planner::Explanation{} : planner::explain(search, within);
  for (const std::string& reason : planner::explanation_summary(why)) std::cout << "why: " << reason << '\n';
  if (args.explain) std::cout << planner::explanation_detail(why);
  // The files are written under temporary names and renamed together at the end
  // (app/output_folder.h): a failure leaves none of them, not the first half.
  StagedFiles files;
  if (!args.json.empty() && !experiments::write_file_atomically(files.stage(args.json), planner::policy_json(policy, search, &why))) {
    std::cerr << args.json << ": error: cannot write the policy\n";
    return kExitOutputError;
  }
  if (!args.dot.empty() && !experiments::write_file_atomically(files.stage(args.dot), policy_dot(policy, search))) {
    std::cerr << args.dot << ": error: cannot write the policy\n";
    return kExitOutputError;
  }
  std::vector<std::string> warnings;
  for (const auto& [path, format] : {std::pair{args.svg, "svg"}, std::pair{args.png, "png"}}) {
    if (path.empty()) continue;
    const std::string staged = files.stage(path);
    const PictureResult pic = write_policy_picture(policy_dot(policy, search), staged, format);
    // The message names the file where it will be, not its temporary name.
    const std::string final_written =
        pic.fallback ? std::filesystem::path(path).replace_extension(".dot").string() : path;
    const std::string message = renamed_in(renamed_in(pic.message, pic.written, final_written), staged, path);
    if (!pic.ok) {
      std::cerr << message << "\n";
      return kExitBadInput;
    }
    if (pic.fallback) {
      files.add(pic.written, final_written);
      warnings.push_back(message);
    }
  }
  if (std::string error; !files.commit(error)) {
    std::cerr << error << '\n';
    return kExitOutputError;
  }
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  if (status != planner::SearchStatus::Budget) return kExitDone;
  std::cerr << "cohabit plan: budget ran out: " << budget_text(search.stats().stop_reason, budget)
            << " while searching: "
            << (none_found ? "no policy was found before it" : "the policy above is the best found so far") << "\n";
  return kExitBudgetExhausted;
}

}  // namespace

void register_plan(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("plan", "Plan a policy for a problem file and print it");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("PROBLEM", args->file, "problem file (YAML)")->required();
  cmd->add_option("--control", args->control, "search control: none, or domain (the problem's search-control rules)")
      ->check(CLI::IsMember({"none", "domain"}))
      ->capture_default_str();
  cmd->add_option("--succ", args->succ, "stop at the first policy with at least this value (default: the problem's success-threshold, else optimal)")
      ->check(number_check(ranges::success_degree()));
  cmd->add_option("--json", args->json, "write the policy graph as JSON to this file");
  cmd->add_option("--dot", args->dot, "write the policy graph as Graphviz DOT to this file");
  cmd->add_option("--svg", args->svg, "draw the policy graph with Graphviz into this SVG file");
  cmd->add_option("--png", args->png, "draw the policy graph with Graphviz into this PNG file");
  cmd->add_option("--max-nodes", args->max_nodes, "budget: belief situations expanded")
      ->check(whole_check(ranges::max_nodes()));
  cmd->add_option("--max-seconds", args->max_seconds, "budget: wall-clock seconds")
      ->check(number_check(ranges::max_seconds()));
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "budget: memory of grounding and search in MiB (default: half the memory available, docs/planner.md)")
      ->check(number_check(ranges::max_memory_mib()));
  cmd->add_flag("--explain", args->explain,
               "when the value is below the best conceivable, say per agenda and per dead end why (docs/planner.md)");
  cmd->add_flag("--brute-force", args->brute_force, "no pruning at all (the paper's exhaustive search)");
  cmd->footer("Exit status: 0 solved, 2 bad input, 3 a budget ran out (the best policy found so far is printed).");
  cmd->callback([args, &exit_code] { exit_code = run_plan(*args); });
}

}  // namespace cohabit::app
