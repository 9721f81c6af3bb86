"""The scene a camera frame depends on, taken from the physics world and put into a mirror.

The world side `capture`s a SceneState (cheap: one PyBullet call per part and per
articulated body); the camera side `decode`s it and `SceneMirror.apply`s it to a render-only
World in its own PyBullet client, then renders there. What a frame depends on is the parts
present (name, kind), every moving body's pose and every joint of the robot (arm, finger
slides and rotations) and of the fixture (jaws, rotation). The table, the robot's and the
fixture's bases never move (fixed bases at the layout's places) and nothing changes a
body's colours or textures; the gripper's light output is not rendered (SimCamera's
lighting is its own), so none of these is in the state.

Poses are the bodies' PyBullet base frames (their centre-of-mass frames, metres) and the
joint positions PyBullet's own (rad, m), exactly as the world holds them: JSON carries a
float exactly, so the mirror sets the same doubles and renders the same pixels (a
conversion to the URDF frame in mm and back would not round-trip bit for bit).
Quaternions are w first, as everywhere in FlexCell.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Mapping
from dataclasses import dataclass
from types import TracebackType
from typing import Annotated

import numpy as np
import numpy.typing as npt
import pybullet as p
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
)

from plans.layout import CellLayout
from sim.models.parts import PART_KINDS
from sim.models.urdf import MM
from sim.part_dims import PartDims
from sim.settings import SimSettings
from sim.world import Quat, Vec3, World, to_wxyz, to_xyzw

QUATERNION_NORM_TOLERANCE = 1e-6
"""How far from 1 a decoded quaternion's norm may be (PyBullet's own are unit to ~1e-15)."""


class SceneError(ValueError):
    """A scene that cannot be decoded or applied (names the field or the part and why)."""


@dataclass(frozen=True)
class PartState:
    name: str
    kind: str
    position_m: Vec3
    """The body's PyBullet base (centre-of-mass) frame origin, metres, base frame."""
    quaternion: Quat
    """Orientation of that frame, w first."""


@dataclass(frozen=True)
class SceneState:
    t: float
    """Sim time of the snapshot, s."""
    parts: tuple[PartState, ...]
    """The parts in the world, in the order they were added."""
    robot_joints: Mapping[str, float]
    """Every moving joint of the robot by URDF name: arm axes (rad), finger slides (m),
    finger rotations (rad)."""
    fixture_joints: Mapping[str, float]
    """Every moving joint of the fixture: the jaw slides (m), the rotation (rad)."""


# --- the world side -------------------------------------------------------------------------


@dataclass(frozen=True)
class _Joints:
    names: tuple[str, ...]
    indices: tuple[int, ...]


def _moving_joints(client: int, body: int, by_name: Mapping[str, int]) -> _Joints:
    moving = [
        (name, index)
        for name, index in by_name.items()
        if p.getJointInfo(body, index, physicsClientId=client)[2] != p.JOINT_FIXED
    ]
    moving.sort(key=lambda item: item[1])
    return _Joints(tuple(n for n, _ in moving), tuple(i for _, i in moving))


_joint_cache: weakref.WeakKeyDictionary[World, tuple[_Joints, _Joints]] = (
    weakref.WeakKeyDictionary()
)


def _world_joints(world: World) -> tuple[_Joints, _Joints]:
    """The robot's and the fixture's moving joints (looked up once per world)."""
    cached = _joint_cache.get(world)
    if cached is None:
        cached = (
            _moving_joints(world.client, world.robot, world.robot_joints),
            _moving_joints(world.client, world.fixture, world.fixture_joints),
        )
        _joint_cache[world] = cached
    return cached


def _joint_values(client: int, body: int, joints: _Joints) -> dict[str, float]:
    states = p.getJointStates(body, joints.indices, physicsClientId=client)
    return {name: float(state[0]) for name, state in zip(joints.names, states, strict=True)}


def capture(world: World, now: float) -> SceneState:
    """The scene as it is now (call on the world's thread, between physics steps)."""
    c = world.client
    parts = []
    for part in world.parts.values():
        pos, orn = p.getBasePositionAndOrientation(part.body, physicsClientId=c)
        parts.append(
            PartState(
                part.name, part.kind, (float(pos[0]), float(pos[1]), float(pos[2])), to_wxyz(orn)
            )
        )
    robot, fixture = _world_joints(world)
    return SceneState(
        t=now,
        parts=tuple(parts),
        robot_joints=_joint_values(c, world.robot, robot),
        fixture_joints=_joint_values(c, world.fixture, fixture),
    )


def encode(state: SceneState) -> dict[str, object]:
    """JSON-safe form: {"t", "parts": [{"name", "kind", "position_m", "quaternion"}],
    "robot_joints": {name: value}, "fixture_joints": {name: value}}."""
    return {
        "t": state.t,
        "parts": [
            {
                "name": part.name,
                "kind": part.kind,
                "position_m": list(part.position_m),
                "quaternion": list(part.quaternion),
            }
            for part in state.parts
        ],
        "robot_joints": dict(state.robot_joints),
        "fixture_joints": dict(state.fixture_joints),
    }


# --- decoding (the camera side) -------------------------------------------------------------

_Finite = Annotated[float, Field(strict=True, allow_inf_nan=False)]
"""A JSON number (not a numeric string), finite."""
_Name = Annotated[str, Field(strict=True, min_length=1)]


class _Wire(BaseModel):
    model_config = ConfigDict(extra="forbid")


class _PartWire(_Wire):
    name: _Name
    kind: _Name
    position_m: tuple[_Finite, _Finite, _Finite]
    quaternion: tuple[_Finite, _Finite, _Finite, _Finite]

    @field_validator("position_m", "quaternion", mode="before")
    @classmethod
    def _length(cls, value: object, info: ValidationInfo) -> object:
        n, form = (3, "[x, y, z]") if info.field_name == "position_m" else (4, "[w, x, y, z]")
        if not isinstance(value, list | tuple) or len(value) != n:
            raise ValueError(f"expected {n} numbers {form}, got {value!r}")
        return value

    @field_validator("kind")
    @classmethod
    def _known_kind(cls, kind: str) -> str:
        if kind not in PART_KINDS:
            raise ValueError(f"unknown part kind {kind!r} (known: {', '.join(PART_KINDS)})")
        return kind

    @field_validator("quaternion")
    @classmethod
    def _unit(cls, q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        norm = math.sqrt(sum(v * v for v in q))
        if abs(norm - 1.0) > QUATERNION_NORM_TOLERANCE:
            raise ValueError(f"quaternion must be unit, its norm is {norm:.9g}")
        return q


class _SceneWire(_Wire):
    t: _Finite = Field(ge=0)
    parts: Annotated[list[_PartWire], Field(strict=True)]
    robot_joints: dict[_Name, _Finite]
    fixture_joints: dict[_Name, _Finite]


def _field(loc: tuple[int | str, ...]) -> str:
    return ".".join(str(v) for v in loc) or "scene"


def decode(data: object) -> SceneState:
    """A SceneState from its encoded form; SceneError names the first bad field."""
    if not isinstance(data, dict):
        raise SceneError(f"scene: expected a JSON object, got {type(data).__name__}")
    try:
        wire = _SceneWire.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        msg = str(first["msg"]).removeprefix("Value error, ")
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise SceneError(f"scene.{_field(first['loc'])}: {msg}{more}") from None
    seen: set[str] = set()
    for i, part in enumerate(wire.parts):
        if part.name in seen:
            raise SceneError(f"scene.parts.{i}.name: a part named {part.name!r} is already listed")
        seen.add(part.name)
    return SceneState(
        t=wire.t,
        parts=tuple(
            PartState(part.name, part.kind, part.position_m, part.quaternion) for part in wire.parts
        ),
        robot_joints=wire.robot_joints,
        fixture_joints=wire.fixture_joints,
    )


# --- the mirror -----------------------------------------------------------------------------


def _check_joints(body: str, got: Mapping[str, float], expected: _Joints) -> None:
    problems = []
    missing = [n for n in expected.names if n not in got]
    if missing:
        problems.append(f"missing {', '.join(missing)}")
    unknown = [n for n in got if n not in expected.names]
    if unknown:
        problems.append(f"unknown {', '.join(unknown)}")
    if problems:
        raise SceneError(
            f"scene.{body}_joints: {'; '.join(problems)}"
            f" (the {body}'s moving joints: {', '.join(expected.names)})"
        )


class SceneMirror:
    """A render-only copy of the cell in its own PyBullet DIRECT client: it is never
    stepped; `apply` sets it to a captured state. Use it on one thread only (the one that
    built it), as any World."""

    def __init__(self, settings: SimSettings, layout: CellLayout, dims: PartDims) -> None:
        self.world = World(settings, layout, dims)
        self._robot, self._fixture = _world_joints(self.world)
        self.t = 0.0

    @property
    def client(self) -> int:
        return self.world.client

    def apply(self, state: SceneState) -> None:
        """Add and remove parts by name, then set every part's pose and every joint. A
        state that does not fit this cell raises SceneError before anything changes."""
        _check_joints("robot", state.robot_joints, self._robot)
        _check_joints("fixture", state.fixture_joints, self._fixture)
        w, c = self.world, self.world.client
        wanted = {part.name: part for part in state.parts}
        for name, body in list(w.parts.items()):
            if name not in wanted or wanted[name].kind != body.kind:
                w.remove_part(name)
        for part in state.parts:
            if part.name not in w.parts:
                # Near its place (the centre of mass, not the URDF origin: the exact pose is
                # set from the state below, as every part's is).
                near = (part.position_m[0] / MM, part.position_m[1] / MM, part.position_m[2] / MM)
                w.add_part(part.name, part.kind, near, part.quaternion)
            p.resetBasePositionAndOrientation(
                w.parts[part.name].body,
                part.position_m,
                to_xyzw(part.quaternion),
                physicsClientId=c,
            )
        self._set_joints(w.robot, self._robot, state.robot_joints)
        self._set_joints(w.fixture, self._fixture, state.fixture_joints)
        self.t = state.t

    def _set_joints(self, body: int, joints: _Joints, values: Mapping[str, float]) -> None:
        # One call per body: each reset call recomputes the whole multibody's kinematics.
        p.resetJointStatesMultiDof(
            body,
            list(joints.indices),
            [[values[name]] for name in joints.names],
            physicsClientId=self.world.client,
        )

    def camera_matrix(self) -> npt.NDArray[np.float64]:
        """Base-from-camera (4x4, mm) of the mirrored robot, as World.camera_matrix."""
        return self.world.camera_matrix()

    def close(self) -> None:
        self.world.close()

    def __enter__(self) -> SceneMirror:
        return self

    def __exit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()
