"""Ctrl-C in Python stops a sweep or a run as SIGINT stops the CLI's (no further trial starts,
the running ones finish), then raises KeyboardInterrupt; and the GIL is released while they work."""
import os
import signal
import subprocess
import sys
import threading
import time

import smp

SCRIPT = """
import smp, sys
print("started", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("interrupted", flush=True)
    raise
print("finished", flush=True)
"""


def interrupt(root, call, after=1.5):
    """Runs `call` in a Python subprocess, sends it SIGINT `after` s into it; returns the
    process, its output and how long it took to end after the signal (s)."""
    p = subprocess.Popen([sys.executable, "-c", SCRIPT.format(call=call)], cwd=root,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=os.environ.copy())
    assert p.stdout.readline() == "started\n"
    time.sleep(after)
    p.send_signal(signal.SIGINT)
    sent = time.monotonic()
    out, err = p.communicate(timeout=60)
    return p, out, err, time.monotonic() - sent


def test_ctrl_c_stops_a_sweep_with_keyboard_interrupt(root):
    # 400 trials of about 0.3 s each (2.4 s at most) on 2 jobs: a minute or more uninterrupted.
    p, out, err, took = interrupt(root, "smp.sweep('sweeps/dconnector_9pin_fast.yaml', jobs=2, "
                                        "trials=400)")
    assert out == "interrupted\n", err
    assert p.returncode != 0
    assert "KeyboardInterrupt" in err
    assert took < 10, f"{took:.1f} s from SIGINT to the end: the running trials only"


def test_ctrl_c_stops_a_run_with_keyboard_interrupt(root):
    # The slow DE-9 skill (about 18 s of simulated time) with no goal: it runs to its limit.
    p, out, err, took = interrupt(root, "smp.run('skills/dconnector_9pin.yaml', max_time=60, "
                                        "overrides={'goal_detection': False})", after=1.0)
    assert out == "interrupted\n", err
    assert "KeyboardInterrupt" in err
    assert took < 5


def test_the_gil_is_released_while_a_run_works(root):
    ticks = 0
    done = threading.Event()

    def work():
        smp.run(root / "skills" / "dconnector_9pin_fast.yaml",
                world=root / "worlds" / "dconnector_9pin_fast.yaml", seed=1, max_time=2.0)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():  # this thread goes on while the run works
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks > 50
