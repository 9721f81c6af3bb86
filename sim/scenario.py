"""Scenarios: which parts lie where when the emulated cell starts, and what changes later.

A scenario file (YAML, see sim/scenarios/) lists parts by kind, the place each lies in (a
search pose's subregion, the pin holder, or an exact position) and how it lies; whatever
is not given (position in the subregion, yaw) is drawn from the seed, so one file and one
seed always give the same table. Timed events move parts between searches (an operator
tidying up, a part knocked aside).
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import numpy.typing as npt
import structlog
import yaml
from pydantic import BaseModel, ConfigDict, Field, model_validator

from drivers.rapid.irb140 import quat_from_matrix
from plans.layout import CellLayout, Rect
from sim.part_dims import PartDims
from sim.world import Quat, Vec3, World

log = structlog.get_logger(__name__)

SCENARIO_DIR = Path(__file__).with_name("scenarios")

ORIENTATIONS: dict[str, tuple[str, ...]] = {
    "shaft": ("lying", "standing"),
    "small_gear": ("step_down", "step_up"),
    "big_gear": ("flat",),
    "pin": ("in_holder", "lying"),
}
DROP_HEIGHT_MM = 0.5
"""Parts are put this far above their resting height and settle under gravity."""
_MAX_TRIES = 500


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PartSpec(_Strict):
    kind: str
    name: str | None = None
    """Defaults to the kind, then kind_2, kind_3 ... for repeats."""
    region: str | None = Field(
        None, description="a search pose (POS1..) whose subregion the part lies in, or pin_holder"
    )
    position_mm: tuple[float, float] | None = None
    yaw_deg: float | None = None
    orientation: str | None = None

    @model_validator(mode="after")
    def _check(self) -> PartSpec:
        if self.kind not in ORIENTATIONS:
            raise ValueError(f"unknown part kind {self.kind!r} (known: {', '.join(ORIENTATIONS)})")
        if self.orientation is not None and self.orientation not in ORIENTATIONS[self.kind]:
            raise ValueError(
                f"{self.kind} cannot lie {self.orientation!r} "
                f"(choose from {', '.join(ORIENTATIONS[self.kind])})"
            )
        if self.region is None and self.position_mm is None:
            raise ValueError(f"{self.kind}: give a region or a position_mm")
        return self

    @property
    def lies(self) -> str:
        return self.orientation or ORIENTATIONS[self.kind][0]


class DeviceStart(_Strict):
    """Where the devices are at power-up (the controllers' programs home them)."""

    arm_joints_deg: tuple[float, float, float, float, float, float] | None = None
    fingers_mm: tuple[float, float, float] = (20.0, 20.0, 20.0)
    finger_rotation_deg: float = 0.0
    jaws_mm: float = 10.0
    """The fixture's jaws' opening from closed (axis A)."""
    fixture_rotation_deg: float = 0.0
    fixture_fingers_mm: tuple[float, float] = (10.0, 10.0)
    """The fixture's finger pairs (axes C and D), mm from their home switches."""


class MoveEvent(_Strict):
    at_s: float = Field(gt=0, description="sim time of the move")
    part: str
    to_region: str
    orientation: str | None = None


class Scenario(_Strict):
    name: str
    description: str = ""
    devices: DeviceStart = DeviceStart()
    parts: tuple[PartSpec, ...] = ()
    events: tuple[MoveEvent, ...] = ()


def load_scenario(path: Path) -> Scenario:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ValueError(f"cannot read scenario {path}: {exc}") from exc
    if not isinstance(data, dict):
        raise ValueError(f"scenario {path} is not a YAML mapping")
    return Scenario.model_validate(data)


def builtin_scenario(name: str) -> Scenario:
    path = SCENARIO_DIR / f"{name}.yaml"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml")))
        raise ValueError(f"no built-in scenario {name!r} (known: {known})")
    return load_scenario(path)


# --- poses of parts lying on the table ------------------------------------------------


def footprint_radius(kind: str, orientation: str, dims: PartDims) -> float:
    if kind == "shaft":
        return dims.shaft.length / 2 if orientation == "lying" else dims.shaft.base_diameter / 2
    if kind == "small_gear":
        return dims.small_gear.diameter / 2
    if kind == "big_gear":
        return dims.big_gear.diameter / 2
    return dims.pin.length / 2


def _matrix(x: npt.NDArray[np.float64], z: npt.NDArray[np.float64]) -> Quat:
    y = np.cross(z, x)
    return quat_from_matrix(np.column_stack([x, y, z]))


def resting_pose(
    kind: str, orientation: str, x: float, y: float, yaw_deg: float, table_z: float, dims: PartDims
) -> tuple[Vec3, Quat]:
    """Origin pose (mm, quaternion w first) of a part put down at (x, y) with a yaw.

    For a lying shaft (x, y) is the middle of its axis and the yaw is the direction from base
    to tip; for everything else (x, y) is the part's axis on the table.
    """
    yaw = math.radians(yaw_deg)
    c, s = math.cos(yaw), math.sin(yaw)
    up = np.array([0.0, 0.0, 1.0])
    z0 = table_z + DROP_HEIGHT_MM
    if kind == "shaft" and orientation == "lying":
        d = dims.shaft
        axis = np.array([c, s, 0.0])
        origin = np.array([x, y, z0 + d.base_diameter / 2]) - axis * d.length / 2
        return (float(origin[0]), float(origin[1]), float(origin[2])), _matrix(up, axis)
    if kind == "pin" and orientation == "lying":
        axis = np.array([c, s, 0.0])
        return (x, y, z0 + dims.pin.diameter / 2), _matrix(up, axis)
    heading = np.array([c, s, 0.0])
    if kind == "small_gear" and orientation == "step_down":
        # Plain face up: the gear's z (toward the step) points down.
        g = dims.small_gear
        return (x, y, z0 + g.height), _matrix(heading, -up)
    return (x, y, z0), _matrix(heading, up)


def pin_in_holder_pose(layout: CellLayout, dims: PartDims, hole_depth: float) -> tuple[Vec3, Quat]:
    hx, hy, top = layout.pin_holder.position_mm
    centre_z = top - hole_depth + dims.pin.length / 2 + DROP_HEIGHT_MM
    return (hx, hy, centre_z), (1.0, 0.0, 0.0, 0.0)


def _region_rect(layout: CellLayout, region: str) -> Rect:
    try:
        return layout.search_poses[region].subregion
    except KeyError:
        known = ", ".join(layout.search_poses)
        raise ValueError(
            f"unknown region {region!r} (search poses: {known}, or pin_holder)"
        ) from None


def _fixture_rect(layout: CellLayout) -> Rect:
    fx, fy, _ = layout.fixture.position_mm
    return Rect(centre_mm=(fx, fy), size_mm=layout.fixture.size_mm[:2])


class Placer:
    """Draws free spots in subregions (no overlap with other parts or the fixture)."""

    def __init__(self, world: World, seed: int) -> None:
        self.world = world
        self.rng = random.Random(seed)
        self.taken: dict[str, tuple[float, float, float]] = {}

    def spot(self, name: str, region: str, radius: float) -> tuple[float, float]:
        rect = _region_rect(self.world.layout, region)
        fixture = _fixture_rect(self.world.layout)
        hx, hy = rect.size_mm[0] / 2 - radius, rect.size_mm[1] / 2 - radius
        if hx < 0 or hy < 0:
            raise ValueError(f"{name} ({2 * radius:g} mm) does not fit in {region}'s subregion")
        for _ in range(_MAX_TRIES):
            x = rect.centre_mm[0] + self.rng.uniform(-hx, hx)
            y = rect.centre_mm[1] + self.rng.uniform(-hy, hy)
            if fixture.contains(x, y, margin=-radius):
                continue
            if all(
                math.hypot(x - ox, y - oy) > radius + r + 5.0
                for other, (ox, oy, r) in self.taken.items()
                if other != name
            ):
                self.taken[name] = (x, y, radius)
                return x, y
        raise ValueError(f"no free spot for {name} in {region} after {_MAX_TRIES} tries")

    def put(
        self,
        name: str,
        kind: str,
        orientation: str,
        region: str | None,
        position: tuple[float, float] | None,
        yaw: float | None,
    ) -> tuple[Vec3, Quat]:
        w = self.world
        if kind == "pin" and orientation == "in_holder":
            return pin_in_holder_pose(w.layout, w.dims, w.table_geometry.pin_hole_depth)
        radius = footprint_radius(kind, orientation, w.dims)
        if position is None:
            if region is None:
                raise ValueError(f"{name}: no region and no position")
            position = self.spot(name, region, radius)
        else:
            self.taken[name] = (position[0], position[1], radius)
        yaw_deg = yaw if yaw is not None else self.rng.uniform(0.0, 360.0)
        return resting_pose(
            kind, orientation, position[0], position[1], yaw_deg, w.layout.table_z_mm, w.dims
        )


def _names(specs: tuple[PartSpec, ...]) -> list[str]:
    counts: dict[str, int] = {}
    names = []
    for spec in specs:
        if spec.name is not None:
            names.append(spec.name)
            continue
        counts[spec.kind] = counts.get(spec.kind, 0) + 1
        n = counts[spec.kind]
        names.append(spec.kind if n == 1 else f"{spec.kind}_{n}")
    if len(set(names)) != len(names):
        raise ValueError(f"scenario part names are not unique: {names}")
    return names


def place_parts(world: World, scenario: Scenario, seed: int) -> dict[str, PartSpec]:
    """Put the scenario's parts into the world; returns name -> spec."""
    placer = Placer(world, seed)
    placed: dict[str, PartSpec] = {}
    for name, spec in zip(_names(scenario.parts), scenario.parts, strict=True):
        pos, quat = placer.put(
            name, spec.kind, spec.lies, spec.region, spec.position_mm, spec.yaw_deg
        )
        world.add_part(name, spec.kind, pos, quat)
        placed[name] = spec
    log.info("sim.scenario_placed", scenario=scenario.name, seed=seed, parts=list(placed))
    return placed
