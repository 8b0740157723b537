#!/usr/bin/env python3
"""trace_oracle.py on hand-made traces in a corridor one planning cell wide, whose answers are
known: nobody about, the route takes the corridor's length at the HSR's speed; a person standing
in it for good leaves no route; one who leaves after 30 s lets the robot through after that; and
what it cannot score it refuses.

    check_trace_oracle.py TRACE_ORACLE.py WORK_DIR
"""
import json
import os
import re
import subprocess
import sys

SCENARIO = """name: corridor
map:
  resolution_m: 0.75
  rows:
    - "#######"
    - "......."
    - "#######"
start: {cell: [0, 1]}
goal: {cell: [6, 1]}
time_limit_s: 60
"""


def write_trace(path, people_at):
    with open(path, "w") as f:
        for k in range(1, 601):
            t = round(k * 0.1, 1)
            cycle = {"planner": "default", "run": 0, "seed": 1, "t_s": t,
                     "robot": {"x": 0.375, "y": 1.125, "yaw": 0.0, "v": 0.0},
                     "people": [{"id": n, "x": x, "y": y, "aware_true": False, "aware_est": False}
                                for n, (x, y) in enumerate(people_at(t))],
                     "contacts_robot": 0, "contacts_walker": 0, "reached_goal": False}
            f.write(json.dumps(cycle) + "\n")


def oracle(script, trace, scenario):
    p = subprocess.run([sys.executable, script, trace, "--scenario", scenario],
                       capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def arrival(out):
    m = re.search(r"^\s+0\s+1\s+0\s+-\s+(\S+)$", out, re.M)
    assert m, out
    return None if m.group(1) == "-" else float(m.group(1))


def main():
    script, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    scenario = os.path.join(work, "corridor.yaml")
    with open(scenario, "w") as f:
        f.write(SCENARIO)
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    trace = os.path.join(work, "trace.jsonl")
    # Nobody about: 4.125 m from the start to the goal's edge, at 0.22 m/s at most.
    write_trace(trace, lambda t: [])
    rc, out, err = oracle(script, trace, scenario)
    a = arrival(out) if rc == 0 else None
    check(rc == 0 and a is not None and 4.125 / 0.22 <= a <= 25.0, f"empty corridor: {out}{err}")
    check("in 1 of 1 runs" in out, f"empty corridor summary: {out}")
    # Someone standing in the corridor's middle throughout: no way past.
    write_trace(trace, lambda t: [(2.6, 1.125)])
    rc, out, err = oracle(script, trace, scenario)
    check(rc == 0 and arrival(out) is None and "in 0 of 1 runs" in out, f"blocked: {out}{err}")
    # Gone after 30 s (off the map): through after it, the last 2.4 m or so at full speed.
    write_trace(trace, lambda t: [(2.6, 1.125) if t < 30.0 else (2.6, 20.0)])
    rc, out, err = oracle(script, trace, scenario)
    a = arrival(out) if rc == 0 else None
    check(a is not None and 38.0 <= a <= 46.0, f"cleared at 30 s: {out}{err}")
    # What it cannot score: a cut-off line, a map file.
    with open(trace, "a") as f:
        f.write('{"run": 0, "t_s": 60.1, "peo')
    rc, out, err = oracle(script, trace, scenario)
    check(rc == 2 and "not a trace cycle" in err, f"cut-off line: {rc} {err}")
    # A run whose first second is missing: the people then were never seen, so not scored.
    write_trace(trace, lambda t: [])
    with open(trace) as f:
        lines = f.readlines()
    with open(trace, "w") as f:
        f.writelines(lines[10:])
    rc, out, err = oracle(script, trace, scenario)
    check(rc == 2 and "has no cycle" in err, f"missing cycles: {rc} {err}")
    write_trace(trace, lambda t: [])
    with open(scenario, "w") as f:
        f.write("name: m\nmap: {file: depot.yaml}\nstart: [0, 0]\ngoal: [1, 1]\n")
    rc, out, err = oracle(script, trace, scenario)
    check(rc == 2 and "built-in map" in err, f"map file: {rc} {err}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
