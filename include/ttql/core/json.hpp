// The JSON value type of every document the tool writes.
#pragma once
#include <nlohmann/json.hpp>

namespace ttql {

using Json = nlohmann::ordered_json;  // key order is part of byte-for-byte reproducibility

}  // namespace ttql
