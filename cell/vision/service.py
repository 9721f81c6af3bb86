"""The supervisor's door to vision: async calls that run the detectors off the event loop.

OpenCV releases the GIL inside its kernels, so a small thread pool keeps the loop free while
a frame is analysed; results come back as typed reports with overlays for the console.
"""

from __future__ import annotations

import asyncio
import functools
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

import numpy as np
import numpy.typing as npt
import structlog

from cell.vision.gears import GearDetector
from cell.vision.geometry import F64
from cell.vision.handeye import camera_pose
from cell.vision.parts import PartModels, load_part_models
from cell.vision.pinhole import PinHoleDetector
from cell.vision.placement import check_gear_on_shaft, check_output, check_pin
from cell.vision.results import (
    GearDetection,
    PinHoleDetection,
    PlacementCheck,
    Report,
    ShaftDetection,
    StandingDetection,
)
from cell.vision.settings import VisionSettings
from cell.vision.shaft import ShaftDetector
from cell.vision.stereo import StandingLocator
from drivers.devices.interfaces import Frame, Pose

log = structlog.get_logger(__name__)
R = TypeVar("R")


class VisionService:
    def __init__(
        self, settings: VisionSettings, models: PartModels | None = None, table_z_mm: float = 0.0
    ) -> None:
        self.settings = settings
        self.models = models or load_part_models(settings.plan_path)
        self.table_z = table_z_mm
        self.gears = GearDetector(self.models, settings.gear, table_z_mm)
        self.shaft = ShaftDetector(self.models, settings.shaft, table_z_mm)
        self.pin_hole = PinHoleDetector(self.models, settings.pin_hole)
        self.standing = StandingLocator(self.models, settings.stereo, table_z_mm)
        self._pool = ThreadPoolExecutor(max_workers=settings.workers, thread_name_prefix="vision")

    async def _run(self, fn: Callable[..., R], *args: object, **kwargs: object) -> R:
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._pool, functools.partial(fn, *args, **kwargs))

    def camera_pose(self, tcp: Pose) -> F64:
        return camera_pose(tcp, self.settings.mount)

    async def find_gears(self, frame: Frame, camera: F64) -> Report[GearDetection]:
        report = await self._run(
            self.gears.detect, frame.image, frame.intrinsics, camera, draw=self.settings.overlay
        )
        log.info("vision.gears", found=len(report.items), ms=round(report.elapsed_ms, 2))
        return report

    async def find_shaft(
        self, frame: Frame, camera: F64, background: npt.NDArray[np.uint8] | None = None
    ) -> Report[ShaftDetection]:
        report = await self._run(
            self.shaft.detect,
            frame.image,
            frame.intrinsics,
            camera,
            background,
            draw=self.settings.overlay,
        )
        log.info("vision.shaft", found=len(report.items), ms=round(report.elapsed_ms, 2))
        return report

    async def locate_standing(
        self, view_a: tuple[Frame, F64], view_b: tuple[Frame, F64], guess_xy: tuple[float, float]
    ) -> StandingDetection | None:
        """Triangulate an upright shaft from two views (see `stereo.stereo_views`)."""
        found = await self._run(
            self.standing.locate_in_images,
            self.shaft.contours,
            view_a[0].intrinsics,
            (view_a[0].image, view_a[1]),
            (view_b[0].image, view_b[1]),
            guess_xy,
        )
        log.info(
            "vision.standing",
            found=found is not None,
            standing=found.standing if found else None,
        )
        return found

    async def find_pin_hole(
        self, frame: Frame, camera: F64, axis_xy: tuple[float, float], hole_z: float
    ) -> Report[PinHoleDetection]:
        return await self._run(
            self.pin_hole.detect,
            frame.image,
            frame.intrinsics,
            camera,
            axis_xy,
            hole_z,
            draw=self.settings.overlay,
        )

    async def check_gear(
        self,
        frame: Frame,
        camera: F64,
        kind: str,
        axis_xy: tuple[float, float],
        bottom_z: float,
        orientation: str | None = None,
    ) -> PlacementCheck:
        return await self._run(
            check_gear_on_shaft,
            frame.image,
            frame.intrinsics,
            camera,
            self.models,
            self.settings.gear,
            self.settings.placement,
            kind,
            axis_xy,
            bottom_z,
            orientation,
        )

    async def check_pin(
        self, frame: Frame, camera: F64, axis_xy: tuple[float, float], hole_z: float
    ) -> PlacementCheck:
        return await self._run(
            check_pin,
            frame.image,
            frame.intrinsics,
            camera,
            self.models,
            self.settings.placement,
            axis_xy,
            hole_z,
        )

    async def check_output(
        self, frame: Frame, camera: F64, output_xyz: tuple[float, float, float]
    ) -> PlacementCheck:
        """The finished assembly standing at the output place `output_xyz` (the place's
        point on the surface it stands on), seen from above, with its pin across the top."""
        t0 = time.perf_counter()
        check = await self._run(
            check_output,
            frame.image,
            frame.intrinsics,
            camera,
            self.models,
            self.settings.gear,
            self.settings.placement,
            output_xyz,
        )
        log.info(
            "vision.output_check",
            ok=check.ok,
            detail=check.detail,
            ms=round((time.perf_counter() - t0) * 1000, 2),
        )
        return check

    async def close(self) -> None:
        await asyncio.to_thread(self._pool.shutdown, wait=True)
