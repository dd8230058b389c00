"""What the frame's posing keeps or shares to cost less (issue 16's render CPU target), held to
the plain answer: bodies posed together get each one's own bones, and a flag's pole row is
kept only while the nodes it stands under stay where they were."""

import numpy as np
import pytest

from game.frame import KickerView
from game.physics.keeper import PART_NAMES
from game.render.bodies import kicker_parts
from game.render.skinning import bodies_bones, bone_matrices


def _keeper_capsules(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    caps = rng.normal(size=(len(PART_NAMES), 7))
    caps[:, 6] = rng.uniform(0.05, 0.25, len(PART_NAMES))
    return caps


def test_bodies_posed_together_get_the_bones_each_gets_alone():
    kicker, names = kicker_parts(KickerView((0.4, 0.0, 11.0), 0.3, 0.62))
    keeper = _keeper_capsules(3)
    rest = np.linspace(0.5, 2.5, len(names))  # the kicker's mesh made for other lengths
    bodies = [(keeper, PART_NAMES, (0.0, 0.0, 1.0), None),
              (kicker, names, (0.3, 0.0, -0.95), rest),
              (_keeper_capsules(4), PART_NAMES, (0.0, 0.0, 1.0), None)]
    together = bodies_bones(bodies)
    assert [len(b) for b in together] == [2 * len(PART_NAMES), 2 * len(names),
                                          2 * len(PART_NAMES)]
    for body, bones in zip(bodies, together, strict=True):
        assert np.array_equal(bones, bodies_bones([body])[0])
    # each body is scaled by its own torso: the kicker's torso radius, not the keeper's
    torso = names.index("torso")
    assert np.allclose(np.linalg.norm(together[1][0, :3, 0]), kicker[torso, 6])
    assert np.array_equal(together[1], bone_matrices(kicker, names, (0.3, 0.0, -0.95), rest))


@pytest.mark.gl
def test_a_flag_pole_row_is_kept_while_its_pins_stay_and_moves_with_them(renderer):
    from game.frame import Frame
    from game.testing import samples

    flag = samples.flag_cloth("flag_pole_test", "titan", -9.5, -3.0, 0.0, sign=-1.0)
    frame = Frame(scene="match", camera=samples.sample_frame("match", 0.0).camera,
                  cloths=[flag])
    first = renderer.cloth.pole_rows(frame)[0]
    pinned = np.isclose(flag.positions[:, 0], -9.5)  # the edge on the pole
    flag.positions[~pinned, 2] += 0.05  # the fly waves: only the pins have never moved
    waved = renderer.cloth.pole_rows(frame)[0]
    again = renderer.cloth.pole_rows(frame)[0]
    assert again is waved  # nothing under the pole moved: the same row, not made again
    assert np.allclose(waved[0, [0, 2]], (-9.5, -3.0), atol=1e-6)
    flag.positions[pinned, 0] += 0.5  # the pole itself moved (a test, or a new flag)
    moved = renderer.cloth.pole_rows(frame)[0]
    assert moved is not waved
    assert moved[0, 0] == pytest.approx(first[0, 0] + 0.5, abs=1e-5)
