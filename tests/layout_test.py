"""The layout rules of docs/ARCHITECTURE.md ("Folders"), checked on the source tree:
- every header's namespace is its folder's (lib/vamir/<module>/ -> vamir::inline <module>,
  its detail/ -> vamir::inline <module>::detail, lib/vamir/ -> vamir, mesh/vamir/<m>/ and
  levelset/vamir/levelset/ -> vamir::<m>);
- no source file over 700 lines in lib/, mesh/, levelset/, cli/, nor in tests/ and python/;
- no folder with more than 20 translation units (.cpp) or more than 20 headers;
- the metric and the comparison include no baseline; lib/ includes nothing of mesh/ or levelset/
  but in its facade (lib/vamir/api); OpenMesh only in mesh/vamir/analysis, OpenVDB only in
  levelset/.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE_ROOTS = ["lib", "mesh", "levelset", "cli"]
# Held to the line limit only: tests may include what the module rules keep out of lib/.
LINE_LIMITED_ROOTS = ["tests", "python"]
MAX_LINES = 700
MAX_PER_FOLDER = 20
NAMESPACE = re.compile(r"^namespace ([\w:]+(?:::inline \w+)?[\w:]*) \{", re.M)


def sources():
    for top in SOURCE_ROOTS:
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for name in files:
                if name.endswith((".h", ".cpp")):
                    yield os.path.relpath(os.path.join(folder, name), ROOT)


def expected_namespace(path):
    """The namespace a header must open first, or None where no rule applies (cli, umbrella)."""
    parts = path.split(os.sep)
    folders = parts[2:-1]  # below lib/vamir, mesh/vamir, levelset/vamir
    detail = "::detail" if folders and folders[-1] == "detail" else ""
    module = [f for f in folders if f != "detail"]
    if parts[0] == "lib":
        return f"vamir::inline {module[0]}{detail}" if module else "vamir"
    if parts[0] in ("mesh", "levelset"):
        return f"vamir::{module[0]}{detail}"
    return None


def includes(path):
    with open(os.path.join(ROOT, path)) as f:
        return re.findall(r'^#include [<"]([^">]+)[">]', f.read(), re.M)


def check(path):
    problems = []
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()
    if text.count("\n") > MAX_LINES:
        problems.append(f"{path}: {text.count(chr(10))} lines, over {MAX_LINES}")
    wanted = expected_namespace(path)
    found = NAMESPACE.findall(text)
    if path.endswith(".h") and wanted and found:
        first = found[0]
        # Nested namespaces of a module (cases::models) belong to it too.
        if first != wanted and not first.startswith(wanted + "::"):
            problems.append(f"{path}: namespace {first}, its folder's is {wanted}")
    used = includes(path)
    if path.startswith(("lib/vamir/metric", "lib/vamir/strategy")):
        problems += [f"{path}: includes the baseline {i}" for i in used if "baselines/" in i]
    if path.startswith("lib") and not path.startswith("lib/vamir/api"):
        problems += [f"{path}: lib/ includes {i}" for i in used
                     if i.startswith(("vamir/mesh/", "vamir/analysis/", "vamir/levelset/"))]
    if not path.startswith("mesh/vamir/analysis"):
        problems += [f"{path}: OpenMesh outside analysis: {i}" for i in used if "OpenMesh/" in i]
    if not path.startswith("levelset"):
        problems += [f"{path}: OpenVDB outside levelset: {i}" for i in used if "openvdb/" in i]
    return problems


def long_test_files():
    problems = []
    for top in LINE_LIMITED_ROOTS:
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for name in files:
                if not name.endswith((".h", ".cpp", ".py")):
                    continue
                path = os.path.relpath(os.path.join(folder, name), ROOT)
                with open(os.path.join(ROOT, path)) as f:
                    lines = f.read().count("\n")
                if lines > MAX_LINES:
                    problems.append(f"{path}: {lines} lines, over {MAX_LINES}")
    return problems


def folder_problems():
    counts = {}
    for path in sources():
        kind = "translation units" if path.endswith(".cpp") else "headers"
        key = (os.path.dirname(path), kind)
        counts[key] = counts.get(key, 0) + 1
    return [f"{folder}: {n} {kind}, over {MAX_PER_FOLDER}"
            for (folder, kind), n in sorted(counts.items()) if n > MAX_PER_FOLDER]


def main():
    paths = sorted(sources())
    problems = [p for path in paths for p in check(path)] + folder_problems() + long_test_files()
    for problem in problems:
        print("FAIL", problem)
    print(f"{len(paths) - len(problems)} passed, {len(problems)} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
