// JsonCursor's string lexer: escapes, \u surrogate pairs and UTF-8 validation, apart from
// the structural reader in json_cursor.cpp.
#include "json_cursor.hpp"

namespace ttql {

// The length of the UTF-8 sequence at `at` (RFC 3629, as nlohmann's lexer checks it).
std::size_t JsonCursor::utf8_sequence(std::size_t at) const {
  const auto byte = [&](std::size_t k) {
    return at + k < text_.size() ? static_cast<unsigned char>(text_[at + k]) : 0u;
  };
  const unsigned c = byte(0);
  unsigned lo = 0x80, hi = 0xbf;  // the range of the second byte
  std::size_t n;
  if (c >= 0xc2 && c <= 0xdf) n = 2;
  else if (c >= 0xe0 && c <= 0xef) {
    n = 3;
    if (c == 0xe0) lo = 0xa0;
    if (c == 0xed) hi = 0x9f;
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 4;
    if (c == 0xf0) lo = 0x90;
    if (c == 0xf4) hi = 0x8f;
  } else {
    fail("invalid UTF-8 in a string");
  }
  if (byte(1) < lo || byte(1) > hi) fail("invalid UTF-8 in a string");
  for (std::size_t k = 2; k < n; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xbf) fail("invalid UTF-8 in a string");
  return n;
}

unsigned JsonCursor::hex4(std::size_t at) const {
  unsigned v = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    if (at + k >= text_.size()) fail("unexpected end of input in a \\u escape");
    const char c = text_[at + k];
    v <<= 4;
    if (c >= '0' && c <= '9') v |= static_cast<unsigned>(c - '0');
    else if (c >= 'a' && c <= 'f') v |= static_cast<unsigned>(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F') v |= static_cast<unsigned>(c - 'A' + 10);
    else fail("a \\u escape needs four hexadecimal digits");
  }
  return v;
}

// Lexes the string at pos_ (a '"'). Returns a view into the text when it has no escapes.
std::string_view JsonCursor::key_text(std::string& scratch) {
  const std::size_t start = ++pos_;
  bool escaped = false;
  while (true) {
    if (pos_ >= text_.size()) fail("unexpected end of input in a string");
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c == '"') break;
    if (c == '\\') {
      if (!escaped) scratch.assign(text_.substr(start, pos_ - start));
      escaped = true;
      if (++pos_ >= text_.size()) fail("unexpected end of input in a string");
      const char e = text_[pos_++];
      switch (e) {
        case '"': scratch += '"'; break;
        case '\\': scratch += '\\'; break;
        case '/': scratch += '/'; break;
        case 'b': scratch += '\b'; break;
        case 'f': scratch += '\f'; break;
        case 'n': scratch += '\n'; break;
        case 'r': scratch += '\r'; break;
        case 't': scratch += '\t'; break;
        case 'u': {
          unsigned cp = hex4(pos_);
          pos_ += 4;
          if (cp >= 0xdc00 && cp <= 0xdfff) fail("a \\u escape of a low surrogate without a high one");
          if (cp >= 0xd800 && cp <= 0xdbff) {
            if (text_.substr(pos_, 2) != "\\u") fail("a high surrogate must be followed by a \\u low surrogate");
            const unsigned low = hex4(pos_ + 2);
            if (low < 0xdc00 || low > 0xdfff) fail("a high surrogate must be followed by a \\u low surrogate");
            pos_ += 6;
            cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
          }
          if (cp < 0x80) {
            scratch += static_cast<char>(cp);
          } else if (cp < 0x800) {
            scratch += static_cast<char>(0xc0 | (cp >> 6));
            scratch += static_cast<char>(0x80 | (cp & 0x3f));
          } else if (cp < 0x10000) {
            scratch += static_cast<char>(0xe0 | (cp >> 12));
            scratch += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
            scratch += static_cast<char>(0x80 | (cp & 0x3f));
          } else {
            scratch += static_cast<char>(0xf0 | (cp >> 18));
            scratch += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
            scratch += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
            scratch += static_cast<char>(0x80 | (cp & 0x3f));
          }
          break;
        }
        default: --pos_; fail("invalid escape in a string");
      }
      continue;
    }
    if (c < 0x20) fail("control character in a string (it must be escaped)");
    const std::size_t n = c < 0x80 ? 1 : utf8_sequence(pos_);
    if (escaped) scratch.append(text_.substr(pos_, n));
    pos_ += n;
  }
  const std::string_view raw = text_.substr(start, pos_ - start);
  ++pos_;  // the closing quote
  return escaped ? std::string_view(scratch) : raw;
}

}  // namespace ttql
