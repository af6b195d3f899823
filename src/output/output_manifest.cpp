#include "output_manifest.hpp"

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/output/output_dir.hpp"
#include "ttql/documents/certificate.hpp"

namespace ttql::output {

bool plain_name(const std::string& n) {
  return !n.empty() && n.find('/') == std::string::npos && n.find('\0') == std::string::npos && n != "." && n != "..";
}

std::optional<Manifest> parse_manifest(const std::string& text) {
  try {
    const JsonValue doc = read_json_strict(text);
    check_keys(doc, "", {"format", "tool", "program", "files", "pending", "staging", "nonce"}, {"format", "files"});
    const JsonValue* format = doc.find("format");
    if (format->kind != JsonValue::Kind::string || format->text != kManifestFormat) return std::nullopt;
    Manifest m;
    auto read_map = [](const JsonValue* v, std::map<std::string, std::string>& out) {
      if (!v) return true;
      if (v->kind != JsonValue::Kind::object) return false;
      for (const auto& [name, hash] : v->members) {
        if (!plain_name(name) || hash.kind != JsonValue::Kind::string) return false;
        out[name] = hash.text;
      }
      return true;
    };
    if (!read_map(doc.find("files"), m.files) || !read_map(doc.find("pending"), m.pending)) return std::nullopt;
    if (const JsonValue* program = doc.find("program")) {
      if (program->kind != JsonValue::Kind::string) return std::nullopt;
      m.program = program->text;
    }
    const JsonValue* staging = doc.find("staging");
    const JsonValue* nonce = doc.find("nonce");
    if (!staging != !nonce) return std::nullopt;
    if (staging) {
      if (staging->kind != JsonValue::Kind::string || staging->text.rfind(kStagingPrefix, 0) != 0 ||
          !plain_name(staging->text) || nonce->kind != JsonValue::Kind::string || nonce->text.size() < 16)
        return std::nullopt;
      m.staging = staging->text;
      m.nonce = nonce->text;
    }
    return m;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::string manifest_text(const Manifest& m) {
  auto object = [](const std::map<std::string, std::string>& map) {
    Json o = Json::object();
    for (const auto& [k, v] : map) o[k] = v;
    return o;
  };
  Json j{{"format", kManifestFormat}, {"tool", std::string("ttql-certify ") + TTQL_VERSION}, {"files", object(m.files)}};
  if (!m.program.empty()) j["program"] = m.program;
  if (!m.pending.empty()) j["pending"] = object(m.pending);
  if (!m.staging.empty()) {
    j["staging"] = m.staging;
    j["nonce"] = m.nonce;
  }
  return dump_document(j);
}

std::string staging_marker_text(const std::string& nonce) {
  return "ttql-certify staging directory " + nonce + "\n";
}

}  // namespace ttql::output
