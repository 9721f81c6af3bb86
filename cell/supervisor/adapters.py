"""The supervisor's ports connected to FlexCell's vision service and grasp planner."""

from __future__ import annotations

import asyncio
import math
from collections.abc import Callable, Mapping, Sequence

import cv2
import numpy as np
import numpy.typing as npt

from cell.grasp.geometry import GeometryError
from cell.grasp.located import from_gear, from_shaft
from cell.grasp.model import GraspPlan, Keepout, LocatedPart, Orientation
from cell.grasp.planner import GraspPlanningError, plan_grasp
from cell.grasp.settings import GraspSettings
from cell.supervisor.ports import (
    CrossHole,
    Detection,
    NoGrasp,
    PlacementCheck,
    SequencePlanner,
    Solution,
    View,
)
from cell.vision.gears import pick_gear
from cell.vision.results import GearDetection, ShaftDetection
from cell.vision.service import VisionService
from plans.model import Operation, OperationKind, Part, Plan, Shape
from plans.settings import SolverSettings
from plans.solve import solve_plan

# Among two small gears in one view, the original took the one with the plain side up.
PREFERRED_ORIENTATION = {"small_gear": "step_down"}


def png(image: npt.NDArray[np.uint8] | None) -> bytes | None:
    if image is None:
        return None
    ok, data = cv2.imencode(".png", image)
    return data.tobytes() if ok else None


class VisionFinder:
    """`PartFinder` over `cell.vision.service.VisionService`."""

    def __init__(
        self,
        service: VisionService,
        parts: Mapping[str, Part],
        table_z_mm: float,
        gear_tolerance_mm: float,
    ) -> None:
        self.service = service
        self.parts = parts
        self.table_z = table_z_mm
        # Vision's own concentricity limit is tighter than its accuracy on a gear seen from
        # above; whether a gear is on the shaft is judged against the supervisor's tolerance.
        self.gear_tolerance_mm = gear_tolerance_mm

    async def find(self, view: View, parts: Sequence[Part]) -> list[Detection]:
        camera = self.service.camera_pose(view.flange)
        wanted = {p.name: p for p in parts}
        found: list[Detection] = []
        disks = [p for p in parts if p.shape is Shape.DISK]
        if disks:
            report = await self.service.find_gears(view.frame, camera)
            overlay = png(report.overlay)
            for part in disks:
                gear = pick_gear(report.items, part.name, PREFERRED_ORIENTATION.get(part.name))
                if gear is not None:
                    found.append(self._gear(gear, part, view, overlay))
        if "shaft" in wanted:
            background = None if view.background is None else view.background.image
            shaft_report = await self.service.find_shaft(view.frame, camera, background)
            usable = [s for s in shaft_report.items if not s.needs_depth]
            if usable:
                best = max(usable, key=lambda s: s.confidence)
                found.append(self._shaft(best, wanted["shaft"], view, png(shaft_report.overlay)))
        return found

    def _gear(
        self, gear: GearDetection, part: Part, view: View, overlay: bytes | None
    ) -> Detection:
        return Detection(from_gear(gear, self.table_z), gear.confidence, view.pose_name, overlay)

    def _shaft(
        self, shaft: ShaftDetection, part: Part, view: View, overlay: bytes | None
    ) -> Detection:
        located = from_shaft(shaft, part.name, self.table_z)
        return Detection(located, shaft.confidence, view.pose_name, overlay)

    async def cross_hole(
        self, view: View, axis_xy: tuple[float, float], hole_z: float
    ) -> CrossHole | None:
        camera = self.service.camera_pose(view.flange)
        report = await self.service.find_pin_hole(view.frame, camera, axis_xy, hole_z)
        if not report.items:
            return None
        best = max(report.items, key=lambda d: d.confidence)
        return CrossHole(best.hole_axis_deg, best.hole_z_mm)

    async def check_placement(
        self, view: View, operation: Operation, expected_mm: tuple[float, float, float]
    ) -> PlacementCheck:
        camera = self.service.camera_pose(view.flange)
        axis_xy = (expected_mm[0], expected_mm[1])
        part = self.parts[operation.part]
        if operation.kind is OperationKind.MOUNT and part.shape is Shape.DISK:
            check = await self.service.check_gear(
                view.frame, camera, part.name, axis_xy, expected_mm[2], operation.orientation
            )
            if math.isfinite(check.offset_mm):
                ok = check.offset_mm <= self.gear_tolerance_mm
                return PlacementCheck(ok, check.offset_mm, check.detail)
        elif operation.kind is OperationKind.INSERT and part.shape is Shape.PIN:
            check = await self.service.check_pin(view.frame, camera, axis_xy, expected_mm[2])
        elif operation.kind is OperationKind.REMOVE:
            check = await self.service.check_output(view.frame, camera, expected_mm)
        else:
            return PlacementCheck(True, 0.0, f"no vision check for a {operation.kind.value}")
        offset = check.offset_mm if math.isfinite(check.offset_mm) else math.inf
        return PlacementCheck(check.ok, offset, check.detail)


class PlannerGrasper:
    """`GraspPlanner` over `cell.grasp.planner.plan_grasp`, neighbours as keep-outs."""

    def __init__(self, parts: Mapping[str, Part], settings: GraspSettings) -> None:
        self.parts = parts
        self.settings = settings

    def plan(self, located: LocatedPart, others: Sequence[LocatedPart]) -> GraspPlan:
        keepouts = [
            k
            for o in others
            if math.hypot(o.x_mm - located.x_mm, o.y_mm - located.y_mm) > 1.0
            for k in self._keepouts(o)
        ]
        try:
            return plan_grasp(located, self.parts[located.part], self.settings, keepouts=keepouts)
        except (GraspPlanningError, GeometryError) as exc:
            raise NoGrasp(str(exc)) from exc

    def _keepouts(self, other: LocatedPart) -> list[Keepout]:
        """A neighbour as round keep-outs: one for a disk, a row of them along a lying bar."""
        part = self.parts[other.part]
        width = other.size.width_mm or part.dimensions.get("diameter", 10.0)
        length = other.size.length_mm
        if other.orientation is not Orientation.LYING or length is None:
            return [Keepout(other.x_mm, other.y_mm, width / 2, label=other.part)]
        radius = max(part.dimensions.get("base_diameter", 0.0), width) / 2
        yaw = math.radians(other.yaw_deg)
        half = length / 2
        count = max(2, math.ceil(length / radius))
        return [
            Keepout(
                other.x_mm + math.cos(yaw) * s,
                other.y_mm + math.sin(yaw) * s,
                radius,
                label=other.part,
            )
            for s in np.linspace(-half + radius, half - radius, count)
        ]


class MipSequencer:
    """`SequencePlanner` over `plans.solve.solve_plan`, solved on a worker thread."""

    def __init__(self, plan: Plan, settings: SolverSettings) -> None:
        self.plan = plan
        self.settings = settings

    async def solve(self, done: Sequence[str], observations: Mapping[str, str]) -> Solution:
        result = await asyncio.to_thread(
            solve_plan,
            self.plan,
            done=tuple(done),
            observed=dict(observations),
            settings=self.settings,
        )
        finished = set(done)
        return Solution(
            feasible=result.status != "infeasible",
            status=result.status,
            sequence=tuple(op.id for op in result.sequence if op.id not in finished),
            routes=dict(result.routes),
            objective_s=result.objective_s,
            message=result.reason or "",
        )


def mip_sequencer(settings: SolverSettings) -> Callable[[Plan], SequencePlanner]:
    def make(plan: Plan) -> SequencePlanner:
        return MipSequencer(plan, settings)

    return make
