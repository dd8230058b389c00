"""A power-up that appears for a kick is in the HUD data: its name, whom it is for, and ": on"
once it has been applied at the strike."""

from game.match.kick import draw_powerup
from game.match.session import Side, kick_seed
from game.states.match import MatchState
from game.states.menu import TitleMenu

from .helpers import make_app, run_frames


def test_the_hud_names_the_power_up_and_shows_it_on_after_the_strike(tmp_path):
    app = make_app(tmp_path)
    assert app.powerups  # the shipped power-ups are loaded
    seed = next(s for s in range(200) if draw_powerup(kick_seed(s, 0), app.powerups))
    app.push(TitleMenu(app))
    match = MatchState(app, (Side("A", cpu="normal"), Side("B", cpu="normal")), seed=seed)
    app.push(match)
    run_frames(app, 1)
    kick = match.session.kick
    hud = app.renderer.last.hud
    side = match.sides[kick.powerup_for].name
    assert hud.powerup.startswith(f"Power-up {kick.powerup.name} for {side}")
    assert hud.toast and hud.powerup.endswith(hud.toast)  # in its own toast while he aims ...
    assert hud.powerup not in hud.message  # ... not glued to the hint line
    assert not hud.powerup.endswith(": on")
    for _ in range(600):
        run_frames(app, 1)
        if kick.struck:
            break
    assert kick.struck
    run_frames(app, 1)
    assert app.renderer.last.hud.powerup.endswith(": on")
