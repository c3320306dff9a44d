// Writing output files so that a failed or interrupted run never leaves a half-written one.
//
// The experiments write every file through it (problem candidates, index.csv, results.csv on
// resume, summary.md, the plot's script and data); the command line uses it too (app/ may include
// experiments/, not the other way round), so there is one copy.
#pragma once

#include <string>

namespace cohabit::experiments {

/// Writes `text` to `path` through `path.tmp` and a rename; false (and no file) on failure.
bool write_file_atomically(const std::string& path, const std::string& text);

}  // namespace cohabit::experiments
