"""How much of the goal mouth a body hides from a camera, counted in pixels.

Each pixel of a viewport (every `step`-th, both ways) casts the camera's ray; the pixels whose ray
meets the goal plane (z = 0) inside the mouth (|x| < 3.66, 0 < y < 2.44) are the mouth's pixels,
and those whose ray passes through one of the body's capsules on the way are hidden. Pure numpy,
with the renderer's own camera matrices (game.render.camera), so it measures what is drawn.
"""

from __future__ import annotations

import numpy as np

from game.render.camera import look_at

POST_X, BAR_Y = 3.66, 2.44


def mouth_rays(camera, width: int = 1280, height: int = 720, step: int = 4):
    """The eye and unit ray directions of the pixels that see the goal mouth."""
    view = look_at(camera.eye, camera.target, camera.up)
    right, up, back = view[0, :3], view[1, :3], view[2, :3]
    tan = np.tan(np.radians(camera.fov_y_deg) / 2.0)
    xs = (np.arange(0, width, step) + 0.5) / width * 2.0 - 1.0
    ys = 1.0 - (np.arange(0, height, step) + 0.5) / height * 2.0
    gx, gy = np.meshgrid(xs * tan * width / height, ys * tan)
    dirs = (gx[..., None] * right + gy[..., None] * up - back).reshape(-1, 3)
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    eye = np.asarray(camera.eye, dtype=np.float64)
    t = -eye[2] / dirs[:, 2]
    hit = eye + t[:, None] * dirs
    inside = (t > 0) & (np.abs(hit[:, 0]) < POST_X) & (hit[:, 1] > 0) & (hit[:, 1] < BAR_Y)
    return eye, dirs[inside], t[inside]


def hidden_share(camera, capsules, width: int = 1280, height: int = 720, step: int = 4) -> float:
    """The share (0..1) of the goal mouth's pixels that the capsules (rows ax ay az bx by bz r
    ...) hide from `camera`."""
    eye, dirs, reach = mouth_rays(camera, width, height, step)
    if len(dirs) == 0:
        return 0.0
    blocked = np.zeros(len(dirs), dtype=bool)
    for row in np.asarray(capsules, dtype=np.float64):
        a, b, r = row[:3], row[3:6], row[6]
        blocked |= _ray_meets_capsule(eye, dirs, reach, a, b, r)
    return float(blocked.mean())


def _ray_meets_capsule(eye, dirs, reach, a, b, r) -> np.ndarray:
    """Per ray: does the segment eye .. eye + reach * dir pass within r of the segment a..b?"""
    u = dirs * reach[:, None]  # eye -> goal plane
    v = b - a
    w0 = eye - a
    uu = np.einsum("ij,ij->i", u, u)
    uv = u @ v
    vv = float(v @ v)
    uw = u @ w0
    vw = float(v @ w0)
    den = uu * vv - uv * uv
    s = np.where(den > 1e-12, (uv * vw - vv * uw) / np.where(den > 1e-12, den, 1.0), 0.0)
    s = np.clip(s, 0.0, 1.0)
    t = np.clip((vw + s * uv) / vv, 0.0, 1.0) if vv > 1e-12 else np.zeros_like(s)
    s = np.clip((t * uv - uw) / uu, 0.0, 1.0)  # the closest point on the ray for that t
    d = w0 + s[:, None] * u - t[:, None] * v
    return np.einsum("ij,ij->i", d, d) < r * r
