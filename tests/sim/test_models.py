"""The generated URDFs against the published kinematics and the documented offsets."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from drivers.rapid import irb140
from sim.engine import SimEngine
from sim.models.irb140 import ARM_JOINTS
from sim.models.urdf import ring

joint_values = st.tuples(*(st.floats(a.min_deg, a.max_deg, allow_nan=False) for a in irb140.AXES))


def _set_joints(engine: SimEngine, joints: tuple[float, ...]) -> None:
    w = engine.world
    for name, q in zip(ARM_JOINTS, joints, strict=True):
        p.resetJointState(w.robot, w.robot_joints[name], math.radians(q), physicsClientId=w.client)


# Setting joints absolutely makes each example independent of the one before.
@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(joints=joint_values)
def test_urdf_flange_matches_irb140_forward(empty_engine: SimEngine, joints: tuple) -> None:  # type: ignore[type-arg]
    _set_joints(empty_engine, joints)
    flange = empty_engine.world.flange_matrix()
    position, rotation = irb140.forward_matrix(joints)
    assert np.linalg.norm(flange[:3, 3] - position) < 0.1
    assert np.abs(flange[:3, :3] - rotation).max() < 1e-5


def test_pos1_flange_and_camera(empty_engine: SimEngine) -> None:
    _set_joints(empty_engine, (0.0, 0.0, 0.0, 0.0, 90.0, 0.0))
    w = empty_engine.world
    flange = w.flange_matrix()
    assert np.allclose(flange[:3, 3], (450.0, 0.0, 647.0), atol=0.01)
    camera = w.camera_matrix()
    in_tool = np.linalg.inv(flange) @ camera
    assert np.allclose(in_tool[:3, 3], (29.0, 0.0, 170.0), atol=0.01)
    assert np.allclose(in_tool[:3, :3], np.eye(3), atol=1e-6)
    # Looking straight down from 477 mm above the table.
    assert math.isclose(camera[2, 3], 647.0 - 170.0, abs_tol=0.01)
    assert np.allclose(camera[:3, 2], (0.0, 0.0, -1.0), atol=1e-6)


def test_finger_pads_close_toward_the_tool_axis(empty_engine: SimEngine) -> None:
    w = empty_engine.world
    g = w.gripper_geometry
    flange = w.flange_matrix()
    for finger in ("A", "B", "C"):
        pad = np.linalg.inv(flange) @ w.link_matrix(w.robot, w.robot_links[f"pad_{finger}"])
        radius = math.hypot(pad[0, 3], pad[1, 3])
        assert math.isclose(
            radius, g.pad_radius(empty_engine.gripper.finger_mm(finger)), abs_tol=0.05
        )
        assert math.isclose(pad[2, 3], g.grip_centre_z, abs_tol=0.01)


def test_fixture_jaws_sit_at_their_half_gap(empty_engine: SimEngine) -> None:
    w = empty_engine.world
    g = w.fixture_geometry
    centre = np.asarray(w.layout.fixture.position_mm)
    # Axis A drives all four jaws: both pairs sit at one half gap.
    for pair in ("x", "y"):
        for sign in ("pos", "neg"):
            jaw = w.link_matrix(w.fixture, w.fixture_links[f"jaw_{pair}_{sign}"])
            offset = jaw[:3, 3] - centre
            assert math.isclose(
                math.hypot(offset[0], offset[1]),
                g.half_gap(empty_engine.fixture.jaw_mm()),
                abs_tol=0.05,
            )


def test_ring_bore_flats_lie_on_the_bore_radius() -> None:
    boxes = ring(8.25, 22.5, 10.0, 5.0, 12)
    for box in boxes:
        centre = math.hypot(box.xyz_mm[0], box.xyz_mm[1])
        assert math.isclose(centre - box.size_mm[0] / 2, 8.25, abs_tol=1e-9)
        assert math.isclose(centre + box.size_mm[0] / 2, 22.5, abs_tol=1e-9)
