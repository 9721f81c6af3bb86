"""The parts a plan has the fixture clamp, against the data sheet's grasp ranges."""

from __future__ import annotations

from pathlib import Path

import pytest

from plans.fixture_grasp import GRASP_RANGES, fixture_problems
from plans.layout import load_layout
from plans.loader import load_plan
from plans.model import Part, Plan
from plans.places import place_names
from plans.validate import cell_problems

PLANS = Path(__file__).resolve().parents[2] / "plans"


def with_part(plan: Plan, name: str, **update: object) -> Plan:
    """`plan` with part `name` changed (dimensions are merged into its own)."""
    parts: list[Part] = []
    for part in plan.parts:
        if part.name == name:
            dims = {**part.dimensions, **update.pop("dimensions", {})}  # type: ignore[dict-item]
            part = part.model_copy(update={"dimensions": dims, **update})
        parts.append(part)
    return plan.model_copy(update={"parts": tuple(parts)})


@pytest.fixture
def plan() -> Plan:
    return load_plan(PLANS / "shaft_gear_pin.yaml")


def test_the_data_sheet_ranges() -> None:
    assert {k: (r.min_mm, r.max_mm) for k, r in GRASP_RANGES.items()} == {
        "cylindrical": (30.0, 165.0),
        "square": (30.0, 160.0),
        "hexagonal": (25.0, 85.0),
        "inside": (90.0, 220.0),
    }


def test_the_cells_own_plans_fit_the_fixture(plan: Plan) -> None:
    assert fixture_problems(plan) == []
    assert fixture_problems(load_plan(PLANS / "gearbox.yaml")) == []


@pytest.mark.parametrize(
    ("base", "fits"), [(29.9, False), (30.0, True), (165.0, True), (166, False)]
)
def test_the_shafts_base_against_the_cylindrical_range(plan: Plan, base: float, fits: bool) -> None:
    problems = [
        str(p)
        for p in fixture_problems(with_part(plan, "shaft", dimensions={"base_diameter": base}))
    ]
    if fits:
        assert problems == []
        return
    # The shaft is clamped by fix_shaft and again by refix_subassembly.
    message = (
        f"the fixture cannot clamp part 'shaft' (base {base:g} mm): outside its cylindrical "
        "grasp range 30-165 mm (data sheet)"
    )
    assert problems == [f"operations[0].part: {message}", f"operations[4].part: {message}"]


def test_a_part_only_mounted_is_not_clamped(plan: Plan) -> None:
    assert fixture_problems(with_part(plan, "big_gear", dimensions={"diameter": 200.0})) == []


def test_a_gear_too_small_for_the_jaws_is_refused_by_the_cell(plan: Plan) -> None:
    small = with_part(plan, "small_gear", dimensions={"diameter": 25.0})
    places = place_names(load_layout(PLANS / "cell_layout.yaml"))
    problems = [str(p) for p in cell_problems(small, small.part_map, places)]
    assert problems == [
        "operations[2].part: the fixture cannot clamp part 'small_gear' (diameter 25 mm): "
        "outside its cylindrical grasp range 30-165 mm (data sheet)"
    ]


def test_a_bore_the_fixture_could_grasp_inside_is_named(plan: Plan) -> None:
    ring = with_part(plan, "small_gear", dimensions={"diameter": 240.0, "bore_diameter": 120.0})
    (problem,) = fixture_problems(ring)
    assert problem.message.endswith(
        "; its 120 mm bore is within the inside grasp range 90-220 mm, which FlexCell's "
        "fixture program does not do"
    )


def test_a_box_is_clamped_on_both_sides() -> None:
    gearbox = load_plan(PLANS / "gearbox.yaml")
    wide = with_part(gearbox, "housing", dimensions={"width": 20.0, "length": 170.0})
    (problem,) = fixture_problems(wide)
    assert problem.message == (
        "the fixture cannot clamp part 'housing' (length 170 mm, width 20 mm): outside its "
        "square grasp range 30-160 mm (data sheet)"
    )


def test_an_assembly_heavier_than_the_fixture_holds(plan: Plan) -> None:
    heavy = with_part(plan, "big_gear", mass_kg=10.0)
    assert [str(p) for p in fixture_problems(heavy)][-1].startswith("parts: the parts weigh 10.")
    assert "more than the fixture holds (10 kg, data sheet)" in str(fixture_problems(heavy)[-1])
