"""examples/linearize.py: A, B, C, D of the plant from the FMU's directional derivatives agree
with central finite differences, and the eigenvalues with them."""

import sys

import numpy as np
import pytest

from conftest import REPO_ROOT, fmu_path, load_model

sys.path.insert(0, str(REPO_ROOT / "examples"))


def test_linearize_matches_finite_differences():
    if not load_model("UR10e_Dynamics").md.modelExchange.providesDirectionalDerivative:
        pytest.skip("UR10e_Dynamics provides no directional derivatives yet (its Jacobian is "
                    "the dynamics derivatives' work, issue 19)")
    import linearize
    q = np.array([0.2, -1.2, 1.4, -1.8, -1.57, 0.3])
    qd = np.array([0.1, 0.5, -0.3, 0.2, 0.0, -0.4])
    exact, fd = linearize.linearize(str(fmu_path("UR10e_Dynamics")), q, qd, np.zeros(6))
    for name, m, f in zip("ABCD", exact, fd):
        scale = max(1.0, np.abs(m).max())
        assert np.abs(m - f).max() <= 1e-6 * scale, name
    A = exact[0]
    assert np.array_equal(A[:6, 6:], np.eye(6)) and not A[:6, :6].any()
    ev, ev_fd = np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(np.linalg.eigvals(fd[0]))
    assert np.abs(ev - ev_fd).max() <= 1e-4 * max(1.0, np.abs(ev).max())
