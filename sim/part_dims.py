"""The parts' dimensions the emulated cell builds its bodies from (mm, kg).

One source: the `parts:` section of the plan file, read through `plans.loader`. The sim
never invents its own numbers; a plan without one of the parts or dimensions it needs is
an error naming what is missing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from plans.loader import load_plan
from plans.model import Part

DEFAULT_PLAN = Path(__file__).resolve().parents[1] / "plans" / "shaft_gear_pin.yaml"


@dataclass(frozen=True)
class ShaftDims:
    length: float
    diameter: float
    base_diameter: float
    base_height: float
    cross_hole_diameter: float
    cross_hole_from_top: float
    mass: float
    tip_chamfer: float = 0.0
    """45 deg lead-in on the tip (mm): what lets a bore slightly off the axis find it."""
    cross_hole_chamfer: float = 0.0

    @property
    def cross_hole_z(self) -> float:
        """Height of the cross-hole's axis above the base's bottom face."""
        return self.length - self.cross_hole_from_top


@dataclass(frozen=True)
class GearDims:
    diameter: float
    thickness: float
    bore_diameter: float
    mass: float
    step_diameter: float = 0.0
    step_height: float = 0.0
    bore_chamfer: float = 0.0

    @property
    def height(self) -> float:
        """Overall height, the step included."""
        return self.thickness + self.step_height


@dataclass(frozen=True)
class PinDims:
    length: float
    diameter: float
    mass: float


@dataclass(frozen=True)
class PartDims:
    shaft: ShaftDims
    small_gear: GearDims
    big_gear: GearDims
    pin: PinDims


def _gear(part: Part, stepped: bool) -> GearDims:
    return GearDims(
        diameter=part.dim("diameter"),
        thickness=part.dim("thickness"),
        bore_diameter=part.dim("bore_diameter"),
        mass=part.mass_kg,
        step_diameter=part.dim("step_diameter") if stepped else 0.0,
        step_height=part.dim("step_height") if stepped else 0.0,
        bore_chamfer=part.dimensions.get("bore_chamfer", 0.0),
    )


def load_part_dims(plan_path: Path = DEFAULT_PLAN) -> PartDims:
    parts = load_plan(plan_path).part_map
    missing = [n for n in ("shaft", "small_gear", "big_gear", "pin") if n not in parts]
    if missing:
        raise ValueError(f"plan {plan_path} lacks the part(s) {', '.join(missing)}")
    shaft, pin = parts["shaft"], parts["pin"]
    return PartDims(
        shaft=ShaftDims(
            length=shaft.dim("length"),
            diameter=shaft.dim("diameter"),
            base_diameter=shaft.dim("base_diameter"),
            base_height=shaft.dim("base_height"),
            cross_hole_diameter=shaft.dim("cross_hole_diameter"),
            cross_hole_from_top=shaft.dim("cross_hole_from_top"),
            mass=shaft.mass_kg,
            tip_chamfer=shaft.dimensions.get("tip_chamfer", 0.0),
            cross_hole_chamfer=shaft.dimensions.get("cross_hole_chamfer", 0.0),
        ),
        small_gear=_gear(parts["small_gear"], stepped=True),
        big_gear=_gear(parts["big_gear"], stepped=False),
        pin=PinDims(length=pin.dim("length"), diameter=pin.dim("diameter"), mass=pin.mass_kg),
    )
