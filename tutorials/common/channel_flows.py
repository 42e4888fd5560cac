"""Analytic start-up solutions between parallel plates y = 0 and y = L (PHYSICS.md V1, V2)."""
import numpy as np


def poiseuille(y, t, F, nu, L, terms=400):
    """Morris et al. 1997 series: body force F along x, fluid at rest at t = 0, no-slip plates."""
    u = F / (2 * nu) * y * (L - y)
    for n in range(terms):
        k = 2 * n + 1
        u -= 4 * F * L**2 / (nu * np.pi**3 * k**3) * np.sin(np.pi * y * k / L) * np.exp(-(k**2) * np.pi**2 * nu * t / L**2)
    return u


def couette(y, t, V0, nu, L, terms=400):
    """Upper plate impulsively set moving at V0, lower plate fixed."""
    u = V0 * y / L
    for n in range(1, terms + 1):
        u += 2 * V0 / (n * np.pi) * (-1) ** n * np.sin(n * np.pi * y / L) * np.exp(-nu * n**2 * np.pi**2 * t / L**2)
    return u
