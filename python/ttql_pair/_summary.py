"""read_summary: what a ttql-certify output directory says (pair, rates, audit, experiment) as Python objects."""

import glob
import json
import os
from dataclasses import dataclass, field
from fractions import Fraction

CERT_FORMAT = "ttql-cert/1"
EXPERIMENT_FORMAT = "ttql-experiment-result/"
# A pair or rates row's verdict; "value" marks a Theorem 1 right-hand side, a value and no claim.
VERDICTS = ("holds", "violated", "undecided", "value")
# A Theorem 1 audit row's verdict per bound (docs/experiments.md).
AUDIT_VERDICTS = ("violated", "supported", "not-refuted")


@dataclass(frozen=True)
class Interval:
    """A closed interval [lo, hi] of exact rationals (lo == hi for an exact value)."""
    lo: Fraction
    hi: Fraction


@dataclass(frozen=True)
class Verdict:
    """One summary row: a decided (or undecided) instance of a result of the paper.

    theorem: "qstar", "delta", "prop1", "prop1.chain", "prop1.step", "thm1", "thm2", "thm3",
    "corollary" or "lemma2" (docs/certificate-spec.md), or "thm1.audit"; params: the
    instance's parameters as in the file (strings); verdict: "holds", "violated", "undecided"
    or "value" (a Theorem 1 right-hand side, rhs = lhs), and for an audit row "violated",
    "supported" or "not-refuted"; lhs, rhs: the enclosures of the two sides (None where the
    row has none; an audit row: the violation rate's Clopper-Pearson interval and delta);
    file: the certificate's name.
    """
    theorem: str
    params: dict
    verdict: str
    lhs: Interval
    rhs: Interval
    file: str


@dataclass(frozen=True)
class Summary:
    """What a ttql-certify output directory says. kind: "pair" (`ttql-certify PAIR.json`),
    "rates" (`ttql-certify rates`), "audit" (`ttql-certify audit`: one row per n and bound of
    each thm1-audit*.json) or "experiment" (`ttql-certify experiment`: its curves). name,
    sha256, normalized: the certified pair's (None for rates and experiments); counts: verdict
    -> number of rows (as in the file for pair and rates runs; a Theorem 1 value is not counted);
    counts_by_scope: {"pair": ..., "paper": ...} for a pair run, else {}; coverage: the run's
    {"evaluated": [...], "not_evaluated": [...]} where written, else {}; curves: an experiment's
    curve rows (dicts as in results.json); raw: the parsed document(s), for every other field."""
    directory: str
    kind: str
    tool: str
    name: str
    sha256: str
    normalized: bool
    counts: dict
    instances: tuple
    rates: tuple
    raw: dict
    counts_by_scope: dict = field(default_factory=dict)
    coverage: dict = field(default_factory=dict)
    curves: tuple = ()

    def verdicts(self, theorem):
        """The rows of `instances` and `rates` whose theorem is `theorem`."""
        return [v for v in self.instances + self.rates if v.theorem == theorem]


def read_summary(directory):
    """Reads what a ttql-certify output directory says: DIR/summary.json (a pair or rates run),
    else DIR/thm1-audit*.json (an audit), else DIR/results.json (an experiment).

    Rationals become Fractions. Raises FileNotFoundError if DIR holds none of these, and
    ValueError naming the file and the field (a JSON pointer) if it is not JSON, not of the
    expected format, or a row lacks theorem/verdict, has an unknown verdict or a malformed
    interval. It reads what the files say; verifying them is ttql-check's job.
    """
    directory = os.fspath(directory)
    summary = os.path.join(directory, "summary.json")
    if os.path.exists(summary) or not os.path.isdir(directory):
        return _pair_or_rates(directory, summary)
    audits = sorted(glob.glob(os.path.join(glob.escape(directory), "thm1-audit*.json")))
    if audits:
        return _audits(directory, audits)
    results = os.path.join(directory, "results.json")
    if os.path.exists(results):
        return _experiment(directory, results)
    raise FileNotFoundError(f"{directory}: no summary.json, thm1-audit*.json or results.json: not a ttql-certify output directory")


def _load(path):
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: not JSON: {e}") from None


def _pair_or_rates(directory, path):
    doc = _load(path)
    if not isinstance(doc, dict) or doc.get("format") != CERT_FORMAT:
        raise ValueError(f"{path}: not a {CERT_FORMAT} summary (format is {doc.get('format') if isinstance(doc, dict) else None!r})")
    if not isinstance(doc.get("instances"), list):
        raise ValueError(f"{path}: /instances is missing or not a list")
    source = doc.get("input", {})
    return Summary(
        directory=directory,
        kind="pair" if "input" in doc else "rates",
        tool=doc.get("tool"),
        name=source.get("name"),
        sha256=source.get("sha256"),
        normalized=source.get("normalized"),
        counts=dict(doc.get("counts", {})),
        instances=tuple(_verdict(row, f"{path}: /instances/{i}") for i, row in enumerate(doc["instances"])),
        rates=tuple(_verdict(row, f"{path}: /rates/{i}") for i, row in enumerate(doc.get("rates", []))),
        raw=doc,
        counts_by_scope=dict(doc.get("counts_by_scope", {})),
        coverage=dict(doc.get("coverage", {})),
    )


def _audits(directory, paths):
    rows, docs, first = [], {}, None
    for path in paths:
        doc = _load(path)
        if not isinstance(doc, dict) or doc.get("format") != CERT_FORMAT or doc.get("theorem") != "thm1.audit":
            raise ValueError(f"{path}: not a {CERT_FORMAT} thm1.audit certificate")
        if not isinstance(doc.get("rows"), list):
            raise ValueError(f"{path}: /rows is missing or not a list")
        first = first or doc
        docs[os.path.basename(path)] = doc
        delta = _rational(doc.get("params", {}).get("delta"), f"{path}: /params/delta")
        for i, row in enumerate(doc["rows"]):
            for bound in ("printed", "corrected"):
                where = f"{path}: /rows/{i}/{bound}"
                cell = row.get(bound) if isinstance(row, dict) else None
                if not isinstance(cell, dict) or cell.get("verdict") not in AUDIT_VERDICTS:
                    raise ValueError(f"{where}/verdict: expected one of {', '.join(AUDIT_VERDICTS)}")
                rows.append(Verdict("thm1.audit", {"n": str(row.get("n")), "bound": bound}, cell["verdict"],
                                    _interval(cell.get("rate"), where + "/rate"), Interval(delta, delta),
                                    os.path.basename(path)))
    counts = {v: sum(1 for r in rows if r.verdict == v) for v in AUDIT_VERDICTS}
    source = first.get("input", {}) if len(paths) == 1 else {}
    return Summary(directory=directory, kind="audit", tool=first.get("tool"), name=source.get("name"),
                   sha256=source.get("sha256"), normalized=None, counts=counts, instances=tuple(rows), rates=(),
                   raw=docs if len(paths) > 1 else first)


def _experiment(directory, path):
    doc = _load(path)
    if not isinstance(doc, dict) or not str(doc.get("format", "")).startswith(EXPERIMENT_FORMAT):
        raise ValueError(f"{path}: not a {EXPERIMENT_FORMAT}N results file")
    if not isinstance(doc.get("curves"), list):
        raise ValueError(f"{path}: /curves is missing or not a list")
    return Summary(directory=directory, kind="experiment", tool=None, name=None, sha256=None, normalized=None,
                   counts={}, instances=(), rates=(), raw=doc, curves=tuple(doc["curves"]))


def _verdict(row, where):
    if not isinstance(row, dict) or not isinstance(row.get("theorem"), str):
        raise ValueError(f"{where}: a row needs a string 'theorem'")
    if row.get("verdict") not in VERDICTS:
        raise ValueError(f"{where}: verdict {row.get('verdict')!r} is not one of {', '.join(VERDICTS)}")
    return Verdict(row["theorem"], dict(row.get("params", {})), row["verdict"],
                   _interval(row.get("lhs"), where + "/lhs"), _interval(row.get("rhs"), where + "/rhs"), row.get("file"))


def _rational(value, where):
    try:
        return Fraction(value)
    except (TypeError, ValueError, ZeroDivisionError):
        raise ValueError(f"{where}: expected a rational, found {value!r}") from None


def _interval(value, where):
    if value is None:
        return None
    try:
        return Interval(Fraction(value["lo"]), Fraction(value["hi"]))
    except (KeyError, TypeError, ValueError, ZeroDivisionError):
        raise ValueError(f"{where}: expected {{'lo': rational, 'hi': rational}}, found {value!r}") from None
