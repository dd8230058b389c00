"""The main loop's fixed steps: a slow frame never makes the game spiral."""

from game.app import MAX_STEPS_PER_FRAME, FixedSteps


def test_one_step_per_sixtieth_of_a_second():
    clock = FixedSteps()
    assert [clock.advance(1 / 60) for _ in range(5)] == [1] * 5


def test_a_fast_frame_waits_for_enough_time():
    clock = FixedSteps()
    assert clock.advance(0.008) == 0
    assert clock.advance(0.009) == 1
    assert 0 <= clock.accumulator < clock.dt  # what is left waits for the next frame


def test_a_slow_frame_is_capped_and_its_backlog_dropped():
    clock = FixedSteps()
    assert clock.advance(0.2) == MAX_STEPS_PER_FRAME
    assert clock.accumulator == 0.0 and clock.dropped > 0.1
    assert clock.advance(1 / 60) == 1  # no catching up afterwards


def test_a_huge_gap_counts_as_a_quarter_second():
    clock = FixedSteps(max_steps=100)
    assert clock.advance(30.0) == 15


def test_the_loop_steps_at_the_physics_frame_rate():
    from game.physics import FRAME_DT as PHYSICS_DT

    assert FixedSteps().dt == PHYSICS_DT
