"""rbtools.full.terrain: the whole rover on a height function or a grid (issue 13 item
1).  The contacts come from the circle-terrain tangency, iterated with the pose; checked
against cases solved independently and a brute-force tangency search."""

import math

import numpy as np
import pytest

from rbtools.full.model import FullRover, full_pose, full_static_reactions
from rbtools.full.terrain import TerrainGrid, full_pose_on_terrain

ROVERS = ["paper_full", "osr", "sawppy"]


def _file(name):
    return FullRover.from_toml(f"rovers/{name}.toml")


@pytest.mark.parametrize("name", ROVERS)
def test_level_terrain_is_the_flat_pose(name):
    """z = const: every contact at that height, alpha = 0, the flat pose lifted."""
    fr = _file(name)
    tp = full_pose_on_terrain(fr, lambda x, y: np.full(np.shape(x), 0.04), 1.0, -2.0, 0.7)
    ref = full_pose(fr, np.full(6, 0.04))
    assert np.allclose(tp.pose.h, 0.04, atol=1e-14) and np.allclose(tp.pose.alpha, 0, atol=1e-9)
    assert np.allclose(tp.pose.centres, ref.centres, atol=1e-12)
    assert tp.residual < 1e-12


@pytest.mark.parametrize("name", ROVERS)
@pytest.mark.parametrize("yaw", [0.0, 0.6, -2.0])
def test_slope_along_the_heading_pitches_the_rover_rigidly(name, yaw):
    """A plane rising at angle a along the heading: the suspension does not articulate,
    so every wheel's tangent angle is -a (rising toward the front) and the rover is the
    flat pose turned by a about the pivots' axis (the rover frame keeps the pivots D at
    x = 0): the pitch, both rockers and bogies are a and the contacts' x are the flat
    contacts' rotated about D (written out here)."""
    fr = _file(name)
    a = math.radians(12.0)
    x0, y0 = 0.3, -0.2

    def plane(x, y):  # rises along the heading, level across it, 0 under the origin
        return math.tan(a) * ((x - x0) * math.cos(yaw) + (y - y0) * math.sin(yaw))

    tp = full_pose_on_terrain(fr, plane, x0, y0, yaw)
    p = tp.pose
    assert np.allclose(p.alpha, -a, atol=1e-9)
    assert p.body_pitch == pytest.approx(a, abs=1e-9)
    assert np.allclose(p.rocker, a, atol=1e-9) and np.allclose(p.bogie, a, atol=1e-9)
    f0 = full_pose(fr, np.zeros(6))
    D = np.repeat(f0.D, 3, axis=0)  # each wheel's own side's pivot
    Ry = np.array([[math.cos(a), 0, -math.sin(a)], [0, 1, 0], [math.sin(a), 0, math.cos(a)]])
    assert np.allclose(p.contacts[:, 0], ((f0.contacts - D) @ Ry.T)[:, 0], atol=1e-9)
    assert np.allclose(p.D[:, 0], 0.0, atol=1e-12)
    # the contacts lie on the terrain, in world coordinates
    w = tp.contacts_world
    assert np.allclose(w[:, 2], plane(w[:, 0], w[:, 1]), atol=1e-12)
    assert tp.residual < 1e-9


def test_cross_slope_gives_the_side_heights():
    """A plane rising to the left, level along the heading: each wheel's cut is level,
    so the contacts are at tan(b) y_i with alpha = 0: full_pose on those heights."""
    fr = _file("osr")
    b = math.radians(8.0)
    tp = full_pose_on_terrain(fr, lambda x, y: math.tan(b) * y, 0.0, 0.0, 0.0)
    ht = fr.half_tracks
    h = math.tan(b) * np.array([ht[0], ht[1], ht[2], -ht[0], -ht[1], -ht[2]])
    assert np.allclose(tp.pose.h, h, atol=1e-12) and np.allclose(tp.pose.alpha, 0, atol=1e-9)
    ref = full_pose(fr, h)
    assert np.allclose(tp.pose.centres, ref.centres, atol=1e-12)
    R = full_static_reactions(fr, tp.pose)
    assert abs(R.normal.sum() - fr.weight) < 1e-9 * fr.weight


def _rough(x, y):
    return 0.01 * np.sin(20 * x) + 0.005 * np.cos(15 * y) + 0.003 * np.sin(7 * x * y)


def test_rough_terrain_every_wheel_rests_tangent():
    """On a smooth rough terrain each wheel's centre is the highest circle over its
    forward position touching the terrain's cut (brute force over 200001 samples here),
    and its contact lies on the terrain."""
    fr = FullRover.paper()
    x0, y0, yaw = 0.1, 0.2, 0.3
    tp = full_pose_on_terrain(fr, _rough, x0, y0, yaw)
    p, r = tp.pose, fr.side.r
    c, s = math.cos(yaw), math.sin(yaw)
    for i in range(6):
        X, yi = p.centres[i, 0], p.centres[i, 1]
        sv = X + r * np.linspace(-1, 1, 200001)
        z = _rough(x0 + c * sv - s * yi, y0 + s * sv + c * yi)
        top = np.max(z + np.sqrt(np.maximum(r * r - (sv - X) ** 2, 0)))
        assert p.centres[i, 2] == pytest.approx(top, abs=1e-9)
    w = tp.contacts_world
    assert np.allclose(w[:, 2], _rough(w[:, 0], w[:, 1]), atol=1e-12)
    assert tp.residual < 1e-9 and tp.iterations > 1


def test_grid_of_a_plane_is_the_plane():
    """Bilinear interpolation is exact on a plane: a grid sampled from one gives the
    callable's pose."""
    fr = FullRover.paper()

    def plane(x, y):
        return 0.1 * x - 0.05 * y + 0.02

    xs, ys = np.linspace(-1, 1, 41), np.linspace(-0.5, 0.8, 27)
    grid = TerrainGrid(xs, ys, plane(xs[:, None], ys[None, :]))
    a = full_pose_on_terrain(fr, grid, 0.1, 0.1, 0.4)
    b = full_pose_on_terrain(fr, plane, 0.1, 0.1, 0.4)
    assert np.allclose(a.pose.centres, b.pose.centres, atol=1e-11)
    t = full_pose_on_terrain(fr, (xs, ys, plane(xs[:, None], ys[None, :])), 0.1, 0.1, 0.4)
    assert np.allclose(t.pose.h, a.pose.h, atol=0)


def test_a_block_under_one_wheel():
    """A 20 mm block under A_L (its edge 20 mm behind A's centre): A_L rests on top, the
    contact under its centre, and the pose is full_pose with A_L's contact raised; the
    body pitches and rolls toward the other side."""
    fr = FullRover.paper()
    xA = full_pose(fr, np.zeros(6)).centres[0, 0]
    edge = xA - 0.02
    tp = full_pose_on_terrain(fr, lambda x, y: np.where((x > edge) & (y > 0), 0.02, 0.0), 0, 0)
    p = tp.pose
    assert p.h[0] == 0.02 and np.allclose(p.h[1:], 0.0) and np.allclose(p.alpha, 0, atol=1e-9)
    ref = full_pose(fr, [0.02, 0, 0, 0, 0, 0])
    assert np.allclose(p.centres, ref.centres, atol=1e-12)
    assert p.centres[0, 0] > edge
    assert p.body_pitch > 0 and p.body_roll > 0


def test_errors():
    fr = FullRover.paper()
    grid = TerrainGrid(np.linspace(-0.3, 0.3, 7), np.linspace(-0.3, 0.3, 7), np.zeros((7, 7)))
    with pytest.raises(ValueError, match=r"wheel A_L reaches .* outside the grid x in \[-0.3"):
        full_pose_on_terrain(fr, grid, 0.25, 0.0)
    with pytest.raises(ValueError, match="outside the grid"):
        grid(np.array([0.5]), np.array([0.0]))
    with pytest.raises(ValueError, match="strictly increasing"):
        TerrainGrid([0, 0, 1], [0, 1], np.zeros((3, 2)))
    with pytest.raises(ValueError, match="shape"):
        TerrainGrid([0, 1], [0, 1], np.zeros((3, 2)))
    with pytest.raises(ValueError, match="terrain must be"):
        full_pose_on_terrain(fr, 3.0, 0, 0)
    with pytest.raises(ValueError, match="finite height"):
        full_pose_on_terrain(fr, lambda x, y: np.full(np.shape(x), np.nan), 0, 0)
    with pytest.raises(ValueError, match="yaw"):
        full_pose_on_terrain(fr, lambda x, y: 0 * x, 0, 0, math.inf)
    with pytest.raises(ValueError, match="unreachable"):  # a wall under one side
        full_pose_on_terrain(fr, lambda x, y: np.where(y > 0, 0.5 * (x > 0.05), 0.0), 0, 0)
