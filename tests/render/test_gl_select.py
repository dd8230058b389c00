"""Character select on real Mesa GL: a panel per player with his keeper to one scale, the intro
under the roster, and every string inside its box at 800x600 and 1920x1080."""

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from game.testing import samples

from .gl_frames import H, W, render

pytestmark = pytest.mark.gl

GREEN, MAGENTA = (0.1, 0.9, 0.1), (250, 20, 200)



def region(pixels, rect) -> np.ndarray:
    x0, y0, x1, y1 = (int(v) for v in rect)
    return pixels[y0:y1, x0:x1].reshape(-1, 3)


def green(px) -> np.ndarray:
    return (px[:, 1] > px[:, 0] + 60) & (px[:, 1] > px[:, 2] + 60)


def magenta(px) -> np.ndarray:
    return (px[:, 0] > 200) & (px[:, 2] > 150) & (px[:, 1] < 70)


def standing(height: float, colour=GREEN):
    from game.frame import BodyView
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody

    capsules = KeeperBody(KeeperSpec(height=height)).capsules.copy()
    return BodyView(capsules=capsules, names=PART_NAMES, primary=colour, secondary=colour)


def test_each_player_has_his_keeper_in_his_panel_and_the_intro_plays_under_the_roster(
        renderer):
    frame = samples.sample_frame("select", 1.0)
    frame.keepers[0].primary = GREEN  # a shirt no panel or flag has
    frame.video_view = SimpleNamespace(key="panel.mp4", image=np.full((90, 160, 3), MAGENTA,
                                                                      dtype=np.uint8),
                                       serial=1, placement="panel")
    pixels = render(renderer, frame)
    layout = renderer.select_layout
    p1, p2 = (region(pixels, r) for r in layout.bodies)
    assert green(p1).sum() > 100  # player 1's keeper stands in player 1's panel
    assert green(p2).sum() == 0  # and not in player 2's
    assert magenta(region(pixels, layout.video)).mean() > 0.8  # the intro fills its own box
    assert magenta(p1).sum() == 0 and magenta(p2).sum() == 0


def test_without_bodies_each_panel_shows_its_keepers_flag(renderer):
    frame = samples.sample_frame("select", 1.0)
    frame.keepers = []
    players = frame.menu.players
    frame.menu.players = (replace(players[0], character="blitz"),  # black and yellow
                          replace(players[1], character="frost"))  # blue and white
    pixels = render(renderer, frame)
    p1, p2 = (region(pixels, r) for r in renderer.select_layout.bodies)
    yellow = lambda px: (px[:, 0] > 180) & (px[:, 1] > 150) & (px[:, 2] < 90)  # noqa: E731
    assert yellow(p1).mean() > 0.2 and yellow(p2).mean() < 0.05


def test_keepers_stand_to_one_scale_so_heights_compare(renderer):
    """Blitz (1.72 m) beside Titan (2.04 m): the heads are as far above the ground line as the
    heights say, at the same pixels per metre the ruler uses."""
    from game.render import ui

    frame = samples.sample_frame("select", 1.0)
    frame.video_view = None
    short, tall = 1.72, 2.04
    frame.keepers = [standing(short), standing(tall)]
    drawn = render(renderer, frame)
    away = [replace(b, capsules=b.capsules + np.array([0, -50, 0, 0, -50, 0, 0]))
            for b in frame.keepers]  # out of the boxes: the same screen without the bodies
    frame.keepers = away
    empty = render(renderer, frame)
    tops = []
    for rect in renderer.select_layout.bodies:
        x0, y0, x1, y1 = (int(v) for v in rect)
        diff = np.abs(drawn[y0:y1, x0:x1] - empty[y0:y1, x0:x1]).max(axis=2) > 20
        rows = np.nonzero(diff.any(axis=1))[0]
        assert len(rows) > 20  # a body was drawn here
        tops.append(y0 + rows[0])
    ground, per_m = ui.body_scale(renderer.select_layout.bodies[0])
    assert ui.body_scale(renderer.select_layout.bodies[1]) == (ground, per_m)
    measured = [(ground - top) / per_m for top in tops]
    # the head's top is the body's height (physics makes it so) within a pixel or two
    assert measured[0] == pytest.approx(short, abs=2.5 / per_m)
    assert measured[1] == pytest.approx(tall, abs=2.5 / per_m)
    assert measured[1] / measured[0] == pytest.approx(tall / short, rel=0.03)
    assert tops[0] - tops[1] > 0.25 * per_m  # 0.32 m apart: plain to see


def labels_drawn(batch, monkeypatch) -> list[tuple[str, float, float, float, float]]:
    """Record every label the batch draws as (text, x0, y0, x1, y1) in pixels."""
    drawn = []
    plain = type(batch).label

    def label(self, text, x, y, size, colour=(1, 1, 1, 1), align="left", bold=False,
              shadow=True, *fit, **fitted):
        w, h = plain(self, text, x, y, size, colour, align, bold, shadow, *fit, **fitted)
        left = x - w / 2 if align == "center" else x - w if align == "right" else x
        drawn.append((text, left, y, left + w, y + h))
        return w, h

    monkeypatch.setattr(type(batch), "label", label)
    return drawn


def inside(box, outer, slack=1.0) -> bool:
    return (box[0] >= outer[0] - slack and box[1] >= outer[1] - slack
            and box[2] <= outer[2] + slack and box[3] <= outer[3] + slack)


def crosses(box, outer) -> bool:
    """Part inside and part outside: a string cut by its box's edge."""
    overlap = not (box[2] <= outer[0] or box[0] >= outer[2] or box[3] <= outer[1]
                   or box[1] >= outer[3])
    return overlap and not inside(box, outer)


LONG = "Maximilian the Immovable"  # 24 characters: the longest name content accepts


@pytest.mark.parametrize("size", [(800, 600), (1920, 1080), (2560, 1080), (3840, 2160)])
def test_every_select_string_stays_in_its_box(renderer, monkeypatch, size):
    from game.render import ui

    w, h = size
    frame = samples.sample_frame("select", 1.0)
    menu = frame.menu
    menu.items = (LONG,) + menu.items[1:]
    menu.footer = "data/characters/broken.yaml:3: name: a long reload message " * 3
    menu.players = tuple(replace(
        p, cursor=0, name=LONG, who="CPU normal", power="Twenty-four letters long",
        power_text="x" * 10 + " word" * 30, power_limit="10 uses a match, 120 s cooldown",
        description="One line shown under the name, as long as content allows it to be. " * 2,
        hint="Right Shift: lock   Right Ctrl: unlock   Left/Right: choose   more words")
        for p in menu.players)
    batch = renderer.ui
    drawn = labels_drawn(batch, monkeypatch)
    batch.begin(w, h)
    layout = ui.select_layout(batch, len(menu.items))
    ui.draw_select(batch, menu, layout, [None, None], True)
    batch.begin(W, H)  # nothing of this is drawn
    screen = (0, 0, w, h)
    boxes = [*layout.panels, layout.roster, layout.hints]
    assert {"Choose your keeper", LONG}.issubset({t for t, *_ in drawn})
    for text, *box in drawn:
        assert inside(box, screen), f"{text!r} leaves the {w}x{h} screen: {box}"
        for outer in boxes:
            assert not crosses(box, outer), f"{text!r} is cut by a box edge at {w}x{h}"
    for i, panel in enumerate(layout.panels):  # the long name shrank into its own panel
        names = [box for text, *box in drawn if text == LONG and inside(box, panel)]
        assert len(names) == 1, i


@pytest.mark.parametrize("size", [(800, 600), (1920, 1080)])
def test_settings_rows_and_the_hint_bar_stay_on_screen(renderer, monkeypatch, size):
    from game.frame import MenuView
    from game.render import ui
    from game.settings import DECLARATIONS, defaults
    from game.states.hints import menu_hints
    from game.states.settings_menu import row_label

    w, h = size
    values = defaults()
    rows = tuple(row_label(s, values[s.key]) for s in DECLARATIONS) + ("Save and back",)
    hints = menu_hints(values, side="change", pick="rebind", back="save and back")
    batch = renderer.ui
    drawn = labels_drawn(batch, monkeypatch)
    for selected in range(len(rows)):  # every row comes into view as the list scrolls
        batch.begin(w, h)
        ui.draw_menu(batch, MenuView(title="Settings", items=rows, selected=selected,
                                     hints=hints))
    batch.begin(W, H)
    shown = {text for text, *_ in drawn}
    assert set(rows) <= shown and hints in shown
    bar = (0, h - 30 * h / 720, w, h)
    for text, *box in drawn:
        assert inside(box, (0, 0, w, h)), f"{text!r} leaves the {w}x{h} screen"
        assert inside(box, bar) == (text == hints), f"{text!r} and the hint bar at {w}x{h}"
        assert not crosses(box, bar), f"{text!r} runs into the hint bar at {w}x{h}"


def test_the_preview_keeper_turns_and_stays_to_scale(renderer):
    """A second of character select's turn (TURN_RATE): the keeper's silhouette in his panel
    changes (his arms swing round toward and away from the camera) while his height in pixels
    stays his height at the panel's scale."""
    from game.frame import BodyLook
    from game.render import ui
    from game.states.select import TURN_RATE, turned

    look = BodyLook(shirt=GREEN, shorts=GREEN, socks=GREEN, gloves=GREEN, skin=GREEN,
                    hair_colour=GREEN, hair="bald")
    body = replace(standing(2.04), look=look)
    frame = samples.sample_frame("select", 1.0)
    frame.video_view = None
    masks, tops = [], []
    for seconds in (0.0, 1.0):
        keeper = turned(body, TURN_RATE * seconds)
        frame.keepers = [keeper, keeper]
        pixels = render(renderer, frame)
        x0, y0, x1, y1 = (int(v) for v in renderer.select_layout.bodies[0])
        mask = green(pixels[y0:y1, x0:x1].reshape(-1, 3)).reshape(y1 - y0, x1 - x0)
        assert mask.sum() > 300
        masks.append(mask)
        tops.append(y0 + np.nonzero(mask.any(axis=1))[0][0])
    iou = (masks[0] & masks[1]).sum() / (masks[0] | masks[1]).sum()
    assert iou < 0.95, round(float(iou), 3)  # 0.88 here after 1 s; 1.0 unturned
    ground, per_m = ui.body_scale(renderer.select_layout.bodies[0])
    assert abs(tops[0] - tops[1]) <= 2
    assert (ground - tops[1]) / per_m == pytest.approx(2.04, abs=2.5 / per_m)
