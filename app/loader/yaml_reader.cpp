// Checked access to YAML nodes: locations, scalars, numbers, lists and keyed maps.
#include "app/loader/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/loader/numbers.h"
#include "planner/suggest.h"

namespace cohabit::app::yaml {

using planner::Number;
using planner::SourceLoc;
using planner::Text;

std::optional<std::string> read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // No more than one byte past the largest file a loader parses: enough for it to say so.
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::string text(ec ? kMaxFileBytes + 1 : std::min<std::uintmax_t>(size, kMaxFileBytes) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return std::nullopt;
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

namespace {

std::vector<std::string> split_lines(const std::string& source) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string::npos) end = source.size();
    std::string line = source.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::string quote(std::string_view s) {
  std::string out;  // built step by step: `"'" + std::string(s)` trips a GCC 12 -Wrestrict false positive
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

}  // namespace

FileReader::FileReader(std::string path, const std::string& source, planner::Diagnostics& diags)
    : path_(std::move(path)), lines_(split_lines(source)), diags_(diags) {}

SourceLoc FileReader::loc(const YAML::Node& node) const { return loc(node, SourceLoc{path_, 0, 0}); }

SourceLoc FileReader::loc(const YAML::Node& node, const SourceLoc& fallback) const {
  if (!node.IsDefined() || node.IsNull()) return fallback;  // an empty value's mark is the next token
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return fallback;
  return SourceLoc{path_, m.line + 1, m.column + 1};
}

std::optional<Text> FileReader::text(const YAML::Node& node, std::string_view what, const SourceLoc& where) {
  if (!node.IsScalar()) {
    error(loc(node, where), "expected a string for " + quote(what) + ", got " + describe_node(node));
    return std::nullopt;
  }
  Text t;
  t.text = node.Scalar();
  t.loc = loc(node, where);
  t.col_step = 0;
  const YAML::Mark m = node.Mark();
  if (m.line < 0 || static_cast<std::size_t>(m.line) >= lines_.size()) return t;
  const std::string& line = lines_[static_cast<std::size_t>(m.line)];
  std::size_t c = static_cast<std::size_t>(m.column);
  // Skip a tag or anchor in front of the scalar (`!!str "x"`, `&a x`).
  while (c < line.size() && (line[c] == '!' || line[c] == '&')) {
    while (c < line.size() && line[c] != ' ' && line[c] != '\t') ++c;
    while (c < line.size() && (line[c] == ' ' || line[c] == '\t')) ++c;
  }
  if (c >= line.size()) return t;
  const char open = line[c];
  const bool quoted = open == '"' || open == '\'';
  const std::size_t start = quoted ? c + 1 : c;
  t.loc.col = static_cast<int>(start) + 1;
  const std::size_t end = start + t.text.size();
  // Columns map one-to-one only when the source spells the value literally on this line
  // (no escapes, no folding), and for quoted text the closing quote follows.
  const bool literal = end <= line.size() && line.compare(start, t.text.size(), t.text) == 0 &&
                       (!quoted || (end < line.size() && line[end] == open));
  if (literal) t.col_step = 1;
  return t;
}

std::optional<Number> FileReader::number(const YAML::Node& node, std::string_view what, const SourceLoc& where) {
  const SourceLoc at = loc(node, where);
  if (!node.IsScalar()) {
    error(at, "expected a number for " + quote(what) + ", got " + describe_node(node));
    return std::nullopt;
  }
  const std::optional<double> v = read_decimal(node.Scalar());
  if (!v) {
    error(at, "expected a number for " + quote(what) + ", got " + describe_node(node));
    return std::nullopt;
  }
  return Number{*v, at};
}

std::optional<Number> FileReader::positive(const YAML::Node& node, std::string_view what, const SourceLoc& where) {
  std::optional<Number> n = number(node, what, where);
  if (n && !(n->value > 0.0)) {
    error(n->loc, quote(what) + " must be positive, got " + node.Scalar());
    return std::nullopt;
  }
  return n;
}

std::optional<Number> FileReader::number_in(const YAML::Node& node, std::string_view what, const SourceLoc& where,
                                            double min, double max, bool above_min) {
  std::optional<Number> n = number(node, what, where);
  if (n && !((above_min ? n->value > min : n->value >= min) && n->value <= max)) {
    error(n->loc, quote(what) + " must be a number " + (above_min ? "greater than " : "from ") + bound_text(min) +
                      (above_min ? " and at most " : " to ") + bound_text(max) + ", got " + node.Scalar());
    return std::nullopt;
  }
  return n;
}

std::optional<std::uint64_t> FileReader::whole(const YAML::Node& node, std::string_view what, const SourceLoc& where,
                                               std::uint64_t min, std::uint64_t max) {
  const SourceLoc at = loc(node, where);
  const std::optional<std::uint64_t> v = node.IsScalar() ? read_digits(node.Scalar()) : std::nullopt;
  if (!v || *v < min || *v > max) {
    error(at, "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) + " for " +
                  quote(what) + " (decimal digits only), got " + describe_node(node));
    return std::nullopt;
  }
  return v;
}

bool FileReader::at_most(const YAML::Node& node, std::string_view what, const SourceLoc& where, std::size_t max,
                         std::string_view noun) {
  if (!(node.IsSequence() || node.IsMap()) || node.size() <= max) return true;
  error(loc(node, where), quote(what) + " has " + std::to_string(node.size()) + " " + std::string(noun) +
                              "; at most " + std::to_string(max) + " are allowed");
  return false;
}

namespace {

/// Records, per document of a YAML stream, whether it is empty (a lone null) and where its content
/// starts, without building nodes.
class DocumentShapes : public YAML::EventHandler {
 public:
  struct Document {
    bool empty = true;
    YAML::Mark start = YAML::Mark::null_mark();
  };
  [[nodiscard]] const std::vector<Document>& documents() const { return docs_; }

  void OnDocumentStart(const YAML::Mark&) override { docs_.emplace_back(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, true);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, true);
  }
  void OnMapEnd() override {}

 private:
  // The first node event of a document is its root's (its start stays set after that).
  void node(const YAML::Mark& mark, bool content) {
    if (docs_.empty()) return;
    Document& d = docs_.back();
    if (!d.start.is_null()) return;
    d.start = mark;
    d.empty = !content;
  }
  std::vector<Document> docs_;
};

}  // namespace

std::optional<YAML::Node> load_document(FileReader& reader, const std::string& source, std::string_view what) {
  if (source.size() > kMaxFileBytes) {
    reader.error({reader.path(), 1, 1}, "the file is larger than " + std::to_string(kMaxFileBytes >> 20) +
                                            " MiB, the most cohabit reads");
    return std::nullopt;
  }
  const auto syntax_error = [&](const YAML::Exception& e) {
    std::string msg = "yaml syntax error: " + e.msg;
    if (e.msg == "illegal map value") msg += " (quote text that contains ': ')";
    reader.error(e.mark.is_null() ? SourceLoc{reader.path(), 1, 1}
                                  : SourceLoc{reader.path(), e.mark.line + 1, e.mark.column + 1},
                 std::move(msg));
  };
  // The documents are counted first, at most three of them, instead of YAML::LoadAll: yaml-cpp
  // 0.7 (Debian 12) loops forever in LoadAll, allocating, on a ',' at the root of a document
  // (`, x`, `--- ,`): its parser reports the same empty document again and again without
  // consuming the ',' (yaml-cpp issue 1040; fixed upstream after 0.8). Found by fuzz/fuzz_home.
  DocumentShapes shapes;
  try {
    std::istringstream in(source);
    YAML::Parser parser(in);
    while (shapes.documents().size() < 3 && parser.HandleNextDocument(shapes)) {
    }
  } catch (const YAML::Exception& e) {
    syntax_error(e);
    return std::nullopt;
  }
  const auto& docs = shapes.documents();
  const SourceLoc start{reader.path(), 1, 1};
  for (std::size_t i = 1; i < docs.size(); ++i) {
    // The parser went nowhere between two empty documents: the stuck ',' above (`!x ,` first
    // gives the tag's empty document, then the stuck ones).
    const YAML::Mark& m = docs[i].start;
    if (!docs[i - 1].empty || !docs[i].empty || m.is_null() || docs[i - 1].start.pos != m.pos) continue;
    reader.error(SourceLoc{reader.path(), m.line + 1, m.column + 1},
                 "yaml syntax error: unexpected ',' (a ',' separates the entries of [ ] or { } only)");
    return std::nullopt;
  }
  if (docs.empty() || docs.front().empty) {
    // Nothing but comments, blank lines or a bare `~`: the mistake is the whole file, at its start.
    reader.error(start, "the file is empty (expected " + std::string(what) + ")");
    return std::nullopt;
  }
  if (docs.size() > 1) {
    const YAML::Mark& m = docs[1].start;
    const SourceLoc at = docs[1].empty || m.is_null() ? start : SourceLoc{reader.path(), m.line + 1, m.column + 1};
    reader.error(at, "a second YAML document ('---'): a file holds one " + std::string(what));
    return std::nullopt;
  }
  try {
    return YAML::Load(source);  // the one document, now known to end
  } catch (const YAML::Exception& e) {
    syntax_error(e);
    return std::nullopt;
  }
}

std::optional<Number> FileReader::minutes(const YAML::Node& node, std::string_view what, const SourceLoc& where,
                                          bool strictly_positive, double max) {
  std::optional<Number> n = number(node, what, where);
  if (!n) return n;
  if (n->value > max && n->value == std::floor(n->value)) {
    error(n->loc, quote(what) + " must be at most " + bound_text(max) + " minutes, got " + node.Scalar());
    return std::nullopt;
  }
  if (n->value != std::floor(n->value) || std::fabs(n->value) > max) {
    error(n->loc, "expected a whole number of minutes for " + quote(what) + ", got " + node.Scalar());
    return std::nullopt;
  }
  if (strictly_positive && n->value <= 0.0) {
    error(n->loc, quote(what) + " must be positive, got " + node.Scalar());
    return std::nullopt;
  }
  if (!strictly_positive && n->value < 0.0) {
    error(n->loc, quote(what) + " must not be negative, got " + node.Scalar());
    return std::nullopt;
  }
  return n;
}

std::vector<Text> FileReader::text_list(const YAML::Node& node, std::string_view what, const SourceLoc& where) {
  std::vector<Text> out;
  if (node.IsScalar()) {
    if (auto t = text(node, what, where)) out.push_back(std::move(*t));
    return out;
  }
  if (!node.IsSequence()) {
    error(loc(node, where), "expected a list of strings for " + quote(what) + ", got " + describe_node(node));
    return out;
  }
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) {
      error(loc(item, loc(node, where)),
            "expected a list of strings for " + quote(what) + ", got " + describe_node(item) + " in the list");
      continue;
    }
    if (auto t = text(item, what, where)) out.push_back(std::move(*t));
  }
  return out;
}

bool FileReader::expect_map(const YAML::Node& node, std::string_view what, const SourceLoc& where, bool null_ok) {
  if (node.IsMap() || (null_ok && (node.IsNull() || !node.IsDefined()))) return true;
  error(loc(node, where), "expected a map for " + quote(what) + ", got " + describe_node(node));
  return false;
}

bool FileReader::expect_list(const YAML::Node& node, std::string_view what, const SourceLoc& where, bool null_ok) {
  if (node.IsSequence() || (null_ok && (node.IsNull() || !node.IsDefined()))) return true;
  error(loc(node, where), "expected a list for " + quote(what) + ", got " + describe_node(node));
  return false;
}

Fields::Fields(FileReader& reader, const YAML::Node& map, std::string context,
               std::initializer_list<std::string_view> keys)
    : reader_(reader), context_(std::move(context)), loc_(reader.loc(map)) {
  const std::vector<std::string> known(keys.begin(), keys.end());
  std::set<std::string, std::less<>> seen;
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      reader_.error(reader_.loc(kv.first, loc_), "expected a key name " + context_ + ", got " + describe_node(kv.first));
      continue;
    }
    std::optional<Text> key = reader_.text(kv.first, "key", loc_);
    if (!key) continue;
    if (std::find(known.begin(), known.end(), key->text) == known.end()) {
      std::string msg = "unknown key " + quote(key->text) + " " + context_;
      const std::string hint = planner::did_you_mean(key->text, known);
      if (!hint.empty()) {
        msg += hint;
        // The key it most likely meant is then not reported missing as well.
        for (const std::string& k : known)
          if (planner::did_you_mean(key->text, {k}) == hint) suggested_.insert(k);
      } else {
        msg += " (expected one of:";
        for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : " ") + known[i];
        msg += ")";
      }
      reader_.error(key->loc, std::move(msg));
      continue;
    }
    if (!seen.insert(key->text).second) {
      reader_.error(key->loc, "duplicate key " + quote(key->text) + " " + context_);
      continue;
    }
    entries_.push_back(Entry{std::move(*key), kv.second});
  }
}

const Entry* Fields::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key.text == key) return &e;
  return nullptr;
}

const Entry* Fields::require(std::string_view key) {
  const Entry* e = find(key);
  if (e == nullptr && suggested_.find(key) == suggested_.end())
    reader_.error(loc_, "missing key " + quote(key) + " " + context_);
  return e;
}

std::optional<Text> Fields::required_text(std::string_view key) {
  const Entry* e = require(key);
  return e ? reader_.text(e->value, key, e->key.loc) : std::nullopt;
}

std::optional<Text> Fields::optional_text(std::string_view key) {
  const Entry* e = find(key);
  return e ? reader_.text(e->value, key, e->key.loc) : std::nullopt;
}

std::optional<Number> Fields::optional_in(std::string_view key, double min, double max, bool above_min) {
  const Entry* e = find(key);
  return e ? reader_.number_in(e->value, key, e->key.loc, min, max, above_min) : std::nullopt;
}

std::optional<Number> Fields::required_positive(std::string_view key) {
  const Entry* e = require(key);
  return e ? reader_.positive(e->value, key, e->key.loc) : std::nullopt;
}

std::optional<Number> Fields::optional_positive(std::string_view key) {
  const Entry* e = find(key);
  return e ? reader_.positive(e->value, key, e->key.loc) : std::nullopt;
}

std::vector<Entry> named_entries(FileReader& reader, const YAML::Node& map, std::string_view what,
                                 const SourceLoc& where) {
  std::vector<Entry> out;
  if (!reader.expect_map(map, what, where) || !map.IsMap()) return out;
  std::set<std::string, std::less<>> seen;
  for (const auto& kv : map) {
    const SourceLoc at = reader.loc(kv.first, reader.loc(map, where));
    if (!kv.first.IsScalar()) {
      reader.error(at, "expected a name as key in " + quote(what) + ", got " + describe_node(kv.first) +
                           " (quote names that contain ': ')");
      continue;
    }
    std::optional<Text> key = reader.text(kv.first, what, where);
    if (!key) continue;
    if (!seen.insert(key->text).second) {
      reader.error(key->loc, "duplicate key " + quote(key->text) + " in " + quote(what));
      continue;
    }
    out.push_back(Entry{std::move(*key), kv.second});
  }
  return out;
}

}  // namespace cohabit::app::yaml
