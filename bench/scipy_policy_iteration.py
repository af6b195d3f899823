#!/usr/bin/env python3
"""Plain (uncertified) policy iteration of both MDPs of a ttql-mdp-pair/1 file with scipy.sparse:
the baseline docs/benchmarks.md compares the certified run with. Parse included; no bound.

Usage: scipy_policy_iteration.py PAIR.json      (Debian: python3-scipy)
Prints one line per phase (wall seconds) and the number of policy-iteration steps per MDP."""
import json
import sys
import time
from array import array
from fractions import Fraction

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def number(x):
    # Decimal and "P/Q" strings as the nearest double (this baseline makes no exactness claim).
    return float(Fraction(x)) if isinstance(x, str) else float(x)


def compact_row(pairs):
    # Called for every JSON object; sparse rows {"state": probability} become two flat arrays
    # at once, so the parse holds no dict per row (10^6-state files have 8*10^6 rows).
    if pairs and all(k.isdigit() for k, _ in pairs):
        return (array('q', (int(k) for k, _ in pairs)), array('d', (number(v) for _, v in pairs)))
    return dict(pairs)


def to_matrix(mdp, states, actions):
    indptr, cols, vals = array('q', [0]), array('q'), array('d')
    for s_rows in mdp["transition"]:
        for row in s_rows:
            if isinstance(row, tuple):
                cols.extend(row[0]); vals.extend(row[1])
            else:  # dense row
                for j, p in enumerate(row):
                    if number(p) != 0:
                        cols.append(j); vals.append(number(p))
            indptr.append(len(cols))
    P = sp.csr_matrix((np.frombuffer(vals, dtype=float), np.frombuffer(cols, dtype=np.int64),
                       np.frombuffer(indptr, dtype=np.int64)), shape=(states * actions, states))
    r = np.array([number(x) for row in mdp["reward"] for x in row])
    return P, r, number(mdp["gamma"])


def policy_iteration(P, r, gamma, states, actions):
    policy = np.zeros(states, dtype=np.int64)
    v = np.zeros(states)
    for step in range(1, 1000):
        rows = np.arange(states) * actions + policy
        A = sp.identity(states, format="csr") - gamma * P[rows]
        v, info = spla.bicgstab(A, r[rows], x0=v, tol=1e-12, atol=0.0)
        if info != 0:
            v = spla.spsolve(A.tocsc(), r[rows])
        q = (r + gamma * (P @ v)).reshape(states, actions)
        better = q.argmax(axis=1)
        keep = q[np.arange(states), policy] >= q[np.arange(states), better] - 1e-12 * (1 + abs(q).max())
        if keep.all():
            return v, step
        policy = np.where(keep, policy, better)
    return v, step


def main():
    t0 = time.perf_counter()
    with open(sys.argv[1]) as f:
        doc = json.load(f, object_pairs_hook=compact_row)
    t1 = time.perf_counter()
    print(f"parse: {t1 - t0:.2f} s")
    states, actions = len(doc["source"]["reward"]), len(doc["source"]["reward"][0])
    total = t1 - t0
    for side in ("source", "target"):
        ta = time.perf_counter()
        P, r, gamma = to_matrix(doc[side], states, actions)
        tb = time.perf_counter()
        _, steps = policy_iteration(P, r, gamma, states, actions)
        tc = time.perf_counter()
        print(f"{side}: matrix {tb - ta:.2f} s, policy iteration {tc - tb:.2f} s ({steps} steps)")
        total += tc - ta
    print(f"total: {total:.2f} s")


if __name__ == "__main__":
    main()
