#!/usr/bin/python3
"""Per-environment summary of one or more `efsim generate` output folders:
episodes, collisions, mean time taken (metrics.csv) and how often and where
the ego edged (the .hist step lines: the applied action, and the ego position
decoded from a perceived rival's observation index = ego + 4*rival + ...).

usage: edge_summary.py LABEL=DIR [LABEL=DIR ...]   (prints a Markdown table)
"""
import csv
import glob
import os
import sys
from collections import defaultdict

POS = ["before", "at", "inside", "after"]


def summarize(d):
    rows = defaultdict(lambda: {"n": 0, "coll": 0, "tt": 0.0, "edge": 0, "steps": 0, "where": defaultdict(int)})
    with open(os.path.join(d, "metrics.csv")) as f:
        for r in csv.DictReader(f):
            x = rows[r["env"]]
            x["n"] += 1
            x["coll"] += int(r["collisions"])
            x["tt"] += float(r["time_taken"])
    for path in sorted(glob.glob(os.path.join(d, "*.hist"))):
        env = None
        with open(path) as f:
            for line in f:
                t = line.split()
                if not t or t[0].startswith("#") or t[0] == "efsim-histories":
                    continue
                if t[0] == "episode":
                    env = t[1]
                    continue
                x = rows[env]
                x["steps"] += 1
                if t[0] == "edge":
                    x["edge"] += 1
                    where = POS[int(t[1].split(":")[1]) % 4] if len(t) > 1 else "?"
                    x["where"][where] += 1
    return rows


def main():
    runs = [a.split("=", 1) for a in sys.argv[1:]]
    data = [(label, summarize(d)) for label, d in runs]
    envs = sorted(set().union(*[set(r) for _, r in data]))
    head = "| env |" + "".join(f" {l}: collisions | {l}: time taken s | {l}: edge steps (where) |" for l, _ in data)
    print(head)
    print("|---|" + "---|---|---|" * len(data))
    tot = {l: [0, 0, 0.0, 0, defaultdict(int)] for l, _ in data}
    for e in envs:
        line = f"| {e} |"
        for l, r in data:
            x = r[e]
            where = ", ".join(f"{k} {v}" for k, v in sorted(x["where"].items()))
            line += f" {x['coll']}/{x['n']} | {x['tt'] / max(x['n'], 1):.2f} | {x['edge']}{' (' + where + ')' if where else ''} |"
            t = tot[l]
            t[0] += x["coll"]; t[1] += x["n"]; t[2] += x["tt"]; t[3] += x["edge"]
            for k, v in x["where"].items():
                t[4][k] += v
        print(line)
    line = "| **all** |"
    for l, _ in data:
        t = tot[l]
        where = ", ".join(f"{k} {v}" for k, v in sorted(t[4].items()))
        line += f" **{t[0]}/{t[1]}** | **{t[2] / max(t[1], 1):.2f}** | **{t[3]}**{' (' + where + ')' if where else ''} |"
    print(line)


if __name__ == "__main__":
    main()
