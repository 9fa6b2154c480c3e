"""The Jenkins-Richman closure of granflux written in numpy (Henderson chi), for granflux.PythonClosure.

kappa and zeta as in the paper's Eq. (8): with r = (1 + alpha)/2 and s = sqrt(T/pi),
    kappa = [k (2 + 3 phi chi r) + 8 phi^2 chi r / pi] s,  k = (2 + 3 phi chi r^2 (4r - 3)) / (r chi (17 - 15 r)),
    zeta  = -16 (1 - alpha^2) phi^2 chi s^3,   p = n T (1 + (1 + alpha) phi chi);
mu is the first-Sonine Enskog mu with a2 = 0 and zeta* left out of the denominators (granflux's
"reconstructed" mu, see docs/design.md, closures).
"""
import numpy as np


def area_fraction(n):
    return np.pi * n / 4.0


def chi(phi):
    return (1.0 - 7.0 * phi / 16.0) / (1.0 - phi) ** 2


def dlog_chi(phi):
    return -(7.0 / 16.0) / (1.0 - 7.0 * phi / 16.0) + 2.0 / (1.0 - phi)


def kappa(n, T, alpha):
    phi = area_fraction(n)
    c = chi(phi)
    r = (1.0 + alpha) / 2.0
    k = (2.0 + 3.0 * phi * c * r * r * (4.0 * r - 3.0)) / (r * c * (17.0 - 15.0 * r))
    return (k * (2.0 + 3.0 * phi * c * r) + 8.0 * phi * phi * c * r / np.pi) * np.sqrt(T / np.pi)


def mu(n, T, alpha):
    phi = area_fraction(n)
    c, dlc = chi(phi), dlog_chi(phi)
    eps = 1.0 - alpha * alpha
    zeta_star = 0.5 * c * eps
    nu = 0.5 * c * (1.0 + alpha) * (0.5 + 15.0 / 8.0 * (1.0 - alpha))
    kappa_k = 0.5 * (1.0 + 3.0 / 8.0 * phi * c * (1.0 + alpha) ** 2 * (2.0 * alpha - 1.0)) / nu
    enhancement = 1.0 + 0.75 * phi * c * (1.0 + alpha)
    b_mu = (1.0 + phi * dlc) * zeta_star * kappa_k - 3.0 / 8.0 * phi * c * (1.0 + 0.5 * phi * dlc) * (1.0 + alpha) * (
        alpha * (1.0 - alpha))
    mu_reduced = b_mu / nu * enhancement
    return T * 2.0 * np.sqrt(T / np.pi) / n * mu_reduced


def zeta(n, T, alpha):
    phi = area_fraction(n)
    return -16.0 * (1.0 - alpha * alpha) * phi * phi * chi(phi) * np.sqrt(T / np.pi) ** 3


def pressure(n, T, alpha):
    phi = area_fraction(n)
    return n * T * (1.0 + (1.0 + alpha) * phi * chi(phi))
