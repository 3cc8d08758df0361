#!/usr/bin/env python3
"""An independent test set: objects rendered by Mitsuba 3, not by `factored-neus synth`.

Every object is lit by a sun-and-sky map for training and test views and by a soft studio map for the relit test
views, with Mitsuba's `principled` BSDF (Disney diffuse with retro-reflection, exact dielectric Fresnel, GGX). That
is not the Lambert + Schlick-GGX model stage 3 fits, so no setting can fit these images exactly, as with photos.

The folders have the layout `synth` writes (docs/SYNTH.md), so `train`, `eval` and `relight` read them as they are:
NeRF-synthetic views, `gt/test/NNN_{diffuse_albedo,specular_albedo,roughness,normal,depth,mask}.{exr,png}`,
`gt/mesh.ply`, `gt/env_train.exr`, `gt/env_relight.exr` and `transforms_test_relight.json`. Conventions, and how
the BSDF's parameters become the ground truth, are in docs/MITSUBA.md.

    pip install mitsuba            # and Debian's libllvm19 for the LLVM variant (about 3x faster than scalar)
    python3 bench/mitsuba_scenes.py --out data/mitsuba               # all objects
    python3 bench/mitsuba_scenes.py --out data/mitsuba --objects gold,glaze --views 30 --spp 64

Each object takes a few minutes on 2 cores with the LLVM variant.
"""

import argparse
import json
import math
import os
import shutil
import struct
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
SHARED_MESHES = REPO.parent / "shared" / "meshes"

# ---------------------------------------------------------------------------------------------------------------
# Shapes: (vertices, faces) in a z-up world, centred and scaled so the farthest vertex is at radius 1.


def normalise(v):
    """Centre on the bounding-box centre and scale the farthest vertex to distance 1 (as `synth` does)."""
    v = v - 0.5 * (v.min(0) + v.max(0))
    return v / np.linalg.norm(v, axis=1).max()


def outward(v, f):
    """Faces wound so the enclosed volume is positive: Mitsuba's BSDFs are one-sided and its vertex normals follow
    the winding, so an inward-wound mesh renders black with inward ground-truth normals."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    return f if volume > 0 else f[:, [0, 2, 1]]


def load_obj(path):
    """Vertices and triangles of an OBJ (`v` and `f` lines; polygons fanned), read as y-up and turned z-up."""
    verts, faces = [], []
    for line in Path(path).read_text().splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            verts.append([float(x) for x in parts[1:4]])
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
            faces += [[idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1)]
    v = np.array(verts, np.float64)
    # y-up to z-up: +90 degrees about x, (x, y, z) -> (x, -z, y).
    v = np.stack([v[:, 0], -v[:, 2], v[:, 1]], 1)
    return v, np.array(faces, np.int64)


def subdivide(v, f):
    """Split every triangle into four at its edge midpoints (shared edges share one new vertex)."""
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    mids = len(v) + inverse.reshape(3, -1).T  # midpoint index of edges (01, 12, 20) of each face
    v = np.concatenate([v, 0.5 * (v[unique[:, 0]] + v[unique[:, 1]])])
    a, b, c = f.T
    ab, bc, ca = mids.T
    f = np.concatenate([np.stack(t, 1) for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    return v, f


def taubin(v, f, iterations=10, lam=0.5, mu=-0.53):
    """Taubin smoothing (a Laplacian step and an inflating step) without the shrinkage of plain Laplacian."""
    n = len(v)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    deg = np.bincount(e.ravel(), minlength=n).astype(np.float64)[:, None]
    for _ in range(iterations):
        for k in (lam, mu):
            s = np.zeros_like(v)
            np.add.at(s, e[:, 0], v[e[:, 1]])
            np.add.at(s, e[:, 1], v[e[:, 0]])
            v = v + k * (s / deg - v)
    return v


def uv_sphere(n):
    """A closed UV sphere with n rings: poles as single vertices, so it is watertight."""
    rings, segs = n, 2 * n
    th = np.linspace(0, math.pi, rings + 1)[1:-1]
    ph = np.linspace(0, 2 * math.pi, segs, endpoint=False)
    t, p = np.meshgrid(th, ph, indexing="ij")
    body = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    v = np.concatenate([[[0, 0, 1]], body, [[0, 0, -1]]])
    faces = []
    ring = lambda i, j: 1 + i * segs + (j % segs)  # noqa: E731
    for j in range(segs):
        faces.append([0, ring(0, j), ring(0, j + 1)])
        faces.append([len(v) - 1, ring(rings - 2, j + 1), ring(rings - 2, j)])
    for i in range(rings - 2):
        for j in range(segs):
            faces.append([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)])
            faces.append([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)])
    return v, np.array(faces, np.int64)


def blob(seed):
    """A smooth non-convex blob: a sphere displaced by a few broad bumps and dents."""
    v, f = uv_sphere(160)
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(7, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    amps = rng.uniform(-0.18, 0.28, 7)
    r = 1.0 + sum(a * np.exp(6.0 * (v @ ax - 1.0)) for a, ax in zip(amps, axes))
    r += 0.04 * np.sin(3 * v[:, 0]) * np.sin(3 * v[:, 1] + 1.0)
    return v * r[:, None], f


def wrapped_grid_faces(rows, cols, outward_first):
    """Two triangles per cell of a rows × cols vertex grid that wraps both ways (a torus); `outward_first` picks
    the winding that faces out for grids whose column index runs counter-clockwise about the row's direction."""
    i, j = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a, b = i * cols + j, i * cols + (j + 1) % cols
    c, d = ((i + 1) % rows) * cols + j, ((i + 1) % rows) * cols + (j + 1) % cols
    tris = [(a, b, d), (a, d, c)] if outward_first else [(a, c, d), (a, d, b)]
    return np.concatenate([np.stack(t, -1).reshape(-1, 3) for t in tris]).astype(np.int64)


def tube(curve, radius, sides):
    """A closed tube of `sides` around a closed polyline (n, 3), with rotation-minimising frames."""
    n = len(curve)
    tangent = np.roll(curve, -1, 0) - np.roll(curve, 1, 0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.cross(tangent[0], [0.3, 0.5, 0.8])
    normal /= np.linalg.norm(normal)
    frames = []
    for t in tangent:
        normal = normal - t * (normal @ t)
        normal /= np.linalg.norm(normal)
        frames.append((normal, np.cross(t, normal)))
    # Close the twist: spread the frame's mismatch at the seam over the loop.
    n0, b0 = frames[0]
    n_end, _ = frames[-1]
    twist = math.atan2(n_end @ b0, n_end @ n0)
    angles = np.linspace(0, 2 * math.pi, sides, endpoint=False)
    verts = []
    for i, (nn, bb) in enumerate(frames):
        a = angles - twist * i / n
        verts.append(curve[i] + radius * (np.cos(a)[:, None] * nn + np.sin(a)[:, None] * bb))
    return np.concatenate(verts), wrapped_grid_faces(n, sides, outward_first=False)


def torus_knot():
    """A (2, 3) torus knot tube."""
    t = np.linspace(0, 2 * math.pi, 720, endpoint=False)
    p, q = 2, 3
    r = 1.0 + 0.45 * np.cos(q * t)
    curve = np.stack([r * np.cos(p * t), r * np.sin(p * t), 0.45 * np.sin(q * t)], 1)
    return tube(curve, 0.32, 64)


def grooved_ring():
    """A thick ring with a deep channel in its top and a pocket in its outer wall: it shadows and reflects into
    itself. A closed profile in (r, z) revolved about z; the profile never meets the axis, so it is watertight."""
    # Profile, counter-clockwise in (r, z): outer wall, top rim, down the channel, inner rim, inner wall, bottom.
    pts = [(1.0, -0.35), (1.0, -0.05), (0.88, 0.0), (0.93, 0.08), (1.0, 0.15), (1.0, 0.35), (0.9, 0.42),
           (0.82, 0.35), (0.78, -0.05), (0.62, -0.08), (0.58, 0.35), (0.5, 0.42), (0.42, 0.35), (0.42, -0.35),
           (0.5, -0.42), (0.92, -0.42)]
    prof = np.array(pts, np.float64)
    # Resample the polygon evenly, then round its corners a little.
    seg = np.linalg.norm(np.roll(prof, -1, 0) - prof, axis=1)
    s = np.concatenate([[0], np.cumsum(seg)])
    u = np.linspace(0, s[-1], 320, endpoint=False)
    closed = np.concatenate([prof, prof[:1]])
    prof = np.stack([np.interp(u, s, closed[:, 0]), np.interp(u, s, closed[:, 1])], 1)
    for _ in range(6):
        prof = 0.25 * np.roll(prof, 1, 0) + 0.5 * prof + 0.25 * np.roll(prof, -1, 0)
    m, segs = len(prof), 256
    ph = np.linspace(0, 2 * math.pi, segs, endpoint=False)
    v = np.stack([
        prof[None, :, 0] * np.cos(ph)[:, None],
        prof[None, :, 0] * np.sin(ph)[:, None],
        np.broadcast_to(prof[None, :, 1], (segs, m)),
    ], -1).reshape(-1, 3)
    return v, wrapped_grid_faces(segs, m, outward_first=True)


def smooth_mesh(path, levels):
    """A shared mesh, subdivided `levels` times and Taubin-smoothed, so highlights show no facets."""
    v, f = load_obj(path)
    for _ in range(levels):
        v, f = subdivide(v, f)
    return taubin(v, f, iterations=8), f


# ---------------------------------------------------------------------------------------------------------------
# Material fields, evaluated at vertices (Mitsuba interpolates them over each triangle).


def value_noise(p, scale, seed):
    """Smooth trilinear value noise in [0, 1] at points p (n, 3), with a smoothstep fade."""
    q = p * scale + 17.0 * seed
    i = np.floor(q).astype(np.int64)
    t = q - i
    t = t * t * (3 - 2 * t)

    def h(x, y, z):
        k = (x * 73856093) ^ (y * 19349663) ^ (z * 83492791) ^ (seed * 2654435761)
        k = (k ^ (k >> 13)) * 1274126177
        return ((k ^ (k >> 16)) & 0xFFFF) / 65535.0

    out = 0.0
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                w = (t[:, 0] if dx else 1 - t[:, 0]) * (t[:, 1] if dy else 1 - t[:, 1]) * (t[:, 2] if dz else 1 - t[:, 2])
                out = out + w * h(i[:, 0] + dx, i[:, 1] + dy, i[:, 2] + dz)
    return out


def fbm(p, scale, seed, octaves=3):
    """Fractal sum of value noise, normalised to [0, 1]."""
    total, amp, norm = 0.0, 1.0, 0.0
    for o in range(octaves):
        total = total + amp * value_noise(p, scale * 2**o, seed + o)
        norm += amp
        amp *= 0.5
    return total / norm


def mix(a, b, t):
    """Per-vertex blend of two RGB colours (or scalars) by t in [0, 1]."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    t = np.asarray(t)[:, None] if np.ndim(a) else np.asarray(t)
    return a + (b - a) * t


def srgb_to_linear(c):
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(c):
    c = np.clip(c, 0.0, None)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)


# ---------------------------------------------------------------------------------------------------------------
# The objects. Each gives per-vertex principled parameters: base_color (linear RGB), roughness, metallic and
# specular (Mitsuba's dielectric F0 = 0.08 * specular, i.e. specular 0.5 is eta 1.5).


def gold(v):
    n = len(v)
    return dict(base_color=np.tile(srgb_to_linear([1.0, 0.86, 0.57]), (n, 1)), roughness=np.full(n, 0.22),
                metallic=np.ones(n), specular=np.full(n, 0.5))


def steel(v):
    n = len(v)
    tint = 0.04 * fbm(v, 3.0, 5)
    base = np.stack([0.56 + tint, 0.57 + tint, 0.58 + tint], 1)
    return dict(base_color=base, roughness=0.28 + 0.08 * fbm(v, 2.5, 9), metallic=np.ones(n),
                specular=np.full(n, 0.5))


def glaze(v):
    n = len(v)
    return dict(base_color=np.tile(srgb_to_linear([0.12, 0.33, 0.62]), (n, 1)), roughness=np.full(n, 0.1),
                metallic=np.zeros(n), specular=np.full(n, 0.75))


def textured_mid(v):
    t = fbm(v, 2.2, 1)
    stripes = 0.5 + 0.5 * np.sin(9.0 * v[:, 2] + 4.0 * fbm(v, 1.5, 2))
    base = mix(srgb_to_linear([0.78, 0.62, 0.32]), srgb_to_linear([0.30, 0.45, 0.25]), np.clip(1.6 * t - 0.3, 0, 1))
    base = base * (0.75 + 0.25 * stripes[:, None])
    return dict(base_color=base, roughness=0.3 + 0.2 * fbm(v, 3.0, 3), metallic=np.zeros(len(v)),
                specular=np.full(len(v), 0.5))


def rough_textured(v):
    check = ((np.floor(3.0 * v[:, 0]) + np.floor(3.0 * v[:, 1]) + np.floor(3.0 * v[:, 2])) % 2).astype(np.float64)
    # Soften the checker edges by noise so the albedo has both sharp and smooth variation.
    t = np.clip(check * 0.85 + 0.15 * fbm(v, 4.0, 4), 0, 1)
    base = mix(srgb_to_linear([0.82, 0.80, 0.74]), srgb_to_linear([0.55, 0.18, 0.12]), t)
    return dict(base_color=base, roughness=0.82 + 0.1 * fbm(v, 2.0, 6), metallic=np.zeros(len(v)),
                specular=np.full(len(v), 0.5))


def lacquer_ring(v):
    t = fbm(v, 2.0, 7)
    base = mix(srgb_to_linear([0.72, 0.28, 0.08]), srgb_to_linear([0.85, 0.65, 0.25]), t)
    return dict(base_color=base, roughness=0.18 + 0.12 * fbm(v, 3.0, 8), metallic=np.zeros(len(v)),
                specular=np.full(len(v), 0.6))


OBJECTS = {
    # name: (shape builder, material, rotation of the training light about z in degrees, what it covers)
    "gold": (lambda: blob(11), gold, 20.0, "coloured metal, roughness 0.22, no diffuse"),
    "steel": (torus_knot, steel, 140.0, "grey metal, roughness 0.28-0.36"),
    "glaze": (lambda: smooth_mesh(SHARED_MESHES / "bunny.obj", 2), glaze, 250.0,
              "smooth glossy dielectric, roughness 0.1, F0 0.06"),
    "textured": (lambda: smooth_mesh(SHARED_MESHES / "armadillo.obj", 0), textured_mid, 60.0,
                 "mid-rough textured dielectric, roughness 0.3-0.5, varying albedo"),
    "rough": (lambda: blob(23), rough_textured, 310.0, "rough almost-diffuse textured, roughness 0.82-0.92"),
    "ring": (grooved_ring, lacquer_ring, 100.0, "concave lacquer ring, roughness 0.18-0.3: self-shadowing, "
                                                "self-reflection"),
}


def ground_truth_maps(p):
    """The figures stage 3 is judged on, per vertex, from the principled parameters (docs/MITSUBA.md):
    diffuse albedo = base_color (1 - metallic); F0 = lerp(0.08 specular, base_color, metallic); roughness as is
    (GGX alpha = roughness^2 in both Mitsuba and factored-neus)."""
    m = p["metallic"][:, None]
    f0 = (1 - m) * (0.08 * p["specular"])[:, None] + m * p["base_color"]
    return dict(diffuse_albedo=p["base_color"] * (1 - m), specular_albedo=f0, roughness=p["roughness"])


# ---------------------------------------------------------------------------------------------------------------
# Lights: analytic radiance functions of a z-up world direction, rasterised for each renderer's own sample points.


def sun_sky(d, sun_elev_deg=38.0, sun_azim_deg=0.0):
    """Blue sky brightening to the horizon, brown ground, a sun of about 1.5 degrees (exp(3000 (cos g - 1)))."""
    z = d[..., 2]
    up = np.clip(z, 0, 1) ** 0.5
    sky = np.array([0.9, 0.9, 0.85]) * (1 - up[..., None]) + np.array([0.3, 0.48, 0.95]) * up[..., None]
    ground = np.array([0.22, 0.17, 0.12])
    g = np.clip((z + 0.04) / 0.08, 0, 1)[..., None]
    L = ground * (1 - g) + sky * g
    e, a = math.radians(sun_elev_deg), math.radians(sun_azim_deg)
    sun = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    L = L + np.array([900.0, 830.0, 700.0]) * np.exp(3000.0 * (d @ sun - 1.0))[..., None]
    # A broad glow around the sun, as haze makes.
    return L + np.array([2.0, 1.8, 1.4]) * np.exp(30.0 * (d @ sun - 1.0))[..., None]


def studio(d):
    """A dark room with a large warm key light, a cool fill and a rim light from behind: soft, no sun."""
    L = np.full(d.shape[:-1] + (3,), 0.03)
    lights = [((0.6, -0.5, 0.6), 18.0, (9.0, 7.5, 6.0)), ((-0.8, -0.3, 0.2), 10.0, (1.2, 1.6, 2.4)),
              ((-0.2, 0.9, 0.45), 40.0, (6.0, 6.0, 6.0)), ((0.0, 0.0, 1.0), 4.0, (0.5, 0.5, 0.5))]
    for axis, sharp, amp in lights:
        axis = np.array(axis) / np.linalg.norm(axis)
        L = L + np.array(amp) * np.exp(sharp * (d @ axis - 1.0))[..., None]
    return L


def rotate_z(d, deg):
    """Directions turned by -deg about z, so the map's content turns by +deg: L'(d) = L(R_z(-deg) d)."""
    c, s = math.cos(math.radians(-deg)), math.sin(math.radians(-deg))
    return np.stack([c * d[..., 0] - s * d[..., 1], s * d[..., 0] + c * d[..., 1], d[..., 2]], -1)


def latlong_directions(u, v):
    """factored-neus's lat-long mapping (docs/SYNTH.md): theta = pi - 2 pi u, phi = pi v, z up."""
    th, ph = math.pi - 2 * math.pi * u, math.pi * v
    return np.stack([np.cos(th) * np.sin(ph), np.sin(th) * np.sin(ph), np.cos(ph)], -1)


def project_map(light, w, h):
    """The map as factored-neus reads it: pixel centres u = (col + 1/2)/W, v = (row + 1/2)/H; a supersampled
    mean over each pixel, so the sun's energy is right whatever the resolution."""
    ss = 4
    cols = (np.arange(w * ss) + 0.5) / (w * ss)
    rows = (np.arange(h * ss) + 0.5) / (h * ss)
    u, v = np.meshgrid(cols, rows)
    L = light(latlong_directions(u, v))
    return L.reshape(h, ss, w, ss, 3).mean((1, 3)).astype(np.float32)


def mitsuba_map(light, w, h):
    """The same light for Mitsuba's `envmap`, whose bilinear lookup puts columns at u = (col + 1/2)/W and rows at
    v = row/(H - 1) (measured in `check_envmap_mapping`). Sampled, not averaged: Mitsuba interpolates between
    these points, and a sun several texels wide survives that."""
    cols = (np.arange(w) + 0.5) / w
    rows = np.arange(h + 1) / h
    u, v = np.meshgrid(cols, rows)
    return light(latlong_directions(u, v)).astype(np.float32)


# Mitsuba's envmap frame: local (y, z, x) of the z-up world, found by matching its lookup to the mapping above.
ENVMAP_TO_WORLD = [[0, 0, 1, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]


# ---------------------------------------------------------------------------------------------------------------
# Cameras: the band and golden-angle spiral `synth` uses, in NeRF-synthetic (OpenGL) camera-to-world matrices.


def spiral_cameras(n, phase, radius=3.5, elev_min=-15.0, elev_max=65.0):
    golden = math.pi * (3 - math.sqrt(5))
    s0, s1 = math.sin(math.radians(elev_min)), math.sin(math.radians(elev_max))
    mats = []
    for i in range(n):
        z = s0 + (s1 - s0) * (i + 0.5) / n  # area-uniform in elevation
        az = phase + golden * i
        r = math.sqrt(1 - z * z)
        eye = radius * np.array([r * math.cos(az), r * math.sin(az), z])
        fwd = -eye / np.linalg.norm(eye)
        right = np.cross(fwd, [0, 0, 1.0])
        right /= np.linalg.norm(right)
        up = np.cross(right, fwd)
        c2w = np.eye(4)
        c2w[:3, 0], c2w[:3, 1], c2w[:3, 2], c2w[:3, 3] = right, up, -fwd, eye
        mats.append(c2w)
    return mats


# ---------------------------------------------------------------------------------------------------------------
# Rendering with Mitsuba.


def build_mesh(mi, v, f, attrs, bsdf):
    """A Mitsuba mesh with a BSDF and per-vertex attributes (`vertex_<name>`) that `mesh_attribute` textures read."""
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf)
    mesh = mi.Mesh("object", len(v), len(f), props, has_vertex_normals=True)
    params = mi.traverse(mesh)
    params["vertex_positions"] = v.astype(np.float32).ravel()
    params["faces"] = f.astype(np.uint32).ravel()
    params.update()
    for name, value in attrs.items():
        value = np.asarray(value, np.float32)
        channels = 1 if value.ndim == 1 else value.shape[1]
        mesh.add_attribute(f"vertex_{name}", channels, value.ravel())
    mesh.recompute_vertex_normals()
    return mesh


def attr(name):
    return {"type": "mesh_attribute", "name": f"vertex_{name}"}


def principled(specular):
    """Mitsuba's principled BSDF reading the object's per-vertex fields (`specular` is a constant there)."""
    return {"type": "principled", "base_color": attr("base_color"), "roughness": attr("roughness"),
            "metallic": attr("metallic"), "specular": float(specular)}


def sensor(mi, c2w, res, fov_deg, spp, seed):
    flip = np.diag([-1.0, 1.0, -1.0, 1.0])  # OpenGL (x right, y up, -z forward) -> Mitsuba (x left, +z forward)
    return mi.load_dict({
        "type": "perspective", "fov": fov_deg, "fov_axis": "x",
        "to_world": mi.ScalarTransform4f((c2w @ flip).tolist()),
        "sampler": {"type": "independent", "sample_count": spp, "seed": seed},
        "film": {"type": "hdrfilm", "width": res, "height": res, "pixel_format": "rgba",
                 "rfilter": {"type": "box"}},
    })


def render(mi, scene, cam, spp, seed):
    """An (H, W, C) float array: RGBA for the path tracer, only the AOVs for the `aov` integrator."""
    return np.array(mi.render(scene, sensor=cam, spp=spp, seed=seed))


def check_envmap_mapping(mi, light, w, h):
    """Mitsuba's radiance must equal the light function in the project's mapping; fail loudly otherwise."""
    em = mi.load_dict({"type": "envmap", "bitmap": mi.Bitmap(mitsuba_map(light, w, h)),
                       "to_world": mi.ScalarTransform4f(ENVMAP_TO_WORLD)})
    rng = np.random.default_rng(0)
    d = rng.normal(size=(4096, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    si = mi.SurfaceInteraction3f()
    si.wi = mi.Vector3f(-d.T.astype(np.float32))
    got = np.array(em.eval(si)).reshape(3, -1).T
    # A median: at the sun's steep edge a bilinear lookup differs from the function by design.
    rel = np.abs(got - light(d)) / (light(d) + 1e-3)
    if np.median(rel) > 0.02:
        sys.exit(f"mitsuba_scenes.py: Mitsuba's envmap does not follow the project's lat-long mapping "
                 f"(median relative error {np.median(rel):.3f})")
    return float(np.median(rel))


def check_cameras(position, coverage, c2w, res, fov_deg):
    """Project the hit positions of fully covered pixels with the written camera: they must land on their pixel."""
    focal = 0.5 * res / math.tan(0.5 * math.radians(fov_deg))
    w2c = np.linalg.inv(c2w)
    ys, xs = np.nonzero(coverage > 0.999)
    p = position[ys, xs]
    pc = (w2c[:3, :3] @ p.T).T + w2c[:3, 3]
    u = focal * pc[:, 0] / -pc[:, 2] + 0.5 * res
    v = -focal * pc[:, 1] / -pc[:, 2] + 0.5 * res
    err = np.hypot(u - (xs + 0.5), v - (ys + 0.5))
    if len(err) == 0 or np.median(err) > 0.35:
        sys.exit(f"mitsuba_scenes.py: hit points do not project onto their pixels (median {np.median(err):.2f} px)")
    return float(np.median(err))


# ---------------------------------------------------------------------------------------------------------------
# Output, in the layout of docs/SYNTH.md.


def write_exr(mi, path, img):
    mi.Bitmap(np.ascontiguousarray(img, np.float32)).write(str(path))


def write_png(mi, path, img):
    """8-bit PNG of an already encoded image in [0, 1] (1, 3 or 4 channels)."""
    data = np.clip(np.round(np.asarray(img) * 255.0), 0, 255).astype(np.uint8)
    mi.Bitmap(np.ascontiguousarray(data)).write(str(path))


def write_png16(mi, path, img):
    data = np.clip(np.round(np.asarray(img) * 65535.0), 0, 65535).astype(np.uint16)
    mi.Bitmap(np.ascontiguousarray(data)).write(str(path))


def write_view(mi, folder, name, rgba):
    """`name.exr` linear premultiplied RGBA; `name.png` sRGB with straight alpha (coverage)."""
    write_exr(mi, folder / f"{name}.exr", rgba)
    alpha = rgba[..., 3:4]
    straight = np.where(alpha > 1e-6, rgba[..., :3] / np.maximum(alpha, 1e-6), 0.0)
    write_png(mi, folder / f"{name}.png", np.concatenate([linear_to_srgb(straight), alpha], -1))


def write_ply(path, v, f):
    with open(path, "wb") as out:
        out.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\n"
                   f"property float y\nproperty float z\nelement face {len(f)}\nproperty list uchar int vertex_indices\n"
                   "end_header\n").encode())
        out.write(v.astype("<f4").tobytes())
        rec = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", (3,))])
        rec["n"], rec["i"] = 3, f
        out.write(rec.tobytes())


def transforms(frames, prefix, res, fov_deg, extra=None):
    focal = 0.5 * res / math.tan(0.5 * math.radians(fov_deg))
    doc = {"camera_angle_x": math.radians(fov_deg), "fl_x": focal, "fl_y": focal, "cx": res / 2, "cy": res / 2,
           "w": res, "h": res,
           "frames": [{"file_path": f"./{prefix}/r_{i}", "transform_matrix": m.tolist()} for i, m in enumerate(frames)]}
    doc.update(extra or {})
    return doc


def make_object(mi, name, args, root):
    shape_fn, material_fn, rotation, what = OBJECTS[name]
    t0 = time.time()
    v, f = shape_fn()
    v = normalise(v)
    f = outward(v, f)
    params = material_fn(v)
    truth = ground_truth_maps(params)
    mesh_attrs = {k: x for k, x in params.items() if k != "specular"}
    mesh_attrs.update({k: x for k, x in truth.items() if k != "roughness"})
    mesh_attrs["roughness_cover"] = np.stack([truth["roughness"], np.ones(len(v)), np.zeros(len(v))], 1)

    env_w, env_h = args.env_width, args.env_width // 2
    train_light = lambda d: sun_sky(rotate_z(d, rotation))  # noqa: E731
    relight_light = lambda d: studio(rotate_z(d, rotation + 90.0))  # noqa: E731
    env_err = check_envmap_mapping(mi, train_light, env_w, env_h)

    def scene(light, bsdf, integrator):
        return mi.load_dict({
            "type": "scene", "integrator": integrator,
            "emitter": {"type": "envmap", "bitmap": mi.Bitmap(mitsuba_map(light, env_w, env_h)),
                        "to_world": mi.ScalarTransform4f(ENVMAP_TO_WORLD)},
            "object": build_mesh(mi, v, f, mesh_attrs, bsdf),
        })

    path = {"type": "path", "max_depth": args.max_depth, "hide_emitters": True}
    lit = scene(train_light, principled(params["specular"][0]), path)
    relit = scene(relight_light, principled(params["specular"][0]), path)
    aov = {"type": "aov", "aovs": "a:albedo,n:sh_normal,p:position"}
    gt_scenes = {k: scene(train_light, {"type": "diffuse", "reflectance": attr(k)}, aov)
                 for k in ("diffuse_albedo", "specular_albedo", "roughness_cover")}

    out = root / name
    tmp = root / f".{name}.partial"
    shutil.rmtree(tmp, ignore_errors=True)
    for sub in ("train", "test", "test_relight", "gt/test"):
        (tmp / sub).mkdir(parents=True)
    res, fov = args.resolution, args.fov
    train_cams = spiral_cameras(args.views, 0.0)
    test_cams = spiral_cameras(args.test_views, 1.234)

    seed = args.seed * 100003
    for i, c2w in enumerate(train_cams):
        write_view(mi, tmp / "train", f"r_{i}", render(mi, lit, sensor(mi, c2w, res, fov, args.spp, seed + i),
                                                      args.spp, seed + i))
    t_train = time.time() - t0
    cam_err = []
    depth_max = []
    for i, c2w in enumerate(test_cams):
        s = seed + 50000 + i
        write_view(mi, tmp / "test", f"r_{i}", render(mi, lit, sensor(mi, c2w, res, fov, args.test_spp, s),
                                                     args.test_spp, s))
        write_view(mi, tmp / "test_relight", f"r_{i}",
                   render(mi, relit, sensor(mi, c2w, res, fov, args.test_spp, s), args.test_spp, s))
        # The AOV passes share one seed, so their samples hit the same points and one coverage serves all three.
        g = {k: render(mi, sc, sensor(mi, c2w, res, fov, args.aov_spp, 7 + i), args.aov_spp, 7 + i)
             for k, sc in gt_scenes.items()}
        # Channels: a (albedo, 3), n (shading normal, 3), p (position, 3); a miss adds zeros.
        rc = g["roughness_cover"][..., 0:3]
        cover = rc[..., 1]
        hit = cover > 1e-4
        inv = np.where(hit, 1.0 / np.maximum(cover, 1e-4), 0.0)[..., None]
        mask = (cover >= 0.5).astype(np.float32)
        maps = {
            "diffuse_albedo": g["diffuse_albedo"][..., 0:3] * inv,
            "specular_albedo": g["specular_albedo"][..., 0:3] * inv,
            "roughness": np.repeat(rc[..., :1] * inv, 3, -1),
        }
        nrm = g["roughness_cover"][..., 3:6]
        nrm = nrm / np.maximum(np.linalg.norm(nrm, axis=-1, keepdims=True), 1e-9)
        pos = g["roughness_cover"][..., 6:9] * inv
        cam_err.append(check_cameras(pos, cover, c2w, res, fov))
        fwd = -c2w[:3, 2]
        depth = np.where(hit, (pos - c2w[:3, 3]) @ fwd, 0.0)
        depth_max.append(float(depth.max()))
        k = f"{i:03d}"
        for m, img in maps.items():
            write_exr(mi, tmp / "gt/test" / f"{k}_{m}.exr", img)
            write_png(mi, tmp / "gt/test" / f"{k}_{m}.png", img if m == "roughness" else linear_to_srgb(img))
        write_exr(mi, tmp / "gt/test" / f"{k}_normal.exr", nrm)
        write_png(mi, tmp / "gt/test" / f"{k}_normal.png", np.where(hit[..., None], 0.5 * (nrm + 1), 0.0))
        write_exr(mi, tmp / "gt/test" / f"{k}_depth.exr", np.repeat(depth[..., None], 3, -1))
        write_png16(mi, tmp / "gt/test" / f"{k}_depth.png", depth / max(depth.max(), 1e-9))
        write_exr(mi, tmp / "gt/test" / f"{k}_mask.exr", np.repeat(mask[..., None], 3, -1))
        write_png(mi, tmp / "gt/test" / f"{k}_mask.png", mask)
    t_total = time.time() - t0

    write_ply(tmp / "gt/mesh.ply", v, f)
    write_exr(mi, tmp / "gt/env_train.exr", project_map(train_light, env_w, env_h))
    write_exr(mi, tmp / "gt/env_relight.exr", project_map(relight_light, env_w, env_h))
    (tmp / "transforms_train.json").write_text(json.dumps(transforms(train_cams, "train", res, fov), indent=1))
    (tmp / "transforms_test.json").write_text(json.dumps(transforms(test_cams, "test", res, fov), indent=1))
    (tmp / "transforms_test_relight.json").write_text(json.dumps(
        transforms(test_cams, "test_relight", res, fov, {"envmap": "gt/env_relight.exr"}), indent=1))
    meta = {
        "renderer": f"Mitsuba {mi.__version__} ({args.variant}), principled BSDF, path tracer, max_depth "
                    f"{args.max_depth}, box filter",
        "object": name, "covers": what, "vertices": len(v), "faces": len(f),
        "material": {k: [float(np.min(x)), float(np.max(x))] for k, x in params.items()},
        "ground_truth": {"diffuse_albedo": "base_color * (1 - metallic), linear",
                         "specular_albedo": "F0 = lerp(0.08 * specular, base_color, metallic), linear RGB",
                         "roughness": "principled roughness r (GGX alpha = r^2)",
                         "normal": "world shading normal, mean over the pixel's hits, renormalised",
                         "depth": "along the optical axis, world units", "depth_png_max": depth_max,
                         "mask": "hit coverage >= 0.5"},
        "lighting": {"train": f"sun and sky (sun 38 deg up, about 1.5 deg wide), turned {rotation} deg about z",
                     "relight": f"studio (four soft lobes on 0.03 grey), turned {rotation + 90.0} deg about z",
                     "env_width": env_w},
        "cameras": {"views": args.views, "test_views": args.test_views, "resolution": res, "fov_deg": fov,
                    "radius": 3.5, "elevation_deg": [-15, 65]},
        "spp": {"train": args.spp, "test": args.test_spp, "ground_truth_maps": args.aov_spp},
        "checks": {"envmap_median_relative_error": env_err, "camera_reprojection_median_px": float(np.median(cam_err))},
        "seconds": {"train_views": round(t_train, 1), "total": round(t_total, 1)},
        "threads": os.cpu_count(),
    }
    (tmp / "metadata.json").write_text(json.dumps(meta, indent=1))
    shutil.rmtree(out, ignore_errors=True)
    tmp.rename(out)
    print(f"{name}: {len(v)} vertices, {t_total:.0f} s, envmap check {env_err:.4f}, "
          f"reprojection {np.median(cam_err):.3f} px -> {out}", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, type=Path, help="folder for one sub-folder per object")
    ap.add_argument("--objects", default=",".join(OBJECTS), help=f"comma-separated, of: {', '.join(OBJECTS)}")
    ap.add_argument("--views", type=int, default=60)
    ap.add_argument("--test-views", type=int, default=20)
    ap.add_argument("--resolution", type=int, default=256)
    ap.add_argument("--fov", type=float, default=40.0, help="horizontal field of view, degrees")
    ap.add_argument("--spp", type=int, default=128, help="samples per pixel of the training views")
    ap.add_argument("--test-spp", type=int, default=256, help="samples per pixel of the test and relit views")
    ap.add_argument("--aov-spp", type=int, default=32, help="samples per pixel of the ground-truth maps")
    ap.add_argument("--max-depth", type=int, default=8)
    ap.add_argument("--env-width", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--variant", default="llvm_ad_rgb", help="Mitsuba variant (scalar_rgb works without LLVM)")
    args = ap.parse_args()
    try:
        import mitsuba as mi
    except ImportError:
        sys.exit("mitsuba_scenes.py: needs Mitsuba 3: pip install mitsuba")
    try:
        mi.set_variant(args.variant)
    except Exception as e:  # noqa: BLE001 - Mitsuba raises plain exceptions for a missing LLVM
        sys.exit(f"mitsuba_scenes.py: variant {args.variant} is not available ({e}); install libllvm19 or use "
                 "--variant scalar_rgb")
    names = [n for n in args.objects.split(",") if n]
    unknown = [n for n in names if n not in OBJECTS]
    if unknown:
        sys.exit(f"mitsuba_scenes.py: unknown object(s) {', '.join(unknown)}; known: {', '.join(OBJECTS)}")
    args.out.mkdir(parents=True, exist_ok=True)
    for n in names:
        make_object(mi, n, args, args.out)


if __name__ == "__main__":
    main()
