#!/usr/bin/env python3
"""Projected strong and weak scaling of the distributed SPH solver (docs/sph.md, "Distributed
runs": Scaling model). A model, not a measurement: the inputs below were measured on this
2-core machine (2026-12-24, docs/sph.md gives the commands); the network is an assumption.

    /usr/bin/python3 scripts/scaling_model.py [--ranks 16 64 1024] [--markdown]

Per step and rank, with n particles per rank (one core each):
    compute   T_c = n / r                                   r particle-steps/s per core
    halo      G = f n^(2/3) copies of other ranks' particles (an RCB box's faces x the halo
              width 2 h_max + skin in particle layers)
    exchange  T_x = G b (s / B + (1 - s) / S + 1 / P) + 2 k alpha
              b bytes per copy and step; a share s = c^(-1/3) of the copies crosses to another
              node (c cores a node, cubic boxes), at B = the node's link / c per rank, the rest
              through shared memory at S; P the packing rate; k neighbour ranks, two refreshes
              a step
    global    T_g = 3 x 2 alpha log2(R)                     three allreduces a step (the
              rebuild decision, dt with its particle, the stop signal)
    step      T = lambda T_c + T_x + T_g                    lambda: load imbalance, <= 1.1
The efficiency is T_c(N) / (R T(N / R)) for a strong-scaling problem of N particles and
T_c(n) / T(n) for weak scaling at n per rank.
"""
import argparse
import math

# Measured here (docs/sph.md, "Scaling model" gives the runs):
RATE = 0.50e6           # particle-steps/s on one core: the 1:1 ring, 1 rank x 1 thread, to 30 us
BYTES_PER_COPY = 380    # exchange bytes per copy per step: 289 B refreshed twice a step
                        # (kinematics 49, state 240 without bonds) + a 327 B record at each
                        # rebuild (every 3.5-5 steps); measured 401 B on the 10:1 ring, 4 ranks,
                        # to 2 us (503 B with the 828 B full records before 2026-12-24; 449 B
                        # then on 2 ranks: the model scales 480 by 401 / 503)
PACKING = 5.8e9         # bytes/s packed and unpacked (exchange time outside MPI / bytes)
HALO_FACTOR = 21.0      # G / n^(2/3): 6 faces x 3.45 layers (2 h_max + skin at the start;
                        # 5.5 layers once the products have doubled their h: factor 33)
IMBALANCE = 1.05        # repartitioned above 1.1; measured 1.03-1.04 at the end of 2-rank runs

# Assumed network (a typical InfiniBand HDR cluster, 32 cores a node, one rank a core):
LATENCY = 1.5e-6        # alpha, s per message
CORES_PER_NODE = 32
BANDWIDTH = 12.5e9 / CORES_PER_NODE  # B, bytes/s per rank when every core sends at once
SHARED_MEMORY = 5e9     # S, bytes/s per rank between ranks of one node
NEIGHBOUR_RANKS = 12    # k, ranks whose regions touch an RCB box (6 faces, some edges)


def step_time(n, ranks, halo_factor=HALO_FACTOR):
    """Seconds per step of one rank holding n particles, and its parts."""
    compute = n / RATE
    copies = halo_factor * n ** (2.0 / 3.0) if ranks > 1 else 0.0
    off_node = CORES_PER_NODE ** (-1.0 / 3.0) if ranks > CORES_PER_NODE else 0.0
    exchange = copies * BYTES_PER_COPY * (off_node / BANDWIDTH + (1 - off_node) / SHARED_MEMORY
                                          + 1 / PACKING)
    if ranks > 1:
        exchange += 2 * NEIGHBOUR_RANKS * LATENCY
    reductions = 3 * 2 * LATENCY * math.log2(ranks) if ranks > 1 else 0.0
    return IMBALANCE * compute + exchange + reductions, compute, copies, exchange, reductions


def rows(ranks_list):
    out = []
    for label, total in (("strong: 10:1 ring, dx 0.879 mm", 481e3),
                         ("strong: 10:1 ring, dx 0.5 mm", 2.6e6)):
        for ranks in ranks_list:
            n = total / ranks
            t, compute, copies, exchange, reductions = step_time(n, ranks)
            serial = total / RATE
            out.append((label, ranks, n, copies / n, t, serial / (ranks * t),
                        exchange / t, reductions / t))
    for label, n in (("weak: 30,000 per rank", 30e3), ("weak: 5,000 per rank", 5e3)):
        for ranks in ranks_list:
            t, compute, copies, exchange, reductions = step_time(n, ranks)
            out.append((label, ranks, n, copies / n, t, compute / t, exchange / t,
                        reductions / t))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ranks", type=int, nargs="+", default=[16, 64, 1024])
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    header = ("case", "ranks", "particles/rank", "copies/particle", "step [ms]",
              "efficiency", "exchange share", "reduction share")
    print("| " + " | ".join(header) + " |" if args.markdown else "  ".join(header))
    if args.markdown:
        print("|---|" + "---:|" * (len(header) - 1))
    for label, ranks, n, ratio, t, eff, xs, rs in rows(args.ranks):
        cells = (label, f"{ranks}", f"{n:,.0f}", f"{ratio:.2f}", f"{1e3 * t:.3g}",
                 f"{100 * eff:.0f} %", f"{100 * xs:.0f} %", f"{100 * rs:.1f} %")
        print("| " + " | ".join(cells) + " |" if args.markdown else "  ".join(cells))


if __name__ == "__main__":
    main()
