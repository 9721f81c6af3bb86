"""The grasp retried after one without contact is a different grasp on the part."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import pytest
from grasp_located import lying_shaft, small_gear

from cell.grasp.fingers import finger_travel_mm
from cell.grasp.model import CandidateStatus
from cell.grasp.planner import plan_grasp
from cell.grasp.poses import wrap_deg
from cell.grasp.retry import TriedGrasp, tried, untried_plan
from cell.grasp.settings import GraspSettings
from plans.model import Part

S = GraspSettings()


def test_after_a_failed_grasp_the_next_best_unlike_it_is_planned(
    parts: Mapping[str, Part],
) -> None:
    located = lying_shaft(yaw=245.45)
    plan = plan_grasp(located, parts["shaft"], S)
    retry = untried_plan(plan, located, [tried(plan, located)], S)
    assert retry is not None
    assert not tried(retry, located).same_as(tried(plan, located), S)
    # The runner-up is the same place turned half a turn: A on the other side of the axis.
    assert abs(wrap_deg(retry.yaw_deg - plan.yaw_deg)) == pytest.approx(180.0, abs=0.01)
    assert retry.centre_mm == pytest.approx(plan.centre_mm)
    assert retry.poses == retry.best.poses and retry.yaw_deg == retry.best.yaw_deg
    assert retry.finger_travel_mm == finger_travel_mm(retry.opening_mm, S.gripper)
    assert [c.status for c in retry.candidates].count(CandidateStatus.BEST) == 1
    assert len(retry.candidates) == len(plan.candidates)


def test_an_untried_best_is_the_plan_itself(parts: Mapping[str, Part]) -> None:
    located = lying_shaft(yaw=245.45)
    plan = plan_grasp(located, parts["shaft"], S)
    elsewhere = TriedGrasp((30.0, 0.0, 7.0), 90.0)
    assert untried_plan(plan, located, [elsewhere], S) is plan


def test_the_same_grasp_on_a_nudged_part_counts_as_tried(parts: Mapping[str, Part]) -> None:
    # Between the attempts the closing fingers pushed the shaft 2 mm and turned it 1 deg.
    before = lying_shaft(yaw=245.45)
    after = replace(before, x_mm=before.x_mm + 1.5, y_mm=before.y_mm - 1.3, yaw_deg=246.45)
    first = plan_grasp(before, parts["shaft"], S)
    again = plan_grasp(after, parts["shaft"], S)
    assert tried(again, after).same_as(tried(first, before), S)
    retry = untried_plan(again, after, [tried(first, before)], S)
    assert retry is not None and retry is not again


def test_when_every_valid_grasp_was_tried_there_is_none_left(parts: Mapping[str, Part]) -> None:
    located = small_gear()
    plan = plan_grasp(located, parts["small_gear"], S)
    every = [TriedGrasp.of(c.centre_mm, c.yaw_deg, located) for c in plan.candidates if c.valid]
    assert untried_plan(plan, located, every, S) is None
    # The best's fingertip heights (2 mm apart) are one grasp: the retry is turned.
    retry = untried_plan(plan, located, [tried(plan, located)], S)
    assert retry is not None
    assert abs(wrap_deg(retry.yaw_deg - plan.yaw_deg)) >= S.disk_yaw_step_deg - 1e-6


def test_distinct_grasps_are_told_apart_by_position_or_yaw() -> None:
    a = TriedGrasp((10.0, 0.0, 7.0), 90.0)
    assert a.same_as(TriedGrasp((13.0, 1.0, 9.0), 95.0), S)
    assert not a.same_as(TriedGrasp((20.0, 0.0, 7.0), 90.0), S)
    assert not a.same_as(TriedGrasp((10.0, 0.0, 7.0), -90.0), S)
    # Yaws wrap: -179 and 179 deg are 2 deg apart.
    assert TriedGrasp((0.0, 0.0, 0.0), -179.0).same_as(TriedGrasp((0.0, 0.0, 0.0), 179.0), S)
