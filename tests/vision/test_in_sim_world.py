"""The detectors on the emulated cell's own world (sim.engine), not on the vision test scenes:
its table with the subregion outlines, its part models, the camera on the arm at POS1."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest

from cell.settings import MotionSettings
from cell.vision.gears import GearDetector
from cell.vision.geometry import pose_matrix, transform, wrap_deg
from cell.vision.parts import load_part_models
from cell.vision.placement import check_gear_on_shaft
from cell.vision.settings import GearSettings, PlacementSettings, ShaftSettings
from cell.vision.shaft import ShaftDetector
from plans.layout import load_layout
from sim.camera import SimCamera, camera_intrinsics
from sim.engine import SimEngine
from sim.part_dims import load_part_dims
from sim.scenario import DeviceStart, PartSpec, Scenario
from sim.settings import SimSettings

PARTS = (
    PartSpec(kind="shaft", position_mm=(470.0, -50.0), yaw_deg=140.0, orientation="lying"),
    PartSpec(kind="small_gear", position_mm=(380.0, 60.0), orientation="step_up"),
    PartSpec(kind="big_gear", position_mm=(500.0, 70.0)),
)


@pytest.fixture
def engine() -> Iterator[SimEngine]:
    layout = load_layout()
    scenario = Scenario(
        name="vision_pos1",
        devices=DeviceStart(arm_joints_deg=layout.search_poses["POS1"].joints_deg),
        parts=PARTS,
    )
    eng = SimEngine(SimSettings(), layout, load_part_dims(), scenario, seed=1)
    yield eng
    eng.close()


def test_parts_found_in_the_sim_world_at_pos1(engine: SimEngine) -> None:
    world = engine.world
    camera = world.camera_matrix()
    cam = SimCamera(world.client, camera_intrinsics(640, 480))
    image = cam.render(camera).bgr
    models = load_part_models()
    gears = GearDetector(models, GearSettings()).detect(image, cam.intrinsics, camera).items
    shafts = ShaftDetector(models, ShaftSettings()).detect(image, cam.intrinsics, camera).items
    truth = {name: pose_matrix(*world.part_pose(name)) for name in world.parts}

    small = [g for g in gears if g.kind == "small_gear"]
    big = [g for g in gears if g.kind == "big_gear"]
    assert len(small) == 1 and len(big) == 1
    assert small[0].orientation == "step_up"
    for det, name in ((small[0], "small_gear"), (big[0], "big_gear")):
        x, y = truth[name][:2, 3]
        assert math.hypot(det.x_mm - x, det.y_mm - y) < 1.5
    lying = [s for s in shafts if s.orientation == "lying"]
    assert len(lying) == 1
    # the sim's shaft origin sits on its axis at the base; its z axis runs base to tip
    t = truth["shaft"]
    axis = t[:3, 2]
    mid = t[:3, 3] + axis * models.shaft.length / 2
    assert math.hypot(lying[0].x_mm - mid[0], lying[0].y_mm - mid[1]) < 2.0
    yaw = math.degrees(math.atan2(axis[1], axis[0]))
    assert abs(wrap_deg(lying[0].yaw_deg - yaw)) < 1.5


@pytest.fixture
def fixture_engine() -> Iterator[SimEngine]:
    layout = load_layout()
    eng = SimEngine(SimSettings(), layout, load_part_dims(), Scenario(name="fixture"), seed=1)
    yield eng
    eng.close()


# With the way up known (the supervisor passes the operation's), the rim height is not
# guessed from the hub's contrast, which the shaft's own top edge can mimic.
@pytest.mark.parametrize("orientation", [None, "step_down"])
def test_gear_on_the_shaft_in_the_fixture(
    fixture_engine: SimEngine, orientation: str | None
) -> None:
    """The fixture view after the small gear's mount: shaft upright on the fixture's plate,
    the gear (plain side up) down on its base; the camera straight above, as the
    supervisor's verify step puts it. The check's offset is the gear's true one."""
    world, models = fixture_engine.world, load_part_models()
    fx, fy, top = world.layout.fixture.position_mm
    seat = top - MotionSettings().clamp_depth_mm
    base_top = seat + models.shaft.base_height
    gear = models.small_gear
    world.add_part("shaft", "shaft", (fx, fy, seat + 0.2), (1.0, 0.0, 0.0, 0.0))
    plain_face = base_top + gear.step_height + gear.thickness
    world.add_part("small_gear", "small_gear", (fx, fy, plain_face + 0.5), (0.0, 1.0, 0.0, 0.0))
    for _ in range(200):
        fixture_engine.step()
    camera = transform((fx, fy, seat + models.shaft.length + 220.0), np.diag([-1.0, 1.0, -1.0]))
    cam = SimCamera(world.client, camera_intrinsics(640, 480))
    check = check_gear_on_shaft(
        cam.render(camera).bgr,
        cam.intrinsics,
        camera,
        models,
        GearSettings(),
        PlacementSettings(),
        "small_gear",
        (fx, fy),
        base_top,
        orientation,
    )
    g = pose_matrix(*world.part_pose("small_gear"))
    assert g[2, 2] < -0.99  # still plain side up, resting on the base
    truth = (g[0, 3] - fx, g[1, 3] - fy)
    assert check.ok
    assert math.hypot(check.offset_xy_mm[0] - truth[0], check.offset_xy_mm[1] - truth[1]) < 0.3
