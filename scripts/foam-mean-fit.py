#!/usr/bin/env python3
# The mean cover of shaders/foam.glsl's foam_mass pattern (the value a distant pixel fades to)
# against the fit in the shader, per vertex foam amount, over many random pattern points:
#   python3 scripts/foam-mean-fit.py
# Rerun after changing foam_mass's constants and refit `mean` there. Value noise with a random
# table stands for the shader's hash (the same distribution); the flat plane's streak (0.6) and
# the near pattern (the fine octave not faded, the rim 0.1 wide) are assumed.
import math
import random

random.seed(1)
TABLE = [random.random() for _ in range(1 << 16)]


def cell_hash(x, y):
    return TABLE[(x * 73856093 ^ y * 19349663) & 0xFFFF]


def value_noise(x, y):
    cx, cy = math.floor(x), math.floor(y)
    fx, fy = x - cx, y - cy
    sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    a, b = cell_hash(cx, cy), cell_hash(cx + 1, cy)
    d, e = cell_hash(cx, cy + 1), cell_hash(cx + 1, cy + 1)
    return (a + (b - a) * sx) * (1 - sy) + (d + (e - d) * sx) * sy


def smoothstep(lo, hi, x):
    t = min(max((x - lo) / (hi - lo), 0.0), 1.0)
    return t * t * (3 - 2 * t)


STREAK, SOFT = 0.6, 0.1
samples = []
for _ in range(60000):
    qx, qy = random.random() * 500, random.random() * 500
    patches = value_noise(qx * 0.21 + 5, qy * 0.21 + 5)
    wx, wy = qx + 2.4 * (patches - 0.5), qy + 1.3 * (patches - 0.5)
    ux, uy = wx * STREAK, wy
    body = value_noise(ux, uy)
    fine = value_noise(1.6 * ux - 1.2 * uy + 1.7 * body, 1.2 * ux + 1.6 * uy + 1.7 * body)
    samples.append((patches, 0.6 * body + 0.4 * fine))

print("amount  pattern_mean  shader_fit")
for amount in [0.12, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]:
    total = 0.0
    for patches, field in samples:
        cover = min(max((amount - 0.12) * (1.1 + 1.3 * patches), 0.0), 1.0)
        threshold = 0.92 - 0.7 * cover
        total += smoothstep(threshold - SOFT, threshold + SOFT, field)
    fit = 0.96 * smoothstep(0.19, 0.73, amount)
    print(f"{amount:6.2f}  {total / len(samples):12.3f}  {fit:10.3f}")
