// The checker's JSON: a strict tree that keeps number text and rejects duplicate keys,
// and the two ways a check can fail.
#pragma once
#include <gmpxx.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chk {

// Thrown by every check. code 4: a well-formed certificate makes a false claim or breaks a
// rule of the spec. code 2: unreadable, not JSON, or an unsupported format.
struct Failure {
  int code;
  std::string pointer, reason;
};
[[noreturn]] void reject(const std::string& pointer, const std::string& reason);
[[noreturn]] void malformed(const std::string& pointer, const std::string& reason);

struct Member;
struct Node {
  enum Kind { null, boolean, number, string, array, object } kind = null;
  std::string text;  // number text, string contents, "true"/"false"
  std::vector<Member> members;  // objects, in document order
  std::vector<Node> items;      // arrays
};
struct Member {  // not std::pair: pair<string, Node> may not be instantiated while Node is incomplete
  std::string key;
  Node value;
};

// Parses text; malformed() on bad JSON, trailing text, duplicate keys, depth > 64.
Node parse_json(std::string_view text);
// Whole file; malformed() if unreadable or larger than max_bytes.
std::string read_file(const std::string& path, std::size_t max_bytes);
std::string sha256_hex(std::string_view bytes);

std::string child(const std::string& pointer, const std::string& key);
std::string child(const std::string& pointer, std::size_t index);

// Accessors that reject with the pointer on a wrong kind or a missing key.
// expect_keys rejects any key outside required + optional and any missing required key.
void expect_keys(const Node& n, const std::string& ptr, std::initializer_list<const char*> required,
                 std::initializer_list<const char*> optional = {});
const Node& at(const Node& n, const std::string& ptr, const char* key);
const Node* find(const Node& n, const char* key);
const std::string& str(const Node& n, const std::string& ptr);
bool boolean(const Node& n, const std::string& ptr);
std::size_t index(const Node& n, const std::string& ptr, std::size_t limit);  // integer in [0, limit)
const std::vector<Node>& array(const Node& n, const std::string& ptr, std::size_t expected_size);
// A certificate rational: a string in canonical form "P" or "P/Q" (Q > 1, lowest terms).
mpq_class rational(const Node& n, const std::string& ptr);

struct Interval {
  mpq_class lo, hi;
  bool operator==(const Interval&) const = default;
};
Interval interval(const Node& n, const std::string& ptr);  // {"lo","hi"}, lo <= hi
std::string show(const mpq_class& x);                       // canonical text

}  // namespace chk
