// Reading a scenario's `expect:` section, and telling scenarios from other YAML files.
#include "app/loader/scenario_expect.h"

#include <limits>
#include <set>
#include <string_view>

#include "app/loader/numbers.h"
#include "app/loader/yaml_reader.h"
#include "planner/suggest.h"
#include "sim/human.h"
#include "sim/sensors.h"

namespace cohabit::app {

using executor::CompareOp;
using executor::ExpectCase;
using executor::FigureKind;
using planner::SourceLoc;
using planner::Text;
using yaml::FileReader;

namespace {

/// The keys of a case that choose its runs rather than bound a figure.
constexpr std::string_view kSelectors[] = {"agenda", "seed", "noise", "sigma", "controller"};

/// The most values one selector may list.
constexpr std::size_t kMaxSelectorValues = 1000;

/// summary.json's figures that take no bound, and why.
std::string unboundable(std::string_view key) {
  if (key == "planning-seconds") return "wall-clock time differs from run to run";
  if (key == "true-agenda") return "it is chosen with 'agenda'";
  if (key == "scenario" || key == "verdict") return "it is a sentence, not a figure (bound 'outcome' and the figures it is made of)";
  return "";
}

std::vector<std::string> known_keys() {
  std::vector<std::string> keys(std::begin(kSelectors), std::end(kSelectors));
  for (const executor::FigureInfo& f : executor::expect_figures()) keys.emplace_back(f.name);
  return keys;
}

/// The values of a selector: one scalar or a list of them, each read by `one`.
template <typename T, typename Read>
std::vector<T> read_values(FileReader& r, const YAML::Node& node, const Text& key, Read one) {
  std::vector<T> out;
  if (!r.at_most(node, key.text, key.loc, kMaxSelectorValues, "values")) return out;
  if (node.IsSequence()) {
    if (node.size() == 0) r.error(r.loc(node, key.loc), "expected at least one value for '" + key.text + "', got an empty list");
    for (const YAML::Node& item : node)
      if (auto v = one(item)) out.push_back(*v);
  } else if (node.IsScalar()) {
    if (auto v = one(node)) out.push_back(*v);
  } else {
    r.error(r.loc(node, key.loc), "expected a value or a list of values for '" + key.text + "', got " + yaml::describe_node(node));
  }
  return out;
}

/// Reads the selector `key` of a case.
void read_selector(FileReader& r, const Text& key, const YAML::Node& value, ExpectCase& c) {
  const SourceLoc& at = key.loc;
  if (key.text == "agenda") {
    c.agendas = read_values<std::string>(r, value, key, [&](const YAML::Node& n) -> std::optional<std::string> {
      auto t = r.text(n, "agenda", at);
      return t ? std::optional<std::string>(t->text) : std::nullopt;
    });
  } else if (key.text == "seed") {
    c.seeds = read_values<std::uint64_t>(r, value, key, [&](const YAML::Node& n) {
      return r.whole(n, "seed", at, 0, std::numeric_limits<std::uint64_t>::max());
    });
  } else if (key.text == "noise" || key.text == "sigma") {
    const double max = key.text == "noise" ? sim::kMaxNoise : sim::kMaxRelativeSigma;
    auto& list = key.text == "noise" ? c.noises : c.sigmas;
    list = read_values<double>(r, value, key, [&](const YAML::Node& n) -> std::optional<double> {
      auto v = r.number_in(n, key.text, at, 0.0, max);
      return v ? std::optional<double>(v->value) : std::nullopt;
    });
  } else {
    c.controllers = read_values<executor::ControllerKind>(
        r, value, key, [&](const YAML::Node& n) -> std::optional<executor::ControllerKind> {
          const auto t = r.text(n, "controller", at);
          if (!t) return std::nullopt;
          if (const auto k = executor::controller_from_string(t->text)) return k;
          std::vector<std::string> names;
          for (const auto k : executor::all_controllers()) names.emplace_back(executor::to_string(k));
          std::string all;
          for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
          r.error(t->loc, "unknown controller '" + t->text + "'" + planner::did_you_mean(t->text, names) + " (expected " + all + ")");
          return std::nullopt;
        });
  }
}

/// `OP VALUE` (or VALUE alone, meaning ==) for figure `f`, written at `t`.
std::optional<executor::Bound> read_bound(FileReader& r, const executor::FigureInfo& f, const Text& t) {
  executor::Bound b;
  b.figure = std::string(f.name);
  b.line = t.loc.line;
  b.col = t.loc.col;
  const std::string& s = t.text;
  std::size_t i = s.find_first_not_of(' ');
  if (i == std::string::npos) i = s.size();
  static constexpr std::pair<std::string_view, CompareOp> kOps[] = {
      {">=", CompareOp::ge}, {"<=", CompareOp::le}, {"==", CompareOp::eq}, {"!=", CompareOp::ne},
      {">", CompareOp::gt},  {"<", CompareOp::lt}};
  std::string_view op_text;
  for (const auto& [text, op] : kOps)
    if (s.compare(i, text.size(), text) == 0) {
      b.op = op;
      op_text = text;
      break;
    }
  // A stray '=' or '!' (`= 1`, `=> 1`) is a mistyped operator, not a value.
  if (op_text.empty() && i < s.size() && (s[i] == '=' || s[i] == '!')) {
    r.error(t.at(i), "unknown operator in '" + s + "' for '" + b.figure + "' (expected >=, <=, ==, !=, > or <)");
    return std::nullopt;
  }
  std::size_t v = s.find_first_not_of(' ', i + op_text.size());
  std::size_t end = s.find_last_not_of(' ');
  b.text = v == std::string::npos ? "" : s.substr(v, end + 1 - v);
  if (v == std::string::npos) v = s.size();
  const std::string shown_op = op_text.empty() ? "" : "'" + std::string(op_text) + "' ";
  if (f.kind == FigureKind::real || f.kind == FigureKind::count) {
    const std::optional<double> n = read_decimal(b.text);
    if (!n) {
      r.error(t.at(v), "expected a number " + (op_text.empty() ? std::string("") : "after " + shown_op) + "for '" + b.figure +
                           "' (e.g. \">= 0.999\"), got '" + b.text + "'");
      return std::nullopt;
    }
    b.number = *n;
    return b;
  }
  if (b.op != CompareOp::eq && b.op != CompareOp::ne) {
    r.error(t.at(i), "'" + b.figure + "' is a word, not a number: it takes '==' or '!=' (or the word alone), not '" +
                         std::string(op_text) + "'");
    return std::nullopt;
  }
  if (b.text.empty() || b.text.find(' ') != std::string::npos) {
    r.error(t.at(v), "expected one word " + (op_text.empty() ? std::string("") : "after " + shown_op) + "for '" + b.figure +
                         "', got '" + b.text + "'");
    return std::nullopt;
  }
  if (!f.values.empty()) {
    std::vector<std::string> words(f.values.begin(), f.values.end());
    if (std::find(words.begin(), words.end(), b.text) == words.end()) {
      std::string all;
      for (const std::string& w : words) all += (all.empty() ? "" : ", ") + w;
      r.error(t.at(v), "'" + b.figure + "' is never '" + b.text + "'" + planner::did_you_mean(b.text, words) + " (it is one of " +
                           all + ")");
      return std::nullopt;
    }
  }
  return b;
}

/// The runs a case selects (0 when they are more than kMaxExpectRuns).
std::size_t runs_of(const ExpectCase& c) {
  std::size_t n = 1;
  for (const std::size_t k : {c.agendas.size(), c.seeds.size(), c.noises.size(), c.sigmas.size(), c.controllers.size()}) {
    const std::size_t m = std::max<std::size_t>(1, k);
    if (n > kMaxExpectRuns / m + 1) return 0;
    n *= m;
  }
  return n;
}

/// Reads one case into `cases`; false when it is no map (and nothing was added).
bool read_case(FileReader& r, const YAML::Node& node, const SourceLoc& at, std::vector<ExpectCase>& cases) {
  if (!r.expect_map(node, "an expect case", at, false)) return false;
  ExpectCase c;
  c.line = at.line;
  c.col = at.col;
  std::set<std::string, std::less<>> seen;
  const std::vector<std::string> keys = known_keys();
  bool any_bound_key = false;  // a misspelt figure is reported as such, not as a case without bounds
  for (const auto& kv : node) {
    const std::optional<Text> key = r.text(kv.first, "a key of an expect case", at);
    if (!key) continue;
    if (!seen.insert(key->text).second) {
      r.error(key->loc, "duplicate key '" + key->text + "' in an expect case");
      continue;
    }
    if (std::find(std::begin(kSelectors), std::end(kSelectors), key->text) != std::end(kSelectors)) {
      read_selector(r, *key, kv.second, c);
      continue;
    }
    any_bound_key = true;
    const executor::FigureInfo* f = executor::find_figure(key->text);
    if (f == nullptr) {
      const std::string why = unboundable(key->text);
      if (!why.empty())
        r.error(key->loc, "'" + key->text + "' takes no bound: " + why);
      else
        r.error(key->loc, "unknown figure '" + key->text + "' in an expect case" + planner::did_you_mean(key->text, keys) +
                              " (docs/simulator.md, \"Expectations\", lists the figures)");
      continue;
    }
    const std::optional<Text> value = r.text(kv.second, key->text, key->loc);
    if (!value) continue;
    if (auto b = read_bound(r, *f, *value)) c.bounds.push_back(std::move(*b));
  }
  if (!any_bound_key) r.error(at, "an expect case with no bound (e.g. success-degree: \">= 0.999\")");
  cases.push_back(std::move(c));
  return true;
}

}  // namespace

void read_scenario_expect(FileReader& r, const yaml::Entry& entry, std::vector<ExpectCase>& cases) {
  const SourceLoc at = r.loc(entry.value, entry.key.loc);
  if (!entry.value.IsSequence() || entry.value.size() == 0) {
    r.error(at, "expected a list of cases for 'expect', each a map of bounds (e.g. - {success-degree: \">= 0.999\"}), got " +
                    (entry.value.IsSequence() ? std::string("an empty list") : yaml::describe_node(entry.value)));
    return;
  }
  if (!r.at_most(entry.value, "expect", entry.key.loc, kMaxExpectCases, "cases")) return;
  std::size_t runs = 0;
  for (const YAML::Node& item : entry.value) {
    const SourceLoc item_at = r.loc(item, at);
    if (!read_case(r, item, item_at, cases)) continue;
    const std::size_t n = runs_of(cases.back());
    runs = n == 0 ? kMaxExpectRuns + 1 : runs + n;
    if (runs > kMaxExpectRuns) {
      r.error(item_at, "the expect cases select more than " + std::to_string(kMaxExpectRuns) +
                           " runs together (every combination of a case's agendas, seeds, noise levels, spreads and "
                           "controllers is one run)");
      return;
    }
  }
}

std::optional<bool> is_scenario_file(const std::string& path, planner::Diagnostics& diags) {
  const std::optional<std::string> source = yaml::read_file(path);
  if (!source) {
    diags.error({path, 0, 0}, "cannot open file '" + path + "'");
    return std::nullopt;
  }
  FileReader r(path, *source, diags);
  const std::size_t before = diags.items().size();
  const std::optional<YAML::Node> doc = yaml::load_document(r, *source, "a YAML file");
  if (!doc) return std::nullopt;
  try {
    if (!doc->IsMap()) return false;
    for (const auto& kv : *doc)
      if (kv.first.IsScalar() && (kv.first.Scalar() == "home" || kv.first.Scalar() == "human")) return true;
  } catch (const YAML::Exception& e) {
    diags.error({path, 1, 1}, "cannot read yaml: " + e.msg);
  }
  if (diags.items().size() != before) return std::nullopt;
  return false;
}

}  // namespace cohabit::app
