"""Real-world constants of the pitch, goal and ball, in SI units (one place for each fact).

Frame (docs/ARCHITECTURE.md): x along the goal line to the kicker's right, y up, z from the goal
line toward the penalty mark; the net lies at z < 0.
"""

from __future__ import annotations

import math

from game.timestep import FRAME_DT  # noqa: F401  (one game frame; physics substeps inside it)

GRAVITY = 9.81  # m/s^2, acting along -y
AIR_DENSITY = 1.2  # kg/m^3
# Wind near the ground is turbulent: EN 1991-1-4 (Eurocode 1, 4.4) gives the along-wind
# intensity I_v = 1 / ln(z / z0), about 0.2 at a flag's 2 m over a pitch (z0 0.05 m), and the
# across-wind component is about 0.75 of it (ESDU 85020). The flags feel this share of the mean
# wind speed across it, sideways and up (game.physics.wind.flag_air): it is what
# sets a flag in wind along its plane flapping, which a steady wind never would.
CROSS_TURBULENCE = 0.15

# Goal (Laws of the Game): inside of posts 7.32 m apart, underside of crossbar 2.44 m high.
GOAL_HALF_WIDTH = 3.66
GOAL_HEIGHT = 2.44
POST_RADIUS = 0.06  # posts and crossbar 0.12 m wide
GOAL_LINE_BACK = -POST_RADIUS  # the line is as wide as the posts; its back edge
PENALTY_MARK = (0.0, 11.0)  # (x, z)
# the goal area (Laws of the Game: 5.5 m from each post, 5.5 m into the field): a kick that
# was in it and leaves it is over
GOAL_AREA_HALF_WIDTH = GOAL_HALF_WIDTH + 5.5
GOAL_AREA_DEPTH = 5.5
NET_FRONT_Z = -0.07  # where the net is tied on, just behind the posts and crossbar
# the pegged bottom rope lies on the grass: a tie at exactly y = 0 would sit exactly at the
# ball's radius from a ball rolling over it, so the ball could slip over the pegs
NET_GROUND_TIE = 0.03

# Ball: size 5 (circumference 0.68-0.70 m, mass 0.41-0.45 kg).
BALL_RADIUS = 0.11
BALL_MASS = 0.43
BALL_AREA = math.pi * BALL_RADIUS**2
BALL_INERTIA = 2.0 / 3.0 * BALL_MASS * BALL_RADIUS**2  # a thin shell
