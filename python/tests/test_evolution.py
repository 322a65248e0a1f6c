"""vamir.Evolution: a script that follows the built-in schedule gets reconstruct's mesh bit for
bit, for the explicit strategy and the level set; another schedule gives another mesh."""
import numpy as np
import pytest

import vamir


def builtin_schedule(ev):
    """The loop reconstruct runs (api/evolution.h), written with the module's pieces."""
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
    return ev.mesh()


def same_mesh(a, b):
    return all(getattr(a, k).shape == getattr(b, k).shape and
               getattr(a, k).tobytes() == getattr(b, k).tobytes()
               for k in ["points", "faces", "front", "back"])


@pytest.fixture(scope="module")
def spheres():
    return vamir.generate("spheres", res=20)


def test_builtin_schedule_reproduces_reconstruct_explicit(spheres):
    expected = vamir.reconstruct(spheres)
    ev = vamir.Evolution(spheres, vamir.seed(spheres))
    assert ev.schedule["smoothing_steps"] == 3
    mesh = builtin_schedule(ev)
    assert ev.steps == expected.report["iterations"]
    assert same_mesh(mesh, expected)
    assert vamir.score(spheres, mesh) == vamir.score(spheres, expected)


def test_builtin_schedule_reproduces_reconstruct_levelset():
    problem = vamir.generate("junction", res=24)
    expected = vamir.reconstruct(problem, strategy="levelset", max_sweeps=30)
    ev = vamir.Evolution(problem, vamir.seed(problem), strategy="levelset", max_sweeps=30)
    assert ev.tau is None and ev.schedule["smoothing_steps"] == 0
    mesh = builtin_schedule(ev)
    assert ev.steps == expected.report["iterations"]
    assert same_mesh(mesh, expected)
    with pytest.raises(ValueError, match="tau"):
        ev.tau = 0.5


def test_another_schedule_changes_the_mesh(spheres):
    expected = vamir.reconstruct(spheres)
    ev = vamir.Evolution(spheres, vamir.seed(spheres))
    # Constant weights, no smoothing-only start, as many sweeps as the built-in run.
    ev.alpha, ev.beta = 0.3, 0.9
    ev.step(expected.report["iterations"])
    assert ev.steps == expected.report["iterations"]
    mesh = ev.mesh()
    assert not same_mesh(mesh, expected)
    s = vamir.score(spheres, mesh)
    assert s["open_edges"] == 0 and s["e_mixed"] < 0.05
    assert abs(ev.error() - s["e_mixed"]) < 1e-9


def test_parameters_between_steps(spheres):
    ev = vamir.Evolution(spheres, vamir.seed(spheres, D=3), alpha=0.2)
    assert ev.alpha == 0.2 and ev.beta == pytest.approx(0.3)
    assert ev.schedule["alpha"] == 0.2
    e0 = ev.error()
    ev.step(4)
    ev.step(2)
    assert ev.steps == 6 and ev.error() < e0
    with pytest.raises(ValueError, match="alpha"):
        ev.alpha = -1.0
    with pytest.raises(ValueError):
        vamir.Evolution(spheres, vamir.seed(spheres), strategy="plic")
    with pytest.raises(TypeError):
        vamir.Evolution(spheres, vamir.seed(spheres), D=4)


def steps_with_tau(problem, changes, steps):
    """An explicit evolution of `steps` steps with the default schedule's first weights; before
    step k (0-based) tau is set to each value of changes.get(k, []) in turn. Returns the meshes
    after every step."""
    ev = vamir.Evolution(problem, vamir.seed(problem))
    meshes = []
    for k in range(steps):
        for tau in changes.get(k, []):
            ev.tau = tau
        ev.beta = 0.0 if ev.steps < ev.schedule["smoothing_steps"] else ev.schedule["beta"]
        ev.step()
        meshes.append(ev.mesh())
    return ev, meshes


def test_tau_change_keeps_the_evolution(spheres):
    interval = vamir.Evolution(spheres, vamir.seed(spheres)).schedule["subdivision_interval"]
    assert interval == 10
    steps = 2 * interval + 2
    default = vamir.Evolution(spheres, vamir.seed(spheres)).tau
    _, unchanged = steps_with_tau(spheres, {}, steps)
    # Set to its own value, or changed and changed back before the next subdivision pass: the
    # same evolution bit for bit (the sweep count keying the random choices goes on).
    _, same = steps_with_tau(spheres, {2: [default], 4: [0.05], 7: [default]}, steps)
    assert all(same_mesh(a, b) for a, b in zip(same, unchanged))
    # A finer tau kept from step 4: steps up to the next pass (the one before step `interval`
    # runs) are those of the unchanged evolution, so its random choices have not restarted; from
    # that pass on the mesh is finer.
    ev, finer = steps_with_tau(spheres, {4: [0.05]}, steps)
    assert ev.tau == 0.05 and ev.steps == steps
    assert all(same_mesh(finer[k], unchanged[k]) for k in range(interval))
    assert len(finer[interval].faces) > len(unchanged[interval].faces)
    s = vamir.score(spheres, ev.mesh())
    assert s["open_edges"] == 0
    assert abs(ev.error() - s["e_mixed"]) < 1e-9  # the incremental volumes carried over
    with pytest.raises(ValueError, match="tau"):
        ev.tau = 0.0
    with pytest.raises(ValueError, match="tau"):
        ev.tau = float("nan")
    assert ev.tau == 0.05
