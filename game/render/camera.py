"""Camera maths shared by the renderer and its tests: view, projection and world -> pixel.

Pure numpy (no OpenGL), so a test projects a goal post with exactly the matrices the GPU used.
Matrices are row-major numpy arrays acting on column vectors (p_clip = P @ V @ p); they are
uploaded to GL with transpose=GL_TRUE.
"""

from __future__ import annotations

import math

import numpy as np

from game.frame import Camera

NEAR = 0.1  # metres; the closest thing a camera sees (the kicker's boot from behind)
FAR = 600.0  # metres; past the far stand and the floodlight towers


def look_at(eye, target, up) -> np.ndarray:
    """The world -> camera matrix for an eye looking at target (camera looks down its -z)."""
    eye = np.asarray(eye, dtype=np.float64)
    f = np.asarray(target, dtype=np.float64) - eye
    f /= max(np.linalg.norm(f), 1e-9)
    s = np.cross(f, np.asarray(up, dtype=np.float64))
    if np.linalg.norm(s) < 1e-9:  # looking straight along up: pick any side vector
        s = np.cross(f, (0.0, 0.0, 1.0))
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y_deg: float, aspect: float, near: float = NEAR,
                far: float = FAR) -> np.ndarray:
    """OpenGL's perspective projection (clip z in -w..w)."""
    f = 1.0 / math.tan(math.radians(fov_y_deg) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def view_projection(camera: Camera, width: int, height: int) -> np.ndarray:
    """The matrix that takes a world point to clip space for this camera and viewport."""
    aspect = width / max(height, 1)
    return perspective(camera.fov_y_deg, aspect) @ look_at(camera.eye, camera.target, camera.up)


def project(camera: Camera, point, width: int, height: int) -> tuple[float, float, float]:
    """Where a world point lands on screen: (x, y) in pixels from the top-left, and its depth.

    Depth is the eye-space distance along the view direction; negative means behind the camera.
    """
    return project_with(view_projection(camera, width, height), point, width, height)


def project_with(vp: np.ndarray, point, width: int, height: int) -> tuple[float, float, float]:
    """`project` for a view-projection already made (the renderer has this frame's)."""
    p = vp @ np.array([*point, 1.0])
    w = p[3]
    if abs(w) < 1e-12:
        return (math.nan, math.nan, 0.0)
    x = (p[0] / w * 0.5 + 0.5) * width
    y = (1.0 - (p[1] / w * 0.5 + 0.5)) * height
    return (float(x), float(y), float(w))
