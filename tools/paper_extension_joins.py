#!/usr/bin/python3
"""Does the repeated revolution's join click? (docs/validation.md section 10)

For runs of tools/paper_study.py (examples/paper/mr-certification-approach.toml:
the last revolution, ending at t = 0, repeated along the steady ICAO glide),
each copy of the revolution joins the next at the emission times k T. This
compares p'(t) in the p'(t) clips of tools/paper_device_runs.sh within
+-0.03 s of those joins' reception times (the rotor spans +-7.3 m, +-0.021 s)
with the rest of the clip: the rms of p' and of its change per sample. A
click at the joins would show as a larger rms change near them.

  tools/paper_extension_joins.py out/paper s52-8x25-cvc3-dpsi1.8 ...
"""
import sys

import numpy as np

SPEED_OF_SOUND = 340.294                  # m/s, the case's default
REVOLUTION = 60.0 / 285.17                # s, the example's rotor
SPEED, GLIDE = 36.0, np.radians(6.0)      # m/s, the example's icao-approach
HUB_OVERHEAD = np.array([0.0, 0.0, 121.2 + 2.0])  # m: body origin over the centre mic at t = 0, hub 2 m up
MICROPHONES = {"centre": (0.0, 0.0, 1.2), "port": (0.0, 150.0, 1.2), "starboard": (0.0, -150.0, 1.2)}
HALF_WINDOW = 0.03                        # s


def reception_time(emission, microphone):
    hub = HUB_OVERHEAD + emission * SPEED * np.array([np.cos(GLIDE), 0.0, -np.sin(GLIDE)])
    return emission + np.linalg.norm(hub - np.array(microphone)) / SPEED_OF_SOUND


def main():
    folder, cases = sys.argv[1], sys.argv[2:]
    print("| case | microphone | joins in the clip | rms change per sample near / elsewhere (Pa) | rms p' near / elsewhere (Pa) |")
    print("| --- | --- | --- | --- | --- |")
    for case in cases:
        for name, position in MICROPHONES.items():
            clip = np.genfromtxt(f"{folder}/{case}/out/pclip_{name}.csv", delimiter=",", skip_header=2)
            time, pressure = clip[:, 0], clip[:, 1]
            joins = [reception_time(k * REVOLUTION, position) for k in range(-200, 200)]
            joins = [t for t in joins if time[0] + HALF_WINDOW < t < time[-1] - HALF_WINDOW]
            change = np.diff(pressure)
            near = np.zeros(change.size, bool)
            for join in joins:
                near |= np.abs(time[1:] - join) < HALF_WINDOW
            rms = lambda values: np.sqrt(np.mean(values ** 2))  # noqa: E731
            print(f"| {case} | {name} | {len(joins)} | {rms(change[near]):.4f} / {rms(change[~near]):.4f} | "
                  f"{rms(pressure[1:][near]):.3f} / {rms(pressure[1:][~near]):.3f} |")


if __name__ == "__main__":
    main()
