// The home (floor-plan) loader: the shipped homes load and validate; every mistake is reported
// with file:line:col, whether the YAML or the geometry is wrong.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/loader/home_loader.h"

namespace cohabit::app {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("cohabit-home-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string errors(const std::string& path) {
  planner::Diagnostics d;
  EXPECT_FALSE(load_home_file(path, d).has_value());
  d.sort();
  return d.format();
}

TEST(HomeLoader, ShippedHomesLoad) {
  for (const char* home : {"peis-home", "three-rooms", "five-rooms"}) {
    planner::Diagnostics d;
    const auto plan = load_home_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/" + home + ".yaml", d);
    ASSERT_TRUE(plan.has_value()) << home << "\n" << d.format();
    EXPECT_EQ(plan->name, home);
    EXPECT_TRUE(plan->dock.has_value());
  }
}

TEST(HomeLoader, SniffsHomesAndProblems) {
  EXPECT_EQ(sniff_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/peis-home.yaml"), FileKind::Home);
  EXPECT_EQ(sniff_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/example.yaml"), FileKind::Problem);
  EXPECT_EQ(sniff_file("/nonexistent.yaml"), FileKind::Unreadable);
  EXPECT_EQ(sniff_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/domain.yaml"), FileKind::Domain);
  EXPECT_EQ(sniff_file(std::string(COHABIT_SOURCE_DIR) + "/scenarios/moving-table/domain.yaml"), FileKind::Domain);
}

TEST(HomeLoader, YamlMistakesAreAllReported) {
  const std::string path = write("bad-keys.yaml",
                                 "name: h\n"
                                 "rooms:\n"
                                 "  - {name: a, rect: [0, 0, 4]}\n"
                                 "  - {name: b, rekt: [4, 0, 8, 4]}\n"
                                 "doors:\n"
                                 "  - {name: d, rooms: [a], at: [4, 2]}\n"
                                 "items:\n"
                                 "  - {name: x, kind: sofa, at: [1, 1]}\n");
  const std::string e = errors(path);
  EXPECT_NE(e.find(path + ":3:21: error: expected [x0, y0, x1, y1] for 'rect'"), std::string::npos) << e;
  EXPECT_NE(e.find(path + ":4:15: error: unknown key 'rekt' in room (did you mean 'rect'?)"), std::string::npos) << e;
  EXPECT_NE(e.find("a door joins exactly two rooms"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown item kind 'sofa'"), std::string::npos) << e;
}

TEST(HomeLoader, GeometryMistakesPointAtTheItem) {
  const std::string path = write("bad-geometry.yaml",
                                 "name: h\n"
                                 "rooms:\n"
                                 "  - {name: a, rect: [0, 0, 4, 4]}\n"
                                 "  - {name: b, rect: [4, 0, 8, 4]}\n"
                                 "  - {name: c, rect: [20, 0, 24, 4]}\n"
                                 "doors:\n"
                                 "  - {name: d, rooms: [a, b], at: [4, 2]}\n"
                                 "  - {name: e, rooms: [a, zz], at: [0, 2]}\n"
                                 "items:\n"
                                 "  - {name: fridge, kind: fridge, at: [10, 10]}\n");
  const std::string e = errors(path);
  EXPECT_NE(e.find(path + ":8:5: error: "), std::string::npos) << e;   // door naming an unknown room
  EXPECT_NE(e.find("zz"), std::string::npos) << e;
  EXPECT_NE(e.find(path + ":10:5: error: "), std::string::npos) << e;  // furniture outside every room
  EXPECT_NE(e.find("fridge"), std::string::npos) << e;
  EXPECT_NE(e.find("'c'"), std::string::npos) << e;                    // c is unreachable
}

TEST(HomeLoader, MissingFile) {
  planner::Diagnostics d;
  EXPECT_FALSE(load_home_file("/nonexistent/home.yaml", d).has_value());
  EXPECT_EQ(d.format(), "/nonexistent/home.yaml: error: cannot open file '/nonexistent/home.yaml'\n");
}

}  // namespace
}  // namespace cohabit::app
