"""A DMC-21x3 in its own process, lockstepped with the plant it drives in the world.

World side, `ControllerLink` stands in for the remote DmcController in `engine.tickers`.
Device side, `LockstepDevice` owns the real DmcController (a `LockstepController`) over a
`RemotePlant` and ticks it when the world says so. In-process, per physics step the
controller ticks (reading the plant's sensors after the last step) and the plant then
steps with its set-points; across the bus the same happens in the same order:

    world, before step k:  tick{sensors after step k-1}      -> device
    device:                queued host commands run, controller.tick(dt)
    device -> world:       ticked{set-points, outputs, engaged?}
    world, step k:         tickers apply them, plants step, world steps, plants sense

Only an engaged controller (a program or a profile running, a host command waiting) is
ticked this way, and then every step: the physics never runs ahead of it. An idle one
holds its set-points, which the world re-applies each step as the idle controller's tick
would; its clock and sensors follow in `sync` pushes, and the ticks it skipped run before
its next one (they only advance its clock and switches). A host command arriving at the
device is not run there and then, on sensors as old as the last push: it is queued, the
device asks to be engaged, and it runs on the next lockstepped tick with that tick's
sensors, i.e. between two physics steps, exactly as it would in-process.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable
from dataclasses import dataclass

import structlog

from sim.cosim.connection import BusConnection, WorldLink
from sim.cosim.protocol import (
    Engage,
    Hello,
    Message,
    Order,
    Orders,
    Output,
    ProtocolError,
    Role,
    Sensors,
    Sync,
    Tick,
    Ticked,
)
from sim.galil.controller import DmcController, HostCommand
from sim.galil.settings import GalilEmulatorSettings
from sim.plant import MotorPlant
from sim.settings import CosimSettings

log = structlog.get_logger(__name__)


def read_sensors(plant: MotorPlant, axes: tuple[str, ...], inputs: int) -> Sensors:
    return Sensors(
        positions=[plant.position(a) for a in axes],
        forward=[plant.forward_limit(a) for a in axes],
        reverse=[plant.reverse_limit(a) for a in axes],
        inputs=[plant.digital_input(n) for n in range(1, inputs + 1)],
    )


@dataclass
class LockstepStats:
    ticks: int = 0
    """Lockstepped ticks."""
    round_trip_s: float = 0.0
    """Their total bus round trip: tick sent -> ticked applied."""
    syncs: int = 0
    """Sync pushes to the idle controller."""
    engagements: int = 0
    """Idle -> engaged transitions (a host command arrived at the idle controller)."""

    @property
    def mean_round_trip_us(self) -> float:
        return 1e6 * self.round_trip_s / self.ticks if self.ticks else 0.0


# --- world side -----------------------------------------------------------------------------


class ControllerLink:
    """The world's end of one remote controller: a Ticker (`sim.engine.Ticker`)."""

    def __init__(self, role: Role, plant: MotorPlant, settings: CosimSettings) -> None:
        self.role = role
        self.plant = plant
        self.axes = tuple(plant.axes)
        self._settings = settings
        self._connection: BusConnection | None = None
        self._inputs = 0
        self.engaged = False
        self._orders: list[Order] = []
        self._outputs: list[Output] = []
        self._reply: asyncio.Future[Ticked] | None = None
        self._sent_at = 0.0
        self._synced = 0
        self.stats = LockstepStats()

    # --- Ticker -----------------------------------------------------------------------

    @property
    def busy(self) -> bool:
        return self.engaged

    def tick(self, dt: float) -> None:
        """The set-points of this step (fresh when engaged, held when idle) to the plant."""
        plant = self.plant
        if self._outputs:
            for n, level in self._outputs:
                plant.set_output(n, level)
            self._outputs = []
        for axis, (position, servo_on) in zip(self.axes, self._orders, strict=False):
            plant.command(axis, position, servo_on)

    # --- the link ---------------------------------------------------------------------

    @property
    def connected(self) -> bool:
        return self._connection is not None

    def attach(self, connection: BusConnection, hello: Hello, step: int) -> Sensors:
        """A device joined: it powers up now, on these sensors."""
        if self._connection is not None:
            raise ProtocolError(f"a {self.role} device is already connected")
        self._connection = connection
        self._inputs = hello.inputs
        self._synced = step
        self.engaged = False
        connection.lost.add_done_callback(lambda lost: self._detach(connection, lost.result()))
        return self.sensors()

    def sensors(self) -> Sensors:
        return read_sensors(self.plant, self.axes, self._inputs)

    def start_tick(self, step: int, dt: float) -> asyncio.Future[Ticked] | None:
        """Before step `step + 1`: ask an engaged controller for its tick."""
        connection = self._connection
        if not self.engaged or connection is None:
            return None
        reply: asyncio.Future[Ticked] = asyncio.get_running_loop().create_future()
        self._reply = reply
        self._sent_at = time.perf_counter()
        connection.send(Tick(step=step, dt=dt, sensors=self.sensors()))
        return reply

    def after_step(self, step: int, dt: float) -> None:
        """An idle controller's sensors and clock, now and then, without waiting for it."""
        connection = self._connection
        if connection is None or self.engaged:
            self._synced = step
            return
        if step - self._synced >= self._settings.idle_sync_steps:
            self._synced = step
            self.stats.syncs += 1
            connection.send(Sync(step=step, dt=dt, sensors=self.sensors()))

    def drop(self, reason: str, failed: bool = True) -> None:
        """Close the device's link, saying why (`failed`: it broke the lockstep)."""
        if self._connection is None:
            return
        if failed:
            self._connection.fail(reason)
        else:
            self._connection.close(reason, tell_peer=True)

    def on_message(self, message: Message) -> None:
        if isinstance(message, Ticked):
            reply = self._reply
            if reply is None or reply.done():
                raise ProtocolError(f"{self.role}: a tick reply for step {message.step}, unasked")
            self._reply = None
            self.stats.ticks += 1
            self.stats.round_trip_s += time.perf_counter() - self._sent_at
            self._apply(message.orders, message.outputs)
            self.engaged = message.busy
            reply.set_result(message)
        elif isinstance(message, Engage):
            self.engaged = True
            self.stats.engagements += 1
        elif isinstance(message, Orders):
            # The controller's power-up set-points: it is built between two steps.
            self._apply(message.orders, message.outputs)
            self.tick(0.0)
        else:
            raise ProtocolError(f"{message.op!r} is not a message a {self.role} device sends")

    def _apply(self, orders: list[Order], outputs: list[Output]) -> None:
        if len(orders) != len(self.axes):
            raise ProtocolError(
                f"{self.role}: {len(orders)} set-points for the {len(self.axes)} axes "
                f"{''.join(self.axes)}"
            )
        self._orders = orders
        self._outputs += outputs

    def _detach(self, connection: BusConnection, reason: str) -> None:
        if self._connection is not connection:
            return
        self._connection = None
        self.engaged = False
        if self._reply is not None and not self._reply.done():
            self._reply.set_exception(ConnectionError(f"{self.role} link lost: {reason}"))
        self._reply = None
        # The plant keeps the last set-points: a controller that goes away holds its axes.
        log.warning("cosim.device_left", role=self.role, reason=reason)


# --- device side ----------------------------------------------------------------------------


class RemotePlant:
    """The MotorPlant a device's controller sees: the world's last sensors, and the
    set-points and outputs it gives, collected for the world."""

    def __init__(self, axes: list[str], sensors: Sensors) -> None:
        self._axes = tuple(axes)
        self._index = {axis: i for i, axis in enumerate(self._axes)}
        self._orders: list[Order] = [(0.0, False)] * len(self._axes)
        self._outputs: list[Output] = []
        self.sensors = sensors
        self.update(sensors)

    def update(self, sensors: Sensors) -> None:
        n = len(self._axes)
        if not len(sensors.positions) == len(sensors.forward) == len(sensors.reverse) == n:
            raise ProtocolError(f"sensors for {n} axes expected, got {sensors!r}")
        self.sensors = sensors

    def collect(self) -> tuple[list[Order], list[Output]]:
        outputs, self._outputs = self._outputs, []
        return list(self._orders), outputs

    @property
    def axes(self) -> tuple[str, ...]:
        return self._axes

    def command(self, axis: str, position_counts: float, servo_on: bool) -> None:
        self._orders[self._index[axis]] = (position_counts, servo_on)

    def position(self, axis: str) -> float:
        return self.sensors.positions[self._index[axis]]

    def forward_limit(self, axis: str) -> bool:
        return self.sensors.forward[self._index[axis]]

    def reverse_limit(self, axis: str) -> bool:
        return self.sensors.reverse[self._index[axis]]

    def digital_input(self, n: int) -> int:
        inputs = self.sensors.inputs
        return inputs[n - 1] if 1 <= n <= len(inputs) else 1

    def set_output(self, n: int, level: int) -> None:
        self._outputs.append((n, level))


class LockstepController(DmcController):
    """A DmcController whose host commands wait for the next lockstepped tick."""

    def __init__(
        self,
        plant: RemotePlant,
        settings: GalilEmulatorSettings | None,
        name: str,
        engage: Callable[[], None],
    ) -> None:
        self._queued: list[HostCommand] = []
        self._engage = engage
        super().__init__(plant, settings, name=name)

    def submit(self, line: str, handle: int = 0) -> HostCommand:
        if not 0 <= handle < self.settings.handles:
            raise ValueError(f"{self.name}: handle {handle} outside 0..{self.settings.handles - 1}")
        command = HostCommand(line, handle)
        self._queued.append(command)
        self._engage()
        return command

    def withdraw(self, command: HostCommand) -> None:
        if command in self._queued:
            self._queued.remove(command)
        super().withdraw(command)

    @property
    def queued(self) -> int:
        return len(self._queued)

    def run_queued(self) -> None:
        """The host commands that arrived since the last tick, as submit runs them."""
        queued, self._queued = self._queued, []
        with self._lock:
            for command in queued:
                self._run_host(command)
                self._command_plant(changed_only=True)


class LockstepDevice:
    """The device end: builds the controller on the world's sensors and ticks it on cue."""

    def __init__(
        self, link: WorldLink, settings: GalilEmulatorSettings | None = None, name: str = ""
    ) -> None:
        welcome = link.welcome
        if welcome.sensors is None or not welcome.axes:
            raise ProtocolError(f"the world's welcome for a {welcome.role} carries no axes")
        self.link = link
        self.plant = RemotePlant(welcome.axes, welcome.sensors)
        self.controller = LockstepController(
            self.plant, settings, name or welcome.role, self._engage
        )
        self.steps = welcome.step
        """Physics steps the controller has ticked through (it powered up at the welcome)."""
        self._dt = welcome.dt
        self._ticking = False
        """The world ticks this controller every step (it asked, or its last tick was busy)."""

    def start(self) -> None:
        orders, outputs = self.plant.collect()
        self.link.send(Orders(orders=orders, outputs=outputs))
        self.link.listen(self._on_push)

    def _engage(self) -> None:
        # A host command queued: the world must tick us from its next step on (once: until
        # a tick says we are idle again, it does).
        if not self._ticking:
            self._ticking = True
            self.link.send(Engage())

    def _on_push(self, message: Message) -> None:
        if isinstance(message, Tick):
            self._tick(message)
        elif isinstance(message, Sync):
            self.plant.update(message.sensors)
            self._catch_up(message.step, message.dt)
        else:
            raise ProtocolError(f"{message.op!r} is not a message the world sends a controller")

    def _tick(self, message: Tick) -> None:
        self.plant.update(message.sensors)
        self._catch_up(message.step, message.dt)
        controller = self.controller
        controller.run_queued()
        controller.tick(message.dt)
        self.steps += 1
        busy = controller.busy or controller.queued > 0
        self._ticking = busy
        orders, outputs = self.plant.collect()
        self.link.send(Ticked(step=message.step, orders=orders, outputs=outputs, busy=busy))

    def _catch_up(self, step: int, dt: float) -> None:
        """The idle ticks skipped up to `step` (they advance the clock and the switches)."""
        if step < self.steps:
            raise ProtocolError(
                f"{self.controller.name}: the world is at step {step}, the controller already "
                f"ticked through {self.steps}"
            )
        controller = self.controller
        for _ in range(step - self.steps):
            controller.tick(dt)
        self.steps = step
