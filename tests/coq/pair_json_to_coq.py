#!/usr/bin/env python3
"""Writes the two MDPs of a ttql-mdp-pair/1 file as QBellman.mdpQ rational lists (M1, M2):
an oracle for the data of a generated pair.v that shares no code with ttql-certify (Python's
own JSON reader and Fraction, the rules of docs/input-format.md). Usage: pair_json_to_coq.py PAIR.json"""
import json
import sys
from fractions import Fraction


def number(x):
    return Fraction(x)  # every JSON number or string arrives as its text (parse_* below)


def q(x):
    return "(%d # %d)" % (x.numerator, x.denominator)


def row(r, n_states):
    if isinstance(r, dict):
        dense = [Fraction(0)] * n_states
        for k, v in r.items():
            dense[int(k)] = number(v)
        return dense
    return [number(v) for v in r]


def mdp(name, m, n_states):
    trans = "[" + ";\n  ".join("[" + "; ".join("[" + "; ".join(q(p) for p in row(r, n_states)) + "]" for r in rows) + "]"
                               for rows in m["transition"]) + "]"
    reward = "[" + "; ".join("[" + "; ".join(q(number(v)) for v in rs) + "]" for rs in m["reward"]) + "]"
    n_actions = len(m["reward"][0])
    return ("Definition %s : mdpQ := {| q_states := %d; q_actions := %d;\n  q_trans := %s;\n  q_reward := %s;\n"
            "  q_discount := %s |}.\n" % (name, n_states, n_actions, trans, reward, q(number(m["gamma"]))))


def main():
    with open(sys.argv[1]) as f:
        doc = json.load(f, parse_float=str, parse_int=str)
    n_states = len(doc["source"]["reward"])
    print("From Coq Require Import QArith List.\nFrom TTQL Require Import QBellman.\nImport ListNotations.\n")
    print(mdp("M1", doc["source"], n_states))
    print(mdp("M2", doc["target"], n_states))


main()
