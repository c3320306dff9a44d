// The setups of the paper's "Performance" section and the drawing of one candidate problem as a
// YAML problem file (experiments/generate.h). The random draws use only std::mt19937_64's raw
// output, with the conversions written out here (not std::uniform_int_distribution, whose
// algorithm differs between standard libraries), so a seed gives the same problems on every
// platform.
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/generate.h"

#ifndef COHABIT_SOURCE_DIR
#define COHABIT_SOURCE_DIR "."
#endif

namespace cohabit::experiments {

namespace {

// The paper's numbers.
constexpr double kInitialDirt = 0.3;    // "each i_j is set to 1 with probability 0.3, 0 otherwise"
constexpr double kMove = 0.5;           // open in the paper: moves and stays equally likely
constexpr int kMoveMinutes = 1;         // "the duration of the event is fixed to 1 minute"
constexpr int kStayMin = 10;            // "a random time value, spanning from 10 to 120 minutes"
constexpr int kStayMax = 120;
constexpr double kObservable = 0.3;     // "observable by the system with probability 0.3"
constexpr double kDirtEffect = 0.2;     // "can add new dirt on the floor ... with probability 0.2"
constexpr double kDrinkRequest = 0.5;   // "a 0.5 probability of arising the request for a drink"

/// SplitMix64's output function applied to `x` plus the golden-ratio increment.
std::uint64_t splitmix(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A uniform integer in [0, n), by rejection (no modulo bias).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x < limit) return x % n;
  }
}

/// True with probability `p` (53 random bits compared with p).
bool bernoulli(std::mt19937_64& rng, double p) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 < p;
}

/// One generated human event.
struct Event {
  bool move = false;
  int room = 0;  ///< the human's room after the event (0-based)
  int duration = 1;
  bool observable = false;
  bool effect = false;  ///< dirt (vacuum) or a drink request (table)
};

/// `prefix` followed by the decimal `n` (not `"r" + std::to_string(n)`, which trips GCC 12's
/// -Wrestrict false positive).
std::string numbered(char prefix, int n) {
  std::string s(1, prefix);
  s += std::to_string(n);
  return s;
}

std::string room(int r) { return numbered('r', r + 1); }

/// `[a, b, c]`
std::string yaml_list(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}

/// `["a", "b"]`
std::string quoted_list(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const auto& i : items) q.push_back("\"" + i + "\"");
  return yaml_list(q);
}

}  // namespace

const std::vector<Setup>& setups() {
  static const std::vector<Setup> kSetups = {
      {"vacuum-1", "vacuum", 3, {1, 3, 5}, {1, 3, 5}, 9, 1.0},
      {"vacuum-2", "vacuum", 5, {1, 3, 5}, {1, 3, 5}, 9, 1.0},
      {"vacuum-3", "vacuum", 3, {5, 7, 9}, {3, 5, 7}, 50, 0.8},
      {"table", "moving-table", 3, {5, 7}, {3, 5, 7}, 50, 0.8},
  };
  return kSetups;
}

const Setup* find_setup(const std::string& name) {
  for (const Setup& s : setups())
    if (s.name == name) return &s;
  return nullptr;
}

std::string setup_names() {
  std::string s;
  for (const Setup& setup : setups()) s += (s.empty() ? "" : ", ") + setup.name;
  return s;
}

std::string problem_name(const Setup& setup, const ProblemKey& key) {
  return setup.name + "-a" + std::to_string(key.agendas) + "-e" + std::to_string(key.events) + "-" +
         std::to_string(key.index);
}

std::uint64_t problem_seed(std::uint64_t seed, const Setup& setup, const ProblemKey& key) {
  std::mt19937_64 master(seed);
  std::uint64_t h = splitmix(master());
  for (const char c : setup.name) h = splitmix(h ^ static_cast<unsigned char>(c));
  h = splitmix(h ^ static_cast<std::uint64_t>(key.agendas));
  h = splitmix(h ^ static_cast<std::uint64_t>(key.events));
  return splitmix(h ^ static_cast<std::uint64_t>(key.index));
}

std::vector<ProblemKey> problem_keys(const Setup& setup, int count_per_cell) {
  std::vector<ProblemKey> keys;
  for (const int a : setup.agendas)
    for (const int e : setup.events)
      for (int k = 0; k < count_per_cell; ++k) keys.push_back({a, e, k});
  return keys;
}

std::vector<std::string> equal_probabilities(int count) {
  if (count <= 1) return {"1"};
  // In units of 1e-12: every entry rounded, the last one the remainder, so the decimals sum to 1.
  constexpr std::int64_t kUnit = 1'000'000'000'000;
  const std::int64_t each = (kUnit + count / 2) / count;
  const std::int64_t last = kUnit - each * (count - 1);
  auto text = [](std::int64_t units) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0.%012" PRId64, units);
    std::string s(buf);
    while (s.back() == '0') s.pop_back();  // 0.25, not 0.250000000000
    return s;
  };
  std::vector<std::string> p(static_cast<std::size_t>(count - 1), text(each));
  p.push_back(text(last));
  return p;
}

std::string draw_problem(const Setup& setup, const ProblemKey& key, const std::string& include_path,
                         const std::string& header, std::mt19937_64& rng) {
  const bool table = setup.domain == "moving-table";
  const int start_room = table ? 1 : 0;  // the table's human starts in r2, the vacuum's in r1
  // Draws, in this order: the initial dirt of r1..rN (vacuum only), then agenda by agenda, event
  // by event: move or stay, the move's target or the stay's duration, observable, effect.
  std::vector<int> dirt(static_cast<std::size_t>(setup.rooms), 0);
  if (!table)
    for (int& d : dirt) d = bernoulli(rng, kInitialDirt) ? 1 : 0;
  std::vector<std::vector<Event>> agendas(static_cast<std::size_t>(key.agendas));
  for (auto& agenda : agendas) {
    int here = start_room;
    for (int j = 0; j < key.events; ++j) {
      Event e;
      e.move = bernoulli(rng, kMove);
      if (e.move) {
        const int other = static_cast<int>(below(rng, static_cast<std::uint64_t>(setup.rooms - 1)));
        e.room = other < here ? other : other + 1;  // uniform among the other rooms
        e.duration = kMoveMinutes;
      } else {
        e.room = here;
        e.duration = kStayMin + static_cast<int>(below(rng, kStayMax - kStayMin + 1));
      }
      e.observable = bernoulli(rng, kObservable);
      e.effect = bernoulli(rng, table ? kDrinkRequest : kDirtEffect);
      here = e.room;
      agenda.push_back(e);
    }
  }

  std::ostringstream y;
  y << "# " << header << "\n";
  y << "include: " << include_path << "\n";
  y << "problem: " << problem_name(setup, key) << "\n\n";
  std::vector<std::string> rooms;
  for (int r = 0; r < setup.rooms; ++r) rooms.push_back(room(r));
  y << "objects:\n  room: " << yaml_list(rooms) << "\n  location: [dock]\n\n";

  y << "human-actions:\n";
  int number = 0;
  for (const auto& agenda : agendas) {
    for (const Event& e : agenda) {
      const std::string r = room(e.room);
      std::vector<std::string> effects, observe;
      if (e.move) effects.push_back("human-in := " + r);
      if (e.effect && table) {
        effects.push_back("human-wants-drink := true");
        effects.push_back("request-time := time");
      } else if (e.effect) {
        effects.push_back("dirt(" + r + ") := dirt(" + r + ") + 1");
      }
      if (e.observable) {
        observe.push_back("human-in = " + r);
        if (e.effect && table) observe.push_back("human-wants-drink = true");
      }
      y << "  - action: e" << ++number << "\n    duration: " << e.duration << "\n";
      if (!effects.empty()) y << "    effects: " << quoted_list(effects) << "\n";
      if (!observe.empty()) y << "    observe: " << quoted_list(observe) << "\n";
    }
  }

  y << "\nagendas:\n";
  const std::vector<std::string> p = equal_probabilities(key.agendas);
  number = 0;
  for (std::size_t i = 0; i < agendas.size(); ++i) {
    std::vector<std::string> actions;
    for (std::size_t j = 0; j < agendas[i].size(); ++j) actions.push_back(numbered('e', ++number));
    y << "  - name: A" << i + 1 << "\n    probability: " << p[i] << "\n    actions: " << yaml_list(actions) << "\n";
  }

  y << "\ninitial-state:\n  robot-in: dock\n  human-in: " << room(start_room) << "\n";
  if (table) {
    y << "  fridge-in: r1\n  human-wants-drink: false\n  robot-has-drink: false\n  request-time: 0\n";
  } else {
    for (int r = 0; r < setup.rooms; ++r) y << "  dirt(" << room(r) << "): " << dirt[static_cast<std::size_t>(r)] << "\n";
  }

  y << "\ngoals:\n";
  if (table) {
    y << "  - {name: docked, formula: \"robot-in = dock\", weight: 1}\n";
  } else {
    const std::vector<std::string> w = equal_probabilities(setup.rooms + 1);
    for (int r = 0; r < setup.rooms; ++r)
      y << "  - {name: clean-" << room(r) << ", formula: \"dirt(" << room(r) << ") = 0\", weight: "
        << w[static_cast<std::size_t>(r)] << "}\n";
    y << "  - {name: docked, formula: \"robot-in = dock\", weight: " << w.back() << "}\n";
  }
  y << "\nrequire-agendas: completed\n";
  return y.str();
}

std::string default_domain_file(const Setup& setup) {
  return (std::filesystem::path(COHABIT_SOURCE_DIR) / "scenarios" / setup.domain / "domain.yaml").string();
}


}  // namespace cohabit::experiments
