"""``log.live=true``: the run's channels served live over the Foxglove WebSocket protocol (docs/master.md).

The channels are those of the run's ROS 2 log, declared once by :class:`~vafts_cosim.log.writer.McapLog`
(log/channels.py): the same topics, ROS 2 types, message definitions and CDR bytes as ``run.mcap``; the URDF on
/robot_description goes to each client that subscribes to it. The server (the ``foxglove-sdk`` package) binds
to ``log.live_host`` (127.0.0.1 unless configured) on ``log.live_port``. A record of every ``log.live_every``
logged ones is sent; ``log.live_rate`` paces a simulation to that many simulated seconds per wall-clock second
(inf: as fast as it runs). A run through a hardware link is paced by the device already: its view never sleeps
and never blocks its loop (:class:`_Sender`: the records queue, a thread of the view encodes and sends them, the
oldest dropped when it falls behind; the server queues each client's messages alike).
"""

from __future__ import annotations

import contextlib
import math
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import Any

import numpy as np

from vafts_cosim.errors import ConfigError
from vafts_cosim.log.writer import McapLog

#: messages queued per client before the oldest are dropped (a second of every channel at 1 kHz)
BACKLOG = 16384
#: seconds the server stays up after the run's last record, so that the queued messages reach the clients
LINGER = 0.5
#: seconds without a new subscription after which a client that subscribed to some channels is taken as ready
SETTLE = 1.0
#: blocks of records a run through a hardware link queues for the view's thread before the oldest are dropped
QUEUE = 4096
#: how often the view's thread looks for queued records [s]
POLL = 0.005
#: the interpreter's thread switch interval while the view's thread runs [s]: a loop thread back from its C step
#: waits at most this long for the interpreter lock the view's thread holds (Python's default is 5 ms, a slot)
SWITCH = 1e-4


class _Sender:
    """The view's records off the run's thread (a run through a hardware link, whose loop must not wait on the
    view): :meth:`put` appends the block to a bounded deque (no lock, never blocks; when full, the oldest block
    is dropped), and a thread of its own takes the blocks every :data:`POLL` s and sends them."""

    def __init__(
        self, send: Callable[[np.ndarray, np.ndarray], None], realtime: contextlib.AbstractContextManager[Any] | None
    ) -> None:
        self.send, self.queue, self.realtime = send, deque(maxlen=QUEUE), realtime
        self.put_records = self.sent_records = 0
        self.closing = False
        self.interval = sys.getswitchinterval()
        sys.setswitchinterval(SWITCH)
        self.thread = threading.Thread(target=self._run, name="vafts-live-view", daemon=True)
        self.thread.start()

    def put(self, ks: np.ndarray, rows: np.ndarray) -> None:
        """Queue copies of the records (the caller reuses its buffers)."""
        self.queue.append((ks.copy(), rows.copy()))
        self.put_records += len(ks)

    def _run(self) -> None:
        """Send the queued blocks in order until :meth:`close` and the queue is empty (in :attr:`realtime`)."""
        with self.realtime or contextlib.nullcontext():
            self._drain()

    def _drain(self) -> None:
        """The loop of :meth:`_run`."""
        while True:
            closing = self.closing
            while self.queue:
                ks, rows = self.queue.popleft()
                self.send(ks, rows)
                self.sent_records += len(ks)
            if closing:
                return
            time.sleep(POLL)

    def close(self) -> int:
        """Send what is queued, stop the thread; the records dropped (the view's thread fell behind)."""
        self.closing = True
        self.thread.join()
        sys.setswitchinterval(self.interval)
        return self.put_records - self.sent_records


class _Subscriptions:
    """The server's listener: who subscribed to what, and the URDF for each new subscriber of its topic."""

    def __init__(self, topics: int, on_description: Any) -> None:
        self.topics, self.on_description = topics, on_description
        self.seen: dict[int, set[int]] = {}
        self.complete, self.first = threading.Event(), threading.Event()
        self.last = 0.0

    def on_subscribe(self, client: Any, channel: Any) -> None:
        """Note the subscription (:attr:`first`, :attr:`last`); a client subscribed to every channel sets
        :attr:`complete`."""
        channels = self.seen.setdefault(client.id, set())
        channels.add(channel.id)
        self.last = time.monotonic()
        self.first.set()
        if channel.topic == "/robot_description":
            self.on_description()
        if len(channels) >= self.topics:
            self.complete.set()

    def on_unsubscribe(self, client: Any, channel: Any) -> None:
        """Forget the subscription."""
        self.seen.get(client.id, set()).discard(channel.id)


class LiveView:
    """A record sink that sends the records of the log grid to Foxglove clients as they are made."""

    def __init__(
        self,
        log: McapLog,
        *,
        host: str,
        port: int,
        rate: float,
        paced_elsewhere: bool = False,
        section: contextlib.AbstractContextManager[Any] | None = None,
    ) -> None:
        """``paced_elsewhere``: a run through a hardware link; the view's thread runs inside ``section`` (the run's
        choice: SCHED_FIFO just below the loop's, on its CPUs, vafts_cosim.run.live_view)."""
        try:
            import foxglove
            from foxglove.channel import Channel
            from foxglove.websocket import Capability
        except ImportError as exc:
            raise ConfigError("log.live=true needs the foxglove-sdk package: pip install 'vafts-cosim[live]'") from exc
        if log.encoding != "ros2":
            raise ConfigError("log.live=true needs log.encoding=ros2 (the view shows the ROS 2 channels)")
        self.log = log
        self.rate = math.inf if paced_elsewhere else rate
        self.context = foxglove.Context()
        declared = log.ros2_channels()
        self.channels = [
            Channel(topic, schema=_schema(typename, text), message_encoding="cdr", context=self.context)
            for topic, typename, text in declared
        ]
        self.description = log.robot_description
        self.urdf: Any = None
        if self.description is not None:
            self.urdf = Channel(
                "/robot_description",
                schema=_schema("std_msgs/msg/String", _string_definition()),
                message_encoding="cdr",
                context=self.context,
            )
        self.subscriptions = _Subscriptions(len(self.channels) + (self.urdf is not None), self._send_description)
        self.server = foxglove.start_server(
            name="vafts-sim",
            host=host,
            port=port,
            context=self.context,
            server_listener=self.subscriptions,
            capabilities=[Capability.Time],
            message_backlog_size=BACKLOG,
        )
        self.start: float | None = None
        self.sent = self.dropped = 0
        self.sender = _Sender(self._send, section) if paced_elsewhere else None

    def wait_for_client(self, seconds: float) -> bool:
        """Wait up to ``seconds`` (log.live_wait) for a client: subscribed to every channel, or to those it shows
        (an app subscribes to its panels' topics only) with no new subscription for :data:`SETTLE` s; True if one is."""
        end = time.monotonic() + seconds
        subs = self.subscriptions
        if not subs.first.wait(seconds):
            return False
        while not subs.complete.is_set() and time.monotonic() - subs.last < SETTLE:
            left = min(SETTLE - (time.monotonic() - subs.last), end - time.monotonic())
            if left <= 0 or subs.complete.wait(left):
                break
        return True

    @property
    def port(self) -> int:
        """The port the server listens on (``log.live_port=0``: one the system chose)."""
        return int(self.server.port)

    def _send_description(self) -> None:
        """The URDF on /robot_description at t = 0, as the log has it (to every subscriber of the topic)."""
        from vafts_cosim.log import ros2

        store = ros2.typestore()
        typename = "std_msgs/msg/String"
        data = bytes(store.serialize_cdr(store.types[typename](data=self.description), typename))
        self.urdf.log(data, log_time=0)

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        """Send the records (the run decimates them: vafts_cosim.run.Decimate), paced to ``rate``; a run through a
        hardware link only queues them for the view's thread."""
        if not len(ks):
            return
        if self.sender is not None:
            self.sender.put(ks, rows)
        else:
            self._send(ks, rows)

    def _send(self, ks: np.ndarray, rows: np.ndarray) -> None:
        """Encode the records and hand their messages to the server, each at its time of ``rate``."""
        if self.start is None:
            self.start = time.monotonic()
        ns, messages = self.log.ros2_messages(ks, rows)
        for i, t in enumerate(ns.tolist()):
            if math.isfinite(self.rate):
                ahead = self.start + t * 1e-9 / self.rate - time.monotonic()
                if ahead > 0:
                    time.sleep(ahead)
            for channel, data in zip(self.channels, messages, strict=True):
                channel.log(data[i], log_time=t)
            self.server.broadcast_time(t)  # the app's current time (Capability.Time): plots follow the run
            self.sent += len(self.channels)

    def counts(self) -> dict[str, int]:
        """What the view sent and dropped, for summary.json's ``live``: messages sent, records dropped."""
        return {"messages": self.sent, "records_dropped": self.dropped}

    def __enter__(self) -> LiveView:
        return self

    def __exit__(self, *exc: object) -> None:
        """Send the queued records, let the messages reach the clients, then stop the server (on every path)."""
        try:
            if self.sender is not None:
                self.dropped = self.sender.close()
            time.sleep(LINGER)
        finally:
            self.server.stop()


def _schema(typename: str, definition: str) -> Any:
    """A Foxglove schema of a ROS 2 message definition (``ros2msg``), as the MCAP registers it."""
    from foxglove import Schema

    return Schema(name=typename, encoding="ros2msg", data=definition.encode())


def _string_definition() -> str:
    """std_msgs/msg/String's definition, as the log registers it."""
    from vafts_cosim.log import ros2

    return ros2.msgdef("std_msgs/msg/String")
