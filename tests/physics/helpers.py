"""Small builders shared by the physics tests."""

from __future__ import annotations

import numpy as np

from game.physics import kernels as K
from game.physics.cloth import Cloth
from game.physics.world import run_cloth


def cloth_params(gravity: float = 9.81, iterations: int = 1,
                 wind: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """The parameter vector cloth_frame reads (the match-only entries stay zero)."""
    prm = np.zeros(K.N_PARAMS)
    prm[K.P_GRAVITY] = gravity
    prm[K.P_ITERATIONS] = iterations
    prm[K.P_PROVOT_VEL] = 1.0
    prm[K.P_WIND:K.P_WIND + 3] = wind
    prm[K.P_TOLERANCE] = 1e-7  # run every round asked for (the tests measure convergence)
    return prm


def advance(cloth: Cloth, prm: np.ndarray, substeps: int, dt: float) -> np.ndarray:
    """Run substeps in one kernel call; returns the stats vector."""
    stats = np.zeros(K.N_STATS)
    run_cloth(cloth, prm, substeps, dt, stats)
    return stats
