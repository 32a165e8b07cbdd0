"""``run.mcap``: records as ROS 2 messages (``log.encoding=ros2``) or JSON, log time = simulation time.

The engines hand over the records of the decimation grid (k % log.every == 0). The file is valid
after :meth:`McapLog.close`, which a run calls on every path (ok, diverged, error, Ctrl-C); before
that (a killed run, a full disk) its complete chunks are still readable (vafts_cosim.log.reader). In
ROS 2 encoding (vafts_cosim.log.ros2) the log also has /tf, the Omni's link frames from the joint
positions, and its URDF once on /robot_description, when the records have ``plant.q``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from mcap.writer import CompressionType, Writer

from vafts_cosim import __version__
from vafts_cosim.clock import stamp
from vafts_cosim.errors import LogWriteError
from vafts_cosim.graph.names import elements
from vafts_cosim.log import ros2
from vafts_cosim.log.bulk import BulkChunks, RowLayout
from vafts_cosim.log.channels import bind_channels, finite_row

ENCODINGS = ("ros2", "json")
#: bytes of an MCAP Message record besides its data: opcode, length, channel id, sequence, log and publish time
MESSAGE_HEADER = 1 + 8 + 2 + 4 + 8 + 8


def _strings(data: dict[str, Any]) -> dict[str, str]:
    """MCAP metadata values are strings: non-strings are stored as JSON."""
    return {k: v if isinstance(v, str) else json.dumps(v) for k, v in data.items()}


class McapLog:
    """Writes the records of one run (rows of ``signals`` at instants k h) to an MCAP file."""

    def __init__(
        self,
        path: Path,
        signals: tuple[str, ...],
        step: float,
        encoding: str,
        robot: ros2.Robot | None = None,
    ) -> None:
        if encoding not in ENCODINGS:
            raise ValueError(f"log encoding {encoding!r}: expected one of {', '.join(ENCODINGS)}")
        self.path, self.step, self.encoding, self.signals = path, step, encoding, signals
        self.channels = bind_channels(signals)
        self._q = elements("plant.q", signals)
        self._robot = robot if encoding == "ros2" and robot is not None and len(self._q) == 3 else None
        self._lengths = self._robot.lengths if self._robot is not None else None
        # ROS 2 encoders first (loading the message definitions takes a moment): once the file exists, the
        # run's first block follows at once
        self._encoders = [] if encoding == "json" else self._ros2_encoders(signals)
        self._file = open(path, "wb")  # noqa: SIM115 - closed by close(), on every path of a run
        # small chunks: finishing one must not stall a run paced to wall-clock time (~0.2 ms, not ~8 ms at 1 MiB)
        self._writer = Writer(self._file, compression=CompressionType.ZSTD, chunk_size=16 * 1024)
        self._writer.start(profile="ros2" if encoding == "ros2" else "", library=f"vafts-cosim {__version__}")
        self._ids: list[int] = []
        self.messages = 0
        if encoding == "json":
            for ch in self.channels:
                schema = self._writer.register_schema(ch.schema_name, "jsonschema", json.dumps(ch.schema).encode())
                self._ids.append(self._writer.register_channel(ch.topic, "json", schema))
            return
        topics = [ch.topic for ch in self.channels] + (["/tf"] if self._lengths is not None else [])
        for topic, enc in zip(topics, self._encoders, strict=True):
            schema = self._writer.register_schema(enc.typename, "ros2msg", enc.schema.encode())
            self._ids.append(self._writer.register_channel(topic, "cdr", schema))
        if self._lengths is not None:
            self._robot_description(ros2.urdf(self._robot))
        # a log without channels (a run that failed before its engine existed) writes no records
        self._bulk = BulkChunks(self._writer, RowLayout.of(self._ids, self._encoders)) if self._ids else None

    def _ros2_encoders(self, signals: tuple[str, ...]) -> list[ros2.Encoder]:
        """An encoder per channel, then /tf's when the records have the joint positions and the link lengths."""
        encoders = [ros2.Encoder(*(ros2.standard_type(ch) or ros2.custom_type(ch))) for ch in self.channels]
        if self._lengths is not None:
            encoders.append(ros2.Encoder("tf2_msgs/msg/TFMessage", ros2.tf_leaves(len(signals))))
        return encoders

    def _robot_description(self, text: str) -> None:
        """The URDF as one std_msgs/String on /robot_description at t = 0 (Foxglove's 3D panel loads it)."""
        typename = "std_msgs/msg/String"
        schema = self._writer.register_schema(typename, "ros2msg", ros2.msgdef(typename).encode())
        channel = self._writer.register_channel("/robot_description", "cdr", schema)
        store = ros2.typestore()
        data = ros2.cdr(store, typename, store.types[typename](data=text))
        self._writer.add_message(channel, log_time=0, data=data, publish_time=0, sequence=0)
        self.messages += 1

    def add_metadata(self, name: str, data: dict[str, Any]) -> None:
        """A metadata record (values that are not strings are stored as JSON)."""
        self._writer.add_metadata(name, _strings(data))

    def _log_row(self, k: int, row: np.ndarray) -> None:
        values = row.tolist()
        if not np.isfinite(row).all():
            values = finite_row(values)
        ns = stamp(k, self.step)
        for cid, ch in zip(self._ids, self.channels, strict=True):
            self._writer.add_message(cid, log_time=ns, data=ch.message(values), publish_time=ns, sequence=k)
        self.messages += len(self.channels)

    def write(self, ks: np.ndarray, rows: np.ndarray) -> None:
        """Log the records ``rows`` of instants ``ks``, and hand the chunks finished so far to the OS.

        A killed run so loses only the chunk it was filling (``read_log`` recovers the others); a write
        that fails (full disk, file-size limit) raises :class:`~vafts_cosim.errors.LogWriteError`.
        """
        k = int(ks[0]) if len(ks) else 0
        try:
            if self.encoding == "json":
                for k, row in zip(ks.tolist(), rows, strict=True):
                    self._log_row(k, row)
            else:
                self._log_block(ks, rows)
            self._file.flush()
        except OSError as exc:
            raise LogWriteError(f"cannot write {self.path.name} at step {k}: {exc}", k) from exc

    def _ros2_columns(self, ks: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
        """The log times [ns] of records ``ks`` (as ``round(k * step * 1e9)``) and their columns: the rows, then
        /tf's (as blocks side by side)."""
        ns = np.round(ks.astype(np.float64) * self.step * 1e9).astype(np.int64)
        if self._lengths is None:
            return ns, (rows,)
        return ns, (rows, ros2.tf_columns(rows[:, self._q], self._lengths))

    def _ros2_rows(self, ks: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The log times [ns] of records ``ks`` and their rows with /tf's columns."""
        ns, blocks = self._ros2_columns(ks, rows)
        return ns, np.hstack(blocks) if len(blocks) > 1 else rows

    def _log_block(self, ks: np.ndarray, rows: np.ndarray) -> None:
        """ROS 2 messages of a block of records: each channel's encoded at once, written as whole chunks in time
        order (vafts_cosim.log.bulk: the bytes of each message as ``Writer.add_message`` would write them)."""
        if self._bulk is None:
            return
        ns, blocks = self._ros2_columns(ks, rows)
        self._bulk.write(ks.astype(np.int64), ns, blocks)
        self.messages += len(self._ids) * len(ks)

    def ros2_channels(self) -> list[tuple[str, str, str]]:
        """(topic, type name, message definition) of each ROS 2 channel of the records, /tf last (the live view)."""
        topics = [ch.topic for ch in self.channels] + (["/tf"] if self._lengths is not None else [])
        return [(t, enc.typename, enc.schema) for t, enc in zip(topics, self._encoders, strict=True)]

    def ros2_messages(self, ks: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, list[list[bytes]]]:
        """The log times [ns] of records ``ks`` and, per channel of :meth:`ros2_channels`, their messages' bytes."""
        ns, rows = self._ros2_rows(ks, rows)
        return ns, [enc.encode(ns, rows) for enc in self._encoders]

    @property
    def robot_description(self) -> str | None:
        """The URDF the log carries on /robot_description, if any."""
        return ros2.urdf(self._robot) if self._robot is not None else None

    def record_bytes(self) -> int:
        """Bytes one record adds to the file before compression: its messages with their MCAP record headers.

        An upper bound of what it costs on disk (chunks are zstd-compressed); the run's pre-flight uses it.
        """
        row = np.zeros((1, len(self.signals)))
        if self.encoding == "json":
            sizes = [len(ch.message(row[0].tolist())) for ch in self.channels]
        else:
            sizes = [len(block[0]) for block in self.ros2_messages(np.zeros(1, np.int64), row)[1]]
        return sum(sizes) + MESSAGE_HEADER * len(sizes)

    def close(self, summary: dict[str, Any] | None = None) -> None:
        """Add the summary and finish the file (idempotent); the file is closed even when finishing it fails."""
        if self._file.closed:
            return
        try:
            if self.encoding == "ros2" and self._bulk is not None:
                self._bulk.flush()
            if summary is not None:
                self.add_metadata("summary", summary)
            self._writer.finish()
        finally:
            self._file.close()  # closes the descriptor even when flushing the last bytes fails
        if self.encoding == "ros2":  # the run directory is then a rosbag2 bag (storage mcap)
            ros2.write_bag_metadata(self.path)
