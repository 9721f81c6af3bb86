"""Host commands an emulated DMC-21x3 is armed to refuse: `?`, then TC1 names the code.

One `CommandFaults` per controller (`DmcController.faults`); see sim.faults for the others.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import structlog

from drivers.galil.protocol import ERROR_TEXTS
from sim.faults import positive_count
from sim.galil.errors import DmcError

log = structlog.get_logger(__name__)


@dataclass
class _Refusal:
    prefix: str
    code: int
    left: int


@dataclass
class CommandFaults:
    """Host commands of one emulated controller refused with a TC1 code (see the module)."""

    controller: str
    _armed: list[_Refusal] = field(default_factory=list)
    fired: list[str] = field(default_factory=list)
    """The host commands refused so far, oldest first."""

    def refuse(self, prefix: str, code: int, count: int = 1) -> None:
        """Answer `?` (TC1 `code`) to the next `count` host commands starting with `prefix`
        (compared without case or surrounding blanks, as the controller reads them)."""
        key = prefix.strip().upper()
        if not key:
            raise ValueError(f"{self.controller}: a refusal needs a command prefix, got {prefix!r}")
        if code not in ERROR_TEXTS:
            known = ", ".join(str(c) for c in sorted(ERROR_TEXTS))
            raise ValueError(f"{self.controller}: no TC1 code {code} (known: {known})")
        positive_count(count, f"{self.controller}: refusal of {key!r}")
        self._armed.append(_Refusal(key, code, count))

    def refusal(self, command: str) -> DmcError | None:
        """The error to answer `command` with, if one is armed for it (and count it)."""
        if not self._armed:
            return None
        text = command.strip().upper()
        for armed in self._armed:
            if text.startswith(armed.prefix):
                armed.left -= 1
                if not armed.left:
                    self._armed.remove(armed)
                self.fired.append(command)
                log.info(
                    "sim.fault_command_refused",
                    controller=self.controller,
                    command=command,
                    code=armed.code,
                )
                return DmcError(armed.code, "injected fault")
        return None

    @property
    def armed(self) -> int:
        return sum(a.left for a in self._armed)
