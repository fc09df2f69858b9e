#!/usr/bin/python3
"""The paper's §5.3 comparison: the isolated main rotor on the optimised
(decelerating) approach against the steady certification approach, at the
three certification microphones (the paper's Figures 18, 23 and 24).

  tools/paper_s53.py --certification DIR --optimised DIR [--figures docs/figures]

Each DIR is the results folder of `rotornoise run` (its summary.json names
the case file), or a case folder of tools/paper_device_runs.sh: case.toml and
what the script packs of out/ (summary.json, rotor_main.csv,
metrics/<mic>/{summary.json,metrics.csv}). Prints a
Markdown table of LAmax, SEL, PNLTM and EPNL per microphone for both paths
and their differences, and the optimised run's CT along the manoeuvre
(paper: "almost constant ... slightly increasing when the helicopter is
decelerating"). With --figures it writes paper-s53-oaspl-dba.png (OASPL-dBA
against time at the three microphones, both paths: the paper's Figure 23) and
paper-s53-ct.png (CT against normalised manoeuvre time: Figure 18).

Times: the metrics' record times are the observers' own clock, the flight
path's time (the centre microphone overflown at t = 0 on both paths).
"""
import argparse
import json
import os
import sys
import tomllib

from paper_study import MICS, read_csv  # the §5.2 study's microphones and CSV reader

MANOEUVRE_S = 23.4  # the paper's optimised manoeuvre, normalising its time axis


def load(folder):
    """A case folder of tools/paper_device_runs.sh (case.toml, out/) or the
    results folder of `rotornoise run` (whose summary.json names its case)."""
    if os.path.exists(os.path.join(folder, "case.toml")):
        case_file = os.path.join(folder, "case.toml")
        out = os.path.join(folder, "out")
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    else:
        out = folder
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        case_file = summary["case"]["file"]
    with open(case_file, "rb") as f:
        case = tomllib.load(f)
    mics = {}
    for mic in MICS:
        base = os.path.join(out, "metrics", mic)
        with open(os.path.join(base, "summary.json")) as f:
            levels = json.load(f)["observers"][mic]
        header, rows = read_csv(os.path.join(base, "metrics.csv"))
        column = header.index(f"{mic} OASPL_A [dBA]")
        history = [(row[0], row[column]) for row in rows]
        mics[mic] = {"levels": levels, "history": history}
    header, rows = read_csv(os.path.join(out, "rotor_main.csv"))
    ct = [(row[0], row[header.index("CT [-]")]) for row in rows]
    return {"case": case, "summary": summary, "mics": mics, "ct": ct, "out": out}


def revolution_means(ct, steps_per_revolution):
    """(centre time, mean CT) of each whole revolution of the recorded steps."""
    means = []
    for first in range(0, len(ct) - steps_per_revolution + 1, steps_per_revolution):
        chunk = ct[first:first + steps_per_revolution]
        means.append((0.5 * (chunk[0][0] + chunk[-1][0]), sum(c for _, c in chunk) / len(chunk)))
    return means


def steps_per_revolution(case):
    azimuth_step = case["time"]["azimuth_step"]
    return round(360.0 / azimuth_step)


def table(first, second, names=("certification", "optimised")):
    """Markdown table of the levels of two runs (load()) per microphone."""
    keys = [("LAmax_dBA", "LAmax [dBA]"), ("SEL_dBA", "SEL [dBA]"),
            ("PNLTM_PNdB", "PNLTM [PNdB]"), ("EPNL_EPNdB", "EPNL [EPNdB]")]
    print(f"| microphone | quantity | {names[0]} | {names[1]} | {names[1]} − {names[0]} |")
    print("| --- | --- | --- | --- | --- |")
    for mic in MICS:
        for key, label in keys:
            a = first["mics"][mic]["levels"][key]
            b = second["mics"][mic]["levels"][key]
            print(f"| {mic} | {label} | {a:.1f} | {b:.1f} | {b - a:+.1f} |")
    for mic in MICS:
        levels = first["mics"][mic]["levels"]
        print(f"limit at {mic}: {levels['limit_EPNdB']:.1f} EPNdB")


def oaspl_figure(runs, path):
    """OASPL-dBA against time at the three microphones, one line per
    (run, label, line style) of `runs`, written to `path`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
    for axis, mic in zip(axes, MICS):
        for run, label, style in runs:
            t, level = zip(*run["mics"][mic]["history"])
            axis.plot(t, level, style, label=label)
        axis.set_title(mic)
        axis.set_xlabel("time [s] (centre microphone overflown at 0 s)")
        axis.grid(True, alpha=0.3)
    axes[0].set_ylabel("OASPL-A [dBA], 0.5 s records")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def ct_report(optimised):
    start = optimised["case"]["time"]["start"]
    means = revolution_means(optimised["ct"], steps_per_revolution(optimised["case"]))
    # The wake fills for its first 3 revolutions (the cut-off); after that CT
    # is the paper's Figure 18 quantity.
    settled = means[3:]
    values = [m for _, m in settled]
    print(f"optimised CT, revolution means after the 3-revolution wake fill: "
          f"{len(values)} revolutions, min {min(values):.5f}, max {max(values):.5f}, "
          f"first {values[0]:.5f}, last {values[-1]:.5f}")
    for t, m in settled[:: max(1, len(settled) // 8)]:
        print(f"  t/T = {(t - start) / MANOEUVRE_S:.2f}: CT = {m:.5f}")
    return means


def figures(certification, optimised, means, folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    oaspl_figure(((certification, "certification", "-"), (optimised, "optimised", "--")),
                 os.path.join(folder, "paper-s53-oaspl-dba.png"))

    fig, axis = plt.subplots(figsize=(6, 3.6))
    start = optimised["case"]["time"]["start"]
    t, ct = zip(*optimised["ct"])
    axis.plot([(x - start) / MANOEUVRE_S for x in t], ct, lw=0.5, alpha=0.5, label="every step")
    tm, m = zip(*means)
    axis.plot([(x - start) / MANOEUVRE_S for x in tm], m, "o-", ms=3, label="revolution mean")
    axis.set_xlabel("t / 23.4 s")
    axis.set_ylabel("CT [-]")
    axis.set_title("optimised approach, main rotor (3-revolution wake)")
    axis.grid(True, alpha=0.3)
    axis.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "paper-s53-ct.png"), dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--certification", required=True)
    parser.add_argument("--optimised", required=True)
    parser.add_argument("--figures")
    args = parser.parse_args()
    certification = load(args.certification)
    optimised = load(args.optimised)
    table(certification, optimised)
    means = ct_report(optimised)
    for name, run in (("certification", certification), ("optimised", optimised)):
        r = run["summary"]["run"]
        print(f"{name}: {r['steps']} steps, aerodynamics + acoustics wall {r['wall_time_s']:.1f} s, "
              f"backend {r['backend']}")
    if args.figures:
        figures(certification, optimised, means, args.figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
