// End-to-end tests of `cohabit recognize kasteren DIR`: exit codes and messages for bad input
// (missing folder, missing file, malformed row, bad flag), and, when the van Kasteren House A data
// is present, the accuracy table, the confusion matrix and the JSON file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cohabit.h"
#include "tests/recognition/kasteren_dir.h"

namespace cohabit::app {
namespace {

using testing::CliResult;
using testing::run_cohabit;
using testing::slurp;
namespace kd = recognition::testing;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// A fresh empty folder for this test process.
std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("cohabit-recognize-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(RecognizeCommand, MissingFolderIsBadInputNamingThePath) {
  const CliResult r = run_cohabit("recognize kasteren /nonexistent/kasteren-house-a");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, "/nonexistent/kasteren-house-a: error: no such folder\n");
}

TEST(RecognizeCommand, MissingFileIsBadInputNamingTheFile) {
  const std::string dir = temp_dir("empty");
  const CliResult r = run_cohabit("recognize kasteren '" + dir + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, dir + "/sensorData.txt: error: cannot open the file\n");
}

TEST(RecognizeCommand, MalformedRowIsBadInputAtItsLineAndColumn) {
  const std::string dir = temp_dir("bad");
  write(dir + "/sensorData.txt",
        "Start time\tEnd time\tID\tVal\r\n--\t--\t--\t--\r\n25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t24\t1\r\n"
        "25-Feb-2008 09:33:41\t25-Feb-2008 9:33:42\t24\t1\r\nLength: 2");
  write(dir + "/activitiesData.txt", "Start time\tEnd time\tID\r\n--\t--\t--\r\nLength: 0");
  const CliResult r = run_cohabit("recognize kasteren '" + dir + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, dir + "/sensorData.txt:4:22: error: expected an end time `DD-Mon-YYYY HH:MM:SS`\n");
}

/// A hand-made House A folder with one sensor change and one activity on each of `days` days
/// from 25 Feb 2008.
std::string few_days(const std::string& name, int days) {
  const std::string dir = temp_dir(name);
  std::string sensors = "Start time\tEnd time\tID\tVal\r\n--\t--\t--\t--\r\n";
  std::string activities = "Start time\tEnd time\tID\r\n--\t--\t--\r\n";
  for (int d = 0; d < days; ++d) {
    const std::string day = std::to_string(25 + d) + "-Feb-2008 ";
    sensors += day + "08:00:00\t" + day + "08:01:00\t24\t1\r\n";
    activities += day + "08:00:00\t" + day + "08:30:00\t13\r\n";
  }
  write(dir + "/sensorData.txt", sensors + "Length: " + std::to_string(days));
  write(dir + "/activitiesData.txt", activities + "Length: " + std::to_string(days));
  return dir;
}

TEST(RecognizeCommand, TooFewDaysAreBadInputNotACrash) {
  const std::string one = few_days("one-day", 1);
  for (const char* protocol : {"strict", "paper"}) {
    const CliResult r = run_cohabit("recognize kasteren '" + one + "' --protocol " + protocol);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, one + ": error: leave one day out needs at least 2 days of data, got 1\n")) << r.output;
  }
  // Two days: a fold to test, none left to choose on.
  const std::string two = few_days("two-days", 2);
  const CliResult r = run_cohabit("recognize kasteren '" + two + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, two + ": error: nested selection needs at least 3 days of data (a test day and two to "
                                       "choose on), got 2; --select none measures the fixed configurations alone\n"))
      << r.output;
  const CliResult fixed = run_cohabit("recognize kasteren '" + two + "' --select none --inference viterbi");
  EXPECT_EQ(fixed.code, 0) << fixed.output;
  EXPECT_TRUE(contains(fixed.output, "2 days from 25-Feb-2008")) << fixed.output;
  // Three days: every nested selection runs, the paper protocol's two-stage one included.
  const CliResult three = run_cohabit("recognize kasteren '" + few_days("three-days", 3) + "' --protocol paper");
  EXPECT_EQ(three.code, 0) << three.output;
  EXPECT_TRUE(contains(three.output, "class split chosen with forward")) << three.output;
  EXPECT_TRUE(contains(three.output, "on its own 2 training days")) << three.output;
}

TEST(RecognizeCommand, BadOptionsAreBadInput) {
  EXPECT_EQ(run_cohabit("recognize").code, 2);
  EXPECT_EQ(run_cohabit("recognize kasteren").code, 2);
  const CliResult r = run_cohabit("recognize kasteren . --representation cp");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "--representation")) << r.output;
  EXPECT_EQ(run_cohabit("recognize kasteren . --inference smoothing").code, 2);
  const CliResult model = run_cohabit("recognize kasteren . --models last-withou");
  EXPECT_EQ(model.code, 2);
  EXPECT_TRUE(contains(model.output, "--models")) << model.output;
  // Every model the help lists is accepted (the folder is what is wrong here).
  for (const char* m : {"hmm", "softmax", "crf", "substates", "last-without", "nested-substates", "all"}) {
    const CliResult ok = run_cohabit(std::string("recognize kasteren /nonexistent/kasteren-house-a --models ") + m);
    EXPECT_EQ(ok.code, 2) << m;
    EXPECT_EQ(ok.output, "/nonexistent/kasteren-house-a: error: no such folder\n") << m;
  }
  // A model asked for by name where the other options leave it no room is refused, not dropped.
  const CliResult rep = run_cohabit("recognize kasteren . --representation last --models crf");
  EXPECT_EQ(rep.code, 2);
  EXPECT_EQ(rep.output,
            "cohabit recognize: error: --models crf needs changepoint+last among the representations (--representation "
            "changepoint+last or all), got --representation last\n");
  const CliResult sel = run_cohabit("recognize kasteren . --select none --models hmm,nested-substates");
  EXPECT_EQ(sel.code, 2);
  EXPECT_EQ(sel.output,
            "cohabit recognize: error: --models nested-substates is a nested selection and needs --select nested, got "
            "--select none\n");
  EXPECT_EQ(run_cohabit("recognize kasteren . --select none --models last-without").code, 2);
  // "all" takes what the options allow: here the folder is what is wrong.
  EXPECT_EQ(run_cohabit("recognize kasteren /nonexistent/kasteren-house-a --select none --representation raw --models all").output,
            "/nonexistent/kasteren-house-a: error: no such folder\n");
}

TEST(RecognizeCommand, HelpNamesTheOptions) {
  const CliResult r = run_cohabit("recognize kasteren --help");
  EXPECT_EQ(r.code, 0);
  for (const char* part : {"--representation", "--inference", "--select", "--json", "changepoint+last"})
    EXPECT_TRUE(contains(r.output, part)) << part << "\n" << r.output;
}

TEST(RecognizeCommand, PrintsEveryConfigurationAndTheConfusionMatrix) {
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const std::string json = temp_dir("json") + "/results.json";
  const CliResult r = run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --json '" + json + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* part : {"28 days", "40320 slices", "raw ", "changepoint ", "last ", "changepoint+last ", "viterbi",
                           "forward", "changepoint+last+hour24+silence", "hsmm-viterbi", "nested selection ", "chosen with viterbi:",
                           "nested selection +hsmm", "chosen with viterbi +hsmm:",
                           "confusion matrix, nested selection + viterbi", "go to bed", "get drink",
                           "timeslice accuracy", "class accuracy", "seconds: "})
    EXPECT_TRUE(contains(r.output, part)) << part << "\n" << r.output;
  std::ifstream in(json);
  ASSERT_TRUE(in.good());
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["days"], 28);
  // 8 plain, 10 with extra features, 3 with explicit durations, 2 nested, 1 nested with HSMM candidates
  ASSERT_EQ(doc["results"].size(), 24u);
  EXPECT_EQ(doc["results"][14]["configuration"], "changepoint+last+silence+lastxsilence");
  EXPECT_EQ(doc["results"][16]["configuration"], "changepoint+last+silence w=0.5");
  EXPECT_EQ(doc["results"][18]["inference"], "hsmm-viterbi");
  EXPECT_EQ(doc["results"][19]["configuration"], "changepoint+last+silence");
  EXPECT_EQ(doc["results"][21]["configuration"], "nested selection");
  EXPECT_TRUE(doc["results"][21]["folds"][0].contains("chosen"));
  EXPECT_EQ(doc["results"][23]["configuration"], "nested selection +hsmm");
  EXPECT_TRUE(doc["results"][23]["folds"][0].contains("chosen_inference"));
  EXPECT_EQ(doc["protocol"], "strict");
  // Beside the published figures, offline and online, and the per-class table beside Table 2.
  for (const char* part : {"against the published figures", "published HMM", "published CRF", "online (forward filtering)",
                           "points against the published HMM", "published HMM, offline (Table 2)",
                           "nested selection, online", "confusion matrix, nested selection + forward"})
    EXPECT_TRUE(contains(r.output, part)) << part << "\n" << r.output;
  for (const auto& res : doc["results"]) {
    EXPECT_EQ(res["folds"].size(), 28u);
    EXPECT_GT(res["timeslice_accuracy"].get<double>(), 0.4);
    EXPECT_EQ(res["confusion"].size(), 8u);
  }
}

TEST(RecognizeCommand, SelectNoneKeepsTheFixedConfigurations) {
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const CliResult r = run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --select none --inference viterbi");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "confusion matrix, changepoint+last + viterbi")) << r.output;
  EXPECT_TRUE(contains(r.output, "changepoint+last+silence ")) << r.output;
  EXPECT_FALSE(contains(r.output, "nested")) << r.output;
  EXPECT_TRUE(contains(r.output, "changepoint+last+silence                      hsmm-viterbi")) << r.output;
  EXPECT_EQ(run_cohabit("recognize kasteren . --select best").code, 2);
}

TEST(RecognizeCommand, TheSoftmaxAndTheSemiSupervisedRowsOnRequest) {
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const std::string json = temp_dir("softmax") + "/results.json";
  const CliResult r = run_cohabit("recognize kasteren '" + kd::kasteren_dir() +
                                  "' --protocol paper --select none --inference forward --models softmax --labelled-days 2"
                                  " --json '" + json + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "discriminative models (fixed in advance")) << r.output;
  EXPECT_TRUE(contains(r.output, "softmax changepoint+last+silence l2=1e-05 b=0 k=1 forward")) << r.output;
  EXPECT_FALSE(contains(r.output, "crf ")) << r.output;
  EXPECT_TRUE(contains(r.output, "counted on 2 annotated days                   forward")) << r.output;
  EXPECT_TRUE(contains(r.output, "  + Baum-Welch                                forward")) << r.output;
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  int softmax = 0, semi = 0;
  for (const auto& res : doc["results"]) {
    if (res["variant"] == "softmax emission") ++softmax;
    if (res["variant"].get<std::string>().rfind("semi-supervised", 0) == 0) {
      ++semi;
      EXPECT_EQ(res["labelled_days"], 2);
    }
  }
  EXPECT_EQ(softmax, 2);
  EXPECT_EQ(semi, 2);
}

TEST(RecognizeCommand, BadModelOrLabelledDaysAreBadInput) {
  EXPECT_EQ(run_cohabit("recognize kasteren . --models svm").code, 2);
  EXPECT_EQ(run_cohabit("recognize kasteren . --labelled-days -1").code, 2);
  EXPECT_EQ(run_cohabit("recognize kasteren . --labelled-days 2.5").code, 2);
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const CliResult r = run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --labelled-days 28");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--labelled-days must be at most 27 (the training days of a fold), got 28")) << r.output;
}

TEST(RecognizeCommand, ThePaperProtocolPrintsBothFiguresBesideThePublishedOnes) {
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const std::string json = temp_dir("paper") + "/results.json";
  // --models hmm: the paper protocol's default adds the two-stage selection, tested below.
  const CliResult r =
      run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --protocol paper --models hmm --json '" + json + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "class split")) << r.output;
  for (const char* part : {"protocol paper", "25-Feb-2008 00:22:46", "40004 slices", "published HMM", "94.5%", "79.4%",
                           "94.4%", "73.3%", "95.6%", "70.8%", "HMM change point + last (the paper's model)",
                           "nested selection, offline", "nested selection, online", "60.9"})
    EXPECT_TRUE(contains(r.output, part)) << part << "\n" << r.output;
  std::ifstream in(json);
  ASSERT_TRUE(in.good());
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["protocol"], "paper");
  EXPECT_EQ(doc["slices"], 40004);
  EXPECT_EQ(run_cohabit("recognize kasteren . --protocol authors").code, 2);
}

#if defined(__SANITIZE_ADDRESS__)
#define COHABIT_RECOGNIZE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COHABIT_RECOGNIZE_SANITIZED 1
#endif
#endif

TEST(RecognizeCommand, ThePaperProtocolsDefaultBeatsThePublishedHmmOnAllFourFigures) {
#if defined(COHABIT_RECOGNIZE_SANITIZED)
  // About a minute in a release build, ten times that under AddressSanitizer; the two-stage
  // selection's code runs sanitized in tests/recognition/kasteren_substate_selection_test.cpp.
  GTEST_SKIP() << "the whole data set's two-stage selection is too slow under sanitizers";
#endif
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const std::string json = temp_dir("paper-default") + "/results.json";
  const CliResult r = run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --protocol paper --json '" + json + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  // docs/recognition.md: offline 94.87 / 81.53, online 94.43 / 78.57 against 94.5 / 79.4 and
  // 94.4 / 73.3; the folds' choices as printed.
  for (const char* part :
       {"nested, last without a sensor + class split         94.87%  81.53%               94.43%  78.57%",
        "nested, last without a sensor + class split           +0.37  +2.13     +0.03  +5.27   all four at or above",
        "class split chosen with viterbi (timeslice score, 10 splits): 2 for idle (23 folds)",
        "class split chosen with forward (timeslice score, 10 splits): 2 for idle (23 folds)",
        "nested selection, last without a sensor             94.93%  81.86%               94.36%  78.70%"})
    EXPECT_TRUE(contains(r.output, part)) << part << "\n" << r.output;
  const auto doc = nlohmann::json::parse(slurp(json));
  int two_stage = 0;
  for (const auto& res : doc["results"])
    if (res["variant"] == "nested, last without a sensor + class split") {
      ++two_stage;
      ASSERT_EQ(res["folds"].size(), 28u);
      EXPECT_EQ(res["folds"][0]["chosen_split"].size(), 8u);
      EXPECT_TRUE(res["folds"][0].contains("chosen"));
    }
  EXPECT_EQ(two_stage, 2);
}

TEST(RecognizeCommand, OneConfigurationShowsItsOwnConfusionMatrix) {
  if (!kd::kasteren_present()) GTEST_SKIP() << kd::kasteren_missing();
  const CliResult r =
      run_cohabit("recognize kasteren '" + kd::kasteren_dir() + "' --representation last --inference forward");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "confusion matrix, last + forward")) << r.output;
  EXPECT_FALSE(contains(r.output, "viterbi")) << r.output;  // nor hsmm-viterbi: that needs Viterbi chosen
}

}  // namespace
}  // namespace cohabit::app
