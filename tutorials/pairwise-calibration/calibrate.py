"""Calibration of the Tartakovsky-Meakin pairwise force (solver/physics/pairwise_calibration.hpp).

1. Young-Laplace: static drops of phase a in phase b (equal densities, s_aa = s_bb = s, s_ab = s/5) in
   2D (h/dp = 1.5, 2, 2.5) and 3D (h/dp = 1.5; --full-3d adds 2), radii 8 to 16 dp. The pressure jump
   is fitted as dp = sigma / R (2D) or 2 sigma / R (3D) + b over all radii but the largest; the
   factor C_D = sigma_fit / sigma_theory, sigma_theory = K_theory (s_aa + s_bb - 2 s_ab)/2, is what the
   solver multiplies its K by. The largest radius is held out: the fitted sigma must predict its jump.
2. Sessile drops (2D, h/dp = 2.5 and 3): a half-disc of w on a wall in n, with wall strengths from
   Young's law; the measured angle (from the cap's area and height) against the Young angle gives
   cos theta_measured = a + b cos theta_Young.

Writes laplace_2d.csv, laplace_3d.csv, sessile_2d.csv, calibration.json and calibration.png; exits
non-zero when a fit has R^2 < 0.99 or misses its held-out radius by more than 5 %.
--quick runs a small subset (a smoke test of the script, not a calibration)."""
import argparse
import csv
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import drops  # noqa: E402


def fit_laplace(rows, dim):
    x = np.array([1 / r["R"] for r in rows]) * (dim - 1)  # curvature: 1/R (2D), 2/R (3D)
    y = np.array([r["jump"] for r in rows])
    A = np.vstack([x, np.ones_like(x)]).T
    (sigma, b), *_ = np.linalg.lstsq(A, y, rcond=None)
    r2 = 1 - np.sum((A @ [sigma, b] - y) ** 2) / np.sum((y - y.mean()) ** 2) if len(y) > 2 else 1.0
    return float(sigma), float(b), float(r2)


def read_rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--porosph", required=True)
    ap.add_argument("--work", default="runs")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--refit", action="store_true", help="fit the committed csv files again, run nothing")
    ap.add_argument("--reuse", default="", help="comma-separated parts (2d, 3d, sessile) read from their csv files")
    ap.add_argument("--full-3d", action="store_true", help="3D drops at h/dp = 2 as well as 1.5 (about 3 times as long)")
    ap.add_argument("--full-sessile", action="store_true", help="sessile drops at h/dp = 3 as well as 2.5")
    ap.add_argument("--end-3d", type=float, default=4.0,
                    help="end time of the 3D drops (default 4 s; the jump is averaged over the second half)")
    ap.add_argument("--device", default="cpu", help="porosph backend: cpu (default) or cuda")
    a = ap.parse_args()
    s_like, s_unlike = 0.05, 0.01
    dp = 0.01
    result = {"s_like": s_like, "s_unlike": s_unlike, "laplace": {}, "sessile": {}}

    def timed(label, fn):
        t0 = time.time()
        out = fn()
        print(f"  {label}: {time.time() - t0:.0f} s", flush=True)
        return out

    # 1. Young-Laplace
    # the last radius of each list is held out of the fit
    # 3D: drops of 8 to 16 dp (R/h = 5 to 11 at h = 1.5 dp); the 5-8 dp drops tried first scattered by 8 %
    plan = {2: {1.5: [0.08, 0.10, 0.125, 0.16], 2.0: [0.08, 0.10, 0.125, 0.16], 2.5: [0.08, 0.10, 0.125, 0.16]},
            3: {1.5: [0.08, 0.10, 0.125, 0.16]}}
    if a.full_3d:
        plan[3][2.0] = [0.08, 0.10, 0.125, 0.16]
    if a.quick:
        plan = {2: {2.0: [0.08, 0.10, 0.125]}, 3: {}}
    ok = True
    reuse = set(a.reuse.split(",")) if a.reuse else set()
    if a.refit:
        reuse = {"2d", "3d", "sessile"}
    for dim, by_h in plan.items():
        # 3D strengths per unit length of the 2D ones (s [N] = s_2D [N/m] dp): the same pressures
        scale = dp if dim == 3 else 1.0
        path = f"laplace_{dim}d.csv"
        if f"{dim}d" in reuse:
            rows = read_rows(path) if os.path.exists(path) else []
        else:
            rows = []
            for hr, radii in by_h.items():
                h = hr * dp
                for R in radii:
                    end = (3.0 if R < 0.15 else 5.0) if dim == 2 else a.end_3d
                    case = drops.laplace_case(dim, dp, hr, R, s_like * scale, s_unlike * scale, end,
                                              margin=16 if dim == 2 else 10)
                    out = timed(f"{dim}D drop h/dp = {hr}, R = {R}",
                                lambda: drops.run(a.porosph, os.path.join(a.work, f"laplace{dim}d_h{hr}_R{R}"), case,
                                                  a.threads, a.device))
                    Rm, jump, sd, speed = drops.laplace_jump(out, dim, dp, h, end / 2)
                    sigma_th = drops.k_theory(dim, dp, h) * (2 * s_like - 2 * s_unlike) * scale / 2
                    rows.append({"dim": dim, "h_over_dp": hr, "R_set": R, "R": Rm, "jump": jump, "jump_std": sd,
                                 "max_speed": speed, "sigma_theory": sigma_th, "sigma_local": jump * Rm / (dim - 1)})
            if rows:
                with open(path, "w", newline="") as f:
                    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
                    w.writeheader()
                    w.writerows(rows)
        for hr in sorted({r["h_over_dp"] for r in rows}):
            sub = sorted([r for r in rows if r["h_over_dp"] == hr], key=lambda r: r["R"])
            fit, held = sub[:-1], sub[-1]
            slope, b, r2 = fit_laplace(fit, dim)
            # Young-Laplace has no intercept: the calibrated sigma is the least-squares slope through 0
            kappa = np.array([(dim - 1) / r["R"] for r in fit])
            jumps = np.array([r["jump"] for r in fit])
            sigma = float(kappa @ jumps / (kappa @ kappa))
            predicted = (dim - 1) * sigma / held["R"]
            err = held["jump"] / predicted - 1
            ok = ok and r2 >= 0.99 and abs(err) <= 0.05
            th = sub[0]["sigma_theory"]
            result["laplace"].setdefault(str(dim), {})[str(hr)] = {
                "sigma": sigma, "sigma_theory": th, "factor": sigma / th, "slope": slope, "intercept": b, "r2": r2,
                "fit_radii": [r["R"] for r in fit], "held_out_R": held["R"], "held_out_error": err}
            print(f"{dim}D h/dp = {hr}: sigma {sigma:.4f} (theory {th:.4f}, factor C_D = {sigma / th:.4f}); linear "
                  f"fit slope {slope:.4f}, intercept {b:.4f} Pa, R^2 {r2:.5f} over {len(fit)} radii; held-out R = "
                  f"{held['R']:.4f}: jump {held['jump']:.4f} Pa, predicted {predicted:.4f} Pa ({err:+.2%})",
                  flush=True)

    # 2. Sessile drops: s_ww = s_nn = s_like, s_wn = s_unlike, s_nb = (s_like + s_unlike)/2
    s_nb = 0.5 * (s_like + s_unlike)
    angles = [45, 60, 90, 120, 135] if not a.quick else [60]
    reuse_s = "sessile" in reuse and os.path.exists("sessile_2d.csv")
    srows = read_rows("sessile_2d.csv") if reuse_s else []
    for hr in ([2.5, 3.0] if a.full_sessile else [2.5] if not a.quick else [3.0]) if not reuse_s else []:
        for deg in angles:
            s_wb = s_nb + math.cos(math.radians(deg)) * (s_like - s_unlike)
            case = drops.sessile_case(dp, hr, 0.12, s_like, s_unlike, s_wb, s_nb, 4.0, nu=0.001)
            out = timed(f"sessile h/dp = {hr}, Young {deg}",
                        lambda: drops.run(a.porosph, os.path.join(a.work, f"sessile_h{hr}_{deg}"), case, a.threads,
                                              a.device))
            theta, sd = drops.sessile_angle(out, dp, 2.0)
            srows.append({"h_over_dp": hr, "theta_young": deg, "s_wb": s_wb, "s_nb": s_nb, "theta": theta,
                          "theta_std": sd})
            print(f"sessile h/dp = {hr}: Young {deg} -> measured {theta:.1f} +- {sd:.1f} degrees", flush=True)
    if srows and not reuse_s:
        with open("sessile_2d.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(srows[0].keys()))
            w.writeheader()
            w.writerows(srows)
    for hr in sorted({r["h_over_dp"] for r in srows}):
        sel = [r for r in srows if r["h_over_dp"] == hr]
        cy = np.cos(np.radians([r["theta_young"] for r in sel]))
        cm = np.cos(np.radians([r["theta"] for r in sel]))
        if len(sel) > 1:
            b, a0 = np.polyfit(cy, cm, 1)
        else:
            b, a0 = 1.0, float(cm[0] - cy[0])
        pred = np.degrees(np.arccos(np.clip(a0 + b * cy, -1, 1)))
        result["sessile"][str(hr)] = {"a": float(a0), "b": float(b),
                                      "max_fit_error_deg": float(np.max(np.abs(pred - [r["theta"] for r in sel])))}
        print(f"sessile h/dp = {hr}: cos theta = {a0:.4f} + {b:.4f} cos theta_Young "
              f"(largest angle error of the fit {result['sessile'][str(hr)]['max_fit_error_deg']:.1f} degrees)")
    with open("calibration.json", "w") as f:
        json.dump(result, f, indent=2)
    plot(result, srows)
    print("wrote laplace_2d.csv, laplace_3d.csv, sessile_2d.csv, calibration.json, calibration.png")
    return 0 if ok else 1


def plot(result, srows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for k, dim in enumerate((2, 3)):
        path = f"laplace_{dim}d.csv"
        if not os.path.exists(path) or str(dim) not in result["laplace"]:
            continue
        with open(path) as f:
            rows = [{key: float(v) for key, v in r.items()} for r in csv.DictReader(f)]
        for hr, fit in result["laplace"][str(dim)].items():
            sel = [r for r in rows if abs(r["h_over_dp"] - float(hr)) < 1e-9]
            sel = sorted(sel, key=lambda r: r["R"])
            x = np.array([(dim - 1) / r["R"] for r in sel])
            (line,) = ax[k].plot(x, [r["jump"] for r in sel], "o", label=f"h/dp = {hr} (C_D {fit['factor']:.3f})")
            xs = np.linspace(0, x.max() * 1.05, 10)
            ax[k].plot(xs, fit["sigma"] * xs, "-", color=line.get_color(), lw=0.8)
            ax[k].plot(x[-1:], [sel[-1]["jump"]], "x", color="k", ms=8)
        ax[k].set_xlabel("curvature " + ("1/R" if dim == 2 else "2/R") + " [1/m]")
        ax[k].set_ylabel("pressure jump [Pa]")
        ax[k].set_title(f"{dim}D Young-Laplace (x: held out)")
        ax[k].legend(fontsize=7)
    for hr in sorted({r["h_over_dp"] for r in srows}):
        sel = [r for r in srows if r["h_over_dp"] == hr]
        ax[2].errorbar([r["theta_young"] for r in sel], [r["theta"] for r in sel], [r["theta_std"] for r in sel],
                       fmt="o", label=f"h/dp = {hr}")
    ax[2].plot([0, 180], [0, 180], "k:", lw=0.8)
    ax[2].set_xlabel("Young angle from the strengths [deg]")
    ax[2].set_ylabel("measured contact angle [deg]")
    ax[2].set_title("2D sessile drops")
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("calibration.png", dpi=120)


if __name__ == "__main__":
    sys.exit(main())
