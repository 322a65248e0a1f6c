"""The installed package: `cmake --install` into a fresh prefix, the C++ program of examples/cpp
built against it with find_package(vamir), and its output equal to the CLI's on the same case
(the same mesh file byte for byte, the same summary line).

Usage: install_example_test.py BUILD_DIR VAMIR
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASE = os.path.join(ROOT, "data", "letter-a.vti")


def run(*args, **kwargs):
    return subprocess.run(args, check=True, capture_output=True, text=True, **kwargs)


def main():
    build, vamir = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "prefix")
        run("cmake", "--install", build, "--prefix", prefix)
        for required in ("include/vamir/vamir.h", "lib/cmake/vamir/vamirConfig.cmake", "bin/vamir"):
            if not os.path.exists(os.path.join(prefix, required)):
                print(f"FAIL the prefix lacks {required}")
                print("0 passed, 1 failed")
                return 1
        example = os.path.join(tmp, "example")
        run("cmake", "-S", os.path.join(ROOT, "examples", "cpp"), "-B", example, "-G", "Ninja",
            "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}")
        run("cmake", "--build", example)
        ours = os.path.join(tmp, "example.vtp")
        cli = os.path.join(tmp, "cli.vtp")
        line = run(os.path.join(example, "reconstruct_case"), CASE, ours).stdout
        cli_line = run(vamir, "reconstruct", CASE, "-o", cli).stdout
        failures = []
        with open(ours, "rb") as a, open(cli, "rb") as b:
            if a.read() != b.read():
                failures.append("the example's mesh differs from the CLI's")
        if line.replace(ours, "MESH") != cli_line.replace(cli, "MESH"):
            failures.append(f"summaries differ: {line!r} vs {cli_line!r}")
    for failure in failures:
        print("FAIL", failure)
    print(f"{2 - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
