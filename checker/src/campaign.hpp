// ttql-check campaign DIR: a campaign directory verified as a whole (docs/certificate-spec.md,
// "Campaigns"): its task list re-enumerated from the spec it embeds, every task exactly once,
// each task directory under every single-directory rule, and its summary re-derived.
#pragma once

namespace chk {

// argv[0] is "campaign". Returns the exit code: 0 verified, 4 rejected, 3 unchecked, 2
// malformed or a usage error; one line per task that fails and a final line on stdout.
int campaign_main(int argc, char** argv);

}  // namespace chk
