#!/usr/bin/python3
"""Is a tip-vortex geometry force-free before the first blade passage?
Biot-Savart (straight segments, Vatistas n=2 core 0.1c) of a 2-bladed hover wake:
bound lifting lines with the run's Gamma(r), each blade's trailed vorticity outboard
of the peak rolled up into one tip vortex on the given path, the inboard trailed
filaments (and root vortex) as a crude sheet descending at SF*lambda_h before the
first passage and 2*lambda_h after it. Prints w/(Omega R) = dz/dpsi of a steady
rotating wake at the young tip vortex, in units of Landgrebe's k1.
  tools/landgrebe_induced_descent.py PREFIX MODE   (PREFIX: a rotor_study_runner result; CT from its summary)
  MODE: landgrebe | ours | ours-far (Landgrebe before SWITCH_DEG, ours after) | ours-near
  env: SWITCH_DEG (360), ZMAX_REV (wake length, 16), SF (sheet rate, 1)"""
import math, os, sys
import numpy as np
prefix, mode = sys.argv[1], sys.argv[2]
SW = math.radians(float(os.environ.get("SWITCH_DEG", "360")))
ZMAX = float(os.environ.get("ZMAX_REV", "16")); SF = float(os.environ.get("SF", "1"))
NB, C_R = 2, 0.16667; sigma = NB * C_R / math.pi
rho, Om, Rr = 1.225, 1250 * 2 * math.pi / 60, 1.143
CT = float([l.split("=")[1] for l in open(prefix + "_summary.txt") if l.startswith("CT_mean_last_rev")][0])
sec = np.genfromtxt(prefix + "_sections.csv", delimiter=",", names=True)
tip = np.genfromtxt(prefix + "_tip.csv", delimiter=",", names=True)
rs = sec["r_over_R"][:-1]  # the last (tip) strip's load is a lattice spike: left out
G = sec["thrust_per_span_N_per_m"][:-1] / (rho * Om * rs * Rr) / (Om * Rr ** 2)
ipk = int(G.argmax())
nodes_r = np.concatenate([[0.2], 0.5 * (rs[1:] + rs[:-1]), [1.0]])
trailed = np.concatenate([[0.0], G]) - np.concatenate([G, [0.0]])  # directed downstream
k1 = -0.25 * CT / sigma; k2 = -1.41 * math.sqrt(CT / 2); lh = math.sqrt(CT / 2); pb = 2 * math.pi / NB
zeta = np.arange(0, ZMAX * 2 * math.pi, math.radians(5.0))
def lg(z):
    return (0.78 + 0.22 * np.exp(-(0.145 + 27 * CT) * z),
            np.where(z <= pb, k1 * z, k1 * pb + k2 * (z - pb)))
def ours(z):
    a = np.radians(tip["wake_age_deg"]); end = 0.8 * a.max()  # beyond: Landgrebe's slope, r 0.8
    r = np.interp(z, a, tip["centroid_r_over_R"]); zz = np.interp(z, a, tip["centroid_z_over_R"])
    z_end = np.interp(end, a, tip["centroid_z_over_R"])
    return np.where(z > end, 0.8, r), np.where(z > end, z_end + k2 * (z - end), zz)
def path(z):
    if mode == "ours":
        return ours(z)
    (ro, zo), (rl, zl) = ours(z), lg(z)
    if mode == "ours-far":
        return np.where(z < SW, rl, ro), np.where(z < SW, zl, zo)
    if mode == "ours-near":
        shift = ours(np.array([SW]))[1][0] - lg(np.array([SW]))[1][0]
        return np.where(z < SW, ro, rl), np.where(z < SW, zo, zl + shift)
    return rl, zl
A, B, S = [], [], []
def poly(P, g):
    A.append(P[:-1]); B.append(P[1:]); S.append(np.full(len(P) - 1, g))
for b in range(NB):
    psi = b * pb
    for j in range(len(G)):  # bound vortex, +e_r, strength G (lift up for rotation +psi)
        poly(np.array([[nodes_r[j] * math.cos(psi), nodes_r[j] * math.sin(psi), 0.0],
                       [nodes_r[j + 1] * math.cos(psi), nodes_r[j + 1] * math.sin(psi), 0.0]]), G[j])
    ang = psi - zeta
    for k in range(ipk + 1):  # inboard sheet and root vortex
        r = nodes_r[k] * lg(zeta)[0]
        z = np.where(zeta <= pb, -SF * lh * zeta, -SF * lh * pb - 2 * lh * (zeta - pb))
        poly(np.stack([r * np.cos(ang), r * np.sin(ang), z], 1), trailed[k])
    r, z = path(zeta)
    poly(np.stack([r * np.cos(ang), r * np.sin(ang), z], 1), trailed[ipk + 1:].sum())
A, B, S = np.concatenate(A), np.concatenate(B), np.concatenate(S)
rc = 0.1 * C_R
def w(p):
    r1, r2 = p - A, p - B
    c = np.cross(r1, r2); c2 = (c * c).sum(1)
    n1, n2 = np.linalg.norm(r1, axis=1), np.linalg.norm(r2, axis=1)
    h2 = c2 / np.maximum(((B - A) ** 2).sum(1), 1e-30)
    f = S / (4 * math.pi) * (n1 + n2) * (1 - (r1 * r2).sum(1) / np.maximum(n1 * n2, 1e-30)) / np.maximum(c2, 1e-30)
    return (f * h2 / np.sqrt(h2 * h2 + rc ** 4) * c[:, 2]).sum()
ages = np.radians([10, 30, 60, 90, 120, 150, 170])
r, z = lg(ages) if mode in ("landgrebe", "ours-far") else ours(ages)
ratio = [w(np.array([ri * math.cos(-a), ri * math.sin(-a), zi])) / k1 for a, ri, zi in zip(ages, r, z)]
print(f"{os.path.basename(prefix)} {mode} CT {CT:.5f} k1 {k1:.4f}: w/k1 at 10..170 deg "
      + " ".join(f"{x:.2f}" for x in ratio) + f"  mean {np.mean(ratio):.2f}")
