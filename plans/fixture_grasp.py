"""What the flexible fixture can hold: the data sheet's grasp ranges (thesis Table 2.5)
and its largest part (Table 2.4), checked against the parts a plan has it clamp.

The fixture grasps outside (its jaws close on the part) and inside (they open in a bore);
FlexCell's fixture program clamps outside only, so an inside grasp is named in the problem
but never planned.
"""

from __future__ import annotations

from dataclasses import dataclass

from plans.errors import PlanProblem
from plans.model import Feature, OperationKind, Part, Plan, Shape


@dataclass(frozen=True)
class GraspRange:
    min_mm: float
    max_mm: float

    def holds(self, size_mm: float) -> bool:
        return self.min_mm <= size_mm <= self.max_mm

    def __str__(self) -> str:
        return f"{self.min_mm:g}-{self.max_mm:g} mm"


GRASP_RANGES = {
    "cylindrical": GraspRange(30.0, 165.0),
    "square": GraspRange(30.0, 160.0),  # square or rectangular: each side
    "hexagonal": GraspRange(25.0, 85.0),  # no plan shape is hexagonal yet
    "inside": GraspRange(90.0, 220.0),
}
"""Table 2.5 of the thesis: min. and max. size of what the fixture grasps, by shape."""
MAX_PART_KG = 10.0
"""Max. weight of the grasped detail: what the fixture holds, the whole assembly."""

CLAMPING = (OperationKind.FIX, OperationKind.REFIX)


def _clamped(part: Part) -> tuple[str, list[tuple[str, float]]]:
    """(the grasp range's shape, [(what the jaws close on, its size mm)]): outside grasp."""
    if part.shape is Shape.BOX:
        return "square", [("length", part.dim("length")), ("width", part.dim("width"))]
    if part.has(Feature.BASE):
        return "cylindrical", [("base", part.dim("base_diameter"))]
    return "cylindrical", [("diameter", part.dim("diameter"))]


def fixture_problems(plan: Plan) -> list[PlanProblem]:
    """Each part the plan has the fixture clamp that its jaws cannot hold, and an assembly
    heavier than it holds; empty: it can."""
    problems: list[PlanProblem] = []
    parts = {part.name: part for part in plan.parts}
    for i, op in enumerate(plan.operations):
        part = parts.get(op.part)
        if op.kind not in CLAMPING or part is None:
            continue
        try:
            kind, sizes = _clamped(part)
        except KeyError as exc:
            problems.append(PlanProblem(f"operations[{i}].part", str(exc.args[0])))
            continue
        grasp = GRASP_RANGES[kind]
        outside = [(name, size) for name, size in sizes if not grasp.holds(size)]
        if not outside:
            continue
        what = ", ".join(f"{name} {size:g} mm" for name, size in outside)
        message = (
            f"the fixture cannot clamp part {part.name!r} ({what}): outside its {kind} grasp "
            f"range {grasp} (data sheet)"
        )
        bore = part.dimensions.get("bore_diameter")
        inside = GRASP_RANGES["inside"]
        if bore is not None and inside.holds(bore):
            message += (
                f"; its {bore:g} mm bore is within the inside grasp range {inside}, which "
                "FlexCell's fixture program does not do"
            )
        problems.append(PlanProblem(f"operations[{i}].part", message))
    total = sum(part.mass_kg for part in plan.parts)
    if total > MAX_PART_KG:
        problems.append(
            PlanProblem(
                "parts",
                f"the parts weigh {total:g} kg together, more than the fixture holds "
                f"({MAX_PART_KG:g} kg, data sheet)",
            )
        )
    return problems
