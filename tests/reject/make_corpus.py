#!/usr/bin/env python3
"""Writes the must-reject corpus: one certificate per rule of docs/certificate-spec.md,
each a valid certificate of a base directory with exactly one rule broken. The outputs
are committed; this script documents how each was made. Run from the repository root."""
import json, copy
from fractions import Fraction

def load(base, name):
    with open(f"{base}/{name}") as f:
        return json.load(f)

def rat(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"

# tests/reject/base-rounded is: ttql-certify examples/hand-pair.json --witness rounded --out tests/reject/base-rounded
HAND, ROUNDED = "certs/hand-pair", "tests/reject/base-rounded"
corpus = []  # (id, base, file replaced, target checked, exit code, message part, text)

def add(cid, base, replaces, code, part, doc=None, text=None, target=None):
    if text is None:
        text = json.dumps(doc, indent=1) + "\n"
    corpus.append((cid, base, replaces, target or replaces, code, part, text))

def edit(base, name, f):
    d = load(base, name); f(d); return d

delta_text = open(f"{HAND}/delta.json").read()
# rule 1: well-formed JSON, no duplicate keys, no unknown keys
add("r01-duplicate-key", HAND, "delta.json", 2, "duplicate key",
    text=delta_text.replace('"theorem": "delta",', '"theorem": "delta",\n "theorem": "delta",', 1))
add("r01-unknown-field", HAND, "delta.json", 4, "unknown field", edit(HAND, "delta.json", lambda d: d.update(note="x")))
add("r01-truncated", HAND, "delta.json", 2, "not valid JSON", text=delta_text[: len(delta_text) // 2])
add("r01-trailing-garbage", HAND, "delta.json", 2, "not valid JSON", text=delta_text + "}\n")
add("r01-missing-witness", HAND, "qstar-source.json", 4, "missing field", edit(HAND, "qstar-source.json", lambda d: d.pop("witness")))
add("r01-unknown-theorem", HAND, "delta.json", 4, "unknown theorem", edit(HAND, "delta.json", lambda d: d.update(theorem="prop2")))
# rule 2: format version
add("r02-wrong-version", HAND, "delta.json", 2, "unsupported certificate format", edit(HAND, "delta.json", lambda d: d.update(format="ttql-cert/2")))
# rule 3: the input's hash
add("r03-hash-of-other-input", HAND, "delta.json", 4, "not the SHA-256",
    edit(HAND, "delta.json", lambda d: d["input"].update(sha256=load("certs/omega-counterexample", "delta.json")["input"]["sha256"])))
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
add("r08-residual-bound-one-unit-too-small", ROUNDED, "qstar-source.json", 4, "above the bound", edit(ROUNDED, "qstar-source.json", shrink_bound))
add("r08-radius-inconsistent", ROUNDED, "qstar-source.json", 4, "radius must be",
    edit(ROUNDED, "qstar-source.json", lambda d: d["witness"].update(radius=rat(2 * Fraction(d["witness"]["radius"])))))
add("r08-width-not-two-radii", ROUNDED, "qstar-source.json", 4, "width is not",
    edit(ROUNDED, "qstar-source.json", lambda d: d["q"][1][1].update(hi=rat(Fraction(d["q"][1][1]["hi"]) + Fraction(1, 10**40)))))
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
# rule 12: the summary
add("r12-summary-row-differs", HAND, "summary.json", 4, "differs from", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["instances"][5].update(verdict="violated")))
add("r12-summary-missing-file", HAND, "summary.json", 4, "does not list exactly", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["instances"].pop()))

# rule 13: rates certificates (thm1-3, corollary): each side must contain the checker's value
R = "thm2-printed-c3_5.json"
add("r13-rates-verdict-wrong", HAND, R, 4, "the enclosures give", edit(HAND, R, lambda d: d["rows"][0].update(verdict="violated")))
add("r13-rates-exact-lhs-wrong", HAND, "thm3-middle-c3_5.json", 4, "does not contain the exact value",
    edit(HAND, "thm3-middle-c3_5.json", lambda d: d["rows"][1]["lhs"].update(lo="3/5", hi="3/5")))
add("r13-rates-rhs-wrong", HAND, R, 4, "does not contain the checker's enclosure",
    edit(HAND, R, lambda d: d["rows"][20]["rhs"].update(lo=d["rows"][20]["rhs"]["hi"])))
add("r13-rates-outside-domain-wrong", HAND, "thm2-intermediate-c3_5.json", 4, "defined at this n",
    edit(HAND, "thm2-intermediate-c3_5.json", lambda d: d.update(outside_domain=[1, 2])))
add("r13-rates-beta-star-wrong", HAND, R, 4, "beta* = 1", edit(HAND, R, lambda d: d["params"].update(gamma_beta="1/2")))
# the endpoint bound: a valid but wider enclosure whose lower end has a 1200-bit denominator
add("r13-rates-endpoint-beyond-bound", HAND, R, 4, "not below 2^1104",
    edit(HAND, R, lambda d: d["rows"][20]["lhs"].update(lo=rat(Fraction(d["rows"][20]["lhs"]["lo"]) - Fraction(1, 2**1200)))))
# a row scale the sides were not divided by
add("r13-rates-scale-wrong", HAND, R, 4, "does not contain the checker's enclosure", edit(HAND, R, lambda d: d["rows"][20].update(scale=1)))
# (n-2)^(2c) = (n-2)^1 at c = 1/2 is an integer power, defined at n = 1: not outside the domain
HALF = "thm2-printed-c1_2.json"
def half_n1_outside(d):
    d["params"].pop("beta_star")  # a plain rates certificate, c = 1/2
    d["rows"] = [r for r in d["rows"] if r["n"] != 1]
    d["outside_domain"] = [1]
add("r13-rates-integer-power-outside-domain", HAND, HALF, 4, "defined at this n",
    edit("certs/entrywise-counterexample", HALF, half_n1_outside))
add("r13-rates-summary-run-wrong", HAND, "summary.json", 4, "not covered by a summary row", target=".",
    doc=edit(HAND, "summary.json", lambda d: d["rates"][0].update(verdict="holds")))
# rule 14: Theorem 1 audit certificates: verdict and Clopper-Pearson bounds follow from the counts
AUDIT, A = "certs/thm1-audit", "thm1-audit-9_10-zero-ttql.json"
add("r14-audit-verdict-wrong", AUDIT, A, 4, "the counts give", edit(AUDIT, A, lambda d: d["rows"][0].update(verdict="consistent")))
add("r14-audit-rate-too-narrow", AUDIT, A, 4, "lower end above", edit(AUDIT, A, lambda d: d["rows"][1]["rate"].update(lo="1")))
add("r14-audit-counts-inconsistent", AUDIT, A, 4, "more violations than runs",
    edit(AUDIT, A, lambda d: d["rows"][2].update(hypothesis_holds=d["rows"][2]["violations"] - 1)))
add("r14-audit-row-missing", AUDIT, A, 4, "one row per n", edit(AUDIT, A, lambda d: d["rows"].pop()))

with open("tests/reject/MANIFEST", "w") as m:
    m.write("# id base replaces checked exit-code message-part (tab-separated); made by make_corpus.py\n")
    for cid, base, replaces, target, code, part, text in corpus:
        with open(f"tests/reject/{cid}.json", "w") as f:
            f.write(text)
        m.write("\t".join([cid, base, replaces, target, str(code), part]) + "\n")
print(len(corpus), "corpus entries")
