// Writes the large hostile inputs of tests/data/hostile/README.md into a folder, at test time
// (CTest's fixture `hostile.generate`): files too large to check in, each one input class of
// issue 14. The small ones are checked in beside this file.
//
//   hostile_generate SOURCE_DIR OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

namespace fs = std::filesystem;

/// `piece` `n` times.
std::string repeat(const std::string& piece, std::size_t n) {
  std::string out;
  out.reserve(piece.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += piece;
  return out;
}

/// `prefix0 sep prefix1 sep ...`: `n` numbered names or terms joined by `sep`.
std::string numbered(const std::string& prefix, const std::string& suffix, const std::string& sep, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += (i ? sep : "") + prefix + std::to_string(i) + suffix;
  return out;
}

/// A vacuum problem (the shipped domain) whose one goal, on line 2, is `goal`: the robot can make
/// every goal below true by cleaning the kitchen, so its right value is 1.
std::string vacuum(const std::string& source, const std::string& goal) {
  return "problem: hostile\n"
         "goals: [{name: clean, weight: 1, formula: \"" + goal + "\"}]\n"
         "include: " + source + "/scenarios/vacuum/domain.yaml\n"
         "horizon: 60\n"
         "objects: {room: [kitchen, hall], location: [dock]}\n"
         "human-actions: [{action: nap, duration: 3}]\n"
         "agendas: [{name: a, probability: 1, actions: [nap]}]\n"
         "initial-state: {robot-in: dock, human-in: hall, dirt(kitchen): 1}\n";
}

/// A problem of `n` locations l0, l1, ... with `sections` (functions, actions) after them.
std::string locations(std::size_t n, const std::string& sections) {
  return "problem: many\n"
         "horizon: 2\n"
         "types:\n"
         "  location: {}\n"
         "objects:\n"
         "  location: [" + numbered("l", "", ", ", n) + "]\n" + sections;
}

/// One `robot-in` problem over `n` locations with a move action of `params` parameters.
std::string moves(std::size_t n, const std::string& signature, const std::string& effect) {
  return locations(n, "functions:\n"
                      "  robot-in: location\n"
                      "robot-actions:\n"
                      "  - action: \"" + signature + "\"\n"
                      "    duration: 1\n"
                      "    effects: [\"" + effect + "\"]\n"
                      "initial-state: {robot-in: l0}\n"
                      "goals:\n"
                      "  - {name: there, weight: 1, formula: \"robot-in = l1\"}\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: hostile_generate SOURCE_DIR OUT_DIR\n";
    return 2;
  }
  const std::string source = argv[1];
  const fs::path out = argv[2];
  fs::create_directories(out);
  bool ok = true;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(out / name, std::ios::binary);
    f << text;
    if (!f) {
      std::cerr << (out / name).string() << ": cannot write\n";
      ok = false;
    }
  };

  // Formulas: 50 000 deep (refused at the limit) and flat chains of 50 000 terms (planned).
  write("deep-nesting.yaml", vacuum(source, repeat("not ", 50000) + "dirt(kitchen) = 0"));
  write("flat-chain.yaml", vacuum(source, "dirt(kitchen) = 0" + repeat(" and dirt(kitchen) = 0", 49999)));
  // Quantifiers: 990 nested over variables the body never names (2^990 instances once), one
  // quantifier over 10 000 unused variables, and 30 used variables over two rooms (2^30).
  write("unused-quantifiers-nested.yaml",
        vacuum(source, numbered("forall a", " in room: ", "", 990) + "dirt(kitchen) = 0"));
  write("unused-quantifiers-flat.yaml",
        vacuum(source, "forall " + numbered("x", "", ", ", 10000) + " in room: dirt(kitchen) = 0"));
  write("quantifier-product.yaml",
        vacuum(source, "forall " + numbered("x", "", ", ", 30) + " in room: (" +
                           numbered("dirt(x", ") = 0", " or ", 30) + ")"));
  // Objects: 100 000 locations (planned), a state variable over pairs of them (10^10 slots), a
  // three-parameter action over 1 000 (10^9 instances), a two-parameter one over 3 000 (9 million
  // instances that fit the step limit but not a small memory budget), and 10 000 types over
  // 100 000 objects (an index of 10^9 entries).
  write("objects-100000.yaml", moves(100000, "move(to: location)", "robot-in := to"));
  write("slots-2param-100000.yaml",
        locations(100000, "functions:\n  near(location, location): bool\ngoals:\n  - {name: g, weight: 1, formula: \"true\"}\n"));
  write("action-3param-1000.yaml", moves(1000, "move(a: location, b: location, c: location)", "robot-in := c"));
  write("action-2param-3000.yaml", moves(3000, "move(a: location, b: location)", "robot-in := b"));
  write("types-10000.yaml", "problem: types\ntypes:\n" + numbered("  t", ": {}\n", "", 10000) +
                                "  location: {}\nobjects:\n  location: [" + numbered("l", "", ", ", 100000) +
                                "]\ngoals:\n  - {name: g, weight: 1, formula: \"true\"}\n");
  // A file of 17 MiB (a comment): refused before yaml-cpp takes a hundred times that.
  write("huge-file.yaml", "problem: big\n# " + std::string(std::size_t{17} << 20, 'x') + "\n");
  // Homes and scenarios: a 100 000-vertex room, 10 000 sensors.
  write("home-many-vertices.yaml",
        "rooms:\n  - name: r1\n    polygon: [" + numbered("[0, ", "]", ", ", 100000) + "]\n");
  std::ifstream in(source + "/scenarios/three-rooms/afternoon.yaml");
  std::string scenario((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = scenario.find(from);
    if (at == std::string::npos) {
      std::cerr << "afternoon.yaml: no '" << from << "'\n";
      ok = false;
      return;
    }
    scenario.replace(at, from.size(), to);
  };
  replace("../homes/", source + "/scenarios/homes/");
  replace("problem: problem.yaml", "problem: " + source + "/scenarios/three-rooms/problem.yaml");
  replace("motion: [r1, r2, r3]", "motion: [" + numbered("{name: s", ", at: r1}", ", ", 10000) + "]");
  write("scenario-many-sensors.yaml", scenario);
  return ok ? 0 : 1;
}
