#!/usr/bin/env python3
"""The best any planner could have done on a socnav_sim trace, knowing where everyone would walk.

    trace_oracle.py TRACE.jsonl --scenario FILE.yaml [--margin-m M] [--planner NAME]

For each run of the trace, a search over space and time (a grid of 2.5 cm, steps of 0.4 s) for a
route of the robot's disc from the scenario's start to within the goal tolerance that keeps off
the walls and never comes within the contact distance (plus --margin-m) of a person, at no more
than the HSR's 0.22 m/s. The people walk as the trace recorded them: the oracle knows their
future. People who do not yield walk the same whatever the robot does; an aware person in the
trace yielded to the robot that ran, which the oracle takes as given. A run's people are known
only as long as its trace lasts (until the design reached the goal or the time limit), so a
route must arrive by then.

Prints, per run, the design's contacts and arrival against the oracle's, then how many runs had
a contact-free route. It needs a built-in map (`map: rows:`); for anything it cannot score it
says why and exits 2.
"""
import argparse
import json
import math
import sys
from collections import OrderedDict

try:
    import yaml
except ImportError:  # Debian: python3-yaml (toolchain/install-deps.sh)
    yaml = None

CELL_M = 0.025
STEP_S = 0.4
MAX_SPEED_MPS = 0.22  # hal/include/socnav/hal/hsr.hpp
ROBOT_RADIUS_M = 0.215
CONTACT_M = 0.435  # the robot's radius and a person's body (hal/sim: SimPerson::kBodyRadiusM)
GOAL_TOLERANCE_M = 0.375


class Unscorable(Exception):
    pass


class Grid:
    """Rows of bits: bit i of row j is the cell whose centre is ((i + 0.5) c, (j + 0.5) c)."""

    def __init__(self, width_m, height_m, origin):
        self.ox, self.oy = origin
        self.w = int(math.ceil(width_m / CELL_M))
        self.h = int(math.ceil(height_m / CELL_M))
        self.full = (1 << self.w) - 1

    def centre(self, i, j):
        return self.ox + (i + 0.5) * CELL_M, self.oy + (j + 0.5) * CELL_M

    def cell(self, x, y):
        return int(math.floor((x - self.ox) / CELL_M)), int(math.floor((y - self.oy) / CELL_M))

    def clear_box(self, rows, x0, y0, x1, y1, radius):
        """Clears every cell whose centre lies within `radius` of the box [x0, x1] x [y0, y1]."""
        j0 = max(0, int(math.floor((y0 - radius - self.oy) / CELL_M)))
        j1 = min(self.h - 1, int(math.ceil((y1 + radius - self.oy) / CELL_M)))
        for j in range(j0, j1 + 1):
            cy = self.oy + (j + 0.5) * CELL_M
            off = max(y0 - cy, cy - y1, 0.0)
            if off > radius:
                continue
            half = math.sqrt(radius * radius - off * off)
            i0 = max(0, int(math.ceil((x0 - half - self.ox) / CELL_M - 0.5)))
            i1 = min(self.w - 1, int(math.floor((x1 + half - self.ox) / CELL_M - 0.5)))
            if i0 <= i1:
                rows[j] &= ~(((1 << (i1 - i0 + 1)) - 1) << i0)

    def clear_disc(self, rows, x, y, radius):
        self.clear_box(rows, x, y, x, y, radius)


def load_scenario(path):
    if yaml is None:
        raise Unscorable("PyYAML is missing (Debian: python3-yaml)")
    try:
        with open(path) as f:
            s = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise Unscorable(f"{path}: {e}")
    if not isinstance(s, dict) or not isinstance(s.get("map"), dict):
        raise Unscorable(f"{path}: not a scenario with a map")
    m = s["map"]
    rows = m.get("rows")
    if not isinstance(rows, list) or not rows or not all(isinstance(r, str) for r in rows):
        raise Unscorable(f"{path}: the oracle needs a built-in map (map: rows:), not a map file")
    if len({len(r) for r in rows}) != 1:
        raise Unscorable(f"{path}: map rows of different lengths")
    res = float(m.get("resolution_m", 0))
    origin = m.get("origin", [0.0, 0.0])
    if not res > 0 or not isinstance(origin, list) or len(origin) != 2:
        raise Unscorable(f"{path}: map needs resolution_m > 0 and origin [x, y]")
    origin = (float(origin[0]), float(origin[1]))

    def point(key):
        v = s.get(key)
        if isinstance(v, dict) and "cell" in v:
            i, j = v["cell"]
            return origin[0] + (math.floor(i) + 0.5) * res, origin[1] + (math.floor(j) + 0.5) * res
        if isinstance(v, dict) and "xy" in v:
            return float(v["xy"][0]), float(v["xy"][1])
        if isinstance(v, list) and len(v) == 2:
            return float(v[0]), float(v[1])
        raise Unscorable(f"{path}: {key} is neither {{cell: [i, j]}} nor [x, y]")

    return {"rows": rows, "res": res, "origin": origin, "start": point("start"),
            "goal": point("goal"), "time_limit_s": float(s.get("time_limit_s", 120.0))}


def free_rows(grid, scenario):
    """Where the robot's centre may be: its radius off every wall and off the map's edge."""
    rows = [grid.full] * grid.h
    res, (ox, oy), walls = scenario["res"], scenario["origin"], scenario["rows"]
    height = len(walls)
    for j in range(grid.h):
        for i in range(grid.w):
            x, y = grid.centre(i, j)
            if not (ox + ROBOT_RADIUS_M <= x <= ox + len(walls[0]) * res - ROBOT_RADIUS_M and
                    oy + ROBOT_RADIUS_M <= y <= oy + height * res - ROBOT_RADIUS_M):
                rows[j] &= ~(1 << i)
    for r, line in enumerate(walls):
        y0 = oy + (height - 1 - r) * res  # the top row first
        for c, ch in enumerate(line):
            if ch == "#":
                grid.clear_box(rows, ox + c * res, y0, ox + (c + 1) * res, y0 + res, ROBOT_RADIUS_M)
    return rows


def dilate(grid, rows, reach_cells):
    """Every cell within `reach_cells` of a set one: where the robot can be a step later."""
    widths = {}
    r = int(math.floor(reach_cells))
    for dy in range(-r, r + 1):
        widths[dy] = int(math.floor(math.sqrt(max(0.0, reach_cells * reach_cells - dy * dy))))
    spread = {0: rows}
    for w in range(1, max(widths.values()) + 1):
        prev = spread[w - 1]
        spread[w] = [((v << 1) | v | (v >> 1)) & grid.full for v in prev]
    out = [0] * grid.h
    for dy, w in widths.items():
        src = spread[w]
        for j in range(max(0, dy), min(grid.h, grid.h + dy)):
            out[j] |= src[j - dy]
    return out


def read_runs(path, planner):
    runs = OrderedDict()
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                try:
                    c = json.loads(line)
                    key = (c.get("planner", "default"), int(c["run"]))
                    people = [(float(p["x"]), float(p["y"])) for p in c["people"]]
                    t = float(c["t_s"])
                    contacts = int(c["contacts_robot"]) + int(c["contacts_walker"])
                    reached = bool(c["reached_goal"])
                except (ValueError, KeyError, TypeError) as e:
                    raise Unscorable(f"{path}:{n}: not a trace cycle ({e})")
                if planner is not None and key[0] != planner:
                    continue
                r = runs.setdefault(key, {"seed": c.get("seed"), "t": [], "people": [],
                                          "contacts": 0, "arrival_s": None})
                last = r["t"][-1] if r["t"] else 0.0
                if r["t"] and t <= last:
                    raise Unscorable(f"{path}:{n}: run {key[1]} goes back in time")
                # Each search step checks the people recorded within it: a gap longer than a
                # step (a missing cycle, the run's start cut off) would leave them unchecked.
                if t - last > STEP_S + 1e-9:
                    raise Unscorable(f"{path}:{n}: run {key[1]} has no cycle for {t - last:.2f} s "
                                     f"(at most {STEP_S} s between cycles)")
                r["t"].append(t)
                r["people"].append(people)
                r["contacts"] += contacts
                if reached and r["arrival_s"] is None:
                    r["arrival_s"] = t
    except OSError as e:
        raise Unscorable(str(e))
    if not runs:
        raise Unscorable(f"{path}: no cycles" + (f" of planner {planner}" if planner else ""))
    return runs


def oracle_arrival(grid, free, scenario, run, margin_m):
    """The earliest time a contact-free route reaches the goal, or None within the trace."""
    reach = MAX_SPEED_MPS * STEP_S / CELL_M
    # Within a step the robot is at most half a step's travel from the cell it is counted in, and
    # the people are checked at each of the trace's samples in the step.
    keep_off = CONTACT_M + margin_m + 0.5 * MAX_SPEED_MPS * STEP_S
    i, j = grid.cell(*scenario["start"])
    rows = [0] * grid.h
    if not (0 <= j < grid.h and 0 <= i < grid.w) or not (free[j] >> i) & 1:
        raise Unscorable("the start is not free for the robot's disc")
    rows[j] = 1 << i
    gx, gy = scenario["goal"]
    goal = [0] * grid.h
    for jj in range(grid.h):
        for ii in range(grid.w):
            x, y = grid.centre(ii, jj)
            if (x - gx) ** 2 + (y - gy) ** 2 <= GOAL_TOLERANCE_M ** 2:
                goal[jj] |= 1 << ii
    times, people = run["t"], run["people"]
    end_s = min(times[-1], scenario["time_limit_s"])
    k = 0
    steps = int(end_s / STEP_S + 1e-9)
    for step in range(1, steps + 1):
        t = step * STEP_S
        rows = [a & b for a, b in zip(dilate(grid, rows, reach), free)]
        while k < len(times) and times[k] < t - 0.5 * STEP_S - 1e-9:
            k += 1
        q = k
        while q < len(times) and times[q] <= t + 0.5 * STEP_S + 1e-9:
            for (x, y) in people[q]:
                grid.clear_disc(rows, x, y, keep_off)
            q += 1
        if any(a & b for a, b in zip(rows, goal)):
            return t
        if not any(rows):
            return None
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("trace")
    ap.add_argument("--scenario", required=True, help="the scenario file the trace ran")
    ap.add_argument("--margin-m", type=float, default=0.0,
                    help="kept off people beyond the contact distance (default 0)")
    ap.add_argument("--planner", default="default",
                    help="the trace's planner to read (default: default)")
    a = ap.parse_args()
    try:
        if not a.margin_m >= 0:
            raise Unscorable("--margin-m must be 0 or more")
        scenario = load_scenario(a.scenario)
        runs = read_runs(a.trace, a.planner)
        grid = Grid(len(scenario["rows"][0]) * scenario["res"],
                    len(scenario["rows"]) * scenario["res"], scenario["origin"])
        free = free_rows(grid, scenario)
        print(" run  seed  contacts  reached_s  oracle_s")
        feasible = clean = 0
        arrivals = []
        for (planner, run), r in runs.items():
            arrival = oracle_arrival(grid, free, scenario, r, a.margin_m)
            feasible += arrival is not None
            clean += r["contacts"] == 0 and r["arrival_s"] is not None
            if arrival is not None:
                arrivals.append(arrival)
            show = lambda v: "-" if v is None else f"{v:.1f}"
            print(f"{run:4d} {str(r['seed']):>5} {r['contacts']:9d} {show(r['arrival_s']):>10} "
                  f"{show(arrival):>9}")
        n = len(runs)
        mean = f", arriving after {sum(arrivals) / len(arrivals):.1f} s on average" if arrivals else ""
        print(f"oracle: a route with no contact (margin {a.margin_m:.2f} m) in {feasible} of {n} runs"
              f"{mean}; the planner reached the goal without a contact in {clean}")
    except Unscorable as e:
        print(f"trace_oracle: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
