// Names the tool builds from labels and user input, one rule each, so that every writer and
// reader of a name agrees on it.
#pragma once
#include <algorithm>
#include <cctype>
#include <string>

namespace ttql {

// s with every character outside [A-Za-z0-9] replaced by '_': the body of a Coq identifier
// (Coq allows no '-' or '.') or a file-name token ("9/10" -> "9_10").
inline std::string underscore_non_alnum(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// A character a pair name may hold: [A-Za-z0-9._-].
inline bool pair_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; }

// A pair name: 1-100 pair_name_chars, not starting with '.', so that the default output
// directory <name>-certs is neither hidden nor a way out of the working directory.
inline bool valid_pair_name(const std::string& name) {
  return !name.empty() && name.size() <= 100 && name[0] != '.' && std::all_of(name.begin(), name.end(), pair_name_char);
}

// The reason given when valid_pair_name fails.
inline constexpr const char* kPairNameRule = "must be 1-100 characters of [A-Za-z0-9._-], not starting with '.'";

}  // namespace ttql
