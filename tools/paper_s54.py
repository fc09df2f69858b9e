#!/usr/bin/python3
"""The paper's §5.4 comparison on the certification path: the main rotor
alone against the main and tail rotor together, both at the §5.4 resolution
(main-rotor dpsi 0.8 deg, 5 revolutions of wake), at the three certification
microphones.

  tools/paper_s54.py --main-rotor DIR --main-and-tail DIR [DIR ...]
                     [--labels LABEL ...] [--figures docs/figures]

Each DIR is as for tools/paper_s53.py (a results folder of `rotornoise run`
or a case folder of tools/paper_device_runs.sh). Several main + tail rotor
runs (e.g. with different fins, named by --labels) are each compared with
the main rotor alone. Prints the Markdown table of LAmax, SEL, PNLTM and
EPNL per microphone for the main rotor and each main + tail rotor run and
their difference, every run's main-rotor CT over its recorded revolution,
its trimmed tail-rotor thrust and fin side force (trim.csv, first trim
point), and its steps and wall time. With --figures it writes
paper-s54-oaspl-dba.png (OASPL-dBA against time at the three microphones,
every run: the paper's Figure 25 kind).
Paper §5.4: "The Certification path (also coupled MR and TR) OASPL-dBA
time-history is not significantly affected by including the TR".
"""
import argparse
import os
import sys

from paper_s53 import load, oaspl_figure, revolution_means, table
from paper_study import read_csv


def recorded_ct(run):
    """Mean main-rotor CT over the last whole revolution (the recorded one)."""
    rpm = run["case"]["rotor"][0]["rpm"]
    time_step = run["summary"]["run"]["time_step_s"]
    steps = round(60.0 / rpm / time_step)
    return revolution_means(run["ct"][-steps:], steps)[-1][1]


def first_trim(run):
    """(tail-rotor thrust of the fast model [N], fin side force [N]) at the
    first trim point, from the trim.csv of a run (load()) (0 for a column it
    lacks), or None without one."""
    path = os.path.join(run["out"], "trim.csv")
    if not os.path.exists(path):
        return None
    header, rows = read_csv(path)
    pick = lambda name: rows[0][header.index(name)] if name in header else 0.0
    return pick("tail_thrust_fast_model [N]"), pick("fin_side_force [N]")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--main-rotor", required=True)
    parser.add_argument("--main-and-tail", required=True, nargs="+")
    parser.add_argument("--labels", nargs="*", help="one per --main-and-tail run")
    parser.add_argument("--figures")
    args = parser.parse_args()
    labels = args.labels or [os.path.basename(os.path.normpath(f)) for f in args.main_and_tail]
    if len(labels) != len(args.main_and_tail):
        parser.error("give one label per --main-and-tail run")
    alone = load(args.main_rotor)
    runs = [("main rotor", alone)]
    for folder, label in zip(args.main_and_tail, labels):
        both = load(folder)
        print(f"### {label}")
        table(alone, both, ("main rotor", label))
        runs.append((label, both))
    for name, run in runs:
        r = run["summary"]["run"]
        trim = first_trim(run)
        trim_text = (f", trimmed tail-rotor thrust {trim[0]:.0f} N, fin side force {trim[1]:.0f} N"
                     if trim else "")
        print(f"{name}: {r['steps']} steps of {r['time_step_s'] * 1e3:.4f} ms, main-rotor CT "
              f"{recorded_ct(run):.5f} over the recorded revolution{trim_text}, whole run "
              f"{r['wall_time_s']:.1f} s, backend {r['backend']}")
    if args.figures:
        styles = ["-", "--", ":", "-."]
        oaspl_figure([(run, name, styles[k % len(styles)]) for k, (name, run) in enumerate(runs)],
                     os.path.join(args.figures, "paper-s54-oaspl-dba.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
