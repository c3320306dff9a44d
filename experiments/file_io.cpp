#include "experiments/file_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace cohabit::experiments {

std::optional<std::string> read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    if (!out.flush()) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (!ec) return true;
  std::filesystem::remove(tmp, ec);
  return false;
}

CreatedFolder::CreatedFolder(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(std::filesystem::symlink_status(path_, ec));
  if (!existed) std::filesystem::create_directories(path_, ec);
  ok_ = std::filesystem::is_directory(path_, ec);
  created_ = ok_ && !existed;
}

CreatedFolder::~CreatedFolder() {
  if (!created_) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace cohabit::experiments
