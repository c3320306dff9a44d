// Layer 3 of the activity recognizer: which predefined agenda the human follows, where in it they
// are, what comes next and when, and which activities have just ended.
//
// This is the estimate the planner starts from (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "Plan
// recognition module": "the forecast of the future actions that the human will perform and the
// detection of completion of recognized activities").
//
// Data flow. Built once from a library of agendas (sequences of activities with nominal
// durations) over an activity alphabet. Then, once per time slice (one simulated minute),
// update() takes a vector of per-activity likelihoods p(observations of the slice | activity)
// from layer 2 and runs one step of the forward filter of an explicit-duration HMM (a hidden
// semi-Markov model) whose hidden state is (agenda, step, minutes spent in the step), plus an
// absorbing "done" state per agenda. After each update:
//   - posterior_agendas() / possible_agendas(): P(agenda | evidence so far);
//   - forecast() / forecasts(): per agenda, its current step and the remaining activities with
//     expected start and end times (minutes from now): the planner's initial belief situation;
//   - new_completions() / completions(): "activity X has ended" events, each emitted once, with
//     the estimated minute it ended: the observation literals the executor gives the policy.
//
// The input is a likelihood, not a posterior: this layer multiplies it into its own prior over
// steps, so a layer-2 filtered posterior should first be divided by layer 2's predicted activity
// distribution (what remains is proportional to the slice's likelihood). Only ratios between
// activities matter; the vector's scale is irrelevant. Deterministic: no randomness anywhere.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cohabit::recognition {

/// One activity of an agenda and how long it nominally lasts.
struct Step {
  std::string activity;        ///< a name of the activity alphabet
  double nominal_minutes = 1;  ///< > 0
};

/// A predefined agenda: its name, prior weight (>= 0; the library's priors are normalised) and
/// its activities in order.
struct AgendaModel {
  std::string name;
  double prior = 1;
  std::vector<Step> steps;
};

using AgendaLibrary = std::vector<AgendaModel>;

/// The model's parameters.
struct AgendaOptions {
  /// A step of nominal duration n lasts L whole minutes with L ~ Normal(n, sigma) discretised to
  /// whole minutes, sigma = max(min_sigma, relative_sigma * n), truncated to
  /// |L - n| <= truncation_sigmas * sigma and L >= 1.
  double relative_sigma = 0.2;
  double min_sigma = 0.5;
  double truncation_sigmas = 3;
  /// In (0, 1]: the emission of a step with activity i is (1 - f) * lik[i] + f * mean(lik), i.e.
  /// with probability f the slice's evidence comes from a random activity. It bounds what a
  /// single mislabelled slice can cost, so a bad slice cannot kill the true agenda.
  double evidence_floor = 0.01;
  /// A step counts as completed once P(the human is past it) reaches this.
  double completion_threshold = 0.9;
};

/// An agenda and its posterior probability.
struct AgendaProbability {
  std::string name;
  std::size_t index = 0;  ///< in the library
  double probability = 0;
};

/// One forecast activity; times in minutes from now (the end of the last slice processed).
struct ForecastStep {
  std::size_t step = 0;  ///< index in the agenda
  std::string activity;
  double start = 0;  ///< for the current step: minus the expected minutes already spent in it
  double end = 0;    ///< for the current step: its expected remaining duration
};

/// Where the human is in one agenda, given that it is the agenda followed, and what remains.
struct AgendaForecast {
  std::string agenda;
  std::size_t index = 0;
  double probability = 0;         ///< P(agenda), renormalised when from forecasts(threshold)
  bool done = false;              ///< the agenda is most probably finished (remaining is empty)
  std::size_t current_step = 0;   ///< the MAP step given the agenda (steps.size() when done)
  double step_probability = 0;    ///< P(current_step | agenda)
  double elapsed = 0;             ///< expected minutes spent in it (since the agenda ended when done)
  std::vector<ForecastStep> remaining;  ///< current step first, then the rest at their mean durations
  /// [r]: P(the current step ends r whole minutes from now), over the minutes-spent posterior and
  /// the step's duration model; sums to 1. Empty when done. What the monitor plans with: the
  /// remaining duration as a distribution, not its mean (docs/planner.md D2).
  std::vector<double> left;
};

/// "The human has completed `activity`": emitted once per step of the agendas (steps shared by
/// agendas with the same activity prefix are one event), parents before children.
struct CompletionEvent {
  std::string activity;
  std::size_t step = 0;              ///< its index in the agendas below
  double end_minute = 0;             ///< the estimated minute it ended (absolute)
  double detected_minute = 0;        ///< now() when it was emitted
  double probability = 0;            ///< P(past this step) when emitted
  std::vector<std::string> agendas;  ///< the agendas that start with this activity prefix
};

/// The forward filter over (agenda, step, minutes in step).
class AgendaRecognizer {
 public:
  /// `activities`: the alphabet; update() vectors are indexed like it. Problems (unknown
  /// activities, bad durations or priors, duplicate names, bad options) go to errors(); an agenda
  /// with an error is left out (probability 0). The filter starts at `start_minute` with every
  /// agenda about to begin its first step.
  AgendaRecognizer(AgendaLibrary library, std::vector<std::string> activities, AgendaOptions options = {},
                   double start_minute = 0);

  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }
  [[nodiscard]] bool ok() const { return errors_.empty(); }

  /// Restarts at `start_minute`, every agenda at its prior and about to begin its first step;
  /// forgets the evidence and the completions.
  void reset(double start_minute);

  /// Processes one slice: `activity_likelihood[i]` ~ p(slice's observations | activity i), >= 0,
  /// finite, one per activity (all zero counts as no information). Throws std::invalid_argument
  /// on a bad vector, std::logic_error when no agenda is valid.
  void update(const Eigen::VectorXd& activity_likelihood);

  /// The minute at the end of the last slice processed (start_minute + slices()).
  [[nodiscard]] double now() const { return start_minute_ + static_cast<double>(slices_); }
  [[nodiscard]] std::size_t slices() const { return slices_; }
  /// log p(all evidence so far), up to the likelihoods' unknown scale.
  [[nodiscard]] double log_evidence() const { return log_evidence_; }

  /// P(agenda | evidence) for every agenda of the library, in library order; sums to 1.
  [[nodiscard]] std::vector<AgendaProbability> posterior_agendas() const;
  /// The agendas with P >= threshold, most probable first, probabilities renormalised over them.
  [[nodiscard]] std::vector<AgendaProbability> possible_agendas(double threshold) const;
  /// P(step | agenda) for steps 0..n-1, then P(done | agenda) last; all zero for a dead agenda.
  [[nodiscard]] std::vector<double> step_distribution(std::size_t agenda) const;
  /// The forecast of one agenda (by library index).
  [[nodiscard]] AgendaForecast forecast(std::size_t agenda) const;
  /// The forecasts of possible_agendas(threshold), in that order and with those probabilities.
  [[nodiscard]] std::vector<AgendaForecast> forecasts(double threshold) const;
  [[nodiscard]] std::optional<std::size_t> agenda_index(std::string_view name) const;

  /// Every completion emitted since the start, in order.
  [[nodiscard]] const std::vector<CompletionEvent>& completions() const { return completions_; }
  /// The completions emitted by the last update().
  [[nodiscard]] std::span<const CompletionEvent> new_completions() const;

  [[nodiscard]] const AgendaLibrary& library() const { return library_; }
  [[nodiscard]] const std::vector<std::string>& activities() const { return activities_; }

 private:
  // One step of one agenda: its duration model and its slice of the forward message. The forward
  // mass of the states "in this step, entered at slice e" lives in a ring indexed by e mod
  // max_len: advancing a slice never moves data, and a slot is reused exactly when its old
  // occupant has reached the longest duration and left.
  struct StepState {
    std::size_t activity = 0;
    std::size_t max_len = 1;          ///< the longest duration, minutes
    std::vector<double> hazard;       ///< [d-1]: P(ends after exactly d minutes | lasted d)
    std::vector<double> remaining;    ///< [d-1]: E[minutes left | lasted d]
    double mean = 1;                  ///< E[duration]
    std::vector<double> alpha;        ///< [slot]: forward mass
    std::vector<std::ptrdiff_t> entry;  ///< [slot]: entry slice, -1 when unused
    // [slot * k + j]: expected end minute of step j < k (this step is k) given entry at that
    // slot's slice. Exact, not an approximation: future evidence depends on the past only
    // through the current state, so these never need revising after entry.
    std::vector<double> bounds;
  };
  struct AgendaState {
    bool valid = false;
    double prior = 0;  ///< normalised
    std::vector<StepState> steps;
    double done = 0;                  ///< forward mass of "finished"
    std::vector<double> done_bounds;  ///< expected end minute of each step, given done
  };
  // A node of the trie of activity prefixes: one completion event per node.
  struct PrefixNode {
    std::ptrdiff_t parent = -1;
    std::size_t activity = 0;
    std::size_t step = 0;
    std::vector<std::size_t> agendas;  ///< the agendas passing through this node
    bool emitted = false;
  };

  void build();
  void detect_completions();
  [[nodiscard]] double agenda_mass(const AgendaState& a) const;
  [[nodiscard]] double step_mass(const StepState& s) const;

  AgendaLibrary library_;
  std::vector<std::string> activities_;
  AgendaOptions options_;
  std::vector<std::string> errors_;
  std::vector<AgendaState> agendas_;
  std::vector<PrefixNode> nodes_;  ///< parents before children
  double start_minute_ = 0;
  std::size_t slices_ = 0;
  double log_evidence_ = 0;
  std::vector<CompletionEvent> completions_;
  std::size_t new_completions_from_ = 0;
};

}  // namespace cohabit::recognition
