#include "app/policy_picture.h"

#include <filesystem>

#include "experiments/file_io.h"
#include "app/process.h"

namespace cohabit::app {

PictureResult write_policy_picture(const std::string& dot_text, const std::string& path, const std::string& format) {
  PictureResult r;
  const auto dot = find_on_path("dot");
  if (!dot) {
    r.fallback = true;
    r.written = std::filesystem::path(path).replace_extension(".dot").string();
    r.ok = experiments::write_file_atomically(r.written, dot_text);
    r.message = r.ok ? "Graphviz `dot` is not installed (Debian package graphviz), so no " + format +
                           " was made; wrote the DOT file " + r.written + " instead"
                     : r.written + ": error: cannot write the policy";
    return r;
  }
  const std::string tmp = path + ".tmp";
  const ProcessResult run = run_process({*dot, "-T" + format, "-o", tmp}, dot_text);
  std::error_code ec;
  if (!run.ok()) {
    std::filesystem::remove(tmp, ec);
    r.message = path + ": error: Graphviz dot failed (exit " + std::to_string(run.exit_code) + ")" +
                (run.error_text.empty() ? "" : ": " + run.error_text);
    while (!r.message.empty() && r.message.back() == '\n') r.message.pop_back();
    return r;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    r.message = path + ": error: cannot write the picture";
    return r;
  }
  r.ok = true;
  r.written = path;
  return r;
}

}  // namespace cohabit::app
