// `cohabit recognize kasteren DIR`: measure the activity HMM (recognition/, layer 2) on the van
// Kasteren House A data set with the usual protocol: 60 s slices, leave one day out, timeslice and
// class accuracy, for every chosen sensor representation and inference; then changepoint+last with
// the extra hour and silence features (fixed in advance), and nested selection (each fold chooses
// features and pseudocounts by an inner leave-one-day-out on its training days only,
// recognition/kasteren_selection.h), and, with Viterbi chosen, the explicit-duration (HSMM) rows
// and a nested selection with HSMM candidates added; then the confusion matrix of the honest best, nested
// selection with Viterbi (or of the one plain configuration chosen, or of changepoint+last with
// Viterbi under --select none).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "experiments/file_io.h"
#include "recognition/kasteren.h"
#include "recognition/kasteren_selection.h"

namespace cohabit::app {

namespace {

namespace ka = recognition::kasteren;

struct RecognizeArgs {
  std::string dir;
  std::string representation = "all";
  std::string inference = "all";
  double pseudocount = 1.0;
  std::string select = "nested";
  std::string json;
};

std::string percent(double x) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%5.1f%%", 100.0 * x);
  return buf;
}

std::string pad(const std::string& s, std::size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

/// The confusion matrix with class names, per-class accuracy and the two figures under it.
void print_confusion(const ka::Evaluation& ev, int days, bool nested) {
  static const std::vector<std::string> kShort{"idle", "leave", "toilet", "shower", "bed", "breakf", "dinner", "drink"};
  std::cout << "\nconfusion matrix, " << (nested ? std::string("nested selection") : ka::describe(ev.options)) << " + "
            << ka::to_string(ev.options.inference) << " (rows: annotated, columns: inferred; slices of "
            << "all " << days << " test days)\n";
  std::string line = pad("", 18);
  for (const std::string& s : kShort) line += pad(s, 7, true);
  std::cout << line << pad("slices", 8, true) << pad("accuracy", 10, true) << '\n';
  for (int c = 0; c < ka::kClasses; ++c) {
    line = pad(ka::class_names()[static_cast<std::size_t>(c)], 18);
    for (int p = 0; p < ka::kClasses; ++p) line += pad(std::to_string(ev.confusion(c, p)), 7, true);
    const double acc = ev.per_class[static_cast<std::size_t>(c)];
    std::cout << line << pad(std::to_string(ev.confusion.row(c).sum()), 8, true)
              << pad(std::isnan(acc) ? "-" : percent(acc), 10, true) << '\n';
  }
  std::cout << "timeslice accuracy " << percent(ev.timeslice_accuracy) << ", class accuracy "
            << percent(ev.class_accuracy) << '\n';
}

nlohmann::json to_json(const ka::Evaluation& ev, const ka::Slices& slices) {
  nlohmann::json j;
  j["representation"] = std::string(ka::to_string(ev.options.representation));
  j["configuration"] = ka::describe(ev.options);
  j["hour_bins"] = ev.options.hour_bins;
  j["silence"] = ev.options.silence;
  j["pseudocount"] = ev.options.counting.emission_pseudocount;
  j["inference"] = std::string(ka::to_string(ev.options.inference));
  j["timeslice_accuracy"] = ev.timeslice_accuracy;
  j["class_accuracy"] = ev.class_accuracy;
  j["fold_mean_timeslice_accuracy"] = ev.fold_mean_timeslice;
  j["fold_mean_class_accuracy"] = ev.fold_mean_class;
  for (int c = 0; c < ka::kClasses; ++c) {
    const double acc = ev.per_class[static_cast<std::size_t>(c)];
    j["per_class_accuracy"][ka::class_names()[static_cast<std::size_t>(c)]] = std::isnan(acc) ? nlohmann::json() : nlohmann::json(acc);
    std::vector<int> row;
    for (int p = 0; p < ka::kClasses; ++p) row.push_back(ev.confusion(c, p));
    j["confusion"].push_back(row);
  }
  for (const ka::FoldResult& f : ev.folds)
    j["folds"].push_back({{"day", slices.day_name(f.day)},
                          {"slices", f.slices},
                          {"timeslice_accuracy", f.timeslice_accuracy},
                          {"class_accuracy", f.class_accuracy}});
  return j;
}

int run_recognize_kasteren(const RecognizeArgs& args) {
  const auto started = std::chrono::steady_clock::now();
  ka::HouseData data;
  try {
    data = ka::load_house_a(args.dir);
  } catch (const ka::DataError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  const ka::Slices slices = ka::discretise(data);

  std::vector<ka::Representation> reps;
  if (args.representation == "all") reps = ka::all_representations();
  else reps.push_back(*ka::representation_from_string(args.representation));
  std::vector<ka::Inference> infs;
  if (args.inference == "all") infs = ka::all_inferences();
  else infs.push_back(args.inference == "viterbi" ? ka::Inference::Viterbi : ka::Inference::Forward);
  // The configuration whose confusion matrix is shown: the paper's favourite unless one other was chosen.
  const ka::Representation shown_rep = reps.size() == 1 ? reps.front() : ka::Representation::ChangePointLast;
  const ka::Inference shown_inf = infs.size() == 1 ? infs.front() : ka::Inference::Viterbi;

  std::cout << "van Kasteren House A (" << args.dir << "): " << slices.days << " days from "
            << slices.day_name(0) << ", " << slices.size() << " slices of " << slices.slice_seconds << " s, "
            << data.sensors.size() << " sensor and " << data.activities.size() << " activity rows\n"
            << "HMM over " << ka::kClasses << " states (idle + 7 activities), naive-Bayes Bernoulli emissions, "
            << "parameters by counting (pseudocount " << args.pseudocount << ");\n"
            << "leave one day out: " << slices.days << " folds, each test day unseen in training\n\n";
  std::cout << pad("configuration", 34) << pad("inference", 10) << pad("timeslice", 11, true) << pad("class", 8, true)
            << "   (mean over folds: timeslice, class)\n";

  recognition::CountingOptions counting;
  counting.initial_pseudocount = counting.transition_pseudocount = counting.emission_pseudocount = args.pseudocount;
  nlohmann::json results = nlohmann::json::array();
  ka::Evaluation shown;
  const auto row = [](const std::string& name, ka::Inference inf, const ka::Evaluation& ev) {
    std::cout << pad(name, 34) << pad(std::string(ka::to_string(inf)), 10) << pad(percent(ev.timeslice_accuracy), 11, true)
              << pad(percent(ev.class_accuracy), 8, true) << "   (" << percent(ev.fold_mean_timeslice) << ", "
              << percent(ev.fold_mean_class) << ")\n";
  };
  for (const ka::Representation rep : reps)
    for (const ka::Inference inf : infs) {
      const ka::Evaluation ev = ka::leave_one_day_out(slices, {rep, inf, counting});
      row(std::string(ka::to_string(rep)), inf, ev);
      nlohmann::json j = to_json(ev, slices);
      j["variant"] = "plain";
      results.push_back(j);
      if (rep == shown_rep && inf == shown_inf) shown = ev;
    }
  // The extras on the paper's representation, each with its natural setting fixed in advance
  // (24 hour bins = the hour of day), for what each buys; not tuned.
  const bool extras = std::find(reps.begin(), reps.end(), ka::Representation::ChangePointLast) != reps.end();
  if (extras) {
    std::cout << "with extra features (fixed in advance, not tuned):\n";
    for (const auto& [hours, silence] : std::vector<std::pair<int, bool>>{{24, false}, {0, true}, {24, true}})
      for (const ka::Inference inf : infs) {
        ka::EvaluationOptions o{ka::Representation::ChangePointLast, inf, counting};
        o.hour_bins = hours;
        o.silence = silence;
        const ka::Evaluation ev = ka::leave_one_day_out(slices, o);
        row(ka::describe(o), inf, ev);
        nlohmann::json j = to_json(ev, slices);
        j["variant"] = "extra features";
        results.push_back(j);
      }
  }
  // The explicit-duration model (recognition/hsmm.h): the same emissions and features, the chain
  // an HSMM counted from the training days' segments, decoded offline. Only with Viterbi chosen.
  const bool hsmm = extras && std::find(infs.begin(), infs.end(), ka::Inference::Viterbi) != infs.end();
  if (hsmm) {
    std::cout << "explicit durations (hidden semi-Markov chain, same emissions; fixed in advance):\n";
    for (const auto& [hours, silence] : std::vector<std::pair<int, bool>>{{0, false}, {0, true}, {24, true}}) {
      ka::EvaluationOptions o{ka::Representation::ChangePointLast, ka::Inference::HsmmViterbi, counting};
      o.hour_bins = hours;
      o.silence = silence;
      const ka::Evaluation ev = ka::leave_one_day_out(slices, o);
      row(ka::describe(o), o.inference, ev);
      nlohmann::json j = to_json(ev, slices);
      j["variant"] = "explicit durations";
      results.push_back(j);
    }
  }
  const bool nested = extras && args.select == "nested";
  std::vector<std::pair<ka::Inference, ka::NestedEvaluation>> selections;
  std::vector<bool> hsmm_selected;  // per selection: with the HSMM candidates
  if (nested) {
    const std::vector<ka::EvaluationOptions> grid = ka::default_selection_grid();
    std::vector<ka::EvaluationOptions> grid_hsmm = grid;  // the HMM candidates plus the HSMM ones
    for (const ka::EvaluationOptions& c : ka::hsmm_selection_grid()) grid_hsmm.push_back(c);
    std::cout << "nested selection (each fold chooses among " << grid.size()
              << " configurations by leave-one-day-out on its own 27 training days; outer figures";
    if (hsmm) std::cout << "; \"+hsmm\": " << grid_hsmm.size() - grid.size() << " HSMM candidates added";
    std::cout << "):\n";
    // One run per inference, and one with the HSMM candidates if Viterbi is chosen; they share
    // nothing but the read-only slices. The HSMM run is the longest, so it gets a thread of its
    // own and the others share the second. Results are gathered by index, so the output does not
    // depend on the scheduling.
    struct Run {
      ka::Inference inference;
      bool with_hsmm;
      ka::NestedEvaluation result;
    };
    std::vector<Run> runs;
    for (const ka::Inference inf : infs) runs.push_back({inf, false, {}});
    if (hsmm) runs.push_back({ka::Inference::Viterbi, true, {}});
    const auto run = [&](std::size_t k) {
      ka::NestedOptions no;
      no.inference = runs[k].inference;
      no.grid = runs[k].with_hsmm ? grid_hsmm : grid;
      runs[k].result = ka::nested_leave_one_day_out(slices, no);
    };
    const auto run_range = [&](std::size_t from, std::size_t to) {
      for (std::size_t k = from; k < to; ++k) run(k);
    };
    // Thread split: the HSMM run (last) alone if there is one, else the last run alone.
    const std::size_t split = runs.size() > 1 ? runs.size() - 1 : runs.size();
    std::vector<std::thread> workers;
    try {
      if (split < runs.size()) workers.emplace_back(run_range, split, runs.size());
    } catch (const std::system_error&) {  // no threads here: run it in this one
      run_range(split, runs.size());
    }
    run_range(0, split);
    for (std::thread& w : workers) w.join();
    for (Run& r : runs) {
      const ka::Inference inf = r.inference;
      ka::NestedEvaluation ne = std::move(r.result);
      const std::string name = r.with_hsmm ? "nested selection +hsmm" : "nested selection";
      row(name, inf, ne.evaluation);
      nlohmann::json j = to_json(ne.evaluation, slices);
      j["variant"] = name;
      j["configuration"] = name;
      for (std::size_t k = 0; k < ne.chosen.size(); ++k) {
        j["folds"][k]["chosen"] = ka::describe(ne.chosen[k]);
        j["folds"][k]["chosen_inference"] = std::string(ka::to_string(ne.chosen[k].inference));
        j["folds"][k]["inner_score"] = ne.inner_score[k];
      }
      results.push_back(j);
      selections.emplace_back(inf, std::move(ne));
      hsmm_selected.push_back(r.with_hsmm);
    }
    for (std::size_t s = 0; s < selections.size(); ++s) {
      const auto& [inf, ne] = selections[s];
      std::map<std::string, int> tally;
      for (const ka::EvaluationOptions& c : ne.chosen)
        ++tally[ka::describe(c) + (c.inference == ka::Inference::HsmmViterbi ? " hsmm" : "")];
      std::vector<std::pair<std::string, int>> sorted(tally.begin(), tally.end());
      std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      std::cout << "  chosen with " << ka::to_string(inf) << (hsmm_selected[s] ? " +hsmm" : "") << ":";
      for (std::size_t k = 0; k < sorted.size(); ++k)
        std::cout << (k ? "," : "") << ' ' << sorted[k].first << " (" << sorted[k].second << " folds)";
      std::cout << '\n';
    }
    // The default configuration is the honest best: nested selection, Viterbi if it ran.
    if (reps.size() > 1 || infs.size() > 1) {
      shown = selections.front().second.evaluation;
      for (std::size_t s = 0; s < selections.size(); ++s)
        if (selections[s].first == ka::Inference::Viterbi && !hsmm_selected[s]) shown = selections[s].second.evaluation;
    }
  }
  print_confusion(shown, slices.days, nested && (reps.size() > 1 || infs.size() > 1));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char line[64];
  std::snprintf(line, sizeof line, "seconds: %.3f\n", seconds);
  std::cout << line;

  if (!args.json.empty()) {
    nlohmann::json doc;
    doc["dataset"] = "van Kasteren House A";
    doc["dir"] = args.dir;
    doc["days"] = slices.days;
    doc["slices"] = slices.size();
    doc["slice_seconds"] = slices.slice_seconds;
    doc["classes"] = ka::class_names();
    doc["pseudocount"] = args.pseudocount;
    doc["selection"] = args.select;
    doc["results"] = results;
    doc["seconds"] = seconds;
    if (!experiments::write_file_atomically(args.json, doc.dump(2) + "\n")) {
      std::cerr << args.json << ": error: cannot write the results\n";
      return kExitOutputError;
    }
  }
  return kExitDone;
}

}  // namespace

void register_recognize(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("recognize", "Measure the activity recognizer on a real data set");
  cmd->require_subcommand(1);
  CLI::App* kasteren = cmd->add_subcommand(
      "kasteren", "van Kasteren House A: HMM, 60 s slices, leave one day out, timeslice and class accuracy");
  auto args = std::make_shared<RecognizeArgs>();
  kasteren->add_option("DIR", args->dir, "folder with sensorData.txt and activitiesData.txt")->required();
  kasteren->add_option("--representation", args->representation, "sensor representation")
      ->check(CLI::IsMember({"raw", "changepoint", "last", "changepoint+last", "all"}))
      ->capture_default_str();
  kasteren->add_option("--inference", args->inference, "viterbi (offline), forward (online filtering)")
      ->check(CLI::IsMember({"viterbi", "forward", "all"}))
      ->capture_default_str();
  kasteren->add_option("--pseudocount", args->pseudocount, "Dirichlet pseudocount of the counted parameters")
      ->check(number_check(ranges::pseudocount()))
      ->capture_default_str();
  kasteren->add_option("--select", args->select,
                        "nested: also choose extra features and pseudocounts per fold by an inner leave-one-day-out "
                        "on the training days (the default shown); none: only the fixed configurations")
      ->check(CLI::IsMember({"nested", "none"}))
      ->capture_default_str();
  kasteren->add_option("--json", args->json, "write every configuration's figures, confusion matrix and folds as JSON");
  kasteren->footer("Exit status: 0 done, 2 bad input (a missing folder or file, or a malformed row as file:line:col).");
  kasteren->callback([args, &exit_code] { exit_code = run_recognize_kasteren(*args); });
}

}  // namespace cohabit::app
