#!/usr/bin/python3
"""How far runs' rotor loads are from a reference run's: per revolution, the
rms over its steps of the CT and CQ differences, relative to the reference's
revolution mean; and the last revolution's means of each run.

  tools/rotor_loads_difference.py REFERENCE.csv OTHER.csv [OTHER.csv ...]

Each file is a rotor_<name>.csv of `rotornoise run` (plain or gzipped), of
runs with the same time steps. Used for the tree code against the direct sum
on mr-descent (docs/performance.md, 2026-12-14), whose CSVs are in
docs/benchmarks/tree_vs_direct_2026-12-14/.
"""
import gzip
import sys

import numpy as np


def read(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = [line for line in f if not line.startswith("#") and line.strip()]
    header = [h.strip() for h in lines[0].split(",")]
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return header, rows


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    header, reference = read(sys.argv[1])
    azimuth = reference[:, header.index("azimuth [deg]")]
    # Steps per revolution from the azimuth step (constant rotor speed).
    step_deg = abs(np.median(np.diff(np.degrees(np.unwrap(np.radians(azimuth))))))
    steps = round(360.0 / step_deg)
    revolutions = len(reference) // steps
    columns = {name: header.index(f"{name} [-]") for name in ("CT", "CQ")}
    print(f"{steps} steps a revolution, {revolutions} whole revolutions")
    for path in sys.argv[2:]:
        other_header, other = read(path)
        if other_header != header or len(other) != len(reference):
            print(f"{path}: not the same columns or steps as the reference")
            return 1
        print(path)
        for name, column in columns.items():
            differences = []
            for r in range(revolutions):
                chunk = slice(r * steps, (r + 1) * steps)
                delta = other[chunk, column] - reference[chunk, column]
                differences.append(np.sqrt(np.mean(delta**2)) / abs(np.mean(reference[chunk, column])))
            last = slice((revolutions - 1) * steps, revolutions * steps)
            print(f"  {name}: rms difference / revolution mean, revolutions 1..{revolutions}: "
                  + " ".join(f"{d:.1e}" for d in differences))
            print(f"  {name}: last revolution's mean {np.mean(other[last, column]):.6g} "
                  f"(reference {np.mean(reference[last, column]):.6g}, "
                  f"{np.mean(other[last, column]) / np.mean(reference[last, column]) - 1:+.2%})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
