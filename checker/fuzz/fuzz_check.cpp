// libFuzzer target: arbitrary bytes as a certificate of the hand pair. The checker must answer
// verified or a Failure for every input, never crash, hang or leak; inputs beyond the limits of
// docs/certificate-spec.md must end at once (exit-2 "limit:" Failures), not run long.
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
  // Each input is tried under a name other certificates refer to, and under its own name if
  // it is a rates or audit certificate (their names are free or carry their params).
  for (const char* name : {"/delta.json", "/thm3-middle-c3_5.json", "/thm1-audit.json"}) {
    const std::string file = dir + name;
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    // Not --rerun: a valid audit may ask for seconds of simulation by design (its own limit).
    chk::Checker checker({std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json"}, false);
    (void)checker.check(file);
  }
  return 0;
}
