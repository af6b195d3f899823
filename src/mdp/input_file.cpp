#include "ttql/mdp/input_file.hpp"

#include <cstdio>
#include <iostream>

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"

namespace ttql {

namespace {

std::string read_stdin_limited(std::size_t max_bytes) {
  std::string data;
  char buf[1 << 16];
  while (std::cin.read(buf, sizeof buf) || std::cin.gcount() > 0) {
    data.append(buf, static_cast<std::size_t>(std::cin.gcount()));
    if (data.size() > max_bytes)
      throw InputError::file("more than the limit of " + std::to_string(max_bytes) +
                               " bytes (--max-input-mib)");
  }
  return data;
}

const std::string kExpected = "expected a ttql-mdp-pair/1 JSON document (docs/input-format.md)";

void reject_wrong_kind(std::string_view bytes) {
  if (bytes.substr(0, 6) == "\x93NUMPY")
    throw InputError::file("this is a NumPy .npy array, not a pair: " + kExpected +
                             "; python/ttql_pair's write_pair turns numpy arrays into one");
  if (bytes.substr(0, 4) == std::string_view("PK\x03\x04", 4))
    throw InputError::file("this is a zip archive (a NumPy .npz?), not a pair: " + kExpected);
  std::size_t i = bytes.find_first_not_of(" \t\r\n");
  if (bytes.substr(0, 3) == "\xef\xbb\xbf") i = bytes.find_first_not_of(" \t\r\n", 3);  // a UTF-8 byte-order mark
  if (i == std::string_view::npos) throw InputError::file("the file is empty: " + kExpected);
  for (std::size_t k = 0; k < std::min<std::size_t>(bytes.size(), 4096); ++k)
    if (bytes[k] == '\0') throw InputError::file("the file holds binary data (a NUL byte at offset " + std::to_string(k) + "): " + kExpected);
  if (bytes[i] != '{') {
    const std::size_t eol = bytes.find('\n', i);
    throw InputError::file("the file does not start with '{' (its first line is " +
                             quote_text(bytes.substr(i, eol == std::string_view::npos ? eol : eol - i), '\'', 40) +
                             "; a CSV or other text file?): " + kExpected);
  }
}

}  // namespace

std::string read_pair_input(const std::string& path, std::size_t max_bytes) {
  const bool from_stdin = path == "-";
  std::string bytes = from_stdin ? read_stdin_limited(max_bytes) : read_file_limited(path, max_bytes);
  reject_wrong_kind(bytes);
  return bytes;
}

}  // namespace ttql
