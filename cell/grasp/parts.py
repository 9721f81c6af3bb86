"""The part models the planner grasps against (mm, kg).

One source: the plan's `parts:` section (`plans.loader.load_plan(path).parts`). Without a
plan file the product's published figures, which are the same numbers the plan file holds.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

from plans.loader import load_plan
from plans.model import Feature, Part, Shape

DEFAULT_PLAN = Path(__file__).resolve().parents[2] / "plans" / "shaft_gear_pin.yaml"

PUBLISHED_PARTS: tuple[Part, ...] = (
    Part(
        name="shaft",
        shape=Shape.CYLINDER,
        dimensions={
            "length": 120.0,
            "diameter": 16.0,
            "base_diameter": 40.0,
            "base_height": 20.0,
            "cross_hole_diameter": 5.0,
            "cross_hole_from_top": 10.0,
            "tip_chamfer": 1.0,
            "cross_hole_chamfer": 0.5,
        },
        mass_kg=0.35,
        features=(Feature.BASE, Feature.CROSS_HOLE),
        orientations=("lying", "standing"),
    ),
    Part(
        name="small_gear",
        shape=Shape.DISK,
        dimensions={
            "diameter": 45.0,
            "thickness": 10.0,
            "step_diameter": 28.0,
            "step_height": 5.0,
            "bore_diameter": 16.5,
            "bore_chamfer": 0.5,
        },
        mass_kg=0.12,
        features=(Feature.STEP, Feature.BORE),
        orientations=("step_up", "step_down"),
    ),
    Part(
        name="big_gear",
        shape=Shape.DISK,
        dimensions={
            "diameter": 62.0,
            "thickness": 10.0,
            "bore_diameter": 16.5,
            "bore_chamfer": 0.5,
        },
        mass_kg=0.22,
        features=(Feature.BORE,),
        orientations=("flat",),
    ),
    Part(
        name="pin",
        shape=Shape.PIN,
        dimensions={"length": 30.0, "diameter": 4.5},
        mass_kg=0.004,
        orientations=("in_holder",),
    ),
)


def part_map(parts: Iterable[Part]) -> dict[str, Part]:
    return {p.name: p for p in parts}


def load_parts(plan_path: Path | None = None) -> Mapping[str, Part]:
    """The parts of a plan file; the published figures when no plan is given and the
    product's plan file is not there yet."""
    if plan_path is None and not DEFAULT_PLAN.exists():
        return part_map(PUBLISHED_PARTS)
    return part_map(load_plan(plan_path or DEFAULT_PLAN).parts)
