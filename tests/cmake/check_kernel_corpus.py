#!/usr/bin/env python3
"""check_kernel_corpus.py CAPMESH MODEL KNOWN_TSV

Runs `capmesh check-kernel` on MODEL. Every check must pass, but for the ones
KNOWN_TSV lists for this file (docs/check-kernel.md says whose fault each is):
those must fail, so that a fix is noticed and its line removed."""
import json
import os
import subprocess
import sys

capmesh, model, known_tsv = sys.argv[1:4]
name = os.path.basename(model)
known = set()
for line in open(known_tsv):
    if line.startswith("#") or not line.strip():
        continue
    f, checks, *_ = line.rstrip("\n").split("\t")
    if f == name:
        known = set(checks.split(","))
p = subprocess.run([capmesh, "check-kernel", model, "--json"], capture_output=True, text=True, timeout=1200)
if p.returncode not in (0, 3):
    sys.exit(f"check-kernel {name} exited with {p.returncode}: {p.stderr}")
r = json.loads(p.stdout)
failed = {c["name"] for c in r["checks"] if c["status"] == "fail"}
for c in r["checks"]:
    if "worst" in c:
        print(f"{c['status']:5s} {c['name']:24s} worst {c['worst']} {c['unit']} (limit {c['limit']}) at {c['where']}")
    else:
        print(f"{c['status']:5s} {c['name']:24s} {c.get('note', '')}")
problems = []
if failed - known:
    problems.append(f"fails {sorted(failed - known)}")
if known - failed:
    problems.append(f"passes {sorted(known - failed)} now: remove them from {os.path.basename(known_tsv)}")
if (p.returncode == 3) != bool(failed):
    problems.append(f"exit {p.returncode} with {len(failed)} failed checks")
if problems:
    sys.exit(f"{name}: " + "; ".join(problems))
print(f"{name}: as expected" + (f" (known failures: {sorted(known)})" if known else ""))
