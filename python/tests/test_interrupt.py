"""Ctrl-C during a long run: KeyboardInterrupt within a second of the signal (asserted below 2 s
so that a loaded machine does not fail the test), and the module usable afterwards."""
import os
import signal
import threading
import time

import pytest

import vamir


def interrupt_after(seconds):
    sent = {}

    def send():
        sent["time"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, send)
    timer.start()
    return timer, sent


def test_ctrl_c_stops_a_64_cube_run():
    problem = vamir.generate("spheres", res=64)
    timer, sent = interrupt_after(2.0)
    try:
        with pytest.raises(KeyboardInterrupt):
            vamir.reconstruct(problem)
        stopped = time.perf_counter()
    finally:
        timer.cancel()
    assert "time" in sent, "the run ended before the signal"
    print(f"KeyboardInterrupt {stopped - sent['time']:.3f} s after SIGINT")
    assert stopped - sent["time"] < 2.0
    # Python's own handler is back: a Ctrl-C outside a run interrupts as usual.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
    # And the module still works.
    assert vamir.reconstruct(vamir.generate("spheres", res=6), max_sweeps=2).report["faces"] > 0


def test_ctrl_c_stops_evolution_steps():
    problem = vamir.generate("spheres", res=40)
    ev = vamir.Evolution(problem, vamir.seed(problem))
    timer, sent = interrupt_after(1.0)
    try:
        with pytest.raises(KeyboardInterrupt):
            ev.step(1000)
        stopped = time.perf_counter()
    finally:
        timer.cancel()
    assert "time" in sent and stopped - sent["time"] < 2.0
