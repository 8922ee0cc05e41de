#!/usr/bin/env python3
"""How much of the steel's hoop stress the SPH momentum equation turns into the ring's radial
force (docs/sph.md, "The hoop force").

    /usr/bin/python3 compare/hoop_force.py RUN [--times 15 30 60] [--epsilon 0.3]

For a ring whose faces are free (or loaded), integrating div sigma . e_r by parts gives the
radial force of its stresses, sum_a f_a . e_r = -int sigma_tt / r dV (grad e_r = e_t (x) e_t / r;
the traction terms cancel against the loads). This prints, per snapshot of RUN nearest each
time, that force from the particles' own sigma_tt and the share of it the steel-steel pair
sums of the momentum equation carry:

- Eq. 1: m_a m_b (S_a + S_b) grad W, S = sigma / rho^2;
- Eq. 1 with the artificial stress (Gray et al. 2001, epsilon --epsilon, n = 4, R = -epsilon
  sigma' / rho^2 of the positive principal stresses, f = W(r) / W(dx));
- the momentum correction (`momentum correction = true`): m_a m_b (S_a L_a^T + S_b L_b^T) grad W
  with L = M_s^-1, M_s the moment over every neighbour blended to I between det 0.6 and 0.9
  (`momentum_correction` in sph/surface_correction.hpp: its eigenvalues raised to --floor,
  default 0.75, the rings' 0.6; the identity where det < 0.05), with and without the artificial
  stress (then R L^T as well).

RUN is an SPH ring run (snapshots/, summary.json). Intact steel particles (D < 0.999), every
particle in the moment; cubic spline, h = 1.2 (m / rho)^(1/3) per particle (the rings'
smoothing length factor and variable h; the steel's --steel-smoothing-factor), h_ab the mean; m per material from the snapshot's
`mass` if written, else the ring mass over its particles for the steel and a charge particle
of the steel's initial volume at 1740 kg/m^3 (they enter only the moment, ~ I at the bore). Pair sums take a few
seconds at 1.5 mm and ~1 min at 0.879 mm.
"""
import argparse
import glob
import json
from pathlib import Path

import h5py
import numpy as np
from scipy.spatial import cKDTree

STEEL = 0


def kernel(q):
    """Cubic spline shape W(q) h^3 pi and its derivative dW/dq h^3 pi."""
    w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
    dw = np.where(q < 1, -3 * q + 2.25 * q * q, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
    return w, dw


def load(path, run):
    with h5py.File(path, "r") as s:
        material = s["material"][...]
        keep = s["active"][...] != 0 if "active" in s else np.ones(len(material), bool)
        steel = (material == STEEL) & (s["damage"][...] < 0.999)
        if "mass" in s:
            mass = s["mass"][...]
        else:
            ring_mass = json.loads((Path(run) / "summary.json").read_text())["ring_mass_kg"]
            mass = np.full(len(material), ring_mass / np.count_nonzero(material == STEEL))
            if np.any(material != STEEL):  # the charge's particles have the steel's volume
                volume0 = mass[material == STEEL][0] / 7800.0  # rho0, REFERENCE.md
                mass[material != STEEL] = volume0 * 1740.0  # Composition B, the study
        return dict(time=float(s.attrs["time"]) * 1e6, x=s["position"][...][keep],
                    rho=s["density"][...][keep], sigma=s["stress"][...][keep].reshape(-1, 3, 3),
                    steel=steel[keep], mass=mass[keep])


def balance(d, epsilon, steel_factor, floor):
    x, rho, sigma, m = d["x"], d["rho"], d["sigma"], d["mass"]
    volume = m / rho
    h = np.where(d["steel"], steel_factor, 1.2) * np.cbrt(volume)
    dx = np.median(np.cbrt(volume[d["steel"]]))
    tree = cKDTree(x)
    pairs = tree.query_pairs(2 * h.max(), output_type="ndarray")
    a, b = np.concatenate([pairs[:, 0], pairs[:, 1]]), np.concatenate([pairs[:, 1], pairs[:, 0]])
    keep = d["steel"][a]
    a, b = a[keep], b[keep]
    x_ab = x[a] - x[b]
    r = np.linalg.norm(x_ab, axis=1)
    h_ab = 0.5 * (h[a] + h[b])
    inside = r < 2 * h_ab
    a, b, x_ab, r, h_ab = a[inside], b[inside], x_ab[inside], r[inside], h_ab[inside]
    w, dw = kernel(r / h_ab)
    grad = (dw / (np.pi * h_ab**4) / r)[:, None] * x_ab  # grad_a W_ab
    n = len(x)
    moment = np.zeros((n, 3, 3))  # over every neighbour: M_all
    np.add.at(moment, a, volume[b][:, None, None] * np.einsum("pi,pj->pij", -x_ab, grad))
    det = np.linalg.det(moment)
    blend = np.clip((0.9 - det) / 0.3, 0, 1)[:, None, None]
    surface = (1 - blend) * np.eye(3) + blend * moment
    correction = np.tile(np.eye(3), (n, 1, 1))
    ok = d["steel"] & (np.linalg.det(surface) > 0.05) & (np.linalg.det(surface) < 5.0)
    values, vectors = np.linalg.eigh(0.5 * (surface[ok] + np.transpose(surface[ok], (0, 2, 1))))
    values = np.maximum(values, floor)
    correction[ok] = np.einsum("nik,nk,njk->nij", vectors, 1.0 / values, vectors)
    same = d["steel"][b]  # steel-steel pairs carry the hoop force
    a, b, grad, r, h_ab, w = a[same], b[same], grad[same], r[same], h_ab[same], w[same]
    S = sigma / rho[:, None, None] ** 2
    values, vectors = np.linalg.eigh(sigma)
    R = np.einsum("nik,nk,njk->nij", vectors,
                  np.where(values > 0, -epsilon * values / rho[:, None] ** 2, 0.0), vectors)
    f4 = (w / kernel(dx / h_ab)[0]) ** 4

    def radial(Sa, Sb, weight=1.0):
        force = np.zeros((n, 3))
        pair = np.einsum("pij,pj->pi", Sa, grad) + np.einsum("pij,pj->pi", Sb, grad)
        np.add.at(force, a, (m[b] * weight)[:, None] * pair)
        e_r = np.c_[x[:, 0], x[:, 1], np.zeros(n)] / np.hypot(x[:, 0], x[:, 1])[:, None]
        return np.sum(m * np.einsum("ni,ni->n", force, e_r))

    C = np.einsum("nij,nkj->nik", S, correction)  # S L^T
    RC = np.einsum("nij,nkj->nik", R, correction)  # R L^T
    plain, corrected = radial(S[a], S[b]), radial(C[a], C[b])
    artificial, corrected_artificial = radial(R[a], R[b], f4), radial(RC[a], RC[b], f4)
    r_xy = np.hypot(x[:, 0], x[:, 1])
    e_t = np.c_[-x[:, 1], x[:, 0], np.zeros(n)] / r_xy[:, None]
    hoop = np.einsum("ni,nij,nj->n", e_t, sigma, e_t)
    exact = -np.sum((volume * hoop / r_xy)[d["steel"]])
    return exact, plain, plain + artificial, corrected, corrected + corrected_artificial


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("--times", type=float, nargs="+", default=[15, 30, 60], help="us")
    p.add_argument("--epsilon", type=float, default=0.3, help="the case's artificial stress")
    p.add_argument("--steel-smoothing-factor", type=float, default=1.2,
                   help="h / (m / rho)^(1/3) of the steel (steel/sph/smoothing length factor; "
                        "the rings' 1.5)")
    p.add_argument("--floor", type=float, default=0.75,
                   help="the least eigenvalue of the corrected moment (`momentum correction "
                        "floor`; the rings' 0.6)")
    args = p.parse_args()
    files = sorted(glob.glob(str(Path(args.run) / "snapshots" / "snapshot_*.h5")))
    if not files:
        raise SystemExit(f"hoop_force.py: no snapshots in {args.run}/snapshots")
    stamps = {f: float(h5py.File(f, "r").attrs["time"]) * 1e6 for f in files}
    print(f"{args.run}: the radial force of the steel's hoop stress, -int sigma_tt / r dV, and "
          "the share the steel-steel pair sums carry")
    print("| t [us] | -int sigma_tt / r dV [kN] | Eq. 1 | Eq. 1 + artificial stress | "
          "momentum correction | momentum correction + artificial stress |")
    print("|---:|---:|---:|---:|---:|---:|")
    for t in args.times:
        d = load(min(stamps, key=lambda f: abs(stamps[f] - t)), args.run)
        exact, *shares = balance(d, args.epsilon, args.steel_smoothing_factor, args.floor)
        print(f"| {d['time']:.1f} | {exact / 1e3:.1f} | "
              + " | ".join(f"{s / exact:.3f}" for s in shares) + " |")


if __name__ == "__main__":
    main()
