#include "ttql/atomic_output.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace ttql {
namespace fs = std::filesystem;

void write_directory_atomically(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path target = fs::absolute(dir).lexically_normal();
  const fs::path parent = target.parent_path();
  const std::string stem = target.filename().string();
  const std::string tag = std::to_string(::getpid());
  const fs::path staging = parent / ("." + stem + ".tmp-" + tag);
  const fs::path old = parent / ("." + stem + ".old-" + tag);
  std::error_code ec;
  try {
    fs::create_directories(parent);
    fs::remove_all(staging);
    fs::create_directory(staging);
    for (const auto& [name, content] : files) {
      if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
        throw std::runtime_error("invalid output file name '" + name + "'");
      std::ofstream out(staging / name, std::ios::binary);
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
      out.close();
      if (!out) throw std::runtime_error("cannot write " + (staging / name).string());
    }
    const bool had_old = fs::exists(target);
    if (had_old) fs::rename(target, old);
    try {
      fs::rename(staging, target);
    } catch (...) {
      if (had_old) fs::rename(old, target, ec);
      throw;
    }
    if (had_old) fs::remove_all(old, ec);
  } catch (const std::exception& e) {
    fs::remove_all(staging, ec);
    throw std::runtime_error(std::string("writing ") + target.string() + ": " + e.what());
  }
}

}  // namespace ttql
