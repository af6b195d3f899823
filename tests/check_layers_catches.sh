#!/usr/bin/env bash
# check_layers.sh can fail: a copy of src/ and include/ placed under a folder named core/ (so a
# path filter could not hide it) passes, and each injected violation below makes it fail.
# Usage: check_layers_catches.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
copy=$work/core/app/tree  # every folder name the check's filters might match
mkdir -p "$copy"
cp -r "$src/src" "$src/include" "$copy/"
bash "$src/tests/check_layers.sh" "$copy" >/dev/null || { echo "FAIL: the clean tree does not pass"; exit 1; }
status=0
while IFS='|' read -r file line; do
  [[ -z $file ]] && continue
  target=$copy/$file
  existed=0
  [[ -f $target ]] && { existed=1; cp "$target" "$work/saved"; }
  mkdir -p "$(dirname "$target")"
  if [[ $line == PADDING ]]; then yes 'int padding;' | head -301 >>"$target"; else printf '%s\n' "$line" >>"$target"; fi
  if bash "$src/tests/check_layers.sh" "$copy" >/dev/null; then echo "FAIL: not caught: $file: $line"; status=1; fi
  if ((existed)); then cp "$work/saved" "$target"; else rm -f "$target"; rmdir -p "$(dirname "$target")" 2>/dev/null; fi
done <<'CASES'
src/sim/run.cpp|double x = add_up (1.0, 2.0);
src/sim/run.cpp|auto f = &add_up;
src/sim/run.cpp|double y = std::nextafter(1.0, 2.0);
src/sim/run.cpp|int r = GMP_RNDU;
src/sim/run.cpp|std::fesetround(FE_UPWARD);
src/sim/run.cpp|x = round_to_decimal(y, 3, Rounding::up);
src/sim/run.cpp|const UpwardRoundingScope up;
src/results/delta.cpp|Verdict v = ttql::Verdict::holds;
src/results/delta.cpp|auto w = static_cast<Verdict>(1);
src/results/delta.cpp|if (a < b) { return Verdict::violated; }
src/sim/run.cpp|#include <ttql/app/cli.hpp>
src/sim/run.cpp|#include "../app/cli.hpp"
src/sim/run.cpp|#include "ttql/app/cli.hpp"
src/solve/kernels/k.cc|double z = add_up(1, 2);
src/results/x.cpp|#include <CLI/CLI.hpp>
src/newlayer/x.cpp|int x;
src/results/huge.cpp|PADDING
src/results/delta.cpp|Json params = Json::object();
src/sim/audit.cpp|nlohmann::json j;
include/ttql/rates/rate_series.hpp|#include <nlohmann/json.hpp>
CASES
((status == 0)) && echo "ok: every injected violation fails check_layers.sh"
exit $status
