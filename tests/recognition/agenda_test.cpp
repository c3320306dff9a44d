#include "recognition/agenda.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cohabit::recognition {
namespace {

const std::vector<std::string> kActivities = {"sleep", "go(livingroom)", "go(hall)", "go(bathroom)",
                                              "go(kitchen)", "go(bedroom)", "bathe", "breakfast",
                                              "relax", "read", "cook", "lunch"};

// Six morning agendas in the PEIS-Home (the paper's test run had six; A1 and A2 are Figure 8's,
// as in scenarios/peis-home/problem.yaml). They share prefixes, differ in order (A3), in a late
// step only (A4) and in a duration only at first (A6 sleeps in).
AgendaLibrary peis_library() {
  const std::vector<Step> wake = {{"sleep", 30}, {"go(livingroom)", 1}, {"go(hall)", 1}};
  const std::vector<Step> bathe = {{"go(bathroom)", 1}, {"bathe", 25}, {"go(hall)", 1}};
  const std::vector<Step> breakfast = {{"go(kitchen)", 1}, {"breakfast", 30}, {"go(hall)", 1}};
  const std::vector<Step> relax = {{"go(livingroom)", 1}, {"relax", 100}, {"go(hall)", 1}};
  const std::vector<Step> cook = {{"go(kitchen)", 1}, {"cook", 60}};
  auto cat = [](std::initializer_list<std::vector<Step>> parts) {
    std::vector<Step> out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
  };
  return {
      {"A1", 1, cat({wake, bathe, breakfast, relax, cook, {{"lunch", 46}}})},
      {"A2", 1, cat({wake, bathe, breakfast, {{"go(livingroom)", 1}, {"go(bedroom)", 1}, {"read", 98},
                                              {"go(livingroom)", 1}, {"go(hall)", 1}}, cook, {{"lunch", 46}}})},
      {"A3", 1, cat({wake, breakfast, bathe, relax, cook, {{"lunch", 46}}})},
      {"A4", 1, cat({wake, bathe, breakfast, relax, {{"go(kitchen)", 1}, {"lunch", 46}}})},
      {"A5", 1, cat({wake, bathe, cook, {{"lunch", 46}, {"go(hall)", 1}}, relax})},
      {"A6", 1, cat({{{"sleep", 90}, {"go(livingroom)", 1}, {"go(hall)", 1}}, breakfast, relax,
                     {{"go(kitchen)", 1}, {"lunch", 46}}})},
  };
}

std::size_t activity_id(const std::string& name) {
  for (std::size_t i = 0; i < kActivities.size(); ++i)
    if (kActivities[i] == name) return i;
  throw std::logic_error("no activity " + name);
}

// What the human really did: one activity per slice, and the minute each step ended.
struct Trace {
  std::vector<std::size_t> slices;
  std::vector<double> step_end;
};

// Nominal durations, or jittered uniformly by up to 10% when `rng` is given (raw draws only, so
// the traces are the same with every standard library).
Trace make_trace(const AgendaModel& agenda, std::mt19937_64* rng = nullptr) {
  Trace trace;
  for (const Step& step : agenda.steps) {
    auto minutes = static_cast<long>(std::lround(step.nominal_minutes));
    if (rng) {
      const long w = std::lround(0.1 * step.nominal_minutes);
      minutes += static_cast<long>((*rng)() % static_cast<std::uint64_t>(2 * w + 1)) - w;
    }
    for (long m = 0; m < std::max(1L, minutes); ++m) trace.slices.push_back(activity_id(step.activity));
    trace.step_end.push_back(static_cast<double>(trace.slices.size()));
  }
  return trace;
}

// Layer-2-like evidence: likelihood 0.9 for the activity shown, 0.1 shared among the others.
// With probability `noise` the slice shows a uniformly random wrong activity instead.
Eigen::VectorXd evidence(std::size_t truth, double noise = 0, std::mt19937_64* rng = nullptr) {
  const auto n = static_cast<Eigen::Index>(kActivities.size());
  std::size_t shown = truth;
  if (rng && static_cast<double>((*rng)() >> 11) * 0x1.0p-53 < noise)
    shown = (truth + 1 + (*rng)() % (kActivities.size() - 1)) % kActivities.size();
  Eigen::VectorXd lik = Eigen::VectorXd::Constant(n, 0.1 / static_cast<double>(n - 1));
  lik[static_cast<Eigen::Index>(shown)] = 0.9;
  return lik;
}

double p_of(const AgendaRecognizer& r, std::size_t agenda) { return r.posterior_agendas()[agenda].probability; }

// The first slice at which `a`'s nominal timeline differs from every other agenda's.
std::size_t divergence(const AgendaLibrary& lib, std::size_t a) {
  const Trace mine = make_trace(lib[a]);
  std::size_t last = 0;
  for (std::size_t b = 0; b < lib.size(); ++b) {
    if (b == a) continue;
    const Trace other = make_trace(lib[b]);
    std::size_t t = 0;
    while (t < mine.slices.size() && t < other.slices.size() && mine.slices[t] == other.slices[t]) ++t;
    last = std::max(last, t);
  }
  return last;
}

TEST(AgendaRecognizer, NoiselessTracePicksTheTrueAgendaOnceItDiverges) {
  const AgendaLibrary lib = peis_library();
  for (std::size_t a = 0; a < lib.size(); ++a) {
    AgendaRecognizer rec(lib, kActivities);
    ASSERT_TRUE(rec.ok()) << rec.errors().front();
    const Trace trace = make_trace(lib[a]);
    const std::size_t split = divergence(lib, a);
    // A6 differs by sleeping longer, which only shows once a 30-minute sleep would have been
    // unusually long; the others differ in an activity and must switch at once.
    const std::size_t slack = lib[a].name == "A6" ? 15 : 2;
    std::size_t identified = 0;
    for (std::size_t t = 0; t < trace.slices.size(); ++t) {
      rec.update(evidence(trace.slices[t]));
      if (!identified && p_of(rec, a) > 0.95) identified = t + 1;
      if (t + 1 >= split + slack) {
        ASSERT_GT(p_of(rec, a), 0.95) << lib[a].name << " at slice " << t;
      }
    }
    std::printf("[ agenda   ] %s: timelines diverge at minute %zu, P > 0.95 from minute %zu\n",
                lib[a].name.c_str(), split, identified);
  }
}

TEST(AgendaRecognizer, SharedPrefixStaysAtThePriorsThenSwitches) {
  AgendaLibrary lib = peis_library();
  lib.resize(2);  // A1 and A2: the same first ten steps (92 minutes)
  lib[0].prior = 0.6;
  lib[1].prior = 0.4;
  for (std::size_t truth : {0U, 1U}) {
    for (double noise : {0.0, 0.2}) {
      std::mt19937_64 rng(7);
      AgendaRecognizer rec(lib, kActivities);
      const Trace trace = make_trace(lib[truth]);
      const std::size_t split = divergence(lib, truth);
      ASSERT_EQ(split, 92U);
      double max_drift = 0;
      for (std::size_t t = 0; t < trace.slices.size(); ++t) {
        rec.update(evidence(trace.slices[t], t < split ? noise : 0.0, &rng));
        if (t < split) {
          // Exactly the priors without noise. With noise, a slice showing (say) `read` does
          // favour the sliver of A2 mass already past the prefix, but only by a sliver.
          ASSERT_NEAR(p_of(rec, 0), 0.6, noise > 0 ? 0.02 : 1e-9) << "slice " << t;
          max_drift = std::max(max_drift, std::abs(p_of(rec, 0) - 0.6));
        } else if (t >= split + 1) {
          ASSERT_GT(p_of(rec, truth), 0.95) << "slice " << t;
        }
      }
      std::printf("[ agenda   ] truth %s, noise %.0f%% in the prefix: |P(A1) - 0.6| <= %.2g there\n",
                  lib[truth].name.c_str(), 100 * noise, max_drift);
    }
  }
}

TEST(AgendaRecognizer, AccuracyDegradesGracefullyWithNoise) {
  const AgendaLibrary lib = peis_library();
  std::printf("[ agenda   ] noise  MAP right at end  mean P(true) at end  mean minutes to P(true)>0.95 after divergence\n");
  double previous_accuracy = 1.0;
  for (int percent : {0, 10, 20, 30, 50, 70}) {
    int right = 0, identified = 0;
    double p_true = 0, delay = 0;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      std::mt19937_64 rng(seed);
      const std::size_t a = seed % lib.size();
      const Trace trace = make_trace(lib[a], &rng);
      AgendaRecognizer rec(lib, kActivities);
      std::size_t first_sure = 0;  // the start of the last run of slices with P(true) > 0.95
      for (std::size_t t = 0; t < trace.slices.size(); ++t) {
        rec.update(evidence(trace.slices[t], percent / 100.0, &rng));
        if (p_of(rec, a) <= 0.95) first_sure = t + 1;
      }
      const auto post = rec.posterior_agendas();
      const auto map = std::max_element(post.begin(), post.end(), [](auto& x, auto& y) {
        return x.probability < y.probability;
      });
      right += map->index == a;
      p_true += post[a].probability;
      if (first_sure < trace.slices.size()) {
        ++identified;
        delay += static_cast<double>(first_sure) - static_cast<double>(divergence(lib, a));
      }
    }
    const double accuracy = right / 100.0;
    std::printf("[ agenda   ] %3d%%   %5.2f             %5.3f                %6.1f (%d of 100 traces)\n", percent,
                accuracy, p_true / 100, identified ? delay / identified : NAN, identified);
    if (percent == 0) {
      EXPECT_EQ(right, 100);
    }
    if (percent <= 10) {
      EXPECT_GE(accuracy, 0.9);
    }
    if (percent <= 30) {
      EXPECT_GE(accuracy, 0.8);
    }
    EXPECT_LE(accuracy, previous_accuracy + 0.05) << "more noise, not better";  // a little sampling slack
    previous_accuracy = accuracy;
  }
}

TEST(AgendaRecognizer, ForecastsTheRemainingActivities) {
  const AgendaLibrary lib = peis_library();
  AgendaRecognizer rec(lib, kActivities, {}, 480);  // 8 am
  const Trace trace = make_trace(lib[0]);
  EXPECT_EQ(rec.forecast(0).remaining.size(), lib[0].steps.size()) << "before any slice: everything";
  // Sleep: 10 minutes in; bathe (step 4, starts at minute 33): 10 minutes in; relax (step 10,
  // starts at 92): 40 minutes in.
  for (auto [step, k] : {std::pair<std::size_t, std::size_t>{0, 10}, {4, 10}, {10, 40}}) {
    rec.reset(480);
    const auto start = static_cast<std::size_t>(step == 0 ? 0.0 : trace.step_end[step - 1]);
    for (std::size_t t = 0; t < start + k; ++t) rec.update(evidence(trace.slices[t]));
    EXPECT_DOUBLE_EQ(rec.now(), 480.0 + static_cast<double>(start + k));
    const AgendaForecast f = rec.forecast(0);
    ASSERT_EQ(f.current_step, step);
    EXPECT_GT(f.step_probability, 0.99);
    EXPECT_NEAR(f.elapsed, static_cast<double>(k), 0.5);
    ASSERT_EQ(f.remaining.size(), lib[0].steps.size() - step);
    EXPECT_EQ(f.remaining[0].activity, lib[0].steps[step].activity);
    EXPECT_NEAR(f.remaining[0].start, -static_cast<double>(k), 0.5);
    EXPECT_NEAR(f.remaining[0].end, lib[0].steps[step].nominal_minutes - static_cast<double>(k), 1.0);
    for (std::size_t i = 1; i < f.remaining.size(); ++i) {
      EXPECT_DOUBLE_EQ(f.remaining[i].start, f.remaining[i - 1].end);
      EXPECT_NEAR(f.remaining[i].end - f.remaining[i].start, lib[0].steps[step + i].nominal_minutes, 0.3);
    }
  }
  // The planner's view: the possible agendas, renormalised, each with its forecast.
  const auto possible = rec.forecasts(0.01);
  ASSERT_FALSE(possible.empty());
  EXPECT_EQ(possible[0].agenda, "A1");
  double sum = 0;
  for (const auto& f : possible) sum += f.probability;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

// The distribution of the minutes the current step has left: a distribution (sums to 1), whose
// mean is the forecast's expected remaining duration, and which follows the step's duration
// model: 40 minutes into a relax of nominal 100 (sigma 20, truncated at 3 sigma: 40..160) the
// end is 0..120 minutes away, most of it within a sigma of 60.
TEST(AgendaRecognizer, ForecastsTheMinutesLeftAsADistribution) {
  const AgendaLibrary lib = peis_library();
  AgendaRecognizer rec(lib, kActivities, {}, 480);
  const Trace trace = make_trace(lib[0]);
  const AgendaForecast before = rec.forecast(0);
  double sum0 = 0, mean0 = 0;
  for (std::size_t r = 0; r < before.left.size(); ++r) {
    sum0 += before.left[r];
    mean0 += static_cast<double>(r) * before.left[r];
  }
  EXPECT_NEAR(sum0, 1.0, 1e-9) << "before any slice: the first step's whole duration";
  EXPECT_NEAR(mean0, 30.0, 0.5);
  const auto start = static_cast<std::size_t>(trace.step_end[9]);
  for (std::size_t t = 0; t < start + 40; ++t) rec.update(evidence(trace.slices[t]));
  const AgendaForecast f = rec.forecast(0);
  ASSERT_EQ(f.current_step, 10u);
  double sum = 0, mean = 0, sooner = 0, later = 0, middle = 0;
  for (std::size_t r = 0; r < f.left.size(); ++r) {
    sum += f.left[r];
    mean += static_cast<double>(r) * f.left[r];
    if (r < 20) sooner += f.left[r];
    if (r > 120) later += f.left[r];
    if (r >= 40 && r <= 80) middle += f.left[r];
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_NEAR(mean, f.remaining[0].end, 1e-6) << "the same posterior as the expected remaining duration";
  // What the model says of a relax known to have lasted 40 minutes, L ~ N(100, 20) in whole
  // minutes: ends within 20 minutes, P(40 <= L < 60 | L >= 40) = 0.021; in 40..80 minutes,
  // P(80 <= L <= 120 | L >= 40) = 0.69 (the half minutes on each side included); beyond 120 only
  // by the doubt about when it began (truncated at 160).
  EXPECT_NEAR(sooner, 0.021, 0.005);
  EXPECT_LT(later, 1e-5) << "only the doubt about when relax began";
  EXPECT_NEAR(middle, 0.69, 0.02) << "a spread, not a point";
}

TEST(AgendaRecognizer, DetectsEachCompletionOnceInOrderNearTheTruth) {
  const AgendaLibrary lib = peis_library();
  for (auto [a, seed] : {std::pair<std::size_t, int>{0, -1}, {1, -1}, {5, -1}, {0, 1}, {2, 2}, {4, 3}}) {
    AgendaRecognizer rec(lib, kActivities, {}, 480);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const Trace trace = make_trace(lib[a], seed < 0 ? nullptr : &rng);  // nominal, then jittered
    std::vector<CompletionEvent> seen;
    auto run = [&](std::size_t activity) {
      rec.update(evidence(activity));
      for (const CompletionEvent& e : rec.new_completions()) seen.push_back(e);
    };
    for (std::size_t s : trace.slices) run(s);
    for (int m = 0; m < 5; ++m) run(activity_id("sleep"));  // afterwards she does something else
    EXPECT_EQ(seen.size(), rec.completions().size());
    ASSERT_EQ(seen.size(), lib[a].steps.size()) << lib[a].name << ": one event per step, no others";
    double worst_end = 0, worst_delay = 0;
    for (std::size_t k = 0; k < seen.size(); ++k) {
      worst_end = std::max(worst_end, std::abs(seen[k].end_minute - 480 - trace.step_end[k]));
      worst_delay = std::max(worst_delay, seen[k].detected_minute - 480 - trace.step_end[k]);
      EXPECT_EQ(seen[k].step, k);
      EXPECT_EQ(seen[k].activity, lib[a].steps[k].activity);
      EXPECT_NEAR(seen[k].end_minute, 480 + trace.step_end[k], 2.0) << lib[a].name << " step " << k;
      EXPECT_GE(seen[k].detected_minute, 480 + trace.step_end[k]) << "no event before the fact";
      EXPECT_LE(seen[k].detected_minute, 480 + trace.step_end[k] + 5);
      EXPECT_GE(seen[k].probability, 0.9);
      EXPECT_NE(std::find(seen[k].agendas.begin(), seen[k].agendas.end(), lib[a].name), seen[k].agendas.end());
    }
    std::printf("[ agenda   ] %s (%s durations): %zu completions, end time off by <= %.2f min, detected <= %.0f min late\n",
                lib[a].name.c_str(), seed < 0 ? "nominal" : "jittered", seen.size(), worst_end, worst_delay);
  }
}

TEST(AgendaRecognizer, LongRunsStayFinite) {
  std::mt19937_64 rng(3);
  AgendaRecognizer rec(peis_library(), kActivities);
  const Eigen::Index n = static_cast<Eigen::Index>(kActivities.size());
  for (int t = 0; t < 700; ++t) {
    Eigen::VectorXd lik(n);
    for (Eigen::Index i = 0; i < n; ++i) lik[i] = static_cast<double>(rng() % 1000) * (t % 50 == 0 ? 1e-200 : 1e-3);
    if (t % 97 == 0) lik.setZero();  // no information at all
    rec.update(lik);
  }
  double sum = 0;
  for (const auto& p : rec.posterior_agendas()) {
    ASSERT_TRUE(std::isfinite(p.probability));
    sum += p.probability;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(rec.log_evidence()));
  for (std::size_t a = 0; a < rec.library().size(); ++a)
    for (const auto& s : rec.forecast(a).remaining) ASSERT_TRUE(std::isfinite(s.end));
}

TEST(AgendaRecognizer, ReportsLibraryErrorsAndBadEvidence) {
  AgendaLibrary lib = peis_library();
  lib[1].steps[4].activity = "bath";
  lib[2].steps[0].nominal_minutes = 0;
  lib[3].name = "A1";
  lib.push_back({"empty", 1, {}});
  AgendaRecognizer rec(lib, kActivities);
  ASSERT_EQ(rec.errors().size(), 4U);
  EXPECT_EQ(rec.errors()[0], "agenda 'A2' step 5 (bath): unknown activity 'bath'");
  EXPECT_EQ(rec.errors()[1], "agenda 'A3' step 1 (sleep): nominal duration must be > 0 minutes");
  EXPECT_EQ(rec.errors()[2], "agenda 'A1': duplicate agenda name");
  EXPECT_EQ(rec.errors()[3], "agenda 'empty': no steps");
  // The good agendas still run, the broken ones have probability 0.
  rec.update(evidence(0));
  const auto post = rec.posterior_agendas();
  EXPECT_EQ(post[1].probability, 0.0);
  EXPECT_NEAR(post[0].probability + post[4].probability + post[5].probability, 1.0, 1e-12);
  EXPECT_EQ(rec.possible_agendas(0.0).size(), 3U);
  EXPECT_THROW(rec.update(Eigen::VectorXd::Ones(3)), std::invalid_argument);
  EXPECT_THROW(rec.update(Eigen::VectorXd::Constant(12, -1)), std::invalid_argument);
  EXPECT_THROW(rec.update(Eigen::VectorXd::Constant(12, NAN)), std::invalid_argument);

  AgendaRecognizer none({{"X", 1, {{"nap", 5}}}}, kActivities);
  EXPECT_FALSE(none.ok());
  EXPECT_THROW(none.update(evidence(0)), std::logic_error);
  AgendaRecognizer bad_options(peis_library(), kActivities, {.evidence_floor = 0});
  ASSERT_EQ(bad_options.errors().size(), 1U);
  EXPECT_EQ(bad_options.errors()[0], "options: evidence_floor must be in (0, 1]");
  EXPECT_EQ(bad_options.posterior_agendas().size(), 6U);
  EXPECT_EQ(bad_options.forecast(0).probability, 0.0);
  EXPECT_THROW(bad_options.update(evidence(0)), std::logic_error);
  EXPECT_EQ(rec.agenda_index("A5"), 4U);
  EXPECT_FALSE(rec.agenda_index("A9").has_value());
}

}  // namespace
}  // namespace cohabit::recognition
