"""DSMC D0* against D0*[N] for every Sonine order: ``python -m tools.sonine_dsmc_gap``.

For each stored DSMC point (granseg/data/dsmc_paper_points.csv: d = 3, omega = 2, phi = 0.2)
prints DSMC/D0*[N] - 1 for N = 1 ... N_max at the theory gamma of (n4.1) (the paper's
comparison), the N_max gap in standard errors, and the N = 2 and N_max gaps at the measured
gamma (which separates the gamma error from the Sonine truncation). docs/findings/F11.md.
"""
from __future__ import annotations

import csv
from importlib import resources

import granseg
from granseg import chain


def main() -> int:
    mod = chain.kernels(3)
    orders = chain.orders(3)
    chi, dchi, chi0, dchi0, dmu0 = mod.closures(0.2, 2.0)
    path = resources.files("granseg") / "data" / "dsmc_paper_points.csv"
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    print("M      alpha  D0* DSMC            gap at theory gamma, N = " + " ".join(f"{n:>6}" for n in orders)
          + "   sigma   measured gamma: N=2, N_max")
    for r in rows:
        M, a = float(r["M"]), float(r["alpha"])
        x, e, g = float(r["D0_star"]), float(r["D0_star_err"]), float(r["gamma"])
        th = [granseg.coefficients(d=3, M=M, omega=2, phi=0.2, alpha=a, order=n).D0_star for n in orders]
        meas = [getattr(mod, f"transport_sonine{n}")(M, 2.0, 0.2, a, a, g, 0.0, chi, dchi, chi0, dchi0, dmu0)[0]
                for n in (2, orders[-1])]
        print(f"{M:<6g} {a:<6g} {x:.6f} ± {e:.6f}  " + " " * 22 + " ".join(f"{100 * (x / t - 1):+5.2f}%" for t in th)
              + f"  {(x - th[-1]) / e:+5.1f}   " + " ".join(f"{100 * (x / t - 1):+5.2f}%" for t in meas))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
