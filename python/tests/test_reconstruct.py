"""vamir.reconstruct against the CLI on spheres 32^3: the same mesh bit for bit and the same
report; the metric's per-cell volumes; options, progress and comparison."""
import filecmp
import json
import os
import subprocess
import time

import numpy as np
import pytest

import vamir

SCORE_KEYS = ["e_mixed", "e_max", "e_all", "partition_defect", "open_edges", "crack_measure",
              "mixed_cells", "faces", "vertices", "materials"]


def test_same_mesh_bit_for_bit_as_the_cli(spheres32):
    mine, theirs = spheres32["mesh"], vamir.read_reconstruction(spheres32["cli_mesh"])
    assert mine.points.dtype == np.float64 and mine.points.shape[1] == 3
    assert mine.faces.shape == (len(mine.front), 3)
    for name in ["points", "faces", "front", "back"]:
        a, b = getattr(mine, name), getattr(theirs, name)
        assert a.shape == b.shape and a.tobytes() == b.tobytes(), name
    assert mine.material_names == theirs.material_names
    # Written by the module, the file is the CLI's byte for byte.
    path = str(spheres32["directory"] / "module.vtp")
    mine.write(path)
    assert filecmp.cmp(path, spheres32["cli_mesh"], shallow=False)


def test_same_report_as_the_cli(spheres32):
    mine, theirs = spheres32["mesh"].report, spheres32["cli_report"]
    for key in SCORE_KEYS + ["strategy", "iterations", "mean_normal_angle",
                             "seed_mean_normal_angle", "seed", "parameters"]:
        assert mine[key] == theirs[key], key
    assert set(theirs["seconds"]) - {"read", "write"} == set(mine["seconds"])
    scored = vamir.score(spheres32["problem"], vamir.read_reconstruction(spheres32["cli_mesh"]))
    assert {k: scored[k] for k in SCORE_KEYS} == {k: theirs[k] for k in SCORE_KEYS}


def test_per_cell_volumes_sum_to_the_cell_volumes(spheres32):
    problem, mesh = spheres32["problem"], spheres32["mesh"]
    s = vamir.score(problem, mesh, per_cell=True)
    volumes, cell_volumes = s["volumes"], problem.cell_volumes()
    materials = len(problem.material_names)
    assert volumes.shape == (materials,) + problem.shape
    assert np.max(np.abs(volumes.sum(axis=0) - cell_volumes)) <= 1e-12
    # The per-cell error is the metric's: its max is e_max, its mean over the mixed cells E,
    # and it is what the CLI's file carries on each face.
    error = np.abs(volumes / cell_volumes - problem.fractions).max(axis=0)
    assert np.allclose(error, s["cell_error"], rtol=0, atol=1e-12)
    assert s["cell_error"].max() == s["e_max"]
    mixed = (problem.fractions > 1e-6).sum(axis=0) > 1  # limits.h: mixed_threshold
    assert mixed.sum() == s["mixed_cells"]
    assert abs(s["cell_error"][mixed].mean() - s["e_mixed"]) <= 1e-15
    totals = volumes.reshape(materials, -1).sum(axis=1)
    for total, material in zip(totals, s["materials"]):
        assert abs(total - material["reconstructed_volume"]) <= 1e-12


def test_passing_arrays_costs_little(spheres32):
    problem = spheres32["problem"]
    start = time.perf_counter()
    again = vamir.Problem(problem.fractions, nodes=problem.nodes, names=problem.material_names)
    mesh = spheres32["mesh"]
    arrays = [mesh.points, mesh.faces, mesh.front, mesh.back]
    seconds = time.perf_counter() - start
    assert np.array_equal(again.fractions, problem.fractions)
    assert sum(a.nbytes for a in arrays) > 0
    assert seconds < 0.02 * spheres32["seconds"], (seconds, spheres32["seconds"])


def test_options_progress_and_errors():
    problem = vamir.generate("spheres", res=12)
    sweeps = []
    mesh = vamir.reconstruct(problem, D=3, alpha=0.4, max_sweeps=7,
                             progress=lambda sweep, error: sweeps.append((sweep, error)))
    assert [s for s, _ in sweeps] == list(range(1, len(sweeps) + 1))
    assert len(sweeps) == mesh.report["iterations"] <= 7
    assert [e for _, e in sweeps] == [e for _, e in mesh.trace]
    p = mesh.report["parameters"]
    assert p["D"] == 3 and p["alpha"] == 0.4 and p["beta"] == pytest.approx(0.6)
    with pytest.raises(TypeError):
        vamir.reconstruct(problem, sweeps=3)
    with pytest.raises(ValueError, match="explicit"):
        vamir.reconstruct(problem, strategy="no-such-strategy")
    with pytest.raises(ValueError, match="alpha"):
        vamir.reconstruct(problem, alpha=-1.0)

    class Stop(Exception):
        pass

    def stop(sweep, error):
        raise Stop()

    with pytest.raises(Stop):
        vamir.reconstruct(problem, progress=stop)


def test_2d_mesh_and_meshio(tmp_path):
    a = np.zeros((16, 16))
    a[:, :7] = 1.0
    a[:, 7] = 0.4
    problem = vamir.Problem({"left": a, "right": 1 - a}, spacing=1 / 16)
    mesh = vamir.reconstruct(problem)
    assert mesh.dimension == 2 and mesh.faces.shape[1] == 2
    assert np.all(mesh.points[:, 2] == 0)
    assert mesh.report["open_edges"] == 0
    path = str(tmp_path / "line.vtk")
    mesh.write(path)
    back = vamir.read_reconstruction(path)
    assert back.faces.tobytes() == mesh.faces.tobytes()
    assert "cell_error" in back.face_data
    meshio = pytest.importorskip("meshio")
    m = mesh.to_meshio()
    assert isinstance(m, meshio.Mesh)
    assert m.cells[0].type == "line" and len(m.cells[0].data) == len(mesh.faces)


def test_mesh_from_arrays_scores_as_read():
    problem = vamir.generate("spheres", res=10)
    mesh = vamir.reconstruct(problem, max_sweeps=3)
    copy = vamir.Reconstruction(mesh.points, mesh.faces, mesh.front, mesh.back,
                                mesh.material_names)
    assert vamir.score(problem, copy) == vamir.score(problem, mesh)
    with pytest.raises(ValueError, match="face 0"):
        vamir.Reconstruction(mesh.points, mesh.faces + len(mesh.points), mesh.front, mesh.back)


def test_compare_rows_are_the_metric_of_each_mesh():
    problem = vamir.generate("spheres", res=10)
    rows = vamir.compare(problem, strategies=["plic", "explicit"], max_sweeps=5)
    assert [r["name"] for r in rows] == ["plic", "explicit"]
    for row in rows:
        scored = vamir.score(problem, row["mesh"])
        assert {k: row[k] for k in SCORE_KEYS if k != "materials"} == \
            {k: scored[k] for k in SCORE_KEYS if k != "materials"}
    with pytest.raises(ValueError):
        vamir.compare(problem, strategies=["explicit", "explicit"])


def test_truncated_mesh_file_names_the_file(spheres32, tmp_path):
    data = open(spheres32["cli_mesh"], "rb").read()
    path = tmp_path / "cut.vtp"
    path.write_bytes(data[: len(data) * 2 // 3])
    with pytest.raises(ValueError, match="cut.vtp"):
        vamir.read_reconstruction(str(path))


def test_noise_floor_and_bridges_as_the_cli(cli, tmp_path):
    """The CLI's --noise-floor and --bridge-islands as keywords: the same mesh and report."""
    corpus = os.path.join(os.path.dirname(__file__), "..", "..", "data", "corpus")
    fractions = os.path.join(corpus, "dambreak-N96-t0.4.vti")
    mesh_path, report_path = str(tmp_path / "cli.vtp"), str(tmp_path / "cli.json")
    subprocess.run([cli, "reconstruct", fractions, "-o", mesh_path, "--report", report_path,
                    "--noise-floor", "1e-3", "--bridge-islands"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(report_path) as f:
        theirs = json.load(f)
    mine = vamir.reconstruct(vamir.read(fractions), noise_floor=1e-3, bridge_islands=True)
    cli_mesh = vamir.read_reconstruction(mesh_path)
    for name in ["points", "faces", "front", "back"]:
        assert getattr(mine, name).tobytes() == getattr(cli_mesh, name).tobytes(), name
    for key in SCORE_KEYS + ["cleaned", "noise_floor", "seed"]:
        assert mine.report[key] == theirs[key], key
    assert mine.report["noise_floor"]["cleaned_cells"] > 0
    assert mine.report["seed"]["bridged_islands"] > 0
    seeded = vamir.seed(vamir.read(fractions), noise_floor=1e-3, bridge_islands=True)
    assert seeded.statistics == mine.report["seed"]
    with pytest.raises(ValueError, match="noise floor"):
        vamir.reconstruct(vamir.read(fractions), noise_floor=0.7)
