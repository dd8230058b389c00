"""The title menu: each CPU item keeps its own difficulty, shows it with the arrows that change
it, and says that left / right changes it while it is selected."""

from game.states.menu import LEVEL_HINT, TitleMenu

from .helpers import make_app, tap


def menu_frame(app):
    return app.renderer.last.menu


def test_each_cpu_item_has_its_own_difficulty_changed_with_left_and_right(tmp_path):
    app = make_app(tmp_path)
    menu = TitleMenu(app)
    app.push(menu)
    tap(app, "down")  # Versus CPU
    view = menu_frame(app)
    assert view.items[1] == "Versus CPU: < normal >" and view.footer == LEVEL_HINT
    tap(app, "right")
    tap(app, "down")  # CPU versus CPU: still its own level
    tap(app, "left")
    tap(app, "left")
    view = menu_frame(app)
    assert view.items[1] == "Versus CPU: < hard >"
    assert view.items[2] == "CPU versus CPU: < hard >"  # normal, easy, then round to hard
    assert (menu.level_of(1), menu.level_of(2)) == ("hard", "hard")
    tap(app, "left")
    assert menu_frame(app).items[2] == "CPU versus CPU: < normal >"
    assert menu_frame(app).items[1] == "Versus CPU: < hard >"
    tap(app, "down")  # Settings: no hint, and left / right change nothing
    tap(app, "right")
    view = menu_frame(app)
    assert view.footer == "" and (menu.level_of(1), menu.level_of(2)) == ("hard", "normal")
