#!/usr/bin/python3
"""Statistics of vamir fraction files, as quoted in README.md.

    stats.py [--markdown] FILE.vti ...

Per file: cells, materials, mixed cells (some fraction in (1e-6, 1 - 1e-6)), "haze" cells
(some fraction in the open interval (1e-6, 1e-3)), "specks" (some fraction in (0, 1e-6]),
cells with a negative fraction and with a fraction above 1, the smallest and largest
fraction, the largest |sum - 1| over the cells, and how many cells break vamir's reader
rules (a fraction below -1e-6, or |sum - 1| > 1e-4).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vti_io import read_vti  # noqa: E402


def file_stats(path):
    fractions, _ = read_vti(path)
    f = np.stack([v.reshape(-1) for _, v in fractions])      # (materials, cells)
    nz, ny, nx = fractions[0][1].shape
    haze = ((f > 1e-6) & (f < 1e-3)).any(axis=0)
    dev = np.abs(f.sum(axis=0) - 1.0)
    return {
        "file": os.path.basename(path),
        "bytes": os.path.getsize(path),
        "grid": f"{nx} x {ny}" + (f" x {nz}" if nz > 1 else ""),
        "cells": f.shape[1],
        "materials": [m for m, _ in fractions],
        "haze": int(haze.sum()),
        "mixed": int(((f > 1e-6) & (f < 1 - 1e-6)).any(axis=0).sum()),
        "specks": int(((f > 0) & (f <= 1e-6)).any(axis=0).sum()),
        "negative": int((f < 0).any(axis=0).sum()),
        "above_one": int((f > 1).any(axis=0).sum()),
        "min": float(f.min()),
        "max": float(f.max()),
        "max_sum_dev": float(dev.max()),
        "below_tol": int((f < -1e-6).any(axis=0).sum()),
        "sum_off": int((dev > 1e-4).sum()),
    }


def main(argv):
    markdown = "--markdown" in argv
    files = [a for a in argv[1:] if a != "--markdown"]
    if not files:
        sys.exit(__doc__)
    rows = [file_stats(p) for p in files]
    if markdown:
        print("| file | size (bytes) | grid | cells | materials | mixed | haze | specks "
              "| some f < 0 | some f > 1 | min f | max f | max abs(sum-1) | some f < -1e-6 "
              "| abs(sum-1) > 1e-4 |")
        print("| --- | ---: | --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
              "| ---: | ---: | ---: |")
        for r in rows:
            print(f"| `{r['file']}` | {r['bytes']} | {r['grid']} | {r['cells']} "
                  f"| {', '.join(r['materials'])} | {r['mixed']} | {r['haze']} "
                  f"| {r['specks']} | {r['negative']} | {r['above_one']} "
                  f"| {r['min']:.10g} | {r['max']:.10g} | {r['max_sum_dev']:.3g} "
                  f"| {r['below_tol']} | {r['sum_off']} |")
    else:
        for r in rows:
            print(r)


if __name__ == "__main__":
    main(sys.argv)
