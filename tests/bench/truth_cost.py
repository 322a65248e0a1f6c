#!/usr/bin/python3
"""What the distance to the truth costs on large meshes: PLIC's reconstruction of `spheres` at
each resolution given (its meshes have the most faces of any strategy), scored by `vamir score`
without and with `--truth case:spheres`; prints faces, samples, wall seconds and peak RSS.

    tests/bench/truth_cost.py build/cli/vamir OUTDIR [RES ...]    # default: 64 96 128

The inputs are generated into OUTDIR once and reused."""
import json
import os
import subprocess
import sys
import tempfile
import time


def run(args):
    """Runs one command, returning (stdout, wall seconds, peak RSS in MiB)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        start = time.monotonic()
        process = subprocess.Popen(args, stdout=out, stderr=err, text=True)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.monotonic() - start
        out.seek(0), err.seek(0)
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit("%s failed: %s" % (" ".join(args), err.read().strip()))
        return out.read(), seconds, usage.ru_maxrss / 1024


def inputs(vamir, outdir, res):
    fractions = os.path.join(outdir, "spheres-%d.vti" % res)
    mesh = os.path.join(outdir, "spheres-%d-plic.vtp" % res)
    if not os.path.exists(fractions):
        subprocess.run([vamir, "generate", "spheres", "--res", str(res), "-o", fractions], check=True)
    if not os.path.exists(mesh):
        subprocess.run([vamir, "reconstruct", fractions, "--strategy", "plic", "-o", mesh],
                       check=True, capture_output=True)
    return fractions, mesh


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    vamir, outdir = sys.argv[1], sys.argv[2]
    resolutions = [int(r) for r in sys.argv[3:]] or [64, 96, 128]
    os.makedirs(outdir, exist_ok=True)
    print("| spheres, PLIC | faces | samples | score: s | MiB | score --truth: s | MiB |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for res in resolutions:
        fractions, mesh = inputs(vamir, outdir, res)
        plain, plain_s, plain_mib = run([vamir, "score", fractions, mesh, "--json"])
        truth, truth_s, truth_mib = run(
            [vamir, "score", fractions, mesh, "--truth", "case:spheres", "--json"])
        faces = json.loads(plain)["faces"]
        samples = json.loads(truth)["truth"]["all"]["samples"]
        print("| %d^3 | %d | %d | %.1f | %.0f | %.1f | %.0f |" % (
            res, faces, samples, plain_s, plain_mib, truth_s, truth_mib))


if __name__ == "__main__":
    main()
