// Writing output files so that a failed or interrupted run never leaves a half-written one.
#pragma once

#include <string>

namespace cohabit::app {

/// Writes `text` to `path` through `path.tmp` and a rename; false (and no file) on failure.
bool write_file_atomically(const std::string& path, const std::string& text);

}  // namespace cohabit::app
