"""Helpers of the hardware-link tests: the device emulator in a thread or a child process, a raw host."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from vafts_cosim.config.compose import load_config
from vafts_cosim.hil.device import DeviceEmulator
from vafts_cosim.hil.protocol import COMMAND, STATE, Command, CommandFlag, PacketReader, State

#: the 1 kHz scenario with the device on any free loopback port
HARDWARE = ["scenario=hardware_1khz", "link.port=0"]


def config(*overrides: str) -> DictConfig:
    return load_config([*HARDWARE, *overrides])


@contextlib.contextmanager
def emulator_thread(cfg: DictConfig) -> Iterator[DeviceEmulator]:
    """The emulator serving ``cfg`` in a background thread (protocol tests: no timing guarantees)."""
    emulator = DeviceEmulator(cfg)
    stop = threading.Event()
    thread = threading.Thread(target=emulator.serve, args=(stop,), daemon=True)
    thread.start()
    try:
        yield emulator
    finally:
        stop.set()
        thread.join(5)
        assert not thread.is_alive(), "the emulator did not stop"
        emulator.close()


def wait_until(condition: Callable[[], bool], timeout: float = 2.0) -> bool:
    """Poll ``condition`` until it holds or ``timeout`` s pass (the emulator thread may lag a stalled host)."""
    end = time.monotonic() + timeout
    while not (held := condition()) and time.monotonic() < end:
        time.sleep(1e-3)
    return held


class Host:
    """A bare host socket speaking the protocol to the device at ``address``."""

    def __init__(self, address: tuple[str, int], session: int = 0x5EED) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.connect(address)
        self.session, self.sequence = session, 0
        self.nonce = 0  # the device's, from its first state (the handshake)
        self.reader = PacketReader(STATE)
        self.sent_at = 0.0  # time.monotonic() of the last command
        self.device_time = 0.0  # the newest state's device time [s]

    def command(
        self, tau: tuple[float, float, float] = (0.0, 0.0, 0.0), enable: bool = True, nonce: int | None = None
    ) -> bytes:
        """Send the next command (with the learnt nonce unless ``nonce`` is given); returns its datagram."""
        self.sequence += 1
        flags = CommandFlag.ENABLE if enable else CommandFlag(0)
        packet = Command(
            self.session, self.sequence, self.nonce if nonce is None else nonce, 1e-3 * self.sequence, tau, flags
        )
        data = COMMAND.encode(packet)
        self.sent_at = time.monotonic()  # before the send: the device may take it in before send() returns
        self.sock.send(data)
        return data

    def states(self, duration: float) -> list[State]:
        """Valid states of this session received within ``duration`` seconds (the first one gives the nonce).

        Whatever is already queued is read even when ``duration`` has passed (a stalled caller loses nothing)."""
        out = []
        end = time.monotonic() + duration
        while True:
            self.sock.settimeout(max(0.0, end - time.monotonic()))
            try:
                state = self.reader.read(self.sock.recv(2048), self.session, self.nonce)
            except (TimeoutError, BlockingIOError):
                break
            if state is not None:
                self.nonce = self.nonce or state.nonce
                self.device_time = max(self.device_time, state.time)
                out.append(state)
        return out

    def answer(self, timeout: float = 5.0) -> State | None:
        """The next valid state of this session, waiting at most ``timeout`` s for it (None: none came)."""
        end = time.monotonic() + timeout
        while (left := end - time.monotonic()) > 0:
            got = self.states(min(left, 0.01))
            if got:
                return got[0]
        return None

    def hello(self, timeout: float = 5.0) -> State:
        """The handshake: a hello (no nonce, no torque) until the device answers; its first state."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.command(enable=False, nonce=0)
            got = self.states(0.02)
            if got:
                return got[0]
        raise AssertionError(f"no answer to the hello within {timeout} s")

    def drive(self, tau: tuple[float, float, float], duration: float, patience: float = 5.0) -> list[State]:
        """Send enabling commands at about 1 kHz (after the handshake) until the device's clock (the states'
        ``time``, ticks x period) has moved on by ``duration`` s, or ``duration + patience`` s of wall time
        have passed (a silent device); the states received. The device's clock, not this process's: a stall
        of the test process (host and emulator thread alike) does not shorten what the plant saw."""
        if not self.nonce:
            self.hello()
        out: list[State] = []
        until = self.device_time + duration - 1e-9
        give_up = time.monotonic() + duration + patience
        while self.device_time < until and time.monotonic() < give_up:
            self.command(tau)
            out += self.states(1e-3)
        return out

    def close(self) -> None:
        self.sock.close()


class EmulatorProcess:
    """``vafts-device`` in a child process on a free loopback port (its own core, as in real use)."""

    def __init__(self, run_dir: Path, *overrides: str, env: dict[str, str] | None = None) -> None:
        cmd = [sys.executable, "-m", "vafts_cosim.hil.device", *HARDWARE, f"hydra.run.dir={run_dir}", *overrides]
        env = {**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})}
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        assert self.proc.stdout is not None
        for line in self.proc.stdout:  # the banner names the bound port
            if line.startswith("vafts-device: ") and "udp://" in line:
                self.port = int(line.split("udp://", 1)[1].split(",", 1)[0].rsplit(":", 1)[1])
                return
        self.proc.kill()
        raise RuntimeError(f"vafts-device did not start: {self.proc.stderr.read() if self.proc.stderr else ''}")

    def __enter__(self) -> EmulatorProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.proc.poll() is None:
            self.kill()

    def kill(self) -> None:
        """SIGKILL: the device vanishes without a word."""
        self.proc.kill()
        self.proc.wait(10)

    def stop(self, signals: int = 1) -> dict[str, Any]:
        """SIGTERM (``signals`` times, back to back); the counts the emulator prints when it exits."""
        for _ in range(signals):
            with contextlib.suppress(ProcessLookupError):
                self.proc.send_signal(signal.SIGTERM)
        out, _ = self.proc.communicate(timeout=10)
        counts = [line for line in out.splitlines() if line.startswith("vafts-device: {")]
        return json.loads(counts[-1].split("vafts-device: ", 1)[1])
