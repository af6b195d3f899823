#!/usr/bin/env bash
# The checker's input limits and --max-input-mib: a valid pair beyond the default digit limit
# is refused with exit 2 naming the limit, and verified once the user raises it; a file over
# the raised size limit is refused; bad values and standard input ("-") are usage errors (exit 2),
# and so is an --mdp file that cannot be opened.
# Usage: checker_large_input.sh TTQL_CERTIFY TTQL_CHECK TTQL_GEN_PAIR
set -uo pipefail
certify=$1 check=$2 gen=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }

# 3*10^4 states, 8 successors: about 1.3*10^7 digits in all, over the default 10^7.
"$gen" --states 30000 --actions 4 --successors 8 --differ P --out "$work/pair.json" || fail "ttql-gen-pair"
"$certify" "$work/pair.json" --no-rates --out "$work/out" -q > /dev/null || fail "ttql-certify"

out=$("$check" "$work/out" --mdp "$work/pair.json" 2>&1); rc=$?
[[ $rc == 2 ]] || fail "default limits: exit $rc (want 2)"
grep -q "digits in all (see --max-input-mib)" <<< "$out" || fail "default limits: no digit-limit message: $(head -2 <<< "$out")"

out=$("$check" "$work/out" --mdp "$work/pair.json" --max-input-mib 64 2>&1); rc=$?
[[ $rc == 0 ]] || fail "--max-input-mib 64: exit $rc (want 0): $(grep -v ': verified$' <<< "$out" | head -3)"

out=$("$check" "$work/out" --mdp "$work/pair.json" --max-input-mib 1 2>&1); rc=$?
[[ $rc == 2 ]] || fail "--max-input-mib 1: exit $rc (want 2)"
grep -q "is larger than 1048576 bytes" <<< "$out" || fail "--max-input-mib 1: no file-size message: $(head -2 <<< "$out")"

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
