"""Shared fixtures: the command-line tool built beside the module, and one reconstruction of
spheres 32^3 by both, reused by the tests that compare them."""
import json
import os
import subprocess
import time

import pytest

import vamir


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("VAMIR_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("VAMIR_CLI (the vamir executable) is not set")
    return path


@pytest.fixture(scope="session")
def spheres32(cli, tmp_path_factory):
    """spheres 32^3 reconstructed by the CLI (mesh file, report) and by the module."""
    directory = tmp_path_factory.mktemp("spheres32")
    fractions = str(directory / "spheres.vti")
    mesh_path = str(directory / "cli.vtp")
    report_path = str(directory / "cli.json")
    subprocess.run([cli, "generate", "spheres", "--res", "32", "-o", fractions], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([cli, "reconstruct", fractions, "-o", mesh_path, "--report", report_path],
                   check=True, stdout=subprocess.DEVNULL)
    start = time.perf_counter()
    problem = vamir.generate("spheres", res=32)
    mesh = vamir.reconstruct(problem)
    seconds = time.perf_counter() - start
    with open(report_path) as f:
        report = json.load(f)
    return {"directory": directory, "fractions": fractions, "cli_mesh": mesh_path,
            "cli_report": report, "problem": problem, "mesh": mesh, "seconds": seconds}
