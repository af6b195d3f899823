// The one error type for rejected input: where (a JSON pointer, or a file) and why.
#pragma once
#include <stdexcept>
#include <string>

namespace ttql {

struct InputError : std::runtime_error {
  std::string pointer;  // RFC 6901 JSON pointer ("" is the whole document)
  std::string reason;
  InputError(std::string pointer_, std::string reason_)
      : std::runtime_error("at " + (pointer_.empty() ? std::string("/") : pointer_) + ": " + reason_),
        pointer(std::move(pointer_)),
        reason(std::move(reason_)) {}
};

// Appends one reference token to a JSON pointer, escaping '~' and '/' (RFC 6901).
std::string pointer_append(const std::string& base, const std::string& token);
std::string pointer_append(const std::string& base, std::size_t index);

}  // namespace ttql
