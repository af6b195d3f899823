// A check the main job did not make, and why (summary.json's "skipped").
#pragma once
#include <string>

namespace ttql {

struct SkippedCheck {
  std::string check, reason;
};

}  // namespace ttql
