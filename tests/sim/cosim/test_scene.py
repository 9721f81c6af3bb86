"""The scene snapshot: a mirror set from it renders the world's frames pixel for pixel."""

from __future__ import annotations

import asyncio
import json
import math
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import numpy.typing as npt
import pybullet as p
import pytest

from cell.vision.geometry import look_at
from drivers.galil.io_map import GRIPPER
from drivers.rapid.speeddata import V500
from sim.camera import SimCamera, camera_intrinsics
from sim.cosim.scene import (
    PartState,
    SceneError,
    SceneMirror,
    SceneState,
    capture,
    decode,
    encode,
)
from sim.engine import SimEngine
from sim.operator import Operator

OVERVIEW = look_at((1100.0, 700.0, 900.0), (380.0, 200.0, 250.0), up=(0.0, 0.0, 1.0))
"""A fixed view of the fingers, the fixture's jaws and POS1-POS3 (the eye-in-hand camera
sees the table only)."""
POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)


@pytest.fixture
def mirror(plain_engine: SimEngine) -> Iterator[SceneMirror]:
    with SceneMirror(plain_engine.settings, plain_engine.layout, plain_engine.world.dims) as m:
        yield m


def _render(client: int, pose: npt.NDArray[np.float64]) -> npt.NDArray[np.uint8]:
    return SimCamera(client, camera_intrinsics(640, 480)).render(pose).bgr


def _joints(client: int, body: int) -> list[float]:
    n = p.getNumJoints(body, physicsClientId=client)
    return [s[0] for s in p.getJointStates(body, range(n), physicsClientId=client)]


def _mirrored(engine: SimEngine, mirror: SceneMirror) -> npt.NDArray[np.uint8]:
    """Capture, send through JSON, apply; check the mirror renders what the world does.
    Returns the eye-in-hand frame."""
    w = engine.world
    state = decode(json.loads(json.dumps(encode(capture(w, engine.now)))))
    mirror.apply(state)
    assert mirror.t == engine.now
    assert sorted(mirror.world.parts) == sorted(w.parts)
    assert _joints(mirror.client, mirror.world.robot) == _joints(w.client, w.robot)
    assert _joints(mirror.client, mirror.world.fixture) == _joints(w.client, w.fixture)
    pose = w.camera_matrix()
    assert np.array_equal(mirror.camera_matrix(), pose)
    frame = _render(w.client, pose)
    assert np.array_equal(_render(mirror.client, pose), frame)
    assert np.array_equal(_render(mirror.client, OVERVIEW), _render(w.client, OVERVIEW))
    return frame


async def _run_until(engine: SimEngine, move: asyncio.Future[None], settle_s: float) -> None:
    while not move.done():
        await engine.run_for(0.1)
    await move
    await engine.run_for(settle_s)


async def test_the_mirror_renders_the_worlds_frames(
    plain_engine: SimEngine, mirror: SceneMirror
) -> None:
    e = plain_engine
    first = _mirrored(e, mirror)
    # The arm to POS1 while the fingers open and turn and the fixture's jaws open and turn.
    move = asyncio.ensure_future(e.arm.move_abs_joints(POS1, V500))
    # Finger A 40 mm closed (it counts down from its forward switch), D at 60 deg.
    a, d = GRIPPER.axis("A"), GRIPPER.axis("D")
    e.gripper.command("A", a.away_sign * 40.0 * a.counts_per_unit, True)
    e.gripper.command("D", 60.0 * d.counts_per_unit, True)
    e.fixture.command("A", -200000, True)  # 20 mm open: A counts down as the jaws open
    e.fixture.command("B", 9000, True)
    overview_before = _render(mirror.client, OVERVIEW)
    await _run_until(e, move, 1.0)
    assert e.gripper.finger_mm("A") > 30.0 and e.fixture.rotation_deg() > 80.0
    at_pos1 = _mirrored(e, mirror)
    assert not np.array_equal(at_pos1, first)
    assert not np.array_equal(_render(mirror.client, OVERVIEW), overview_before)

    Operator(e).move("small_gear", "POS1")
    await e.run_for(0.3)
    moved = _mirrored(e, mirror)
    assert not np.array_equal(moved, at_pos1)

    shaft_body = mirror.world.parts["shaft"].body
    seen = SimCamera(mirror.client, camera_intrinsics(640, 480)).render(mirror.camera_matrix())
    assert (seen.segmentation == shaft_body).sum() > 1000
    Operator(e).remove("shaft")
    removed = _mirrored(e, mirror)
    assert "shaft" not in mirror.world.parts
    assert not np.array_equal(removed, moved)

    Operator(e).place("shaft", "POS1")
    await e.run_for(0.3)
    _mirrored(e, mirror)
    assert "shaft" in mirror.world.parts


def test_a_part_renamed_to_another_kind_is_rebuilt(mirror: SceneMirror) -> None:
    up = (1.0, 0.0, 0.0, 0.0)
    blank = capture(mirror.world, 0.0)
    pin = SceneState(1.0, (_part("x", "pin", up),), blank.robot_joints, blank.fixture_joints)
    mirror.apply(pin)
    assert mirror.world.parts["x"].kind == "pin"
    gear = SceneState(2.0, (_part("x", "big_gear", up),), pin.robot_joints, pin.fixture_joints)
    mirror.apply(gear)
    assert mirror.world.parts["x"].kind == "big_gear"
    assert capture(mirror.world, 2.0) == gear


def _part(name: str, kind: str, q: tuple[float, float, float, float]) -> PartState:
    return PartState(name, kind, (0.45, 0.0, 0.01), q)


def test_encode_is_json_and_decodes_to_the_same_state(plain_engine: SimEngine) -> None:
    state = capture(plain_engine.world, plain_engine.now)
    data = json.loads(json.dumps(encode(state), allow_nan=False))
    assert decode(data) == state
    assert [part["name"] for part in data["parts"]] == list(plain_engine.world.parts)


def _good(engine: SimEngine) -> dict[str, Any]:
    data: dict[str, Any] = json.loads(json.dumps(encode(capture(engine.world, engine.now))))
    return data


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.pop("t"), "scene.t: Field required"),
        (lambda d: d.update(t=-1.0), "scene.t: Input should be greater than or equal to 0"),
        (lambda d: d.update(t="0.5"), "scene.t: Input should be a valid number"),
        (lambda d: d.update(extra=1), "scene.extra: Extra inputs are not permitted"),
        (lambda d: d.update(parts={}), "scene.parts: Input should be a valid list"),
        (lambda d: d["parts"][1].update(kind="nut"), "scene.parts.1.kind: unknown part kind"),
        (lambda d: d["parts"][0].update(name=""), "scene.parts.0.name: String should have"),
        (
            lambda d: d["parts"][2].update(position_m=[0.1, 0.2]),
            "scene.parts.2.position_m: expected 3 numbers [x, y, z], got [0.1, 0.2]",
        ),
        (
            lambda d: d["parts"][0]["position_m"].__setitem__(0, math.nan),
            "scene.parts.0.position_m.0: Input should be a finite number",
        ),
        (
            lambda d: d["parts"][3].update(quaternion=[1.0, 0.0, 0.0, 0.1]),
            "scene.parts.3.quaternion: quaternion must be unit",
        ),
        (
            lambda d: d["parts"][1].update(name=d["parts"][0]["name"]),
            "scene.parts.1.name: a part named 'shaft' is already listed",
        ),
        (
            lambda d: d["robot_joints"].update(axis_1=None),
            "scene.robot_joints.axis_1: Input should be a valid number",
        ),
    ],
)
def test_decode_names_the_bad_field(
    plain_engine: SimEngine, change: Callable[[dict[str, Any]], object], message: str
) -> None:
    data = _good(plain_engine)
    change(data)
    with pytest.raises(SceneError) as raised:
        decode(data)
    assert str(raised.value).startswith(message)


def test_decode_rejects_what_is_not_an_object() -> None:
    with pytest.raises(SceneError, match="scene: expected a JSON object, got list"):
        decode([])


def test_apply_rejects_joints_of_another_cell_and_changes_nothing(
    plain_engine: SimEngine, mirror: SceneMirror
) -> None:
    good = capture(plain_engine.world, plain_engine.now)
    robot = dict(good.robot_joints)
    del robot["slide_B"]
    robot["axis_7"] = 0.0
    bad = SceneState(good.t, good.parts, robot, good.fixture_joints)
    with pytest.raises(SceneError, match=r"scene\.robot_joints: missing slide_B; unknown axis_7"):
        mirror.apply(bad)
    assert mirror.world.parts == {}
    mirror.apply(good)
    assert sorted(mirror.world.parts) == sorted(plain_engine.world.parts)
