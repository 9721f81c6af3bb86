"""The ABB IRB 140's data: axis ranges, speeds and accelerations, kinematics, configuration.

One place for the arm's numbers, used by the RAPID client (validation, timeouts), by the
RAPID server emulator and by the PyBullet model.

Conventions (ABB's, as the IRC5 reports them):
- Base frame: origin where axis 1 meets the mounting surface, x forward, y left, z up.
- At all-zero joints the lower arm (axis 2 to axis 3) points straight up and the upper
  arm (axis 3 to the wrist centre) points forward along x; the flange's z axis points
  along +x and its x axis points down, so tool0 is at (515, 0, 712) with the quaternion
  [0.707107, 0, 0.707107, 0].
- Axis 1 turns about base z; axes 2, 3 and 5 turn about the (turned) y axis, positive
  axis 2 tilts the lower arm forward, positive axis 3 and axis 5 tilt downward; axis 4
  turns about the upper arm, axis 6 about the flange's z.
- Quaternions are unit quaternions, w first (q1 = w), with w >= 0.
- Configuration data [cf1, cf4, cf6, cfx]: cf1, cf4, cf6 are the quadrants of axes 1, 4
  and 6 (floor(angle / 90 deg): 0 for 0..90, 1 for 90..180, -1 for -90..0, ...); cfx is
  ABB's serial-robot number 0..7 = 4 * (wrist centre behind axis 1)
  + 2 * (wrist centre behind the lower arm) + (axis 5 negative).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

Joints = tuple[float, float, float, float, float, float]
Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Config = tuple[int, int, int, int]
Matrix = npt.NDArray[np.float64]

AXIS_COUNT = 6


TCP_ACCELERATION_TIME_S = 0.15
"""ABB's IRB 140 data sheet (product specification), performance: "acceleration time 0-1 m/s
0.15 s". Not confirmed offline (no copy of the data sheet was at hand): the figure as it is
commonly quoted. Its peak "TCP max acceleration 20 m/s^2" is not used for planning."""
TCP_ACCELERATION_MM_S2 = 1000.0 / TCP_ACCELERATION_TIME_S
"""The sustained TCP acceleration the data sheet's 0-1 m/s time implies (6.67 m/s^2, a third
of its 20 m/s^2 peak): the path acceleration of a MoveL and the TCP cap of a joint move."""

BASE_HEIGHT_MM = 352.0
"""Mounting surface to axis 2."""
SHOULDER_OFFSET_MM = 70.0
"""Axis 1 to axis 2, along x."""
LOWER_ARM_MM = 360.0
"""Axis 2 to axis 3."""
UPPER_ARM_MM = 380.0
"""Axis 3 to the wrist centre (axes 4, 5, 6 intersect there)."""
WRIST_TO_FLANGE_MM = 65.0
"""Wrist centre to the flange (tool0)."""


def _arm_axis_accel(lever_mm: float) -> float:
    """deg/s^2 of an arm axis: the sustained TCP acceleration at tool0's longest lever about
    the axis, so no pose accelerates tool0 faster than the data sheet's figure."""
    return math.degrees(TCP_ACCELERATION_MM_S2 / lever_mm)


def _wrist_axis_accel(max_speed_deg_s: float) -> float:
    """deg/s^2 of a wrist axis: its top speed in the data sheet's acceleration time (tool0 is
    on or near the wrist axes, so the lever rule would give no bound)."""
    return max_speed_deg_s / TCP_ACCELERATION_TIME_S


@dataclass(frozen=True)
class Axis:
    number: int
    name: str
    min_deg: float
    max_deg: float
    max_speed_deg_s: float
    max_accel_deg_s2: float
    """Derived conservatively from the data sheet's TCP figures (`_arm_axis_accel`,
    `_wrist_axis_accel`): ABB publishes no per-axis accelerations."""


_REACH_MM = LOWER_ARM_MM + UPPER_ARM_MM + WRIST_TO_FLANGE_MM

AXES: tuple[Axis, ...] = (
    Axis(1, "rotation", -180.0, 180.0, 200.0, _arm_axis_accel(SHOULDER_OFFSET_MM + _REACH_MM)),
    Axis(2, "arm", -90.0, 110.0, 200.0, _arm_axis_accel(_REACH_MM)),
    Axis(3, "arm", -230.0, 50.0, 260.0, _arm_axis_accel(UPPER_ARM_MM + WRIST_TO_FLANGE_MM)),
    Axis(4, "wrist", -200.0, 200.0, 360.0, _wrist_axis_accel(360.0)),
    Axis(5, "bend", -120.0, 120.0, 360.0, _wrist_axis_accel(360.0)),
    Axis(6, "turn", -400.0, 400.0, 450.0, _wrist_axis_accel(450.0)),
)

JOINT_LIMIT_TOLERANCE_DEG = 1e-6
"""Slack on the axis ranges for values produced by floating-point arithmetic."""
WRIST_SINGULARITY_SIN = 1e-9
"""|sin(axis 5)| below which axes 4 and 6 are treated as aligned."""


class JointLimitError(ValueError):
    """A joint value outside its axis range (the message names axis, value and range)."""

    def __init__(self, axis: Axis, value_deg: float) -> None:
        self.axis = axis
        self.value_deg = value_deg
        super().__init__(
            f"axis {axis.number} ({axis.name}) = {value_deg:g} deg is outside its range "
            f"{axis.min_deg:g}..{axis.max_deg:g} deg"
        )


class UnreachableError(ValueError):
    """A Cartesian target with no joint solution inside the axis ranges."""


def as_joints(values: Sequence[float]) -> Joints:
    """Six finite joint angles in degrees, or a ValueError naming what is wrong."""
    if len(values) != AXIS_COUNT:
        raise ValueError(f"expected {AXIS_COUNT} joint values, got {len(values)}")
    out = tuple(map(float, values))
    if not all(map(math.isfinite, out)):
        number = next(i for i, v in enumerate(out, start=1) if not math.isfinite(v))
        raise ValueError(f"axis {number} value {out[number - 1]!r} is not a finite number")
    return out  # type: ignore[return-value]


def check_joint_limits(joints: Sequence[float]) -> Joints:
    """Return the joints if every axis is inside its range, else raise JointLimitError."""
    checked = as_joints(joints)
    for axis, value in zip(AXES, checked, strict=True):
        if not (
            axis.min_deg - JOINT_LIMIT_TOLERANCE_DEG
            <= value
            <= axis.max_deg + JOINT_LIMIT_TOLERANCE_DEG
        ):
            raise JointLimitError(axis, value)
    return checked


def within_limits(joints: Sequence[float]) -> bool:
    try:
        check_joint_limits(joints)
    except ValueError:
        return False
    return True


# --- rotations -----------------------------------------------------------------------


def _rx(a: float) -> Matrix:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(a: float) -> Matrix:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(a: float) -> Matrix:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


_FLANGE_AT_ZERO = _ry(math.pi / 2)
"""Flange frame relative to the wrist frame: flange z along the upper arm, x down."""


def quat_from_matrix(m: Matrix) -> Quat:
    """Unit quaternion (w first, w >= 0) of a rotation matrix."""
    rows: list[list[float]] = np.asarray(m, dtype=np.float64).tolist()
    return _quat_from_rows(rows)


def _quat_from_rows(m: Sequence[Sequence[float]]) -> Quat:
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        w = 0.25 * s
        x = (m[2][1] - m[1][2]) / s
        y = (m[0][2] - m[2][0]) / s
        z = (m[1][0] - m[0][1]) / s
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2])
        w = (m[2][1] - m[1][2]) / s
        x = 0.25 * s
        y = (m[0][1] + m[1][0]) / s
        z = (m[0][2] + m[2][0]) / s
    elif m[1][1] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2])
        w = (m[0][2] - m[2][0]) / s
        x = (m[0][1] + m[1][0]) / s
        y = 0.25 * s
        z = (m[1][2] + m[2][1]) / s
    else:
        s = 2.0 * math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1])
        w = (m[1][0] - m[0][1]) / s
        x = (m[0][2] + m[2][0]) / s
        y = (m[1][2] + m[2][1]) / s
        z = 0.25 * s
    return canonical_quat((float(w), float(x), float(y), float(z)))


def canonical_quat(q: Sequence[float]) -> Quat:
    """Normalise and pick the sign with w >= 0 (first non-zero component positive if w = 0)."""
    values = [float(v) for v in q]
    norm = math.sqrt(sum(v * v for v in values))
    if len(values) != 4 or not math.isfinite(norm) or norm == 0.0:
        raise ValueError(f"quaternion {tuple(q)} has no direction")
    sign = 1.0 / norm
    for component in values:
        if abs(component) * sign > 1e-12:
            if component < 0.0:
                sign = -sign
            break
    return (values[0] * sign, values[1] * sign, values[2] * sign, values[3] * sign)


def matrix_from_quat(q: Sequence[float]) -> Matrix:
    w, x, y, z = canonical_quat(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def quat_angle_deg(a: Sequence[float], b: Sequence[float]) -> float:
    """The rotation angle between two orientations, 0..180 deg."""
    dot = abs(float(np.dot(canonical_quat(a), canonical_quat(b))))
    return math.degrees(2.0 * math.acos(min(1.0, dot)))


# --- forward kinematics --------------------------------------------------------------


@dataclass(frozen=True)
class FlangePose:
    """tool0 in the base frame: mm, unit quaternion (w first), configuration."""

    position_mm: Vec3
    quaternion: Quat
    config: Config

    def matrix(self) -> Matrix:
        return matrix_from_quat(self.quaternion)


def _wrist_centre(q1: float, q2: float, q3: float) -> Matrix:
    reach, height = _arm_plane(q2, q3)
    return np.array([reach * math.cos(q1), reach * math.sin(q1), height])


def _arm_plane(q2: float, q3: float) -> tuple[float, float]:
    """Wrist centre in the arm's plane (radians in): distance from axis 1, height."""
    reach = SHOULDER_OFFSET_MM + LOWER_ARM_MM * math.sin(q2) + UPPER_ARM_MM * math.cos(q2 + q3)
    height = BASE_HEIGHT_MM + LOWER_ARM_MM * math.cos(q2) - UPPER_ARM_MM * math.sin(q2 + q3)
    return reach, height


_Rows = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]


def _flange_rotation(q1: float, q23: float, q4: float, q5: float, q6: float) -> _Rows:
    """Rz(q1) Ry(q2+q3) Rx(q4) Ry(q5) Rx(q6) Ry(90 deg), in plain floats.

    Plain Python rather than numpy: FK runs once per command on both ends of the
    protocol and in the sim's loops, where small-array overhead dominates.
    """
    c1, s1 = math.cos(q1), math.sin(q1)
    c23, s23 = math.cos(q23), math.sin(q23)
    c4, s4 = math.cos(q4), math.sin(q4)
    c5, s5 = math.cos(q5), math.sin(q5)
    c6, s6 = math.cos(q6), math.sin(q6)
    # W = Rx(q4) Ry(q5) Rx(q6)
    w = (
        (c5, s5 * s6, s5 * c6),
        (s4 * s5, c4 * c6 - s4 * c5 * s6, -c4 * s6 - s4 * c5 * c6),
        (-c4 * s5, s4 * c6 + c4 * c5 * s6, -s4 * s6 + c4 * c5 * c6),
    )
    # M = A W with A = Rz(q1) Ry(q23) = [[c1 c23, -s1, c1 s23], [s1 c23, c1, s1 s23],
    # [-s23, 0, c23]]; then Ry(90 deg) on the right maps columns (x, y, z) to (-z, y, x).
    (w00, w01, w02), (w10, w11, w12), (w20, w21, w22) = w
    a00, a02, a10, a12 = c1 * c23, c1 * s23, s1 * c23, s1 * s23
    m0 = (a00 * w00 - s1 * w10 + a02 * w20, a00 * w01 - s1 * w11 + a02 * w21)
    m0z = a00 * w02 - s1 * w12 + a02 * w22
    m1 = (a10 * w00 + c1 * w10 + a12 * w20, a10 * w01 + c1 * w11 + a12 * w21)
    m1z = a10 * w02 + c1 * w12 + a12 * w22
    m2 = (-s23 * w00 + c23 * w20, -s23 * w01 + c23 * w21)
    m2z = -s23 * w02 + c23 * w22
    return ((-m0z, m0[1], m0[0]), (-m1z, m1[1], m1[0]), (-m2z, m2[1], m2[0]))


def _forward_rows(joints: Sequence[float]) -> tuple[Vec3, _Rows]:
    q1, q2, q3, q4, q5, q6 = map(math.radians, as_joints(joints))
    rotation = _flange_rotation(q1, q2 + q3, q4, q5, q6)
    reach, height = _arm_plane(q2, q3)
    position = (
        reach * math.cos(q1) + rotation[0][2] * WRIST_TO_FLANGE_MM,
        reach * math.sin(q1) + rotation[1][2] * WRIST_TO_FLANGE_MM,
        height + rotation[2][2] * WRIST_TO_FLANGE_MM,
    )
    return position, rotation


def forward_matrix(joints: Sequence[float]) -> tuple[Matrix, Matrix]:
    """Flange position (mm) and rotation matrix for joints in degrees."""
    position, rotation = _forward_rows(joints)
    return np.array(position), np.array(rotation)


def forward(joints: Sequence[float]) -> FlangePose:
    """tool0 pose for joints in degrees (no limit check: FK is defined everywhere)."""
    position, rotation = _forward_rows(joints)
    return FlangePose(
        position_mm=position,
        quaternion=_quat_from_rows(rotation),
        config=configuration(joints),
    )


def quadrant(angle_deg: float) -> int:
    """ABB's quadrant number of an axis angle: floor(angle / 90)."""
    return math.floor(angle_deg / 90.0 + 1e-9)


def configuration(joints: Sequence[float]) -> Config:
    """[cf1, cf4, cf6, cfx] as the IRC5 reports them for these joints."""
    q = as_joints(joints)
    q3 = math.radians(q[2])
    reach, _ = _arm_plane(math.radians(q[1]), q3)
    behind_axis1 = reach < 0.0
    behind_lower_arm = math.cos(q3) < 0.0
    axis5_negative = q[4] < 0.0
    cfx = 4 * int(behind_axis1) + 2 * int(behind_lower_arm) + int(axis5_negative)
    return (quadrant(q[0]), quadrant(q[3]), quadrant(q[5]), cfx)


# --- inverse kinematics --------------------------------------------------------------


def _wrap_into(angle_deg: float, axis: Axis) -> list[float]:
    """Every representation angle + k*360 of an angle that lies inside the axis range."""
    lo = axis.min_deg - JOINT_LIMIT_TOLERANCE_DEG
    hi = axis.max_deg + JOINT_LIMIT_TOLERANCE_DEG
    base = lo + (angle_deg - lo) % 360.0
    out: list[float] = []
    value = base
    while value <= hi:
        if value >= lo:
            out.append(min(max(value, axis.min_deg), axis.max_deg))
        value += 360.0
    return out


def _arm_solutions(centre: Matrix) -> list[tuple[float, float, float]]:
    """(q1, q2, q3) in radians placing the wrist centre; up to four (front/back x elbow)."""
    solutions: list[tuple[float, float, float]] = []
    radial = math.hypot(float(centre[0]), float(centre[1]))
    heading = math.atan2(float(centre[1]), float(centre[0])) if radial > 1e-9 else 0.0
    for q1, reach in ((heading, radial), (heading + math.pi, -radial)):
        dx = reach - SHOULDER_OFFSET_MM
        dz = float(centre[2]) - BASE_HEIGHT_MM
        s3 = -(dx * dx + dz * dz - LOWER_ARM_MM**2 - UPPER_ARM_MM**2) / (
            2.0 * LOWER_ARM_MM * UPPER_ARM_MM
        )
        if abs(s3) > 1.0 + 1e-12:
            continue
        s3 = max(-1.0, min(1.0, s3))
        for q3 in (math.asin(s3), math.pi - math.asin(s3)):
            a = LOWER_ARM_MM - UPPER_ARM_MM * math.sin(q3)
            b = UPPER_ARM_MM * math.cos(q3)
            q2 = math.atan2(a * dx - b * dz, a * dz + b * dx)
            solutions.append((q1, q2, q3))
    return solutions


def _wrist_solutions(w: Matrix, seed_q4: float) -> list[tuple[float, float, float]]:
    """(q4, q5, q6) in radians with Rx(q4) Ry(q5) Rx(q6) = w; two, or one family if singular."""
    c5 = float(w[0, 0])
    s5 = math.hypot(float(w[0, 1]), float(w[0, 2]))
    q5 = math.atan2(s5, c5)
    if s5 < WRIST_SINGULARITY_SIN:
        # Axes 4 and 6 are aligned: only their sum (or difference) is fixed; keep axis 4
        # where it is, as the controller does when it passes through the singularity.
        total = math.atan2(float(w[2, 1]), float(w[1, 1]))
        if c5 > 0.0:
            return [(seed_q4, 0.0, total - seed_q4)]
        return [(seed_q4, math.pi, seed_q4 - total)]
    q4 = math.atan2(float(w[1, 0]), -float(w[2, 0]))
    q6 = math.atan2(float(w[0, 1]), float(w[0, 2]))
    return [(q4, q5, q6), (q4 + math.pi, -q5, q6 + math.pi)]


def inverse_all(
    position_mm: Sequence[float], quaternion: Sequence[float], seed_q4_deg: float = 0.0
) -> list[Joints]:
    """Every joint solution (degrees, inside the axis ranges) reaching this flange pose.

    Axes 4 and 6 reach beyond +/-180 deg, so one wrist solution may appear with several
    representations of those axes; each is listed.
    """
    p = np.asarray(position_mm, dtype=np.float64)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ValueError(f"position {tuple(position_mm)} is not three finite numbers")
    rotation = matrix_from_quat(quaternion)
    centre = p - rotation[:, 2] * WRIST_TO_FLANGE_MM
    wrist_target = rotation @ _FLANGE_AT_ZERO.T
    found: list[Joints] = []
    for q1, q2, q3 in _arm_solutions(centre):
        arm = _rz(q1) @ _ry(q2 + q3)
        for q4, q5, q6 in _wrist_solutions(arm.T @ wrist_target, math.radians(seed_q4_deg)):
            for d1 in _wrap_into(math.degrees(q1), AXES[0]):
                for d2 in _wrap_into(math.degrees(q2), AXES[1]):
                    for d3 in _wrap_into(math.degrees(q3), AXES[2]):
                        for d4 in _wrap_into(math.degrees(q4), AXES[3]):
                            for d5 in _wrap_into(math.degrees(q5), AXES[4]):
                                for d6 in _wrap_into(math.degrees(q6), AXES[5]):
                                    found.append((d1, d2, d3, d4, d5, d6))
    return found


def joint_distance(a: Sequence[float], b: Sequence[float]) -> float:
    """Synchronised-move time between two joint vectors (the metric 'nearest' uses)."""
    return motion_time(a, b)


def inverse(
    position_mm: Sequence[float],
    quaternion: Sequence[float],
    *,
    seed: Sequence[float] | None = None,
    config: Sequence[int] | None = None,
) -> Joints:
    """The solution nearest the seed (in move time), optionally restricted to a config.

    With a config, only solutions whose [cf1, cf4, cf6, cfx] equal it are considered, as
    the IRC5 does with ConfL on. Raises UnreachableError if there is none.
    """
    seed_joints = as_joints(seed) if seed is not None else (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    candidates = inverse_all(position_mm, quaternion, seed_q4_deg=seed_joints[3])
    if config is not None:
        wanted = tuple(int(c) for c in config)
        candidates = [c for c in candidates if configuration(c) == wanted]
    if not candidates:
        where = f"position {tuple(round(float(v), 3) for v in position_mm)} mm"
        what = f"quaternion {tuple(round(float(v), 6) for v in quaternion)}"
        extra = f" with configuration {tuple(config)}" if config is not None else ""
        raise UnreachableError(f"IRB 140 cannot reach {where}, {what}{extra} within its ranges")
    return min(candidates, key=lambda c: joint_distance(seed_joints, c))


# --- move times ----------------------------------------------------------------------


def motion_time(from_joints: Sequence[float], to_joints: Sequence[float]) -> float:
    """Seconds for a synchronised joint move at the axes' max speeds (no ramps)."""
    a = as_joints(from_joints)
    b = as_joints(to_joints)
    return max(
        abs(target - start) / axis.max_speed_deg_s
        for axis, start, target in zip(AXES, a, b, strict=True)
    )


def worst_case_motion_time(to_joints: Sequence[float]) -> float:
    """Upper bound on motion_time from anywhere inside the ranges to these joints."""
    b = as_joints(to_joints)
    return max(
        max(abs(target - axis.min_deg), abs(axis.max_deg - target)) / axis.max_speed_deg_s
        for axis, target in zip(AXES, b, strict=True)
    )


def linear_motion_time(
    from_joints: Sequence[float],
    to_joints: Sequence[float],
    *,
    tcp_speed_mm_s: float = 500.0,
    orientation_speed_deg_s: float = 500.0,
) -> float:
    """Estimated seconds for a MoveL: the TCP path at its speed, never faster than the joints.

    The straight path's length and the orientation change set the time at the given
    speed data (v500: 500 mm/s, 500 deg/s); a path that needs more joint motion than a
    synchronised move between the end points is not modelled.
    """
    start_p, start_r = _forward_rows(from_joints)
    end_p, end_r = _forward_rows(to_joints)
    path_mm = math.dist(start_p, end_p)
    # trace(R0^T R1) = 1 + 2 cos(turn)
    trace = sum(
        a * b for ra, rb in zip(start_r, end_r, strict=True) for a, b in zip(ra, rb, strict=True)
    )
    turn_deg = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1.0) / 2.0))))
    return max(
        path_mm / tcp_speed_mm_s,
        turn_deg / orientation_speed_deg_s,
        motion_time(from_joints, to_joints),
    )
