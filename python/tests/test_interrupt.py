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


def test_ctrl_c_stops_a_level_set_step_within_a_second():
    """A 64^3 level-set step takes seconds (about 5 s on a loaded 2-core machine); the flag is
    read inside it, so the worker itself stops soon after the signal (measured as the wait of
    the next call, which waits for the worker), and the cancelled step is undone."""
    problem = vamir.generate("spheres", res=64)
    ev = vamir.Evolution(problem, vamir.seed(problem), strategy="levelset")
    start = time.perf_counter()
    e1 = ev.step()
    step_seconds = time.perf_counter() - start
    latencies = []
    # Signals early in a step (moves, renormalization) and in its second half (the measurement),
    # at half the first step's time rather than later: on a loaded machine a later step can be a
    # quarter faster than the first and end before the signal.
    for fraction in [0.25, 0.5]:
        timer, sent = interrupt_after(fraction * step_seconds)
        try:
            with pytest.raises(KeyboardInterrupt):
                ev.step()
        finally:
            timer.cancel()
        assert "time" in sent, "the step ended before the signal"
        assert ev.steps == 1  # waits for the worker to stop
        latencies.append(time.perf_counter() - sent["time"])
        assert ev.error() == e1, "the cancelled step changed the evolution"
    print(f"level-set step {step_seconds:.2f} s; the worker stopped "
          f"{', '.join(f'{t:.3f}' for t in latencies)} s after SIGINT")
    assert max(latencies) < 2.0
    assert ev.step() < e1 and ev.steps == 2
