#!/usr/bin/env bash
# The checker's input limits and --max-input-mib: a valid pair beyond the digit floor verifies
# with the defaults, which scale with the --mdp pair; a certificate over max(N MiB, the pair's
# size) and a pair whose exponents write more digits than its bytes are refused; bad values and standard input ("-") are usage errors (exit 2),
# and so is an --mdp file that cannot be opened.
# Usage: checker_large_input.sh TTQL_CERTIFY TTQL_CHECK TTQL_GEN_PAIR
set -uo pipefail
certify=$1 check=$2 gen=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }

# 3*10^4 states, 8 successors: about 1.3*10^7 digits in all, over the floor of 10^7; the limits
# scale with the --mdp pair (its size in bytes), so the defaults verify it.
"$gen" --states 30000 --actions 4 --successors 8 --differ P --out "$work/pair.json" || fail "ttql-gen-pair"
"$certify" "$work/pair.json" --no-rates --out "$work/out" -q > /dev/null || fail "ttql-certify"
out=$("$check" "$work/out" --mdp "$work/pair.json" 2>&1); rc=$?
[[ $rc == 0 ]] || fail "default limits: exit $rc (want 0): $(grep -v ': verified$' <<< "$out" | head -3)"

# A certificate beyond max(--max-input-mib, the pair's size) is refused: padded past both.
pair_bytes=$(stat -c %s "$work/pair.json")
cp -r "$work/out" "$work/padded"
head -c $((pair_bytes + 1024)) /dev/zero | tr '\0' ' ' >> "$work/padded/delta.json"
out=$("$check" "$work/padded/delta.json" --mdp "$work/pair.json" --max-input-mib 1 2>&1); rc=$?
[[ $rc == 2 ]] || fail "padded certificate: exit $rc (want 2)"
grep -q "is larger than $pair_bytes bytes" <<< "$out" || fail "padded certificate: no file-size message: $(head -2 <<< "$out")"

# The digit limit, max(10^7, the pair's bytes), bounds numbers written with exponents: 1,100
# rewards of 10^4 digits each are 1.1*10^7 digits in a 20 KB pair.
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
m = {"gamma": "1/2", "reward": [["1e9999"] * 1100], "transition": [[[1]] * 1100]}
open(f"{w}/exponents.json", "w").write(json.dumps({"format": "ttql-mdp-pair/1", "name": "exponents", "source": m, "target": m}))
PY
sha=$(sha256sum "$work/exponents.json" | cut -c1-64)
mkdir "$work/fake"
printf '{"format": "ttql-cert/1", "tool": "ttql-certify 0.1.0", "input": {"sha256": "%s", "name": "exponents", "normalized": false}, "theorem": "delta", "params": {}, "statement": "", "lhs": {"lo": "0", "hi": "0"}, "rhs": {"lo": "0", "hi": "0"}, "verdict": "holds", "lhs_from": {"source": "a.json", "target": "b.json"}, "same_mdp": true, "argmax": [0, 0], "exact": true}\n' "$sha" > "$work/fake/delta.json"
out=$("$check" "$work/fake/delta.json" --mdp "$work/exponents.json" 2>&1); rc=$?
[[ $rc == 2 ]] || fail "exponent digits: exit $rc (want 2)"
grep -q "digits in all (see --max-input-mib)" <<< "$out" || fail "exponent digits: no digit-limit message: $(head -2 <<< "$out")"

for bad in 0 -3 12x 1048577 ""; do
  out=$("$check" "$work/out" --max-input-mib "$bad" 2>&1); rc=$?
  [[ $rc == 2 ]] || fail "--max-input-mib '$bad': exit $rc (want 2)"
  grep -q -- "--max-input-mib needs a whole number of MiB" <<< "$out" || fail "--max-input-mib '$bad': message: $out"
done
for opt in --max-input-mib --mdp; do
  out=$("$check" "$work/out" $opt 2>&1); rc=$?
  [[ $rc == 2 ]] || fail "$opt without a value: exit $rc (want 2)"
  grep -q -- "$opt needs a value" <<< "$out" || fail "$opt without a value: message: $out"
done
out=$("$check" "$work/out" --mdp - 2>&1 < "$work/pair.json"); rc=$?
[[ $rc == 2 ]] || fail "--mdp -: exit $rc (want 2)"
grep -q -- "--mdp -: a pair cannot be read from standard input" <<< "$out" || fail "--mdp -: message: $out"
out=$("$check" - 2>&1 < /dev/null); rc=$?
[[ $rc == 2 ]] || fail "PATH -: exit $rc (want 2)"
grep -q -- "certificates cannot be read from standard input" <<< "$out" || fail "PATH -: message: $out"
out=$("$check" "$work/out" --mdp "$work/absent.json" 2>&1); rc=$?
[[ $rc == 2 ]] || fail "--mdp ABSENT: exit $rc (want 2)"
[[ $out == "ttql-check: cannot open $work/absent.json" ]] || fail "--mdp ABSENT: message: $out"
((status == 0)) && echo "ok: checker input limits"
exit $status
