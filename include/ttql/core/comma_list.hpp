// Command-line lists: "a,b,c".
#pragma once
#include <string>
#include <vector>

namespace ttql {

// The items of a comma-separated list, empty ones kept ("1,,2" -> "1", "", "2"; "" -> one
// empty item), so that each caller refuses an empty item with its own message.
inline std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(text.substr(start, comma - start));
  items.push_back(text.substr(start));
  return items;
}

}  // namespace ttql
