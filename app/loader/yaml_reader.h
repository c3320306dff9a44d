// Checked access to the nodes of one YAML file, for the problem loader.
//
// A FileReader knows the file's path and source lines, so every scalar it hands out becomes a
// planner::Text with an exact SourceLoc: for a quoted single-line scalar the location of the first
// character inside the quotes, for a block or multi-line scalar the node's start with col_step 0.
// Every check it makes (wrong kind of node, not a number, unknown or missing key) is reported to
// the Diagnostics and reading goes on, so one pass finds every mistake of a file.
// Internal to app/loader: nothing outside the loader sees yaml-cpp types.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "planner/spec.h"

namespace cohabit::app::yaml {

/// A whole file's contents (of a file larger than kMaxFileBytes, one byte more than that); nullopt
/// when it cannot be opened or is not a regular file.
[[nodiscard]] std::optional<std::string> read_file(const std::string& path);

/// How a node is named in a "got ..." message: `a map`, `a sequence`, `nothing`, `'abc'`.
[[nodiscard]] std::string describe_node(const YAML::Node& node);

/// Reads scalars of one file into Text and Number values, reporting type errors.
class FileReader {
 public:
  /// `path` is the file path as given (it goes into every SourceLoc); `source` its contents.
  FileReader(std::string path, const std::string& source, planner::Diagnostics& diags);

  /// The file path as given.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Where `node` starts, or `fallback` when it carries no mark (an empty value).
  [[nodiscard]] planner::SourceLoc loc(const YAML::Node& node, const planner::SourceLoc& fallback) const;
  /// Where `node` starts (line 0 when it carries no mark).
  [[nodiscard]] planner::SourceLoc loc(const YAML::Node& node) const;
  /// Records an error.
  void error(const planner::SourceLoc& loc, std::string message) { diags_.error(loc, std::move(message)); }
  /// How many errors have been recorded so far (in every file sharing the Diagnostics): the index
  /// the next one gets, for an error the loader may withdraw once every file is read.
  [[nodiscard]] std::size_t error_count() const { return diags_.items().size(); }

  /// A scalar as Text, located at its first character (inside the quotes). Reports
  /// `expected a string for 'what', got ...` for anything but a scalar. `where` locates empty values.
  std::optional<planner::Text> text(const YAML::Node& node, std::string_view what, const planner::SourceLoc& where);
  /// A number; reports `expected a number for 'what', got ...`.
  std::optional<planner::Number> number(const YAML::Node& node, std::string_view what,
                                        const planner::SourceLoc& where);
  /// A number that must be > 0.
  std::optional<planner::Number> positive(const YAML::Node& node, std::string_view what,
                                          const planner::SourceLoc& where);
  /// A number from `min` to `max` (`min` excluded when `above_min`); reports `'what' must be a
  /// number from MIN to MAX, got V` (or `greater than MIN and at most MAX`).
  std::optional<planner::Number> number_in(const YAML::Node& node, std::string_view what,
                                           const planner::SourceLoc& where, double min, double max,
                                           bool above_min = false);
  /// A whole number of minutes, > 0 when `strictly_positive`, else >= 0, at most `max`.
  std::optional<planner::Number> minutes(const YAML::Node& node, std::string_view what,
                                         const planner::SourceLoc& where, bool strictly_positive,
                                         double max = 1e9);
  /// A whole number of decimal digits (no sign, point or exponent) from `min` to `max`.
  std::optional<std::uint64_t> whole(const YAML::Node& node, std::string_view what, const planner::SourceLoc& where,
                                     std::uint64_t min, std::uint64_t max);
  /// True when the sequence or map `node` has at most `max` entries; reports `'what' has N
  /// <noun>; at most MAX are allowed` at the node otherwise. Checked before the entries are read,
  /// so that a huge list is refused in the time it takes to count it.
  bool at_most(const YAML::Node& node, std::string_view what, const planner::SourceLoc& where, std::size_t max,
               std::string_view noun);

  /// A list of strings; a single string counts as a list of one. Reports
  /// `expected a list of strings for 'what', got ...`.
  std::vector<planner::Text> text_list(const YAML::Node& node, std::string_view what,
                                       const planner::SourceLoc& where);
  /// True when `node` is a map (an empty value counts as an empty map when `null_ok`); reports
  /// `expected a map for 'what', got ...` otherwise.
  bool expect_map(const YAML::Node& node, std::string_view what, const planner::SourceLoc& where,
                  bool null_ok = true);
  /// True when `node` is a sequence (or empty, when `null_ok`); reports
  /// `expected a list for 'what', got ...` otherwise.
  bool expect_list(const YAML::Node& node, std::string_view what, const planner::SourceLoc& where,
                   bool null_ok = true);

 private:
  std::string path_;
  std::vector<std::string> lines_;
  planner::Diagnostics& diags_;
};

/// The one YAML document of `reader`'s file, whose text is `source`; nullopt after reporting a
/// syntax error (at yaml-cpp's line:col, `1:1` when it knows none), an empty document (`the file
/// is empty (expected WHAT)`: no content, comments only, or a bare `~`) or a second document. Every
/// loader reads its file through it, so none accepts an empty file as an empty home or problem.
std::optional<YAML::Node> load_document(FileReader& reader, const std::string& source, std::string_view what);

/// The largest file a loader parses. yaml-cpp holds about a hundred times a file's size while it
/// reads it (a 0.8 MB list of 100 000 objects took 80 MB), so this keeps reading one file under
/// 2 GB; the shipped files are under 20 KB, a problem of 100 000 objects under 1 MB.
inline constexpr std::size_t kMaxFileBytes = std::size_t{16} << 20;

/// One entry of a YAML map: its key (as Text) and its value.
struct Entry {
  planner::Text key;
  YAML::Node value;
};

/// The entries of a YAML map that holds a fixed set of keys (a goal, an action, the top level).
/// Construction reports unknown keys, with a suggestion, and duplicate keys.
class Fields {
 public:
  /// `context` completes messages: `in goal` gives `unknown key 'x' in goal`.
  Fields(FileReader& reader, const YAML::Node& map, std::string context,
         std::initializer_list<std::string_view> keys);

  /// The entry for `key`, or nullptr when it is absent.
  [[nodiscard]] const Entry* find(std::string_view key) const;
  /// The entry for `key`; reports `missing key 'key' in ...` when absent.
  const Entry* require(std::string_view key);
  /// Where the map starts (missing keys are reported there).
  [[nodiscard]] const planner::SourceLoc& loc() const { return loc_; }
  /// The entries in document order, unknown keys left out.
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

  /// Required / optional scalar text, number and list-of-strings fields.
  std::optional<planner::Text> required_text(std::string_view key);
  std::optional<planner::Text> optional_text(std::string_view key);
  /// An optional number from `min` to `max` (FileReader::number_in()).
  std::optional<planner::Number> optional_in(std::string_view key, double min, double max, bool above_min = false);
  std::optional<planner::Number> required_positive(std::string_view key);
  std::optional<planner::Number> optional_positive(std::string_view key);

 private:
  FileReader& reader_;
  std::string context_;
  planner::SourceLoc loc_;
  std::vector<Entry> entries_;
  std::set<std::string, std::less<>> suggested_;  ///< known keys an unknown one was said to mean
};

/// The entries of a map whose keys are names (types, objects, functions, definitions,
/// initial-state). Non-scalar keys are reported (`expected a name as key in 'what', got a map`)
/// and left out. Reports a non-map value via FileReader::expect_map.
std::vector<Entry> named_entries(FileReader& reader, const YAML::Node& map, std::string_view what,
                                 const planner::SourceLoc& where);

}  // namespace cohabit::app::yaml
