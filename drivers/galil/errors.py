"""Errors of the Galil host side. Each names the controller, and where known the command."""

from __future__ import annotations


class GalilError(Exception):
    """Base of every failure talking to a DMC controller."""

    def __init__(self, controller: str, message: str) -> None:
        super().__init__(f"{controller}: {message}")
        self.controller = controller


class GalilCommandError(GalilError):
    """The controller answered `?`; `code` and `text` come from `TC1`."""

    def __init__(self, controller: str, command: str, code: int, text: str) -> None:
        super().__init__(controller, f"command {command!r} refused: error {code} {text}")
        self.command = command
        self.code = code
        self.text = text


class GalilTimeout(GalilError):
    """No complete reply within the timeout. The connection is dropped: its state is unknown."""

    def __init__(self, controller: str, command: str, timeout_s: float, received: bytes) -> None:
        got = f"received {received[:80]!r}" if received else "nothing received"
        super().__init__(controller, f"no reply to {command!r} within {timeout_s:g} s ({got})")
        self.command = command
        self.timeout_s = timeout_s
        self.received = received


class GalilConnectionError(GalilError):
    """Could not connect, or the connection was lost.

    `outcome_unknown` is True when a command had been sent and may have been executed
    (possibly starting motion); such a command is never re-sent automatically.
    """

    def __init__(
        self, controller: str, detail: str, command: str | None = None, sent: bool = False
    ) -> None:
        where = f" during {command!r}" if command else ""
        note = " (it may have been executed; not re-sent)" if sent else ""
        super().__init__(controller, f"{detail}{where}{note}")
        self.command = command
        self.outcome_unknown = sent


class GalilReplyError(GalilError):
    """The controller's bytes do not follow the protocol."""

    def __init__(self, controller: str, command: str, detail: str) -> None:
        super().__init__(controller, f"bad reply to {command!r}: {detail}")
        self.command = command
        self.detail = detail


class GalilWaitTimeout(GalilError):
    """A program did not signal completion (an output bit or a message) in time."""

    def __init__(self, controller: str, what: str, timeout_s: float, label: str | None) -> None:
        during = f" while running {label}" if label else ""
        super().__init__(controller, f"timed out after {timeout_s:g} s waiting for {what}{during}")
        self.what = what
        self.timeout_s = timeout_s
        self.label = label


class GalilMotionUnknown(GalilConnectionError):
    """The link failed (lost, or a reply never came) after a motion program was started
    or while waiting for it to finish: whether it ran to the end is unknown.

    The device keeps the program as in flight; before anything else is sent, the state is
    read back (`GalilDevice.settle_motion`) to confirm the motion finished or to stop for
    the operator. The motion itself is never re-sent automatically.
    """

    def __init__(self, controller: str, label: str, command: str, cause: GalilError) -> None:
        detail = str(cause).removeprefix(f"{controller}: ")
        super().__init__(controller, f"{label} outcome unknown: {detail}")
        self.command = command
        self.outcome_unknown = True
        self.label = label
        self.cause = cause


class GalilMotionUnconfirmed(GalilError):
    """After a lost link, the state read back does not show the motion finished."""

    def __init__(self, controller: str, label: str, state: str) -> None:
        super().__init__(
            controller,
            f"{label} did not report completion after the connection was lost ({state}); "
            "it was not re-sent",
        )
        self.label = label
        self.state = state
