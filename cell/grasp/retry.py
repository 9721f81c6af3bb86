"""The grasp to try after one that got no contact: not the same one again.

A grasp that closed without contact on some pad failed for a reason tied to where the
fingers met the part (which pad reached it first, what it pushed it against). A fresh
detection finds the part where it was, and the planner, given the same part, ranks the same
candidate first: repeating it repeats the failure. The retry takes the best valid candidate
that differs from every failed one, judged relative to the part (its centre and major axis
as located for each attempt), so a part nudged between the attempts does not make the same
grasp look new.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from cell.grasp.model import (
    CandidateStatus,
    GraspCandidate,
    GraspPlan,
    LocatedPart,
    Orientation,
)
from cell.grasp.planner import executing
from cell.grasp.poses import wrap_deg
from cell.grasp.settings import GraspSettings
from plans.model import Shape


def _part_yaw_deg(located: LocatedPart) -> float:
    """The located part's major axis; round parts have none (their yaw is not measured)."""
    if located.shape is Shape.BOX or (
        located.shape is Shape.CYLINDER and located.orientation is Orientation.LYING
    ):
        return located.yaw_deg
    return 0.0


@dataclass(frozen=True)
class TriedGrasp:
    """A grasp relative to the part it was planned for: the gripper centre in the part's
    frame (x along its major axis, z up from its support) and the tool yaw from that axis."""

    offset_mm: tuple[float, float, float]
    yaw_deg: float

    @classmethod
    def of(
        cls, centre_mm: tuple[float, float, float], yaw_deg: float, located: LocatedPart
    ) -> TriedGrasp:
        part_yaw = _part_yaw_deg(located)
        a = math.radians(part_yaw)
        dx, dy = centre_mm[0] - located.x_mm, centre_mm[1] - located.y_mm
        along = dx * math.cos(a) + dy * math.sin(a)
        across = -dx * math.sin(a) + dy * math.cos(a)
        up = centre_mm[2] - located.support_z_mm
        return cls((along, across, up), wrap_deg(yaw_deg - part_yaw))

    def same_as(self, other: TriedGrasp, s: GraspSettings) -> bool:
        """Whether the two put the fingers in the same place on the part."""
        moved = math.dist(self.offset_mm, other.offset_mm)
        turned = abs(wrap_deg(self.yaw_deg - other.yaw_deg))
        return moved <= s.retry_distinct_mm and turned <= s.retry_distinct_deg


def tried(plan: GraspPlan, located: LocatedPart) -> TriedGrasp:
    """The executed grasp of a plan, relative to the part it was planned for."""
    return TriedGrasp.of(plan.centre_mm, plan.yaw_deg, located)


def _plan_from(plan: GraspPlan, chosen: GraspCandidate, s: GraspSettings) -> GraspPlan:
    """`plan` executing `chosen` instead of its best candidate (marked best in its place)."""

    def status(c: GraspCandidate) -> CandidateStatus:
        if c is chosen:
            return CandidateStatus.BEST
        return CandidateStatus.VALID if c.valid else CandidateStatus.INVALID

    ranked = (chosen, *(c for c in plan.candidates if c is not chosen))
    candidates = tuple(replace(c, status=status(c)) for c in ranked)
    return executing(plan.part, plan.config, candidates[0], candidates, s)


def untried_plan(
    plan: GraspPlan, located: LocatedPart, failed: Sequence[TriedGrasp], s: GraspSettings
) -> GraspPlan | None:
    """The plan's best valid candidate unlike every failed grasp, as the plan to execute
    (the plan itself when its best is untried); None when every valid one was tried."""
    for candidate in plan.candidates:
        if not candidate.valid:
            continue
        attempt = TriedGrasp.of(candidate.centre_mm, candidate.yaw_deg, located)
        if any(attempt.same_as(f, s) for f in failed):
            continue
        return plan if candidate.status is CandidateStatus.BEST else _plan_from(plan, candidate, s)
    return None
