#!/usr/bin/env bash
# ttql-certify campaign on the demo spec (docs/campaign.md): the same bytes for any number of
# workers, for shards merged, after a resume and after a kill; a resumed run does only what is
# missing; the pair files are ttql-gen-pair's; the summary's tightness is what Python's exact
# fractions re-derive from the certificates; and the checker verifies the whole campaign.
# Usage: campaign.sh TTQL_CERTIFY TTQL_GEN_PAIR TTQL_CHECK SOURCE_DIR
set -uo pipefail
tool=$(realpath "$1") gen=$(realpath "$2") check=$(realpath "$3") src=$(realpath "$4")
work=$(mktemp -d "${TMPDIR:-/tmp}/ttql-campaign-sh-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
status=0
fail() { echo "FAIL: $*"; status=1; }
cat > demo.json <<'JSON'
{"format": "ttql-campaign/1", "name": "demo", "generate": {"states": [5, 8], "actions": [2], "differ": ["r", "P"], "distance": ["0.05"], "seed": "1..3"}, "options": ["--no-rates"]}
JSON

"$tool" campaign demo.json --out one --jobs 1 2> one.err || fail "jobs 1: exit $?"
"$tool" campaign demo.json --out two --jobs 2 2> two.err || fail "jobs 2: exit $?"
[[ -f one/campaign-summary.json && -f one/campaign.json ]] || fail "no summary or campaign.json"
[[ $(ls one/tasks | wc -l) == 12 && $(ls one/pairs | wc -l) == 12 ]] || fail "not 12 tasks and 12 pairs"
diff -r one two > /dev/null || fail "jobs 1 and jobs 2 differ"

# Each task directory is exactly what the main job writes for its pair and the spec's options.
"$tool" one/pairs/n8-a2-g0.9-P-d0.05-s2.json --out single --no-rates -q > /dev/null || fail "single run"
diff -r single one/tasks/n8-a2-g0.9-P-d0.05-s2 > /dev/null || fail "a task directory is not the main job's"
# Each pair file is ttql-gen-pair's for the task's settings, the id as its name.
"$gen" --states 8 --actions 2 --gamma 0.9 --differ P --distance 0.05 --seed 2 --name n8-a2-g0.9-P-d0.05-s2 --out gen.json
cmp -s gen.json one/pairs/n8-a2-g0.9-P-d0.05-s2.json || fail "a pair file is not ttql-gen-pair's"

# Resume: a complete campaign reruns nothing and changes no byte.
before=$(cd one && find . -type f -exec sha256sum {} + | sort)
"$tool" campaign demo.json --out one 2> again.err || fail "rerun: exit $?"
grep -q "12 done already, 0 to run" again.err || fail "the rerun ran tasks: $(cat again.err)"
[[ $(cd one && find . -type f -exec sha256sum {} + | sort) == "$before" ]] || fail "the rerun changed files"
# A task whose file was edited is not done: only it runs again, and the bytes come back.
echo ' ' >> one/tasks/n5-a2-g0.9-r-d0.05-s2/delta.json
"$tool" campaign demo.json --out one 2> edit.err || true
grep -q "11 done already, 1 to run" edit.err || fail "an edited task was not redone alone: $(cat edit.err)"
diff -r one two > /dev/null || fail "after redoing an edited task the bytes differ"

# What a run killed while writing leaves (a half-written campaign.json or pair file beside the
# real one) is the campaign's: the next run accepts the directory and removes it.
echo '{"half' > one/.tmp-campaign.json-99999
echo '{"half' > one/pairs/.tmp-n5-a2-g0.9-r-d0.05-s1.json-99999
"$tool" campaign demo.json --out one -q > /dev/null || fail "a killed run's temporary files were refused"
diff -r one two > /dev/null || fail "a killed run's temporary files were not removed"
# Two runs into one directory at once serialize on its lock: the same bytes.
"$tool" campaign demo.json --out both -q > /dev/null &
"$tool" campaign demo.json --out both -q > /dev/null || fail "the second of two concurrent runs: exit $?"
wait $! || fail "the first of two concurrent runs failed"
diff -r one both > /dev/null || fail "two concurrent runs into one directory differ from one run"

# Shards 0/3, 1/3, 2/3, each in its own directory, merged: the same bytes.
for i in 0 1 2; do
  "$tool" campaign demo.json --out "shard$i" --shard "$i/3" 2> "shard$i.err" || fail "shard $i: exit $?"
  [[ ! -e shard$i/campaign-summary.json ]] || fail "shard $i wrote a summary of an incomplete campaign"
  [[ $(ls "shard$i/tasks" | wc -l) == 4 ]] || fail "shard $i does not have 4 tasks"
done
"$tool" campaign merge merged shard0 shard1 shard2 2> merge.err || fail "merge: exit $?"
diff -r one merged > /dev/null || fail "the merged shards differ from one run"
# Shards into one directory one after the other: the same bytes too.
for i in 1 0; do "$tool" campaign demo.json --out seq --shard "$i/2" -q || fail "sequential shard $i"; done
diff -r one seq > /dev/null || fail "two shards run into one directory differ from one run"

# Kill: a run killed mid-way (its task process too) leaves its finished tasks; the rerun does
# only the rest and ends with the same bytes.
setsid "$tool" campaign demo.json --out killed --jobs 1 2> killed.err &
pid=$!
for _ in $(seq 1 300); do grep -q '\[4/12\]' killed.err && break; sleep 0.02; done
kill -KILL -- -"$pid" 2> /dev/null
wait "$pid" 2> /dev/null
[[ ! -e killed/campaign-summary.json ]] || echo "note: the run finished before it was killed"
"$tool" campaign demo.json --out killed 2> resumed.err || fail "resume after kill: exit $?"
done_before=$(sed -n 's/.* \([0-9]*\) done already.*/\1/p' resumed.err)
((done_before >= 4)) || fail "the resumed run redid finished tasks: $(cat resumed.err)"
diff -r one killed > /dev/null || fail "after kill and resume the bytes differ"

# A rerun with another spec into the directory is refused; nothing changes.
sed 's/"1..3"/"1..4"/' demo.json > other.json
"$tool" campaign other.json --out one 2> other.err
[[ $? == 2 ]] && grep -q "is of another spec" other.err || fail "another spec was not refused: $(cat other.err)"
[[ $(cd one && find . -type f | wc -l) == $(cd two && find . -type f | wc -l) ]] || fail "the refused run wrote files"

# Options the main job refuses only when it runs (a --vi-width that is no rational): found on a
# one-state probe before anything is written.
echo '{"format": "ttql-campaign/1", "name": "bad", "generate": {"states": [3], "actions": [2]}, "options": ["--vi-width", "abc"]}' > bad.json
"$tool" campaign bad.json --out bad 2> bad.err
[[ $? == 2 ]] && grep -q "bad.json: at /options: the main job refuses them: ttql-certify: --vi-width must be a positive exact rational" bad.err ||
  fail "a refused option was not named: $(cat bad.err)"
[[ ! -e bad ]] || fail "a refused option left a directory"

# The summary's tightness, re-derived with exact fractions from the task certificates.
python3 - one <<'PY' || fail "the summary's tightness is not what the certificates give"
import json, sys
from fractions import Fraction
d = sys.argv[1]
c = json.load(open(f"{d}/campaign.json")); s = json.load(open(f"{d}/campaign-summary.json"))
cells = {}
for t in c["tasks"]:
    delta = json.load(open(f"{d}/tasks/{t['id']}/delta.json"))["lhs"]
    rhs = [json.load(open(f"{d}/tasks/{t['id']}/prop1.chain-{o}-induced.json"))["rhs"] for o in
           ["r-P-gamma", "r-gamma-P", "P-r-gamma", "P-gamma-r", "gamma-r-P", "gamma-P-r"]]
    hi = Fraction(delta["hi"]) / min(Fraction(r["lo"]) for r in rhs)
    cells.setdefault(t["cell"], []).append((hi, t["index"], t["id"]))
assert [x["cell"] for x in s["cells"]] == list(cells), "cells"
for cell in s["cells"]:
    ts = sorted(cells[cell["cell"]])
    got = cell["prop1_tightness"]
    for key, want in (("min", ts[0]), ("median", ts[(len(ts) - 1) // 2]), ("max", ts[-1])):
        assert got[key]["task"] == want[2] and Fraction(got[key]["hi"]) == want[0], (cell["cell"], key)
    assert cell["pairs"]["holds"] == 3 and cell["results"]["prop1"]["holds"] == 96, cell["cell"]
alltasks = sorted(x for v in cells.values() for x in v)
assert s["extremes"]["tightest"]["task"] == alltasks[-1][2] and s["extremes"]["loosest"]["task"] == alltasks[0][2]
PY

# Listed pairs: one state, so each chain is an equality and the tightness is exactly 1.
cp "$src/examples/omega-counterexample.json" "$src/examples/hand-pair.json" .
echo '{"format": "ttql-campaign/1", "name": "listed", "pairs": ["omega-counterexample.json"], "options": ["--no-rates"]}' > listed.json
"$tool" campaign listed.json --out listed -q > /dev/null || fail "listed: exit $?"
python3 -c "
import json; s = json.load(open('listed/campaign-summary.json'))
t = s['cells'][0]['prop1_tightness']['max']
assert t['task'] == 'omega-counterexample' and t['lo'] == '1' and t['hi'] == '1', t
assert s['extremes']['violated'] == ['omega-counterexample'], s['extremes']
" || fail "the omega pair's tightness is not 1 or its violation is not listed"
cmp -s listed/pairs/omega-counterexample.json omega-counterexample.json || fail "a listed pair was not copied as it is"

# The checker verifies the campaign as a whole, with one and with two threads...
"$check" campaign one > check.out || fail "ttql-check campaign: exit $? $(cat check.out)"
grep -q "one: campaign verified (12 tasks, 4 cells)" check.out || fail "no verified line: $(cat check.out)"
"$check" campaign one --jobs 1 > /dev/null || fail "ttql-check campaign --jobs 1: exit $?"
"$check" campaign listed > /dev/null || fail "ttql-check campaign on listed pairs: exit $?"
# ...and rejects (exit 4, the place named) a task removed, duplicated or edited, and an edited summary or listing.
t=n5-a2-g0.9-P-d0.05-s2
reject_case() {  # NAME EXPECTED-TEXT: after the edit made in directory x
  "$check" campaign x > reject.out
  local rc=$?
  [[ $rc == 4 ]] && grep -qF "$2" reject.out || fail "$1: not rejected as expected (exit $rc): $(cat reject.out)"
}
fresh() { rm -rf x && cp -r one x; }
fresh; rm -r "x/tasks/$t" "x/pairs/$t.json"; reject_case "a task removed" "REJECTED at /pairs: lacks $t.json: a task of the spec is missing"
fresh; rm -r "x/tasks/$t"; reject_case "a task directory removed" "REJECTED at /tasks: lacks $t"
fresh; cp -r "x/tasks/$t" "x/tasks/$t-copy"; reject_case "a task duplicated" "REJECTED at /tasks: holds $t-copy, which is no task"
fresh; python3 - "x/tasks/$t" <<'PY'
import json, sys, hashlib
d = sys.argv[1]; name = "prop1-g1-g1-r1-r1-induced.json"
c = json.load(open(f"{d}/{name}"))
c["rhs"]["lo"] = c["rhs"]["hi"] = c["lhs"]["lo"]  # a tighter, false right-hand side, the manifest updated to match
new = json.dumps(c, indent=1) + "\n"; open(f"{d}/{name}", "w").write(new)
m = json.load(open(f"{d}/ttql-manifest.json")); m["files"][name] = hashlib.sha256(new.encode()).hexdigest()
open(f"{d}/ttql-manifest.json", "w").write(json.dumps(m, indent=1) + "\n")
PY
reject_case "a certificate edited (manifest too)" "REJECTED at /tasks/$t/prop1-g1-g1-r1-r1-induced.json at /rhs: recomputed rhs"
fresh; echo ' ' >> "x/tasks/$t/delta.json"; reject_case "a file edited" "REJECTED at /tasks/$t/delta.json: is not the file its manifest lists"
fresh; cp "x/pairs/n5-a2-g0.9-P-d0.05-s1.json" "x/pairs/$t.json"; reject_case "a pair swapped" "REJECTED at /pairs/$t.json: is not the pair campaign.json names"
fresh; sed -i '0,/"holds": 3/s//"holds": 4/' x/campaign-summary.json; reject_case "the summary edited" "REJECTED at /campaign-summary.json: is not the summary"
fresh; python3 -c "
import json; s = json.load(open('x/campaign-summary.json')); m = s['cells'][0]['prop1_tightness']
m['max'], m['min'] = m['min'], m['max']; open('x/campaign-summary.json', 'w').write(json.dumps(s, indent=1) + '\n')"
reject_case "the summary's extremes swapped" "REJECTED at /campaign-summary.json"
fresh; python3 -c "
import json; c = json.load(open('x/campaign.json')); c['tasks'][4] = c['tasks'][3]; open('x/campaign.json', 'w').write(json.dumps(c, indent=1) + '\n')"
reject_case "a task listed twice" "REJECTED at /tasks/4: is not task 4 of the spec"
fresh; python3 -c "
import json, hashlib; c = json.load(open('x/campaign.json')); c['spec'] = c['spec'].replace('1..3', '1..2')
c['spec_sha256'] = hashlib.sha256(c['spec'].encode()).hexdigest(); open('x/campaign.json', 'w').write(json.dumps(c, indent=1) + '\n')"
reject_case "the spec edited to fewer seeds" "REJECTED at /tasks"

# A pair file that is not the spec's: another seed's pair under the task's name, its task
# re-certified, campaign.json re-hashed and the summary re-merged (every hash consistent):
# rejected, since the checker regenerates each pair with ttql-gen-pair.
fresh; python3 - "x/pairs/n5-a2-g0.9-P-d0.05-s1.json" "x/pairs/$t.json" "$t" <<'PY2'
import json, sys
d = json.load(open(sys.argv[1])); d["name"] = sys.argv[3]; open(sys.argv[2], "w").write(json.dumps(d))
PY2
rm -r "x/tasks/$t" x/campaign-summary.json
"$tool" "x/pairs/$t.json" --out "x/tasks/$t" --no-rates -q > /dev/null
python3 - x "$t" <<'PY2'
import json, sys, hashlib
d, t = sys.argv[1:]; c = json.load(open(f"{d}/campaign.json"))
for e in c["tasks"]:
    if e["id"] == t: e["pair_sha256"] = hashlib.sha256(open(f"{d}/pairs/{t}.json", "rb").read()).hexdigest()
open(f"{d}/campaign.json", "w").write(json.dumps(c, indent=1, ensure_ascii=False) + "\n")
PY2
rm -rf forged; "$tool" campaign merge forged x -q > /dev/null 2>&1 || fail "merge of the forged pair: exit $?"
rm -rf x; mv forged x
reject_case "a pair that is not the generated one (all hashes fixed)" "REJECTED at /pairs/$t.json: is not the pair ttql-gen-pair generates"
# Without ttql-gen-pair (neither beside the checker nor on PATH) a generated campaign is unchecked.
mkdir -p lone/bin && cp "$check" lone/bin/ttql-check
PATH=/usr/bin:/bin lone/bin/ttql-check campaign one > lone.out; rc=$?
[[ $rc == 3 ]] && grep -qF "UNCHECKED at /: needs --gen-pair PATH" lone.out || fail "no ttql-gen-pair: not unchecked (exit $rc): $(cat lone.out)"
PATH=/usr/bin:/bin lone/bin/ttql-check campaign one --gen-pair "$gen" > /dev/null || fail "--gen-pair PATH: exit $?"
# A listed campaign's output names each pair file's SHA-256.
"$check" campaign listed > listed.out
grep -qF "pair $(sha256sum < omega-counterexample.json | cut -d' ' -f1)  pairs/omega-counterexample.json" listed.out || fail "no pair hash: $(cat listed.out)"
# A FIFO in place of a task's manifest or of campaign.json is rejected at once, the place named.
fresh; rm "x/tasks/$t/ttql-manifest.json"; mkfifo "x/tasks/$t/ttql-manifest.json"
timeout 20 "$check" campaign x > reject.out; rc=$?
[[ $rc == 4 ]] && grep -qF "REJECTED at /tasks/$t/ttql-manifest.json: is not a plain file" reject.out || fail "FIFO manifest (exit $rc): $(cat reject.out)"
fresh; rm x/campaign.json; mkfifo x/campaign.json
timeout 20 "$check" campaign x > reject.out; rc=$?
[[ $rc == 4 ]] && grep -qF "REJECTED at /campaign.json: is not a plain file" reject.out || fail "FIFO campaign.json (exit $rc): $(cat reject.out)"
# A cell whose pairs have no tightness (distance 0: M1 = M2, every right-hand side 0) has a null
# prop1_tightness: it verifies.
echo '{"format": "ttql-campaign/1", "name": "zero", "generate": {"states": [2], "actions": [1], "differ": ["r"], "distance": ["0", "0.05"]}, "options": ["--no-rates"]}' > zero.json
"$tool" campaign zero.json --out zero -q > /dev/null || fail "zero: exit $?"
"$check" campaign zero > zero.out || fail "a campaign with a null tightness: exit $? $(cat zero.out)"
# The JSON number -0 is the value 0, so the producer's id says g0: it verifies.
echo '{"format": "ttql-campaign/1", "name": "negz", "generate": {"states": [2], "actions": [1], "gamma": [-0], "differ": ["r"]}, "options": ["--no-rates"]}' > negz.json
"$tool" campaign negz.json --out negz -q > /dev/null || fail "negz: exit $?"
[[ -d negz/tasks/n2-a1-g0-r-d0.05-s1 ]] || fail "the -0 task is not named g0: $(ls negz/tasks)"
"$check" campaign negz > negz.out || fail "a campaign with gamma -0: exit $? $(cat negz.out)"

# The spec's options are tied to the task directories: an edit of them (every hash fixed) is
# rejected, an equal --rates-n grid written otherwise verifies, an option the checker cannot tie
# leaves the campaign unchecked.
opts='"--coq", "--normalize", "--mode", "exact", "--rates-precision", "100"'
echo "{\"format\": \"ttql-campaign/1\", \"name\": \"opt\", \"generate\": {\"states\": [2], \"actions\": [1], \"differ\": [\"r\"]}, \"options\": [$opts]}" > opt.json
"$tool" campaign opt.json --out opt -q > /dev/null || fail "opt: exit $?"
"$check" campaign opt > opt.out || fail "a campaign with options: exit $? $(cat opt.out)"
respec() {  # FROM TO OLD NEW: FROM's campaign with the spec's options OLD replaced by NEW, rehashed
  rm -rf "$2" && cp -r "$1" "$2"
  python3 - "$2" "$3" "$4" <<'PY2'
import json, sys, hashlib
d, old, new = sys.argv[1:]; c = json.load(open(f"{d}/campaign.json"))
assert f'"options": [{old}]' in c["spec"], c["spec"]
c["spec"] = c["spec"].replace(f'"options": [{old}]', f'"options": [{new}]')
c["spec_sha256"] = hashlib.sha256(c["spec"].encode()).hexdigest(); c["options"] = json.loads(f"[{new}]")
open(f"{d}/campaign.json", "w").write(json.dumps(c, indent=1, ensure_ascii=False) + "\n")
s = json.load(open(f"{d}/campaign-summary.json")); s["spec_sha256"] = c["spec_sha256"]
open(f"{d}/campaign-summary.json", "w").write(json.dumps(s, indent=1, ensure_ascii=False) + "\n")
PY2
}
option_case() {  # NAME EXIT EXPECTED-TEXT (directory x)
  "$check" campaign x > reject.out
  local rc=$?
  [[ $rc == "$2" ]] && grep -qF "$3" reject.out || fail "$1: not refused as expected (exit $rc): $(cat reject.out)"
}
respec one x '"--no-rates"' ''; option_case "--no-rates dropped" 4 "says rates were not evaluated, but the spec's options do not say --no-rates"
respec opt x "$opts" '"--no-rates", '"$opts"; option_case "--no-rates added" 4 "has rates results, but the spec's options say --no-rates"
respec opt x "$opts" '"--normalize", "--mode", "exact", "--rates-precision", "100"'; option_case "--coq dropped" 4 "holds Coq scripts, but the spec's options do not say --coq"
respec opt x "$opts" '"--coq", "--mode", "exact", "--rates-precision", "100"'; option_case "--normalize dropped" 4 "/summary.json/input/normalized: is true, but"
respec opt x "$opts" '"--coq", "--normalize", "--mode", "enclose", "--rates-precision", "100"'; option_case "--mode changed" 4 "qstar-source.json at /method: is not the spec's --mode enclose"
respec opt x "$opts" '"--coq", "--normalize", "--mode", "exact", "--rates-precision=101"'; option_case "--rates-precision changed" 4 "at /precision_bits: is not the spec's --rates-precision"
respec opt x "$opts" "$opts"', "--rates-n", "1,5"'; option_case "--rates-n added" 4 "rates_n_evaluated: is not the spec's --rates-n grid"
respec opt x "$opts" "$opts"', "--rates-n", "1..50,51..100,1000,10000,100000,1000000"'
"$check" campaign x > reject.out || fail "the default --rates-n grid written otherwise: exit $? $(cat reject.out)"
respec opt x "$opts" "$opts"', "--precision", "300"'; option_case "an option the checker cannot tie" 3 "UNCHECKED at /: the spec's option --precision is one the checker cannot tie"

# The campaign's page: only of a campaign the checker verifies; the cells, the histogram, the
# links to the extreme pairs (which exist).
"$tool" campaign report one --out page.html > /dev/null 2> page.err || fail "campaign report: exit $?: $(cat page.err)"
[[ $(grep -c '<tr><td>states=' page.html) == 4 ]] || fail "the page has not one row per cell"
grep -q '<svg' page.html || fail "the page has no histogram"
tightest=$(python3 -c "import json; print(json.load(open('one/campaign-summary.json'))['extremes']['tightest']['task'])")
grep -q "tightest: .*href=\"one/tasks/$tightest/summary.json\"" page.html || fail "the page does not link the tightest pair"
[[ -f one/tasks/$tightest/summary.json ]] || fail "the tightest pair's link leads nowhere"
fresh; sed -i '0,/"holds": 3/s//"holds": 4/' x/campaign-summary.json
"$tool" campaign report x --out refused.html > /dev/null 2> refused.err
[[ $? == 2 && ! -e refused.html ]] && grep -q "is not a verified campaign" refused.err || fail "a page of an unverified campaign: $(cat refused.err)"

exit $status
