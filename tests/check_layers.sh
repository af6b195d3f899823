#!/usr/bin/env bash
# Each layer of the producer includes only the layers below it (docs/design.md, "Layers"):
# core < mdp < solve < results < rates < stats < paper < sim < documents < output < figures < coq <
# report < pipeline < campaign < app; at most 15 sources in a folder. Below documents no document
# is built (no JSON value: results/ computes and decides, documents/ writes). CLI11 only in app, Eigen only in solve;
# outside core no rounding direction named, no directed rounding and no verdict decided
# (docs/design.md, "The trusted core"); one reader of the pair format (no parse_mdp_pair in
# src/), and no source file over 300 lines. Paths are taken relative to SOURCE_DIR, so where
# the checkout lies cannot hide a file, and every file under src/ and include/ttql/ is read
# whatever its depth or extension.
# Usage: check_layers.sh SOURCE_DIR
set -uo pipefail
cd "$1" || exit 2
order=(core mdp solve results rates stats paper sim documents output figures coq report pipeline campaign app)
declare -A rank_of
for i in "${!order[@]}"; do rank_of[${order[$i]}]=$i; done
mapfile -t files < <(find src include/ttql -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.cc' -o -name '*.cxx' \
  -o -name '*.h' -o -name '*.hh' -o -name '*.ipp' -o -name '*.tpp' -o -name '*.inc' \) | sort)
# The layer of each path: src/<layer>/... or include/ttql/<layer>/...
declare -A layer
for f in "${files[@]}"; do p=${f#src/}; p=${p#include/ttql/}; layer[$f]=${p%%/*}; done
outside() { local f; for f in "${files[@]}"; do [[ ${layer[$f]} != "$1" ]] && echo "$f"; done; }
status=0
fail() { echo "FAIL: $*"; status=1; }

for f in "${files[@]}"; do
  [[ -z ${rank_of[${layer[$f]}]+x} ]] && fail "$f is in no layer of the order"
done
# One pass over every include of a project header: FILE:LAYER-INCLUDED.
while IFS=: read -r f used; do
  l=${layer[$f]}
  [[ -n ${rank_of[$l]+x} && -n ${rank_of[$used]+x} ]] || continue
  ((rank_of[$used] > rank_of[$l])) && fail "$f ($l) includes the higher layer $used"
done < <(grep -HoE '#[[:space:]]*include[[:space:]]*[<"]ttql/[a-z]+/' "${files[@]}" | sed -E 's|:.*ttql/([a-z]+)/$|:\1|')
# The project's headers are included as "ttql/<layer>/x.hpp" only, so the pass above sees them.
for f in $(grep -lE '#[[:space:]]*include[[:space:]]*("\.\./|<ttql/|"ttql/\.\.)' "${files[@]}"); do
  fail "$f includes a project header by another spelling"
done
mapfile -t not_app < <(outside app)
mapfile -t not_solve < <(outside solve)
mapfile -t not_core < <(outside core)
for f in $(grep -lE '#[[:space:]]*include[[:space:]]*<CLI/' "${not_app[@]}"); do fail "$f includes CLI11 outside the app layer"; done
for f in $(grep -lE '#[[:space:]]*include[[:space:]]*<Eigen/' "${not_solve[@]}"); do fail "$f includes Eigen outside the solve layer"; done
# No rounding direction named, and no directed rounding, outside core: no rounding mode
# (MPFR_RND*, GMP_RND*, FE_*, fesetround/fesetenv, _MM_SET_ROUNDING_MODE), no Rounding::up or
# ::down, no rounding scope, Boost.Interval type or rounding policy, no directed helper
# (add_up, to_double_down, round_scaled, ...), no nextafter or next_down.
rounding='MPFR_RND[DUNZA]|GMP_RND|FE_(UPWARD|DOWNWARD|TONEAREST|TOWARDZERO)|fesetround|fesetenv|_MM_SET_ROUNDING|'
rounding+='Rounding::(up|down)|RoundingScope|DoubleInterval|save_state|rounded_arith|rounded_math|interval_lib|'
rounding+='outward_from_parts|next_down|nextafter|round_scaled|round_rational|flushed_endpoint|'
rounding+='\b[A-Za-z0-9_]+_(up|down)[[:space:]]*[(<]|&[[:space:]]*[A-Za-z0-9_:]*_(up|down)\b|\b[A-Za-z0-9]+(Up|Down)[[:space:]]*\('
while read -r hit; do fail "$hit: directed rounding outside core (core/outward_double.hpp, core/dyadic_rounding.hpp)"; done < <(
  grep -nE "$rounding" "${not_core[@]}" | cut -d: -f1,2)
# Every verdict is decided in core/decide.cpp: outside core no verdict is chosen, assigned or
# returned as a constant (Verdict::holds or ::violated), nor made from a number.
verdict='Verdict::(holds|violated)|static_cast<[[:space:]]*(ttql::)?Verdict[[:space:]]*>'
while read -r hit; do fail "$hit: a verdict decided outside core/decide.cpp"; done < <(
  grep -nE "$verdict" "${not_core[@]}" | grep -vE '(==|!=)[[:space:]]*(ttql::)?Verdict::|case[[:space:]]+(ttql::)?Verdict::' |
  cut -d: -f1,2)
# Below documents, no JSON document is built: no Json value and no nlohmann outside core's
# strict reader (core/json_reader.cpp) and the alias itself (core/json.hpp).
below_documents=()
for f in "${files[@]}"; do
  ((rank_of[${layer[$f]}] < rank_of[documents])) && [[ $f != src/core/json_reader.cpp && $f != include/ttql/core/json.hpp ]] &&
    below_documents+=("$f")
done
while read -r hit; do fail "$hit: a JSON document built below documents/"; done < <(
  grep -nE '\bJson\b|nlohmann|ordered_json' "${below_documents[@]}" | grep -vE '^[^:]+:[0-9]+:[[:space:]]*//' | cut -d: -f1,2)
# One reader of the pair format in the tool: the DOM reader is the tests' oracle (tests/oracle/).
for f in $(grep -lE '^[^/]*\bparse_mdp_pair\b' "${files[@]}"); do
  fail "$f calls parse_mdp_pair, the tests' DOM oracle; src/ reads pairs with read_mdp_pair"
done
while read -r n f; do fail "$f has $n lines (at most 300)"; done < <(
  wc -l $(printf '%s\n' "${files[@]}" | grep '^src/') | awk '$2 != "total" && $1 > 300 {print $1, $2}')
# Folders by concern: at most 15 sources each (docs/design.md, "Layers").
for layer in "${order[@]}"; do
  n=$(find "src/$layer" -type f \( -name '*.cpp' -o -name '*.cc' -o -name '*.cxx' \) 2>/dev/null | wc -l)
  ((n > 15)) && fail "src/$layer has $n sources (at most 15)"
done
((status == 0)) && echo "ok: every layer includes only the layers below it"
exit $status
