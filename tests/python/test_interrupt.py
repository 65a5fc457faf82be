"""Ctrl+C (SIGINT) raises KeyboardInterrupt in a long approximate / simulate within a second
(the process then exits once the abandoned worker reaches its next progress poll)."""

import os
import signal
import subprocess
import sys
import time

import pytest

SCRIPT = """
import sys, time, ssv
print("start", flush=True)
t = time.monotonic()
try:
    if sys.argv[1] == "approximate":
        ssv.approximate(sys.argv[2], method="medial", grid=int(sys.argv[3]))
    else:
        ssv.simulate("pile250", 60.0, cache="")
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", time.time(), flush=True)
"""


@pytest.mark.parametrize("what", ["approximate", "simulate"])
def test_sigint_raises_keyboardinterrupt_within_a_second(meshes, what):
    args = [sys.executable, "-c", SCRIPT, what, str(meshes / "armadillo.off"), "512"]
    p = subprocess.Popen(args, stdout=subprocess.PIPE, text=True, env=os.environ.copy())
    assert p.stdout.readline().strip() == "start"
    time.sleep(3.0)  # well inside the long call
    sent = time.time()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)  # the abandoned worker ends at its next poll
    word, caught = out.split()
    assert word == "interrupted"
    waited = float(caught) - sent
    assert 0.0 <= waited < 1.0, f"KeyboardInterrupt took {waited:.2f} s"
