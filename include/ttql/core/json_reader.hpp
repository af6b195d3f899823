// Strict JSON reading that keeps every number's text, so that numbers can be parsed as
// exact rationals, and that rejects duplicate keys (nlohmann's DOM would silently keep
// the last one and turn numbers into doubles; docs/design.md, traps).
#pragma once
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ttql/core/input_error.hpp"

namespace ttql {

struct JsonMember;
struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  std::string text;  // a number's source text, a string's contents, "true"/"false"
  std::vector<JsonMember> members;  // objects, in document order
  std::vector<JsonValue> items;     // arrays

  // The member named `key`, or nullptr. Precondition: kind == object.
  const JsonValue* find(std::string_view key) const;
};
// Not std::pair: pair<string, JsonValue> may not be instantiated while JsonValue is incomplete.
struct JsonMember {
  std::string key;
  JsonValue value;
};

const char* kind_name(JsonValue::Kind kind);

inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses a whole document. Throws InputError naming the JSON pointer of the enclosing
// value and the reason on malformed or truncated text, trailing garbage, duplicate keys,
// or nesting deeper than kMaxJsonDepth.
JsonValue read_json_strict(std::string_view text);

// Reads a file of at most `max_bytes` bytes. Throws InputError("", reason) if the file is
// missing, a directory, unreadable, or larger. The reason does not repeat the path: the
// caller names the file.
std::string read_file_limited(const std::string& path, std::size_t max_bytes);

// Throws InputError(ptr, ...) unless v is of `kind`.
void require_kind(const JsonValue& v, JsonValue::Kind kind, const std::string& ptr);
// The key of `known` nearest to `key` by edit distance, if close enough to be a typo
// ("rewards" -> "reward"), else "".
std::string nearest_key(std::string_view key, std::initializer_list<const char*> known);
std::string nearest_key(std::string_view key, const std::vector<std::string>& known);

// Throws InputError naming the key (and the nearest known one) unless obj is an object whose keys are all in `allowed`
// and include every key in `required`.
void check_keys(const JsonValue& obj, const std::string& ptr, std::initializer_list<const char*> allowed,
                std::initializer_list<const char*> required);

}  // namespace ttql
