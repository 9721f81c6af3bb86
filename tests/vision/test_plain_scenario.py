"""The shaft detector on the emulated cell's `plain` scenario, seed 1, from every search pose.

There the shaft lies with its base a few millimetres from the fixture's housing: in the POS1
view the base's silhouette touches the housing's dark side, and a segmentation that takes
anything differing from the table merged the two into one compact region (no lying shaft,
a "standing" one instead). The camera pose comes from the arm's joints and the camera mount,
as the supervisor computes it.
"""

from __future__ import annotations

import math

import pytest

from cell.vision.geometry import F64, pose_matrix, wrap_deg
from cell.vision.handeye import camera_pose
from cell.vision.parts import load_part_models
from cell.vision.results import ShaftDetection
from cell.vision.settings import ShaftSettings, VisionSettings
from cell.vision.shaft import ShaftDetector
from drivers.rapid import irb140
from plans.layout import load_layout
from sim.camera import SimCamera, camera_intrinsics
from sim.engine import SimEngine
from sim.part_dims import load_part_dims
from sim.scenario import DeviceStart, builtin_scenario
from sim.settings import SimSettings


def _flange(joints: tuple[float, ...]) -> F64:
    f = irb140.forward(joints)
    return pose_matrix(f.position_mm, f.quaternion)


def _look(pose: str) -> tuple[list[ShaftDetection], tuple[float, float, float]]:
    """Shaft detections from search pose `pose`, and the truth (x, y of the axis' middle,
    yaw base to tip)."""
    layout = load_layout()
    joints = layout.search_poses[pose].joints_deg
    scenario = builtin_scenario("plain").model_copy(
        update={"devices": DeviceStart(arm_joints_deg=joints)}
    )
    engine = SimEngine(SimSettings(), layout, load_part_dims(), scenario, seed=1)
    try:
        world = engine.world
        camera = camera_pose(_flange(joints), VisionSettings().mount)
        cam = SimCamera(world.client, camera_intrinsics(640, 480))
        image = cam.render(camera).bgr
        models = load_part_models()
        found = ShaftDetector(models, ShaftSettings()).detect(image, cam.intrinsics, camera)
        t = pose_matrix(*world.part_pose("shaft"))
    finally:
        engine.close()
    axis = t[:3, 2]
    mid = t[:3, 3] + axis * models.shaft.length / 2
    yaw = math.degrees(math.atan2(axis[1], axis[0]))
    return list(found.items), (float(mid[0]), float(mid[1]), yaw)


def test_lying_shaft_beside_the_fixture_is_found_lying_at_pos1() -> None:
    found, (x, y, yaw) = _look("POS1")
    lying = [d for d in found if d.orientation == "lying"]
    assert len(lying) == 1, found
    assert math.hypot(lying[0].x_mm - x, lying[0].y_mm - y) < 2.0
    assert abs(wrap_deg(lying[0].yaw_deg - yaw)) < 1.5
    # nothing else in the view may pass for a shaft the supervisor would pick
    assert [d for d in found if not d.needs_depth] == lying


@pytest.mark.parametrize("pose", ["POS2", "POS3"])
def test_no_shaft_where_there_is_none(pose: str) -> None:
    found, _ = _look(pose)
    assert [d for d in found if not d.needs_depth] == []
