#!/usr/bin/python3
"""The paper's §5.2 study: mesh, far wake and azimuth step of the main rotor
in the steady certification approach, at the three certification microphones.

Every configuration is examples/paper/mr-certification-approach.toml with only
the main rotor's panels, the far wake (all rings, or contours with increment
CVC) and the azimuth step changed. Names: s52-<c>x<s>-<rings|cvcV>-dpsi<D>,
the baseline s52-30x30-rings-dpsi1.8.

  tools/paper_study.py prepare  --out DIR [--meshes 16x30 8x25] [--cvc 1 3 5]
                                [--dpsi 1.8 2.8125 5] [--no-baseline]
                                [--configs NAME ...] [--revolutions 4]
                                [--smoke] [--no-extension]
  tools/paper_study.py estimate [same selection]      # GPU wall-time model, batches
  tools/paper_study.py report   --out DIR [--figures docs/figures] [--baseline NAME]

prepare writes DIR/<name>/case.toml, DIR/order.txt (estimated GPU seconds and
name, cheapest first, read by tools/paper_device_runs.sh) and DIR/study.json.
A case's results go to DIR/<name>/out (`rotornoise run DIR/<name>/case.toml
--out DIR/<name>/out`). report reads DIR/<name>/out/summary.json,
out/metrics/<mic>/{summary.json,metrics.csv} and, for the p'(t) figure,
out/pclip_<mic>.csv (the device script's 1.5 s clip) or else the full
out/observer_<mic>.csv.

--smoke (local tests only) coarsens every configuration (panels / 4, dpsi x 4,
2 revolutions of aerodynamics unless --revolutions is given); --no-extension
drops [acoustics] extension_start / extension_end and shrinks the observer
windows and the metrics records to what the recorded steps reach.
"""
import argparse
import json
import math
import os
import re
import sys
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(ROOT, "examples", "paper", "mr-certification-approach.toml")
MICS = ["port", "centre", "starboard"]  # the paper's left, central and right microphones
BASELINE = "s52-30x30-rings-dpsi1.8"
FS = 25000.0  # observer sample rate of the example, Hz


# ----------------------------------------------------------------------------
# configurations


def fmt(value):
    return f"{float(value):g}"


class Config:
    def __init__(self, chordwise, spanwise, cvc, dpsi, revolutions=4.0):
        self.chordwise, self.spanwise = int(chordwise), int(spanwise)
        self.cvc = None if cvc in (None, "rings") else float(cvc)  # None: all rings
        self.dpsi = float(dpsi)
        self.revolutions = float(revolutions)

    @property
    def wake(self):
        return "rings" if self.cvc is None else f"cvc{fmt(self.cvc)}"

    @property
    def mesh(self):
        return f"{self.chordwise}x{self.spanwise}"

    @property
    def name(self):
        suffix = "" if self.revolutions == 4.0 else f"-rev{fmt(self.revolutions)}"
        return f"s52-{self.mesh}-{self.wake}-dpsi{fmt(self.dpsi)}{suffix}"

    def as_dict(self):
        return {"name": self.name, "chordwise_panels": self.chordwise,
                "spanwise_panels": self.spanwise, "far_wake": self.wake, "cvc": self.cvc,
                "azimuth_step_deg": self.dpsi, "revolutions": self.revolutions}


NAME_RE = re.compile(r"^s52-(\d+)x(\d+)-(rings|cvc[0-9.]+)-dpsi([0-9.]+)(?:-rev([0-9.]+))?$")


def parse_name(name):
    m = NAME_RE.match(name)
    if not m:
        raise SystemExit(f"not a study configuration name: {name}")
    wake = None if m.group(3) == "rings" else float(m.group(3)[3:])
    return Config(m.group(1), m.group(2), wake, m.group(4), m.group(5) or 4.0)


def selected_configs(args):
    if args.configs:
        return [parse_name(n) for n in args.configs]
    out = [] if args.no_baseline else [Config(30, 30, None, 1.8, args.revolutions)]
    for dpsi in args.dpsi:
        for mesh in args.meshes:
            c, s = mesh.lower().split("x")
            for cvc in args.cvc:
                cfg = Config(c, s, cvc, dpsi, args.revolutions)
                if cfg.name not in [o.name for o in out]:
                    out.append(cfg)
    return out


# ----------------------------------------------------------------------------
# the example, read and edited line by line (its comments are kept)


def table_of(line, state):
    m = re.match(r"^\s*(\[\[?)([A-Za-z0-9_.]+)\]\]?\s*(#.*)?$", line)
    if not m:
        return None
    name = m.group(2)
    if m.group(1) == "[[":
        state[name] = state.get(name, -1) + 1
        return f"{name}[{state[name]}]"
    return name


def edit_case(text, edits, drop=()):
    """edits: {(table, key): value text}; drop: {(table, key)}. table is
    'time', 'rotor[0]', 'observer[2]', ... Keys not found are appended to
    their table. Returns the new text."""
    lines, out, table, counts, done = text.splitlines(), [], "", {}, set()

    def flush(tab):
        for (t, k), v in edits.items():
            if t == tab and (t, k) not in done:
                out.append(f"{k} = {v}  # paper_study.py")
                done.add((t, k))

    for line in lines:
        new_table = table_of(line, counts)
        if new_table is not None:
            flush(table)
            table = new_table
            out.append(line)
            continue
        m = re.match(r"^(\s*)([A-Za-z0-9_]+)\s*=", line)
        if m and (table, m.group(2)) in drop:
            continue
        if m and (table, m.group(2)) in edits:
            key = m.group(2)
            was = line.split("=", 1)[1].split("#")[0].strip()
            done.add((table, key))
            if tomllib.loads(f"v = {was}") == tomllib.loads(f"v = {edits[(table, key)]}"):
                out.append(line)  # unchanged
                continue
            out.append(f"{key} = {edits[(table, key)]}  # paper_study.py (was {was})")
            done.add((table, key))
            continue
        out.append(line)
    flush(table)
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------
# geometry of the pass: when can a microphone hear a source time?


class Pass:
    def __init__(self, case):
        fp = case["flight_path"]
        assert fp.get("procedure") == "icao-approach", "the study needs procedure = icao-approach"
        self.speed = fp["speed"]
        self.gamma = math.radians(fp.get("glide_slope", 6.0))
        self.t0 = fp.get("overhead_time", 0.0)
        self.p0 = fp.get("overhead_position", [0.0, 0.0, 121.2])
        self.c0 = case.get("fluid", {}).get("speed_of_sound", 340.294)
        main = case["rotor"][0]
        self.radius = main["radius"]
        self.hub_z = main.get("hub_offset", [0, 0, 0])[2]
        self.mics = {o["name"]: o for o in case["observer"]}

    def hub(self, t):
        d = self.speed * (t - self.t0)
        return (self.p0[0] + d * math.cos(self.gamma), self.p0[1],
                self.p0[2] - d * math.sin(self.gamma) + self.hub_z)

    def reception(self, t, mic):
        """earliest and latest reception time of the strips at the rotor rim
        (the hub +- R in the disc plane, 24 azimuths) for source time t"""
        x = self.mics[mic]["position"]
        h = self.hub(t)
        times = []
        for k in range(24):
            a = 2.0 * math.pi * k / 24
            p = (h[0] + self.radius * math.cos(a), h[1] + self.radius * math.sin(a), h[2])
            times.append(t + math.dist(p, x) / self.c0)
        return min(times), max(times)

    def reachable(self, mic, source_from, source_to, margin):
        """reception window every strip reaches from sources over [from, to]"""
        return (self.reception(source_from + margin, mic)[1],
                self.reception(source_to - margin, mic)[0])


# ----------------------------------------------------------------------------
# prepare


def smoke_of(cfg):
    return Config(max(1, round(cfg.chordwise / 4)), max(3, round(cfg.spanwise / 4)), cfg.cvc,
                  cfg.dpsi * 4.0, cfg.revolutions)


def case_text(cfg, base_text, base, args):
    rpm = base["rotor"][0]["rpm"]
    revolution = 60.0 / rpm
    run = smoke_of(cfg) if args.smoke else cfg
    revolutions = cfg.revolutions if (not args.smoke or args.revolutions_given) else 2.0
    end = base["time"]["end"]
    start = end - revolutions * revolution
    edits = {
        ("case", "name"): json.dumps(cfg.name),
        ("case", "description"): json.dumps(
            f"Paper 5.2 study{' (smoke test, coarsened)' if args.smoke else ''}: {run.mesh} panels, "
            f"{'all-ring wake' if run.cvc is None else f'CVC {fmt(run.cvc)}'}, dpsi {fmt(run.dpsi)} deg, "
            f"{fmt(revolutions)} revolution{'' if revolutions == 1 else 's'} of aerodynamics"),
        ("time", "start"): repr(start),
        ("time", "azimuth_step"): fmt(run.dpsi),
        ("rotor[0]", "chordwise_panels"): str(run.chordwise),
        ("rotor[0]", "spanwise_panels"): str(run.spanwise),
    }
    drop = set()
    if run.cvc is None:
        edits[("wake", "far_wake")] = '"rings"'
        drop |= {("wake", "contour_increment"), ("wake", "contour_transition_revolutions")}
    else:
        edits[("wake", "far_wake")] = '"contours"'
        edits[("wake", "contour_increment")] = fmt(run.cvc)
    windows = {}
    geometry = Pass(base)
    step = math.radians(run.dpsi) / (rpm * 2.0 * math.pi / 60.0)
    source_start = base["acoustics"]["source_start"]
    if args.no_extension:
        drop |= {("acoustics", "extension_start"), ("acoustics", "extension_end")}
        first = max(start, source_start)
        for i, mic in enumerate(o["name"] for o in base["observer"]):
            # the same margin for every configuration, so that all share the windows
            lo, hi = geometry.reachable(mic, first, end, 0.025)
            lo, hi = math.ceil(lo * 1000) / 1000, math.floor(hi * 1000) / 1000
            if hi - lo < 0.1:
                raise SystemExit(f"{cfg.name}: observer {mic} would hear only [{lo}, {hi}] s")
            edits[(f"observer[{i}]", "start")] = fmt(lo)
            edits[(f"observer[{i}]", "end")] = fmt(hi)
            edits[(f"observer[{i}]", "samples")] = str(int(round((hi - lo) * FS)) + 1)
            windows[mic] = (lo, hi)
        shortest = min(hi - lo for lo, hi in windows.values())
        record = math.floor(shortest / 4.0 * 100) / 100  # at least 4 records
        edits[("metrics", "window")] = fmt(record)
        edits[("metrics", "segment")] = fmt(record)
    else:
        ext = (base["acoustics"].get("extension_start"), base["acoustics"].get("extension_end"))
        if None in ext:
            raise SystemExit("the example has no [acoustics] extension_start / extension_end")
        for o in base["observer"]:
            lo, hi = geometry.reachable(o["name"], ext[0], ext[1], 3.0 * step)
            if not (lo <= o["start"] and o["end"] <= hi):
                raise SystemExit(f"{cfg.name}: observer {o['name']} window [{o['start']}, {o['end']}] s "
                                 f"is not inside what the extended sources reach, [{lo:.3f}, {hi:.3f}] s")
            windows[o["name"]] = (o["start"], o["end"])
    text = edit_case(base_text, edits, drop)
    header = (f"# Written by tools/paper_study.py prepare from examples/paper/mr-certification-approach.toml:\n"
              f"# {cfg.name}{' (smoke test: coarsened)' if args.smoke else ''}; only the lines marked"
              f" paper_study.py differ.\n")
    text = header + text
    case = tomllib.loads(text)  # the result must still be a valid case of the same helicopter
    main = case["rotor"][0]
    assert (main["chordwise_panels"], main["spanwise_panels"]) == (run.chordwise, run.spanwise)
    assert case["time"]["azimuth_step"] == run.dpsi
    assert case["wake"]["far_wake"] == ("rings" if run.cvc is None else "contours")
    assert run.cvc is None or case["wake"]["contour_increment"] == run.cvc
    steps = round((end - start) / step)
    return text, {"run": run.as_dict(), "steps": steps, "time_step_s": step,
                  "observer_windows_s": windows, "smoke": bool(args.smoke),
                  "extension": not args.no_extension}


def cmd_prepare(args):
    base_text = open(args.example).read()
    base = tomllib.loads(base_text)
    configs = selected_configs(args)
    os.makedirs(args.out, exist_ok=True)
    study = {"example": os.path.relpath(args.example, ROOT), "configs": {}}
    old = os.path.join(args.out, "study.json")
    if os.path.exists(old):  # prepare may be run again for more configurations
        study["configs"] = json.load(open(old)).get("configs", {})
    for cfg in configs:
        text, info = case_text(cfg, base_text, base, args)
        folder = os.path.join(args.out, cfg.name)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "case.toml"), "w") as f:
            f.write(text)
        info.update(cfg.as_dict())
        info["estimate_s"] = round(estimate(smoke_of(cfg) if args.smoke else cfg,
                                            2.0 if args.smoke and not args.revolutions_given
                                            else cfg.revolutions)["total"], 1)
        study["configs"][cfg.name] = info
        print(f"{folder}/case.toml: {info['steps']} steps, estimated {info['estimate_s']:.0f} s on the GPU")
    with open(old, "w") as f:
        json.dump(study, f, indent=1)
    with open(os.path.join(args.out, "order.txt"), "w") as f:
        for name, info in sorted(study["configs"].items(), key=lambda kv: kv[1]["estimate_s"]):
            f.write(f"{info['estimate_s']:.0f} {name}\n")
    print(f"{os.path.join(args.out, 'order.txt')}: {len(study['configs'])} cases, cheapest first")


# ----------------------------------------------------------------------------
# estimate: a wall-time model calibrated on the one GPU measurement
#
# The first 1.5 s of examples/paper/mr-descent.toml (8 x 25, 2.8125 deg, CVC 3,
# 3 revolutions of cut-off; impulsive start, so the wake grows over the first
# 384 of its 913 steps) took 29.7 s on an H200 (docs/performance.md,
# docs/benchmarks/mr_descent_1.5s_cuda_h200_summary.json). Each stage's total
# is spread over the steps with the model below and scaled to the other
# configurations step by step.

REF = {"c": 8, "s": 25, "dpsi": 2.8125, "cvc": 3.0, "steps": 913}
REF_STAGES = {"linear_solve": 9.9468, "segment_assembly": 5.9158, "wake_velocity": 5.8784,
              "loads": 4.6441, "influence_matrix": 1.8782, "wake_right_hand_side": 0.8442,
              "other": 0.2149 + 0.1808}
REF_FACTORISATIONS, REF_LU_S = 37, 0.025  # one LU of n = 1000 on the host: about 25 ms (below)
# Active segments of a contour row relative to a ring row (same lattice). From
# the 3 x 10 hover study (docs/validation.md 9.R6: 7686 segments all rings;
# 5262 at 3 %, 6152 at 1 %, 4246 at 10 %, 4/5 of the wake contours) and the
# paper's "the free-wake calculation time of the baseline and CVC=1.0 was
# almost the same": assumed, they depend on the loading and the lattice.
CONTOUR_FRACTION = {1.0: 0.85, 3.0: 0.6, 5.0: 0.45}
OVERHEAD_S = 10.0  # per case: start-up, trim, acoustics (37 s of sources), CSV, metrics, plots (assumed)


def contour_fraction(cvc):
    if cvc is None:
        return 1.0
    keys = sorted(CONTOUR_FRACTION)
    if cvc <= keys[0]:
        return CONTOUR_FRACTION[keys[0]]
    for a, b in zip(keys, keys[1:]):
        if cvc <= b:
            return CONTOUR_FRACTION[a] + (cvc - a) / (b - a) * (CONTOUR_FRACTION[b] - CONTOUR_FRACTION[a])
    return CONTOUR_FRACTION[keys[-1]]


def step_quantities(c, s, dpsi, cvc, steps, blades=5, cutoff=3.0, transition=0.25):
    """per step: unknowns N, wake nodes, ring edges, active wake segments, bound segments"""
    per_rev = 360.0 / dpsi
    rows_max, rows_ring = cutoff * per_rev, transition * per_rev
    f = contour_fraction(cvc)
    n = blades * c * s
    bound = blades * (c * (s + 1) + s * (c + 1))
    q = []
    for k in range(1, steps + 1):
        rows = min(k, rows_max)
        active = min(rows, rows_ring) + f * max(0.0, rows - rows_ring)
        q.append({"N": n, "nodes": blades * (s + 1) * (rows + 1), "edges": blades * (2 * s + 1) * rows,
                  "segments": blades * (2 * s + 1) * active, "bound": bound})
    return q


def stage_laws(q):
    """each stage's cost per step, up to a constant"""
    N = q["N"]
    w = q["segments"] + q["bound"]
    return {
        "linear_solve_refine": N ** 2,  # about 11 products with A and solves with L U a step
        "linear_solve_lu": N ** 3,  # the refactorisations, 4 % of the steps
        "segment_assembly": q["edges"] + q["bound"],  # host lists of all lattice edges
        "wake_velocity": q["nodes"] * w,  # GPU Biot-Savart, nodes x segments
        "loads_host": N,  # half of it: forces per panel (assumed split)
        "loads_gpu": 2 * N * w,  # half: Biot-Savart at the bound midpoints
        "influence_matrix": N ** 2,
        "wake_right_hand_side": N * w,
        "other": q["nodes"] + N,
    }


def calibration():
    qs = step_quantities(REF["c"], REF["s"], REF["dpsi"], REF["cvc"], REF["steps"])
    sums = {}
    for q in qs:
        for k, v in stage_laws(q).items():
            sums[k] = sums.get(k, 0.0) + v
    lu_total = REF_FACTORISATIONS * REF_LU_S
    measured = {"linear_solve_refine": REF_STAGES["linear_solve"] - lu_total,
                "linear_solve_lu": lu_total,
                "segment_assembly": REF_STAGES["segment_assembly"],
                "wake_velocity": REF_STAGES["wake_velocity"],
                "loads_host": 0.5 * REF_STAGES["loads"], "loads_gpu": 0.5 * REF_STAGES["loads"],
                "influence_matrix": REF_STAGES["influence_matrix"],
                "wake_right_hand_side": REF_STAGES["wake_right_hand_side"],
                "other": REF_STAGES["other"]}
    lu_rate = REF_FACTORISATIONS / REF["steps"]
    k = {name: measured[name] / sums[name] for name in measured}
    k["linear_solve_lu"] = REF_LU_S / (1000.0 ** 3) * lu_rate  # per step, amortised
    return k


def estimate(cfg, revolutions=None):
    revolutions = cfg.revolutions if revolutions is None else revolutions
    steps = round(revolutions * 360.0 / cfg.dpsi)
    k = calibration()
    stages = {}
    for q in step_quantities(cfg.chordwise, cfg.spanwise, cfg.dpsi, cfg.cvc, steps):
        for name, v in stage_laws(q).items():
            stages[name] = stages.get(name, 0.0) + k[name] * v
    aero = sum(stages.values())
    # High estimate: at n = 1000 the matrix and its factors (16 MB) may sit in
    # the host's cache; from n = 2400 (92 MB a correction) every refinement
    # sweep streams them from memory, single-threaded (Eigen's products with a
    # vector and its triangular solves): assumed 1.7 x slower per n^2, and the
    # factorisations 1.5 x.
    big = 5 * cfg.chordwise * cfg.spanwise > 1500
    high = aero + (0.7 * stages["linear_solve_refine"] + 0.5 * stages["linear_solve_lu"] if big else 0.0)
    return {"steps": steps, "stages": stages, "aero": aero, "total": aero + OVERHEAD_S,
            "high": high + OVERHEAD_S}


def cmd_estimate(args):
    configs = selected_configs(args)
    ref = estimate(Config(8, 25, 3.0, 2.8125, 1.0), 913 / 128)  # the calibration case itself
    print(f"check: the calibration case (913 steps) gives {ref['aero']:.1f} s (measured 29.7 s)\n")
    print("| configuration | N | steps | solve s | wake BS s | assembly s | loads s | other s | aero s "
          "| + overhead s | high s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for cfg in configs:
        e = estimate(cfg)
        st = e["stages"]
        solve = st["linear_solve_refine"] + st["linear_solve_lu"]
        loads = st["loads_host"] + st["loads_gpu"]
        other = e["aero"] - solve - st["wake_velocity"] - st["segment_assembly"] - loads
        rows.append((e["total"], cfg, e["high"]))
        print(f"| {cfg.name} | {5 * cfg.chordwise * cfg.spanwise} | {e['steps']} | {solve:.0f} | "
              f"{st['wake_velocity']:.0f} | {st['segment_assembly']:.0f} | {loads:.0f} | {other:.0f} | "
              f"{e['aero']:.0f} | {e['total']:.0f} | {e['high']:.0f} |")
    base = [t for t, c, _ in rows if c.name.startswith(BASELINE)]
    quick = [t for t, c, _ in rows if c.name.startswith("s52-8x25-cvc3-dpsi2.8125")]
    if base and quick:
        print(f"\nbaseline / (8x25, CVC 3, 2.8125 deg): {base[0] / quick[0]:.1f} x (paper: close to 10 x)")
    batches = {"batch 1 (dpsi > 1.8)": [r for r in rows if r[1].dpsi > 1.8],
               "batch 2 (dpsi 1.8, not the baseline)": [r for r in rows if r[1].dpsi <= 1.8 and not (
                   r[1].mesh == "30x30" and r[1].cvc is None)],
               "batch 3 (the all-ring 30 x 30 baseline)": [r for r in rows if r[1].mesh == "30x30" and r[1].cvc is None]}
    print()
    for title, members in batches.items():
        if members:
            print(f"{title}: {sum(r[0] for r in members):.0f} s (high {sum(r[2] for r in members):.0f} s): "
                  + ", ".join(f"{r[1].name} {r[0]:.0f}" for r in sorted(members, key=lambda r: r[0])))


# ----------------------------------------------------------------------------
# report


def read_csv(path):
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            if header is None:
                header = [h.strip() for h in line.rstrip("\n").split(",")]
                continue
            rows.append([float(x) for x in line.split(",")])
    import numpy as np
    return header, np.array(rows).reshape(-1, len(header))


def load_results(out):
    study_path = os.path.join(out, "study.json")
    names = sorted(json.load(open(study_path))["configs"]) if os.path.exists(study_path) else \
        sorted(n for n in os.listdir(out) if NAME_RE.match(n))
    results = {}
    for name in names:
        run = os.path.join(out, name, "out")
        summary_path = os.path.join(run, "summary.json")
        if not os.path.exists(summary_path):
            continue
        summary = json.load(open(summary_path))
        r = {"cfg": parse_name(name), "summary": summary, "mics": {}}
        wall = os.path.join(out, name, "wall_time.txt")
        r["total_wall_s"] = float(open(wall).read().split()[0]) if os.path.exists(wall) else None
        for mic in MICS:
            mdir = os.path.join(run, "metrics", mic)
            if not os.path.exists(os.path.join(mdir, "metrics.csv")):
                continue
            header, data = read_csv(os.path.join(mdir, "metrics.csv"))
            col = {h.split(" ")[1] if " " in h else h: i for i, h in enumerate(header)}
            m = {"time": data[:, 0], "OASPL": data[:, col["OASPL"]], "OASPL_A": data[:, col["OASPL_A"]],
                 "metrics": json.load(open(os.path.join(mdir, "summary.json")))["observers"][mic]}
            clip = os.path.join(run, f"pclip_{mic}.csv")
            full = os.path.join(run, f"observer_{mic}.csv")
            m["pressure_file"] = clip if os.path.exists(clip) else (full if os.path.exists(full) else None)
            r["mics"][mic] = m
        results[name] = r
    return results


def pressure(m):
    header, data = read_csv(m["pressure_file"])
    total = [i for i, h in enumerate(header) if h.startswith("total")][0]
    return data[:, 0], data[:, total]


def path_difference(r, b, mic):
    """rms and max |dLA| over the baseline's 10 dB-down interval, and the share
    of all common records within 5 dBA"""
    import numpy as np
    m, mb = r["mics"][mic], b["mics"][mic]
    tb = {round(t, 6): i for i, t in enumerate(mb["time"])}
    pairs = [(i, tb[round(t, 6)]) for i, t in enumerate(m["time"]) if round(t, 6) in tb]
    if not pairs:
        return None
    i, j = np.array(pairs).T
    d = m["OASPL_A"][i] - mb["OASPL_A"][j]
    t = mb["time"][j]
    lo, hi = mb["metrics"].get("SEL_from_s"), mb["metrics"].get("SEL_to_s")
    inside = (t >= lo - 1e-9) & (t <= hi + 1e-9) if lo is not None else np.ones_like(t, bool)
    di = d[inside] if inside.any() else d
    return {"rms": float(np.sqrt(np.mean(di ** 2))), "max": float(np.max(np.abs(di))),
            "within5": float(np.mean(np.abs(d) <= 5.0))}


def aero_wall(r):
    stages = r["summary"]["run"].get("stage_wall_time_s")
    return sum(stages.values()) if stages else r["summary"]["run"]["wall_time_s"]


def describe(cfg):
    return f"{cfg.mesh}, {'rings' if cfg.cvc is None else 'CVC ' + fmt(cfg.cvc)}, {fmt(cfg.dpsi)}°"


def cmd_report(args):
    results = load_results(args.out)
    if not results:
        raise SystemExit(f"no finished runs under {args.out}")
    base = results.get(args.baseline)
    order = sorted(results, key=lambda n: (results[n]["cfg"].dpsi, results[n]["cfg"].cvc is not None,
                                           -results[n]["cfg"].chordwise * results[n]["cfg"].spanwise,
                                           results[n]["cfg"].cvc or 0.0))
    bw = aero_wall(base) if base else None
    print(f"Runs under {args.out}; baseline {args.baseline}{'' if base else ' (not run: no differences)'}.\n")
    print("aero: the solver's stages (summary.json run.stage_wall_time_s, summed); run: run.wall_time_s "
          "(aerodynamics, acoustics, metrics, files); whole: the device script's clock, start-up included. "
          "Periodicity: acoustics.extension.load_periodicity_mismatch, the largest change of a strip's load "
          "over the repeated revolution (a few per cent or more: the loads had not settled).\n")
    print("| configuration | mesh, far wake, dpsi | steps | aero s | ms/step | run s | whole s "
          "| aero speed-up vs baseline | periodicity | back-end |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in order:
        r = results[n]
        run = r["summary"]["run"]
        aero = aero_wall(r)
        tw = f"{r['total_wall_s']:.1f}" if r["total_wall_s"] else "–"
        sp = f"{bw / aero:.1f}" if bw else "–"
        ext = r["summary"].get("acoustics", {}).get("extension")
        mismatch = f"{100 * ext['load_periodicity_mismatch']:.1f} %" if ext else "–"
        backend = run["backend"].split(" (")[0] + (" " + run["backend"].split("device 0: ")[1].split(",")[0]
                                                   if "device 0: " in run["backend"] else "")
        print(f"| {n} | {describe(r['cfg'])} | {run['steps']} | {aero:.1f} | "
              f"{1000 * aero / run['steps']:.1f} | {run['wall_time_s']:.1f} | {tw} | {sp} | {mismatch} | {backend} |")
    print("\nPer microphone: LAmax is the highest 0.5 s record of OASPL-dBA; dLA is the configuration's "
          "OASPL-dBA record minus the baseline's, rms and max |dLA| over the baseline's 10 dB-down "
          "interval, and the share of all records within 5 dBA.\n")
    print("| configuration | microphone | max OASPL-dBA | max OASPL dB | EPNL EPNdB | rms dLA | max \\|dLA\\| | within 5 dBA |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in order:
        r = results[n]
        for mic in MICS:
            if mic not in r["mics"]:
                continue
            mm = r["mics"][mic]["metrics"]
            epnl = mm.get("EPNL_EPNdB")
            d = path_difference(r, base, mic) if base and n != args.baseline and mic in base["mics"] else None
            dd = (f"{d['rms']:.1f} | {d['max']:.1f} | {100 * d['within5']:.0f} %" if d else "– | – | –")
            print(f"| {n} | {mic} | {mm['LAmax_dBA']:.1f} | {mm['OASPL_max_dB']:.1f} | "
                  f"{'–' if epnl is None else f'{epnl:.1f}'} | {dd} |")
    if args.figures:
        figures(results, base, args)


STYLE_CVC = {None: "black", 1.0: "tab:red", 3.0: "tab:blue", 5.0: "tab:green"}
STYLE_MESH = {"16x30": "-", "8x25": "--", "30x30": "-"}
DPSI_COLOURS = ["black", "tab:orange", "tab:purple", "tab:brown", "tab:cyan", "tab:olive"]


def style(r, baseline_name):
    cfg = r["cfg"]
    if cfg.name == baseline_name:
        return {"color": "black", "linestyle": "-", "linewidth": 1.6}
    return {"color": STYLE_CVC.get(cfg.cvc, "tab:gray"), "linestyle": STYLE_MESH.get(cfg.mesh, ":"),
            "linewidth": 1.0}


def figures(results, base, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    os.makedirs(args.figures, exist_ok=True)
    written = []
    dpsis = sorted({r["cfg"].dpsi for r in results.values()})

    def save(fig, name):
        path = os.path.join(args.figures, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    # OASPL-dBA (and dB) along the path: rows = dpsi, columns = microphones
    for key, unit, fname in (("OASPL_A", "OASPL-dBA [dBA]", "paper-s52-oaspl-dba.png"),
                             ("OASPL", "OASPL [dB]", "paper-s52-oaspl-db.png")):
        fig, axes = plt.subplots(len(dpsis), 3, figsize=(13, 3.2 * len(dpsis) + 0.6), sharex=True,
                                 squeeze=False)
        for row, dpsi in enumerate(dpsis):
            for col, mic in enumerate(MICS):
                ax = axes[row][col]
                for n, r in results.items():
                    if mic not in r["mics"] or (r["cfg"].dpsi != dpsi and r is not base):
                        continue
                    m = r["mics"][mic]
                    ax.plot(m["time"], m[key], label=describe(r["cfg"]), **style(r, args.baseline))
                ax.set_title(f"{mic}, dpsi {fmt(dpsi)}°", fontsize=9)
                ax.grid(alpha=0.3)
                if col == 0:
                    ax.set_ylabel(unit)
                if row == len(dpsis) - 1:
                    ax.set_xlabel("reception time [s] (overhead the centre microphone at 0)")
                ax.legend(fontsize=6)
        fig.suptitle(f"Paper §5.2: {unit.split(' [')[0]} along the approach; baseline black; CVC 1 red, 3 blue, "
                     "5 green; 16x30 solid, 8x25 dashed", fontsize=10)
        fig.tight_layout()
        save(fig, fname)

    # Fig. 16: OASPL-dBA for different dpsi, one mesh and CVC (8x25, CVC 3 if run)
    mesh, cvc = args.fig16_mesh, float(args.fig16_cvc)
    family = sorted([r for r in results.values() if r["cfg"].mesh == mesh and r["cfg"].cvc == cvc],
                    key=lambda r: r["cfg"].dpsi)
    if family:
        fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
        for col, mic in enumerate(MICS):
            ax = axes[col]
            if base and mic in base["mics"]:
                ax.plot(base["mics"][mic]["time"], base["mics"][mic]["OASPL_A"], color="black", lw=1.6,
                        label=f"baseline ({describe(base['cfg'])})")
            for i, r in enumerate(family):
                if mic in r["mics"]:
                    ax.plot(r["mics"][mic]["time"], r["mics"][mic]["OASPL_A"], lw=1.1,
                            color=DPSI_COLOURS[(i + 1) % len(DPSI_COLOURS)], label=f"dpsi {fmt(r['cfg'].dpsi)}°")
            ax.set_title(mic, fontsize=9)
            ax.set_xlabel("reception time [s]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0].set_ylabel("OASPL-dBA [dBA]")
        fig.suptitle(f"Paper Fig. 16: OASPL-dBA along the path for different dpsi, {mesh} mesh, CVC {fmt(cvc)}",
                     fontsize=10)
        fig.tight_layout()
        save(fig, "paper-s52-fig16-dpsi.png")

    # p'(t) around the peak (Figs 10-15): one figure per dpsi, microphones in rows
    width = args.pressure_window
    signals = {}
    for n, r in results.items():
        for mic, m in r["mics"].items():
            if m["pressure_file"]:
                signals[(n, mic)] = pressure(m)
    for dpsi in dpsis:
        members = [r for r in results.values() if r["cfg"].dpsi == dpsi or r is base]
        if not any((r["cfg"].name, mic) in signals for r in members for mic in MICS):
            continue
        fig, axes = plt.subplots(3, 1, figsize=(10, 9))
        for row, mic in enumerate(MICS):
            ax = axes[row]
            ref = base if base and (base["cfg"].name, mic) in signals else next(
                (r for r in members if (r["cfg"].name, mic) in signals), None)
            if ref is None:
                continue
            t, p = signals[(ref["cfg"].name, mic)]
            centre = t[int(np.argmax(np.abs(p)))]
            lo, hi = centre - 0.5 * width, centre + 0.5 * width
            # slide the window into the span every configuration's clip covers
            have = [signals[(r["cfg"].name, mic)][0] for r in members if (r["cfg"].name, mic) in signals]
            first, last = max(x[0] for x in have), min(x[-1] for x in have)
            if last - first >= width:
                shift = max(0.0, first - lo) - max(0.0, hi - last)
                lo, hi = lo + shift, hi + shift
            for r in members:
                if (r["cfg"].name, mic) not in signals:
                    continue
                t, p = signals[(r["cfg"].name, mic)]
                sel = (t >= lo) & (t <= hi)
                if sel.sum() < 2:
                    continue
                ax.plot(t[sel], p[sel], label=describe(r["cfg"]), **style(r, args.baseline))
            ax.set_title(f"{mic}: p'(t) around the peak of {'the baseline' if ref is base else ref['cfg'].name}",
                         fontsize=9)
            ax.set_ylabel("p' [Pa]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=6, ncol=2)
        axes[-1].set_xlabel("reception time [s]")
        fig.suptitle(f"Paper Figs 10-15: sound pressure, dpsi {fmt(dpsi)}°; baseline black; CVC 1 red, 3 blue, "
                     "5 green; 16x30 solid, 8x25 dashed", fontsize=10)
        fig.tight_layout()
        save(fig, f"paper-s52-pressure-dpsi{fmt(dpsi)}.png")
    print("\nFigures: " + ", ".join(written))


# ----------------------------------------------------------------------------


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    for name in ("prepare", "estimate"):
        s = sub.add_parser(name)
        if name == "prepare":
            s.add_argument("--out", required=True)
            s.add_argument("--example", default=EXAMPLE)
            s.add_argument("--smoke", action="store_true", help="coarsen every case (local tests)")
            s.add_argument("--no-extension", action="store_true",
                           help="without [acoustics] extension_*: short observer windows")
        s.add_argument("--meshes", nargs="+", default=["16x30", "8x25"])
        s.add_argument("--cvc", nargs="+", default=["1", "3", "5"], help="contour increments, or rings")
        s.add_argument("--dpsi", nargs="+", type=float, default=[1.8, 2.8125, 5.0])
        s.add_argument("--no-baseline", action="store_true")
        s.add_argument("--configs", nargs="+", help="explicit names instead of the grid")
        s.add_argument("--revolutions", type=float, default=None,
                       help="revolutions of aerodynamics (default 4; --smoke: 2)")
    r = sub.add_parser("report")
    r.add_argument("--out", required=True)
    r.add_argument("--figures", default=None, help="folder for the PNGs (e.g. docs/figures)")
    r.add_argument("--baseline", default=BASELINE)
    r.add_argument("--fig16-mesh", default="8x25")
    r.add_argument("--fig16-cvc", default="3")
    r.add_argument("--pressure-window", type=float, default=0.2, help="s of p'(t) shown around the peak")
    args = p.parse_args()
    if args.command in ("prepare", "estimate"):
        args.revolutions_given = args.revolutions is not None
        if args.revolutions is None:
            args.revolutions = 4.0
        args.cvc = [None if c == "rings" else float(c) for c in args.cvc]
    {"prepare": cmd_prepare, "estimate": cmd_estimate, "report": cmd_report}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
