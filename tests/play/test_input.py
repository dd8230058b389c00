"""Keys and gamepads to per-player actions, from events alone (no get_pressed())."""

import pygame
import pytest

from game.input.actions import Controls
from game.input.hub import InputHub
from game.settings import PLAYERS, defaults

from .helpers import key


@pytest.fixture
def hub():
    pygame.display.init()
    settings = defaults()
    return InputHub({p: settings.bindings(p) for p in PLAYERS})


def test_each_player_has_their_own_keys(hub):
    hub.handle(key("w"))
    hub.handle(key("left"))
    (p1, p2), system = hub.take()
    assert p1.held == {"up"} and p1.pressed == {"up"}
    assert p2.held == {"left"}
    (p1, p2), _ = hub.take()
    assert p1.held == {"up"} and p1.pressed == frozenset()  # a press counts once
    hub.handle(key("w", down=False))
    (p1, _), _ = hub.take()
    assert p1.held == frozenset()


def test_a_tap_shorter_than_a_step_is_not_lost(hub):
    hub.handle(key("left shift"))
    hub.handle(key("left shift", down=False))
    (p1, _), system = hub.take()
    assert "shoot" in p1.pressed and "shoot" in p1.held
    assert "confirm_any" in system


def test_system_keys_belong_to_nobody(hub):
    hub.handle(key("escape"))
    hub.handle(key("f5"))
    (p1, p2), system = hub.take()
    assert {"back", "reload"} <= system and not p1.held and not p2.held


def test_controls_pack_into_one_int_and_back():
    c = Controls(frozenset({"up", "shoot", "special"}), frozenset({"shoot"}))
    assert Controls.from_code(c.code) == c


def pad(kind, **fields):
    return pygame.event.Event(kind, **fields)


def test_a_gamepad_mixes_with_the_keyboard(hub):
    hub.pads[7] = 1  # a pad given to player 2 (as a JOYDEVICEADDED would)
    hub.handle(pad(pygame.JOYAXISMOTION, instance_id=7, axis=0, value=-0.9, joy=0))
    hub.handle(key("left"))
    (_, p2), system = hub.take()
    assert p2.held == {"left"} and "menu_left" in system
    hub.handle(pad(pygame.JOYAXISMOTION, instance_id=7, axis=0, value=0.0, joy=0))
    (_, p2), _ = hub.take()
    assert p2.held == {"left"}  # the keyboard still holds it
    hub.handle(key("left", down=False))
    hub.handle(pad(pygame.JOYBUTTONDOWN, instance_id=7, button=0, joy=0))
    hub.handle(pad(pygame.JOYHATMOTION, instance_id=7, hat=0, value=(1, 1), joy=0))
    (_, p2), _ = hub.take()
    assert p2.held == {"shoot", "right", "up"}


def test_unplugging_a_pad_lets_go_of_what_it_held(hub):
    hub.pads[3] = 0
    hub.handle(pad(pygame.JOYBUTTONDOWN, instance_id=3, button=0, joy=0))
    (p1, _), _ = hub.take()
    assert "shoot" in p1.held
    hub.handle(pad(pygame.JOYDEVICEREMOVED, instance_id=3))
    (p1, _), _ = hub.take()
    assert "shoot" not in p1.held and 3 not in hub.pads
    assert any("unplugged" in m for m in hub.messages)


def test_a_pad_that_cannot_be_opened_is_reported(hub):
    pygame.joystick.init()
    hub.handle(pad(pygame.JOYDEVICEADDED, device_index=pygame.joystick.get_count() + 5))
    assert hub.pads == {} and "could not be opened" in hub.messages[-1]


def test_events_from_an_unknown_pad_are_ignored(hub):
    hub.handle(pad(pygame.JOYBUTTONDOWN, instance_id=99, button=0, joy=0))
    (p1, p2), _ = hub.take()
    assert not p1.held and not p2.held


def test_a_script_that_is_not_utf8_names_the_file(tmp_path):
    from game.input import script

    path = tmp_path / "keys.txt"
    path.write_bytes(b"10 tap \xe9\n")
    with pytest.raises(script.ScriptError, match="keys.txt:1: the script is not UTF-8"):
        script.load(path)
