"""The physics world of the co-simulation: SimEngine + scenario + the world bus, no devices.

    async with WorldServer(SimSettings(speed="max", ports=PortSettings(bus=0))) as world:
        world.port      # the bus; `flexcell sim robot|gripper|fixture|camera --world ...`

Builds what SimCell.start builds minus the device servers: the engine (World, plants,
assembly rules, the scenario's parts) and the sim operator's schedule. The emulated
controllers live in the device processes: each gripper / fixture one is a ControllerLink
in `engine.tickers` (lockstepped through `engine.before_step`), the robot's motions run
on `engine.arm` (ArmService), the camera asks for scenes. The physics loop is
`SimEngine.run`, paced as in-process: flat out while anything needs sim time (an engaged
remote controller, an arm motion, an awaited sim time), real time otherwise.
"""

from __future__ import annotations

import asyncio
import contextlib
from pathlib import Path
from types import TracebackType

import structlog

from plans.layout import DEFAULT_LAYOUT, load_layout
from sim.cosim import scene
from sim.cosim.arm_link import ArmService
from sim.cosim.connection import BusConnection, Handler
from sim.cosim.galil_link import ControllerLink, LockstepStats
from sim.cosim.protocol import (
    PROTOCOL_VERSION,
    Hello,
    Message,
    Ping,
    Pong,
    ProtocolError,
    Refused,
    SceneReply,
    SceneRequest,
    Ticked,
    Welcome,
    check_version,
)
from sim.engine import SimEngine, report_run_end
from sim.operator import Operator
from sim.part_dims import DEFAULT_PLAN, load_part_dims
from sim.scenario import Scenario
from sim.settings import SimSettings

log = structlog.get_logger(__name__)


class WorldServer:
    def __init__(
        self,
        settings: SimSettings | None = None,
        scenario: Scenario | None = None,
        seed: int = 0,
        layout_path: Path = DEFAULT_LAYOUT,
        plan_path: Path = DEFAULT_PLAN,
        run_physics: bool = True,
    ) -> None:
        """`run_physics` False: the caller steps the engine (`step`), as tests do."""
        self.settings = settings or SimSettings()
        self.scenario = scenario
        self.seed = seed
        self._layout_path = layout_path
        self._plan_path = plan_path
        self._run_physics = run_physics
        self._engine: SimEngine | None = None
        self._server: asyncio.Server | None = None
        self._stop = asyncio.Event()
        self._physics: asyncio.Task[None] | None = None
        self._handshakes: set[asyncio.Task[None]] = set()
        self._cameras: set[BusConnection] = set()
        self.controllers: dict[str, ControllerLink] = {}
        self.arm_service: ArmService | None = None

    @property
    def engine(self) -> SimEngine:
        if self._engine is None:
            raise RuntimeError("WorldServer is not started")
        return self._engine

    @property
    def port(self) -> int:
        if self._server is None:
            raise RuntimeError("WorldServer is not started")
        port: int = self._server.sockets[0].getsockname()[1]
        return port

    @property
    def physics(self) -> asyncio.Task[None] | None:
        """The physics loop (done only if it failed or the world closed)."""
        return self._physics

    def lockstep_stats(self) -> dict[str, LockstepStats]:
        return {role: link.stats for role, link in self.controllers.items()}

    # --- lifecycle --------------------------------------------------------------------------

    async def start(self) -> None:
        s = self.settings
        layout = load_layout(self._layout_path)
        dims = load_part_dims(self._plan_path)
        self._engine = SimEngine(s, layout, dims, self.scenario, self.seed)
        engine = self._engine
        try:
            self.controllers = {
                "gripper": ControllerLink("gripper", engine.gripper, s.cosim),
                "fixture": ControllerLink("fixture", engine.fixture, s.cosim),
            }
            self.arm_service = ArmService(engine.arm, s.cosim)
            engine.tickers = list(self.controllers.values())
            if self.scenario is not None:
                Operator(engine).schedule(self.scenario.events)
            engine.before_step.append(self._lockstep)
            engine.after_step.append(self._after_step)
            loop = asyncio.get_running_loop()
            self._server = await loop.create_server(
                self._accept, s.host, s.ports.bus, reuse_address=True
            )
            if self._run_physics:
                self._stop.clear()
                self._physics = asyncio.create_task(
                    engine.run(s.speed, self._stop), name="world-physics"
                )
                self._physics.add_done_callback(report_run_end)
        except BaseException:
            await self.close()
            raise
        log.info("cosim.world_started", bus_port=self.port, speed=s.speed)

    async def step(self, steps: int = 1) -> None:
        """Step the engine by hand (with `run_physics` False), lockstep included."""
        engine = self.engine
        for _ in range(steps):
            await self._lockstep()
            engine.step()

    async def close(self) -> None:
        self._stop.set()
        if self._physics is not None:
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await self._physics
            self._physics = None
        if self._server is not None:
            self._server.close()
            self._server = None
        for task in list(self._handshakes):
            task.cancel()
        await asyncio.gather(*self._handshakes, return_exceptions=True)
        for link in self.controllers.values():
            link.drop("the world is shutting down", failed=False)
        for camera in list(self._cameras):
            camera.close("the world is shutting down", tell_peer=True)
        if self.arm_service is not None:
            self.arm_service.disconnect("the world is shutting down")
            await self.arm_service.close()
        if self._engine is not None:
            for role, stats in self.lockstep_stats().items():
                log.info(
                    "cosim.lockstep_stats",
                    role=role,
                    ticks=stats.ticks,
                    mean_round_trip_us=round(stats.mean_round_trip_us, 1),
                    syncs=stats.syncs,
                )
            self._engine.close()
            self._engine = None
        log.info("cosim.world_closed")

    async def __aenter__(self) -> WorldServer:
        await self.start()
        return self

    async def __aexit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        await self.close()

    # --- the physics step -------------------------------------------------------------------

    async def _lockstep(self) -> None:
        """Before each step: every engaged controller's tick, on this moment's sensors."""
        engine = self.engine
        waits: list[tuple[ControllerLink, asyncio.Future[Ticked]]] = []
        for link in engine.tickers:
            assert isinstance(link, ControllerLink)
            reply = link.start_tick(engine.steps, engine.world.dt)
            if reply is not None:
                waits.append((link, reply))
        if not waits:
            return
        timeout = self.settings.cosim.tick_timeout_s
        try:
            async with asyncio.timeout(timeout):
                for _, reply in waits:
                    with contextlib.suppress(ConnectionError):
                        await reply
        except TimeoutError:
            for link, reply in waits:
                if not reply.done():
                    reply.cancel()
                    link.drop(f"no tick from the {link.role} within {timeout:g} s")

    def _after_step(self) -> None:
        engine = self.engine
        step, dt = engine.steps, engine.world.dt
        for link in self.controllers.values():
            link.after_step(step, dt)
        if self.arm_service is not None:
            self.arm_service.after_step(step)

    # --- the bus ----------------------------------------------------------------------------

    def _accept(self) -> BusConnection:
        connection = BusConnection(self.settings.cosim.max_frame_bytes, "world<-device")
        task = asyncio.create_task(self._handshake(connection))
        self._handshakes.add(task)
        task.add_done_callback(self._handshakes.discard)
        return connection

    async def _handshake(self, connection: BusConnection) -> None:
        try:
            hello = await connection.receive(self.settings.cosim.handshake_timeout_s)
        except TimeoutError:
            connection.fail("no hello within the handshake timeout")
            return
        except ConnectionError:
            return
        if not isinstance(hello, Hello):
            connection.fail(f"a device opens with 'hello', not {hello.op!r}")
            return
        try:
            check_version(hello.version)
            welcome = self._join(connection, hello)
        except ProtocolError as exc:
            log.warning("cosim.device_refused", role=hello.role, reason=str(exc))
            connection.send(Refused(reason=str(exc)))
            connection.close(str(exc))
            return
        connection.name = f"world<-{hello.role}"
        connection.send(welcome)
        log.info("cosim.device_joined", role=hello.role, step=welcome.step)

    def _join(self, connection: BusConnection, hello: Hello) -> Welcome:
        engine = self.engine
        role = hello.role
        step, dt = engine.steps, engine.world.dt
        welcome = Welcome(version=PROTOCOL_VERSION, role=role, step=step, dt=dt)
        if role in self.controllers:
            link = self.controllers[role]
            sensors = link.attach(connection, hello, engine.steps)
            connection.set_handler(_with_ping(connection, link.on_message))
            return welcome.model_copy(update={"axes": list(link.axes), "sensors": sensors})
        if role == "robot":
            service = self.arm_service
            assert service is not None
            joints = service.attach(connection)
            connection.set_handler(
                _with_ping(connection, lambda message: service.on_message(connection, message))
            )
            return welcome.model_copy(update={"joints": joints})
        self._cameras.add(connection)
        connection.lost.add_done_callback(lambda _: self._cameras.discard(connection))
        connection.set_handler(
            _with_ping(connection, lambda message: self._on_camera(connection, message))
        )
        return welcome

    def _on_camera(self, connection: BusConnection, message: Message) -> None:
        if not isinstance(message, SceneRequest):
            raise ProtocolError(f"{message.op!r} is not a message a camera device sends")
        engine = self.engine
        state = scene.encode(scene.capture(engine.world, engine.now))
        connection.send(SceneReply(id=message.id, scene=state))


def _with_ping(connection: BusConnection, handler: Handler) -> Handler:
    def handle(message: Message) -> None:
        if isinstance(message, Ping):
            connection.send(Pong(id=message.id))
        else:
            handler(message)

    return handle
