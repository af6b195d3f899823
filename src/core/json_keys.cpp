// The key rules of JSON objects: unknown keys refused with a "did you mean", required keys
// present; and the suggestion itself, which the command line uses too.
#include <algorithm>
#include <string_view>
#include <vector>

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"

namespace ttql {

namespace {
// Levenshtein distance, for suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest_key(std::string_view key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;  // close enough to be a typo
  for (const std::string& k : known)
    if (const std::size_t d = edit_distance(key, k); d < best_distance) {
      best_distance = d;
      best = k;
    }
  return best;
}

std::string nearest_key(std::string_view key, std::initializer_list<const char*> known) {
  return nearest_key(key, std::vector<std::string>(known.begin(), known.end()));
}

void check_keys(const JsonValue& obj, const std::string& ptr, std::initializer_list<const char*> allowed,
                std::initializer_list<const char*> required) {
  require_kind(obj, JsonValue::Kind::object, ptr);
  for (const auto& [k, v] : obj.members) {
    bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; });
    if (!known) {
      const std::string near = nearest_key(k, allowed);
      throw InputError(pointer_append(ptr, k), "unknown key " + quote_text(k) +
                                                   (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
    }
  }
  for (const char* r : required)
    if (!obj.find(r)) throw InputError(pointer_append(ptr, r), std::string("missing required key \"") + r + "\"");
}

}  // namespace ttql
