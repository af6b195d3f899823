#include "json_doc.hpp"

#include <openssl/evp.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace chk {

void reject(const std::string& pointer, const std::string& reason) { throw Failure{4, pointer, reason}; }
void malformed(const std::string& pointer, const std::string& reason) { throw Failure{2, pointer, reason}; }

std::string child(const std::string& p, const std::string& key) {
  std::string out = p + "/";
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}
std::string child(const std::string& p, std::size_t i) { return p + "/" + std::to_string(i); }

namespace {
// nlohmann's lexer refuses numbers beyond double range ("number overflow") although only their
// text is used. Each well-formed number token whose strtod is infinite is replaced, in a copy,
// by "0" and spaces (same length); the builder restores its text by its index among the
// number tokens (maximal runs of [-+.0-9eE] starting at '-' or a digit outside strings).
struct Overflowing {
  std::string lexed;                                   // empty: the text as it is
  std::map<std::size_t, std::string> text_of_number;   // number index -> original text
};
bool json_number(const std::string& t) {
  std::size_t i = t.size() && t[0] == '-' ? 1 : 0;
  auto digits = [&] { std::size_t s = i; while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i; return i > s; };
  if (i < t.size() && t[i] == '0') ++i;
  else if (!digits()) return false;
  if (i < t.size() && t[i] == '.' && (++i, !digits())) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    if (++i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}
Overflowing find_overflowing(std::string_view text) {
  Overflowing o;
  std::size_t count = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) i += text[i] == '\\';
      continue;
    }
    if (text[i] != '-' && !std::isdigit(static_cast<unsigned char>(text[i]))) continue;
    std::size_t end = i;
    while (end < text.size() && std::strchr("0123456789+-.eE", text[end]) && text[end]) ++end;
    const std::string token(text.substr(i, end - i));
    if (json_number(token) && !std::isfinite(std::strtod(token.c_str(), nullptr))) {
      if (o.lexed.empty()) o.lexed.assign(text);
      o.lexed.replace(i, token.size(), "0" + std::string(token.size() - 1, ' '));
      o.text_of_number[count] = token;
    }
    ++count;
    i = end - 1;
  }
  return o;
}

class Builder {
 public:
  using json = nlohmann::json;
  Node root;
  explicit Builder(const Overflowing& o) : overflowing_(o) {}
  bool null() { return put({Node::null, "null", {}, {}}); }
  bool boolean(bool b) { return put({Node::boolean, b ? "true" : "false", {}, {}}); }
  bool number_integer(json::number_integer_t v) { return number(std::to_string(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return number(std::to_string(v)); }
  bool number_float(json::number_float_t, const std::string& s) { return number(s); }
  bool string(std::string& s) { return put({Node::string, s, {}, {}}); }
  bool binary(json::binary_t&) { malformed(here(), "binary value"); }
  bool start_object(std::size_t) { return open(Node::object); }
  bool start_array(std::size_t) { return open(Node::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    if (!stack_.back().keys.insert(k).second) malformed(child(stack_.back().ptr, k), "duplicate key");
    key_ = k;
    return true;
  }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) {
    malformed(here(), "not valid JSON at byte " + std::to_string(pos) + ": " + e.what());
  }

 private:
  struct Frame {
    Node* node;
    std::string ptr;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack_;
  std::string key_;
  const Overflowing& overflowing_;
  std::size_t numbers_ = 0;
  bool number(const std::string& text) {
    auto it = overflowing_.text_of_number.find(numbers_++);
    return put({Node::number, it == overflowing_.text_of_number.end() ? text : it->second, {}, {}});
  }
  std::string here() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    return f.node->kind == Node::object ? child(f.ptr, key_) : child(f.ptr, f.node->items.size());
  }
  Node* place(Node n) {
    if (stack_.empty()) return &(root = std::move(n));
    Node* p = stack_.back().node;
    if (p->kind == Node::object) {
      p->members.push_back(Member{key_, std::move(n)});
      return &p->members.back().value;
    }
    p->items.push_back(std::move(n));
    return &p->items.back();
  }
  bool put(Node n) {
    place(std::move(n));
    return true;
  }
  bool open(Node::Kind k) {
    if (stack_.size() >= 64) malformed(here(), "nested deeper than 64");
    std::string ptr = here();
    stack_.push_back({place({k, {}, {}, {}}), ptr, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};
}  // namespace

Node parse_json(std::string_view text) {
  const Overflowing o = find_overflowing(text);
  const std::string_view lexed = o.lexed.empty() ? text : std::string_view(o.lexed);
  Builder b(o);
  nlohmann::json::sax_parse(lexed.begin(), lexed.end(), &b, nlohmann::json::input_format_t::json, true);
  return std::move(b.root);
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) malformed("", "cannot open " + path);
  std::string data;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    data.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (data.size() > max_bytes) malformed("", path + " is larger than " + std::to_string(max_bytes) + " bytes");
  }
  return data;
}

std::string sha256_hex(std::string_view bytes) {
  unsigned char d[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), d, &n, EVP_sha256(), nullptr) != 1) malformed("", "SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) out += {hex[d[i] >> 4], hex[d[i] & 15]};
  return out;
}

static const char* kind_word(Node::Kind k) {
  static const char* w[] = {"null", "a boolean", "a number", "a string", "an array", "an object"};
  return w[k];
}
static void expect_kind(const Node& n, const std::string& ptr, Node::Kind k) {
  if (n.kind != k) reject(ptr, std::string("expected ") + kind_word(k) + ", found " + kind_word(n.kind));
}

void expect_keys(const Node& n, const std::string& ptr, std::initializer_list<const char*> required,
                 std::initializer_list<const char*> optional) {
  expect_kind(n, ptr, Node::object);
  for (const auto& [k, v] : n.members) {
    bool known = false;
    for (const char* r : required) known = known || k == r;
    for (const char* o : optional) known = known || k == o;
    if (!known) reject(child(ptr, k), "unknown field");
  }
  for (const char* r : required)
    if (!find(n, r)) reject(child(ptr, r), "missing field");
}

const Node* find(const Node& n, const char* key) {
  for (const auto& [k, v] : n.members)
    if (k == key) return &v;
  return nullptr;
}

const Node& at(const Node& n, const std::string& ptr, const char* key) {
  expect_kind(n, ptr, Node::object);
  const Node* v = find(n, key);
  if (!v) reject(child(ptr, key), "missing field");
  return *v;
}

const std::string& str(const Node& n, const std::string& ptr) {
  expect_kind(n, ptr, Node::string);
  return n.text;
}

bool boolean(const Node& n, const std::string& ptr) {
  expect_kind(n, ptr, Node::boolean);
  return n.text == "true";
}

std::size_t index(const Node& n, const std::string& ptr, std::size_t limit) {
  expect_kind(n, ptr, Node::number);
  const std::string& t = n.text;
  bool digits = !t.empty() && t.size() <= 18 && (t == "0" || t[0] != '0');
  for (char c : t) digits = digits && c >= '0' && c <= '9';
  if (!digits || std::stoull(t) >= limit) reject(ptr, "expected an integer in [0, " + std::to_string(limit) + ")");
  return std::stoull(t);
}

const std::vector<Node>& array(const Node& n, const std::string& ptr, std::size_t expected) {
  expect_kind(n, ptr, Node::array);
  if (n.items.size() != expected)
    reject(ptr, "expected " + std::to_string(expected) + " entries, found " + std::to_string(n.items.size()));
  return n.items;
}

mpq_class rational(const Node& n, const std::string& ptr) {
  const std::string& t = str(n, ptr);
  auto slash = t.find('/');
  auto integer_ok = [](const std::string& s, bool sign) {
    std::size_t i = sign && !s.empty() && s[0] == '-' ? 1 : 0;
    if (s.size() == i || s.size() > 200000 || (s[i] == '0' && s.size() > i + 1) || (i == 1 && s == "-0")) return false;
    for (; i < s.size(); ++i)
      if (s[i] < '0' || s[i] > '9') return false;
    return true;
  };
  const std::string num = t.substr(0, slash), den = slash == std::string::npos ? "1" : t.substr(slash + 1);
  if (!integer_ok(num, true) || !integer_ok(den, false))
    reject(ptr, "'" + t.substr(0, 40) + "' is not a canonical rational P or P/Q");
  mpq_class q{mpz_class(num, 10), mpz_class(den, 10)};
  if (q.get_den() == 0 || (slash != std::string::npos && den == "1")) reject(ptr, "denominator must exceed 1");
  mpq_class c = q;
  c.canonicalize();
  if (c.get_num() != q.get_num() || c.get_den() != q.get_den()) reject(ptr, "rational not in lowest terms");
  return c;
}

Interval interval(const Node& n, const std::string& ptr) {
  expect_keys(n, ptr, {"lo", "hi"});
  Interval i{rational(at(n, ptr, "lo"), child(ptr, "lo")), rational(at(n, ptr, "hi"), child(ptr, "hi"))};
  if (i.lo > i.hi) reject(ptr, "lo > hi");
  return i;
}

std::string show(const mpq_class& x) { return x.get_str(); }

}  // namespace chk
