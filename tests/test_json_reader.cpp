#include <catch2/catch.hpp>

#include "ttql/core/json_reader.hpp"

using ttql::InputError;
using ttql::read_json_strict;

static InputError error_of(const std::string& text) {
  try {
    read_json_strict(text);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted: " << text);
  return InputError("", "");
}

TEST_CASE("number text is kept verbatim") {
  auto v = read_json_strict(R"({"a": [1e-400, 0.1, 123456789012345678901234567890, -7]})");
  const auto& items = v.find("a")->items;
  REQUIRE(items.size() == 4);
  CHECK(items[0].text == "1e-400");
  CHECK(items[1].text == "0.1");
  CHECK(items[2].text == "123456789012345678901234567890");
  CHECK(items[3].text == "-7");
}

TEST_CASE("duplicate keys are rejected with their pointer") {
  auto e = error_of(R"({"source": {"gamma": 0.5, "gamma": 0.6}})");
  CHECK(e.pointer == "/source/gamma");
  CHECK(e.reason.find("duplicate") != std::string::npos);
}

TEST_CASE("malformed and truncated and trailing text is rejected") {
  CHECK(error_of(R"({"a": [1, 2)").reason.find("malformed") != std::string::npos);
  CHECK(error_of(R"({"a": [1, 2]} x)").reason.find("malformed") != std::string::npos);
  CHECK(error_of(R"({"a": NaN})").pointer == "/a");
  CHECK(error_of("").reason.find("malformed") != std::string::npos);
  auto e = error_of(R"({"a": {"b": [1, 2, ]}})");
  CHECK(e.pointer == "/a/b/2");
}

TEST_CASE("keys with '/' and '~' are escaped in pointers") {
  auto e = error_of(R"({"a/b": {"c~d": 1, "c~d": 2}})");
  CHECK(e.pointer == "/a~1b/c~0d");
}

TEST_CASE("nesting is bounded") {
  std::string deep(100, '[');
  deep += std::string(100, ']');
  CHECK(error_of(deep).reason.find("nesting") != std::string::npos);
}

TEST_CASE("files larger than the limit are refused before parsing") {
  const std::string path = "ttql_test_big.json";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("[1,2,3,4,5,6,7,8,9,10]", f);
    std::fclose(f);
  }
  try {
    ttql::read_file_limited(path, 10);
    FAIL("accepted a file above the limit");
  } catch (const InputError& e) {
    CHECK(e.reason.find("more than the limit") != std::string::npos);
  }
  CHECK(ttql::read_file_limited(path, 100).size() == 22);
  std::remove(path.c_str());
}

TEST_CASE("numbers beyond double range are read from their text, like strings") {
  const std::string big_integer = "1" + std::string(400, '0');
  auto v = read_json_strict(R"({"a": [1e400, -1.5E+400, 1e-400, )" + big_integer + R"(, "1e400", 2], "b": 1e10000})");
  const auto& items = v.find("a")->items;
  REQUIRE(items.size() == 6);
  CHECK(items[0].text == "1e400");  // nlohmann's lexer alone says "number overflow"
  CHECK(items[0].kind == ttql::JsonValue::Kind::number);
  CHECK(items[1].text == "-1.5E+400");
  CHECK(items[2].text == "1e-400");
  CHECK(items[3].text == big_integer);
  CHECK(items[4].kind == ttql::JsonValue::Kind::string);
  CHECK(items[5].text == "2");  // numbers after a restored one keep their own text
  CHECK(v.find("b")->text == "1e10000");
  // a string holding an escaped quote and number-like text is left alone
  auto s = read_json_strict(R"(["x\"1e400", 1e400])");
  CHECK(s.items[0].text == "x\"1e400");
  CHECK(s.items[1].text == "1e400");
}

TEST_CASE("large-exponent tokens that are not JSON numbers stay malformed") {
  for (const char* bad : {"[01e400]", "[1e400e5]", "[1e400,]", "[1e400 1]", "[+1e400]", "[1.e400]", "[-e400]", "{\"a\": 1e400"}) {
    INFO(bad);
    CHECK(error_of(bad).reason.find("malformed") != std::string::npos);
  }
  // byte offsets and quoted text in messages are those of the original text
  const std::string reason = error_of("[1e400, x]").reason;
  CHECK(reason.find("byte 9 near '1e400, x'") != std::string::npos);
  CHECK(reason.find("last read: '1e400, x'") != std::string::npos);
}
