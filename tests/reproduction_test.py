"""Every generated case, reconstructed by every strategy at a small size, gives the mesh recorded
in fixtures/reconstructions.sha256, byte for byte: a change that means to move no result (a
refactor, a speed-up) proves it here. The runs keep every fraction (--noise-floor 0): the
analytic cases hold no solver haze, and the fixtures were recorded so.

Usage: reproduction_test.py VAMIR [--record]   (--record rewrites the fixture file)
"""
import hashlib
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, "fixtures", "reconstructions.sha256")
# (case, --res, fraction file extension): heightfield's grid is rectilinear, so .vtr.
CASES = [("letter-a", 12, "vti"), ("junction", 12, "vti"), ("heightfield", 8, "vtr"),
         ("sphere-box", 8, "vti"), ("spheres", 8, "vti"), ("swirler", 8, "vti"),
         ("bubble", 8, "vti"), ("voronoi", 8, "vti")]
STRATEGIES = ["explicit", "levelset", "plic", "isosurface", "isosurface-iterated", "discrete"]


def run(vamir, *args):
    subprocess.run([vamir, *args], check=True, stdout=subprocess.DEVNULL)


def digests(vamir, workdir):
    for case, res, ext in CASES:
        fractions = os.path.join(workdir, f"{case}.{ext}")
        run(vamir, "generate", case, "--res", str(res), "-o", fractions)
        for strategy in STRATEGIES:
            mesh = os.path.join(workdir, f"{case}-{strategy}.vtp")
            run(vamir, "reconstruct", fractions, "--strategy", strategy, "--noise-floor", "0",
                "-o", mesh)
            with open(mesh, "rb") as f:
                yield f"{case} {res} {strategy}", hashlib.sha256(f.read()).hexdigest()


def main():
    vamir = sys.argv[1]
    with tempfile.TemporaryDirectory() as workdir:
        found = dict(digests(vamir, workdir))
    if "--record" in sys.argv:
        with open(FIXTURES, "w") as f:
            f.writelines(f"{key} {digest}\n" for key, digest in found.items())
        print(f"recorded {len(found)} digests")
        return 0
    expected = {}
    with open(FIXTURES) as f:
        for line in f:
            *key, digest = line.split()
            expected[" ".join(key)] = digest
    failed = [key for key in expected if found.get(key) != expected[key]]
    missing = [key for key in found if key not in expected]
    for key in failed:
        print(f"FAIL {key}: mesh differs from the recorded one")
    for key in missing:
        print(f"FAIL {key}: no recorded digest")
    passed = len(expected) - len(failed)
    print(f"{passed} passed, {len(failed) + len(missing)} failed")
    return 1 if failed or missing else 0


if __name__ == "__main__":
    sys.exit(main())
