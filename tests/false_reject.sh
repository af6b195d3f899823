#!/usr/bin/env bash
# No false rejects: what the producer writes under each of its options verifies with
# ttql-check (exit 0), and what needs an input the checker was not given is reported as
# unchecked (exit 3), never as verified. Usage: false_reject.sh TTQL_CERTIFY TTQL_CHECK SOURCE_DIR
set -uo pipefail
certify=$1 check=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
hand=$src/examples/hand-pair.json

# expect CODE WHAT -- TTQL_CHECK ARGS...
expect() {
  local want=$1 what=$2
  shift 3
  local out rc
  out=$("$check" "$@" 2>&1)
  rc=$?
  if [[ $rc != "$want" ]]; then
    echo "FAIL: $what: ttql-check exit $rc (want $want): $(grep -v ': verified$' <<< "$out" | head -3)"
    status=1
  else
    echo "ok: $what: exit $rc"
  fi
}
# produce NAME -- TTQL_CERTIFY ARGS...: runs the producer, which must decide (exit 0 or 3)
produce() {
  local what=$1
  shift 2
  "$certify" "$@" -q > /dev/null 2>&1
  local rc=$?
  if ((rc != 0 && rc != 3)); then echo "FAIL: $what: ttql-certify exit $rc"; status=1; fi
}

version=$("$check" --version)
if [[ $version == "ttql-check "[0-9]*" (reads ttql-cert/1)" ]]; then echo "ok: --version: $version"; else echo "FAIL: --version: $version"; status=1; fi

# The pair job under its options.
produce plain -- "$hand" --out "$work/plain"
expect 0 "plain run" -- "$work/plain" --mdp "$hand"
expect 3 "plain run without --mdp (unchecked, not verified)" -- "$work/plain"
produce coq -- "$hand" --out "$work/coq" --coq
expect 0 "--coq" -- "$work/coq" --mdp "$hand"
produce enclose -- "$src/examples/small10x5.json" --out "$work/enclose" --mode enclose
expect 0 "--mode enclose" -- "$work/enclose" --mdp "$src/examples/small10x5.json"
produce rounded -- "$hand" --out "$work/rounded" --witness rounded
expect 0 "--witness rounded" -- "$work/rounded" --mdp "$hand"
produce betas -- "$hand" --out "$work/betas" --beta 1/2,2,1 --rates-n 1..30,500
expect 0 "--beta and --rates-n" -- "$work/betas" --mdp "$hand"
produce no-rates -- "$hand" --out "$work/no-rates" --no-rates
expect 0 "--no-rates" -- "$work/no-rates" --mdp "$hand"
# rows that sum to 2: --normalize, allowed |sum - 1| up to 1, divides them by their sums (recorded
# as input.normalized and in the summary's normalization, which the checker re-derives)
sed -e 's/\[\[1, 0\], {"1": 1}\]/[[2, 0], {"1": 2}]/' "$hand" > "$work/unnormalized.json"
produce normalize -- "$work/unnormalized.json" --out "$work/normalize" --normalize --normalize-tolerance 1
expect 0 "--normalize" -- "$work/normalize" --mdp "$work/unnormalized.json"
# source = target: one MDP, written as both qstar-source.json and qstar-target.json
sed -e 's/"gamma": 0.6/"gamma": "1\/2"/' -e 's/\[0.9, 0\]/[1, 0]/' -e 's/{"0": 0.6, "1": 0.4}/[0.5, 0.5]/' "$hand" > "$work/same.json"
produce same -- "$work/same.json" --out "$work/same"
expect 0 "source = target" -- "$work/same" --mdp "$work/same.json"

# A pair file that starts with a UTF-8 byte-order mark: both read it (the hash covers the mark);
# a partial mark is refused by both (the checker's refusal needs a certificate naming that file).
{ printf '\xef\xbb\xbf'; cat "$hand"; } > "$work/bom.json"
produce bom -- "$work/bom.json" --out "$work/bom"
expect 0 "a pair with a byte-order mark" -- "$work/bom" --mdp "$work/bom.json"
{ printf '\xef\xbb'; cat "$hand"; } > "$work/partial-bom.json"
"$certify" "$work/partial-bom.json" --out "$work/partial-bom" -q > /dev/null 2>&1
if (($? == 2)) && [[ ! -e $work/partial-bom ]]; then echo "ok: ttql-certify refuses a partial byte-order mark"; else echo "FAIL: ttql-certify accepts a partial byte-order mark"; status=1; fi
sha=$(sha256sum "$work/partial-bom.json" | cut -d' ' -f1)
sed "s/$(sha256sum "$work/bom.json" | cut -d' ' -f1)/$sha/" "$work/bom/qstar-source.json" > "$work/qstar-source.json"
expect 2 "a partial byte-order mark" -- "$work/qstar-source.json" --mdp "$work/partial-bom.json"
out=$("$check" "$work/qstar-source.json" --mdp "$work/partial-bom.json" 2>&1)
if grep -q 'MALFORMED at (MDP file): invalid byte-order mark' <<< "$out"; then echo "ok: its message"; else echo "FAIL: the partial mark's message"; status=1; fi

# --force beside files that are no certificate: the pair itself, another pair, a JSON file of
# the user's and a text file. The checker skips them (docs/certificate-spec.md, "Files").
mkdir "$work/beside"
cp "$hand" "$src/examples/small10x5.json" "$work/beside/"
echo '{"note": "not a certificate"}' > "$work/beside/notes.json"
echo "notes" > "$work/beside/README.txt"
(cd "$work/beside" && produce force -- hand-pair.json --out . --force &&
  expect 0 "--force beside the pair and other files" -- . --mdp hand-pair.json; exit $status) || status=1
expect 0 "--force beside the pair, its copy given as --mdp" -- "$work/beside" --mdp "$hand"

# ttql-certify rates: constant c on both sides of 1/2 and 1, a beta sequence, the lemma.
printf '{"gamma": "9/10", "beta": ["1", "1/2", "0", "1", "2", "1/3"]}\n' > "$work/beta.json"
produce rates -- rates --gamma-beta 0,1/2,3/2 --n 1..12,1000,30000 --lemma2 1:1,2:10,5:400,3:200000 --out "$work/rates"
expect 0 "rates" -- "$work/rates"
produce beta-file -- rates --beta-file "$work/beta.json" --n 1..7 --out "$work/beta-file"
expect 0 "rates --beta-file" -- "$work/beta-file"
# Two rates certificates of one c whose rows lie below the first one's largest n: each
# certificate sweeps once, its rows ascending (a checker once swept afresh for every such
# row: 10^9 steps here). A generous CPU bound catches that.
produce shared-a -- rates --gamma-beta 3/2 --n 1..999,1000000 --out "$work/shared-a"
produce shared-b -- rates --gamma-beta 3/2 --n 900001..901000 --out "$work/shared-b"
printf '#!/bin/sh\nulimit -t 60\nexec "%s" "$@"\n' "$check" > "$work/bounded-check"
chmod +x "$work/bounded-check"
check=$work/bounded-check expect 0 "one c, rows below another certificate's (60 s of CPU at most)" -- \
  "$work/shared-a/thm3-final-c3_2.json" "$work/shared-b/thm3-middle-c3_2.json"

# ttql-certify audit: every rule and step size, re-simulated.
produce audit -- audit "$hand" --runs 25 --n 1,2,3,10,40 --rule ttql-safe --step-size algorithm1 --q0 qstar --out "$work/audit"
expect 0 "audit --rerun" -- "$work/audit" --mdp "$hand" --rerun
expect 3 "audit without --rerun (unchecked, not verified)" -- "$work/audit" --mdp "$hand"
produce audit-q -- audit "$hand" --runs 25 --n 1,5,50 --rule q-learning --step-size constant --seed 3 --out "$work/audit-q"
expect 0 "audit q-learning --rerun" -- "$work/audit-q" --mdp "$hand" --rerun
# Rules and a step size the checker's re-simulation does not repeat: unchecked, never rejected
# (the certificate is the producer's honest output) and never verified.
produce audit-oracle -- audit "$hand" --runs 10 --n 1,5 --rule oracle-safe --out "$work/audit-oracle"
expect 3 "audit oracle-safe --rerun (not re-simulated)" -- "$work/audit-oracle" --mdp "$hand" --rerun
produce audit-sampled -- audit "$hand" --runs 10 --n 1,5 --rule sampled-mnbe-safe --out "$work/audit-sampled"
expect 3 "audit sampled-mnbe-safe --rerun (not re-simulated)" -- "$work/audit-sampled" --mdp "$hand" --rerun
produce audit-rescaled -- audit "$hand" --runs 10 --n 1,5 --rule q-learning --step-size rescaled-linear --out "$work/audit-rescaled"
expect 3 "audit rescaled-linear --rerun (not re-simulated)" -- "$work/audit-rescaled" --mdp "$hand" --rerun
exit $status
