#!/usr/bin/python3
"""The paper's §5.4 comparison on the certification path: the main rotor
alone against the main and tail rotor together, both at the §5.4 resolution
(main-rotor dpsi 0.8 deg, 5 revolutions of wake), at the three certification
microphones.

  tools/paper_s54.py --main-rotor DIR --main-and-tail DIR [--figures docs/figures]

Each DIR is as for tools/paper_s53.py (a results folder of `rotornoise run`
or a case folder of tools/paper_device_runs.sh). Prints the Markdown table of
LAmax, SEL, PNLTM and EPNL per microphone for both runs and their difference,
both runs' main-rotor CT over their recorded revolution, and their steps and
wall times. With --figures it writes paper-s54-oaspl-dba.png (OASPL-dBA
against time at the three microphones, both runs: the paper's Figure 25 kind).
Paper §5.4: "The Certification path (also coupled MR and TR) OASPL-dBA
time-history is not significantly affected by including the TR".
"""
import argparse
import os
import sys

from paper_s53 import load, oaspl_figure, revolution_means, table


def recorded_ct(run):
    """Mean main-rotor CT over the last whole revolution (the recorded one)."""
    rpm = run["case"]["rotor"][0]["rpm"]
    time_step = run["summary"]["run"]["time_step_s"]
    steps = round(60.0 / rpm / time_step)
    return revolution_means(run["ct"][-steps:], steps)[-1][1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--main-rotor", required=True)
    parser.add_argument("--main-and-tail", required=True)
    parser.add_argument("--figures")
    args = parser.parse_args()
    alone = load(args.main_rotor)
    both = load(args.main_and_tail)
    table(alone, both, ("main rotor", "main + tail rotor"))
    for name, run in (("main rotor", alone), ("main + tail rotor", both)):
        r = run["summary"]["run"]
        print(f"{name}: {r['steps']} steps of {r['time_step_s'] * 1e3:.4f} ms, main-rotor CT "
              f"{recorded_ct(run):.5f} over the recorded revolution, whole run "
              f"{r['wall_time_s']:.1f} s, backend {r['backend']}")
    if args.figures:
        oaspl_figure(((alone, "main rotor", "-"), (both, "main + tail rotor", "--")),
                     os.path.join(args.figures, "paper-s54-oaspl-dba.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
