#include "ttql/core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <sstream>
#include <unordered_set>

#include "ttql/core/excerpt.hpp"

namespace ttql {

std::string pointer_append(const std::string& base, const std::string& token) {
  std::string out = base + "/";
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string pointer_append(const std::string& base, std::size_t index) {
  return base + "/" + std::to_string(index);
}

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

const char* kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return "a boolean";
    case JsonValue::Kind::number: return "a number";
    case JsonValue::Kind::string: return "a string";
    case JsonValue::Kind::array: return "an array";
    case JsonValue::Kind::object: return "an object";
  }
  return "?";
}

namespace {

// JSON's number grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
bool is_json_number(std::string_view t) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i > start;
  };
  if (i < t.size() && t[i] == '-') ++i;
  if (i < t.size() && t[i] == '0') ++i;
  else if (!digits()) return false;
  if (i < t.size() && t[i] == '.' && (++i, !digits())) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}

// nlohmann's lexer converts every number with strtod and refuses one beyond double range
// ("number overflow"), although only its text is used here. Such tokens are replaced, in a
// copy of the text, by "0" and spaces (same length: byte offsets in messages stay right), and
// their texts are handed back by their index among the document's number tokens. A token is
// a maximal run of number characters that starts, outside strings, at '-' or a digit: in
// valid JSON exactly the number tokens, in order. Only tokens that are well-formed numbers
// are replaced, so no malformed text becomes valid.
struct WideNumbers {
  std::string patched;                                     // empty: nothing to replace
  std::vector<std::pair<std::size_t, std::string>> texts;  // (number index, original text)
};
WideNumbers find_wide_numbers(std::string_view text) {
  WideNumbers out;
  auto number_char = [](char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; };
  std::size_t index = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {  // skip the string, escapes included
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      continue;
    }
    if (c != '-' && (c < '0' || c > '9')) continue;
    std::size_t end = i;
    while (end < text.size() && number_char(text[end])) ++end;
    const std::string token(text.substr(i, end - i));
    if (is_json_number(token) && !std::isfinite(std::strtod(token.c_str(), nullptr))) {
      if (out.patched.empty()) out.patched.assign(text);
      out.patched.replace(i, token.size(), "0" + std::string(token.size() - 1, ' '));
      out.texts.emplace_back(index, token);
    }
    ++index;
    i = end - 1;
  }
  return out;
}

// Builds a JsonValue tree from nlohmann's SAX events, tracking the JSON pointer of
// every open container so that each error can name its place.
class TreeBuilder {
 public:
  using json = nlohmann::json;
  JsonValue root;
  TreeBuilder(std::string_view original, const WideNumbers& wide) : original_(original), wide_(wide) {}

  bool null() { return put(JsonValue{JsonValue::Kind::null, "null", {}, {}}); }
  bool boolean(bool b) { return put(JsonValue{JsonValue::Kind::boolean, b ? "true" : "false", {}, {}}); }
  bool number_integer(json::number_integer_t v) { return put(number(std::to_string(v))); }
  bool number_unsigned(json::number_unsigned_t v) { return put(number(std::to_string(v))); }
  bool number_float(json::number_float_t, const std::string& s) { return put(number(s)); }
  bool string(std::string& s) { return put(JsonValue{JsonValue::Kind::string, s, {}, {}}); }
  bool binary(json::binary_t&) { throw InputError(current_pointer(), "binary values are not JSON"); }

  bool start_object(std::size_t) { return open(JsonValue::Kind::object); }
  bool key(std::string& k) {
    Frame& f = stack_.back();
    if (!f.keys.insert(k).second)
      throw InputError(pointer_append(f.pointer, k), "duplicate key " + quote_text(k));
    pending_key_ = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(JsonValue::Kind::array); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) {
    std::string what = ex.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at ...".
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    std::string near = last_token;
    if (!wide_.texts.empty() && position >= last_token.size() && position <= original_.size()) {
      near = std::string(original_.substr(position - last_token.size(), last_token.size()));  // not the stand-ins
      if (auto p = what.find(last_token); p != std::string::npos) what.replace(p, last_token.size(), near);
    }
    throw InputError(current_pointer(), "malformed JSON at byte " + std::to_string(position) +
                                            " near " + quote_text(near, '\'', 40) + ": " + excerpt(what));
  }

 private:
  struct Frame {
    JsonValue* value;
    std::string pointer;
    std::unordered_set<std::string> keys;
  };
  std::vector<Frame> stack_;
  std::string pending_key_;
  bool have_root_ = false;
  std::string_view original_;
  const WideNumbers& wide_;
  std::size_t numbers_ = 0, next_wide_ = 0;

  // The next number token's value; its own text where the lexer saw a stand-in.
  JsonValue number(std::string text) {
    if (next_wide_ < wide_.texts.size() && wide_.texts[next_wide_].first == numbers_) text = wide_.texts[next_wide_++].second;
    ++numbers_;
    return JsonValue{JsonValue::Kind::number, std::move(text), {}, {}};
  }

  std::string current_pointer() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    if (f.value->kind == JsonValue::Kind::object && !pending_key_.empty())
      return pointer_append(f.pointer, pending_key_);
    if (f.value->kind == JsonValue::Kind::array) return pointer_append(f.pointer, f.value->items.size());
    return f.pointer;
  }

  // Places v in the current container; returns the stored value's address via last_.
  bool put(JsonValue v) {
    place(std::move(v));
    return true;
  }
  JsonValue* place(JsonValue v) {
    if (stack_.empty()) {
      root = std::move(v);
      have_root_ = true;
      return &root;
    }
    JsonValue* parent = stack_.back().value;
    if (parent->kind == JsonValue::Kind::object) {
      parent->members.push_back(JsonMember{pending_key_, std::move(v)});
      pending_key_.clear();
      return &parent->members.back().value;
    }
    parent->items.push_back(std::move(v));
    return &parent->items.back();
  }
  bool open(JsonValue::Kind kind) {
    if (stack_.size() >= kMaxJsonDepth)
      throw InputError(current_pointer(), "nesting deeper than " + std::to_string(kMaxJsonDepth));
    std::string ptr = current_pointer();
    JsonValue* v = place(JsonValue{kind, {}, {}, {}});
    stack_.push_back(Frame{v, ptr, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};

}  // namespace

JsonValue read_json_strict(std::string_view text) {
  const WideNumbers wide = find_wide_numbers(text);
  const std::string_view lexed = wide.patched.empty() ? text : std::string_view(wide.patched);
  TreeBuilder builder(text, wide);
  // Pointers into parent containers stay valid: a container is only appended to while it
  // is the innermost open one, and children are complete before the next append.
  nlohmann::json::sax_parse(lexed.begin(), lexed.end(), &builder, nlohmann::json::input_format_t::json, true);
  return std::move(builder.root);
}

std::string read_file_limited(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError::file("no such file");
  if (std::filesystem::is_directory(status))
    throw InputError::file("is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::file("cannot open the file");
  std::string data;
  if (std::filesystem::is_regular_file(status)) {  // one read of the known size
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError::file("cannot read the file");
    if (size > max_bytes)
      throw InputError::file("the file is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes));
    data.resize(size);
    if (!in.read(data.data(), static_cast<std::streamsize>(size))) throw InputError::file("cannot read the file");
    return data;
  }
  // Pipes and special files: read in chunks, since they have no size.
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    data.append(buf, static_cast<std::size_t>(in.gcount()));
    if (data.size() > max_bytes)
      throw InputError::file("the file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  }
  if (in.bad()) throw InputError::file("cannot read the file");
  return data;
}

void require_kind(const JsonValue& v, JsonValue::Kind kind, const std::string& ptr) {
  if (v.kind != kind)
    throw InputError(ptr, std::string("expected ") + kind_name(kind) + ", found " + kind_name(v.kind));
}

}  // namespace ttql
