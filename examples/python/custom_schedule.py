"""Run the explicit evolution step by step: first the built-in annealing schedule (the mesh is
vamir.reconstruct's, bit for bit), then a schedule of one's own, and compare the two with the
metric.

    PYTHONPATH=build/python python3 examples/python/custom_schedule.py [CASE] [RES]
"""
import sys

import numpy as np

import vamir

case = sys.argv[1] if len(sys.argv) > 1 else "spheres"
res = int(sys.argv[2]) if len(sys.argv) > 2 else 24
problem = vamir.generate(case, res=res)
seed = vamir.seed(problem)


def builtin(ev):
    """The schedule vamir.reconstruct runs (paper section 5: anneal on stalls)."""
    plan = ev.schedule
    s = vamir.AnnealingSchedule(ev.alpha, ev.beta, ev.error(), **plan["annealing"])
    while ev.steps < plan["max_steps"] and s.best > plan["tolerance"]:
        smoothing = ev.steps < plan["smoothing_steps"]
        ev.alpha, ev.beta = s.alpha, (0.0 if smoothing else s.beta)
        e = ev.step()
        if smoothing:
            s.restart_from(e)
        elif e <= plan["tolerance"] or not s.next(e):
            break


def geometric(ev, sweeps=60, decay=0.97):
    """A schedule of one's own: smooth first, then decay both weights every sweep."""
    ev.beta = 0.0
    ev.step(3)
    ev.alpha, ev.beta = 0.5, 0.75
    for _ in range(sweeps):
        ev.step()
        ev.alpha, ev.beta = ev.alpha * decay, ev.beta * decay


for name, schedule in [("built-in", builtin), ("geometric", geometric)]:
    ev = vamir.Evolution(problem, seed)
    schedule(ev)
    s = vamir.score(problem, ev.mesh())
    print(f"{name:10s}: {ev.steps:3d} sweeps, E = {100 * s['e_mixed']:.5f} %, "
          f"max {100 * s['e_max']:.5f} %, {s['faces']} faces")
    if name == "built-in":
        expected = vamir.reconstruct(problem)
        same = np.array_equal(ev.mesh().points, expected.points)
        print(f"            the same mesh as vamir.reconstruct: {same}")
