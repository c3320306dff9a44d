// The drawing stack (libOSMesa and LLVM behind it) is loaded when a picture is drawn, never at
// start: a `cohabit plan` maps only the libraries it links (render/gl_api.h says why). The
// loader's own trace (LD_DEBUG=files lists every object it opens) tells which were opened.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::fresh_dir;
using testing::run_cohabit;

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(Startup, PlanNeverOpensTheDrawingStack) {
  const auto r = run_cohabit("plan bench/data/one-action.yaml", "LD_DEBUG=files");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
  ASSERT_TRUE(contains(r.output, "file=libstdc++")) << "no loader trace: " << r.output;
  EXPECT_FALSE(contains(r.output, "OSMesa")) << r.output;
  EXPECT_FALSE(contains(r.output, "libLLVM")) << r.output;
}

TEST(Startup, ARunThatDrawsOpensItAndWritesFrames) {
  const std::string out = fresh_dir("startup", "frames");
  const auto r = run_cohabit("run scenarios/three-rooms/afternoon.yaml --until 10 --out " + out, "LD_DEBUG=files");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "file=libOSMesa")) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out + "/frames")) << r.output;
}

TEST(Startup, CheckingAProblemDoesNotOpenIt) {
  const auto r = run_cohabit("check scenarios/peis-home/test-run-problem.yaml", "LD_DEBUG=files");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(contains(r.output, "file=libstdc++")) << "no loader trace: " << r.output;
  EXPECT_FALSE(contains(r.output, "OSMesa")) << r.output;
}

}  // namespace
}  // namespace cohabit::app
