// All-or-nothing output of a directory of files.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ttql {

// Writes `files` (name relative to dir, content) into a fresh sibling directory, then
// swaps it in place of `dir` by renames. If anything fails, `dir` is left as it was and
// the temporary directory is removed; the error is rethrown as std::runtime_error.
// Names must be plain file names (no '/', not "." or "..").
void write_directory_atomically(const std::filesystem::path& dir,
                                const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace ttql
