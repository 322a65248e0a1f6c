"""vamir.truth_distance: the distance to the truth, as the CLI's `truth` report section."""
import json
import subprocess

import pytest

import vamir


@pytest.fixture(scope="module")
def spheres_plic():
    problem = vamir.generate("spheres", res=12)
    return problem, vamir.reconstruct(problem, strategy="plic")


def test_every_shell_pair_is_measured_against_its_sphere(spheres_plic):
    problem, mesh = spheres_plic
    d = vamir.truth_distance(problem, mesh, ["case:spheres"])
    matched = [p["materials"] for p in d["pairs"] if p["matched"]]
    assert ("empty", "shell5") in matched and len(matched) == 5
    two = d["all"]["two_sided"]
    assert 0 < two["mean"] <= two["p95"] <= two["max"]
    assert two["max_cells"] == pytest.approx(two["max"] / d["cell_width"])
    assert d["samples_per_cell"] == 8.0
    denser = vamir.truth_distance(problem, mesh, ["case:spheres"], samples_per_cell=16)
    assert denser["all"]["samples"] > 2 * d["all"]["samples"]
    assert denser["all"]["two_sided"]["mean"] == pytest.approx(two["mean"], rel=0.02)


def test_same_figures_as_the_cli(cli, spheres_plic, tmp_path):
    problem, mesh = spheres_plic
    fractions, path = str(tmp_path / "spheres.vti"), str(tmp_path / "plic.vtp")
    subprocess.run([cli, "generate", "spheres", "--res", "12", "-o", fractions], check=True)
    mesh.write(path)
    text = subprocess.run([cli, "score", fractions, path, "--truth", "case:spheres", "--json"],
                          check=True, capture_output=True, text=True).stdout
    cli_all = json.loads(text)["truth"]["all"]["two_sided"]
    mine = vamir.truth_distance(problem, mesh, ["case:spheres"])["all"]["two_sided"]
    assert mine == pytest.approx(cli_all, rel=1e-12)


def test_refusals_are_value_errors(spheres_plic):
    problem, mesh = spheres_plic
    with pytest.raises(ValueError, match="no case `nonsense`"):
        vamir.truth_distance(problem, mesh, ["case:nonsense"])
    with pytest.raises(ValueError, match="no material"):
        vamir.truth_distance(problem, mesh, ["nothing=x.off"])
