// Single-file outputs (`import --out`, `report --out`) under the same rule as directories
// (output_dir.hpp): the file is written to a fresh temporary file beside it and renamed into
// place, so it appears whole or not at all. An existing path is replaced only if it is a
// regular file that this tool wrote (it carries `own_mark`) or with `force`; never a link, a
// directory, a device, FIFO or socket, and never an input of the same command (compared by
// device and inode, not by name), whatever `force` says.
#pragma once
#include <filesystem>
#include <string>

#include "ttql/io/output_inputs.hpp"

namespace ttql {

struct FileOutputRequest {
  std::filesystem::path path;
  bool force = false;    // replace a regular file the tool did not write
  std::string program;   // for messages, e.g. "ttql-certify report"
  InputFiles inputs;     // the command's inputs: never replaced
  std::string own_mark;  // text in the first 4 KiB of every file of this kind that the tool writes ("": none)
};

// Run before any work: throws UsageError, naming the path and what to do, unless the path can
// be written under the rule above. Changes nothing on disk.
void check_output_file(const FileOutputRequest& request);

// Checks again, then writes `content` to a temporary file beside the path and renames it into
// place. Throws UsageError naming the path and the reason (e.g. a full disk); then the path is
// as it was and no temporary file is left.
void write_output_file(const FileOutputRequest& request, const std::string& content);

}  // namespace ttql
