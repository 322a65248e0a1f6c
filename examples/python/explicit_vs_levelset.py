"""The explicit strategy against the level set (and the PLIC baseline) on one case, every
figure from the metric, as `vamir compare`.

    PYTHONPATH=build/python python3 examples/python/explicit_vs_levelset.py [CASE] [RES]
"""
import math
import sys

import vamir

case = sys.argv[1] if len(sys.argv) > 1 else "junction"
res = int(sys.argv[2]) if len(sys.argv) > 2 else 32
problem = vamir.generate(case, res=res)
rows = vamir.compare(problem, strategies=["explicit", "levelset", "plic"])
print(f"{case} {res}: {rows[0]['mixed_cells']} mixed cells")
print(f"{'method':10s} {'E %':>10s} {'max %':>10s} {'open':>6s} {'angle deg':>10s} {'seconds':>8s}")
for r in rows:
    print(f"{r['name']:10s} {100 * r['e_mixed']:10.4g} {100 * r['e_max']:10.4g} "
          f"{r['open_edges']:6d} {math.degrees(r['mean_normal_angle']):10.2f} {r['seconds']:8.2f}")
