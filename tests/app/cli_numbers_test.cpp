// Every numeric option of every `cohabit` subcommand: the shared reader (app/cli_numbers.h) and
// the command lines that once slipped through (`--until 2e14` ran for "0.0 simulated minutes",
// `--seed -1` became 18446744073709551615, `nan` was taken for a budget): each is refused with
// exit 2 and a message naming the option, the value and what was expected, before anything runs.
#include "app/cli_numbers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::CliResult;
using testing::run_cohabit;

TEST(CliNumbers, NumbersAreReadWholeAndInRange) {
  const NumberRange minutes = ranges::until_minutes();
  EXPECT_EQ(parse_number("300", minutes, nullptr), 300.0);
  EXPECT_EQ(parse_number("+0.5", minutes, nullptr), 0.5);
  EXPECT_EQ(parse_number("10080", minutes, nullptr), 10080.0);
  std::string why;
  for (const char* bad : {"0", "-1", "10080.5", "2e14", "1e300", "1e999", "nan", "inf", "-inf", "0x10", " 5", "5 ",
                          "5m", ""}) {
    EXPECT_FALSE(parse_number(bad, minutes, &why)) << bad;
    EXPECT_EQ(why, "expected minutes of simulated time greater than 0 and at most 10080, got '" + std::string(bad) + "'");
  }
  EXPECT_EQ(parse_number("0", ranges::noise(), nullptr), 0.0);
  EXPECT_FALSE(parse_number("100.5", ranges::noise(), nullptr));
}

TEST(CliNumbers, UntilTakesMinutesWithOrWithoutUnits) {
  const NumberRange until = ranges::until_minutes();
  EXPECT_EQ(parse_minutes("90", until, nullptr), 90.0);
  EXPECT_EQ(parse_minutes("7.5", until, nullptr), 7.5);
  EXPECT_EQ(parse_minutes("90m", until, nullptr), 90.0);
  EXPECT_EQ(parse_minutes("5h", until, nullptr), 300.0);
  EXPECT_EQ(parse_minutes("1h30m", until, nullptr), 90.0);
  EXPECT_EQ(parse_minutes("1h30m30s", until, nullptr), 90.5);
  EXPECT_EQ(parse_minutes("45s", until, nullptr), 0.75);
  EXPECT_EQ(parse_minutes("168h", until, nullptr), 10080.0);
  std::string why;
  for (const char* bad : {"0", "-5", "abc", "0m", "169h", "10081", "30m1h", "1h1h", "5d", "1.5h", "h", "90 m", "m5",
                          "1000000000h", ""}) {
    EXPECT_FALSE(parse_minutes(bad, until, &why)) << bad;
    EXPECT_EQ(why, "expected simulated time greater than 0 minutes and at most 10080 minutes (168h), as minutes (90) or "
                   "with units (90m, 5h, 1h30m, 45s), got '" + std::string(bad) + "'");
  }
}

TEST(CliNumbers, UntilWithUnitsRunsAsLongAsInMinutes) {
  const std::string out = testing::fresh_dir("cli-numbers", "until");
  const CliResult r = run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --until 20m30s --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("after 20.5 simulated minutes"), std::string::npos) << r.output;
}

TEST(CliNumbers, WholeNumbersAreDecimalDigitsOnly) {
  const WholeRange seed = ranges::seed();
  EXPECT_EQ(parse_whole("0", seed, nullptr), 0u);
  EXPECT_EQ(parse_whole("18446744073709551615", seed, nullptr), 18446744073709551615u);
  std::string why;
  for (const char* bad : {"-1", "+1", "1e23", "1.0", "18446744073709551616", "0x1", " 1", "", "nan"}) {
    EXPECT_FALSE(parse_whole(bad, seed, &why)) << bad;
    EXPECT_NE(why.find("a whole number from 0 to 18446744073709551615 (decimal digits only), got '" + std::string(bad) + "'"),
              std::string::npos) << why;
  }
  EXPECT_FALSE(parse_whole("0", ranges::jobs(), nullptr));
  EXPECT_FALSE(parse_whole("1025", ranges::jobs(), nullptr));
}

TEST(CliNumbers, ListsAreCheckedElementByElement) {
  EXPECT_EQ(parse_number_list("0, 0.5,2", ranges::noise(), nullptr), (std::vector<double>{0, 0.5, 2}));
  std::string why;
  EXPECT_FALSE(parse_number_list("0,0.5,nan", ranges::noise(), &why));
  EXPECT_EQ(why, "element 3 of '0,0.5,nan': expected a noise level from 0 to 100, got 'nan'");
  EXPECT_FALSE(parse_number_list("0,,1", ranges::noise(), &why));
  EXPECT_FALSE(parse_number_list("", ranges::noise(), &why));
  EXPECT_FALSE(parse_number_list("0,1e308", ranges::noise(), &why));
}

TEST(CliNumbers, MebibytesConvertWithoutOverflow) {
  EXPECT_EQ(mib_to_bytes(1), std::size_t{1} << 20);
  EXPECT_EQ(mib_to_bytes(ranges::kMaxBudgetMiB), std::size_t{1} << 44);
}

/// A command line that must be refused, and what its message must contain.
struct Refused {
  std::string args;
  std::string message;
};

TEST(CliNumbers, EveryNumericOptionOfEveryCommandRefusesBadValuesBeforeRunning) {
  const std::string out = testing::fresh_dir("cli-numbers", "out");
  const std::string run = "run scenarios/three-rooms/afternoon.yaml --no-frames --out " + out + " ";
  const std::string plan = "plan scenarios/three-rooms/problem.yaml ";
  const std::string sweep = "sweep scenarios/three-rooms/afternoon.yaml --out " + out + " ";
  const std::string bench = "bench --setup vacuum-1 --out " + out + " ";
  const std::string generate = "generate --setup vacuum-1 --out " + out + " ";
  const std::vector<Refused> cases = {
      {run + "--until 2e14", "--until: expected simulated time greater than 0 minutes and at most 10080 minutes (168h), "
                             "as minutes (90) or with units (90m, 5h, 1h30m, 45s), got '2e14'"},
      {run + "--until 1e300", "--until: expected simulated time"},
      {run + "--until 169h", "got '169h'"},
      {run + "--until 30m1h", "got '30m1h'"},
      {run + "--until 5d", "got '5d'"},
      {run + "--until abc", "got 'abc'"},
      {run + "--until nan", "got 'nan'"},
      {run + "--until 0", "--until: expected simulated time"},
      {run + "--until -5", "--until: expected simulated time"},
      {run + "--seed -1", "--seed: expected a seed: a whole number from 0 to 18446744073709551615 (decimal digits only), got '-1'"},
      {run + "--seed 1e23", "--seed: expected a seed"},
      {run + "--seed 18446744073709551616", "--seed: expected a seed"},
      {run + "--sigma nan", "--sigma: expected a relative spread from 0 to 10, got 'nan'"},
      {run + "--sigma -0.1", "--sigma: expected a relative spread"},
      {run + "--noise 1e308", "--noise: expected a noise level from 0 to 100, got '1e308'"},
      {run + "--max-seconds nan", "--max-seconds: expected seconds greater than 0 and at most 604800, got 'nan'"},
      {run + "--max-nodes -1", "--max-nodes: expected belief situations: a whole number from 1"},
      {run + "--max-nodes 1.5", "--max-nodes: expected belief situations"},
      {run + "--max-memory 1e300", "--max-memory: expected MiB from 1 to 16777216, got '1e300'"},
      {run + "--max-memory inf", "--max-memory: expected MiB"},
      {"run scenarios/three-rooms/afternoon.yaml --out " + out + " --fps 0", "--fps: expected frames per second"},
      {"run scenarios/three-rooms/afternoon.yaml --out " + out + " --frames-every 1000h",
       "--frames-every"},
      {plan + "--succ nan", "--succ: expected a success degree from 0 to 1, got 'nan'"},
      {plan + "--succ 1.5", "--succ: expected a success degree"},
      {plan + "--max-seconds nan", "--max-seconds: expected seconds"},
      {plan + "--max-nodes 0", "--max-nodes: expected belief situations"},
      {plan + "--max-memory -5", "--max-memory: expected MiB"},
      {sweep + "--noise 0,nan", "--noise: element 2 of '0,nan': expected a noise level from 0 to 100, got 'nan'"},
      {sweep + "--sigma 0,11", "--sigma: element 2 of '0,11': expected a relative spread from 0 to 10, got '11'"},
      {sweep + "--seed -1", "--seed: expected a seed"},
      {sweep + "--runs 1e3", "--runs: expected runs per cell: a whole number from 1 to 1000000"},
      {sweep + "--jobs 0", "--jobs: expected threads: a whole number from 1 to 1024"},
      {sweep + "--shard 3/2", "--shard: expected I/N with whole numbers 1 <= I <= N <= 1000000 (e.g. 2/8), got '3/2'"},
      {sweep + "--shard -1/2", "--shard: expected I/N"},
      {bench + "--seed 1e23", "--seed: expected a seed"},
      {bench + "--jobs -2", "--jobs: expected threads"},
      {bench + "--limit 0", "--limit: expected problems: a whole number from 1"},
      {bench + "--max-seconds inf", "--max-seconds: expected seconds"},
      {bench + "--count-per-cell 1e9", "--count-per-cell: expected problems per cell"},
      {generate + "--seed -1", "--seed: expected a seed"},
      {generate + "--count-per-cell 0", "--count-per-cell: expected problems per cell"},
      {generate + "--limit -1", "--limit: expected problems"},
      {generate + "--jobs 2000", "--jobs: expected threads"},
      {generate + "--max-seconds nan", "--max-seconds: expected seconds"},
      {generate + "--max-nodes 0", "--max-nodes: expected belief situations"},
      {generate + "--max-attempts 1e10", "--max-attempts: expected candidates"},
      {"recognize kasteren ../shared/data/kasteren-house-a --pseudocount nan",
       "--pseudocount: expected a pseudocount greater than 0 and at most 1000000, got 'nan'"},
  };
  for (const Refused& c : cases) {
    const CliResult r = run_cohabit(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args << ": nothing is written";
  }
}

TEST(CliNumbers, TheLargestValuesTakenStillRun) {
  const std::string out = testing::fresh_dir("cli-numbers", "largest");
  const CliResult r = run_cohabit("run scenarios/three-rooms/afternoon.yaml --no-frames --out " + out +
                                  " --seed 18446744073709551615 --until 10080 --max-memory 16777216 --max-seconds 604800");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("simulated minutes"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cohabit::app
