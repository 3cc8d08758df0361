#!/usr/bin/env python3
"""PyTorch reference for `factored-neus bench nn`: the same four workloads, batch sizes and FLOP counts.

Usage: python bench/torch_reference.py [--threads N] [--repeats R] [--json]
Prints the same fields as `factored-neus bench nn --json` (the ceiling is torch's own sgemm and tensor copy).
The hash grid is the usual pure-PyTorch formulation (corner indices by tensor ops, one embedding table with
sparse gradients, SparseAdam for it and Adam for the MLP).
The whole stage-1 training step of the `paper` preset in PyTorch (against `factored-neus bench stage1 --preset
paper`) is bench/torch_neus_step.py.
"""
import argparse
import json
import math
import platform
import statistics
import time

import torch

BATCH = 65536
PAPER_BATCH = 8192
SGEMM_SIZE = 1024
COPY_BYTES = 64 << 20
PRIMES = (1, 2654435761, 805459861)


def median_seconds(repeats, f):
    f()
    times = []
    for _ in range(max(repeats, 1)):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def cpu_name():
    """The CPU model (as `factored-neus bench` names it) with the torch version."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{cpu} [torch {torch.__version__}]"


def rate(points, flops_per_point, seconds):
    return {"points_per_s": points / seconds, "gflops": points * flops_per_point / seconds / 1e9}


def mlp(widths, act):
    layers = []
    for i, (a, b) in enumerate(zip(widths[:-1], widths[1:])):
        layers.append(torch.nn.Linear(a, b))
        if i < len(widths) - 2:
            layers.append(act())
    return torch.nn.Sequential(*layers)


class HashGrid(torch.nn.Module):
    """Instant-NGP grid as `factored-neus` lays it out: dense levels while (N+1)^3 <= 2^T, hashed above."""

    def __init__(self, levels=16, features=2, log2_t=19, base=16, growth=1.447, bound=1.0):
        super().__init__()
        self.features, self.bound = features, bound
        self.res, self.offsets, self.dense = [], [], []
        rows = 0
        for l in range(levels):
            r = int(math.floor(base * growth ** l))
            v = (r + 1) ** 3
            dense = v <= 2 ** log2_t
            self.res.append(r)
            self.dense.append(dense)
            self.offsets.append(rows)
            rows += v if dense else 2 ** log2_t
        self.mask = 2 ** log2_t - 1
        self.table = torch.nn.Embedding(rows, features, sparse=True)
        torch.nn.init.uniform_(self.table.weight, -1e-4, 1e-4)
        corners = torch.tensor([[(c >> d) & 1 for d in range(3)] for c in range(8)], dtype=torch.int64)
        self.register_buffer("corners", corners)

    def forward(self, x):
        u = ((x + self.bound) / (2 * self.bound)).clamp(0, 1)
        outs = []
        for l, r in enumerate(self.res):
            pos = u * r
            i0 = pos.floor().clamp(max=r - 1)
            frac = pos - i0
            v = i0.long()[:, None, :] + self.corners[None]  # n × 8 × 3
            if self.dense[l]:
                idx = v[..., 0] + (r + 1) * (v[..., 1] + (r + 1) * v[..., 2])
            else:
                idx = (v[..., 0] * PRIMES[0]) ^ (v[..., 1] * PRIMES[1]) ^ (v[..., 2] * PRIMES[2])
                idx = idx & self.mask
            w = torch.where(self.corners[None].bool(), frac[:, None, :], 1 - frac[:, None, :]).prod(-1)
            feats = self.table(idx + self.offsets[l])  # n × 8 × F
            outs.append((w[..., None] * feats).sum(1))
        return torch.cat(outs, -1)


class PaperSdf(torch.nn.Module):
    """γ₆ → 8×256 Softplus(100), skip at layer 4 (concat/√2), weight norm → 257 (NeuS)."""

    def __init__(self):
        super().__init__()
        dims = [39] + [256] * 8 + [257]
        self.skip = 4
        self.layers = torch.nn.ModuleList()
        for l in range(9):
            out = dims[l + 1] - 39 if l + 1 == self.skip else dims[l + 1]
            self.layers.append(torch.nn.utils.parametrizations.weight_norm(torch.nn.Linear(dims[l], out)))
        self.act = torch.nn.Softplus(beta=100)

    def forward(self, p):
        enc = [p]
        for k in range(6):
            enc += [torch.sin(p * 2 ** k), torch.cos(p * 2 ** k)]
        x = torch.cat(enc, -1)
        h = x
        for l, lin in enumerate(self.layers):
            if l == self.skip:
                h = torch.cat([h, x], -1) / math.sqrt(2)
            h = lin(h)
            if l < 8:
                h = self.act(h)
        return h


def macs(widths):
    return sum(a * b for a, b in zip(widths[:-1], widths[1:]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    r = args.repeats

    # 1. MLP 32→64→64→16 ReLU forward + backward with input gradient.
    net = mlp([32, 64, 64, 16], torch.nn.ReLU)
    x = torch.rand(BATCH, 32) * 2 - 1
    x.requires_grad_(True)
    dy = torch.rand(BATCH, 16) * 2 - 1

    def mlp_step():
        net.zero_grad(set_to_none=False)
        x.grad = None
        net(x).backward(dy)

    m = macs([32, 64, 64, 16])
    res_mlp = rate(BATCH, 2 * 3 * m, median_seconds(r, mlp_step))

    # 2. Hash grid forward + table backward.
    grid = HashGrid()
    pos = torch.rand(BATCH, 3) * 2 - 1
    dfeat = torch.rand(BATCH, 32) * 2 - 1

    def grid_step():
        grid.zero_grad(set_to_none=True)
        grid(pos).backward(dfeat)

    grid_flops = 2 * 2 * 16 * 8 * 2
    res_grid = rate(BATCH, grid_flops, median_seconds(r, grid_step))

    # 3. Full step: grid → MLP → backward → SparseAdam (table) + Adam (MLP).
    opt_t = torch.optim.SparseAdam(list(grid.parameters()), lr=1e-2)
    opt_m = torch.optim.Adam(net.parameters(), lr=1e-3)
    target = torch.rand(BATCH, 16) * 2 - 1

    def full_step():
        opt_t.zero_grad(set_to_none=True)
        opt_m.zero_grad(set_to_none=True)
        y = net(grid(pos))
        (0.5 * ((y - target) ** 2).sum() / BATCH).backward()
        opt_t.step()
        opt_m.step()

    res_step = rate(BATCH, grid_flops + 2 * 3 * m, median_seconds(r, full_step))

    # 4. Paper SDF network forward + backward (no input gradient).
    sdf = PaperSdf()
    pts = torch.rand(PAPER_BATCH, 3) * 2 - 1
    dsdf = torch.rand(PAPER_BATCH, 257) * 2 - 1

    def paper_step():
        sdf.zero_grad(set_to_none=False)
        sdf(pts).backward(dsdf)

    widths_macs = sum(l.in_features * l.out_features for l in sdf.layers)
    first = sdf.layers[0].in_features * sdf.layers[0].out_features
    res_paper = rate(PAPER_BATCH, 2 * (3 * widths_macs - first), median_seconds(r, paper_step))

    # 5. Ceiling: one sgemm per thread is not expressible in torch; use one large sgemm on all threads.
    a = torch.ones(SGEMM_SIZE * 2, SGEMM_SIZE * 2)
    b = torch.ones(SGEMM_SIZE * 2, SGEMM_SIZE * 2)
    s = median_seconds(r, lambda: torch.mm(a, b))
    sgemm = 2 * (2 * SGEMM_SIZE) ** 3 / s / 1e9
    src = torch.ones(COPY_BYTES * args.threads // 4)
    dst = torch.empty_like(src)
    s = median_seconds(r, lambda: dst.copy_(src))
    copy = COPY_BYTES * args.threads / s / 1e9

    report = {
        "cpu": cpu_name(),
        "threads": torch.get_num_threads(),
        "mlp": res_mlp,
        "grid": res_grid,
        "step": res_step,
        "paper_sdf": res_paper,
        "ceiling": {"sgemm_gflops": sgemm, "copy_gbps": copy},
    }
    if args.json:
        print(json.dumps(report))
    else:
        for k in ("mlp", "grid", "step", "paper_sdf"):
            print(f"{k:<10} {report[k]['points_per_s']:>12.0f} points/s {report[k]['gflops']:>8.1f} GFLOP/s")
        print(f"ceiling    sgemm {sgemm:.1f} GFLOP/s, copy {copy:.1f} GB/s")


if __name__ == "__main__":
    main()
