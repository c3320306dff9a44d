// `cohabit run` pictures, end to end: the frames, the page flipping through them, the timeline,
// the video (with a stand-in ffmpeg, and with the real one when it is installed), and bad options.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

const std::string kAfternoon = "run scenarios/three-rooms/afternoon.yaml";

std::string dir(const std::string& name) { return testing::fresh_dir("frames", name); }
using testing::slurp;

std::uint32_t be32(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

/// Width and height of the PNG file at `path` if it is one: the signature, an IHDR chunk first
/// and an IEND chunk last.
std::optional<std::pair<int, int>> png_size(const std::string& path) {
  const std::string s = slurp(path);
  if (s.size() < 8 + 25 + 12 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR") != 0 ||
      s.compare(s.size() - 8, 4, "IEND") != 0)
    return std::nullopt;
  return std::pair{static_cast<int>(be32(s, 16)), static_cast<int>(be32(s, 20))};
}

std::string frame(const std::string& out, int i) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d.png", i);
  return out + "/frames/" + name;
}

/// A stand-in for ffmpeg in a folder of its own: it records its arguments and writes its last
/// argument (the output file).
std::string fake_ffmpeg(const std::string& folder) {
  std::filesystem::create_directories(folder);
  const std::string path = folder + "/ffmpeg";
  std::ofstream(path) << "#!/bin/sh\necho \"$@\" > \"" << folder << "/args.txt\"\n"
                      << "for last; do :; done\nprintf 'fake mp4' > \"$last\"\n";
  ::chmod(path.c_str(), 0755);
  return folder;
}

TEST(Frames, EveryFiveMinutesWithIndexAndTimeline) {
  const std::string out = dir("five");
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 5m");
  ASSERT_EQ(r.code, 0) << r.output;
  // The afternoon lasts 42 minutes: frames at 0, 5, ..., 40.
  for (int i = 0; i <= 8; ++i) {
    const auto size = png_size(frame(out, i));
    ASSERT_TRUE(size.has_value()) << frame(out, i);
    EXPECT_EQ(*size, std::pair(960, 640));
  }
  EXPECT_FALSE(std::filesystem::exists(frame(out, 9)));
  const std::string index = slurp(out + "/frames/index.html");
  for (int i = 0; i <= 8; ++i) EXPECT_NE(index.find(frame("", i).substr(8)), std::string::npos) << i;
  EXPECT_NE(index.find("../timeline.png"), std::string::npos);
  EXPECT_NE(index.find("ArrowLeft"), std::string::npos);
  EXPECT_EQ(index.find("http"), std::string::npos);  // self-contained
  const auto timeline = png_size(out + "/timeline.png");
  ASSERT_TRUE(timeline.has_value());
  EXPECT_EQ(timeline->first, 1600);
  EXPECT_GT(timeline->second, 100);
  // The page knows the picture it shows: its size, and the axis within it (time 0 right of the
  // lane names, the end left of the right edge; the 42 minutes; the playhead's rows inside).
  const std::size_t m = index.find("const timeline = {");
  ASSERT_NE(m, std::string::npos) << index;
  const auto field = [&](const std::string& name) {
    std::size_t at = index.find(name + ": ", m);
    while (at != std::string::npos && index[at - 1] != ' ' && index[at - 1] != '{') at = index.find(name + ": ", at + 1);
    return at == std::string::npos ? -1.0 : std::stod(index.substr(at + name.size() + 2));
  };
  EXPECT_EQ(field("width"), timeline->first);
  EXPECT_EQ(field("height"), timeline->second);
  EXPECT_GT(field("x0"), 50.0);
  EXPECT_LT(field("x0"), field("x1"));
  EXPECT_LT(field("x1"), 1600.0);
  EXPECT_EQ(field("span"), 42 * 60'000.0);
  EXPECT_GT(field("top"), 0.0);
  EXPECT_LT(field("top"), field("bottom"));
  EXPECT_LT(field("bottom"), timeline->second);
  // The icons are drawn, not characters a font may lack (U+23EE, U+23ED).
  EXPECT_EQ(index.find("\u23EE"), std::string::npos);
  EXPECT_EQ(index.find("\u23ED"), std::string::npos);
  EXPECT_NE(index.find("<svg class=\"icon first\""), std::string::npos);
  EXPECT_NE(r.output.find("frames: " + frame(out, 0)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("index: " + out + "/frames/index.html"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("timeline: " + out + "/timeline.png"), std::string::npos) << r.output;
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::directory_iterator(out + "/frames"))
    EXPECT_EQ(e.path().extension() == ".tmp", false) << e.path();
}

TEST(Frames, OnByDefaultOnePerMinute) {
  const std::string out = dir("default");
  const auto r = run_cohabit(kAfternoon + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(png_size(frame(out, 0)).has_value());
  EXPECT_TRUE(png_size(frame(out, 42)).has_value());  // 0..42 minutes
  EXPECT_FALSE(std::filesystem::exists(frame(out, 43)));
}

TEST(Frames, NoFramesStillWritesTheTimeline) {
  const std::string out = dir("none");
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --no-frames");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/frames"));
  EXPECT_TRUE(png_size(out + "/timeline.png").has_value());
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  EXPECT_EQ(r.output.find("frames:"), std::string::npos) << r.output;
}

TEST(Frames, SizeIsObeyed) {
  const std::string out = dir("size");
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 30m --size 480x320");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(png_size(frame(out, 1)), std::pair(480, 320));
}

TEST(Frames, SameRunSameBytes) {
  const std::string a = dir("same-a"), b = dir("same-b");
  ASSERT_EQ(run_cohabit(kAfternoon + " --out " + a + " --frames-every 10m").code, 0);
  ASSERT_EQ(run_cohabit(kAfternoon + " --out " + b + " --frames-every 10m").code, 0);
  for (int i = 0; i <= 4; ++i) EXPECT_EQ(slurp(frame(a, i)), slurp(frame(b, i))) << i;
  EXPECT_EQ(slurp(a + "/timeline.png"), slurp(b + "/timeline.png"));
}

TEST(Frames, FramesOfAnEarlierRunGoWithIt) {
  // A rerun replaces the previous run's folder whole: none of its frames stay beside the new ones.
  const std::string out = dir("stale");
  ASSERT_EQ(run_cohabit(kAfternoon + " --out " + out + " --frames-every 5m").code, 0);
  ASSERT_TRUE(std::filesystem::exists(frame(out, 5)));
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 20m");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("replaced the previous run in " + out), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(frame(out, 5)));
  EXPECT_TRUE(std::filesystem::exists(frame(out, 2)));
}

TEST(Frames, AFolderHoldingOtherFilesIsRefusedAndLeftAlone) {
  const std::string out = dir("foreign");
  std::filesystem::create_directories(out + "/frames");
  std::ofstream(frame(out, 99)) << "old";
  std::ofstream(out + "/frames/notes.txt") << "mine";
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 20m");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cohabit run: error: --out " + out + ": it is a folder that holds other files"),
            std::string::npos) << r.output;
  EXPECT_EQ(slurp(frame(out, 99)), "old");
  EXPECT_EQ(slurp(out + "/frames/notes.txt"), "mine");
  EXPECT_FALSE(std::filesystem::exists(frame(out, 0)));
  EXPECT_FALSE(std::filesystem::exists(out + "/events.jsonl"));
}

TEST(Frames, BadSizeIsBadInputAndWritesNothing) {
  for (const std::string size : {"0x5", "960", "960x", "abcx640", "10000x640", "32x32", "960x640x2"}) {
    const std::string out = dir("bad-size");
    const auto r = run_cohabit(kAfternoon + " --out " + out + " --size " + size);
    EXPECT_EQ(r.code, 2) << size << "\n" << r.output;
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << size;
  }
}

TEST(Frames, BadFrameIntervalIsBadInputAndWritesNothing) {
  for (const std::string every : {"0s", "5", "5x", "500ms", "-1m", "m", "1.5m"}) {
    const std::string out = dir("bad-every");
    const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every " + every);
    EXPECT_EQ(r.code, 2) << every << "\n" << r.output;
    EXPECT_NE(r.output.find("--frames-every"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("30s, 1m"), std::string::npos) << every << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << every;
  }
}

TEST(Frames, DurationsInOtherUnits) {
  const std::string out = dir("units");
  ASSERT_EQ(run_cohabit(kAfternoon + " --out " + out + " --frames-every 1m30s --no-frames").code, 0);
  ASSERT_EQ(run_cohabit(kAfternoon + " --out " + out + " --frames-every 1h").code, 0);
  EXPECT_TRUE(std::filesystem::exists(frame(out, 0)));
  EXPECT_FALSE(std::filesystem::exists(frame(out, 1)));  // the afternoon is shorter than an hour
}

TEST(Frames, VideoWithoutFramesIsBadInput) {
  const std::string out = dir("video-no-frames");
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --no-frames --video " + out + "/run.mp4");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--video needs frames"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Frames, MissingFfmpegOnlyWarns) {
  const std::string out = dir("no-ffmpeg");
  // An empty folder as the whole PATH: no ffmpeg (cohabit itself is started by its full path).
  const std::string empty = dir("empty-path");
  std::filesystem::create_directories(empty);
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 10m --video " + out + "/run.mp4",
                             "PATH=" + empty);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: no video: ffmpeg is not on PATH"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/run.mp4"));
  EXPECT_TRUE(png_size(frame(out, 4)).has_value());
  EXPECT_TRUE(std::filesystem::exists(out + "/frames/index.html"));
}

TEST(Frames, VideoGoesThroughFfmpeg) {
  const std::string out = dir("fake-ffmpeg");
  const std::string tools = fake_ffmpeg(dir("fake-tools"));
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 10m --fps 4 --video " + out + "/run.mp4",
                             "PATH=" + tools + ":/usr/bin:/bin");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(out + "/run.mp4"), "fake mp4");
  EXPECT_FALSE(std::filesystem::exists(out + "/run.mp4.tmp"));
  const std::string args = slurp(tools + "/args.txt");
  EXPECT_NE(args.find("-framerate 4"), std::string::npos) << args;
  EXPECT_NE(args.find(out + "/frames/%06d.png"), std::string::npos) << args;
  EXPECT_NE(args.find("libx264"), std::string::npos) << args;
  EXPECT_NE(r.output.find("video: " + out + "/run.mp4"), std::string::npos) << r.output;
}

TEST(Frames, FailingFfmpegOnlyWarns) {
  const std::string out = dir("bad-ffmpeg");
  const std::string tools = dir("bad-tools");
  std::filesystem::create_directories(tools);
  std::ofstream(tools + "/ffmpeg") << "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n";
  ::chmod((tools + "/ffmpeg").c_str(), 0755);
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 10m --video " + out + "/run.mp4",
                             "PATH=" + tools + ":/usr/bin:/bin");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: no video: ffmpeg failed (exit 1): Unknown encoder libx264"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/run.mp4"));
}

TEST(Frames, RealFfmpegMakesAnMp4) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string out = dir("real-ffmpeg");
  const auto r = run_cohabit(kAfternoon + " --out " + out + " --frames-every 5m --video " + out + "/run.mp4");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string mp4 = slurp(out + "/run.mp4");
  ASSERT_GT(mp4.size(), 12u) << r.output;
  EXPECT_EQ(mp4.compare(4, 4, "ftyp"), 0);
}

}  // namespace
}  // namespace cohabit::app
