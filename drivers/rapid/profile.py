"""Acceleration-limited motion profiles of the IRB 140, as the IRC5 plans its moves.

A motion is a path in joint space, q(s) for s from 0 to 1 (`JointPath`), and a timing s(t)
(`Timing`) that starts and ends at rest. Every axis follows the one s(t), so all axes start
and end together. The timing respects, at every node of the path:

- each axis's max speed and acceleration (`irb140.AXES`): |q'(s) s'| <= v and
  |q'(s) s'' + q''(s) s'^2| <= a;
- the speed data (RAPID speeddata): the TCP no faster than its mm/s, the tool's orientation
  no faster than its deg/s;
- the TCP acceleration (`irb140.TCP_ACCELERATION_MM_S2`).

MoveAbsJ (`joint_move`) is a straight line in joint space: the limits are the same all along,
so s(t) is a trapezoid (a triangle when the move is too short to reach cruise). MoveL
(`linear_move`) is a spline through the inverse-kinematics solutions of the straight TCP
path: a trapezoid in path speed at the speed data and the TCP acceleration, slowed wherever
an axis would exceed its limits (forward-backward integration of s'^2 over the nodes).
`brake` plans the stop of a motion in progress along its own path with the same
decelerations. Pure functions of their inputs: the emulator and the benchmark's cycle bound
use the same ones (the sequence planner's travel costs, plans/travel.py, are still
ramp-free).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.interpolate import CubicSpline

from drivers.rapid import irb140
from drivers.rapid.speeddata import SpeedData

F64 = npt.NDArray[np.float64]

SPEEDS = np.array([a.max_speed_deg_s for a in irb140.AXES])
ACCELS = np.array([a.max_accel_deg_s2 for a in irb140.AXES])
SPEED_DATA_SAMPLES = 32
"""Points of a joint move's path sampled for its TCP and orientation speed per unit s."""
MIN_LINEAR_NODES = 32
"""Fewest path segments a MoveL is timed over (a short one still gets smooth ramps)."""
_EPS = 1e-12


@dataclass(frozen=True)
class Timing:
    """s(t) through nodes s_k reached at times t_k with path speed s'_k; between two nodes
    s'' is constant. Starts at s[0] and ends at s[-1] at rest (unless braked, then at rest
    where it stops)."""

    s: tuple[float, ...]
    rate: tuple[float, ...]
    t: tuple[float, ...]

    @classmethod
    def through(cls, s: Sequence[float], rate: Sequence[float]) -> Timing:
        times = [0.0]
        for k in range(len(s) - 1):
            ds = s[k + 1] - s[k]
            mean = rate[k] + rate[k + 1]
            if ds > 0.0 and mean <= 0.0:
                where = f"s = {s[k]:.3f}"
                raise PathError(f"the path cannot be followed within the axis limits at {where}")
            times.append(times[-1] + (2.0 * ds / mean if ds > 0.0 else 0.0))
        return cls(tuple(s), tuple(rate), tuple(times))

    @property
    def duration(self) -> float:
        return self.t[-1]

    @property
    def end(self) -> float:
        return self.s[-1]

    def at(self, time_s: float) -> tuple[float, float]:
        """s and s' at this time (the end at rest after the duration)."""
        if time_s >= self.t[-1]:
            return self.s[-1], 0.0
        k = max(0, bisect.bisect_right(self.t, time_s) - 1)
        span = self.t[k + 1] - self.t[k]
        accel = (self.rate[k + 1] - self.rate[k]) / span if span > 0.0 else 0.0
        tau = time_s - self.t[k]
        return self.s[k] + self.rate[k] * tau + 0.5 * accel * tau * tau, self.rate[k] + accel * tau


def trapezoid(distance: float, v_max: float, a_max: float) -> Timing:
    """Rest to rest over `distance` at most v_max and a_max: accelerate, cruise, brake; a
    triangle (no cruise) when the distance is shorter than the two ramps."""
    if distance <= 0.0:
        return Timing((0.0,), (0.0,), (0.0,))
    ramp = v_max * v_max / (2.0 * a_max)
    if 2.0 * ramp >= distance:
        peak = math.sqrt(a_max * distance)
        return Timing.through((0.0, distance / 2.0, distance), (0.0, peak, 0.0))
    return Timing.through((0.0, ramp, distance - ramp, distance), (0.0, v_max, v_max, 0.0))


@dataclass(frozen=True)
class JointPath:
    """q(s) in degrees at the nodes s_k, with q'(s) and q''(s) there, and the path's own
    limits on s' (speed data) and s'' (TCP acceleration)."""

    s: F64
    q: F64
    d1: F64
    d2: F64
    rate_cap: float
    accel_cap: float
    spline: CubicSpline | None = None
    """The MoveL path between the nodes; None for a straight joint-space line."""

    def joints(self, s: float) -> F64:
        if s >= 1.0:
            end: F64 = self.q[-1].copy()  # the target itself, not its interpolation
            return end
        if self.spline is None:
            result: F64 = self.q[0] + (self.q[-1] - self.q[0]) * s
            return result
        return np.asarray(self.spline(s), dtype=np.float64)

    def velocity(self, s: float, rate: float) -> F64:
        """deg/s of every axis at s moving at path speed `rate`."""
        if self.spline is None:
            result: F64 = (self.q[-1] - self.q[0]) * rate
            return result
        return np.asarray(self.spline(s, 1), dtype=np.float64) * rate

    def node(self, s: float) -> int:
        """The node whose limits hold from s on (the nearest one at or before it)."""
        return max(0, min(len(self.s) - 1, int(np.searchsorted(self.s, s, side="right")) - 1))

    def accel_range(self, k: int, rate_sq: float) -> tuple[float, float]:
        """The s'' allowed at node k moving with s'^2 = rate_sq (lo > hi: too fast there)."""
        lo, hi = -self.accel_cap, self.accel_cap
        for d1, d2, a in zip(self.d1[k], self.d2[k], ACCELS, strict=True):
            centripetal = d2 * rate_sq
            if abs(d1) > _EPS:
                bounds = ((-a - centripetal) / d1, (a - centripetal) / d1)
                lo, hi = max(lo, min(bounds)), min(hi, max(bounds))
            elif abs(centripetal) > a:
                return 1.0, -1.0
        return lo, hi

    def rate_limit_sq(self, k: int) -> float:
        """The highest s'^2 at node k: speed data, axis speeds, and room left to accelerate."""
        moving = np.abs(self.d1[k]) > _EPS
        top = self.rate_cap
        if np.any(moving):
            top = min(top, float(np.min(SPEEDS[moving] / np.abs(self.d1[k][moving]))))
        hi_sq = top * top
        lo, hi = self.accel_range(k, hi_sq)
        if lo <= hi:
            return hi_sq
        low_sq = 0.0
        for _ in range(40):
            mid = 0.5 * (low_sq + hi_sq)
            lo, hi = self.accel_range(k, mid)
            low_sq, hi_sq = (mid, hi_sq) if lo <= hi else (low_sq, mid)
        return low_sq


def _tool_per_s(start: F64, end: F64) -> tuple[float, float]:
    """The most the TCP (mm) and the tool's orientation (deg) move per unit s anywhere on
    the joint-space line from start to end, sampled."""
    tcp = 0.0
    turn = 0.0
    previous = irb140.forward(start.tolist())
    for k in range(1, SPEED_DATA_SAMPLES + 1):
        pose = irb140.forward((start + (end - start) * (k / SPEED_DATA_SAMPLES)).tolist())
        tcp = max(tcp, math.dist(previous.position_mm, pose.position_mm) * SPEED_DATA_SAMPLES)
        turn_deg = irb140.quat_angle_deg(previous.quaternion, pose.quaternion)
        turn = max(turn, turn_deg * SPEED_DATA_SAMPLES)
        previous = pose
    return tcp, turn


def _path_caps(tcp_per_s: float, turn_per_s: float, speed: SpeedData) -> tuple[float, float]:
    """The s' the speed data allows and the s'' the TCP acceleration allows."""
    rate, accel = math.inf, math.inf
    if tcp_per_s > _EPS:
        rate = speed.tcp_mm_s / tcp_per_s
        accel = irb140.TCP_ACCELERATION_MM_S2 / tcp_per_s
    if turn_per_s > _EPS:
        rate = min(rate, speed.orientation_deg_s / turn_per_s)
    return rate, accel


@dataclass(frozen=True)
class Motion:
    path: JointPath
    timing: Timing

    @property
    def duration(self) -> float:
        return self.timing.duration

    def at(self, time_s: float) -> tuple[F64, F64]:
        """Joints (deg) and joint velocities (deg/s) this long after the start."""
        s, rate = self.timing.at(time_s)
        return self.path.joints(s), self.path.velocity(s, rate)


def joint_move(start: Sequence[float], end: Sequence[float], speed: SpeedData) -> Motion:
    """MoveAbsJ: every axis on one trapezoid (or triangle) from start to end."""
    a = np.asarray(irb140.as_joints(start), dtype=np.float64)
    b = np.asarray(irb140.as_joints(end), dtype=np.float64)
    delta = b - a
    moving = np.abs(delta) > _EPS
    ends = np.array([0.0, 1.0])
    flat = np.zeros((2, 6))
    if not np.any(moving):
        path = JointPath(ends, np.stack([a, b]), flat, flat, 0.0, 0.0)
        return Motion(path, Timing((0.0,), (0.0,), (0.0,)))
    rate_cap, accel_cap = _path_caps(*_tool_per_s(a, b), speed)
    rate = min(rate_cap, float(np.min(SPEEDS[moving] / np.abs(delta[moving]))))
    accel = min(accel_cap, float(np.min(ACCELS[moving] / np.abs(delta[moving]))))
    path = JointPath(ends, np.stack([a, b]), np.stack([delta, delta]), flat, rate, accel)
    return Motion(path, trapezoid(1.0, rate, accel))


class PathError(ValueError):
    """A straight TCP path the arm cannot follow (out of reach, or through a singularity)."""


@dataclass(frozen=True)
class StraightPath:
    """The joint solutions at evenly spaced points of a straight TCP path, the start first."""

    waypoints: F64
    length_mm: float
    turn_deg: float


def slerp(q0: F64, q1: F64, f: float) -> F64:
    """Quaternion interpolation as the controller's MoveL does it (shortest arc)."""
    dot = float(q0 @ q1)
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        q = q0 + (q1 - q0) * f
    else:
        theta = math.acos(dot)
        q = (math.sin((1 - f) * theta) * q0 + math.sin(f * theta) * q1) / math.sin(theta)
    result: F64 = q / np.linalg.norm(q)
    return result


def straight_path(
    start: Sequence[float],
    position_mm: Sequence[float],
    quaternion: Sequence[float],
    *,
    step_mm: float,
    step_deg: float,
    max_joint_step_deg: float,
) -> StraightPath:
    """The MoveL path from these joints to tool0 at this pose (ConfL\\Off: each point's
    solution nearest the previous one); PathError if any of it is impossible."""
    goal_q = np.asarray(irb140.canonical_quat(quaternion), dtype=np.float64)
    goal_p = np.asarray(position_mm, dtype=np.float64)
    if goal_p.shape != (3,) or not np.all(np.isfinite(goal_p)):
        raise PathError(f"position {tuple(position_mm)} is not three finite numbers")
    begin = irb140.forward(start)
    p0 = np.asarray(begin.position_mm, dtype=np.float64)
    q0 = np.asarray(begin.quaternion, dtype=np.float64)
    length = float(np.linalg.norm(goal_p - p0))
    turn = irb140.quat_angle_deg(begin.quaternion, goal_q.tolist())
    steps = max(MIN_LINEAR_NODES, math.ceil(max(length / step_mm, turn / step_deg)))
    where = tuple(round(float(v), 3) for v in goal_p)
    previous = np.asarray(irb140.as_joints(start), dtype=np.float64)
    waypoints = [previous]
    for k in range(1, steps + 1):
        f = k / steps
        point = p0 + (goal_p - p0) * f
        try:
            solution = irb140.inverse(
                point.tolist(), slerp(q0, goal_q, f).tolist(), seed=previous.tolist()
            )
        except irb140.UnreachableError as exc:
            raise PathError(
                f"linear path to {where} leaves the workspace at {100 * f:.0f}%: {exc}"
            ) from exc
        q = np.array(solution, dtype=np.float64)
        jump = float(np.max(np.abs(q - previous)))
        if jump > max_joint_step_deg:
            raise PathError(
                f"linear path to {where} needs a {jump:.1f} deg joint jump at {100 * f:.0f}% "
                "(singularity or configuration change)"
            )
        waypoints.append(q)
        previous = q
    return StraightPath(np.array(waypoints), length, turn)


def linear_move(path: StraightPath, speed: SpeedData) -> Motion:
    """MoveL along a straight path: path speed at the speed data, TCP acceleration, axis
    limits."""
    q = path.waypoints
    if path.length_mm <= _EPS and path.turn_deg <= _EPS:
        return joint_move(q[0].tolist(), q[-1].tolist(), speed)
    n = len(q) - 1
    s = np.linspace(0.0, 1.0, n + 1)
    spline = CubicSpline(s, q, axis=0)
    rate_cap, accel_cap = _path_caps(path.length_mm, path.turn_deg, speed)
    joint_path = JointPath(
        s,
        q,
        np.asarray(spline(s, 1), dtype=np.float64),
        np.asarray(spline(s, 2), dtype=np.float64),
        rate_cap,
        accel_cap,
        spline,
    )
    return Motion(joint_path, _time_optimal(joint_path))


def _time_optimal(path: JointPath) -> Timing:
    """The fastest rest-to-rest s(t) within the limits at every node: forward, accelerating
    as hard as allowed under the speed limit; backward, braking as hard as allowed."""
    s = path.s
    n = len(s)
    limit = [path.rate_limit_sq(k) for k in range(n)]
    rate_sq = [0.0] * n
    for k in range(n - 1):
        # hi < 0 where the path's curvature forces an axis to brake at this speed. The
        # segment's s'' holds at both its nodes.
        hi = min(path.accel_range(k, rate_sq[k])[1], path.accel_range(k + 1, rate_sq[k])[1])
        ahead = rate_sq[k] + 2.0 * (s[k + 1] - s[k]) * hi
        rate_sq[k + 1] = max(0.0, min(limit[k + 1], ahead))
    rate_sq[-1] = 0.0
    for k in range(n - 2, -1, -1):
        lo = max(path.accel_range(k + 1, rate_sq[k + 1])[0], path.accel_range(k, rate_sq[k + 1])[0])
        behind = rate_sq[k + 1] - 2.0 * (s[k + 1] - s[k]) * lo
        rate_sq[k] = max(0.0, min(rate_sq[k], behind))
    rate_sq[0] = 0.0
    return Timing.through([float(v) for v in s], [math.sqrt(v) for v in rate_sq])


def brake(motion: Motion, time_s: float) -> Motion:
    """The motion stopped at `time_s`: from where it is, along its path, braking as hard as
    the limits allow until at rest (the rest of the timing is dropped)."""
    s0, rate0 = motion.timing.at(time_s)
    path, end = motion.path, motion.timing.end
    nodes, rates = [s0], [rate0]
    s, rate_sq = s0, rate0 * rate0
    while rate_sq > 0.0:
        k = path.node(s)
        lo = min(path.accel_range(k, rate_sq)[0], -_EPS)
        following = min(float(path.s[k + 1]) if k + 1 < len(path.s) else math.inf, end)
        stop = s + rate_sq / (-2.0 * lo)
        if stop <= following or following <= s:
            s, rate_sq = min(stop, end), 0.0
        else:
            rate_sq += 2.0 * (following - s) * lo
            s = following
        nodes.append(s)
        rates.append(math.sqrt(rate_sq))
    return Motion(path, Timing.through(nodes, rates))
