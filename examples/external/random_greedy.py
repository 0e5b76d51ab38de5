#!/usr/bin/env python3
"""A user's own allocation method for `teamtask --method external` (docs/external.md).

    python3 random_greedy.py INSTANCE OUT [SEED]

Reads a teamtask-instance/1 file, visits the tasks in a random order (seeded
by SEED, default 1) and gives each to the agent that gains most by appending
it to the end of its path at the earliest feasible time, if that gain is > 0.
The plan respects every rule of docs/spec.md §2: windows, durations, travel
time d/v, max_bundle, compatibility, return_by and the distance rounding.
It writes the plan and its objective (docs/spec.md §2) as a
teamtask-solution/1 file at OUT. Standard library only.

Tasks with a general `score` function or a moving target are refused
(exit status 2, with a message on stderr): this small example computes only
the default reward value * exp(-discount * (t - start)).
"""

import json
import math
import random
import sys
import time


def fail(message):
    print("random_greedy.py: " + message, file=sys.stderr)
    sys.exit(2)


def point(obj):
    return (float(obj["x"]), float(obj["y"]), float(obj["z"]))


class Distance:
    """Euclidean distance with the instance's benchmark rounding (docs/spec.md §1)."""

    def __init__(self, rule):
        rule = rule or {}
        self.mode = rule.get("round", "none")
        self.scale = 10.0 ** int(rule.get("decimals", 0))
        if self.mode not in ("none", "floor", "nearest"):
            fail("distance.round: expected none, floor or nearest, got %r" % self.mode)

    def __call__(self, a, b):
        d = math.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2)
        if self.mode == "none":
            return d
        scaled = d * self.scale
        r = math.floor(scaled)
        if self.mode == "nearest" and scaled - r >= 0.5:  # half away from zero (d >= 0)
            r += 1.0
        return r / self.scale


def reward(task, t):
    return task["value"] * math.exp(-task["discount"] * (t - task["start"]))


def main(argv):
    if len(argv) not in (3, 4):
        fail("usage: random_greedy.py INSTANCE OUT [SEED]")
    started = time.monotonic()
    with open(argv[1], encoding="utf-8") as f:
        inst = json.load(f)
    if inst.get("format") != "teamtask-instance/1":
        fail(argv[1] + ": format: expected \"teamtask-instance/1\"")
    seed = int(argv[3]) if len(argv) == 4 else 1
    agents = sorted(inst["agents"], key=lambda a: a["id"])
    tasks = inst["tasks"]
    for k, task in enumerate(tasks):
        if "score" in task:
            fail("tasks[%d].score: only the default exponential reward is supported" % k)
        if any(task.get(v, 0) != 0 for v in ("vx", "vy", "vz")):
            fail("tasks[%d]: moving targets are not supported" % k)
    dist = Distance(inst.get("distance"))
    path_fuel = inst["fuel_model"] == "path"
    max_bundle = inst["max_bundle"]
    compat = inst.get("compatibility")

    def can(agent, task):
        return compat is None or task["type"] in compat.get(agent["type"], [])

    starts = [point(a) for a in agents]
    homes = [point(a["return_to"]) if a.get("return_to") else point(a) for a in agents]
    plans = [[] for _ in agents]  # (task index, start time)

    order = list(range(len(tasks)))
    random.Random(seed).shuffle(order)
    for j in order:
        task = tasks[j]
        here = point(task)
        best = None
        for i, agent in enumerate(agents):
            plan = plans[i]
            if len(plan) >= max_bundle or not can(agent, task):
                continue
            if plan:
                last, t_last = plan[-1]
                prev, ready = point(tasks[last]), t_last + tasks[last]["duration"]
            else:
                prev, ready = starts[i], agent["avail"]
            t = max(task["start"], ready + dist(prev, here) / agent["velocity"])
            if t > task["end"]:
                continue
            back = agent.get("return_by")
            if back is not None and t + task["duration"] + dist(here, homes[i]) / agent["velocity"] > back:
                continue
            if path_fuel:
                fuel = dist(prev, here)
                if back is not None:
                    fuel += dist(here, homes[i]) - (dist(prev, homes[i]) if plan else 0.0)
            else:
                fuel = dist(starts[i], here)
            gain = reward(task, t) - agent["fuel"] * fuel
            if gain > 0 and (best is None or gain > best[0]):
                best = (gain, i, t)
        if best is not None:
            plans[best[1]].append((j, best[2]))

    # The objective of docs/spec.md §2, computed afresh from the plans.
    objective = 0.0
    for i, agent in enumerate(agents):
        plan = plans[i]
        objective += sum(reward(tasks[j], t) for j, t in plan)
        if not plan:
            continue
        if path_fuel:
            points = [starts[i]] + [point(tasks[j]) for j, _ in plan]
            if agent.get("return_by") is not None:
                points.append(homes[i])
            flown = sum(dist(a, b) for a, b in zip(points, points[1:]))
        else:
            flown = sum(dist(starts[i], point(tasks[j])) for j, _ in plan)
        objective -= agent["fuel"] * flown

    solution = {
        "format": "teamtask-solution/1",
        "instance": inst["name"],
        "method": "random_greedy",
        "objective": objective,
        "agents": [{"id": a["id"], "path": [tasks[j]["id"] for j, _ in plans[i]],
                    "times": [t for _, t in plans[i]]} for i, a in enumerate(agents)],
        "status": "converged",
        "bound": None,
        "stats": {"runtime_s": time.monotonic() - started},
        "options": {"seed": str(seed)},
    }
    with open(argv[2], "w", encoding="utf-8") as f:
        json.dump(solution, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv)
