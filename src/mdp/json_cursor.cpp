#include "json_cursor.hpp"

namespace ttql {

namespace {
constexpr std::size_t kLinearKeyCheck = 16;  // objects with more keys use a hash set
}

void JsonCursor::Frame::reset(bool is_object) {
  object = is_object;
  first = true;
  count = 0;
  key.clear();
  token = Token::none;
  keys.clear();
  key_set.clear();
}

JsonCursor::JsonCursor(std::string_view text) : text_(text) {
  if (!text_.empty() && text_[0] == '\xef') {  // read_json_strict skips a byte-order mark, and only a whole one
    if (text_.substr(0, 3) != "\xef\xbb\xbf") fail("invalid byte-order mark; must be EF BB BF if given");
    pos_ = 3;
  }
}

std::string JsonCursor::frame_pointer(std::size_t depth) const {
  std::string out;
  for (std::size_t d = 0; d < depth; ++d) {
    const Frame& f = frames_[d];
    if (f.token == Frame::Token::index) out = pointer_append(out, f.parent_index);
    else if (f.token == Frame::Token::key) out = pointer_append(out, f.parent_key);
  }
  return out;
}

std::string JsonCursor::pointer() const {
  if (depth_ == 0) return "";
  const Frame& top = frames_[depth_ - 1];
  const std::string base = frame_pointer(depth_);
  if (!top.object) return pointer_append(base, top.count);
  return top.key.empty() ? base : pointer_append(base, top.key);
}

void JsonCursor::fail(const std::string& reason) const {
  throw InputError(pointer(), "malformed JSON at byte " + std::to_string(pos_) + " near " +
                                  quote_text(text_.substr(pos_, 16), '\'', 16) + ": " + reason);
}

JsonValue::Kind JsonCursor::peek() {
  skip_whitespace();
  if (pos_ == text_.size()) fail("unexpected end of input; expected a value");
  switch (text_[pos_]) {
    case '{': return JsonValue::Kind::object;
    case '[': return JsonValue::Kind::array;
    case '"': return JsonValue::Kind::string;
    case 't': case 'f': return JsonValue::Kind::boolean;
    case 'n': return JsonValue::Kind::null;
    case '-': case '0': case '1': case '2': case '3': case '4': case '5': case '6': case '7': case '8': case '9':
      return JsonValue::Kind::number;
    default: fail("expected a value");
  }
}

void JsonCursor::placed() {
  if (depth_ == 0) return;
  Frame& top = frames_[depth_ - 1];
  if (top.object) top.key.clear();
  else ++top.count;
}

std::string_view JsonCursor::number() {
  const std::size_t start = pos_;
  auto digit = [&] { return pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9'; };
  auto digits = [&](const char* what) {
    if (!digit()) fail(std::string("invalid number; expected a digit ") + what);
    while (digit()) ++pos_;
  };
  if (pos_ < text_.size() && text_[pos_] == '-') ++pos_;
  if (pos_ < text_.size() && text_[pos_] == '0') ++pos_;  // no leading zeros: "01" is "0" then "1"
  else digits("");
  if (pos_ < text_.size() && text_[pos_] == '.') {
    ++pos_;
    digits("after '.'");
  }
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    ++pos_;
    if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    digits("in the exponent");
  }
  placed();
  return text_.substr(start, pos_ - start);
}

std::string_view JsonCursor::string(std::string& scratch) {
  const std::string_view s = key_text(scratch);
  placed();
  return s;
}

void JsonCursor::literal() {
  for (const std::string_view word : {"true", "false", "null"})
    if (text_.substr(pos_, word.size()) == word) {
      pos_ += word.size();
      placed();
      return;
    }
  fail("invalid literal");
}

JsonCursor::Frame& JsonCursor::open(bool object) {
  if (depth_ >= kMaxJsonDepth) throw InputError(pointer(), "nesting deeper than " + std::to_string(kMaxJsonDepth));
  if (frames_.size() == depth_) frames_.emplace_back();
  Frame& f = frames_[depth_];
  f.reset(object);
  if (depth_ > 0) {
    Frame& parent = frames_[depth_ - 1];
    if (!parent.object) {
      f.token = Frame::Token::index;
      f.parent_index = parent.count;
    } else if (!parent.key.empty()) {
      f.token = Frame::Token::key;
      f.parent_key.swap(parent.key);
    }
  }
  placed();
  ++pos_;  // the '{' or '['
  ++depth_;
  return f;
}

void JsonCursor::close() {
  ++pos_;  // the '}' or ']'
  --depth_;
}

void JsonCursor::open_object() { open(true); }
void JsonCursor::open_array() { open(false); }

void JsonCursor::remember_key(Frame& f, std::string_view key) {
  bool seen;
  if (!f.key_set.empty()) {
    seen = !f.key_set.emplace(key).second;
  } else {
    seen = false;
    for (const auto& k : f.keys) seen = seen || k == key;
    if (!seen) {
      f.keys.emplace_back(key);
      if (f.keys.size() > kLinearKeyCheck) f.key_set.insert(f.keys.begin(), f.keys.end());
    }
  }
  if (seen) throw InputError(pointer_append(frame_pointer(depth_), std::string(key)), "duplicate key " + quote_text(key));
}

bool JsonCursor::next_member(std::string_view& key) {
  Frame& f = frames_[depth_ - 1];
  skip_whitespace();
  if (pos_ == text_.size()) fail("unexpected end of input in an object");
  const char c = text_[pos_];
  if (c == '}') {
    close();
    return false;
  }
  if (!f.first) {
    if (c != ',') fail("expected ',' or '}' after an object member");
    ++pos_;
    skip_whitespace();
    if (pos_ == text_.size()) fail("unexpected end of input; expected a key");
  }
  f.first = false;
  if (text_[pos_] != '"') fail("expected a string key");
  std::string scratch;
  const std::string_view k = key_text(scratch);
  remember_key(f, k);
  f.key.assign(k);
  skip_whitespace();
  if (pos_ == text_.size() || text_[pos_] != ':') fail("expected ':' after a key");
  ++pos_;
  key = f.key;
  return true;
}

bool JsonCursor::next_item() {
  Frame& f = frames_[depth_ - 1];
  skip_whitespace();
  if (pos_ == text_.size()) fail("unexpected end of input in an array");
  const char c = text_[pos_];
  if (c == ']') {
    close();
    return false;
  }
  if (!f.first) {
    if (c != ',') fail("expected ',' or ']' after an array item");
    ++pos_;
  }
  f.first = false;
  return true;
}

void JsonCursor::skip() {
  switch (peek()) {
    case JsonValue::Kind::object: {
      open_object();
      std::string_view key;
      while (next_member(key)) skip();
      return;
    }
    case JsonValue::Kind::array:
      open_array();
      while (next_item()) skip();
      return;
    case JsonValue::Kind::string: {
      std::string scratch;
      string(scratch);
      return;
    }
    case JsonValue::Kind::number: number(); return;
    default: literal(); return;
  }
}

void JsonCursor::finish() {
  skip_whitespace();
  if (pos_ != text_.size()) fail("unexpected text after the JSON value");
}

}  // namespace ttql
