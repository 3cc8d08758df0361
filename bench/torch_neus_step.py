#!/usr/bin/env python3
"""PyTorch counterpart of `factored-neus bench stage1 --preset paper`: the whole stage-1 training step.

Usage: python bench/torch_neus_step.py [--threads N] [--repeats R] [--normals autograd|stencil|both] [--json]
Prints, per normal variant, the same fields as `factored-neus bench stage1 --json` (one JSON object per line, with
extra "normals" and "cpu_s_per_step" fields). On a machine other jobs load, run it with OMP_WAIT_POLICY=PASSIVE: by
default torch's OpenMP threads spin at every barrier, and spinning threads whose partners are descheduled made the
step up to several times slower and erratic there (on an idle machine the policy should not matter).

The networks, sampler and losses are those of the paper preset (METHOD.md §1.1–1.10): γ₆ → 8×256 Softplus(β=100)
SDF with the skip at layer 4, weight norm and geometric init; the NeuS variance; c_vol 4×256 (weight norm) on
[x, γ₄(d), g, z]; the diffuse head on [x, γ₄(g), z] and the specular head on [g, x, γ₄(ω_r), z], 4×256 each; 64
coarse samples + 4×16 NeuS up-sampling (forward only), unbiased alpha with cos annealing, compositing; the surface
branch on the two samples bracketing the first sign change with Eq. 6; L1 colour + surface L1 (λ 0.1) + 0.1 eikonal +
0.1 mask BCE; one Adam over everything. Every one of the 128 samples per ray gets the SDF with its gradient and all
three colour heads, as the Rust trainer does with `weight_threshold = 0` (only the two bracketing samples' surface
colours reach the loss). The rays and targets are random (rays through a ball of radius 0.45, so the initial sphere
of radius 0.5 is hit); the amount of work does not depend on them.

Normals, two ways:
* autograd: ∇f by double back-propagation (create_graph), as the reference NeuS does, but from one SDF pass (the
  reference runs the SDF forward a second time for the gradient);
* stencil: the tetrahedral finite-difference stencil of the Rust trainer (crates/neus/src/stencil.rs; step 0.005):
  the SDF at x + ε·vᵢ, value and feature the mean of the four, ∇f = Σ vᵢ fᵢ / 4ε, first-order back-propagation only;
  like the Rust trainer it also runs a forward-only SDF pass at the 128 midpoints, whose values pick the bracket.
"""
import argparse
import json
import math
import statistics
import time

import torch

from torch_reference import PaperSdf, cpu_name, median_seconds, mlp

BATCH_RAYS = 512
COARSE_SAMPLES = 64
UPSAMPLE_STEPS = 4
SAMPLES_PER_STEP = 16
SAMPLES = COARSE_SAMPLES + UPSAMPLE_STEPS * SAMPLES_PER_STEP
FEATURE_DIM = 256
DIRECTION_LEVELS = 4
HEAD_WIDTH = 256
HEAD_LAYERS = 4
INIT_RADIUS = 0.5
VARIANCE_INIT = 0.3
LEARNING_RATE = 5e-4
WARMUP_ITERATIONS = 5000
ITERATIONS = 300000
FINAL_LR_FACTOR = 0.05
ANNEAL_END = 50000
SURFACE_LAMBDA = 0.1
EIKONAL_WEIGHT = 0.1
MASK_WEIGHT = 0.1
EIKONAL_RADIUS = 1.2
NORMAL_STEP = 0.005
CAMERA_DISTANCE = 3.0
AIM_RADIUS = 0.45
# Regular tetrahedron inscribed in [−1, 1]³ (crates/neus/src/stencil.rs).
TETRAHEDRON = torch.tensor([[1.0, -1.0, -1.0], [-1.0, -1.0, 1.0], [-1.0, 1.0, -1.0], [1.0, 1.0, 1.0]])


def frequency_encoding(p, levels):
    """γ_L(p) = [p, sin(2⁰p), cos(2⁰p), …] (no π; METHOD.md §0)."""
    enc = [p]
    for k in range(levels):
        enc += [torch.sin(p * 2**k), torch.cos(p * 2**k)]
    return torch.cat(enc, -1)


def geometric_init(sdf):
    """NeuS's sphere initialisation of `PaperSdf` (METHOD.md §1.1), written through the weight-norm parametrisation."""
    encoded = sdf.layers[0].in_features - 3
    with torch.no_grad():
        for l, lin in enumerate(sdf.layers):
            out_dim, in_dim = lin.weight.shape
            w = torch.empty(out_dim, in_dim)
            if l == len(sdf.layers) - 1:
                w.normal_(math.sqrt(math.pi) / math.sqrt(in_dim), 1e-4)
                lin.bias.fill_(-INIT_RADIUS)
            else:
                w.normal_(0.0, math.sqrt(2) / math.sqrt(out_dim))
                lin.bias.zero_()
                if l == 0:
                    w[:, 3:] = 0.0
                elif l == sdf.skip:
                    w[:, -encoded:] = 0.0
            lin.weight = w


def head(input_dim, output_dim, weight_norm):
    """4×256 ReLU MLP (sigmoid applied by the caller)."""
    net = mlp([input_dim] + [HEAD_WIDTH] * HEAD_LAYERS + [output_dim], torch.nn.ReLU)
    if weight_norm:
        for layer in net:
            if isinstance(layer, torch.nn.Linear):
                torch.nn.utils.parametrizations.weight_norm(layer)
    return net


def linear_to_srgb(x):
    """Eq. 6 (METHOD.md §0), clipped to [0, 1]."""
    eps = torch.finfo(x.dtype).eps
    curve = 1.055 * x.clamp(min=eps) ** (1 / 2.4) - 0.055
    return torch.where(x <= 0.0031308, 12.92 * x, curve).clamp(0, 1)


def transmittance(alpha):
    """T_k = Π_{j<k}(1 − α_j + 1e-7)."""
    ones = torch.ones_like(alpha[:, :1])
    return torch.cumprod(torch.cat([ones, 1 - alpha + 1e-7], -1), -1)[:, :-1]


def sample_pdf(bins, weights, n):
    """Deterministic inverse-CDF sampling of `n` depths per ray (NeRF's sample_pdf with det=True)."""
    weights = weights + 1e-5
    pdf = weights / weights.sum(-1, keepdim=True)
    cdf = torch.cat([torch.zeros_like(pdf[:, :1]), torch.cumsum(pdf, -1)], -1)
    u = torch.linspace(0.5 / n, 1 - 0.5 / n, n).expand(cdf.shape[0], n).contiguous()
    inds = torch.searchsorted(cdf, u, right=True)
    below = (inds - 1).clamp(min=0)
    above = inds.clamp(max=cdf.shape[-1] - 1)
    cdf_b, cdf_a = cdf.gather(1, below), cdf.gather(1, above)
    bins_b, bins_a = bins.gather(1, below), bins.gather(1, above)
    denom = cdf_a - cdf_b
    denom = torch.where(denom < 1e-5, torch.ones_like(denom), denom)
    return bins_b + (u - cdf_b) / denom * (bins_a - bins_b)


def upsample(o, d, t, f, n, inv_s):
    """One NeuS up-sampling step (METHOD.md §1.6): `n` new depths from section alphas at a fixed inv_s."""
    pts = o[:, None] + d[:, None] * t[..., None]
    radius = pts.norm(dim=-1)
    inside = (radius[:, :-1] < 1.0) | (radius[:, 1:] < 1.0)
    prev_f, next_f = f[:, :-1], f[:, 1:]
    dist = t[:, 1:] - t[:, :-1]
    slope = (next_f - prev_f) / (dist + 1e-5)
    prev_slope = torch.cat([torch.zeros_like(slope[:, :1]), slope[:, :-1]], -1)
    slope = torch.minimum(prev_slope, slope).clip(-1e3, 0.0) * inside
    mid_f = 0.5 * (prev_f + next_f)
    prev_cdf = torch.sigmoid((mid_f - slope * dist * 0.5) * inv_s)
    next_cdf = torch.sigmoid((mid_f + slope * dist * 0.5) * inv_s)
    alpha = (prev_cdf - next_cdf + 1e-5) / (prev_cdf + 1e-5)
    return sample_pdf(t, alpha * transmittance(alpha), n)


def sdf_values(sdf, points):
    """f at `points` (any leading shape), forward only."""
    return sdf(points.reshape(-1, 3))[:, 0].reshape(points.shape[:-1])


@torch.no_grad()
def sample_depths(sdf, o, d, jitter):
    """64 jittered uniform depths over the unit-sphere chord, then 4×16 up-sampled ones: 128 sorted depths per ray."""
    t_mid = -(o * d).sum(-1, keepdim=True)
    near = t_mid - 1
    t = near + 2 * torch.linspace(0, 1, COARSE_SAMPLES)[None] + (jitter[:, None] - 0.5) * 2 / COARSE_SAMPLES
    f = sdf_values(sdf, o[:, None] + d[:, None] * t[..., None])
    for i in range(UPSAMPLE_STEPS):
        new_t = upsample(o, d, t, f, SAMPLES_PER_STEP, COARSE_SAMPLES * 2**i)
        t, order = torch.sort(torch.cat([t, new_t], -1), -1)
        if i + 1 < UPSAMPLE_STEPS:
            new_f = sdf_values(sdf, o[:, None] + d[:, None] * new_t[..., None])
            f = torch.cat([f, new_f], -1).gather(1, order)
    return t


class Stage1(torch.nn.Module):
    """SDF, variance and the three colour heads of the paper preset."""

    def __init__(self):
        super().__init__()
        self.sdf = PaperSdf()
        geometric_init(self.sdf)
        self.variance = torch.nn.Parameter(torch.tensor(VARIANCE_INIT))
        e = 3 * (1 + 2 * DIRECTION_LEVELS)
        self.volume = head(3 + e + 3 + FEATURE_DIM, 3, weight_norm=True)
        self.diffuse = head(3 + e + FEATURE_DIM, 3, weight_norm=False)
        self.specular = head(3 + 3 + e + FEATURE_DIM, 1, weight_norm=False)

    def inv_s(self):
        return torch.exp(10 * self.variance).clip(1e-6, 1e6)

    def field_autograd(self, x):
        """(f, ∇f, z) at x by one SDF pass and a differentiable gradient."""
        x = x.detach().requires_grad_(True)
        out = self.sdf(x)
        f = out[:, 0]
        (g,) = torch.autograd.grad(f, x, torch.ones_like(f), create_graph=True)
        return f, g, out[:, 1:]

    def field_stencil(self, x):
        """(f, ∇f, z) at x from the SDF at the four tetrahedral stencil points."""
        out = self.sdf((x[:, None] + NORMAL_STEP * TETRAHEDRON[None]).reshape(-1, 3)).reshape(x.shape[0], 4, -1)
        f = out[..., 0].mean(1)
        g = (out[..., :1] * TETRAHEDRON[None]).sum(1) / (4 * NORMAL_STEP)
        return f, g, out[..., 1:].mean(1)

    def heads(self, x, d, g, z):
        """Volume colour, linear diffuse colour and grey specular intensity at every sample."""
        volume = torch.sigmoid(self.volume(torch.cat([x, frequency_encoding(d, DIRECTION_LEVELS), g, z], -1)))
        diffuse = torch.sigmoid(self.diffuse(torch.cat([x, frequency_encoding(g, DIRECTION_LEVELS), z], -1)))
        n = g / g.norm(dim=-1, keepdim=True).clamp(min=1e-12)
        v = -d
        omega = 2 * (v * n).sum(-1, keepdim=True) * n - v
        spec_in = torch.cat([g, x, frequency_encoding(omega, DIRECTION_LEVELS), z], -1)
        specular = torch.sigmoid(self.specular(spec_in))
        return volume, diffuse, specular


def neus_alpha(f, true_cos, delta, inv_s, anneal):
    """Unbiased NeuS alpha with cos annealing (METHOD.md §1.7)."""
    cos = -(torch.relu(-true_cos * 0.5 + 0.5) * (1 - anneal) + torch.relu(-true_cos) * anneal)
    prev_cdf = torch.sigmoid((f - cos * delta * 0.5) * inv_s)
    next_cdf = torch.sigmoid((f + cos * delta * 0.5) * inv_s)
    return ((prev_cdf - next_cdf + 1e-5) / (prev_cdf + 1e-5)).clip(0, 1)


def surface_colour(f_bracket, inside, alpha, diffuse, specular):
    """Surface-branch colour from the two samples bracketing the first f < 0 (METHOD.md §1.8) and the valid rays."""
    negative = f_bracket < 0
    k = negative.int().argmax(1)
    valid = negative.any(1) & (k >= 1) & inside.any(1)
    k = k.clamp(min=1)
    alpha_in = alpha * inside
    w_in = alpha_in * transmittance(alpha_in)
    pair = torch.stack([k - 1, k], 1)
    w = w_in.gather(1, pair) + 1e-5
    idx = pair[..., None]
    c = linear_to_srgb(diffuse.gather(1, idx.expand(-1, -1, 3)) + specular.gather(1, idx))
    surf = (w[..., None] * c).sum(1) / w.sum(1, keepdim=True)
    return surf, valid


def random_batch(gen):
    """Rays from a sphere of radius 3 through a ball of radius 0.45, random targets, masks from the aim."""
    o = torch.randn(BATCH_RAYS, 3, generator=gen)
    o = CAMERA_DISTANCE * o / o.norm(dim=-1, keepdim=True)
    aim = torch.randn(BATCH_RAYS, 3, generator=gen)
    aim = AIM_RADIUS * aim / aim.norm(dim=-1, keepdim=True) * torch.rand(BATCH_RAYS, 1, generator=gen) ** (1 / 3)
    d = aim - o
    d = d / d.norm(dim=-1, keepdim=True)
    target = torch.rand(BATCH_RAYS, 3, generator=gen)
    mask = (torch.rand(BATCH_RAYS, 1, generator=gen) < 0.7).float()
    return o, d, target, mask, torch.rand(BATCH_RAYS, generator=gen)


def lr_factor(step):
    """Linear warm-up, then cosine decay to FINAL_LR_FACTOR (METHOD.md §1.10)."""
    if step < WARMUP_ITERATIONS:
        return step / WARMUP_ITERATIONS
    p = (step - WARMUP_ITERATIONS) / (ITERATIONS - WARMUP_ITERATIONS)
    return 0.5 * (1 + math.cos(math.pi * p)) * (1 - FINAL_LR_FACTOR) + FINAL_LR_FACTOR


def make_step(model, normals, gen, cpu_seconds):
    """One training step (sampling, forward, losses, backward, Adam) with normals by `normals`; appends the step's
    process CPU seconds (all threads) to `cpu_seconds`."""
    opt = torch.optim.Adam(model.parameters(), lr=LEARNING_RATE)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lr_factor)
    counter = {"step": 0}

    def step():
        it = counter["step"]
        cpu_started = time.process_time()
        o, d, target, mask, jitter = random_batch(gen)
        t = sample_depths(model.sdf, o, d, jitter)
        delta = torch.cat([t[:, 1:] - t[:, :-1], torch.full_like(t[:, :1], 2 / COARSE_SAMPLES)], -1)
        mid = t + 0.5 * delta
        x = (o[:, None] + d[:, None] * mid[..., None]).reshape(-1, 3)
        dirs = d[:, None].expand(-1, SAMPLES, -1).reshape(-1, 3)
        if normals == "autograd":
            f, g, z = model.field_autograd(x)
            f_bracket = f.detach().reshape(BATCH_RAYS, SAMPLES)
        else:
            with torch.no_grad():
                f_bracket = sdf_values(model.sdf, x).reshape(BATCH_RAYS, SAMPLES)
            f, g, z = model.field_stencil(x)
        volume, diffuse, specular = model.heads(x, dirs, g, z)
        anneal = min(1.0, it / ANNEAL_END)
        true_cos = (dirs * g).sum(-1)
        alpha = neus_alpha(f, true_cos, delta.reshape(-1), model.inv_s(), anneal).reshape(BATCH_RAYS, SAMPLES)
        weights = alpha * transmittance(alpha)
        colour = (weights[..., None] * volume.reshape(BATCH_RAYS, SAMPLES, 3)).sum(1)
        opacity = weights.sum(1, keepdim=True)
        radius = x.norm(dim=-1).reshape(BATCH_RAYS, SAMPLES)
        inside = (radius < 1.0).float()
        surf, valid = surface_colour(
            f_bracket,
            inside,
            alpha,
            diffuse.reshape(BATCH_RAYS, SAMPLES, 3),
            specular.reshape(BATCH_RAYS, SAMPLES, 1),
        )
        loss_vol = ((colour - target).abs() * mask).sum() / (mask.sum() + 1e-5)
        m_valid = mask * valid[:, None].float()
        loss_surf = (SURFACE_LAMBDA * (surf - target) * m_valid).abs().sum() / (m_valid.sum() + 1e-5)
        relax = (radius < EIKONAL_RADIUS).float().reshape(-1)
        eik = (g.norm(dim=-1) - 1) ** 2
        loss_eik = (relax * eik).sum() / (relax.sum() + 1e-5)
        loss_mask = torch.nn.functional.binary_cross_entropy(opacity.clip(1e-3, 1 - 1e-3), mask)
        loss = loss_vol + loss_surf + EIKONAL_WEIGHT * loss_eik + MASK_WEIGHT * loss_mask
        if not torch.isfinite(loss):
            raise RuntimeError(f"step {it}: the loss is not finite")
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        counter["step"] = it + 1
        cpu_seconds.append(time.process_time() - cpu_started)

    return step


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--normals", choices=["autograd", "stencil", "both"], default="both")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    variants = ["autograd", "stencil"] if args.normals == "both" else [args.normals]
    for normals in variants:
        torch.manual_seed(0)
        gen = torch.Generator().manual_seed(0)
        cpu_seconds = []
        seconds = median_seconds(args.repeats, make_step(Stage1(), normals, gen, cpu_seconds))
        rays_per_s = BATCH_RAYS / seconds
        report = {
            "cpu": cpu_name(),
            "threads": torch.get_num_threads(),
            "preset": "paper",
            "normals": normals,
            "batch_rays": BATCH_RAYS,
            "ms_per_step": 1e3 * seconds,
            "rays_per_s": rays_per_s,
            "samples_per_s": rays_per_s * SAMPLES,
            "evaluated_samples_per_s": rays_per_s * SAMPLES,
            "evaluated_per_ray": float(SAMPLES),
            # CPU time is less sensitive than wall time to other jobs on the machine (the first step is untimed).
            "cpu_s_per_step": statistics.median(cpu_seconds[1:]),
        }
        if args.json:
            print(json.dumps(report), flush=True)
        else:
            print(
                f"stage 1 (paper, torch, {normals} normals, {report['threads']} threads, {report['cpu']}): "
                f"{report['ms_per_step']:.1f} ms/step, {rays_per_s:.1f} rays/s, "
                f"{report['samples_per_s'] / 1e6:.3f} M samples/s",
                flush=True,
            )


if __name__ == "__main__":
    main()
