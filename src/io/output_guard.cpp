#include "output_guard.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/random.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <vector>

#include "ttql/core/input_error.hpp"

namespace ttql {
namespace fs = std::filesystem;

void InputFiles::add(const std::string& path) {
  struct stat st {};
  if ((path == "-" ? ::fstat(STDIN_FILENO, &st) : ::stat(path.c_str(), &st)) == 0) ids_.push_back({st.st_dev, st.st_ino});
}

void InputFiles::add_directory_entries(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) add(it->path().string());
}

bool InputFiles::contains(dev_t dev, ino_t ino) const {
  for (const Id& id : ids_)
    if (id.dev == dev && id.ino == ino) return true;
  return false;
}

namespace output {

[[noreturn]] void fail_errno(const std::string& what, const fs::path& p, int err) {
  throw UsageError(what + " " + p.string() + ": " + std::error_code(err, std::generic_category()).message());
}

DirHandle::DirHandle(const fs::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) fail_errno("cannot open the directory", path, errno);
}

DirHandle::DirHandle(const DirHandle& parent, const std::string& name) : path_(parent / name) {
  fd_ = ::openat(parent.fd(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) fail_errno("cannot open the directory", path_, errno);
}

DirHandle::~DirHandle() {
  if (fd_ >= 0) ::close(fd_);
}

DirLock::DirLock(const DirHandle& dir, std::ostream* progress, const std::string& program) {
  fd_ = ::dup(dir.fd());
  if (fd_ < 0) fail_errno("cannot lock", dir.path(), errno);
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (errno == EWOULDBLOCK) {
    if (progress) *progress << program << ": waiting for another run that is writing " << dir.path().string() << "\n";
    int rc;
    while ((rc = ::flock(fd_, LOCK_EX)) != 0 && errno == EINTR) {
    }
    if (rc == 0) return;
  }
  const int err = errno;  // e.g. ENOLCK or EBADF on a network file system: go on, unlocked
  if (progress)
    *progress << program << ": warning: cannot lock " << dir.path().string() << " ("
              << std::error_code(err, std::generic_category()).message() << "): do not run two writers into it at once\n";
  ::close(fd_);
  fd_ = -1;
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

EntryKind entry_kind(const DirHandle& dir, const std::string& name, struct stat* out) {
  struct stat st {};
  if (::fstatat(dir.fd(), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno == ENOENT) return EntryKind::missing;
    fail_errno("cannot inspect", dir / name, errno);
  }
  if (out) *out = st;
  if (S_ISLNK(st.st_mode)) return EntryKind::symlink;
  if (S_ISREG(st.st_mode)) return EntryKind::regular;
  if (S_ISDIR(st.st_mode)) return EntryKind::directory;
  return EntryKind::other;
}

std::string describe(EntryKind kind) {
  switch (kind) {
    case EntryKind::symlink: return "a symbolic link";
    case EntryKind::directory: return "a directory";
    case EntryKind::other: return "a device, FIFO or socket";
    case EntryKind::regular: return "a regular file";
    case EntryKind::missing: break;
  }
  return "missing";
}

std::string random_token() {
  unsigned char bytes[8];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "getrandom");
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned char b : bytes) out += {hex[b >> 4], hex[b & 15]};
  return out;
}

void create_file(const DirHandle& dir, const std::string& name, std::string_view content) {
  const int fd = ::openat(dir.fd(), name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail_errno("cannot create", dir / name, errno);
  int err = 0;
  for (std::size_t done = 0; done < content.size() && !err;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) err = errno;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && !err) err = errno;
  if (err) {
    ::unlinkat(dir.fd(), name.c_str(), 0);
    fail_errno("cannot write", dir / name, err);
  }
}

std::string read_file_at(const DirHandle& dir, const std::string& name) {
  const int fd = ::openat(dir.fd(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) fail_errno("cannot read", dir / name, errno);
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail_errno("cannot read", dir / name, err);
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

int rename_entry(const DirHandle& from, const std::string& from_name, const DirHandle& to, const std::string& to_name,
                 bool replace) {
  if (!replace) {
    if (::renameat2(from.fd(), from_name.c_str(), to.fd(), to_name.c_str(), RENAME_NOREPLACE) == 0) return 0;
    if (errno != EINVAL && errno != ENOSYS) return errno;
    // No RENAME_NOREPLACE here: check, then rename (the directory lock keeps our own runs out).
    struct stat st {};
    if (::fstatat(to.fd(), to_name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) return EEXIST;
  }
  return ::renameat(from.fd(), from_name.c_str(), to.fd(), to_name.c_str()) == 0 ? 0 : errno;
}

std::vector<std::string> list_entries(const DirHandle& dir) {
  const int fd = ::dup(dir.fd());
  DIR* d = fd < 0 ? nullptr : ::fdopendir(fd);
  if (!d) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    fail_errno("cannot list", dir.path(), err);
  }
  ::rewinddir(d);  // the duplicate shares the descriptor's offset with earlier listings
  std::vector<std::string> out;
  errno = 0;
  while (const dirent* e = ::readdir(d))
    if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) out.emplace_back(e->d_name);
  const int err = errno;
  ::closedir(d);
  if (err) fail_errno("cannot list", dir.path(), err);
  return out;
}

void remove_own_tree(const DirHandle& parent, const std::string& name) noexcept {
  try {
    if (entry_kind(parent, name) == EntryKind::directory) {
      const DirHandle self(parent, name);
      for (const auto& e : list_entries(self)) remove_own_tree(self, e);
      ::unlinkat(parent.fd(), name.c_str(), AT_REMOVEDIR);
      return;
    }
  } catch (...) {
  }
  ::unlinkat(parent.fd(), name.c_str(), 0);
}

}  // namespace output
}  // namespace ttql
