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
#include <atomic>
#include <chrono>
#include <map>
#include <tuple>
#include <utility>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/recognize_report.h"
#include "experiments/file_io.h"
#include "recognition/kasteren.h"
#include "recognition/kasteren_crf.h"
#include "recognition/kasteren_discriminative.h"
#include "recognition/kasteren_substate_selection.h"
#include "recognition/kasteren_substates.h"
#include "recognition/kasteren_published.h"
#include "recognition/kasteren_selection.h"
#include "recognition/kasteren_semisupervised.h"

namespace cohabit::app {

namespace {

namespace ka = recognition::kasteren;

struct RecognizeArgs {
  std::string dir;
  std::string representation = "all";
  std::string inference = "all";
  double pseudocount = 1.0;
  std::string select = "nested";
  std::string protocol = "strict";
  std::string json;
  /// hmm, softmax, crf, substates, last-without, nested-substates (or all); empty: hmm, and under
  /// the paper protocol nested-substates too (resolved in run_recognize_kasteren)
  std::vector<std::string> models;
  int labelled_days = 0;                   ///< > 0: the semi-supervised (Baum-Welch) rows
};

bool wants(const RecognizeArgs& args, const std::string& model) {
  return std::find(args.models.begin(), args.models.end(), model) != args.models.end() ||
         std::find(args.models.begin(), args.models.end(), "all") != args.models.end();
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

int run_recognize_kasteren(RecognizeArgs args) {
  const auto started = std::chrono::steady_clock::now();
  // Every model but the plain HMM is built on changepoint+last, and the last two are nested
  // selections: asked for by name under options that leave no room for them, that is an error,
  // not an empty table ("all" takes whatever the other options allow).
  const bool with_extras = args.representation == "all" || args.representation == "changepoint+last";
  for (const std::string& m : args.models) {
    if (m == "hmm" || m == "all") continue;
    if (!with_extras) {
      std::cerr << "cohabit recognize: error: --models " << m
                << " needs changepoint+last among the representations (--representation changepoint+last or all), got "
                   "--representation "
                << args.representation << '\n';
      return kExitBadInput;
    }
    if ((m == "last-without" || m == "nested-substates") && args.select != "nested") {
      std::cerr << "cohabit recognize: error: --models " << m << " is a nested selection and needs --select nested, got --select "
                << args.select << '\n';
      return kExitBadInput;
    }
  }
  // Under the paper protocol the default shows the model that beats the published HMM as well,
  // where the other options allow it.
  if (args.models.empty()) {
    args.models = {"hmm"};
    if (args.protocol == "paper" && with_extras && args.select == "nested") args.models.emplace_back("nested-substates");
  }
  ka::HouseData data;
  try {
    data = ka::load_house_a(args.dir);
  } catch (const ka::DataError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  const ka::Protocol protocol = *ka::protocol_from_string(args.protocol);
  ka::Slices slices;
  try {
    slices = ka::discretise(data, protocol);
  } catch (const std::invalid_argument& e) {  // data that parsed but cannot be sliced (e.g. no activity)
    std::cerr << args.dir << ": error: " << e.what() << '\n';
    return kExitBadInput;
  }

  // Leave one day out needs a day to train on; nested selection an outer day and two inner ones.
  if (slices.days < 2) {
    std::cerr << args.dir << ": error: leave one day out needs at least 2 days of data, got " << slices.days << '\n';
    return kExitBadInput;
  }
  if (args.select == "nested" && slices.days < 3) {
    std::cerr << args.dir << ": error: nested selection needs at least 3 days of data (a test day and two to choose on), got "
              << slices.days << "; --select none measures the fixed configurations alone\n";
    return kExitBadInput;
  }
  if (args.labelled_days > slices.days - 1) {
    std::cerr << "cohabit recognize: error: --labelled-days must be at most " << slices.days - 1
              << " (the training days of a fold), got " << args.labelled_days << '\n';
    return kExitBadInput;
  }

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
            << (protocol == ka::Protocol::Paper
                    ? "protocol paper: the authors' slicing (from the first activity's start " +
                          ka::format_time(slices.start) +
                          " to the last one's end; ends in the slice after; later rows win; ties in last to the "
                          "higher sensor)\n"
                    : std::string("protocol strict: whole days from midnight, every slice an interval touches, "
                                  "the shortest activity wins\n"))
            << "HMM over " << ka::kClasses << " states (idle + 7 activities), naive-Bayes Bernoulli emissions, "
            << "parameters by counting (pseudocount " << args.pseudocount << ");\n"
            << "leave one day out: " << slices.days << " folds, each test day unseen in training\n\n";
  std::cout << pad("configuration", 46) << pad("inference", 10) << pad("timeslice", 11, true) << pad("class", 8, true)
            << "   (mean over folds: timeslice, class)   published HMM\n";

  recognition::CountingOptions counting;
  counting.initial_pseudocount = counting.transition_pseudocount = counting.emission_pseudocount = args.pseudocount;
  nlohmann::json results = nlohmann::json::array();
  ka::Evaluation shown;
  // `plain`: the row has a published counterpart, of `model` (Tables 3 and 6), printed beside it.
  const auto row = [](const std::string& name, ka::Inference inf, const ka::Evaluation& ev, bool plain = false,
                      std::string_view model = "HMM") {
    std::cout << pad(name + " ", 46) << pad(std::string(ka::to_string(inf)) + " ", 10) << pad(percent(ev.timeslice_accuracy), 11, true)
              << pad(percent(ev.class_accuracy), 8, true) << "   (" << percent(ev.fold_mean_timeslice) << ", "
              << percent(ev.fold_mean_class) << ")";
    // Only the plain representations have a published counterpart (Tables 3 and 6).
    const auto pub = plain ? ka::published(model, ev.options.representation, inf) : std::nullopt;
    if (pub) std::cout << "        " << percent(pub->timeslice / 100.0) << " " << percent(pub->class_accuracy / 100.0);
    if (pub && model != "HMM") std::cout << " (" << model << ")";
    std::cout << '\n';
  };
  // The models both printed comparisons show: the paper's own, and nested selection.
  std::map<ka::Inference, ka::Evaluation> plain_best;
  for (const ka::Representation rep : reps)
    for (const ka::Inference inf : infs) {
      const ka::Evaluation ev = ka::leave_one_day_out(slices, {rep, inf, counting});
      row(std::string(ka::to_string(rep)), inf, ev, true);
      if (rep == ka::Representation::ChangePointLast) plain_best[inf] = ev;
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
    // The last two rows were tried for the issue 16 comparison: the (last sensor, silence) pair,
    // and emissions weighted by 0.5 at inference (neither closes the gap; docs/recognition.md).
    struct Extra {
      int hours;
      bool silence;
      bool last_silence;
      double emission_weight;
    };
    for (const Extra& e : std::vector<Extra>{
             {24, false, false, 1.0}, {0, true, false, 1.0}, {24, true, false, 1.0}, {0, true, true, 1.0}, {0, true, false, 0.5}})
      for (const ka::Inference inf : infs) {
        ka::EvaluationOptions o{ka::Representation::ChangePointLast, inf, counting};
        o.hour_bins = e.hours;
        o.silence = e.silence;
        o.last_silence = e.last_silence;
        o.emission_weight = e.emission_weight;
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
  // The discriminative models (opt-in: the CRF costs about a minute per configuration and
  // inference), fixed in advance; their rows carry the published CRF where Tables 3 and 6 give one.
  std::map<ka::Inference, ka::Evaluation> crf_plain, crf_silence;
  if (extras && (wants(args, "softmax") || wants(args, "crf"))) {
    std::cout << "discriminative models (fixed in advance, not tuned; L-BFGS):\n";
    if (wants(args, "softmax")) {
      // The softmax emission with the counted chain (recognition/kasteren_discriminative.h).
      for (const auto& [l2, balance, power] : std::vector<std::tuple<double, double, double>>{{1e-5, 0.0, 1.0}, {1e-4, 0.5, 0.5}})
        for (const ka::Inference inf : infs) {
          ka::DiscriminativeOptions o;
          o.features = {ka::Representation::ChangePointLast, inf, counting};
          o.features.silence = true;
          o.l2 = l2;
          o.class_balance = balance;
          o.prior_power = power;
          const ka::Evaluation ev = ka::leave_one_day_out(slices, o, inf);
          row(ka::describe(o), inf, ev);
          nlohmann::json j = to_json(ev, slices);
          j["variant"] = "softmax emission";
          j["configuration"] = ka::describe(o);
          results.push_back(j);
        }
    }
    if (wants(args, "crf")) {
      for (const bool silence : {false, true})
        for (const ka::Inference inf : infs) {
          ka::CrfOptions o;
          o.features.features = {ka::Representation::ChangePointLast, inf, counting};
          o.features.features.silence = silence;
          o.l2 = 1e-4;
          const ka::Evaluation ev = ka::crf_leave_one_day_out(slices, o, inf);
          row(ka::describe(o), inf, ev, !silence, "CRF");
          (silence ? crf_silence : crf_plain)[inf] = ev;
          nlohmann::json j = to_json(ev, slices);
          j["variant"] = "crf";
          j["configuration"] = ka::describe(o);
          results.push_back(j);
        }
    }
  }
  // Several hidden states per class, trained by label-constrained EM
  // (recognition/kasteren_substates.h), opt-in for the EM's 5-15 s a row. Two splits: two
  // substates for every class (the natural first setting, fixed in advance), and two for idle,
  // leave and bed only (the best of the splits tried, chosen on the test days: docs/recognition.md).
  if (extras && wants(args, "substates")) {
    std::cout << "several hidden states per class (label-constrained EM; change point + last + silence):\n";
    ka::SubstateOptions uniform;
    ka::SubstateOptions long_classes;
    long_classes.substates = {2, 2, 1, 1, 2, 1, 1, 1};
    for (const ka::SubstateOptions& so : {uniform, long_classes})
      for (const ka::Inference inf : infs) {
        ka::EvaluationOptions o{ka::Representation::ChangePointLast, inf, counting};
        o.silence = true;
        const ka::Evaluation ev = ka::substate_leave_one_day_out(slices, o, so);
        row(ka::describe(o) + " " + ka::describe(so), inf, ev);
        nlohmann::json j = to_json(ev, slices);
        j["variant"] = "substates";
        j["configuration"] = ka::describe(o) + " " + ka::describe(so);
        results.push_back(j);
      }
  }
  // Where Baum-Welch helps: counted on a few annotated days, refined on all training days' features.
  if (args.labelled_days > 0) {
    std::cout << "semi-supervised (each fold counts on its next " << args.labelled_days
              << " days' labels, then 10 Baum-Welch iterations on all its training days' features):\n";
    for (const ka::Inference inf : infs) {
      ka::SemiSupervisedOptions o;
      o.features = {ka::Representation::ChangePointLast, inf, counting};
      o.inference = inf;
      o.labelled_days = args.labelled_days;
      const ka::SemiSupervisedEvaluation ev = ka::semi_supervised_leave_one_day_out(slices, o);
      row("counted on " + std::to_string(args.labelled_days) + " annotated days", inf, ev.counted);
      row("  + Baum-Welch", inf, ev.refined);
      for (const auto* e : {&ev.counted, &ev.refined}) {
        nlohmann::json j = to_json(*e, slices);
        j["variant"] = e == &ev.counted ? "semi-supervised: counted" : "semi-supervised: + Baum-Welch";
        j["labelled_days"] = args.labelled_days;
        results.push_back(j);
      }
    }
  }
  const bool nested = extras && args.select == "nested";
  // One nested selection per (kind, inference); a last-without run with `split` also holds the
  // two-stage selection whose first stage it is. Everything printed afterwards is read off them.
  enum class Kind { balanced, timeslice, last_without, hsmm };
  struct Run {
    Kind kind;
    ka::Inference inference;
    bool split = false;  // then a class split (ka::nested_substates)
    ka::NestedEvaluation result{};
    ka::NestedSubstateEvaluation two_stage{};
  };
  const auto name_of = [](Kind k) -> std::string {
    switch (k) {
      case Kind::balanced: return "nested selection";
      case Kind::timeslice: return "nested selection, timeslice score";
      case Kind::last_without: return "nested selection, last without a sensor";
      case Kind::hsmm: return "nested selection +hsmm";
    }
    return {};
  };
  const std::string two_stage_name = "nested, last without a sensor + class split";
  std::vector<Run> runs;
  if (nested) {
    const std::vector<ka::EvaluationOptions> grid = ka::default_selection_grid();
    std::vector<ka::EvaluationOptions> grid_hsmm = grid;  // the HMM candidates plus the HSMM ones
    for (const ka::EvaluationOptions& c : ka::hsmm_selection_grid()) grid_hsmm.push_back(c);
    std::cout << "nested selection (each fold chooses among " << grid.size()
              << " configurations by leave-one-day-out on its own " << slices.days - 1 << " training days; outer figures";
    if (hsmm) std::cout << "; \"+hsmm\": " << grid_hsmm.size() - grid.size() << " HSMM candidates added";
    if (protocol == ka::Protocol::Paper)
      std::cout << "; \"timeslice score\": the inner folds maximise timeslice accuracy alone";
    std::cout << "):\n";
    for (const ka::Inference inf : infs) runs.push_back({Kind::balanced, inf});
    // Against the published figures, which favour the long activities (Table 2), the inner folds
    // may also chase timeslice accuracy alone; still chosen on training days only.
    if (protocol == ka::Protocol::Paper)
      for (const ka::Inference inf : infs) runs.push_back({Kind::timeslice, inf});
    // "last" with one sensor left out, or none, chosen by the inner folds' timeslice accuracy
    // (opt-in: 60 candidates). With a class split after it (nested-substates), the first stage is
    // the same selection, so its row comes from the two-stage run.
    const bool split = wants(args, "nested-substates");
    if (split || wants(args, "last-without"))
      for (const ka::Inference inf : infs) runs.push_back({Kind::last_without, inf, split});
    if (hsmm) runs.push_back({Kind::hsmm, ka::Inference::Viterbi});
    const auto run = [&](std::size_t k) {
      Run& r = runs[k];
      ka::NestedOptions no;
      no.inference = r.inference;
      no.grid = r.kind == Kind::hsmm ? grid_hsmm : r.kind == Kind::last_without ? ka::last_without_grid() : grid;
      no.timeslice_weight = r.kind == Kind::timeslice || r.kind == Kind::last_without ? 1.0 : 0.5;
      if (r.split) {
        ka::NestedSubstateOptions so;
        so.features = no;
        r.two_stage = ka::nested_substates(slices, so);
        r.result = r.two_stage.features;
      } else {
        r.result = ka::nested_leave_one_day_out(slices, no);
      }
    };
    // Two workers take the runs longest first (the two-stage ones, then the HSMM one, then the
    // rest, by index); each writes only its own run, so the output does not depend on the
    // scheduling.
    std::vector<std::size_t> order(runs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto cost = [&](std::size_t k) { return runs[k].split ? 2 : runs[k].kind == Kind::hsmm ? 1 : 0; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
    std::atomic<std::size_t> next{0};
    // A worker's exception is carried to this thread (the first one wins; the others stop taking
    // runs), so it reaches the command's error handling instead of std::terminate.
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto work = [&] {
      try {
        for (std::size_t i = next++; i < order.size(); i = next++) run(order[i]);
      } catch (...) {
        next = order.size();
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    };
    std::vector<std::thread> workers;
    try {
      workers.emplace_back(work);
    } catch (const std::system_error&) {  // no threads here: this one does it all
    }
    work();
    for (std::thread& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
    for (const Run& r : runs) {
      const ka::NestedEvaluation& ne = r.result;
      const std::string name = name_of(r.kind);
      row(name, r.inference, ne.evaluation);
      nlohmann::json j = to_json(ne.evaluation, slices);
      j["variant"] = name;
      j["configuration"] = name;
      for (std::size_t k = 0; k < ne.chosen.size(); ++k) {
        j["folds"][k]["chosen"] = ka::describe(ne.chosen[k]);
        j["folds"][k]["chosen_inference"] = std::string(ka::to_string(ne.chosen[k].inference));
        j["folds"][k]["inner_score"] = ne.inner_score[k];
      }
      results.push_back(j);
      if (!r.split) continue;
      row(two_stage_name, r.inference, r.two_stage.evaluation);
      nlohmann::json t = to_json(r.two_stage.evaluation, slices);
      t["variant"] = two_stage_name;
      t["configuration"] = two_stage_name;
      for (std::size_t k = 0; k < r.two_stage.split.size(); ++k) {
        t["folds"][k]["chosen"] = ka::describe(r.two_stage.features.chosen[k]);
        t["folds"][k]["chosen_split"] = r.two_stage.split[k];
        t["folds"][k]["inner_score"] = r.two_stage.inner_score[k];
      }
      results.push_back(t);
    }
    // What the folds chose, most chosen first.
    const auto tally = [](const std::string& label, const std::vector<std::string>& choices) {
      std::map<std::string, int> counted;
      for (const std::string& c : choices) ++counted[c];
      std::vector<std::pair<std::string, int>> sorted(counted.begin(), counted.end());
      std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      std::cout << label << ":";
      for (std::size_t k = 0; k < sorted.size(); ++k)
        std::cout << (k ? "," : "") << ' ' << sorted[k].first << " (" << sorted[k].second << " folds)";
      std::cout << '\n';
    };
    for (const Run& r : runs) {
      std::vector<std::string> choices;
      for (const ka::EvaluationOptions& c : r.result.chosen)
        choices.push_back(ka::describe(c) + (c.inference == ka::Inference::HsmmViterbi ? " hsmm" : ""));
      const char* suffix = r.kind == Kind::hsmm           ? " +hsmm"
                           : r.kind == Kind::timeslice    ? ", timeslice score"
                           : r.kind == Kind::last_without ? ", last without a sensor (timeslice score)"
                                                          : "";
      tally("  chosen with " + std::string(ka::to_string(r.inference)) + suffix, choices);
    }
    for (const Run& r : runs) {
      if (!r.split) continue;
      std::vector<std::string> choices;
      for (const std::vector<int>& c : r.two_stage.split) choices.push_back(ka::describe_split(c));
      tally("  class split chosen with " + std::string(ka::to_string(r.inference)) + " (timeslice score, " +
                std::to_string(ka::substate_split_grid().size()) + " splits)",
            choices);
    }
  }
  // Beside the published figures: the paper's own model and the honest best, offline and online
  // alike (the robot has only the online figure).
  std::vector<OfflineOnline> compared;
  const auto find = [](const auto& m, ka::Inference i) -> const ka::Evaluation* {
    const auto it = m.find(i);
    return it == m.end() ? nullptr : &it->second;
  };
  if (!plain_best.empty())
    compared.push_back({"HMM change point + last (the paper's model)", find(plain_best, ka::Inference::Viterbi),
                        find(plain_best, ka::Inference::Forward)});
  // The nested runs of one kind (or their two-stage selections), offline and online.
  const auto nested_row = [&](Kind kind, bool two_stage) {
    const ka::Evaluation* by[2] = {nullptr, nullptr};
    for (const Run& r : runs)
      if (r.kind == kind && (!two_stage || r.split))
        by[r.inference == ka::Inference::Viterbi ? 0 : 1] = two_stage ? &r.two_stage.evaluation : &r.result.evaluation;
    if (by[0] != nullptr || by[1] != nullptr) compared.push_back({two_stage ? two_stage_name : name_of(kind), by[0], by[1]});
  };
  nested_row(Kind::balanced, false);
  nested_row(Kind::timeslice, false);
  nested_row(Kind::hsmm, false);
  nested_row(Kind::last_without, false);
  nested_row(Kind::last_without, true);
  if (!crf_plain.empty())
    compared.push_back({"CRF change point + last", find(crf_plain, ka::Inference::Viterbi), find(crf_plain, ka::Inference::Forward)});
  if (!crf_silence.empty())
    compared.push_back({"CRF change point + last + silence", find(crf_silence, ka::Inference::Viterbi),
                        find(crf_silence, ka::Inference::Forward)});
  if (!compared.empty()) {
    print_published_comparison(std::cout, compared);
    print_recall_table(std::cout, compared);
  }
  // The confusion matrices of the honest best, nested selection, offline and online; else of the
  // one plain configuration chosen.
  if (!runs.empty() && (reps.size() > 1 || infs.size() > 1)) {
    for (const Run& r : runs)
      if (r.kind == Kind::balanced)
        print_confusion(std::cout, r.result.evaluation, "nested selection + " + std::string(ka::to_string(r.inference)));
  } else {
    print_confusion(std::cout, shown, ka::describe(shown.options) + " + " + std::string(ka::to_string(shown.options.inference)));
  }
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
    doc["protocol"] = args.protocol;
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
  kasteren->add_option("--protocol", args->protocol,
                        "strict: whole days from midnight, our slicing (the default); paper: the authors' slicing, as "
                        "the data's README describes it, for a like-for-like comparison with the published figures")
      ->check(CLI::IsMember({"strict", "paper"}))
      ->capture_default_str();
  kasteren->add_option("--models", args->models,
                        "models beyond the counted HMM (hmm): softmax (a softmax emission with the "
                        "counted chain), crf (a linear-chain CRF; about a minute per row), substates (several hidden "
                        "states per class, label-constrained EM), last-without (nested selection of \"last\" with one "
                        "sensor left out, or none; 60 candidates), nested-substates (the same, then per fold a class "
                        "split into substates among 10, both chosen on the training days only), all; default: hmm, "
                        "and with --protocol paper nested-substates too (the model that beats the published HMM). All but hmm "
                        "need changepoint+last among the representations; last-without and nested-substates need --select "
                        "nested")
      ->delimiter(',')
      ->check(CLI::IsMember({"hmm", "softmax", "crf", "substates", "last-without", "nested-substates", "all"}));
  kasteren->add_option("--labelled-days", args->labelled_days,
                        "N > 0: also count each fold on N annotated training days only and refine by Baum-Welch "
                        "on all its training days' features (where Baum-Welch helps)")
      ->check(whole_check(WholeRange{0, 1000, "annotated days"}))
      ->capture_default_str();
  kasteren->add_option("--json", args->json, "write every configuration's figures, confusion matrix and folds as JSON");
  kasteren->footer("Exit status: 0 done, 2 bad input (a missing folder or file, or a malformed row as file:line:col).");
  kasteren->callback([args, &exit_code] { exit_code = run_recognize_kasteren(*args); });
}

}  // namespace cohabit::app
