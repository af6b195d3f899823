// libFuzzer target: arbitrary bytes as a certificate of the hand pair. The checker must
// answer verified or a Failure for every input, never crash, hang or leak.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "checker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/ttql-fuzz-XXXXXX";
    return std::string(mkdtemp(tmpl));
  }();
  const std::string file = dir + "/delta.json";  // a name other certificates may refer to
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  chk::Checker checker(std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json");
  (void)checker.check(file);
  return 0;
}
