"""Steady two-layer channel flow (Bird, Stewart & Lightfoot 2006, example 2.5-1; PHYSICS.md V3)."""
import numpy as np


def two_layer(y, G, mu1, mu2, L):
    """u_x(y) between plates y = 0 and y = L, fluid I (mu1) below the interface y = L/2, fluid II (mu2)
    above, driven by G = -dp/dx. With x = y - L/2 and b = L/2 (BSL's form):
      u_I  = G b^2 / (2 mu1) [2 mu1/(mu1+mu2) + (mu1-mu2)/(mu1+mu2) x/b - (x/b)^2]
      u_II = G b^2 / (2 mu2) [2 mu2/(mu1+mu2) + (mu1-mu2)/(mu1+mu2) x/b - (x/b)^2]
    Velocity and shear stress are continuous at x = 0."""
    b = L / 2
    x = (np.asarray(y) - b) / b
    s = mu1 + mu2
    u1 = G * b**2 / (2 * mu1) * (2 * mu1 / s + (mu1 - mu2) / s * x - x**2)
    u2 = G * b**2 / (2 * mu2) * (2 * mu2 / s + (mu1 - mu2) / s * x - x**2)
    return np.where(x < 0, u1, u2)
