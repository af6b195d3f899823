// The thm1.audit certificate of a Theorem 1 audit (docs/certificate-spec.md), and the command
// that reruns the audit.
#pragma once
#include <string>

#include "ttql/core/json.hpp"
#include "ttql/sim/audit.hpp"

namespace ttql {

// The command that reproduces an audit, runnable as written (the input as `input_path`).
std::string audit_rerun_command(const AuditConfig& config, const std::string& input_path);

// The family of Holm's correction, as the certificate states it (docs/certificate-spec.md).
inline constexpr const char* kAuditHolmFamily = "per bound: the rows of this certificate with hypothesis_holds > 0";

// The audit's table for stdout and table.txt: per n the runs counted, and per bound the
// violations, p-value, upper confidence limit and verdict.
std::string audit_table(const AuditResult& r);

// The thm1.audit certificate; its "rerun" field names the input as `input_path`.
Json audit_certificate_json(const AuditResult& r, const std::string& input_path);

}  // namespace ttql
