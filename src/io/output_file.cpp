#include "ttql/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include "output_guard.hpp"
#include "ttql/core/input_error.hpp"

namespace ttql {
namespace fs = std::filesystem;
using namespace output;
namespace {

// The directory to write in and the name there; a path ending in '/', ".", ".." names no file.
std::pair<fs::path, std::string> split(const fs::path& path) {
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError("output path " + path.string() + " names a directory: give a file name");
  return {path.has_parent_path() ? path.parent_path() : fs::path("."), name};
}

bool carries_mark(const DirHandle& dir, const std::string& name, const std::string& mark) {
  if (mark.empty()) return false;
  const int fd = ::openat(dir.fd(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  std::string head(4096, '\0');
  const ssize_t n = ::read(fd, head.data(), head.size());
  ::close(fd);
  return n > 0 && head.substr(0, static_cast<std::size_t>(n)).find(mark) != std::string::npos;
}

// Throws unless `name` in `dir` may be (re)placed by this request.
void check_target(const FileOutputRequest& r, const DirHandle& dir, const std::string& name) {
  struct stat st {};
  const EntryKind kind = entry_kind(dir, name, &st);
  if (kind == EntryKind::missing) return;
  const std::string shown = r.path.string();
  if (kind != EntryKind::regular)
    throw UsageError("output path " + shown + " is " + describe(kind) + ": " + r.program +
                     " writes only regular files, and never through a link; nothing was written. Give another --out.");
  if (r.inputs.contains(st.st_dev, st.st_ino))
    throw UsageError("output path " + shown + " is an input of this command: " + r.program +
                     " never replaces its own input; nothing was written. Give another --out.");
  if (r.force || carries_mark(dir, name, r.own_mark)) return;
  throw UsageError("output path " + shown + " exists and was not written by " + r.program +
                   ": nothing was written. Give another --out, or --force to replace it.");
}

}  // namespace

void check_output_file(const FileOutputRequest& r) {
  const auto [parent, name] = split(r.path);
  const DirHandle dir(parent);
  check_target(r, dir, name);
  if (::access(parent.c_str(), W_OK | X_OK) != 0) fail_errno("cannot write in", parent, errno);
}

void write_output_file(const FileOutputRequest& r, const std::string& content) {
  const auto [parent, name] = split(r.path);
  const DirHandle dir(parent);
  check_target(r, dir, name);
  const std::string temp = "." + name.substr(0, 100) + ".tmp-" + random_token();
  create_file(dir, temp, content);  // removes what it wrote if it fails
  check_target(r, dir, name);       // again: the path may have changed while we wrote
  if (const int err = rename_entry(dir, temp, dir, name, true)) {
    ::unlinkat(dir.fd(), temp.c_str(), 0);
    fail_errno("cannot write", r.path, err);
  }
}

}  // namespace ttql
