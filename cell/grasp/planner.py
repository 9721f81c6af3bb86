"""Grasp planning for one located part: candidates, verdicts, the plan to execute.

1. Place the part's solid from its model at the located pose (`geometry.place`) and check
   the measurement agrees with the model.
2. Choose the finger configuration from the part's shape and size (`fingers.choose_config`).
3. Generate candidates: yaws (round parts: every `disk_yaw_step_deg` over the pad pattern's
   symmetry; long parts: both sides of the axis; blocks: every 45 deg), positions along a
   long part's axis, heights on a flat or upright part.
4. For each: opening = grasp size + 2 x margin, within the course; the fingertips clear the
   support and the palm the part's top; every pad meets the part properly (no corner, step,
   feature or graze); the preshaped fingers clear the keep-outs; the contacts' wrench space
   is force closure (epsilon >= `min_epsilon`); the poses are reachable. Any failure makes
   the candidate invalid with every reason found.
5. Rank the valid ones by epsilon, then hull volume, then clearance to keep-outs, then the
   smallest wrist turn from the yaw the arm arrives with; the first is the best.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import structlog

from cell.grasp.candidates import GraspFrame, grasp_frames
from cell.grasp.checks import keepout_gap, measurement_problems, payload_problems
from cell.grasp.contacts import pad_contact
from cell.grasp.fingers import (
    FINGER_COUNT,
    choose_config,
    course_problems,
    finger_lines,
    finger_travel_mm,
    tool_axes,
)
from cell.grasp.geometry import PlacedPart, part_extent, place
from cell.grasp.model import (
    CandidateStatus,
    GraspCandidate,
    GraspPlan,
    GraspQuality,
    Keepout,
    LocatedPart,
)
from cell.grasp.poses import grasp_poses, wrap_deg
from cell.grasp.quality import ContactPoint, grasp_quality
from cell.grasp.reach import Reachability
from cell.grasp.settings import GraspSettings
from drivers.devices.interfaces import FingerConfig
from drivers.galil.io_map import FINGER_ROTATION_DEG
from plans.model import Part

log = structlog.get_logger(__name__)

POS1_TOOL_YAW_DEG = 180.0
"""Tool yaw at the search pose POS1 (tool x along base -x), the default reference."""

_NO_QUALITY = GraspQuality(epsilon=0.0, volume=0.0)


class GraspPlanningError(ValueError):
    """No candidate grasp is valid; the candidates say why each one is not."""

    def __init__(self, part: str, candidates: tuple[GraspCandidate, ...]) -> None:
        self.part = part
        self.candidates = candidates
        reasons = sorted({r for c in candidates for r in c.reasons})
        shown = "; ".join(reasons[:5]) + (
            f"; and {len(reasons) - 5} more" if len(reasons) > 5 else ""
        )
        super().__init__(f"no valid grasp for {part} among {len(candidates)} candidates: {shown}")


class _QualityCache:
    """Wrench-space quality is unchanged by a rigid motion of the contacts and the centre of
    mass together, so candidates that differ only by a turn about a round part's axis (the
    same contacts seen from the gripper) share one hull computation."""

    def __init__(self, placed: PlacedPart, s: GraspSettings) -> None:
        self._placed = placed
        self._s = s
        self._known: dict[tuple[float, ...], GraspQuality] = {}

    def quality(self, points: list[ContactPoint], frame: GraspFrame) -> GraspQuality:
        x, y = tool_axes(frame.yaw_deg)
        to_tool = np.vstack([x, y, np.array([0.0, 0.0, -1.0])])
        origin = np.asarray(frame.centre)
        key_parts = [to_tool @ (np.asarray(self._placed.centre_of_mass) - origin)]
        for p in points:
            key_parts.append(to_tool @ (np.asarray(p.position) - origin))
            key_parts.append(to_tool @ np.asarray(p.normal))
        key = tuple(round(float(v), 4) for v in np.concatenate(key_parts))
        if key not in self._known:
            self._known[key] = grasp_quality(
                points,
                self._placed.centre_of_mass,
                self._placed.characteristic_length_mm,
                self._s.friction_coefficient,
                self._s.friction_cone_edges,
            )
        return self._known[key]


def _evaluate(
    frame: GraspFrame,
    config: FingerConfig,
    placed: PlacedPart,
    part_problems: list[str],
    keepouts: Sequence[Keepout],
    reach: Reachability | None,
    s: GraspSettings,
    cache: _QualityCache,
) -> GraspCandidate:
    g = s.gripper
    solid = placed.solid
    opening = frame.grasp_size_mm + 2.0 * s.opening_margin_mm
    problems = list(part_problems)
    problems += course_problems(frame.grasp_size_mm, opening, g)
    zc = frame.centre[2]
    pad_bottom, _ = g.pad_span_z(zc)
    if pad_bottom < solid.support_z + s.clearance_mm:
        problems.append(
            f"fingertips would hit the supporting surface: pad bottom at z {pad_bottom:.1f} mm, "
            f"support at {solid.support_z:.1f} mm (clearance {s.clearance_mm:.1f} mm)"
        )
    palm = g.palm_z(zc)
    if palm < solid.top_z + s.clearance_mm:
        problems.append(
            f"palm would hit the part's top: palm at z {palm:.1f} mm, top at "
            f"{solid.top_z:.1f} mm (clearance {s.clearance_mm:.1f} mm)"
        )
    lines = finger_lines(config, frame.yaw_deg, frame.centre, g)
    points: list[ContactPoint] = []
    every_pad_touches = True
    for line in lines:
        contact = pad_contact(solid, line, zc, frame.grasp_radius_mm, s)
        problems += contact.problems
        points += contact.points
        every_pad_touches = every_pad_touches and bool(contact.points)
    clearance, keepout_problems = keepout_gap(lines, opening, keepouts, s)
    problems += keepout_problems
    quality = _NO_QUALITY
    if every_pad_touches:
        quality = cache.quality(points, frame)
        if quality.epsilon < s.min_epsilon:
            problems.append(
                f"not force closure: epsilon {quality.epsilon:.4f} below {s.min_epsilon:.4f}"
            )
    rise = max(s.approach_distance_mm, solid.top_z + s.clearance_mm - pad_bottom)
    poses = grasp_poses(frame.centre, frame.yaw_deg, g.centre_offset_mm, rise, s.lift_distance_mm)
    if reach is not None and not problems:
        reached = reach.reach(poses)
        if isinstance(reached, str):
            problems.append(reached)
        else:
            poses = reached
    return GraspCandidate(
        config=config,
        fingers=FINGER_COUNT[config],
        yaw_deg=frame.yaw_deg,
        centre_mm=frame.centre,
        opening_mm=opening,
        status=CandidateStatus.INVALID if problems else CandidateStatus.VALID,
        reasons=tuple(problems),
        quality=quality,
        poses=poses,
        clearance_mm=clearance,
    )


def _rank(
    candidates: list[GraspCandidate], reference_yaw: float, tolerance: float
) -> list[GraspCandidate]:
    """Valid candidates best first (quality ties broken by clearance, then wrist turn)."""

    def turn(c: GraspCandidate) -> float:
        return abs(wrap_deg(c.yaw_deg - reference_yaw))

    def key(c: GraspCandidate) -> tuple[float, float, float, float]:
        eps = round(c.quality.epsilon / tolerance) * tolerance
        vol = round(c.quality.volume / tolerance) * tolerance
        return (-eps, -vol, -min(c.clearance_mm, 1e9), turn(c))

    return sorted(candidates, key=key)


def plan_candidates(
    located: LocatedPart,
    part: Part,
    settings: GraspSettings | None = None,
    *,
    reach: Reachability | None = None,
    keepouts: Sequence[Keepout] = (),
    reference_yaw_deg: float = POS1_TOOL_YAW_DEG,
    config: FingerConfig | None = None,
) -> tuple[FingerConfig, tuple[GraspCandidate, ...]]:
    """Every candidate for the part, classified and ranked (best first, invalid last)."""
    s = settings or GraspSettings()
    placed = place(part, located, s.pin_stand_out_mm)
    part_problems = measurement_problems(part, located, placed, s)
    if config is None:
        config = choose_config(part.shape, *part_extent(placed), s)
    part_problems += payload_problems(part, config, s)
    cache = _QualityCache(placed, s)
    judged = [
        _evaluate(frame, config, placed, part_problems, keepouts, reach, s, cache)
        for frame in grasp_frames(placed, located, config, reference_yaw_deg, s)
    ]
    valid = _rank([c for c in judged if c.valid], reference_yaw_deg, s.tie_tolerance)
    invalid = [c for c in judged if not c.valid]
    if valid:
        valid[0] = replace(valid[0], status=CandidateStatus.BEST)
    return config, (*valid, *invalid)


def executing(
    part: str,
    config: FingerConfig,
    chosen: GraspCandidate,
    candidates: tuple[GraspCandidate, ...],
    s: GraspSettings,
) -> GraspPlan:
    """The plan that executes `chosen` (the candidates ranked as given)."""
    return GraspPlan(
        part=part,
        config=config,
        finger_rotation_deg=FINGER_ROTATION_DEG[int(config)],
        fingers=chosen.fingers,
        opening_mm=chosen.opening_mm,
        finger_travel_mm=finger_travel_mm(chosen.opening_mm, s.gripper),
        poses=chosen.poses,
        quality=chosen.quality,
        yaw_deg=chosen.yaw_deg,
        centre_mm=chosen.centre_mm,
        candidates=candidates,
    )


def plan_grasp(
    located: LocatedPart,
    part: Part,
    settings: GraspSettings | None = None,
    *,
    reach: Reachability | None = None,
    keepouts: Sequence[Keepout] = (),
    reference_yaw_deg: float = POS1_TOOL_YAW_DEG,
    config: FingerConfig | None = None,
) -> GraspPlan:
    """The grasp to execute for a located part; GraspPlanningError if none is valid.

    `reach` checks the poses against the arm (e.g. `Irb140Reach(search_pose_joints)`);
    without it reachability is not checked. `keepouts` are neighbouring parts the
    preshaped fingers must clear. `reference_yaw_deg` is the tool yaw the arm arrives
    with, which breaks ties toward the smallest wrist turn. `config` forces a finger
    configuration (an operation of the plan file names one); by default the part's own.
    """
    s = settings or GraspSettings()
    config, candidates = plan_candidates(
        located,
        part,
        s,
        reach=reach,
        keepouts=keepouts,
        reference_yaw_deg=reference_yaw_deg,
        config=config,
    )
    if not candidates or candidates[0].status is not CandidateStatus.BEST:
        log.warning("grasp.no_valid_candidate", part=located.part, candidates=len(candidates))
        raise GraspPlanningError(located.part, candidates)
    plan = executing(located.part, config, candidates[0], candidates, s)
    log.info(
        "grasp.planned",
        part=located.part,
        config=int(config),
        fingers=plan.fingers,
        opening_mm=round(plan.opening_mm, 1),
        yaw_deg=round(plan.yaw_deg, 1),
        epsilon=round(plan.quality.epsilon, 4),
        volume=plan.quality.volume,
        valid=sum(1 for c in candidates if c.valid),
        invalid=sum(1 for c in candidates if not c.valid),
    )
    return plan
