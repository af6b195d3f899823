// Errors on the user's side (exit 2): UsageError, and InputError for rejected input data.
#pragma once
#include <stdexcept>
#include <string>

#include "ttql/core/excerpt.hpp"

namespace ttql {

// A bad option, or an output path that cannot be used: the user's side, exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Rejected input data: where and why; what() is "at /source/gamma: reason",
// "model.tra:12: reason", or the reason alone for an error about the whole file. `pointer` is an RFC 6901 JSON pointer ("" is the whole
// document), or, for inputs that are not JSON, a place such as "FILE:LINE".
struct InputError : UsageError {
  enum class Place { json_pointer, whole_file, text_location };
  std::string pointer;
  std::string reason;
  Place place = Place::json_pointer;
  InputError(std::string pointer_, std::string reason_, Place place_ = Place::json_pointer)
      : UsageError(describe(pointer_, reason_, place_)), pointer(std::move(pointer_)), reason(std::move(reason_)), place(place_) {}
  // About the file itself (missing, too large, not JSON), not a place in it.
  static InputError file(std::string reason_) { return InputError("", std::move(reason_), Place::whole_file); }
  // About a place in a text format, e.g. "model.tra:12".
  static InputError at(std::string location, std::string reason_) {
    return InputError(std::move(location), std::move(reason_), Place::text_location);
  }

 private:
  static std::string describe(const std::string& ptr, const std::string& reason, Place place) {
    if (place == Place::whole_file) return reason;
    // A pointer holds the document's keys and a location its file name: both are user text.
    if (place == Place::text_location) return excerpt(ptr) + ": " + reason;
    return "at " + (ptr.empty() ? std::string("/") : excerpt(ptr)) + ": " + reason;
  }
};

// Appends one reference token to a JSON pointer, escaping '~' and '/' (RFC 6901).
std::string pointer_append(const std::string& base, const std::string& token);
std::string pointer_append(const std::string& base, std::size_t index);

}  // namespace ttql
