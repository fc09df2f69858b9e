#!/usr/bin/python3
"""Rotor validation studies of issue 3 (docs/validation-rotor.md).

Each study writes case files into OUT/<study>/, runs them one after another
through the DISABLED_ runner of tests/validation/rotor_study_validation_test.cpp
and prints a markdown table; figures go to docs/figures/rotor-*.png.

  tools/rotor_study.py hover       [--build build/cpu] [--out out/rotor]   # Caradonna & Tung, 5/8/12 deg
  tools/rotor_study.py landgrebe   (uses the 8 deg hover run; runs it when missing)
  tools/rotor_study.py glauert     # edgewise rotor, mu = 0.05 .. 0.3
  tools/rotor_study.py convergence [--backend cuda]   # paper section 5.2 rotor
      [--repeats K] [--mesh-repeats M] [--meshes 4x10 8x25 16x30] [--conditions hover descent]
      [--prepare | --results-only]   # K runs per point, collective 9 + k * 1e-9 deg
  tools/rotor_study.py sensitivity # the hover blow-up: back-end or case?
  tools/rotor_study.py stability   # which settings keep that hover wake bounded
  tools/rotor_study.py cvc         # free-wake hybrid wake: contours against all rings
  tools/rotor_study.py all

Run with OMP_NUM_THREADS=2 (or 1) on a shared machine.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIGURES = os.path.join(ROOT, "docs", "figures")
DATA = os.path.join(ROOT, "tests", "validation", "data")
RHO = 1.225


# ----------------------------------------------------------------------------
# case files


def rotor_case(
    name,
    blades,
    radius,
    rpm,
    collective,
    chord_over_radius,
    revolutions,
    dpsi_deg,
    root=0.2,
    chordwise=4,
    spanwise=12,
    spacing="half-cosine",
    twist_root=0.0,
    twist_tip=0.0,
    core_radius=None,
    cutoff_revolutions=None,
    freestream=(0.0, 0.0, 0.0),
    integration="euler",
    interaction_core=None,
    collective_ramp=None,
    core_growth=True,
    far_wake=None,
):
    omega = rpm * 2.0 * math.pi / 60.0
    step = math.radians(dpsi_deg) / omega
    steps = round(revolutions * 360.0 / dpsi_deg)
    if core_radius is None:
        core_radius = 0.1 * chord_over_radius * radius  # 10 % of the chord
    wake = [
        'model = "free"',
        f'integration = "{integration}"',
        'core_model = "vatistas"',
        f"core_radius = {core_radius:.6g}",
        f"viscous_core_growth = {'true' if core_growth else 'false'}",
    ]
    if cutoff_revolutions is not None:
        wake.append(f"cutoff_revolutions = {cutoff_revolutions}")
    if interaction_core is not None:
        wake.append(f"interaction_core_radius = {interaction_core:.6g}")
    if far_wake is not None:  # (increment %, transition revolutions): the hybrid wake
        wake += ['far_wake = "contours"', f"contour_increment = {far_wake[0]!r}",
                 f"contour_transition_revolutions = {far_wake[1]!r}"]
    # A collective ramped from 0 over `collective_ramp` s (a soft start).
    collective_text = (f"{{ time = [0.0, {collective_ramp:.6g}], value = [0.0, {collective}] }}"
                       if collective_ramp else f"{collective}")
    return f"""[case]
name = "{name}"

[fluid]
density = {RHO}
freestream = [{freestream[0]:.6g}, {freestream[1]:.6g}, {freestream[2]:.6g}]

[time]
end = {steps * step:.10g}
step = {step:.10g}

[wake]
{chr(10).join(wake)}

[[rotor]]
name = "main"
blades = {blades}
radius = {radius}
rpm = {rpm:.8g}
collective = {collective_text}
chordwise_panels = {chordwise}
spanwise_panels = {spanwise}
spanwise_spacing = "{spacing}"

[[rotor.station]]
r = {root}
chord = {chord_over_radius:.6g}
twist = {twist_root}

[[rotor.station]]
r = 1.0
chord = {chord_over_radius:.6g}
twist = {twist_tip}
"""


def caradonna_tung(collective, revolutions=8, dpsi=10.0, **kw):
    # NASA TM-81232: R = 1.143 m, c = 0.1905 m (c/R = 0.16667), 2 blades,
    # untwisted NACA 0012, 1250 rpm (tip Mach 0.439). Root cut-out 0.2R: the
    # blade starts at the hub fairing (assumption, see the data README).
    return rotor_case(f"ct-{collective:g}deg", 2, 1.143, 1250.0, collective, 0.16667,
                      revolutions, dpsi, **kw)


# Paper section 5.2 main rotor (Table 1): 5 blades, chord 0.064R. Assumed:
# R = 7.3 m, Omega R = 218 m/s, untwisted, root cut-out 0.2R, collective 9 deg
# (hover CT about 0.0065, the weight coefficient of a 6500 kg helicopter).
PAPER_R = 7.3
PAPER_TIP_SPEED = 218.0
PAPER_RPM = PAPER_TIP_SPEED / PAPER_R * 60.0 / (2.0 * math.pi)


def paper_rotor(name, revolutions, dpsi, descent=0.0, collective=9.0, **kw):
    return rotor_case(name, 5, PAPER_R, PAPER_RPM, collective, 0.064, revolutions, dpsi,
                      freestream=(0.0, 0.0, descent), **kw)


# ----------------------------------------------------------------------------
# running


class Runner:
    def __init__(self, build, out, backend, prepare=False, results_only=False):
        self.binary = os.path.join(build, "bin", "rotor_study_runner")
        self.out = out
        self.backend = backend
        self.prepare = prepare  # only write the case files (for tools/rotor_device_runs.sh)
        self.results_only = results_only  # never run: a case without its results gives None

    def run(self, study, name, text, force=False, backend=None):
        """Runs one case on `backend` (default: the runner's); a case with its
        own back-end has it at the end of its name (-cpu, -cuda), which is how
        tools/rotor_device_runs.sh picks it."""
        if backend is not None:
            name = f"{name}-{backend}"
        folder = os.path.join(self.out, study)
        os.makedirs(folder, exist_ok=True)
        case = os.path.join(folder, name + ".toml")
        prefix = os.path.join(folder, name)
        summary = prefix + "_summary.txt"
        if os.path.exists(summary) and os.path.exists(case) and not force:
            with open(case) as f:
                if f.read() == text:
                    return load(prefix)
        if self.results_only:
            print(f"  no results for {study}/{name} (or its case file differs): left out",
                  file=sys.stderr)
            return None
        with open(case, "w") as f:
            f.write(text)
        if self.prepare:
            return placeholder()
        env = dict(os.environ, ROTOR_STUDY_BACKEND=backend or self.backend)
        start = time.time()
        subprocess.run([self.binary, case, prefix], env=env, check=True,
                       stdout=subprocess.DEVNULL)
        print(f"  ran {study}/{name} in {time.time() - start:.1f} s", file=sys.stderr)
        return load(prefix)


class Placeholder(dict):
    """Stands for a result in --prepare mode: every number is 1."""

    def __missing__(self, key):
        return 1.0


def placeholder():
    r = Placeholder()
    two = np.ones(2, dtype=[(n, float) for n in (
        "r_over_R", "cl", "thrust_per_span_N_per_m", "wake_age_deg", "tip_node_r_over_R",
        "tip_node_z_over_R", "centroid_r_over_R", "centroid_z_over_R", "time", "CT", "CQ", "CPi")])
    two["r_over_R"] = [0.0, 1.0]
    two["wake_age_deg"] = [0.0, 720.0]
    r["sections"] = r["tip"] = r["history"] = two
    return r


def load(prefix):
    result = {}
    with open(prefix + "_summary.txt") as f:
        for line in f:
            key, _, value = line.partition("=")
            key, value = key.strip(), value.strip()
            try:
                result[key] = float(value)
            except ValueError:
                result[key] = value
    result["sections"] = np.genfromtxt(prefix + "_sections.csv", delimiter=",", names=True)
    result["tip"] = np.genfromtxt(prefix + "_tip.csv", delimiter=",", names=True)
    result["history"] = np.genfromtxt(prefix + "_history.csv", delimiter=",", names=True)
    return result


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                rows.append(line.split(","))
    return rows[0], rows[1:]


# ----------------------------------------------------------------------------
# studies


def study_hover(runner, args):
    header, rows = read_table(os.path.join(DATA, "caradonna-tung", "thrust.csv"))
    print("\n### Caradonna & Tung hover thrust (1250 rpm)\n")
    print("| collective (deg) | measured CT (M_tip) | UVLM CT, last revolution (min..max) | deviation | wall time (s) |")
    print("| --- | --- | --- | --- | --- |")
    results = {}
    for row in rows:
        collective, rpm, mtip, ct = float(row[0]), float(row[1]), row[2], float(row[3])
        if rpm != 1250.0:
            continue
        r = runner.run("hover", f"ct-{collective:g}", caradonna_tung(collective, args.revolutions))
        results[collective] = (ct, r)
        print(f"| {collective:g} | {ct:.5f} ({mtip}) | {r['CT_mean_last_rev']:.5f} "
              f"({r['CT_min_last_rev']:.5f}..{r['CT_max_last_rev']:.5f}) | "
              f"{100 * (r['CT_mean_last_rev'] / ct - 1):+.1f} % | {r['wall_time_s']:.0f} |")
    # Thrust history and sectional loading
    _, cl_rows = read_table(os.path.join(DATA, "caradonna-tung", "sectional_cl_8deg.csv"))
    stations = np.array([float(x[0]) for x in cl_rows])
    cl_measured = np.array([float(x[1]) for x in cl_rows])
    figure, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    for collective, (ct, r) in sorted(results.items()):
        h = r["history"]
        line, = a.plot(h["time"] * 1250 / 60, h["CT"], lw=0.8, label=f"UVLM {collective:g} deg")
        a.axhline(ct, color=line.get_color(), ls="--", lw=0.8)
        s = r["sections"]
        b.plot(s["r_over_R"], s["cl"], "-o", ms=3, color=line.get_color(), label=f"UVLM {collective:g} deg")
    b.plot(stations, cl_measured, "ks", label="measured 8 deg (TM-81232 Table 17)")
    a.set_xlabel("revolutions")
    a.set_ylabel("CT")
    a.set_ylim(0, 0.012)
    a.set_title("thrust after an impulsive start (dashed: measured)")
    a.legend(fontsize=7)
    b.set_xlabel("r/R")
    b.set_ylabel("sectional thrust coefficient T'/(q_r c)")
    b.set_title("spanwise loading, mean of the last revolution")
    b.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "rotor-caradonna-tung.png"), dpi=120)
    if 8.0 in results:
        s = results[8.0][1]["sections"]
        print("\n### Spanwise loading, 8 deg\n")
        print("| r/R | measured cl (Table 17) | UVLM cl (interpolated) | deviation |")
        print("| --- | --- | --- | --- |")
        for x, cl in zip(stations, cl_measured):
            ours = np.interp(x, s["r_over_R"], s["cl"])
            print(f"| {x:.2f} | {cl:.4f} | {ours:.4f} | {100 * (ours / cl - 1):+.1f} % |")
    return results


def landgrebe(ct, sigma, blades, psi_deg, twist_deg=0.0):
    """Landgrebe's generalized hover wake (tip vortex), untwisted form checked."""
    psi = np.radians(psi_deg)
    A = 0.78
    lam = 0.145 + 27.0 * ct
    r = A + (1.0 - A) * np.exp(-lam * psi)
    k1 = -0.25 * (ct / sigma + 0.001 * twist_deg)
    k2 = -(1.41 + 0.0141 * twist_deg) * math.sqrt(ct / 2.0)
    psi_b = 2.0 * math.pi / blades
    z = np.where(psi <= psi_b, k1 * psi, k1 * psi_b + k2 * (psi - psi_b))
    return r, z


def early_descent(tip, ct, sigma, blades=2):
    """Descent metrics of the tip vortex before the first blade passage, in units
    of Landgrebe's k1 (and k2 after it); NOTES-landgrebe.md. "from TE" measures
    from the trailing-edge row (age 0), not from the rotor plane; "first half"
    is the mean rate over ages 0 .. psi_b/2 from the trailing edge; "pile" is the
    mean r/R and z/R of the tip vortex older than 2 revolutions (the rolled-up
    starting wake of an impulsive start parks there instead of moving away)."""
    k1 = -0.25 * ct / sigma
    k2 = -1.41 * math.sqrt(ct / 2.0)
    psi_b = 2.0 * math.pi / blades
    age = np.radians(tip["wake_age_deg"])
    out = {}
    for key in ("centroid", "tip_node"):
        z = tip[key + "_z_over_R"]
        z_b = np.interp(psi_b, age, z)
        out[key] = (z_b / psi_b / k1, (z_b - z[0]) / psi_b / k1,
                    (np.interp(psi_b / 2, age, z) - z[0]) / (psi_b / 2) / k1,
                    (np.interp(2 * psi_b, age, z) - z_b) / psi_b / k2)
    old = age > 4.0 * math.pi
    out["pile"] = ((float(np.mean(tip["centroid_r_over_R"][old])), float(np.mean(tip["centroid_z_over_R"][old])))
                   if old.any() else (float("nan"), float("nan")))
    return out


def study_landgrebe(runner, args):
    sigma = 2 * 0.16667 / math.pi
    chord = 0.1905
    print("\n### Tip vortex against Landgrebe's generalized wake (Caradonna & Tung, 8 deg)\n")
    n = f"{args.revolutions:g}"
    variants = [
        (f"{n} rev, rc 0.1c", "hover", "ct-8", caradonna_tung(8.0, args.revolutions)),
        ("4 rev, rc 0.1c", "landgrebe", "lg-4rev", caradonna_tung(8.0, 4)),
        ("4 rev, rc 0.1c, dpsi 5 deg", "landgrebe", "lg-4rev-dpsi5", caradonna_tung(8.0, 4, dpsi=5.0)),
        (f"{n} rev, rc 0.25c", "landgrebe", f"lg-{n}rev-rc0p25c",
         caradonna_tung(8.0, args.revolutions, core_radius=0.25 * chord)),
        # NOTES-landgrebe.md: where the early-descent gap comes from.
        ("4 rev, rc 0.25c", "landgrebe", "lg-4rev-rc0p25c", caradonna_tung(8.0, 4, core_radius=0.25 * chord)),
        ("4 rev, 24 spanwise panels", "landgrebe", "lg-4rev-span24", caradonna_tung(8.0, 4, spanwise=24)),
        ("4 rev, 8 chordwise panels", "landgrebe", "lg-4rev-chord8", caradonna_tung(8.0, 4, chordwise=8)),
        ("4 rev, interaction core 0.5c", "landgrebe", "lg-4rev-ic0p5c",
         caradonna_tung(8.0, 4, interaction_core=0.5 * chord)),
        ("6 rev, collective ramp over 1 rev", "landgrebe", "lg-6rev-ramp1",
         caradonna_tung(8.0, 6, collective_ramp=60.0 / 1250.0)),
        ("8 rev", "landgrebe", "lg-8rev", caradonna_tung(8.0, 8)),
        ("10 rev", "landgrebe", "lg-10rev", caradonna_tung(8.0, 10)),
        ("6 rev, wake cut at 3 rev", "landgrebe", "lg-6rev-cut3", caradonna_tung(8.0, 6, cutoff_revolutions=3)),
        ("8 rev, wake cut at 3 rev", "landgrebe", "lg-8rev-cut3", caradonna_tung(8.0, 8, cutoff_revolutions=3)),
        ("6 rev, wake cut at 3 rev, rc 0.25c", "landgrebe", "lg-6rev-cut3-rc0p25c",
         caradonna_tung(8.0, 6, cutoff_revolutions=3, core_radius=0.25 * chord)),
        ("8 rev, rc 0.25c", "landgrebe", "lg-8rev-rc0p25c", caradonna_tung(8.0, 8, core_radius=0.25 * chord)),
    ]
    figure, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    psi_plot = np.linspace(0, 720, 200)
    table = []
    metrics = []
    for label, study, name, text in variants:
        r = runner.run(study, name, text)
        if r is None:  # --results-only and not run yet
            continue
        ct = r["CT_mean_last_rev"]
        tip = r["tip"]
        psi = tip["wake_age_deg"]
        keep = psi <= 720
        lr, lz = landgrebe(ct, sigma, 2, psi_plot)
        line, = a.plot(psi[keep], tip["centroid_r_over_R"][keep], lw=1, label=f"UVLM {label}")
        b.plot(psi[keep], tip["centroid_z_over_R"][keep], lw=1, color=line.get_color(), label=f"UVLM {label}")
        for age in (30, 90, 180, 270, 360, 540, 720):
            i = np.argmin(abs(psi - age))
            l_r, l_z = landgrebe(ct, sigma, 2, np.array([psi[i]]))
            table.append((label, ct, psi[i], tip["centroid_r_over_R"][i], l_r[0],
                          tip["centroid_z_over_R"][i], l_z[0], tip["tip_node_z_over_R"][i]))
        metrics.append((label, ct, early_descent(tip, ct, sigma)))
    ct8 = table[0][1]
    lr, lz = landgrebe(ct8, sigma, 2, psi_plot)
    a.plot(psi_plot, lr, "k--", label=f"Landgrebe, CT = {ct8:.4f}")
    b.plot(psi_plot, lz, "k--", label="Landgrebe")
    a.set_xlabel("wake age (deg)")
    a.set_ylabel("r/R")
    b.set_xlabel("wake age (deg)")
    b.set_ylabel("z/R")
    a.legend(fontsize=6)
    b.legend(fontsize=6)
    a.set_title("tip vortex radial position")
    b.set_title("tip vortex axial position")
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "rotor-landgrebe.png"), dpi=120)
    print("| run | CT | wake age (deg) | r/R UVLM | r/R Landgrebe | z/R UVLM (centroid) | z/R Landgrebe | z/R UVLM (tip node) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for row in table:
        print(f"| {row[0]} | {row[1]:.5f} | {row[2]:.0f} | {row[3]:.3f} | {row[4]:.3f} | {row[5]:.4f} | {row[6]:.4f} | {row[7]:.4f} |")
    print("\n### Descent before the first blade passage, in Landgrebe's k1 (after it, in k2)\n")
    print("| run | CT | centroid 0-180 deg | from TE | first 90 deg from TE | 180-360 deg / k2 "
          "| tip node 0-180 deg | from TE | first 90 deg from TE | 180-360 deg / k2 | r/R, z/R older than 2 rev |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, ct, m in metrics:
        c, t = m["centroid"], m["tip_node"]
        print(f"| {label} | {ct:.5f} | {c[0]:.2f} | {c[1]:.2f} | {c[2]:.2f} | {c[3]:.2f} "
              f"| {t[0]:.2f} | {t[1]:.2f} | {t[2]:.2f} | {t[3]:.2f} | {m['pile'][0]:.2f}, {m['pile'][1]:.2f} |")


def glauert_inflow(ct, mu):
    """lambda_i of Glauert's equation for a disc at zero incidence."""
    lam_h = math.sqrt(ct / 2.0)
    lam = lam_h
    for _ in range(200):
        lam = 0.5 * lam + 0.5 * ct / (2.0 * math.sqrt(mu * mu + lam * lam))
    return lam


def study_glauert(runner, args):
    # Edgewise 4-bladed rotor, aspect ratio R/c = 12.5 (c/R = 0.08, sigma = 0.102),
    # untwisted, 8 deg collective, zero cyclic, shaft normal to the stream,
    # R = 1 m, Omega R = 100 m/s. 10 deg steps, free wake, 4 revolutions; the
    # wake is cut off after 3 revolutions (--ff-revolutions, --ff-cutoff). The
    # cut end is then mu * 2 pi * 3 R downstream of where it was shed: 0.94 R
    # at mu = 0.05, still under the disc; 1.9 R at mu = 0.1.
    radius, tip_speed = 1.0, 100.0
    rpm = tip_speed / radius * 60.0 / (2.0 * math.pi)
    print("\n### Edgewise rotor: induced power against Glauert\n")
    print("| mu | CT | CPi (UVLM) | lambda_i Glauert | kappa = CPi/(CT lambda_i) | wall time (s) |")
    print("| --- | --- | --- | --- | --- | --- |")
    mus, kappas = [], []
    for mu in args.mu:
        revolutions = 6 if mu == 0.0 else args.ff_revolutions
        text = rotor_case(f"ff-mu{mu:g}", 4, radius, rpm, 8.0, 0.08, revolutions, 10.0,
                          spanwise=10, freestream=(mu * tip_speed, 0.0, 0.0),
                          cutoff_revolutions=None if mu == 0.0 else args.ff_cutoff)
        r = runner.run("glauert", f"mu{mu:g}", text)
        ct, cpi = r["CT_mean_last_rev"], r["CPi_mean_last_rev"]
        lam = glauert_inflow(ct, mu)
        kappa = cpi / (ct * lam)
        mus.append(mu)
        kappas.append(kappa)
        print(f"| {mu:g} | {ct:.5f} | {cpi:.3e} | {lam:.5f} | {kappa:.3f} | {r['wall_time_s']:.0f} |")
    figure, a = plt.subplots(figsize=(5.5, 4))
    a.plot(mus, kappas, "o-", label="UVLM, zero cyclic, no flapping")
    a.axhline(1.0, color="k", lw=0.8, ls="--", label="Glauert (uniform inflow)")
    a.set_xlabel("advance ratio mu")
    a.set_ylabel("kappa = P_i / (T v_i,Glauert)")
    a.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "rotor-glauert.png"), dpi=120)


def parse_mesh(text):
    """'16x30' (chordwise x spanwise panels) -> (16, 30); also '16X30', '16×30', '16,30'."""
    parts = re.split(r"[xX×,]", text.strip())
    try:
        mesh = tuple(int(v) for v in parts)
    except ValueError:
        mesh = ()
    if len(mesh) != 2 or min(mesh) < 1:
        raise argparse.ArgumentTypeError(f"mesh {text!r}: expected CHORDWISExSPANWISE, e.g. 16x30")
    return mesh


def repeat_statistics(values):
    """Mean, sample standard deviation (nan for one value) and count."""
    v = np.array([x for x in values if np.isfinite(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan, 0
    return float(np.mean(v)), (float(np.std(v, ddof=1)) if len(v) > 1 else math.nan), len(v)


def mean_last_revolutions(r, revolutions):
    """CT averaged over the last `revolutions` revolutions of the history."""
    n = int(round(r["steps_per_revolution"] * revolutions))
    ct = np.atleast_1d(r["history"]["CT"])
    return float(np.mean(ct[-n:])) if 0 < n <= len(ct) else math.nan


def study_convergence(runner, args):
    # Each point (condition, mesh, dpsi, cut-off) is run --repeats times with
    # the collective moved by k * --perturbation (k = 0 .. K-1; k = 0 is the
    # unperturbed case under its old name, so one repeat is the old study).
    # The free wake is chaotic (docs/validation.md 9.R5, 9.R6): there a 1e-9
    # deg seed grew to a few per cent of CT within 4-5 revolutions, so the
    # repeats sample that spread (once the seed has grown to it), and the
    # differences between points are read against it.
    v_h = PAPER_TIP_SPEED * math.sqrt(0.0065 / 2.0)
    descent = 0.4 * v_h
    print(f"\n### Paper section 5.2 rotor (R = {PAPER_R} m, Omega R = {PAPER_TIP_SPEED} m/s, 5 blades, "
          f"c = 0.064R, 9 deg): hover and descent at {descent:.2f} m/s = 0.4 v_h\n")
    # One physical regularisation for every mesh and step (docs/theory.md,
    # "Surface-wake interaction core"): without it the singular bound vortices
    # meet the hover wake and the runs are fragile (study_sensitivity); 0.5 c
    # is the smallest core of study_stability that kept the hover runs bounded
    # at both 5 and 1.8 deg.
    interaction_core = args.interaction_core * 0.064 * PAPER_R
    print(f"Interaction core radius {interaction_core:.4g} m = {args.interaction_core:g} c. "
          f"Repeats: collective 9 + k * {args.perturbation:g} deg, k = 0 .. K-1.\n")
    mesh = tuple(args.mesh)
    base = args.dpsi[0]
    repeats = max(1, args.repeats)
    mesh_repeats = repeats if args.mesh_repeats is None else max(1, args.mesh_repeats)
    mesh_conditions = args.conditions if args.mesh_conditions is None else args.mesh_conditions

    # The points, in the old study's order; the reference of each condition
    # (base mesh, base step, cut-off 3, 5 revolutions) is the point the
    # cut-off, step and mesh series share.
    points = []
    for condition in args.conditions:
        for cutoff in args.cutoffs:
            points.append((condition, mesh, base, cutoff, cutoff + 2, repeats))
        for dpsi in args.dpsi[1:]:
            points.append((condition, mesh, dpsi, 3, 5, repeats))
        if condition in mesh_conditions:
            for m in args.meshes:
                if m != mesh:
                    points.append((condition, m, base, 3, 5, mesh_repeats))
        reference = (condition, mesh, base, 3, 5)
        if not any(p[:5] == reference for p in points):
            points.append(reference + (repeats,))
    seen, unique = set(), []
    for p in points:
        if p[:5] not in seen:
            seen.add(p[:5])
            unique.append(p)
    points = unique

    def run_one(condition, m, dpsi, cutoff, revolutions, k):
        vd = descent if condition == "descent" else 0.0
        name = f"{condition}-{m[0]}x{m[1]}-dpsi{dpsi:g}-cut{cutoff:g}-rev{revolutions:g}"
        if k > 0:  # never ends in -cpu/-cuda (tools/rotor_device_runs.sh)
            name += f"-p{k}" if args.perturbation == 1e-9 else f"-p{k}-d{args.perturbation:g}"
        text = paper_rotor(name, revolutions, dpsi, vd, collective=9.0 + k * args.perturbation,
                           chordwise=m[0], spanwise=m[1], cutoff_revolutions=cutoff,
                           interaction_core=interaction_core)
        return runner.run("convergence", name, text)

    two = args.average_revolutions
    stats = {}
    for condition, m, dpsi, cutoff, revolutions, count in points:
        runs = [run_one(condition, m, dpsi, cutoff, revolutions, k) for k in range(count)]
        runs = [r for r in runs if r is not None]  # --results-only: the runs that have results
        if not runs:
            continue
        ct = [r["CT_mean_last_rev"] for r in runs]
        # The longer mean only where the whole window has the full wake.
        ct2 = [mean_last_revolutions(r, two) if revolutions - two >= cutoff else math.nan
               for r in runs]
        cl = [float(np.interp(0.75, r["sections"]["r_over_R"], r["sections"]["cl"])) for r in runs]
        stats[(condition, m, dpsi, cutoff, revolutions)] = dict(
            runs=runs, ct=repeat_statistics(ct), ct2=repeat_statistics(ct2), cl=repeat_statistics(cl),
            ct_values=ct, wall=float(np.mean([r["wall_time_s"] for r in runs])))

    def cell(statistic, digits):
        mean, sd, n = statistic
        if n == 0:
            return "—"
        return f"{mean:.{digits}f}" if n < 2 else f"{mean:.{digits}f} ± {sd:.2g}"

    print(f"Means over the K repeats ± their sample standard deviation; CT averaged over the last "
          f"revolution and over the last {two:g} (— where that window is not all past the cut-off); "
          f"cl at 0.75 R = T'/(q_r c), last-revolution mean, interpolated; wall time per run.\n")
    print(f"| condition | mesh | dpsi (deg) | wake cut-off (rev) | revolutions run | K | "
          f"CT, last revolution | CT, last {two:g} revolutions | cl at 0.75R | wall time (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, s in stats.items():
        condition, m, dpsi, cutoff, revolutions = key
        print(f"| {condition} | {m[0]}x{m[1]} | {dpsi:g} | {cutoff:g} | {revolutions:g} | {s['ct'][2]} | "
              f"{cell(s['ct'], 5)} | {cell(s['ct2'], 5)} | {cell(s['cl'], 4)} | {s['wall']:.0f} |",
              flush=True)

    # Differences from the reference in units of the combined standard error
    # sqrt(sd_a^2/K_a + sd_b^2/K_b). A point of one run has no sd of its own:
    # it takes the pooled sd of its condition's repeated points (marked *).
    def pooled(condition, which):
        num = den = 0.0
        for key, s in stats.items():
            mean, sd, n = s[which]
            if key[0] == condition and n > 1:
                num += (n - 1) * sd * sd
                den += n - 1
        return math.sqrt(num / den) if den > 0 else math.nan

    def difference(a, b, pooled_sd):
        (ma, sa, na), (mb, sb, nb) = a, b
        if na == 0 or nb == 0:
            return "—", "—"
        flagged = False
        if na < 2:
            sa, flagged = pooled_sd, True
        if nb < 2:
            sb, flagged = pooled_sd, True
        percent = f"{100 * (ma / mb - 1):+.1f} %"
        se = math.sqrt(sa * sa / na + sb * sb / nb)
        if not (se > 0):  # nan or 0: no spread known
            return percent, "—"
        return percent, f"{(ma - mb) / se:+.1f}{'*' if flagged else ''}"

    print(f"\nDifferences from each condition's reference point ({mesh[0]}x{mesh[1]}, {base:g} deg, "
          f"cut-off 3, 5 revolutions), and in units of the combined standard error "
          f"sqrt(sd_a^2/K_a + sd_b^2/K_b) (\\* : a one-run side takes its condition's pooled sd). "
          f"|d/SE| below about 2-3 is within the run-to-run spread.\n")
    for condition in args.conditions:
        parts = [f"{label} " + (f"{pooled(condition, w):.2e}" if np.isfinite(pooled(condition, w))
                                else "— (no repeats)") for label, w in
                 (("CT", "ct"), (f"CT {two:g} rev", "ct2"), ("cl(0.75R)", "cl"))]
        print(f"- {condition}: pooled sd over the repeated points: " + ", ".join(parts))
    print()
    print(f"| condition | point | K | CT, last revolution: diff | diff / SE | "
          f"CT, last {two:g} revolutions: diff | diff / SE | cl at 0.75R: diff | diff / SE |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, s in stats.items():
        condition, m, dpsi, cutoff, revolutions = key
        ref = (condition, mesh, base, 3, 5)
        if key == ref or ref not in stats:
            continue
        r = stats[ref]
        cells = []
        for which in ("ct", "ct2", "cl"):
            cells += difference(s[which], r[which], pooled(condition, which))
        print(f"| {condition} | {m[0]}x{m[1]}, {dpsi:g} deg, cut {cutoff:g} | {s['ct'][2]} | "
              + " | ".join(cells) + " |", flush=True)

    figure, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    for condition, style in (("hover", "-"), ("descent", "--")):
        for key, s in stats.items():
            if key[0] == condition and key[2] == base and key[1] == mesh:
                color = None  # the repeats (thin) in the colour of their k = 0 run
                for k, r in enumerate(s["runs"]):
                    label = f"{condition}, cut-off {key[3]:g} rev" if k == 0 else None
                    width = 0.8 if k == 0 else 0.4
                    h = r["history"]
                    line, = a.plot(h["time"] * PAPER_RPM / 60, h["CT"], style, lw=width, label=label,
                                   color=color)
                    color = line.get_color()
                    sec = r["sections"]
                    b.plot(sec["r_over_R"], sec["cl"], style + ("o" if k == 0 else ""), ms=2, lw=width,
                           color=color, label=label)
    a.set_xlabel("revolutions")
    a.set_ylabel("CT")
    a.legend(fontsize=7)
    b.set_xlabel("r/R")
    b.set_ylabel("T'/(q_r c)")
    b.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "rotor-convergence.png"), dpi=120)


def study_sensitivity(runner, args):
    # The 5-bladed hover case that blew up on the cuda back-end
    # (tests/gpu/cuda_uvlm_test.cpp): 2 x 6 panels, 5 deg, 3-revolution cut-off,
    # 5 revolutions. Collective perturbed by 1e-9 deg and 1e-7 deg on the cpu
    # back-end (double), and both back-ends with and without the interaction
    # core: is the blow-up the back-end's or the case's?
    print("\n### Hover sensitivity: paper rotor, 2 x 6 panels, 5 deg, cut-off 3 rev, 5 rev\n")
    print("| interaction core (m) | collective (deg) | back-end | CT, last revolution | "
          "min CT | max CT | wall time (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    core = 0.25 * 0.064 * PAPER_R
    runs = [(None, 9.0, "cpu"), (None, 9.0, "cuda"), (None, 9.0 + 1e-9, "cpu"),
            (None, 9.0 - 1e-9, "cpu"), (None, 9.0 + 1e-7, "cpu"), (core, 9.0, "cpu"),
            (core, 9.0, "cuda"), (core, 9.0 + 1e-9, "cpu"), (core, 9.0 + 1e-9, "cuda")]
    for interaction, collective, backend in runs:
        tag = "none" if interaction is None else f"{interaction:.4g}"
        name = f"hover-2x6-ic{tag}-coll{collective!r}"
        text = rotor_case(name, 5, PAPER_R, PAPER_RPM, collective, 0.064, 5, 5.0, chordwise=2,
                          spanwise=6, cutoff_revolutions=3, interaction_core=interaction)
        r = runner.run("sensitivity", name, text, backend=backend)
        ct = r["history"]["CT"]
        print(f"| {tag} | {collective!r} | {backend} | {r['CT_mean_last_rev']:.5g} | "
              f"{np.min(ct):.4g} | {np.max(ct):.4g} | {r['wall_time_s']:.0f} |", flush=True)


def study_stability(runner, args):
    # Which setting keeps the paper rotor's hover free wake bounded past the
    # wake cut-off? Every blow-up of the convergence study began after the
    # cut-off had started (3.2-4.3 revolutions with a 3-revolution cut-off,
    # 6.3 with 5). Variants of hover 4 x 10, 5 deg, cut-off 3, 5 revolutions,
    # interaction core 0.25 c, on the cuda back-end (its kernels agree with
    # the cpu back-end on every call of such a run: tests/gpu).
    print("\n### Hover stability past the wake cut-off: paper rotor, 4 x 10, 5 deg\n")
    print("| variant | CT, last revolution | min CT after rev 1 | first revolution with CT < -0.01 "
          "or > 0.05 | wall time (s) |")
    print("| --- | --- | --- | --- | --- |")
    chord = 0.064 * PAPER_R
    revolution = 60.0 / PAPER_RPM
    base = dict(chordwise=4, spanwise=10, cutoff_revolutions=3, interaction_core=0.25 * chord)
    variants = [
        ("baseline (Euler)", {}),
        ("no cut-off", dict(cutoff_revolutions=None)),
        ("Adams-Bashforth 2", dict(integration="adams-bashforth-2")),
        ("collective ramp over 1 rev", dict(collective_ramp=revolution)),
        ("wake core 0.2 c", dict(core_radius=0.2 * chord)),
        ("no viscous core growth", dict(core_growth=False)),
        ("interaction core 0.5 c", dict(interaction_core=0.5 * chord)),
        ("ramp + Adams-Bashforth 2", dict(collective_ramp=revolution,
                                          integration="adams-bashforth-2")),
    ]
    for dpsi in (5.0, 1.8):
        for label, change in variants:
            settings = dict(base, **change)
            name = f"stab-dpsi{dpsi:g}-" + "".join(c if c.isalnum() else "_" for c in label)
            text = paper_rotor(name, 5, dpsi, **settings)
            r = runner.run("stability", name, text)
            h = r["history"]
            rev = h["time"] / revolution
            ct = h["CT"]
            bad = np.where((ct < -0.01) | (ct > 0.05))[0]
            first = f"{rev[bad[0]]:.2f}" if len(bad) else "none"
            print(f"| {label}, {dpsi:g} deg | {r['CT_mean_last_rev']:.5g} | {np.min(ct[rev > 1]):.4g} | "
                  f"{first} | {r['wall_time_s']:.0f} |", flush=True)


def study_cvc(runner, args):
    # Free-wake hover, hybrid wake (rings, then constant-vorticity contours
    # beyond a transition age; docs/theory.md "Hybrid wake") against the
    # all-ring wake, everything else equal. Caradonna & Tung at 8 deg on a
    # coarse lattice with the interaction core (about one chordwise panel,
    # docs/validation.md 9.R1). A free wake is chaotic: the all-ring case is
    # also run with the collective perturbed by 1e-9 deg, the noise floor
    # against which the contour differences are read.
    mesh = tuple(args.cvc_mesh)
    dpsi, revolutions, transition = args.cvc_dpsi, args.cvc_revolutions, args.cvc_transition
    chord = 0.16667 * 1.143
    core = chord / mesh[0] if args.cvc_core is None else args.cvc_core  # one chordwise panel
    print(f"\n### Free-wake hybrid wake against all rings: Caradonna & Tung, 8 deg, "
          f"{mesh[0]} x {mesh[1]} panels, {dpsi:g} deg steps, {revolutions:g} revolutions, "
          f"contours from {transition:g} rev, interaction core {core:.4g} m\n")
    tag = f"{mesh[0]}x{mesh[1]}-dpsi{dpsi:g}-rev{revolutions:g}-ic{core:.4g}"

    def case(collective, far_wake=None):
        return caradonna_tung(collective, revolutions, dpsi, chordwise=mesh[0], spanwise=mesh[1],
                              interaction_core=core, far_wake=far_wake)

    rings = runner.run("cvc", f"rings-{tag}", case(8.0))
    variants = []
    for delta in args.cvc_noise:
        variants.append((f"all rings, collective 8 + {delta:g} deg",
                         runner.run("cvc", f"rings-{tag}-perturbed{delta:g}", case(8.0 + delta))))
    for increment in args.cvc_increments:
        r = runner.run("cvc", f"contours{increment:g}-tr{transition:g}-{tag}",
                       case(8.0, (increment, transition)))
        variants.append((f"contours, {increment:g} %", r))

    s0 = rings["sections"]
    peak = np.max(np.abs(s0["cl"]))
    ct0 = rings["CT_mean_last_rev"]

    def last_rev_sd(r):
        ct = r["history"]["CT"]
        n = int(round(r["steps_per_revolution"]))
        return np.std(ct[-n:])

    print("| far wake | CT, last revolution | from all rings | max over r/R of \\|dcl\\| / peak cl | "
          "sd of CT over the last revolution / CT | vortex segments at the end | wall time (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    print(f"| all rings | {ct0:.6f} | — | — | {last_rev_sd(rings) / ct0:.3f} | "
          f"{rings['vortex_segments']:.0f} | {rings['wall_time_s']:.0f} |")
    figure, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    h = rings["history"]
    per_rev = dpsi / 360.0
    a.plot(np.arange(1, len(h) + 1) * per_rev, h["CT"], "k-", lw=1.2, label="all rings")
    b.plot(s0["r_over_R"], s0["cl"], "k-o", ms=3, lw=1.2, label="all rings")
    for label, r in variants:
        ct = r["CT_mean_last_rev"]
        s = r["sections"]
        dcl = np.max(np.abs(s["cl"] - s0["cl"])) / peak
        print(f"| {label} | {ct:.6f} | {100 * (ct / ct0 - 1):+.3f} % | {dcl:.2e} | "
              f"{last_rev_sd(r) / ct:.3f} | {r['vortex_segments']:.0f} | {r['wall_time_s']:.0f} |",
              flush=True)
        h = r["history"]
        a.plot(np.arange(1, len(h) + 1) * per_rev, h["CT"], lw=0.7, label=label)
        b.plot(s["r_over_R"], s["cl"], "-", lw=0.7, label=label)
    # Through time: rms over windows of the step-by-step |CT - all rings' CT|
    # / all rings' mean CT, the first half revolutions after the transition
    # and then whole revolutions. Any perturbation (1e-9 deg, or the contours'
    # rounding at the transition) grows through the chaotic free wake until it
    # saturates; only a difference above the 1e-9 deg run's in the same window
    # says anything about the contours.
    n = int(round(rings["steps_per_revolution"]))
    ct_ref = rings["history"]["CT"]
    total = len(ct_ref) / n
    edges = [0.0, transition, transition + 0.5, transition + 1.0]
    while edges[-1] + 1.0 <= total + 1e-9:
        edges.append(edges[-1] + 1.0)
    windows = list(zip(edges[:-1], edges[1:]))
    print("\nrms over each window of revolutions of the step-by-step |CT - CT(all rings)| / CT(all rings, "
          "mean of the last revolution):\n")
    print("| far wake | " + " | ".join(f"rev {x:g}-{y:g}" for x, y in windows) + " |")
    print("| --- " * (len(windows) + 1) + "|")
    for label, r in variants:
        d = (r["history"]["CT"][:len(ct_ref)] - ct_ref) / ct0
        cells = [np.sqrt(np.mean(d[int(round(x * n)):int(round(y * n))] ** 2)) for x, y in windows]
        print(f"| {label} | " + " | ".join(f"{v:.1e}" for v in cells) + " |", flush=True)
    a.axvline(transition, color="grey", ls=":", lw=0.8)
    a.set_xlabel("revolutions")
    a.set_ylabel("CT")
    a.set_title("thrust history (dotted: contour transition age)")
    a.legend(fontsize=6)
    b.set_xlabel("r/R")
    b.set_ylabel("T'/(q_r c)")
    b.set_title("spanwise loading, mean of the last revolution")
    b.legend(fontsize=6)
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "rotor-cvc-free-wake.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", choices=["hover", "landgrebe", "glauert", "convergence", "sensitivity",
                                          "stability", "cvc", "all"])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "cpu"))
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "rotor-study"))
    parser.add_argument("--backend", default="cpu", choices=["cpu", "cuda"])
    parser.add_argument("--revolutions", type=float, default=8)
    parser.add_argument("--ff-revolutions", type=float, default=4,
                        help="revolutions of the forward-flight (glauert) runs")
    parser.add_argument("--ff-cutoff", type=float, default=3,
                        help="wake cut-off of the forward-flight runs, revolutions")
    parser.add_argument("--mu", type=float, nargs="+", default=[0.0, 0.05, 0.1, 0.15, 0.2, 0.3])
    parser.add_argument("--mesh", type=int, nargs=2, default=[4, 10],
                        help="chordwise and spanwise panels of the cut-off and dpsi runs")
    parser.add_argument("--meshes", type=parse_mesh, nargs="+",
                        default=[(2, 6), (4, 10), (8, 25)],
                        help="meshes of the convergence study, CHORDWISExSPANWISE (e.g. 16x30)")
    parser.add_argument("--repeats", type=int, default=1,
                        help="convergence: runs per point, collective 9 + k * --perturbation deg")
    parser.add_argument("--mesh-repeats", type=int, default=None,
                        help="convergence: runs per point of the --meshes (default --repeats)")
    parser.add_argument("--perturbation", type=float, default=1e-9,
                        help="convergence: collective step between repeats (deg)")
    parser.add_argument("--conditions", nargs="+", default=["hover", "descent"],
                        choices=["hover", "descent"], help="convergence: flight conditions")
    parser.add_argument("--mesh-conditions", nargs="+", default=None, choices=["hover", "descent"],
                        help="convergence: conditions of the --meshes points (default --conditions)")
    parser.add_argument("--average-revolutions", type=float, default=2,
                        help="convergence: the longer CT mean, over this many last revolutions")
    parser.add_argument("--results-only", action="store_true",
                        help="convergence: print from the results in OUT, run nothing; a case "
                             "without results is left out of the table")
    parser.add_argument("--figures", default=None,
                        help="folder of the figures (default docs/figures; with --prepare OUT/placeholder-figures)")
    parser.add_argument("--prepare", action="store_true",
                        help="write the case files only (to run them elsewhere)")
    parser.add_argument("--dpsi", type=float, nargs="+", default=[5.0, 2.8125, 1.8],
                        help="first: the step of the cut-off and mesh runs")
    parser.add_argument("--cutoffs", type=float, nargs="+", default=[2, 3, 5])
    parser.add_argument("--interaction-core", type=float, default=0.5,
                        help="interaction core radius of the convergence study, in chords")
    parser.add_argument("--cvc-mesh", type=int, nargs=2, default=[3, 10])
    parser.add_argument("--cvc-dpsi", type=float, default=10.0)
    parser.add_argument("--cvc-revolutions", type=float, default=5)
    parser.add_argument("--cvc-transition", type=float, default=1.0,
                        help="contour transition age of the cvc study (revolutions)")
    parser.add_argument("--cvc-increments", type=float, nargs="+", default=[10, 5, 3, 1, 0.3])
    parser.add_argument("--cvc-core", type=float, default=None,
                        help="interaction core of the cvc study (m); default one chordwise panel")
    parser.add_argument("--cvc-noise", type=float, nargs="+", default=[1e-9],
                        help="collective perturbations (deg) of the all-ring noise floor")
    args = parser.parse_args()
    global FIGURES
    if args.figures is not None:
        FIGURES = args.figures
    elif args.prepare:
        FIGURES = os.path.join(args.out, "placeholder-figures")  # keep docs/figures intact
    os.makedirs(FIGURES, exist_ok=True)
    runner = Runner(args.build, args.out, args.backend, args.prepare, args.results_only)
    studies = ["hover", "landgrebe", "glauert", "convergence"] if args.study == "all" else [args.study]
    for study in studies:
        globals()["study_" + study](runner, args)


if __name__ == "__main__":
    main()
