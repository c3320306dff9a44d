#include "recognition/kasteren.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace cohabit::recognition::kasteren {

namespace {

constexpr std::array<const char*, 12> kMonths{"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                              "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t days_from_civil(std::int64_t y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

struct Civil {
  std::int64_t year;
  int month;
  int day;
};

Civil civil_from_days(std::int64_t z) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {yoe + era * 400 + (m <= 2), m, d};
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

bool parse_digits(std::string_view s, int& out) {
  if (s.empty()) return false;
  for (const char c : s)
    if (c < '0' || c > '9') return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// One tab-separated field of a line, with its 1-based column.
struct Field {
  std::string_view text;
  int column;
};

std::vector<Field> split_tabs(std::string_view line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', begin);
    const std::size_t end = tab == std::string_view::npos ? line.size() : tab;
    fields.push_back({line.substr(begin, end - begin), static_cast<int>(begin) + 1});
    if (tab == std::string_view::npos) return fields;
    begin = tab + 1;
  }
}

bool blank(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }

/// Which of the two files is being read: its header, and how to check its ID and value columns.
struct FileKind {
  std::vector<std::string_view> header;
  const char* id_word;  // "sensor" or "activity"
  bool has_value;
};

std::string id_list(bool sensors) {
  std::string s;
  auto add = [&s](int id) { s += (s.empty() ? "" : ", ") + std::to_string(id); };
  if (sensors) for (const int id : kSensorIds) add(id);
  else for (const int id : kActivityIds) add(id);
  return s;
}

std::vector<Interval> parse_file(std::string_view text, const std::string& file, const FileKind& kind,
                                 int* declared_rows) {
  // Lines, each without its line end (the files are CRLF; LF alone is accepted too).
  std::vector<std::string_view> lines;
  for (std::size_t begin = 0; begin <= text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  std::string header_text;
  for (const std::string_view h : kind.header) header_text += (header_text.empty() ? "" : "<TAB>") + std::string(h);
  if (lines.empty() || split_tabs(lines[0]).size() != kind.header.size())
    throw DataError(file, 1, 1, "expected the header `" + header_text + "`");
  const std::vector<Field> head = split_tabs(lines[0]);
  for (std::size_t k = 0; k < head.size(); ++k)
    if (head[k].text != kind.header[k])
      throw DataError(file, 1, head[k].column, "expected the header `" + header_text + "`");
  const std::vector<Field> dashes = lines.size() > 1 ? split_tabs(lines[1]) : std::vector<Field>{};
  bool dashes_ok = dashes.size() == kind.header.size();
  for (const Field& f : dashes) dashes_ok = dashes_ok && !f.text.empty() && f.text.find_first_not_of('-') == std::string_view::npos;
  if (!dashes_ok) throw DataError(file, 2, 1, "expected a line of dashes under each header name");

  std::vector<Interval> rows;
  std::size_t i = 2;
  for (; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const int ln = static_cast<int>(i) + 1;
    if (blank(line)) continue;
    if (line.rfind("Length:", 0) == 0) {
      std::string_view n = line.substr(7);
      while (!n.empty() && n.front() == ' ') n.remove_prefix(1);
      int value = 0;
      if (!parse_digits(n, value)) throw DataError(file, ln, 8, "expected the row count after `Length:`");
      // A lost or duplicated row shifts every figure measured on the data, so the trailer is
      // held against what was read (the public copy once lost a row and said nothing).
      if (static_cast<std::size_t>(value) != rows.size())
        throw DataError(file, ln, 8,
                        "expected `Length: " + std::to_string(rows.size()) + "` (the rows above), got " +
                            std::to_string(value) + ": a row is missing or extra");
      if (declared_rows != nullptr) *declared_rows = value;
      break;
    }
    const std::vector<Field> f = split_tabs(line);
    static constexpr std::array<const char*, 4> kWhat{"a start time", "an end time", "an ID", "the value 1"};
    if (f.size() < kind.header.size())
      throw DataError(file, ln, static_cast<int>(line.size()) + 1,
                      std::string("expected a tab and then ") + kWhat[f.size()]);
    if (f.size() > kind.header.size())
      throw DataError(file, ln, f[kind.header.size()].column - 1, "expected the end of the row");
    Interval row;
    row.line = ln;
    const std::optional<std::int64_t> start = parse_time(f[0].text);
    if (!start) throw DataError(file, ln, f[0].column, "expected a start time `DD-Mon-YYYY HH:MM:SS`");
    const std::optional<std::int64_t> end = parse_time(f[1].text);
    if (!end) throw DataError(file, ln, f[1].column, "expected an end time `DD-Mon-YYYY HH:MM:SS`");
    if (*end < *start) throw DataError(file, ln, f[1].column, "expected an end time not before the start time");
    row.start = *start;
    row.end = *end;
    const bool sensors = kind.has_value;
    if (!parse_digits(f[2].text, row.id))
      throw DataError(file, ln, f[2].column, std::string("expected an integer ") + kind.id_word + " ID");
    if ((sensors ? sensor_index(row.id) : class_of_activity(row.id)) < 0)
      throw DataError(file, ln, f[2].column,
                      std::string("expected a House A ") + kind.id_word + " ID (" + id_list(sensors) + "), got " +
                          std::string(f[2].text));
    if (kind.has_value && f[3].text != "1") throw DataError(file, ln, f[3].column, "expected the value 1");
    rows.push_back(row);
  }
  if (i >= lines.size())
    throw DataError(file, static_cast<int>(lines.size()), 1, "expected a last line `Length: N`");
  for (++i; i < lines.size(); ++i)
    if (!blank(lines[i])) throw DataError(file, static_cast<int>(i) + 1, 1, "expected nothing after the `Length:` line");
  return rows;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string(), 0, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DataError(path.string(), 0, 0, "cannot read the file");
  return text.str();
}

}  // namespace

DataError::DataError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message
                                  : file + ": error: " + message),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

const std::vector<std::string>& class_names() {
  static const std::vector<std::string> names{"idle",       "leave house",       "use toilet",     "take shower",
                                              "go to bed",  "prepare breakfast", "prepare dinner", "get drink"};
  return names;
}

const std::vector<std::string>& sensor_names() {
  static const std::vector<std::string> names{
      "Microwave",     "Hall-Toilet door", "Hall-Bathroom door", "Cups cupboard",   "Fridge",
      "Plates cupboard", "Front door",     "Dishwasher",         "ToiletFlush",     "Freezer",
      "Pans Cupboard", "Washing machine",  "Groceries Cupboard", "Hall-Bedroom door"};
  return names;
}

int class_of_activity(int id) {
  for (std::size_t k = 0; k < kActivityIds.size(); ++k)
    if (kActivityIds[k] == id) return static_cast<int>(k) + 1;
  return -1;
}

int sensor_index(int id) {
  for (std::size_t k = 0; k < kSensorIds.size(); ++k)
    if (kSensorIds[k] == id) return static_cast<int>(k);
  return -1;
}

std::optional<std::int64_t> parse_time(std::string_view s) {
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  // DD-Mon-YYYY HH:MM:SS, 20 characters exactly.
  if (s.size() != 20 || s[2] != '-' || s[6] != '-' || s[11] != ' ' || s[14] != ':' || s[17] != ':') return std::nullopt;
  int day = 0, year = 0, hour = 0, minute = 0, second = 0;
  if (!parse_digits(s.substr(0, 2), day) || !parse_digits(s.substr(7, 4), year) || !parse_digits(s.substr(12, 2), hour) ||
      !parse_digits(s.substr(15, 2), minute) || !parse_digits(s.substr(18, 2), second))
    return std::nullopt;
  int month = 0;
  for (std::size_t m = 0; m < kMonths.size(); ++m)
    if (s.substr(3, 3) == kMonths[m]) month = static_cast<int>(m) + 1;
  if (month == 0 || hour > 23 || minute > 59 || second > 59 || day < 1) return std::nullopt;
  // The day must exist: 30-Feb would come back from the round trip as a day in March.
  if (day > 31 || civil_from_days(days_from_civil(year, month, day)).month != month) return std::nullopt;
  return days_from_civil(year, month, day) * 86400 + hour * 3600 + minute * 60 + second;
}

std::string format_time(std::int64_t seconds) {
  const std::int64_t days = floor_div(seconds, 86400);
  const std::int64_t rest = seconds - days * 86400;
  const Civil c = civil_from_days(days);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d-%s-%04lld %02d:%02d:%02d", c.day, kMonths[static_cast<std::size_t>(c.month - 1)],
                static_cast<long long>(c.year), static_cast<int>(rest / 3600), static_cast<int>(rest / 60 % 60),
                static_cast<int>(rest % 60));
  return buf;
}

std::string format_date(std::int64_t seconds) { return format_time(seconds).substr(0, 11); }

std::vector<Interval> parse_sensor_file(std::string_view text, const std::string& file, int* declared_rows) {
  return parse_file(text, file, FileKind{{"Start time", "End time", "ID", "Val"}, "sensor", true}, declared_rows);
}

std::vector<Interval> parse_activity_file(std::string_view text, const std::string& file, int* declared_rows) {
  return parse_file(text, file, FileKind{{"Start time", "End time", "ID"}, "activity", false}, declared_rows);
}

HouseData load_house_a(const std::string& dir) {
  const std::filesystem::path folder(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw DataError(dir, 0, 0, "no such folder");
  HouseData data;
  const std::filesystem::path sensors = folder / "sensorData.txt";
  const std::filesystem::path activities = folder / "activitiesData.txt";
  data.sensors = parse_sensor_file(read_file(sensors), sensors.string(), &data.declared_sensor_rows);
  data.activities = parse_activity_file(read_file(activities), activities.string(), &data.declared_activity_rows);
  if (data.sensors.empty()) throw DataError(sensors.string(), 0, 0, "expected at least one sensor row");
  return data;
}

}  // namespace cohabit::recognition::kasteren
