// The primitives of the output rule (include/ttql/io/output_dir.hpp, output_file.hpp). Each
// works relative to an open directory descriptor, never follows a symbolic link, creates
// files only exclusively (O_EXCL) and never writes into a file that already exists: an
// existing name is replaced only by renaming a finished file over it.
#pragma once
#include <sys/stat.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ttql/io/output_inputs.hpp"

namespace ttql::output {

// An open directory. The descriptor pins it: a link swapped in for its path later cannot
// redirect what is written. `shown` names it in messages.
class DirHandle {
 public:
  // Opens `path` (O_DIRECTORY, following no link at its last component). Throws UsageError.
  explicit DirHandle(const std::filesystem::path& path);
  // Opens the subdirectory `name` of `parent` (not following a link).
  DirHandle(const DirHandle& parent, const std::string& name);
  ~DirHandle();
  DirHandle(const DirHandle&) = delete;
  DirHandle& operator=(const DirHandle&) = delete;
  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

// An exclusive flock on a directory, held until destruction. A second run into the same
// directory waits here (saying so on `progress`, once) until the first has finished.
// Where the file system cannot lock (some network file systems) it warns and goes on.
class DirLock {
 public:
  DirLock(const DirHandle& dir, std::ostream* progress, const std::string& program);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

enum class EntryKind { missing, regular, directory, symlink, other };

// What `name` in `dir` is, without following a link; `st` receives lstat's data if given.
// Throws UsageError if it cannot be inspected.
EntryKind entry_kind(const DirHandle& dir, const std::string& name, struct stat* st = nullptr);
// "a symbolic link", "a directory", "a device, FIFO or socket" (for messages).
std::string describe(EntryKind kind);

// 16 random hexadecimal digits (getrandom): unpredictable names for temporary entries.
std::string random_token();

// Creates `name` in `dir` exclusively (it must not exist, and no link is followed) and writes
// `content` whole. On failure removes what it created and throws UsageError naming the path
// and the reason (e.g. "No space left on device").
void create_file(const DirHandle& dir, const std::string& name, std::string_view content);

// Reads a regular file of `dir` whole (not following a link). Throws UsageError.
std::string read_file_at(const DirHandle& dir, const std::string& name);

// renameat within or between directories of one file system; `replace` false refuses an
// existing target (RENAME_NOREPLACE where the file system supports it). Returns errno, 0 on success.
int rename_entry(const DirHandle& from, const std::string& from_name, const DirHandle& to, const std::string& to_name,
                 bool replace);

// The names in `dir`, without "." and "..". Throws UsageError.
std::vector<std::string> list_entries(const DirHandle& dir);

// Removes a directory tree that this run created, entry by entry, following no link.
void remove_own_tree(const DirHandle& parent, const std::string& name) noexcept;

// "cannot write P: reason" from an errno value.
[[noreturn]] void fail_errno(const std::string& what, const std::filesystem::path& p, int err);

}  // namespace ttql::output
