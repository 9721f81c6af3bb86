"""The output check on the emulated cell's own world: the finished assembly (the sim's part
models, the orange pin) standing at the output place, settled by the physics, seen from
straight above as the supervisor's verify step puts the camera; the truth is the world's."""

from __future__ import annotations

import math
import re
from collections.abc import Iterator

import numpy as np
import numpy.typing as npt
import pytest

from cell.grasp.poses import tool_down_quaternion
from cell.settings import MotionSettings
from cell.supervisor.adapters import VisionFinder
from cell.supervisor.ports import View
from cell.vision.geometry import F64, pose_to_matrix, transform
from cell.vision.handeye import tool_from_camera
from cell.vision.parts import DEFAULT_PLAN, PartModels, load_part_models
from cell.vision.placement import check_output, inspect_output
from cell.vision.service import VisionService
from cell.vision.settings import (
    CameraMountSettings,
    GearSettings,
    PlacementSettings,
    VisionSettings,
)
from drivers.devices.interfaces import Frame, Pose
from plans.layout import load_layout
from plans.loader import load_plan
from sim.camera import SimCamera, camera_intrinsics
from sim.part_dims import load_part_dims
from sim.settings import SimSettings
from sim.world import World

SETTLE_STEPS = 300
PASS = re.compile(
    r"assembly at the output place (\d+\.\d) mm off; pin shows (\d+\.\d) and (\d+\.\d) mm "
    r"either side$"
)


@pytest.fixture
def world() -> Iterator[World]:
    w = World(SimSettings(), load_layout(), load_part_dims())
    yield w
    w.close()


@pytest.fixture
def models() -> PartModels:
    return load_part_models()


def _yaw_quat(deg: float) -> tuple[float, float, float, float]:
    a = math.radians(deg) / 2
    return (math.cos(a), 0.0, 0.0, math.sin(a))


def build_assembly(
    world: World,
    models: PartModels,
    xy: tuple[float, float],
    hole_deg: float,
    pin_shift_mm: float | None,
) -> None:
    """Shaft on its base at xy (cross-hole along `hole_deg`), small gear plain side up on the
    base, big gear on it, the pin through the hole shifted `pin_shift_mm` along its axis
    (None: no pin); then the physics settles it."""
    oz = world.layout.output.position_mm[2]
    s, sg = models.shaft, models.small_gear
    world.add_part("shaft", "shaft", (xy[0], xy[1], oz + 0.2), _yaw_quat(hole_deg))
    plain_face = oz + s.base_height + sg.step_height + sg.thickness
    world.add_part("small_gear", "small_gear", (xy[0], xy[1], plain_face + 0.5), (0, 1, 0, 0))
    world.add_part("big_gear", "big_gear", (xy[0], xy[1], plain_face + 1.0), (1, 0, 0, 0))
    if pin_shift_mm is not None:
        a = math.radians(hole_deg)
        axis = (math.cos(a), math.sin(a))
        centre = (
            xy[0] + axis[0] * pin_shift_mm,
            xy[1] + axis[1] * pin_shift_mm,
            oz + s.length - s.cross_hole_from_top,
        )
        # The pin's own z onto the hole's axis: a quarter turn about the horizontal normal.
        h = math.sin(math.pi / 4)
        world.add_part("pin", "pin", centre, (math.cos(math.pi / 4), -axis[1] * h, axis[0] * h, 0))
    for _ in range(SETTLE_STEPS):
        world.step()


def view(world: World, models: PartModels) -> tuple[npt.NDArray[np.uint8], SimCamera, F64]:
    """The frame from straight above the output place, `view_height_mm` over the shaft's top
    (tool yaw 180 deg: image u along base -x)."""
    ox, oy, oz = world.layout.output.position_mm
    height = oz + models.shaft.length + MotionSettings().view_height_mm
    camera = transform((ox, oy, height), np.diag([-1.0, 1.0, -1.0]))
    cam = SimCamera(world.client, camera_intrinsics(640, 480))
    return cam.render(camera).bgr, cam, camera


def _output(world: World) -> tuple[float, float, float]:
    ox, oy, oz = world.layout.output.position_mm
    return (ox, oy, oz)


@pytest.mark.parametrize(("hole_deg", "shift"), [(35.0, 0.0), (120.0, 1.5), (170.0, -2.0)])
def test_assembly_with_its_pin_passes(
    world: World, models: PartModels, hole_deg: float, shift: float
) -> None:
    out = _output(world)
    build_assembly(world, models, (out[0], out[1]), hole_deg, shift)
    image, cam, camera = view(world, models)
    args = (image, cam.intrinsics, camera, models, GearSettings(), PlacementSettings(), out)
    check = check_output(*args)
    seen = inspect_output(*args)
    assert check.ok, check.detail
    match = PASS.match(check.detail)
    assert match is not None, check.detail
    shaft = world.part_matrix("shaft")[:3, 3]
    assert check.offset_mm == pytest.approx(
        math.hypot(shaft[0] - out[0], shaft[1] - out[1]), abs=0.5
    )
    assert seen.top_xy is not None
    assert math.hypot(seen.top_xy[0] - shaft[0], seen.top_xy[1] - shaft[1]) < 0.5
    # The line the pin was measured along is the pin's, and the two sides tell its shift.
    pin = world.part_matrix("pin")
    axis = pin[:3, 2]
    truth_deg = math.degrees(math.atan2(axis[1], axis[0])) % 180.0
    assert abs((seen.pin_axis_deg - truth_deg + 90.0) % 180.0 - 90.0) < 5.0
    k = math.radians(seen.pin_axis_deg)
    along = (pin[0, 3] - seen.top_xy[0]) * math.cos(k) + (pin[1, 3] - seen.top_xy[1]) * math.sin(k)
    first, second = seen.protrusions_mm
    assert (first - second) / 2 == pytest.approx(along, abs=0.5)
    # The renderer draws cylinders ~0.9 mm fat all round: the ends show that much farther.
    nominal = models.pin_length - models.shaft.diameter
    assert nominal <= first + second <= nominal + 2.5
    assert (float(match.group(2)), float(match.group(3))) == pytest.approx(
        seen.protrusions_mm, abs=0.051
    )


def test_pin_missing_fails(world: World, models: PartModels) -> None:
    out = _output(world)
    build_assembly(world, models, (out[0], out[1]), 60.0, None)
    image, cam, camera = view(world, models)
    args = (image, cam.intrinsics, camera, models, GearSettings(), PlacementSettings(), out)
    check = check_output(*args)
    assert not check.ok
    assert check.detail.endswith("; no pin seen across the shaft at the output place")
    assert check.offset_mm < 1.0
    assert inspect_output(*args).protrusions_mm == (0.0, 0.0)


def test_pin_pushed_to_one_side_fails(world: World, models: PartModels) -> None:
    """5 mm along its axis: 2 mm shows on one side, 12 on the other."""
    out = _output(world)
    build_assembly(world, models, (out[0], out[1]), 80.0, 5.0)
    image, cam, camera = view(world, models)
    settings = PlacementSettings()
    args = (image, cam.intrinsics, camera, models, GearSettings(), settings, out)
    check = check_output(*args)
    assert not check.ok
    assert f"mm either side (needs {settings.pin_min_protrusion_mm:g} mm)" in check.detail
    short, long = sorted(inspect_output(*args).protrusions_mm)
    assert short == pytest.approx(2.0, abs=1.2)
    assert long == pytest.approx(12.0, abs=1.2)


def test_assembly_off_the_output_place_fails(world: World, models: PartModels) -> None:
    out = _output(world)
    placed = (out[0] + 9.0, out[1] - 8.0)
    build_assembly(world, models, placed, 20.0, 0.0)
    image, cam, camera = view(world, models)
    settings = PlacementSettings()
    check = check_output(image, cam.intrinsics, camera, models, GearSettings(), settings, out)
    shaft = world.part_matrix("shaft")[:3, 3]
    truth = math.hypot(shaft[0] - out[0], shaft[1] - out[1])
    assert truth > settings.output_position_tolerance_mm
    assert not check.ok
    assert check.offset_mm == pytest.approx(truth, abs=0.5)
    allowed = f"(allowed {settings.output_position_tolerance_mm:g} mm)"
    assert check.detail.startswith(
        f"assembly at the output place {check.offset_mm:.1f} mm off {allowed}"
    )
    assert "pin shows" in check.detail


def test_nothing_at_the_output_place_fails(world: World, models: PartModels) -> None:
    out = _output(world)
    image, cam, camera = view(world, models)
    check = check_output(
        image, cam.intrinsics, camera, models, GearSettings(), PlacementSettings(), out
    )
    assert not check.ok
    assert check.detail == "no big gear seen at the output place"
    assert math.isinf(check.offset_mm)


@pytest.mark.parametrize("pin", [True, False])
async def test_the_supervisors_remove_check_is_the_output_check(
    world: World, models: PartModels, pin: bool
) -> None:
    """Through the supervisor's port: the frame, and the flange pose the arm reports at the
    view above the output place (the camera from the mount, as in the cycle)."""
    out = _output(world)
    build_assembly(world, models, (out[0], out[1]), 100.0, 0.0 if pin else None)
    image, cam, camera = view(world, models)
    flange_from_camera = tool_from_camera(CameraMountSettings())
    quaternion = tool_down_quaternion(180.0)
    rotation = pose_to_matrix(Pose((0.0, 0.0, 0.0), quaternion))[:3, :3]
    position = camera[:3, 3] - rotation @ flange_from_camera[:3, 3]
    flange = Pose((float(position[0]), float(position[1]), float(position[2])), quaternion)
    plan = load_plan(DEFAULT_PLAN)
    service = VisionService(VisionSettings(), models)
    try:
        finder = VisionFinder(service, plan.part_map, 0.0, 1.5)
        frame = Frame(image, 0.0, cam.intrinsics)
        check = await finder.check_placement(
            View("verify", frame, flange), plan.operation("remove_assembly"), out
        )
    finally:
        await service.close()
    assert check.ok is pin
    assert check.detail.startswith("assembly at the output place")
    assert ("pin shows" in check.detail) is pin
    assert check.offset_mm < 1.0
