#!/usr/bin/env python3
"""Records what the reference C3D reader ezc3d makes of C3D files.

Development tool only: the project never runs it (nothing in the build or
the tests needs Python). It wrote `lrpd-core/tests/fixtures/c3d/ezc3d.json`
with ezc3d 1.7.2 (`pip install ezc3d==1.7.2`) from the c3d.org sample
library:

    python3 scripts/c3d_ezc3d_fixtures.py SAMPLES_FOLDER \
        > lrpd-core/tests/fixtures/c3d/ezc3d.json

For every file ezc3d reads it records the point count, the frame count, the
units and, for a few frames (first, middle, last) x a few markers, the
coordinates in metres (null for a point ezc3d marks invalid, NaN). For a
file ezc3d refuses it records the reason.
"""
import json
import math
import os
import sys

import ezc3d

SCALE = {"": 1e-3, "mm": 1e-3, "cm": 1e-2, "m": 1.0, "mete": 1.0, "meter": 1.0, "meters": 1.0}


def units_of(c):
    try:
        u = c["parameters"]["POINT"]["UNITS"]["value"]
        return (u[0] if u else "").strip()
    except KeyError:
        return ""


def main(folder):
    out = []
    for name in sorted(os.listdir(folder)):
        if not name.lower().endswith(".c3d"):
            continue
        entry = {"file": name}
        try:
            c = ezc3d.c3d(os.path.join(folder, name))
        except Exception as e:  # ezc3d raises RuntimeError / ValueError
            entry["ezc3d"] = "refuses"
            entry["reason"] = str(e).splitlines()[0][:200]
            out.append(entry)
            continue
        p = c["data"]["points"]
        n_points, n_frames = p.shape[1], p.shape[2]
        units = units_of(c)
        scale = SCALE.get(units.lower(), 1e-3)
        labels = list(c["parameters"]["POINT"].get("LABELS", {}).get("value", []))
        for extra in ("LABELS2", "LABELS3"):
            labels += list(c["parameters"]["POINT"].get(extra, {}).get("value", []))
        entry.update(ezc3d="reads", points=n_points, frames=n_frames, units=units, scale=scale)
        samples = []
        if n_points and n_frames:
            frames = sorted({0, n_frames // 2, n_frames - 1})
            markers = sorted({0, n_points // 3, (2 * n_points) // 3, n_points - 1})
            for f in frames:
                for m in markers:
                    xyz = [float(p[k, m, f]) for k in range(3)]
                    value = None if any(math.isnan(v) for v in xyz) else [round(v * scale, 9) for v in xyz]
                    samples.append({
                        "frame": f,
                        "marker": m,
                        "label": labels[m].strip() if m < len(labels) else None,
                        "m": value,
                    })
        entry["samples"] = samples
        out.append(entry)
    json.dump({"reader": "ezc3d " + getattr(ezc3d, "__version__", "1.7.2"), "files": out}, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
