"""Case files and measurements of the pairwise-force calibration: static drops (Young-Laplace) and
sessile drops (contact angle). Used by calibrate.py; each function returns plain numbers."""
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, series  # noqa: E402

# Continuum coefficients of sigma = K (s_aa + s_bb - 2 s_ab)/2, K = c_D n^2 R^(D+2), and of the bulk
# virial pressure P = -v_D n^2 R^(D+1) s (solver/physics/pairwise_calibration.hpp).
C = {2: 0.0951356263, 3: 0.0847147857}
V = {2: 0.3033122419, 3: 0.2988773848}


def k_theory(dim, dp, h):
    x = 2 * h / dp
    return C[dim] * x ** (dim + 2) / dp ** (dim - 2)


def virial_pressure(dim, dp, h, s):
    x = 2 * h / dp
    return V[dim] * x ** (dim + 1) / dp ** (dim - 1) * s


def vec(v):
    return "[" + ", ".join(f"{x:.10g}" for x in v) + "]"


def two_fluids(a, b, dp, h_over_dp, rho, c0, nu, bg, s_like, s_unlike):
    """The [particles], [[phases]], [physics] and fluid [[pairwise]] tables both drop cases share: two
    phases of equal density and viscosity, like strength s_like, unlike strength s_unlike."""
    phases = "".join(f"""[[phases]]
name = "{n}"
rho0 = {rho}
c0 = {c0}
nu = {nu}
""" for n in (a, b))
    pairs = "".join(f"""[[pairwise]]
between = ["{x}", "{y}"]
strength = {s}
""" for x, y, s in ((a, a, s_like), (b, b, s_like), (a, b, s_unlike)))
    return f"""[particles]
dp = {dp}
h_over_dp = {h_over_dp}
{phases}[physics]
pressure_form = "colagrossi"
continuity_form = "colagrossi"
background_pressure = {bg:.10g}
{pairs}"""


def laplace_case(dim, dp, h_over_dp, radius, s_like, s_unlike, end, c0=2.5, nu=0.01, rho=1000.0, margin=16):
    """A drop of phase a (radius R) in phase b, periodic box of 2R + margin dp, no gravity."""
    n = math.ceil((2 * radius + margin * dp) / dp)
    L = n * dp
    h = h_over_dp * dp
    bg = 2 * virial_pressure(dim, dp, h, s_like)  # keeps the total pressure positive (no clumping)
    per = '["x", "y"]' if dim == 2 else '["x", "y", "z"]'
    return f"""[case]
dimension = {dim}
[domain]
min = {vec([0] * dim)}
max = {vec([L] * dim)}
periodic = {per}
{two_fluids("a", "b", dp, h_over_dp, rho, c0, nu, bg, s_like, s_unlike)}[[fluid]]
phase = "b"
box = {{ min = {vec([0] * dim)}, max = {vec([L] * dim)} }}
[[fluid]]
phase = "a"
sphere = {{ centre = {vec([L / 2] * dim)}, radius = {radius} }}
[time]
end = {end}
output_interval = {end / 20}
history_every = 1000
"""


def run(porosph, case_dir, text, threads=2, device="cpu"):
    os.makedirs(case_dir, exist_ok=True)
    with open(os.path.join(case_dir, "case.toml"), "w") as f:
        f.write(text)
    subprocess.run([porosph, "run", case_dir, "--threads", str(threads), "--device", device], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return os.path.join(case_dir, "out")


def laplace_jump(out_dir, dim, dp, h, t_from):
    """Mean EOS pressure inside (r < R - 2h) minus outside (r > R + 2h), averaged over the frames at
    t >= t_from; R from the drop's particle count (its volume). Also the largest speed at the end."""
    jumps, speed = [], 0.0
    for t, path in series(out_dir):
        if t < t_from:
            continue
        f = Frame(path)
        x = f.points[:, :dim]
        a = f["phase"] == 0
        centre = x[a].mean(axis=0)
        vol = a.sum() * dp**dim
        R = math.sqrt(vol / math.pi) if dim == 2 else (3 * vol / (4 * math.pi)) ** (1 / 3)
        r = np.linalg.norm(x - centre, axis=1)
        p = f["pressure"]
        jumps.append(p[a & (r < R - 2 * h)].mean() - p[~a & (r > R + 2 * h)].mean())
        speed = float(np.linalg.norm(f["velocity"], axis=1).max())
    return R, float(np.mean(jumps)), float(np.std(jumps)), speed


def sessile_case(dp, h_over_dp, radius, s_like, s_unlike, s_wb, s_nb, end, c0=2.5, nu=0.01, rho=1000.0, bg_factor=2.0):
    """2D: a half-disc of phase w (radius R) on the bottom wall of a box filled with phase n, periodic
    along x, walls below and above; no gravity. Starts at 90 degrees."""
    W = math.ceil((5 * radius + 8 * dp) / dp) * dp
    H = math.ceil((2 * radius + 8 * dp) / dp) * dp
    h = h_over_dp * dp
    layers = math.ceil(2 * h / dp)
    t = layers * dp
    bg = bg_factor * virial_pressure(2, dp, h, s_like)
    return f"""[case]
dimension = 2
[domain]
min = [0.0, {-t:.10g}]
max = [{W:.10g}, {H + t:.10g}]
periodic = ["x"]
{two_fluids("w", "n", dp, h_over_dp, rho, c0, nu, bg, s_like, s_unlike)}[[pairwise]]
between = ["w", "wall"]
strength = {s_wb}
[[pairwise]]
between = ["n", "wall"]
strength = {s_nb}
[[fluid]]
phase = "n"
box = {{ min = [0.0, 0.0], max = [{W:.10g}, {H:.10g}] }}
[[fluid]]
phase = "w"
sphere = {{ centre = [{W / 2:.10g}, 0.0], radius = {radius} }}
[[wall]]
name = "bottom"
group = "wall"
phase = "n"
plate = {{ axis = "y", at = 0.0, side = "below" }}
[[wall]]
name = "top"
group = "wall"
phase = "n"
plate = {{ axis = "y", at = {H:.10g}, side = "above" }}
[time]
end = {end}
output_interval = {end / 20}
history_every = 1000
"""


def cap_angle(area, height):
    """Contact angle of a 2D circular cap from its area and height: A / H^2 = (t - sin t cos t)/(1 - cos t)^2."""
    target = area / height**2
    lo, hi = 1e-3, math.pi - 1e-3  # the ratio decreases monotonically with the angle
    g = lambda t: (t - math.sin(t) * math.cos(t)) / (1 - math.cos(t)) ** 2 - target  # noqa: E731
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if g(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def sessile_angle(out_dir, dp, t_from):
    """Contact angle (degrees) of the w drop on the wall y = 0, averaged over frames at t >= t_from."""
    angles = []
    for t, path in series(out_dir):
        if t < t_from:
            continue
        f = Frame(path)
        w = f.fluid & (f["phase"] == 0)
        y = f.points[w, 1]
        area = w.sum() * dp * dp
        height = y.max() + 0.5 * dp
        angles.append(math.degrees(cap_angle(area, height)))
    return float(np.mean(angles)), float(np.std(angles))
