#!/usr/bin/env python3
"""h5_same.py A.h5 B.h5: exit 0 when the two result files hold the same groups, datasets and
attributes, bit for bit, apart from the timings (CPU and wall seconds, collision rates); else prints
the first differences and exits 1."""
import json
import sys

import h5py
import numpy as np

TIMINGS = {"cpu_seconds", "collisions_per_second", "wall_seconds"}


def items(path):
    out = {}
    with h5py.File(path, "r") as f:
        def attrs(name, obj):
            for k, v in obj.attrs.items():
                if k in TIMINGS:
                    continue
                if k == "summary":
                    d = json.loads(v)
                    v = json.dumps({x: y for x, y in d.items() if x not in TIMINGS}, sort_keys=True)
                out[f"{name}@{k}"] = np.asarray(v).tobytes() if not isinstance(v, str) else v
        def visit(name, obj):
            attrs(name, obj)
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()].tobytes()
        attrs("/", f)
        f.visititems(visit)
    return out


a, b = items(sys.argv[1]), items(sys.argv[2])
diff = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
for k in diff[:20]:
    print(f"differs: {k}")
sys.exit(1 if diff else 0)
