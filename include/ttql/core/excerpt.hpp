// User data in a message: the one rule for every message that quotes input (JSON strings and
// keys, option values, file names, long numbers), so that a 200 MB name costs a message of a
// few hundred bytes and no byte of it can cut the message short or reach a terminal raw.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace ttql {

// About this many characters of user text are quoted in a message.
inline constexpr std::size_t kExcerptChars = 200;

// `text` for a message: NUL, control characters, DEL, the C1 controls and the bidirectional
// overrides shown as \u0000, \n, \t, ... (JSON's escapes), bytes that are not UTF-8 as \xff,
// a backslash and `quote` (if not '\0') escaped; valid UTF-8 kept. Its first max_chars
// characters (never half an escape or a character), then "..." and the whole text's length:
//   excerpt("abc")            -> abc
//   excerpt(<1 MB of 'a'>)    -> aaa...a... (1048576 characters), 200 a's shown
//   quote_text(<1 MB of 'a'>)     -> "aaa...a..." (1048576 characters)
// The length counts characters as UTF-8 (a byte that is no UTF-8 counts as one).
std::string excerpt(std::string_view text, std::size_t max_chars = kExcerptChars, char quote = '\0');
// The excerpt between `quote`s, the length after the closing quote.
std::string quote_text(std::string_view text, char quote = '"', std::size_t max_chars = kExcerptChars);

}  // namespace ttql
