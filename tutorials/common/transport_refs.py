"""Reference solutions of the species equation (PHYSICS.md §4, V4, V5; the seed's future-work reactions)."""
import numpy as np
from scipy.special import erf, erfc


def slab(z, t, D, z1, z2, C0=1.0, L=None, images=3):
    """V4: C = C0/2 [erf((z - z1)/sqrt(4Dt)) - erf((z - z2)/sqrt(4Dt))], summed over the periodic images
    of a domain of length L (None: infinite)."""
    s = np.sqrt(4 * D * t)
    shifts = [0.0] if L is None else [k * L for k in range(-images, images + 1)]
    return sum(0.5 * C0 * (erf((z - z1 - a) / s) - erf((z - z2 - a) / s)) for a in shifts)


def bateman(t, lambdas, C0=1.0):
    """V5: members of a decay chain 1 -> 2 -> ... started from C0 of member 1 (Bateman 1910); distinct lambdas.
    The last member may be stable (lambda 0). Returns one array per member."""
    return generalised_bateman(np.asarray(t, float), list(lambdas), list(lambdas), C0)


def generalised_bateman(t, feed, loss, C0=1.0):
    """dC_n/dt = -loss_n C_n + feed_{n-1} C_{n-1}, C_1(0) = C0, others 0 (loss values distinct)."""
    out = []
    for n in range(len(loss)):
        coef = C0 * np.prod(feed[:n])
        total = 0.0
        for i in range(n + 1):
            den = np.prod([loss[j] - loss[i] for j in range(n + 1) if j != i])
            total = total + np.exp(-loss[i] * t) / den
        out.append(coef * total)
    return out


def chain_on_slab(z, t, lambdas, Ds, z1, z2, L, C0=1.0, modes=4000):
    """A decay chain whose first member starts as a slab (V4) in a periodic domain of length L, each member
    with its own D: every Fourier mode k follows the chain with losses lambda_n + D_n k^2 (exact)."""
    k = 2 * np.pi * np.arange(0, modes + 1) / L
    # Fourier cosine/sine coefficients of the slab indicator
    a0 = (z2 - z1) / L
    kk = k[1:]
    an = (np.sin(kk * (z2)) - np.sin(kk * z1)) / (np.pi * np.arange(1, modes + 1))
    bn = -(np.cos(kk * z2) - np.cos(kk * z1)) / (np.pi * np.arange(1, modes + 1))
    z = np.asarray(z, float)
    result = [np.zeros_like(z) for _ in lambdas]
    for idx, kv in enumerate(k):
        loss = [lam + D * kv * kv for lam, D in zip(lambdas, Ds)]
        # distinct losses are needed by the closed form; nudge exact ties (k = 0 with equal lambdas)
        for a in range(len(loss)):
            for b in range(a):
                if abs(loss[a] - loss[b]) < 1e-12 * max(1.0, abs(loss[a])):
                    loss[a] += 1e-9 * max(1.0, abs(loss[a]))
        amps = generalised_bateman(t, list(lambdas), loss, 1.0)
        if idx == 0:
            shape = a0 * np.ones_like(z)
        else:
            shape = an[idx - 1] * np.cos(kv * z) + bn[idx - 1] * np.sin(kv * z)
        for n in range(len(lambdas)):
            result[n] += C0 * amps[n] * shape
    return result


def two_media(x, t, D1, D2, C0=1.0):
    """Diffusion across the plane x = 0 between media of diffusivity D1 (x < 0, initially C0) and D2
    (x > 0, initially 0), with continuous C and flux D dC/dx (Crank, The Mathematics of Diffusion, §7.3):
      x < 0: C = C0 [1 - A erfc(-x / 2 sqrt(D1 t))],  x > 0: C = C0 B erfc(x / 2 sqrt(D2 t)),
      A = sqrt(D2) / (sqrt(D1) + sqrt(D2)), B = 1 - A."""
    x = np.asarray(x, float)
    A = np.sqrt(D2) / (np.sqrt(D1) + np.sqrt(D2))
    left = C0 * (1 - A * erfc(-x / (2 * np.sqrt(D1 * t))))
    right = C0 * (1 - A) * erfc(x / (2 * np.sqrt(D2 * t)))
    return np.where(x < 0, left, right)


def bimolecular(t, k, CA0, CB0):
    """Well-mixed A + B -> P at rate k C_A C_B: (C_A, C_B, C_P). Equal starts give 1/C - 1/C0 = k t."""
    t = np.asarray(t, float)
    if abs(CA0 - CB0) < 1e-15 * max(CA0, CB0):
        CA = CA0 / (1 + k * CA0 * t)
        return CA, CA.copy(), CA0 - CA
    d = CB0 - CA0
    CA = d * CA0 / (CB0 * np.exp(d * k * t) - CA0)
    return CA, CA + d, CA0 - CA


def reaction_diffusion_1d(x0, L, cells, c_init, D, k, times):
    """A + B -> P with diffusion on a periodic line [x0, x0 + L) (finite volumes, method of lines, tight
    tolerances): the reference for the mixing front. c_init(x) -> (A, B, P) arrays; D = (D_A, D_B, D_P).
    Returns (x, {t: (A, B, P)})."""
    from scipy.integrate import solve_ivp

    dx = L / cells
    x = x0 + (np.arange(cells) + 0.5) * dx
    A, B, P = c_init(x)
    D = np.asarray(D, float)

    def rhs(_, y):
        c = y.reshape(3, cells)
        lap = (np.roll(c, 1, axis=1) - 2 * c + np.roll(c, -1, axis=1)) / dx**2
        r = k * c[0] * c[1]
        return (D[:, None] * lap + np.array([-r, -r, r])).ravel()

    sol = solve_ivp(rhs, (0, max(times)), np.concatenate([A, B, P]), t_eval=sorted(times), method="RK45",
                    rtol=1e-8, atol=1e-10)
    return x, {float(t): sol.y[:, i].reshape(3, cells) for i, t in enumerate(sol.t)}
