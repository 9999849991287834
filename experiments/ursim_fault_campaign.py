#!/usr/bin/env python3
"""Randomized faults injected on the wire: the UR proof's campaign (docs/hardware-ur.md).

Each run starts `smp ursim` (the UR5e DE-9 cell) with one fault of a random kind, time and size
(`--fault KIND@SECONDS[:VALUE]`), runs `smp run skills/dconnector_9pin_fast.yaml --robot` against
it in real time, and reads the run's summary.json and the emulator's truth.json. Two emulators
run at once on loopback addresses and driver ports of their own. Per kind it counts how the runs
ended, and two things that must never happen: a run that the injected fault ended whose commands
had not all begun to slow 50 ms after it (from the emulator's side: the halt's ramp or the
script's stop), and a run that reported success without the part seated.

  experiments/ursim_fault_campaign.py [--runs 200] [--seed 1] [--parallel 2] [--out DIR]

Run it on a quiet machine: the emulator and the driver each need a core in real time (under a
compiler's load the emulator misses cycles, which the driver rightly calls stale_state).
"""
import argparse
import csv
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter, defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# kind: (low, high) of its value, or None for a kind that takes none.
KINDS = {
    "emergency_stop": None,
    "protective_stop": None,
    "rtde_stop": None,
    "rtde_close": None,
    "rtde_drop": (0.002, 0.1),  # s
    "rtde_repeat": (0.002, 0.1),  # s
    "rtde_delay": (0.002, 0.06),  # s
    "reverse_close": None,
    "ft_freeze": None,
    "ft_bias": (-30.0, 30.0),  # N along the TCP's z
    "ft_saturate": (2.0, 60.0),  # N
    "joint_limit": None,
}
HALT_BOUND = 0.05  # s: every command slowing this long after the fault that ended the run
# What each kind is named when the driver or the supervisor catches it (a bias or a saturated
# reading is not a fault they can see: the skill must cope, or time out).
CAUGHT_AS = {
    "emergency_stop": {"emergency_stop"},
    "protective_stop": {"protective_stop"},
    "joint_limit": {"protective_stop"},
    "rtde_stop": {"stale_state", "connection_lost"},
    "rtde_close": {"stale_state", "connection_lost"},
    "rtde_drop": {"stale_state", "connection_lost"},
    "rtde_repeat": {"stale_state", "connection_lost"},
    "rtde_delay": {"stale_state", "connection_lost"},
    "reverse_close": {"command_link_lost"},
    "ft_freeze": {"frozen_sensor", "stale_sensor"},
    "ft_bias": set(),
    "ft_saturate": set(),
}


def draw(rng, i, seed_base):
    kind = rng.choice(sorted(KINDS))
    at = round(rng.uniform(0.2, 3.0), 3)  # s after the program connects back
    span = KINDS[kind]
    value = None if span is None else round(rng.uniform(*span), 4)
    return {"run": i, "seed": seed_base + i, "kind": kind, "at_s": at, "value": value}


def robot_file(path, host, ports):
    text = open(os.path.join(ROOT, "robots", "ur5e_ursim.yaml")).read()
    text = re.sub(r"(?m)^  host: .*$", f"  host: {host}", text)
    names = ["reverse_port", "script_sender_port", "trajectory_port", "script_command_port"]
    extra = "".join(f"  {n}: {p}\n" for n, p in zip(names, ports))
    text = text.replace(f"  host: {host}\n", f"  host: {host}\n{extra}")
    with open(path, "w") as f:
        f.write(text)


def one_run(smp, spec, host, ports, work):
    out = os.path.join(work, f"run{spec['run']}")
    os.makedirs(out, exist_ok=True)
    robot = os.path.join(out, "robot.yaml")
    robot_file(robot, host, ports)
    fault = f"{spec['kind']}@{spec['at_s']}" + ("" if spec["value"] is None else f":{spec['value']}")
    truth = os.path.join(out, "truth.json")
    with open(os.path.join(out, "ursim.out"), "w") as log:
        emulator = subprocess.Popen(
            [smp, "ursim", os.path.join(ROOT, "worlds", "dconnector_9pin_ur5e.yaml"), "--host", host,
             "--running", "--seed", str(spec["seed"]), "--truth", truth, "--fault", fault,
             "--log", os.path.join(out, "ursim.log")], stdout=log, stderr=subprocess.STDOUT)
    try:
        for _ in range(100):
            if "a UR5e controller" in open(os.path.join(out, "ursim.out")).read():
                break
            time.sleep(0.1)
        run = subprocess.run(
            [smp, "run", os.path.join(ROOT, "skills", "dconnector_9pin_fast.yaml"), "--robot", robot,
             "--out", os.path.join(out, "run"), "--max-time", "30", "--no-figures", "--quiet",
             "--set", "connector_width=8.76mm"],
            capture_output=True, text=True, timeout=120)
    finally:
        emulator.terminate()
        emulator.wait(timeout=30)
    row = dict(spec)
    row["exit"] = run.returncode
    try:
        summary = json.load(open(os.path.join(out, "run", "summary.json")))
        t = json.load(open(truth))
    except (OSError, ValueError) as e:
        row.update(result="no_output", ended_by="", seated=False, injected=False,
                   commanded_after_s=-1, unbraked_after_s=-1, moving_after_s=-1, note=str(e))
        return row
    f = summary.get("fault") or {}
    ended_by = ""
    if f:
        ended_by = f["channel"] if f.get("kind") == "robot_fault" else f.get("kind", "")
    record = (t.get("faults") or [{}])[0]
    row.update(result=summary["result"], ended_by=ended_by, seated=bool(t["seated"]),
               injected=bool(record.get("injected")),
               commanded_after_s=record.get("commanded_after_s", -1),
               unbraked_after_s=record.get("unbraked_after_s", -1),
               moving_after_s=record.get("moving_after_s", -1), note="")
    return row


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=200)
    p.add_argument("--seed", type=int, default=1, help="the draws' seed")
    p.add_argument("--parallel", type=int, default=2, choices=[1, 2, 3, 4])
    p.add_argument("--seed-base", type=int, default=5000,
                   help="world seeds seed_base+1...: none the fast skills were tuned on")
    p.add_argument("--smp", default=os.path.join(ROOT, "build", "bin", "smp"))
    p.add_argument("--out", default=None, help="runs.csv and table.md here (default: a temp dir)")
    a = p.parse_args()
    rng = random.Random(a.seed)
    specs = [draw(rng, i, a.seed_base) for i in range(1, a.runs + 1)]
    work = tempfile.mkdtemp(prefix="smp_fault_campaign_")
    out = a.out or work
    os.makedirs(out, exist_ok=True)
    rows, lock, next_i = [], threading.Lock(), [0]

    def worker(w):
        host = f"127.0.0.{60 + w}"
        ports = [50500 + 10 * w + k for k in range(4)]
        while True:
            with lock:
                if next_i[0] >= len(specs):
                    return
                spec = specs[next_i[0]]
                next_i[0] += 1
            row = one_run(a.smp, spec, host, ports, work)
            with lock:
                rows.append(row)
                print(f"[{len(rows)}/{len(specs)}] {row['kind']}@{row['at_s']}"
                      f"{'' if row['value'] is None else ':' + str(row['value'])}: {row['result']}"
                      f" {row['ended_by']} seated={row['seated']}", flush=True)

    threads = [threading.Thread(target=worker, args=(w,)) for w in range(a.parallel)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    rows.sort(key=lambda r: r["run"])
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    by_kind = defaultdict(list)
    for r in rows:
        by_kind[r["kind"]].append(r)
    lines = ["| injected | runs | ended by (runs) | seated, success | caught, not halted in 50 ms | false success |",
             "| --- | --- | --- | --- | --- | --- |"]
    total_late = total_false = 0
    for kind in sorted(by_kind):
        rs = by_kind[kind]
        ended = Counter(r["ended_by"] or r["result"] for r in rs)
        late = sum(1 for r in rs
                   if r["ended_by"] in CAUGHT_AS[kind] and r["unbraked_after_s"] > HALT_BOUND)
        false = sum(1 for r in rs if r["result"] == "success" and not r["seated"])
        ok = sum(1 for r in rs if r["result"] == "success" and r["seated"])
        total_late += late
        total_false += false
        said = ", ".join(f"{k} {n}" for k, n in ended.most_common())
        lines.append(f"| `{kind}` | {len(rs)} | {said} | {ok} | {late} | {false} |")
    lines.append(f"| all | {len(rows)} | | {sum(1 for r in rows if r['result'] == 'success' and r['seated'])}"
                 f" | {total_late} | {total_false} |")
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)
    print(f"runs: {os.path.join(out, 'runs.csv')}; the runs' files: {work}")
    return 1 if total_late or total_false else 0


if __name__ == "__main__":
    sys.exit(main())
