// results.csv rows (format, parse, resume) and the progress bar of `cohabit bench`
// (experiments/bench.h).
#include <unistd.h>

#include <cinttypes>
#include <fstream>
#include <iostream>
#include <sstream>

#include "experiments/bench.h"
#include "experiments/file_io.h"

namespace cohabit::experiments {

namespace {

constexpr std::size_t kColumns = 12;  // results_header()

}  // namespace

const char* results_header() {
  return "file,agendas,events,control,cpu_seconds,wall_seconds,expanded,value,cost,status,peak_bytes,verified";
}

std::string format_record(const RunRecord& r) {
  char line[512];
  std::snprintf(line, sizeof line, "%s,%d,%d,%s,%.6f,%.6f,%" PRIu64 ",%.12g,%.12g,%s,%zu,%s\n", r.file.c_str(),
                r.agendas, r.events, r.control.c_str(), r.cpu_seconds, r.wall_seconds, r.expanded, r.value, r.cost,
                r.status.c_str(), r.peak_bytes, r.verified.c_str());
  return line;
}

bool parse_record(const std::string& line, RunRecord& r) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  if (cells.size() != kColumns || cells[0].empty() || cells[0] == "file") return false;
  try {
    std::size_t used = 0;
    auto number = [&used](const std::string& s) {
      const double v = std::stod(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
      return v;
    };
    r.file = cells[0];
    r.agendas = static_cast<int>(number(cells[1]));
    r.events = static_cast<int>(number(cells[2]));
    r.control = cells[3];
    r.cpu_seconds = number(cells[4]);
    r.wall_seconds = number(cells[5]);
    r.expanded = std::stoull(cells[6]);
    r.value = number(cells[7]);
    r.cost = number(cells[8]);
    r.status = cells[9];
    r.peak_bytes = std::stoull(cells[10]);
    r.verified = cells[11];
  } catch (const std::exception&) {
    return false;
  }
  return !r.status.empty();
}

std::vector<RunRecord> read_results(const std::string& path) {
  std::vector<RunRecord> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // a partial last line: the bench was killed mid-write
    RunRecord r;
    if (parse_record(text.substr(begin, end - begin), r)) rows.push_back(std::move(r));
    begin = end + 1;
  }
  return rows;
}

ResultsFile::ResultsFile(const std::string& path, const std::vector<RunRecord>& kept, bool keep) {
  std::string text = std::string(results_header()) + "\n";
  if (keep)
    for (const RunRecord& r : kept) text += format_record(r);
  if (!write_file_atomically(path, text)) return;
  file_ = std::fopen(path.c_str(), "ab");
}

ResultsFile::~ResultsFile() {
  if (file_ != nullptr) std::fclose(file_);
}

bool ResultsFile::append(const RunRecord& r) {
  if (file_ == nullptr) return false;
  const std::string line = format_record(r);
  return std::fwrite(line.data(), 1, line.size(), file_) == line.size() && std::fflush(file_) == 0;
}

Progress::Progress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1) {}

void Progress::step(const std::string& name, const std::string& control, double seconds) {
  ++done_;
  constexpr int kWidth = 30;
  const std::size_t tenths = total_ == 0 ? 10 : done_ * 10 / total_;
  if (!tty_ && tenths == tenths_ && done_ != total_) return;
  tenths_ = tenths;
  const int filled = total_ == 0 ? kWidth : static_cast<int>(done_ * kWidth / total_);
  std::string bar(static_cast<std::size_t>(kWidth), ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < kWidth) bar[static_cast<std::size_t>(filled)] = '>';
  char line[512];
  std::snprintf(line, sizeof line, "[%s] %zu/%zu %s %s %.3fs", bar.c_str(), done_, total_, name.c_str(),
                control.c_str(), seconds);
  if (tty_) {
    std::cerr << '\r' << line << "\x1b[K" << std::flush;  // erase what a longer line left
  } else {
    std::cerr << line << '\n';
  }
}

void Progress::finish() {
  if (tty_ && done_ > 0) std::cerr << '\n';
}

}  // namespace cohabit::experiments
