"""granseg.reference_state: the mu0-free part of the chain the simulator uses.

References: the printed contact values (7.2) (Carnahan-Starling) and (7.3) (tracer limit
of BMCSL), Henderson's chi and the Jenkins-Mancini chi0 for disks, typed here from their
published forms; and the defining balance gamma zeta0* = M zeta* (n4.1).
"""
import math

import pytest

from granseg.reference_state import reference_state


def _chi_printed(d, phi, omega):
    w = omega / (1 + omega)
    if d == 3:
        return ((1 - phi / 2) / (1 - phi) ** 3,
                1 / (1 - phi) + 3 * w * phi / (1 - phi) ** 2 + 2 * w**2 * phi**2 / (1 - phi) ** 3)
    return (1 - 7 * phi / 16) / (1 - phi) ** 2, 1 / (1 - phi) + 9 * w * phi / (8 * (1 - phi) ** 2)


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("M, omega, phi, alpha", [(0.125, 2, 0.2, 0.5), (2, 0.5, 0.4, 0.9), (1, 1, 0.0, 1.0)])
def test_reference_state(d, M, omega, phi, alpha):
    s = reference_state(d, M, omega, phi, alpha)
    chi, chi0 = _chi_printed(d, phi, omega)
    assert s.chi == pytest.approx(chi, rel=1e-14)
    assert s.chi0 == pytest.approx(chi0, rel=1e-14)
    # zeta* = sqrt(2) pi^((d-1)/2)/(d Gamma(d/2)) chi (1 - alpha^2)   (n5)
    zeta = math.sqrt(2) * math.pi ** ((d - 1) / 2) / (d * math.gamma(d / 2)) * chi * (1 - alpha**2)
    assert s.zeta_star == pytest.approx(zeta, rel=1e-13, abs=1e-15)
    assert s.gamma * s.zeta0_star == pytest.approx(M * s.zeta_star, rel=1e-10, abs=1e-13)  # (n4.1)
    if M == 1 and omega == 1:
        assert s.gamma == pytest.approx(1.0, rel=1e-12)


def test_reference_state_bad_input():
    with pytest.raises(ValueError, match="alpha"):
        reference_state(3, 1, 1, 0.1, 1.5)
