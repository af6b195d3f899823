"""ttql_pair against exact oracles: pymdptoolbox's forest example certified by the real
ttql-certify (V* read back from its qstar certificates), and every rule of write_pair.

Run by CTest with Debian's /usr/bin/python3 (it has Debian's numpy), PYTHONPATH=python and
TTQL_CERTIFY=the built binary (tests/CMakeLists.txt).
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest
from fractions import Fraction

import numpy as np

import ttql_pair

CERTIFY = os.environ.get("TTQL_CERTIFY")


def forest(S=3, r1=4, r2=2, p=0.1):
    """mdptoolbox.example.forest, as pymdptoolbox defines it: P (A, S, S), R (S, A)."""
    P = np.zeros((2, S, S))
    P[0, :, :] = (1 - p) * np.diag(np.ones(S - 1), 1)
    P[0, :, 0] = p
    P[0, S - 1, S - 1] = 1 - p
    P[1, :, :] = np.zeros((S, S))
    P[1, :, 0] = 1
    R = np.zeros((S, 2))
    R[S - 1, 0] = r1
    R[:, 1] = np.ones(S)
    R[0, 1] = 0
    R[S - 1, 1] = r2
    return P, R


# Wait in every state: V(2) = 4 + 0.9 (0.1 V(0) + 0.9 V(2)), V(1) = 0.9 (0.1 V(0) + 0.9 V(2)),
# V(0) = 0.9 (0.1 V(0) + 0.9 V(1)), solved exactly.
FOREST_V = (Fraction(6561, 250), Fraction(7371, 250), Fraction(8371, 250))


class Workdir(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="ttql-pair-test-")
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def certify(self, pair, *flags):
        """Runs the built ttql-certify on `pair`; returns the certificate directory."""
        self.assertTrue(CERTIFY and os.access(CERTIFY, os.X_OK), "TTQL_CERTIFY must name the built ttql-certify")
        out = self.path("certs")
        r = subprocess.run([CERTIFY, pair, "--out", out, "--no-rates", "-q", *flags], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def qstar(self, certs, mdp):
        """Q*[s][a] as exact Fractions, read from a qstar certificate by this test, not the module."""
        with open(os.path.join(certs, f"qstar-{mdp}.json")) as f:
            cert = json.load(f)
        q = [[(Fraction(c["lo"]), Fraction(c["hi"])) for c in row] for row in cert["q"]]
        for row in q:
            for lo, hi in row:
                self.assertEqual(lo, hi, "an exact certificate")
        return [[lo for lo, _ in row] for row in q]

    def document(self, name):
        with open(self.path(name)) as f:
            return f.read()


class ForestTest(Workdir):
    def test_forest_v_star_is_exact(self):
        P, R = forest()
        written = ttql_pair.write_pair(self.path("forest.json"), (P, R, 0.9), (P, R, 0.9), layout="pymdptoolbox",
                                       name="forest")
        self.assertEqual((written.states, written.actions, written.normalized_rows), (3, 2, ()))
        text = self.document("forest.json")
        self.assertIn('"gamma": 0.9', text)           # shortest decimal, not 0.9000000000000000222...
        self.assertIn('{"0": 0.1, "1": 0.9}', text)   # transition[0][wait] = P[0][0]
        certs = self.certify(self.path("forest.json"))
        for mdp in ("source", "target"):
            q = self.qstar(certs, mdp)
            self.assertEqual(tuple(max(row) for row in q), FOREST_V)
            self.assertEqual([row.index(max(row)) for row in q], [0, 0, 0])  # wait everywhere

    def test_transition_rewards_are_expected_exactly(self):
        # R[a][s][s'] with r(s, a) = sum_s' P R: the same r as R[s][a], except that state 0's
        # wait reward is 0.1 * 0.63 + 0.9 * (-0.07), exactly 0 but -1.4e-17 in doubles.
        P, R = forest()
        R3 = np.zeros((2, 3, 3))
        for a in range(2):
            for s in range(3):
                R3[a, s, :] = R[s, a]
        R3[0, 0, :] = [0.63, -0.07, 1e300]  # s' = 2 has probability 0: its reward does not count
        self.assertNotEqual(float(P[0, 0, 0] * R3[0, 0, 0] + P[0, 0, 1] * R3[0, 0, 1]), 0.0)
        ttql_pair.write_pair(self.path("f3.json"), (P, R3, 0.9), (P, R, 0.9), layout="pymdptoolbox")
        self.assertIn('"reward": [\n   [0, 0]', self.document("f3.json"))
        certs = self.certify(self.path("f3.json"))
        self.assertEqual(tuple(max(row) for row in self.qstar(certs, "source")), FOREST_V)

    def test_sa_layout_is_the_transpose(self):
        P, R = forest()
        Psa = np.transpose(P, (1, 0, 2))
        ttql_pair.write_pair(self.path("sa.json"), (Psa, R, "0.9"), (Psa, R, Fraction(9, 10)), layout="sa")
        certs = self.certify(self.path("sa.json"))
        self.assertEqual(tuple(max(row) for row in self.qstar(certs, "target")), FOREST_V)

    def test_read_summary(self):
        P, R = forest()
        ttql_pair.write_pair(self.path("forest.json"), (P, R, 0.9), (P, R, 0.9), layout="pymdptoolbox", name="forest")
        certs = self.certify(self.path("forest.json"))
        s = ttql_pair.read_summary(certs)
        with open(os.path.join(certs, "summary.json")) as f:
            raw = json.load(f)
        self.assertEqual((s.name, s.normalized), ("forest", False))
        self.assertEqual(len(s.instances), len(raw["instances"]))
        self.assertEqual(s.counts, raw["counts"])
        self.assertEqual(sum(s.counts.values()), len(s.instances))
        for v, row in zip(s.instances, raw["instances"]):
            self.assertIsInstance(v, ttql_pair.Verdict)
            self.assertEqual((v.theorem, v.verdict, v.file), (row["theorem"], row["verdict"], row["file"]))
            self.assertEqual(v.lhs, ttql_pair.Interval(Fraction(row["lhs"]["lo"]), Fraction(row["lhs"]["hi"])))
        # Source and target are the same MDP: Delta = ||Q1* - Q2*|| is exactly 0.
        (delta,) = s.verdicts("delta")
        self.assertEqual((delta.lhs.lo, delta.lhs.hi), (0, 0))
        self.assertEqual({v.params["mdp"] for v in s.verdicts("qstar")} >= {"source", "target"}, True)

    def run_certify(self, *args):
        self.assertTrue(CERTIFY and os.access(CERTIFY, os.X_OK), "TTQL_CERTIFY must name the built ttql-certify")
        r = subprocess.run([CERTIFY, *args, "-q"], capture_output=True, text=True, cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_read_summary_of_a_default_run(self):
        """Rates included: the "value" rows of Theorem 1, range rows, and the two scopes."""
        P, R = forest()
        ttql_pair.write_pair(self.path("forest.json"), (P, R, 0.9), (P, R, 0.9), layout="pymdptoolbox", name="forest")
        self.run_certify(self.path("forest.json"), "--out", self.path("certs"))
        s = ttql_pair.read_summary(self.path("certs"))
        with open(self.path("certs/summary.json")) as f:
            raw = json.load(f)
        self.assertEqual(s.kind, "pair")
        self.assertEqual(len(s.rates), len(raw["rates"]))
        self.assertIn("value", {v.verdict for v in s.rates})
        self.assertEqual(s.counts_by_scope, raw["counts_by_scope"])
        # The pair's own instances: every one a row of `instances`, none violated (source = target).
        self.assertEqual(sum(s.counts_by_scope["pair"].values()), len(s.instances))
        self.assertEqual(s.counts_by_scope["pair"]["violated"], 0)
        # Theorem 3's middle form fails at n = 1 and 2 for every pair (alpha_1 = 1 > its rhs).
        (middle,) = [v for v in s.verdicts("thm3") if v.params["form"] == "middle" and v.verdict == "violated"]
        self.assertEqual(middle.params["n"], "1,2")
        self.assertEqual(middle.lhs.hi, 1)
        self.assertEqual(s.coverage, raw["coverage"])

    def test_read_summary_of_a_rates_run(self):
        self.run_certify("rates", "--gamma-beta", "1/2", "--n", "1..3", "--out", self.path("rates"))
        s = ttql_pair.read_summary(self.path("rates"))
        self.assertEqual((s.kind, s.name, s.sha256), ("rates", None, None))
        # Theorem 3's middle form at n = 1, 2 is the range row of alpha_1 = 1 and alpha_2 = (1 + 1/2)/2,
        # exactly: it is violated (alpha_1 = 1 is above its right-hand side).
        (middle,) = [v for v in s.verdicts("thm3") if v.params["form"] == "middle" and v.params["n"] == "1,2"]
        self.assertEqual((middle.verdict, middle.lhs), ("violated", ttql_pair.Interval(Fraction(3, 4), Fraction(1))))
        self.assertEqual(sum(1 for v in s.instances if v.theorem == "thm1"), 1)
        self.assertEqual({v.verdict for v in s.verdicts("thm1")}, {"value"})

    def test_read_summary_of_an_audit_and_an_experiment(self):
        P, R = forest()
        ttql_pair.write_pair(self.path("forest.json"), (P, R, 0.9), (P, R, 0.9), layout="pymdptoolbox", name="forest")
        self.run_certify("audit", self.path("forest.json"), "--runs", "3", "--n", "1..2", "--out", self.path("audit"))
        a = ttql_pair.read_summary(self.path("audit"))
        self.assertEqual((a.kind, a.name, len(a.instances)), ("audit", "forest", 4))  # 2 n x 2 bounds
        self.assertEqual(sum(a.counts.values()), 4)
        for v in a.instances:
            self.assertEqual(v.theorem, "thm1.audit")
            self.assertIn(v.params["bound"], ("printed", "corrected"))
            self.assertEqual(v.rhs, ttql_pair.Interval(Fraction(1, 20), Fraction(1, 20)))  # the default delta
            self.assertTrue(0 <= v.lhs.lo <= v.lhs.hi <= 1)
        self.run_certify("experiment", "--steps", "20", "--out", self.path("experiment"))
        e = ttql_pair.read_summary(self.path("experiment"))
        self.assertEqual((e.kind, e.instances), ("experiment", ()))
        self.assertGreater(len(e.curves), 0)
        self.assertIn("Q-learning", {c["label"] for c in e.curves})

    def test_readme_example_runs_as_printed(self):
        """python/README.md's first three blocks, run in order in an empty directory with the
        built ttql-certify on PATH; the printed counts are the comment beside the print."""
        with open(os.path.join(os.path.dirname(__file__), "..", "..", "python", "README.md")) as f:
            readme = f.read()
        blocks = re.findall(r"```(python|sh)\n(.*?)```", readme.split("## Install")[0], re.S)
        self.assertEqual([kind for kind, _ in blocks], ["python", "sh", "python"])
        env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(CERTIFY)) + os.pathsep + os.environ["PATH"])
        outputs = []
        for kind, code in blocks:
            cmd = [sys.executable, "-c", code] if kind == "python" else ["bash", "-e", "-c", code]
            r = subprocess.run(cmd, capture_output=True, text=True, cwd=self.dir, env=env)
            self.assertEqual(r.returncode, 0, f"{kind} block failed:\n{code}\n{r.stderr}")
            outputs.append(r.stdout)
        (expected,) = re.findall(r"print\(summary\.[^\n]*?# (\{.*\})", blocks[2][1])
        self.assertEqual(outputs[2].splitlines()[0], expected)

    def test_read_summary_refuses_what_is_not_a_summary(self):
        with self.assertRaises(FileNotFoundError):
            ttql_pair.read_summary(self.path("nowhere"))
        for text, why in (("{", "not JSON"), ('{"format": "other"}', "not a ttql-cert/1 summary"),
                          ('{"format": "ttql-cert/1"}', "/instances"),
                          ('{"format": "ttql-cert/1", "instances": [{"theorem": "x", "verdict": "maybe"}]}', "verdict"),
                          ('{"format": "ttql-cert/1", "instances": [{"theorem": "x", "verdict": "holds", "lhs": 3}]}',
                           "/instances/0/lhs")):
            with open(self.path("summary.json"), "w") as f:
                f.write(text)
            with self.assertRaisesRegex(ValueError, why):
                ttql_pair.read_summary(self.dir)


class LayoutTest(Workdir):
    def square(self):
        """S = A = 2, with P[a][s] != P[s][a]: a transposed P is a different MDP."""
        P = np.array([[[1.0, 0.0], [0.0, 1.0]], [[0.5, 0.5], [0.25, 0.75]]])
        return P, np.array([[1.0, 0.0], [0.0, 0.5]])

    def test_layout_is_required_when_s_equals_a(self):
        P, R = self.square()
        with self.assertRaisesRegex(TypeError, "needs layout=.*S = A"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5))
        with self.assertRaisesRegex(ValueError, "layout must be"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="as")
        self.assertFalse(os.path.exists(self.path("p.json")))

    def test_layout_is_taken_literally(self):
        P, R = self.square()
        for layout in ("pymdptoolbox", "sa"):
            ttql_pair.write_pair(self.path(layout + ".json"), (P, R, 0.5), (P, R, 0.5), layout=layout)
            with open(self.path(layout + ".json")) as f:
                rows = json.load(f)["source"]["transition"]
            for s in range(2):
                for a in range(2):
                    given = P[a][s] if layout == "pymdptoolbox" else P[s][a]
                    row = [Fraction(str(rows[s][a].get(str(j), 0))) for j in range(2)]
                    self.assertEqual(row, [Fraction(repr(x)) for x in given])

    def test_shapes(self):
        P, R = forest()  # S = 3, A = 2
        cases = [
            ((P[0], R, 0.9), "pymdptoolbox", "source P has shape \\(3, 3\\); layout='pymdptoolbox' needs shape \\(A, S, S\\)"),
            ((np.transpose(P, (1, 0, 2)), R, 0.9), "pymdptoolbox", "it fits layout='sa'"),
            ((P, R, 0.9), "sa", "it fits layout='pymdptoolbox'"),
            ((P, R.T, 0.9), "pymdptoolbox", "source R has shape \\(2, 3\\); .* must be \\(3, 2\\)"),
            ((P, np.zeros((2, 3, 2)), 0.9), "pymdptoolbox", "source R has shape \\(2, 3, 2\\)"),
            ((np.transpose(P, (1, 0, 2)), np.zeros(3), 0.9), "sa", "source R has shape \\(3,\\); with layout='sa'"),
            ((np.zeros((2, 0, 0)), np.zeros((0, 2)), 0.9), "pymdptoolbox", "at least one state"),
            (([[[1, 0], [0, 1]], [[1, 0]]], R, 0.9), "pymdptoolbox", "source P is not a rectangular array"),
        ]
        for source, layout, why in cases:
            with self.subTest(why=why), self.assertRaisesRegex(ValueError, why):
                ttql_pair.write_pair(self.path("p.json"), source, (P, R, 0.9), layout=layout)
        with self.assertRaisesRegex(ValueError, "source has \\(S, A\\) = \\(3, 2\\) but target has \\(4, 2\\)"):
            P4, R4 = forest(S=4)
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.9), (P4, R4, 0.9), layout="pymdptoolbox")
        with self.assertRaisesRegex(TypeError, "target must be a tuple \\(P, R, gamma\\)"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.9), (P, R), layout="pymdptoolbox")
        self.assertFalse(os.path.exists(self.path("p.json")))

    def test_state_rewards_r_s(self):
        P, R = forest()
        ttql_pair.write_pair(self.path("p.json"), (P, np.array([0, 1, 4]), 0.9), (P, R, 0.9), layout="pymdptoolbox")
        with open(self.path("p.json")) as f:
            self.assertEqual(json.load(f)["source"]["reward"], [[0, 0], [1, 1], [4, 4]])


class NumbersTest(Workdir):
    def one_state(self, reward, gamma=0.5, exact="shortest", P=((1.0,),)):
        """A 1-state, 1-action MDP: Q* = r / (1 - gamma)."""
        mdp = (np.array([P]), np.array([[reward]], dtype=object if not isinstance(reward, float) else float), gamma)
        return ttql_pair.write_pair(self.path("one.json"), mdp, mdp, layout="pymdptoolbox", exact=exact)

    def test_shortest_and_binary(self):
        self.one_state(0.1)
        self.assertIn('"reward": [\n   [0.1]]', self.document("one.json"))
        self.assertEqual(self.qstar(self.certify(self.path("one.json")), "source"), [[Fraction(1, 5)]])
        self.one_state(0.1, exact="binary")
        self.assertIn('[["3602879701896397/36028797018963968"]]', self.document("one.json").replace("\n   ", ""))
        self.assertEqual(self.qstar(self.certify(self.path("one.json")), "source"), [[2 * Fraction(0.1)]])
        self.assertIn('"gamma": "1/2"', self.document("one.json"))
        with self.assertRaisesRegex(ValueError, "exact must be"):
            self.one_state(0.1, exact="decimal")

    def test_float32_is_written_as_its_own_shortest_decimal(self):
        P = np.ones((1, 1, 1), dtype=np.float32)
        R = np.array([[0.1]], dtype=np.float32)
        ttql_pair.write_pair(self.path("f32.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox")
        self.assertIn("[0.1]", self.document("f32.json"))
        ttql_pair.write_pair(self.path("f32.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox", exact="binary")
        self.assertIn(f'"{Fraction(float(np.float32(0.1))).numerator}/', self.document("f32.json"))

    def test_exact_inputs(self):
        self.one_state(Fraction(1, 3), gamma="2/3")
        self.assertEqual(self.qstar(self.certify(self.path("one.json")), "source"), [[Fraction(1)]])
        self.one_state("1/7", gamma=Fraction(1, 2))
        self.assertIn('"1/7"', self.document("one.json"))

    def test_bad_numbers(self):
        P, R = forest()
        bad_p = P.copy()
        bad_p[0, 1, 2] = np.nan
        neg_p = P.copy()
        neg_p[0, 1, 0], neg_p[0, 1, 2] = -0.1, 1.1
        bad_r = R.copy()
        bad_r[2, 1] = np.inf
        cases = [
            ((bad_p, R, 0.9), ValueError, "source P\\[0\\]\\[1\\]\\[2\\] is nan"),
            ((neg_p, R, 0.9), ValueError, "source P\\[0\\]\\[1\\] \\(state 1, action 0\\)\\[0\\] = -0.1 is a negative"),
            ((P, bad_r, 0.9), ValueError, "source R\\[2\\]\\[1\\] is inf"),
            ((P > 0, R, 0.9), TypeError, "source P has dtype bool"),
            ((P.astype(np.longdouble), R, 0.9), TypeError, "cannot be converted exactly"),
            ((P, np.array([["0.1", "x"]] * 3), 0.9), ValueError, "source R\\[0\\]\\[1\\] is the string 'x'"),
            ((P, R, 1.0), ValueError, "source gamma = 1 is outside \\[0, 1\\)"),
            ((P, R, "-1/2"), ValueError, "source gamma = -1/2 is outside"),
            ((P, R, "nine tenths"), ValueError, "source gamma is the string"),
            ((P, R, None), TypeError, "source gamma is a NoneType"),
        ]
        if np.finfo(np.longdouble).nmant == np.finfo(np.float64).nmant:
            cases = [c for c in cases if "exactly" not in c[2]]
        for source, error, why in cases:
            with self.subTest(why=why), self.assertRaisesRegex(error, why):
                ttql_pair.write_pair(self.path("p.json"), source, (P, R, 0.9), layout="pymdptoolbox")
        self.assertFalse(os.path.exists(self.path("p.json")))

    def test_name(self):
        P, R = forest()
        for name in (".hidden", "a b", "", "x" * 101, 7):
            with self.subTest(name=name), self.assertRaisesRegex(ValueError, "must be 1-100 characters"):
                ttql_pair.write_pair(self.path("p.json"), (P, R, 0.9), (P, R, 0.9), layout="pymdptoolbox", name=name)

    def test_a_failed_write_leaves_the_old_file(self):
        P, R = forest()
        with open(self.path("p.json"), "w") as f:
            f.write("old")
        with self.assertRaises(ValueError):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.9), (P, R, 1.5), layout="pymdptoolbox")
        self.assertEqual(self.document("p.json"), "old")
        self.assertEqual(os.listdir(self.dir), ["p.json"])


class NormalizeTest(Workdir):
    def thirds(self):
        """Rows normalized in numpy: 3 x 0.3333333333333333 sums to 0.9999999999999999, not 1."""
        w = np.ones((1, 3, 3))
        P = w / w.sum(axis=2, keepdims=True)
        return P, np.array([[0.0], [0.5], [1.0]])

    def test_float_rows_are_rejected_without_normalize(self):
        P, R = self.thirds()
        with self.assertRaisesRegex(ValueError, "source P\\[0\\]\\[0\\] \\(state 0, action 0\\) sums to "
                                                "9999999999999999/10000000000000000 .*pass normalize=True"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox")

    def test_normalize_rescales_exactly(self):
        P, R = self.thirds()
        written = ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox",
                                       normalize=True)
        self.assertEqual(len(written.normalized_rows), 6)
        self.assertEqual(written.normalized_rows[0],
                         ttql_pair.NormalizedRow("source", 0, 0, Fraction(9999999999999999, 10**16)))
        self.assertIn('{"0": "1/3", "1": "1/3", "2": "1/3"}', self.document("p.json"))
        # ttql-certify reads the rows as they are (no --normalize): V = r + 1/2 mean(V),
        # mean(V) = 1/2 / (1 - 1/2) = 1, so V = (1/2, 1, 3/2).
        q = self.qstar(self.certify(self.path("p.json")), "source")
        self.assertEqual(q, [[Fraction(1, 2)], [Fraction(1)], [Fraction(3, 2)]])

    def test_normalize_refuses_rows_that_are_not_round_off(self):
        P, R = self.thirds()
        P[0, 1] = [0.5, 0.4, 0.0]
        with self.assertRaisesRegex(ValueError, "source P\\[0\\]\\[1\\] .* sums to 9/10 .* farther from 1 than float"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox", normalize=True)
        P[0, 1] = [0.0, 0.0, 0.0]
        with self.assertRaisesRegex(ValueError, "sums to 0"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox", normalize=True)
        with self.assertRaisesRegex(TypeError, "normalize must be True or False"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox", normalize=1)

    def test_binary_rows_need_normalize(self):
        # 0.1 + 0.9 is 1 in decimals but not in binary: the doubles' exact sum is above 1.
        P = np.array([[[0.1, 0.9], [0.0, 1.0]]])
        R = np.zeros((2, 1))
        ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox")
        with self.assertRaisesRegex(ValueError, "sums to .* not exactly 1"):
            ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox", exact="binary")
        written = ttql_pair.write_pair(self.path("p.json"), (P, R, 0.5), (P, R, 0.5), layout="pymdptoolbox",
                                       exact="binary", normalize=True)
        self.assertEqual(written.normalized_rows[0].original_sum, Fraction(0.1) + Fraction(0.9))
        with open(self.path("p.json")) as f:
            row = json.load(f)["source"]["transition"][0][0]
        self.assertEqual(sum(Fraction(v) for v in row.values()), 1)


if __name__ == "__main__":
    unittest.main()
