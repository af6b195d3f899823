// Rule 1, parse_json: RapidJSON's SAX reader over the text in one pass, building the Node tree, or
// handing the items of chosen arrays to a sink one at a time (no tree of the whole array).
#include <rapidjson/error/en.h>
#include <rapidjson/reader.h>

#include <cstring>
#include <deque>
#include <set>

#include "json_doc.hpp"
#include "limits.hpp"

namespace chk {
namespace {

// RapidJSON refuses numbers beyond double range ("Number too big") although only their text is
// used. So every number token outside strings (a run of [-+.0-9eE] from '-' or a digit) must be
// of JSON's grammar, and RapidJSON reads it as "0" and spaces (same length, masked on the fly);
// the builder takes its text back from the stream: RapidJSON checks the structure, this each number.
bool json_number(std::string_view t) {
  std::size_t i = !t.empty() && t[0] == '-';
  auto digits = [&] {
    const std::size_t s = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i > s;
  };
  if (i < t.size() && t[i] == '0') ++i;
  else if (!digits()) return false;
  if (i < t.size() && t[i] == '.' && (++i, !digits())) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    if (++i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}
std::size_t number_end(std::string_view text, std::size_t i) {  // text[i] starts a token
  while (i < text.size() && std::strchr("0123456789+-.eE", text[i])) ++i;
  return i;
}
// Every number token of the text (outside strings) is one of JSON's grammar, else malformed():
// a pass before parsing, so a bad number is reported wherever it is, as before any structure.
void check_numbers(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) i += text[i] == '\\';
      continue;
    }
    if (text[i] != '-' && (text[i] < '0' || text[i] > '9')) continue;
    const std::size_t end = number_end(text, i);
    if (!json_number(text.substr(i, end - i)))
      malformed("", "not valid JSON at byte " + std::to_string(i) + ": '" +
                        std::string(text.substr(i, std::min<std::size_t>(end - i, 40))) + "' is not a number");
    i = end - 1;
  }
}

// The text as RapidJSON reads it: each number token outside strings masked to "0" and spaces.
// The scan state follows the reader, which takes every byte in order.
class MaskedStream {
 public:
  using Ch = char;
  explicit MaskedStream(std::string_view t) : text_(t) { classify(); }
  Ch Peek() const { return current_; }
  Ch Take() {
    const Ch c = current_;
    if (pos_ < text_.size()) {
      const char raw = text_[pos_];
      if (pos_ >= number_end_ && in_string_) {
        if (escape_) escape_ = false;
        else if (raw == '\\') escape_ = true;
        else if (raw == '"') in_string_ = false;
      } else if (pos_ >= number_end_ && raw == '"') {
        in_string_ = true;
      }
      ++pos_;
      classify();
    }
    return c;
  }
  std::size_t Tell() const { return pos_; }
  std::string_view last_number() const { return text_.substr(number_begin_, number_end_ - number_begin_); }
  Ch* PutBegin() { return nullptr; }  // read-only: never called without kParseInsituFlag
  void Put(Ch) {}
  void Flush() {}
  std::size_t PutEnd(Ch*) { return 0; }

 private:
  void classify() {
    if (pos_ >= text_.size()) return void(current_ = '\0');
    if (pos_ < number_end_) return void(current_ = ' ');
    const char raw = text_[pos_];
    current_ = raw;
    if (!in_string_ && (raw == '-' || (raw >= '0' && raw <= '9')))
      number_begin_ = pos_, number_end_ = number_end(text_, pos_), current_ = '0';
  }
  std::string_view text_;
  std::size_t pos_ = 0, number_begin_ = 0, number_end_ = 0;
  bool in_string_ = false, escape_ = false;
  Ch current_ = '\0';
};

// A RapidJSON SAX handler building the Node tree. Numbers arrive as their text
// (kParseNumbersAsStringsFlag): no number is ever rounded to a double. The items of an array
// named in `streams` go to its sink as each is complete, and the array's Node stays empty.
struct Builder : rapidjson::BaseReaderHandler<rapidjson::UTF8<>, Builder> {
  struct Frame {
    Node* node;
    std::string ptr;
    std::set<std::string> keys;
    const ItemSink* sink = nullptr;  // streamed: each item is built in `pending`, then handed on
    Node pending;
    std::size_t count = 0;
  };
  Builder(const MaskedStream& in, const Streams& s) : stream(in), streams(s) {}
  const MaskedStream& stream;
  const Streams& streams;
  Node root;
  std::deque<Frame> stack;  // a deque: a frame's `pending` stays put while deeper frames come and go
  std::string key;
  std::string here() const {
    if (stack.empty()) return "";
    const Frame& f = stack.back();
    return f.node->kind == Node::object ? child(f.ptr, key) : child(f.ptr, f.sink ? f.count : f.node->items.size());
  }
  static void flush(Frame& f) { (*f.sink)(f.count - 1, std::move(f.pending)), f.pending = Node{}; }
  Node* put(Node n, bool scalar = true) {
    if (stack.empty()) return &(root = std::move(n));
    Frame& f = stack.back();
    if (f.sink) {
      f.pending = std::move(n), ++f.count;
      if (scalar) flush(f);
      return &f.pending;
    }
    if (f.node->kind == Node::array) return &f.node->items.emplace_back(std::move(n));
    return &f.node->members.emplace_back(Member{key, std::move(n)}).value;
  }
  bool Null() { return put({Node::null, "null", {}, {}}); }
  bool Bool(bool b) { return put({Node::boolean, b ? "true" : "false", {}, {}}); }
  bool RawNumber(const char*, rapidjson::SizeType, bool) {
    return put({Node::number, std::string(stream.last_number()), {}, {}});
  }
  bool String(const char* s, rapidjson::SizeType n, bool) { return put({Node::string, std::string(s, n), {}, {}}); }
  bool Key(const char* s, rapidjson::SizeType n, bool) {
    if (!stack.back().keys.insert(key.assign(s, n)).second) malformed(child(stack.back().ptr, key), "duplicate key");
    return true;
  }
  bool open(Node::Kind k) {
    if (stack.size() >= kMaxDepth) malformed(here(), "nested deeper than " + std::to_string(kMaxDepth));
    std::string ptr = here();
    Node* node = put({k, {}, {}, {}}, false);
    const auto sink = k == Node::array ? streams.find(ptr) : streams.end();
    stack.push_back({node, std::move(ptr), {}, sink == streams.end() ? nullptr : &sink->second, {}, 0});
    return true;
  }
  bool close() {
    const Node* closed = stack.back().node;
    stack.pop_back();
    if (!stack.empty() && stack.back().sink && closed == &stack.back().pending) flush(stack.back());
    return true;
  }
  bool StartObject() { return open(Node::object); }
  bool StartArray() { return open(Node::array); }
  bool EndObject(rapidjson::SizeType) { return close(); }
  bool EndArray(rapidjson::SizeType) { return close(); }
};
}  // namespace

Node parse_json(std::string_view text, const Streams& streams) {
  // RapidJSON reads a NUL as the end of the text: one inside it must not end the document early.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    malformed("", "not valid JSON: a NUL byte at byte " + std::to_string(nul));
  check_numbers(text);
  MaskedStream in(text);
  Builder b(in, streams);
  rapidjson::Reader reader;
  constexpr unsigned flags =
      rapidjson::kParseValidateEncodingFlag | rapidjson::kParseNumbersAsStringsFlag | rapidjson::kParseIterativeFlag;
  if (!reader.Parse<flags>(in, b))
    malformed("", "not valid JSON at byte " + std::to_string(reader.GetErrorOffset()) + ": " +
                      rapidjson::GetParseError_En(reader.GetParseErrorCode()));
  if (in.Tell() != text.size()) malformed("", "not valid JSON: text after the value");
  return std::move(b.root);
}

}  // namespace chk
