#!/usr/bin/env python3
"""Writes the must-reject corpus: one forgery per rule of docs/certificate-spec.md, each a
valid base directory with exactly one rule broken, and the bases it needs. The outputs are
committed; this script documents how each was made. Run from the repository root, after a
build: python3 tests/reject/make_corpus.py [build/ttql-certify].

An entry either replaces one file of its base (tests/reject/<id>.json) or, for forgeries of a
whole directory, is an overlay tests/reject/<id>/ (files copied over the base, and a .delete
file listing the files removed). tests/run_reject_corpus.sh applies and checks each."""
import copy, json, os, shutil, subprocess, sys, tempfile
sys.set_int_max_str_digits(0)
from fractions import Fraction

PRODUCER = sys.argv[1] if len(sys.argv) > 1 else "build/ttql-certify"
HAND, OMEGA, AUDIT = "certs/hand-pair", "certs/omega-counterexample", "certs/thm1-audit"
ROUNDED, RATES, SMALL_AUDIT = "tests/reject/base-rounded", "tests/reject/base-rates", "tests/reject/base-audit"
COIN = "tests/reject/coin-flip-4x2.json"
COIN_ARGS = "--mdp {src}/" + COIN + " --rerun"
OMEGA_ARGS = "--mdp {src}/examples/omega-counterexample.json"
ROUNDED_ARGS = "--mdp {src}/examples/small10x5.json"


def run(*args):
    subprocess.run([PRODUCER, *args, "-q"], check=False, stdout=subprocess.DEVNULL)


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def make_bases():
    """The bases that are not committed certs/ directories, rebuilt by the producer."""
    with tempfile.TemporaryDirectory() as t:
        # small10x5: its rounded witnesses decide every instance, so no Q* is certified again
        # exactly (the hand pair has ties, which the producer now decides with exact witnesses).
        run("examples/small10x5.json", "--witness", "rounded", "--no-rates", "--out", f"{t}/rounded")
        # base-rates was made by `rates --gamma-beta 1/2,9/10 --n 1..5,100 --lemma2 1:1,2:10,3:250
        # --beta-file B` (B: gamma 9/10, beta 0,1/2,1,1/3,2/3,1,1/10,1/2), which cut the sequence's
        # series at its reach, n <= 5; since `rates` refuses an --n beyond that reach, no one
        # command makes it, so the committed base is kept.
        run("audit", COIN, "--runs", "40", "--n", "1,2,5,10,100", "--rule", "ttql", "--out", f"{t}/audit")
        for src, dst in [(f"{t}/rounded", ROUNDED), (f"{t}/audit", SMALL_AUDIT)]:
            fresh(dst)
            for name in os.listdir(src):
                if name.endswith(".json"):
                    shutil.copy(f"{src}/{name}", dst)


def coin_flip_pair():
    """A 4x2 coin-flip MDP (states 0 and 1 absorb with rewards 0 and 1; the others pay 1/2
    and move to 0 or 1), on which Theorem 1 fails for TTQL with an exact source."""
    def mdp():
        return {"gamma": "9/10", "reward": [[0, 0], [1, 1], ["1/2", "1/2"], ["1/2", "1/2"]],
                "transition": [[{"0": 1}] * 2, [{"1": 1}] * 2] + [[{"0": "1/2", "1": "1/2"}] * 2] * 2}
    with open(COIN, "w") as f:
        f.write(json.dumps({"format": "ttql-mdp-pair/1", "name": "coin-flip-4x2", "source": mdp(), "target": mdp()}, indent=1) + "\n")


def load(base, name):
    with open(f"{base}/{name}") as f:
        return json.load(f)


def rat(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def dump(doc):
    return json.dumps(doc, indent=1) + "\n"


def with_input(cert, inp, origin):
    """A rates certificate as the pair job writes it: input after tool, params.beta_star."""
    out = {}
    for k, v in cert.items():
        out[k] = v
        if k == "tool":
            out["input"] = inp
    out["params"]["beta_star"] = origin
    return out


def recount(summary):
    """counts and (a pair run) counts_by_scope: the pair's rows, and each n of the decided rates rows."""
    by = {}
    for scope, rows in (("pair", summary["instances"]), ("paper", summary.get("rates", []))):
        by[scope] = {"holds": 0, "violated": 0, "undecided": 0}
        for row in rows:  # "value" rows make no claim
            if row["verdict"] != "value":
                by[scope][row["verdict"]] += row["params"].get("points", 1) if scope == "paper" else 1
    summary["counts"] = {k: by["pair"][k] + by["paper"][k] for k in by["pair"]}
    if "counts_by_scope" in summary:
        summary["counts_by_scope"] = by
    return summary


corpus = []  # (id, base, file replaced or "@", target checked, exit code, message part, text or overlay, args)


def add(cid, base, replaces, code, part, doc=None, text=None, target=None, args=""):
    corpus.append((cid, base, replaces, target or replaces, code, part, text if doc is None else dump(doc), args))


def overlay(cid, base, code, part, files, delete=(), target=".", args=""):
    corpus.append((cid, base, "@", target, code, part, (files, list(delete)), args))


def edit(base, name, f):
    d = load(base, name)
    f(d)
    return d


make_bases()
coin_flip_pair()
delta_text = open(f"{HAND}/delta.json").read()
hand_input = load(HAND, "delta.json")["input"]

# rule 1: well-formed JSON, no duplicate keys, no unknown keys, nothing after the value
add("r01-duplicate-key", HAND, "delta.json", 2, "duplicate key",
    text=delta_text.replace('"theorem": "delta",', '"theorem": "delta",\n "theorem": "delta",', 1))
add("r01-unknown-field", HAND, "delta.json", 4, "unknown field", edit(HAND, "delta.json", lambda d: d.update(note="x")))
add("r01-truncated", HAND, "delta.json", 2, "not valid JSON", text=delta_text[: len(delta_text) // 2])
add("r01-trailing-garbage", HAND, "delta.json", 2, "not valid JSON", text=delta_text + "}\n")
add("r01-nul-and-junk-after-value", HAND, "delta.json", 2, "NUL byte", text=delta_text + "\0junk")
# numbers are lexed by the checker's own JSON-grammar rule (RapidJSON reads the structure)
add("r01-number-not-json-grammar", HAND, "qstar-source.json", 2, "'02' is not a number",
    text=open(f"{HAND}/qstar-source.json").read().replace('"states": 2,', '"states": 02,', 1))
add("r01-nested-too-deep", HAND, "delta.json", 2, "nested deeper", text="[" * 100 + "]" * 100)
add("r01-missing-witness", HAND, "qstar-source.json", 4, "missing field", edit(HAND, "qstar-source.json", lambda d: d.pop("witness")))
add("r01-unknown-theorem", HAND, "delta.json", 4, "unknown theorem", edit(HAND, "delta.json", lambda d: d.update(theorem="prop2")))
# rule 2: format version
add("r02-wrong-version", HAND, "delta.json", 2, "unsupported certificate format", edit(HAND, "delta.json", lambda d: d.update(format="ttql-cert/2")))
# rule 3: the input's hash
add("r03-hash-of-other-input", HAND, "delta.json", 4, "not the SHA-256",
    edit(HAND, "delta.json", lambda d: d["input"].update(sha256=load(OMEGA, "delta.json")["input"]["sha256"])))
# rule 4: canonical rationals, lo <= hi
add("r04-noncanonical-rational", HAND, "prop1-g1-g1-r1-r1-induced.json", 4, "lowest terms",
    edit(HAND, "prop1-g1-g1-r1-r1-induced.json", lambda d: d["rhs"].update(lo="22/20", hi="22/20")))
add("r04-lo-above-hi", HAND, "delta.json", 4, "lo > hi", edit(HAND, "delta.json", lambda d: d["lhs"].update(lo="1")))
# rule 5: the verdict follows from the enclosures
add("r05-swapped-verdict", HAND, "prop1-g1-g1-r1-r1-induced.json", 4, "the enclosures give",
    edit(HAND, "prop1-g1-g1-r1-r1-induced.json", lambda d: d.update(verdict="violated")))
add("r05-delta-rhs-not-lhs", HAND, "delta.json", 4, "rhs = lhs", edit(HAND, "delta.json", lambda d: d["rhs"].update(hi="1")))
# rule 6: the MDP, its shape and the greedy policy
add("r06-policy-not-greedy", HAND, "qstar-source.json", 4, "smallest greedy", edit(HAND, "qstar-source.json", lambda d: d.update(policy=[1, 1])))
add("r06-wrong-gamma", HAND, "qstar-source.json", 4, "gamma", edit(HAND, "qstar-source.json", lambda d: d.update(gamma="1/3")))
add("r06-wrong-same-mdp-as", HAND, "qstar-source.json", 4, "same_mdp_as",
    edit(HAND, "qstar-source.json", lambda d: d.update(same_mdp_as=["P1,r1,g1", "P1,r1,g2"])))
add("r06-wrong-role", HAND, "qstar-source.json", 4, "role", edit(HAND, "qstar-source.json", lambda d: d["params"].update(mdp="target")))
# rule 7: exact witnesses
off = rat(Fraction(2) + Fraction(1, 10**30))
add("r07-qstar-off-by-1e-30", HAND, "qstar-source.json", 4, "Bellman backup",
    edit(HAND, "qstar-source.json", lambda d: d["q"][0][0].update(lo=off, hi=off)))
add("r07-exact-witness-not-a-point", HAND, "qstar-source.json", 4, "lo = hi",
    edit(HAND, "qstar-source.json", lambda d: d["q"][0][1].update(hi="1")))
add("r07-qstar-lhs-not-residual", HAND, "qstar-source.json", 4, "[0, residual_bound]",
    edit(HAND, "qstar-source.json", lambda d: (d["lhs"].update(hi="1/2"), d["rhs"].update(lo="1/2", hi="1/2"))))


# rule 8: residual witnesses
def shrink_bound(d):
    eps = Fraction(d["witness"]["residual_bound"])
    gamma = Fraction(d["gamma"])
    num, den = eps.numerator, eps.denominator
    unit = Fraction(1, den) if len(str(num)) <= 3 else Fraction(10 ** (len(str(num)) - 3), den)
    eps2 = eps - unit  # one unit in the last of its 3 significant digits
    r2 = eps2 / (1 - gamma)
    for row in d["q"]:
        for e in row:
            c = (Fraction(e["lo"]) + Fraction(e["hi"])) / 2
            e.update(lo=rat(c - r2), hi=rat(c + r2))
    d["witness"].update(residual_bound=rat(eps2), radius=rat(r2))
    d["lhs"]["hi"] = rat(eps2)
    d["rhs"].update(lo=rat(eps2), hi=rat(eps2))


add("r08-residual-bound-one-unit-too-small", ROUNDED, "qstar-source.json", 4, "above the bound", edit(ROUNDED, "qstar-source.json", shrink_bound), args=ROUNDED_ARGS)
add("r08-radius-inconsistent", ROUNDED, "qstar-source.json", 4, "radius must be",
    edit(ROUNDED, "qstar-source.json", lambda d: d["witness"].update(radius=rat(2 * Fraction(d["witness"]["radius"])))), args=ROUNDED_ARGS)
add("r08-width-not-two-radii", ROUNDED, "qstar-source.json", 4, "width is not",
    edit(ROUNDED, "qstar-source.json", lambda d: d["q"][1][1].update(hi=rat(Fraction(d["q"][1][1]["hi"]) + Fraction(1, 10**40)))), args=ROUNDED_ARGS)
# rule 9: distances from the named Q* certificates
add("r09-delta-lhs-wrong", HAND, "delta.json", 4, "recomputed enclosure",
    edit(HAND, "delta.json", lambda d: (d["lhs"].update(hi="15/38"), d["rhs"].update(hi="15/38"))))
add("r09-argmax-wrong", HAND, "delta.json", 4, "expected [1, 1]", edit(HAND, "delta.json", lambda d: d.update(argmax=[1, 0])))
add("r09-same-mdp-wrong", HAND, "prop1.step-r-P1-r1-g1.json", 4, "/same_mdp", edit(HAND, "prop1.step-r-P1-r1-g1.json", lambda d: d.update(same_mdp=True)))
add("r09-depends-on-wrong-certificate", HAND, "delta.json", 4, "source's and the target's",
    edit(HAND, "delta.json", lambda d: d["lhs_from"].update(source="qstar-P1-r2-g1.json")))
# rule 10: Proposition 1 terms and chains, recomputed
add("r10-prop1-term-wrong", HAND, "prop1-g1-g1-r1-r1-induced.json", 4, "recomputed value",
    edit(HAND, "prop1-g1-g1-r1-r1-induced.json", lambda d: d["terms"].update(gamma_term="1/3")))
add("r10-prop1-lhs-not-delta", HAND, "prop1-g1-g1-r1-r1-induced.json", 4, "differs from delta.json",
    edit(HAND, "prop1-g1-g1-r1-r1-induced.json", lambda d: d["lhs"].update(lo="1/3", hi="1/3")))
add("r10-chain-step-bound-wrong", HAND, "prop1.chain-r-P-gamma-induced.json", 4, "recomputed value",
    edit(HAND, "prop1.chain-r-P-gamma-induced.json", lambda d: d["steps"][1].update(bound="2/5")))
add("r10-chain-order-steps-mismatch", HAND, "prop1.chain-r-P-gamma-induced.json", 4, "expected the",
    edit(HAND, "prop1.chain-r-P-gamma-induced.json", lambda d: d["params"].update(order="P,r,gamma")))
# rule 11: one-component steps
add("r11-step-not-adjacent", HAND, "prop1.step-r-P1-r1-g1.json", 4, "differ in r only",
    edit(HAND, "prop1.step-r-P1-r1-g1.json", lambda d: d["params"].update(to="P2,r2,g1")))
add("r11-step-bound-wrong", HAND, "prop1.step-r-P1-r1-g1.json", 4, "recomputed rhs",
    edit(HAND, "prop1.step-r-P1-r1-g1.json", lambda d: d["rhs"].update(lo="1/4", hi="1/4")))

# rule 12: the summary binds every certificate, and a pair's directory holds exactly its instances
add("r12-summary-row-differs", HAND, "summary.json", 4, "differs from", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["instances"][5].update(verdict="violated")))
add("r12-summary-missing-file", HAND, "summary.json", 4, "does not list exactly", target=".",
    doc=edit(HAND, "summary.json", lambda d: (d["instances"].pop(), recount(d))))
add("r12-summary-lists-a-file-twice", HAND, "summary.json", 4, "twice", target=".",
    doc=edit(HAND, "summary.json", lambda d: (d["instances"].append(d["instances"][3]), recount(d))))
add("r12-summary-names-an-absent-file", HAND, "summary.json", 4, "names no certificate", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["instances"][3].update(file="prop1-g1-g1-r1-r1-spectral.json")))
add("r12-dependency-of-another-input", HAND, "delta.json", 4, "is about another input", target=".",
    doc=edit(HAND, "delta.json", lambda d: d["input"].update(normalized=True)))
add("r12-summary-of-another-input", HAND, "summary.json", 4, "is not about this input", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["input"].update(normalized=True)))
add("r12-misnamed-certificate", HAND, "prop1-g1-g1-r1-r1-entrywise.json", 4, "misnamed",
    doc=load(HAND, "prop1-g1-g1-r1-r1-induced.json"))
omega_summary = load(OMEGA, "summary.json")
violated = [r["file"] for r in omega_summary["instances"] if r["verdict"] == "violated"]
holding = next(r for r in omega_summary["instances"] if r["theorem"] == "prop1" and r["verdict"] == "holds")
overlay("r12-violated-prop1-deleted", OMEGA, 4, "not the complete set of the pair's instances: missing",
        {"summary.json": dump(recount(edit(OMEGA, "summary.json", lambda d: d.update(
            instances=[r for r in d["instances"] if r["file"] not in violated]))))}, delete=violated, args=OMEGA_ARGS)
overlay("r12-holding-prop1-over-violated-names", OMEGA, 4, "misnamed",
        dict({f: dump(load(OMEGA, holding["file"])) for f in violated},
             **{"summary.json": dump(recount(edit(OMEGA, "summary.json", lambda d: d.update(instances=[
                 dict(holding, file=r["file"]) if r["file"] in violated else r for r in d["instances"]]))))}), args=OMEGA_ARGS)
kept = ["qstar-source.json", "qstar-target.json", "delta.json", holding["file"]]
overlay("r12-only-qstar-delta-and-one-prop1", OMEGA, 4, "not the complete set of the pair's instances: missing",
        {"summary.json": dump(recount(edit(OMEGA, "summary.json", lambda d: d.update(
            instances=[r for r in d["instances"] if r["file"] in kept], rates=[]))))},
        delete=[f for f in os.listdir(OMEGA) if f.endswith(".json") and f != "summary.json" and f not in kept], args=OMEGA_ARGS)
overlay("r12-extra-copy-of-a-certificate", HAND, 4, "misnamed",
        {"delta-copy.json": delta_text,
         "summary.json": dump(recount(edit(HAND, "summary.json", lambda d: d["instances"].append(
             dict(next(r for r in d["instances"] if r["file"] == "delta.json"), file="delta-copy.json")))))})

# Files beside a run that no manifest lists (ttql-certify --force): only one shown to be no
# certificate is skipped (docs/certificate-spec.md, "Files"); the pair beside them is.
hand_pair_text = open("examples/hand-pair.json").read()
overlay("r12-unlisted-copy-of-a-certificate", HAND, 4, "not listed: notes.json",
        {"hand-pair.json": hand_pair_text, "notes.json": delta_text})
overlay("r12-unlisted-certificate-escaped-format", HAND, 4, "not listed: proof.json",
        {"proof.json": delta_text.replace('"ttql-cert/1"', '"\\u0074tql-cert/1"', 1)})
overlay("r12-unlisted-theorem-without-format", HAND, 2, "unsupported certificate format",
        {"x.json": json.dumps({"theorem": "delta", "lhs": {"lo": "0", "hi": "0"}}) + "\n"})
overlay("r12-unlisted-file-not-json", HAND, 2, "not valid JSON", {"notes.json": delta_text[:100]})
overlay("r12-unlisted-file-named-like-a-certificate", HAND, 2, "unsupported certificate format",
        {"qstar-extra.json": json.dumps({"note": "mine"}) + "\n"})

# rule 13: rates certificates (thm1-3, corollary, lemma2): each side must contain the checker's value
R = "thm2-printed-c3_5.json"
add("r13-rates-verdict-wrong", HAND, R, 4, "the enclosures give", edit(HAND, R, lambda d: d["rows"][0].update(verdict="violated")))
add("r13-rates-exact-lhs-wrong", HAND, "thm3-middle-c3_5.json", 4, "does not contain the exact value",
    edit(HAND, "thm3-middle-c3_5.json", lambda d: d["rows"][1]["lhs"].update(lo="3/5", hi="3/5")))
add("r13-rates-rhs-wrong", HAND, R, 4, "does not contain the checker's enclosure",
    edit(HAND, R, lambda d: d["rows"][8]["rhs"].update(lo=d["rows"][8]["rhs"]["hi"])))
add("r13-rates-outside-domain-wrong", HAND, "thm2-intermediate-c3_5.json", 4, "defined at this n",
    edit(HAND, "thm2-intermediate-c3_5.json", lambda d: d.update(outside_domain=[1, 2])))
# the endpoint bound: a valid but wider enclosure whose lower end has a 1200-bit denominator
add("r13-rates-endpoint-beyond-bound", HAND, R, 4, "not below 2^1104",
    edit(HAND, R, lambda d: d["rows"][8]["lhs"].update(lo=rat(Fraction(d["rows"][8]["lhs"]["lo"]) - Fraction(1, 2**1200)))))
# a row scale the sides were not divided by
add("r13-rates-scale-wrong", HAND, R, 4, "does not contain the checker's enclosure", edit(HAND, R, lambda d: d["rows"][8].update(scale=1)))


# ... range rows (n_from..n_to): every n re-derived; the rows and outside_domain cover params.n
M = "thm3-middle-c3_5.json"  # rows n = 1, ..., 8, then 9..100, then 1000, 10000, ...
def range_row(d):
    return next(r for r in d["rows"] if r.get("n_from") == 9)
add("r13-range-end-moved", HAND, M, 4, "not exactly this grid", edit(HAND, M, lambda d: range_row(d).update(n_to=99)))
add("r13-range-end-moved-past-next-row", HAND, M, 4, "ascending and disjoint", edit(HAND, M, lambda d: range_row(d).update(n_to=1000)))
add("r13-range-overlaps-previous-row", HAND, M, 4, "ascending and disjoint", edit(HAND, M, lambda d: range_row(d).update(n_from=8)))
add("r13-range-of-one-n", HAND, M, 4, "n_from < n_to", edit(HAND, M, lambda d: range_row(d).update(n_from=100)))
add("r13-range-with-n-too", HAND, M, 4, "n, or n_from and n_to", edit(HAND, M, lambda d: range_row(d).update(n=9)))
add("r13-range-hull-misses-an-n", HAND, M, 4, "does not contain the checker's enclosure",
    edit(HAND, M, lambda d: range_row(d)["lhs"].update(hi=rat((Fraction(range_row(d)["lhs"]["lo"]) + Fraction(range_row(d)["lhs"]["hi"])) / 2))))
add("r13-range-grid-not-covered", HAND, M, 4, "not exactly this grid", edit(HAND, M, lambda d: d["params"].update(n="1..100,1000,10000,100000,1000001")))


def violated_inside_a_range(d):  # n = 1, 2 (violated) folded into a "holds" range whose hull holds them (n <= 8: rows of their own)
    d["rows"] = [r for r in d["rows"] if "n_from" in r or r["n"] > 8]
    d["rows"][0].update(n_from=1, lhs={"lo": "0", "hi": "2"}, rhs={"lo": "0", "hi": "2"})


add("r13-range-verdict-change-inside", HAND, M, 4, "a row of its own for each n <= 8", edit(HAND, M, violated_inside_a_range))
add("r13-range-holds-relabelled-violated", HAND, M, 4, "at n = 9 the checker's enclosures give 'holds'",
    edit(HAND, M, lambda d: range_row(d).update(verdict="violated")))


def widened_undecided(d):  # n = 1, 2 (violated): rhs widened to [0, 1], "undecided" (true, but weaker)
    for r in d["rows"][:2]:
        r.update(rhs={"lo": "0", "hi": "1"}, verdict="undecided")


add("r13-rates-widened-called-undecided", HAND, M, 4, "weaker than the checker's: at n = 1 its enclosures give 'violated'",
    edit(HAND, M, widened_undecided))


def half_n1_outside(d):  # (n-2)^(2c) = (n-2)^1 at c = 1/2 is an integer power, defined at n = 1
    d["rows"] = [r for r in d["rows"] if r.get("n") != 1]
    d["outside_domain"] = [1]


# a truly scaled row (c = 5*10^7: alpha_1000 is about 2^(4.8*10^8)) whose scale is one off
with tempfile.TemporaryDirectory() as t:
    run("rates", "--gamma-beta", "50000000", "--n", "1000,2000", "--out", f"{t}/big")
    add("r13-rates-scaled-row-scale-off-by-one", RATES, "thm3-middle-c50000000.json", 4, "does not contain the checker's enclosure",
        edit(f"{t}/big", "thm3-middle-c50000000.json", lambda d: d["rows"][0].update(scale=d["rows"][0]["scale"] + 1)))
# n = 10^18 (closed forms with Euler-Maclaurin tails) and 1..40000 (blocks of consecutive n)
def moved_above_itself(r):  # the enclosure slid up by twice its width: it misses the value
    lo, hi = Fraction(r["lo"]), Fraction(r["hi"])
    r.update(lo=rat(lo + 2 * (hi - lo)), hi=rat(hi + 2 * (hi - lo)))


def last_n_left_out(d, alone):  # the range's lower end raised just above n = 40000's own enclosure (`alone`)
    lo, hi = Fraction(alone["lo"]), Fraction(alone["hi"])
    next(r for r in d["rows"] if r.get("n_to") == 40000)["rhs"].update(lo=rat(hi + (hi - lo)))


with tempfile.TemporaryDirectory() as t:
    run("rates", "--gamma-beta", "9/10", "--n", "1..40000,1000000000000000000", "--out", f"{t}/long")
    run("rates", "--gamma-beta", "9/10", "--n", "40000", "--out", f"{t}/alone")
    alone = load(f"{t}/alone", "thm3-final-c9_10.json")["rows"][0]["rhs"]
    add("r13-rates-large-n-row-tampered", RATES, "thm2-intermediate-c9_10.json", 4, "does not contain the checker's enclosure",
        edit(f"{t}/long", "thm2-intermediate-c9_10.json", lambda d: moved_above_itself(d["rows"][-1]["rhs"])))
    add("r13-rates-large-n-lhs-tampered", RATES, "thm3-final-c9_10.json", 4, "does not contain the checker's enclosure",
        edit(f"{t}/long", "thm3-final-c9_10.json", lambda d: moved_above_itself(d["rows"][-1]["lhs"])))
    add("r13-range-block-hull-misses-last-n", RATES, "thm3-final-c9_10.json", 4, "at n = 40000",
        edit(f"{t}/long", "thm3-final-c9_10.json", lambda d: last_n_left_out(d, alone)))
add("r13-rates-integer-power-outside-domain", RATES, "thm2-printed-c1_2.json", 4, "defined at this n",
    edit(RATES, "thm2-printed-c1_2.json", half_n1_outside))
add("r13-rates-summary-run-wrong", HAND, "summary.json", 4, "differs from a row it claims", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["rates"][0].update(verdict="holds")))
# ... binding: a summary run claims exactly rows of its certificate, field for field
add("r13-summary-claims-unevaluated-n", HAND, "summary.json", 4, "not those of consecutive rows", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["rates"].insert(0, dict(copy.deepcopy(d["rates"][1]), params=dict(d["rates"][1]["params"], n="1..1000000", points=1000000)))))
add("r13-summary-violated-run-relabelled-final", HAND, "summary.json", 4, "differs from", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["rates"][0]["params"].update(form="final")))


def drop_violated_rows(d):  # the certificate itself stays valid: its grid loses n = 1, 2
    d["rows"] = [r for r in d["rows"] if r.get("n", r.get("n_from")) > 2]
    d["params"]["n"] = "3..100,1000,10000,100000,1000000"


def widen_first_run(d):  # "1,2 violated" and "3..100,1000,... holds" become "1..100,1000,... holds"
    d["rates"] = [r for r in d["rates"] if not (r["file"] == "thm3-middle-c3_5.json" and r["params"]["n"] == "1,2")]
    run = next(r for r in d["rates"] if r["file"] == "thm3-middle-c3_5.json")
    run["params"].update(n="1..100,1000,10000,100000,1000000", points=104)
    recount(d)


overlay("r13-rows-dropped-run-widened", HAND, 4, "has no row starting at n = 1",
        {"thm3-middle-c3_5.json": dump(edit(HAND, "thm3-middle-c3_5.json", drop_violated_rows)), "summary.json": dump(edit(HAND, "summary.json", widen_first_run))})
def summary_run(d, n):  # the summary row of thm3-middle-c3_5.json that lists n
    return next(r for r in d["rates"] if r["file"] == "thm3-middle-c3_5.json" and str(n) in str(r["params"]["n"]).split(","))


# ... point lists: every listed n is a row, listed once, in the producer's canonical form
add("r13-summary-lists-unevaluated-n", HAND, "summary.json", 4, "not those of consecutive rows", target=".",
    doc=edit(HAND, "summary.json", lambda d: summary_run(d, 1000)["params"].update(n="3..100,1000,5000,10000,100000,1000000", points=103)))
add("r13-summary-lists-n-twice", HAND, "summary.json", 4, "that another summary row claims", target=".",
    doc=edit(HAND, "summary.json", lambda d: (d["rates"].append(copy.deepcopy(summary_run(d, 1))), recount(d))))
add("r13-summary-lists-n-twice-in-one-row", HAND, "summary.json", 4, "not an ascending list", target=".",
    doc=edit(HAND, "summary.json", lambda d: summary_run(d, 1)["params"].update(n="1,2,2", points=3)))
add("r13-summary-list-not-canonical", HAND, "summary.json", 4, "not in the canonical form", target=".",
    doc=edit(HAND, "summary.json", lambda d: summary_run(d, 1000)["params"].update(n="3..99,100,1000,10000,100000,1000000")))
add("r13-summary-points-wrong", HAND, "summary.json", 4, "not the number of n listed", target=".",
    doc=edit(HAND, "summary.json", lambda d: summary_run(d, 1000)["params"].update(points=104)))
add("r13-summary-scale-wrong", HAND, "summary.json", 4, "not the largest scale", target=".",
    doc=edit(HAND, "summary.json", lambda d: summary_run(d, 1).update(scale=3)))
add("r13-summary-grid-not-evaluated", HAND, "summary.json", 4, "not evaluated on exactly this n grid", target=".",
    doc=edit(HAND, "summary.json", lambda d: d.update(rates_n_evaluated="1..100,1000,10000,100000")))
add("r12-counts-without-rates-rows", HAND, "summary.json", 4, "wrong count", target=".",
    doc=edit(HAND, "summary.json", lambda d: d.update(counts={"holds": sum(r["verdict"] == "holds" for r in d["instances"]), "violated": 0, "undecided": 0})))
# ... counts by scope, and coverage re-derived from the fields it names (issue 26)
add("r12-counts-by-scope-moved", HAND, "summary.json", 4, "at /counts_by_scope/pair/holds: wrong count", target=".",
    doc=edit(HAND, "summary.json", lambda d: (d["counts_by_scope"]["pair"].update(holds=d["counts_by_scope"]["pair"]["holds"] + 1),
                                              d["counts_by_scope"]["paper"].update(holds=d["counts_by_scope"]["paper"]["holds"] - 1))))
add("r12-coverage-drops-a-text", HAND, "summary.json", 4, "at /coverage/not_evaluated/0: must be", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["coverage"].update(not_evaluated=[])))
hand_rates = [f for f in os.listdir(HAND) if f.startswith(("thm", "corollary")) and f.endswith(".json")]
overlay("r12-passed-off-as-no-rates", HAND, 4, "at /coverage/evaluated/1: not a text of this run's coverage",
        {"summary.json": dump(recount(edit(HAND, "summary.json", lambda d: (d.pop("rates_n_evaluated"), d.update(rates=[])))))},
        delete=hand_rates)
# ... skipped: re-derived where the pair determines it
mne = [f for f in os.listdir(HAND) if f.endswith("-c261_2500.json")]
overlay("r12-skipped-hides-a-beta-star", HAND, 4, "is at most 10^15: its rates results are due",
        {"summary.json": dump(recount(edit(HAND, "summary.json", lambda d: d.update(
            rates=[r for r in d["rates"] if r["file"] not in mne],
            skipped=[{"check": "rates results for beta* delta/mne(0)", "reason": "c = gamma * beta* is above 10^15"}]))))},
        delete=mne)
add("r12-reference-dropped-not-skipped", HAND, "qstar-source.json", 4, "has no reference, and the summary does not list", target=".",
    doc=edit(HAND, "qstar-source.json", lambda d: d.pop("reference")))
add("r12-skipped-reference-present", HAND, "summary.json", 4, "has a reference, yet the summary lists", target=".",
    doc=edit(HAND, "summary.json", lambda d: d.update(skipped=[{"check": "value-iteration reference of the target", "reason": "x"}])))
add("r12-skipped-unknown-check", HAND, "summary.json", 4, "is no check of this pair run", target=".",
    doc=edit(HAND, "summary.json", lambda d: d.update(skipped=[{"check": "prop1 of the source", "reason": "x"}])))
add("r13-rows-empty", HAND, "thm2-intermediate-c3_5.json", 4, "at least one row", edit(HAND, "thm2-intermediate-c3_5.json", lambda d: d.update(rows=[])))
add("r13-rows-an-object", HAND, "thm2-intermediate-c3_5.json", 4, "expected an array", edit(HAND, "thm2-intermediate-c3_5.json", lambda d: d.update(rows={})))
add("r13-lemma2-summary-verdict-flipped", RATES, "summary.json", 4, "differs from a row it claims", target=".",
    doc=edit(RATES, "summary.json", lambda d: next(r for r in d["instances"] if r["theorem"] == "lemma2").update(verdict="holds")))
add("r13-lemma2-verdict-flipped", RATES, "lemma2-hypothesis+conclusion.json", 4, "the enclosures give",
    edit(RATES, "lemma2-hypothesis+conclusion.json", lambda d: d["rows"][1].update(verdict="violated")))
# ... beta*, e1, delta and input of a pair's rates certificates, re-derived from the pair
add("r13-rates-beta-star-wrong", HAND, "thm2-printed-c261_2500.json", 4, "is the pair's beta* origin 'delta/mne(0)'",
    edit(HAND, "thm2-printed-c261_2500.json", lambda d: d["params"].update(beta_star="1")))
add("r13-rates-beta-star-relabelled", HAND, R, 4, "is the pair's beta* origin '1'", edit(HAND, R, lambda d: d["params"].update(beta_star="given")))
add("r13-rates-without-input", HAND, "thm3-final-c3_5.json", 4, "present iff", edit(HAND, "thm3-final-c3_5.json", lambda d: d.pop("input")))
with tempfile.TemporaryDirectory() as t:
    run("rates", "--gamma-beta", "3/10", "--pairs", "4", "--range", "27/20", "--out", f"{t}/c")
    run("rates", "--gamma-beta", "3/5", "--pairs", "4", "--range", "1", "--out", f"{t}/range")
    run("rates", "--gamma-beta", "3/5", "--e1", "2", "--out", f"{t}/e1")
    run("rates", "--gamma-beta", "3/5", "--delta", "1/10", "--out", f"{t}/delta")
    other = {f: with_input(load(f"{t}/c", f), hand_input, "delta/mne(0)") for f in os.listdir(f"{t}/c") if f.startswith(("thm", "corollary"))}
    other_rows = [dict(r, params=dict(r["params"], beta_star="delta/mne(0)")) for r in load(f"{t}/c", "summary.json")["instances"]]
    e1 = with_input(load(f"{t}/e1", "thm1-rhs-c3_5.json"), hand_input, "1")
    delta_free = with_input(load(f"{t}/delta", "thm1-rhs-c3_5.json"), hand_input, "1")
    range_free = with_input(load(f"{t}/range", "thm1-corrected-c3_5.json"), hand_input, "1")
old = [f for f in os.listdir(HAND) if f.endswith("-c261_2500.json")]
overlay("r13-rates-at-another-c", HAND, 4, "c = 3/10 is the pair's beta* origin 'given'",
        dict({f: dump(d) for f, d in other.items()}, **{"summary.json": dump(edit(HAND, "summary.json", lambda d: d.update(
            rates=[r for r in d["rates"] if r["file"] not in old] + other_rows)))}), delete=old)
add("r13-rates-e1-not-the-pair-jobs", HAND, "thm1-rhs-c3_5.json", 4, "e1 = 1 and delta = 1/20", e1)
add("r13-rates-delta-not-the-pair-jobs", HAND, "thm1-rhs-c3_5.json", 4, "e1 = 1 and delta = 1/20", delta_free)
# ... the corrected Theorem 1: its rows re-derived, its range and |S||A| the target's, and present
add("r13-rates-corrected-range-not-the-targets", HAND, "thm1-corrected-c3_5.json", 4, "not the target's gamma (r_max - r_min)", range_free)
add("r13-rates-corrected-row-tampered", HAND, "thm1-corrected-c3_5.json", 4, "does not contain the checker's enclosure",
    edit(HAND, "thm1-corrected-c3_5.json", lambda d: d["rows"][0].update(
        lhs=load(HAND, "thm1-rhs-c3_5.json")["rows"][0]["lhs"], rhs=load(HAND, "thm1-rhs-c3_5.json")["rows"][0]["lhs"])))
overlay("r12-corrected-series-missing", HAND, 4, "not the complete set of the pair's instances: missing thm1-corrected-c3_5.json",
        {"summary.json": dump(edit(HAND, "summary.json", lambda d: d.update(
            rates=[r for r in d["rates"] if r["file"] != "thm1-corrected-c3_5.json"])))}, delete=["thm1-corrected-c3_5.json"])
# ... sequences: the bound is evaluated at the largest c_i, not at c_1
seq = [Fraction(0)] + [Fraction(9, 10)] * 4


def alpha(n):  # alpha_n = prod_{i<n} (i + c_i) / prod_{2..n} i
    a = Fraction(1)
    for i in range(1, n):
        a *= (i + seq[i - 1]) / (i + 1)
    return a


middle = edit(RATES, "thm3-middle-c1_2.json", lambda d: d.update(
    params={"gamma_beta": "sequence", "form": "middle", "n": "3..5", "c_sequence": [rat(c) for c in seq]}, outside_domain=[],
    file="thm3-middle-csequence.json",
    rows=[{"n": n, "lhs": {"lo": rat(alpha(n)), "hi": rat(alpha(n))}, "rhs": {"lo": rat(Fraction(1, n)), "hi": rat(Fraction(1, n))},
           "verdict": "violated"} for n in (3, 4, 5)]))  # the bound at c_1 = 0 is 1/n
add("r13-sequence-bound-at-first-c", RATES, "thm3-middle-csequence.json", 4, "does not contain the checker's enclosure", middle)
add("r13-sequence-empty", RATES, "thm1-rhs-csequence.json", 4, "expected at least one value",
    edit(RATES, "thm1-rhs-csequence.json", lambda d: d["params"].update(c_sequence=[])))
add("r13-sequence-a-string", RATES, "thm1-rhs-csequence.json", 4, "expected an array",
    edit(RATES, "thm1-rhs-csequence.json", lambda d: d["params"].update(c_sequence="9/10")))

# rule 14: Theorem 1 audit certificates: per bound, verdict (Holm), p-value bracket and
# Clopper-Pearson bounds follow from the counts
A = "thm1-audit-9_10-zero-ttql.json"
add("r14-audit-verdict-wrong", AUDIT, A, 4, "Holm's correction give", edit(AUDIT, A, lambda d: d["rows"][0]["printed"].update(verdict="not-refuted")))
# the corrected bound's 1 violation in 200 at n = 1000 is not evidence against it: Holm does not reject
add("r14-audit-holm-verdict-tampered", AUDIT, A, 4, "Holm's correction give 'supported'",
    edit(AUDIT, A, lambda d: d["rows"][4]["corrected"].update(verdict="violated")))
add("r14-audit-p-value-tampered", AUDIT, A, 4, "not above the p-value",
    edit(AUDIT, A, lambda d: d["rows"][4]["corrected"]["p_value"].update(hi=d["rows"][4]["corrected"]["p_value"]["lo"])))
add("r14-audit-p-value-loose", AUDIT, A, 4, "within a relative 10^-14",
    edit(AUDIT, A, lambda d: d["rows"][4]["corrected"]["p_value"].update(lo="1/2")))
add("r14-audit-p-value-floor-misused", AUDIT, A, 4, "the floor bracket",
    edit(AUDIT, A, lambda d: d["rows"][4]["corrected"]["p_value"].update(lo="0")))
add("r14-audit-rate-too-narrow", AUDIT, A, 4, "lower end above", edit(AUDIT, A, lambda d: d["rows"][1]["printed"]["rate"].update(lo="1")))
add("r14-audit-counts-inconsistent", AUDIT, A, 4, "more violations than runs",
    edit(AUDIT, A, lambda d: d["rows"][4]["corrected"].update(undecided=d["rows"][4]["hypothesis_holds"])))  # 1 + 200 > 200
add("r14-audit-row-missing", AUDIT, A, 4, "one row per n", edit(AUDIT, A, lambda d: d["rows"].pop()))
add("r14-audit-holm-family-changed", AUDIT, A, 4, "not the family",
    edit(AUDIT, A, lambda d: d["params"].update(holm_family="per row")))
# ... every field typed, the input checked, and (--rerun) the counts re-simulated
SA = "thm1-audit.json"


def zero_counts(d):  # no violation anywhere, with the verdicts and intervals that then follow (U(0) of 40 > 1/20)
    for r in d["rows"]:
        for b in ("printed", "corrected"):
            r[b] = {"violations": 0, "undecided": 0, "rate": {"lo": "0", "hi": "1"}, "p_value": {"lo": "1", "hi": "1"},
                    "verdict": "not-refuted" if r["hypothesis_holds"] else "no-runs"}


def corrected_as_printed(d):  # a corrected bound that fails like the printed one: consistent statistics, false counts
    for r in d["rows"]:
        r["corrected"] = dict(r["printed"])


add("r14-audit-counts-zeroed", SMALL_AUDIT, SA, 4, "the re-simulated runs give", edit(SMALL_AUDIT, SA, zero_counts), args=COIN_ARGS)
add("r14-audit-corrected-row-tampered", SMALL_AUDIT, SA, 4, "the re-simulated runs give",
    edit(SMALL_AUDIT, SA, corrected_as_printed), args=COIN_ARGS)
add("r14-audit-range-tampered", SMALL_AUDIT, SA, 4, "r_max - r_min",
    edit(SMALL_AUDIT, SA, lambda d: d["params"].update(range="1")), args=COIN_ARGS)
add("r14-audit-pairs-tampered", SMALL_AUDIT, SA, 4, "the target has |S||A|",
    edit(SMALL_AUDIT, SA, lambda d: d["params"].update(pairs=1)), args=COIN_ARGS)
add("r14-audit-zero-hash", SMALL_AUDIT, SA, 4, "not the SHA-256", edit(SMALL_AUDIT, SA, lambda d: d["input"].update(sha256="0" * 64)), args=COIN_ARGS)
add("r14-audit-of-another-pair", SMALL_AUDIT, SA, 4, "not the SHA-256", load(SMALL_AUDIT, SA))
add("r14-audit-rule-untyped", SMALL_AUDIT, SA, 4, "expected q-learning", edit(SMALL_AUDIT, SA, lambda d: d["params"].update(rule="sarsa")), args=COIN_ARGS)
add("r14-audit-seed-untyped", SMALL_AUDIT, SA, 4, "expected an integer in [0, 2^64)", edit(SMALL_AUDIT, SA, lambda d: d["params"].update(seed="1")), args=COIN_ARGS)
add("r14-audit-q0-untyped", SMALL_AUDIT, SA, 4, "expected a string", edit(SMALL_AUDIT, SA, lambda d: d["params"].update(q0=0)), args=COIN_ARGS)
add("r14-audit-rerun-untyped", SMALL_AUDIT, SA, 4, "expected a string", edit(SMALL_AUDIT, SA, lambda d: d.update(rerun=7)), args=COIN_ARGS)
NO_RUNS = {"violations": 0, "undecided": 0, "rate": {"lo": "0", "hi": "1"}, "p_value": {"lo": "1", "hi": "1"}, "verdict": "no-runs"}
add("r14-audit-no-runs-any-rate", SMALL_AUDIT, SA, 4, "the rate is [0, 1]", edit(SMALL_AUDIT, SA, lambda d: d["rows"][4].update(
    hypothesis_holds=0, hypothesis_undecided=0, printed=dict(NO_RUNS, rate={"lo": "1/2", "hi": "1/2"}), corrected=NO_RUNS)), args=COIN_ARGS)

# Limits (docs/certificate-spec.md): beyond them exit 2 with the limit named, at once
add("r15-limit-precision-bits", RATES, "thm2-printed-c1_2.json", 2, "limit: at most 1024",
    edit(RATES, "thm2-printed-c1_2.json", lambda d: d.update(precision_bits=100000)))
def sweep(n, first=None):  # one row n, or a range row first..n: tiny files that ask for long sweeps
    row = {"n": n} if first is None else {"n_from": first, "n_to": n}
    return {"format": "ttql-cert/1", "tool": "ttql-certify 0.1.0", "theorem": "thm3",
            "params": {"gamma_beta": "3/2", "form": "middle", "n": str(n) if first is None else f"{first}..{n}"},
            "statement": "", "definitions": "", "precision_bits": 128, "outside_domain": [], "file": "thm3-middle-c3_2.json",
            "rows": [dict(row, lhs={"lo": "0", "hi": "1"}, rhs={"lo": "0", "hi": "1"}, verdict="undecided")]}


add("r15-limit-rates-work", RATES, "thm3-middle-c3_2.json", 2, "work units", sweep(9000000, 2))
add("r15-limit-swept-n", RATES, "thm3-middle-c3_2.json", 2, "limit: n above 10000000", sweep(20000000))
add("r15-limit-range-grid-n", RATES, "thm3-middle-c3_2.json", 2, "limit: at most 10000000 n in a grid", sweep(20000000, 2))
add("r15-limit-rational-digits", HAND, "delta.json", 2, "limit: this rational has at most", edit(HAND, "delta.json", lambda d: d["lhs"].update(lo="1" * 100001)))


def huge_denominators(d):  # pairwise coprime denominators: their common denominator has ~316000 bits
    for (s, a), den in zip([(0, 0), (0, 1), (1, 0), (1, 1)], [3**50000, 5**34000, 7**28000, 11**22800]):
        d["q"][s][a] = {"lo": f"1/{den}", "hi": f"1/{den}"}
    d["policy"] = [1, 0]  # the smallest greedy actions of these values


add("r15-limit-qstar-common-denominator", HAND, "qstar-source.json", 2, "limit: the common denominator", edit(HAND, "qstar-source.json", huge_denominators))
add("r15-limit-audit-runs", SMALL_AUDIT, SA, 2, "limit: at most 100000 runs", edit(SMALL_AUDIT, SA, lambda d: d["params"].update(runs=100001)), args=COIN_ARGS)
add("r15-limit-audit-delta-digits", SMALL_AUDIT, SA, 2, "limit: this rational has at most 100",
    edit(SMALL_AUDIT, SA, lambda d: d["params"].update(delta="1/1" + "0" * 2999 + "1")), args=COIN_ARGS)
add("r15-limit-audit-tail-work", SMALL_AUDIT, SA, 2, "limit: runs times rows",
    edit(SMALL_AUDIT, SA, lambda d: d.update(rows=d["rows"] * 3, params=dict(d["params"], runs=100000, n=list(range(1, 16))))), args=COIN_ARGS)
add("r15-limit-rerun-work", SMALL_AUDIT, SA, 2, "limit: --rerun simulates at most",
    edit(SMALL_AUDIT, SA, lambda d: (d["params"].update(runs=2000, n=[1, 1000000]), d.update(rows=[
        dict(r, n=n, hypothesis_holds=0, hypothesis_undecided=0, printed=NO_RUNS, corrected=NO_RUNS)
        for r, n in zip(d["rows"], [1, 1000000])]))), args=COIN_ARGS)

for d in os.listdir("tests/reject"):
    if os.path.isdir(f"tests/reject/{d}") and d.startswith("r"):
        shutil.rmtree(f"tests/reject/{d}")
for f in os.listdir("tests/reject"):
    if f.startswith("r") and f.endswith(".json"):
        os.remove(f"tests/reject/{f}")
with open("tests/reject/MANIFEST", "w") as m:
    m.write("# id base file-or-@ checked exit-code message-part [ttql-check args] (tab-separated); made by make_corpus.py\n")
    for cid, base, replaces, target, code, part, content, args in corpus:
        if replaces == "@":
            files, delete = content
            os.makedirs(f"tests/reject/{cid}")
            for name, text in files.items():
                with open(f"tests/reject/{cid}/{name}", "w") as f:
                    f.write(text)
            if delete:
                with open(f"tests/reject/{cid}/.delete", "w") as f:
                    f.write("\n".join(delete) + "\n")
        else:
            with open(f"tests/reject/{cid}.json", "w") as f:
                f.write(content)
        m.write("\t".join([cid, base, replaces, target, str(code), part] + ([args] if args else [])) + "\n")
print(len(corpus), "corpus entries")
