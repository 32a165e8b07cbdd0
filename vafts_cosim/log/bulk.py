"""Whole MCAP chunks of fixed-size messages built with numpy: the ROS 2 log's fast path (docs/performance.md).

mcap's Writer.add_message costs ~10 us a message in Python; a run logged every step has 7 messages a step.
Here a block of records becomes its Message records, the chunks that hold them (about ``chunk_size`` bytes
each, compressed as the Writer does) and their MessageIndex records in a few array operations, handed to the
Writer's stream with its chunk indices and statistics updated, so that ``Writer.finish`` writes the summary as
for messages it added itself. The message bytes are those of ``Writer.add_message``; the chunks may split
elsewhere. The Writer's private state used is named once, in :class:`WriterState` (mcap 1.6, constraints.txt).
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import zstandard
from mcap.opcode import Opcode
from mcap.records import Chunk, ChunkIndex
from mcap.writer import CompressionType, IndexType, Writer

if TYPE_CHECKING:
    from vafts_cosim.log.ros2 import Encoder

#: a Message record before its data: opcode, record length, channel id, sequence, log time, publish time
MESSAGE_HEAD = np.dtype(
    [("op", "u1"), ("len", "<u8"), ("channel", "<u2"), ("seq", "<u4"), ("log", "<u8"), ("pub", "<u8")]
)
#: a MessageIndex record before its (time, offset) pairs: opcode, record length, channel id, pairs' length
INDEX_HEAD = np.dtype([("op", "u1"), ("len", "<u8"), ("channel", "<u2"), ("size", "<u4")])


class WriterState:
    """The parts of mcap's Writer a bulk chunk updates (private attributes of mcap 1.6's ``Writer``)."""

    def __init__(self, writer: Writer) -> None:
        self.writer = writer
        self.records = writer._Writer__record_builder  # type: ignore[attr-defined]
        self.statistics = writer._Writer__statistics  # type: ignore[attr-defined]
        self.chunk_indices = writer._Writer__chunk_indices  # type: ignore[attr-defined]
        self.chunk_size: int = writer._Writer__chunk_size  # type: ignore[attr-defined]
        self.zstd = writer._Writer__compression == CompressionType.ZSTD  # type: ignore[attr-defined]
        if writer._Writer__compression not in (CompressionType.ZSTD, CompressionType.NONE):  # type: ignore[attr-defined]
            raise ValueError("bulk MCAP chunks: zstd or no compression")
        self.crcs: bool = writer._Writer__enable_crcs  # type: ignore[attr-defined]
        self.indexed = bool(writer._Writer__index_types & IndexType.MESSAGE)  # type: ignore[attr-defined]

    def flush(self) -> None:
        """Close the Writer's open chunk (a message it added itself), then write out its buffer.

        A chunk of schemas and channels alone (no message yet) the Writer would keep until it finishes: its records
        go to the data section as they are, so that the chunks written next are readable in a file never finished.
        """
        builder = self.writer._Writer__chunk_builder  # type: ignore[attr-defined]
        if builder is not None and builder.num_messages == 0 and builder.count:
            self.records.write(builder.end())
        self.writer._Writer__finalize_chunk()  # type: ignore[attr-defined]
        self.writer._Writer__flush()  # type: ignore[attr-defined]

    def tell(self) -> int:
        """The stream offset of the next record."""
        return self.writer._Writer__stream.tell()  # type: ignore[attr-defined]

    def emit(self, data: bytes) -> None:
        """Write ``data`` (whole records) to the stream as the Writer writes its own."""
        self.records.write(data)
        self.writer._Writer__flush()  # type: ignore[attr-defined]


@dataclass(frozen=True)
class RowLayout:
    """One record's messages on every channel, Message records included, as one numpy structured type.

    The row is a fixed byte template; its fields are the runs of float64 leaves whose sources are consecutive
    record columns, each builtin_interfaces/Time (sec, nanosec), and each Message record's log and publish time
    and sequence number. A block of records is then filled with one assignment per field, whatever its length.
    """

    channels: tuple[int, ...]
    template: np.ndarray
    #: byte offset of each channel's Message record in the row
    starts: tuple[int, ...]
    dtype: np.dtype
    #: float fields: (field name, first record column, column count)
    floats: tuple[tuple[str, int, int], ...]
    stamps: tuple[tuple[str, str], ...]
    times: tuple[str, ...]
    seqs: tuple[str, ...]

    @classmethod
    def of(cls, channels: Sequence[int], encoders: Sequence[Encoder]) -> RowLayout:
        """The layout of ``encoders``' messages (vafts_cosim.log.ros2) on ``channels``, in that order."""
        parts, starts, fields = [], [], _Fields()
        at = 0
        for channel, enc in zip(channels, encoders, strict=True):
            data = np.frombuffer(enc.template.data, np.uint8).copy()
            head = np.zeros(1, MESSAGE_HEAD)
            head["op"], head["len"], head["channel"] = Opcode.MESSAGE, MESSAGE_HEAD.itemsize - 9 + len(data), channel
            body = at + MESSAGE_HEAD.itemsize
            for off, src in sorted(enc.columns, key=lambda c: c[0]):
                if isinstance(src, int):
                    fields.float(body + off, src)
                else:  # a constant leaf: into the template once
                    data[off : off + 8] = np.frombuffer(struct.pack("<d", float(src)), np.uint8)
            for off in enc.template.stamps:
                fields.stamp(body + off)
            fields.header(at)
            parts += [head.view(np.uint8), data]
            starts.append(at)
            at += MESSAGE_HEAD.itemsize + len(data)
        return cls(tuple(channels), np.concatenate(parts), tuple(starts), fields.dtype(at), *fields.groups())

    def rows(self, n: int) -> np.ndarray:
        """``(n, width)`` bytes, each row the template."""
        return np.tile(self.template, (n, 1))

    @property
    def width(self) -> int:
        """Bytes of one record's messages."""
        return len(self.template)

    def fill(self, seq: np.ndarray, ns: np.ndarray, columns: Sequence[np.ndarray], raw: np.ndarray) -> None:
        """The Message records at times ``ns`` [ns] with sequence numbers ``seq`` of the record columns ``columns``
        (blocks of them side by side: the rows, then /tf's) into ``raw``: contiguous ``(n, width)`` bytes that hold
        the template already (:meth:`rows`), of which only the record's fields change."""
        out = raw.reshape(-1).view(self.dtype)
        for name, first, count in self.floats:
            out[name] = _columns(columns, first, count)
        sec, nsec = np.divmod(ns, 1_000_000_000)
        for s, ns_name in self.stamps:
            out[s], out[ns_name] = sec, nsec
        for name in self.times:
            out[name] = ns
        for name in self.seqs:
            out[name] = seq


def _columns(blocks: Sequence[np.ndarray], first: int, count: int) -> np.ndarray:
    """Record columns ``first`` .. ``first + count - 1`` of ``blocks`` side by side (all in one block: a run of
    leaves is one channel's, and a channel's columns are in one block)."""
    for block in blocks:
        width = block.shape[1]
        if first < width:
            if first + count > width:
                raise ValueError(f"record columns {first}..{first + count - 1} span two blocks")
            return block[:, first : first + count]
        first -= width
    raise ValueError(f"record column {first} beyond the blocks")


class _Fields:
    """The fields of a :class:`RowLayout` as they are found, merging consecutive float64 leaves into runs."""

    def __init__(self) -> None:
        self.names: list[str] = []
        self.formats: list[Any] = []
        self.offsets: list[int] = []
        self.floats: list[list[Any]] = []  # [name, first column, count, byte offset]
        self.stamps: list[tuple[str, str]] = []
        self.times: list[str] = []
        self.seqs: list[str] = []

    def _add(self, fmt: Any, offset: int) -> str:
        name = f"f{len(self.names)}"
        self.names.append(name)
        self.formats.append(fmt)
        self.offsets.append(offset)
        return name

    def float(self, offset: int, src: int) -> None:
        """A float64 leaf at byte ``offset`` from record column ``src``: extends the last run if it continues it."""
        last = self.floats[-1] if self.floats else None
        if last is not None and last[3] + 8 * last[2] == offset and last[1] + last[2] == src:
            last[2] += 1
            return
        self.floats.append([None, src, 1, offset])

    def stamp(self, offset: int) -> None:
        """A builtin_interfaces/Time: int32 sec, uint32 nanosec."""
        self.stamps.append((self._add("<i4", offset), self._add("<u4", offset + 4)))

    def header(self, at: int) -> None:
        """The log time, publish time and sequence of the Message record at ``at``."""
        f = MESSAGE_HEAD.fields
        self.times += [self._add("<u8", at + f["log"][1]), self._add("<u8", at + f["pub"][1])]
        self.seqs.append(self._add("<u4", at + f["seq"][1]))

    def dtype(self, width: int) -> np.dtype:
        """The structured type of a row of ``width`` bytes (float runs as sub-arrays)."""
        for run in self.floats:
            run[0] = self._add(("<f8", (run[2],)) if run[2] > 1 else "<f8", run[3])
        return np.dtype({"names": self.names, "formats": self.formats, "offsets": self.offsets, "itemsize": width})

    def groups(self) -> tuple[Any, ...]:
        """(floats, stamps, times, seqs) as RowLayout holds them."""
        return tuple((n, s, c) for n, s, c, _ in self.floats), tuple(self.stamps), tuple(self.times), tuple(self.seqs)


def index_records(channels: Sequence[int], ns: np.ndarray, offsets: np.ndarray) -> bytes:
    """The MessageIndex record of each channel: ``offsets[i, c]`` is message (i, c)'s offset in the chunk."""
    n, m = len(ns), len(channels)
    head = np.zeros(m, INDEX_HEAD)
    head["op"], head["len"], head["channel"], head["size"] = Opcode.MESSAGE_INDEX, 6 + 16 * n, channels, 16 * n
    pairs = np.empty((m, n, 2), "<u8")
    pairs[:, :, 0], pairs[:, :, 1] = ns, offsets.T
    out = np.empty((m, INDEX_HEAD.itemsize + 16 * n), np.uint8)
    out[:, : INDEX_HEAD.itemsize] = head.view(np.uint8).reshape(m, INDEX_HEAD.itemsize)
    out[:, INDEX_HEAD.itemsize :] = pairs.view(np.uint8).reshape(m, 16 * n)
    return out.tobytes()


#: the size a chunk of messages grows to before it is written (uncompressed): the records of several blocks, so
#: that the cost of a chunk (compression set-up, indexes) is shared by ~200 records; a killed run loses those
BULK_CHUNK = 256 * 1024


#: zstd's level for the chunks: -3 compresses a run's messages ~1.45x as fast as the default 3 (457 against
#: 316 MB/s on this machine) to files ~15 % larger (2.75:1 against 3.15:1), so that logging every step costs less
#: than the step (benchmarks/bench_log.py, docs/performance.md)
ZSTD_LEVEL = -3


class BulkChunks:
    """Writes blocks of records as the messages of a :class:`RowLayout`, row by row in time order, as chunks.

    The pending records' messages are filled in place into one buffer of templates (its constant bytes are written
    once), which grows as a block needs it."""

    def __init__(self, writer: Writer, layout: RowLayout) -> None:
        self.state, self.layout = WriterState(writer), layout
        self.compressor = zstandard.ZstdCompressor(level=ZSTD_LEVEL)
        self.per_chunk = max(1, max(self.state.chunk_size, BULK_CHUNK) // layout.width)
        self.buffer = layout.rows(self.per_chunk)
        self.times: list[np.ndarray] = []
        self.count = 0

    def write(self, seq: np.ndarray, ns: np.ndarray, columns: Sequence[np.ndarray]) -> None:
        """The messages of records at times ``ns`` [ns], sequence numbers ``seq``, on every channel, from their
        ``columns`` (:meth:`RowLayout.fill`); written once a chunk's worth is pending (:meth:`flush`: the rest)."""
        n = len(ns)
        if n == 0:
            return
        if self.count + n > len(self.buffer):
            grown = self.layout.rows(max(2 * len(self.buffer), self.count + n))
            grown[: self.count] = self.buffer[: self.count]
            self.buffer = grown
        self.layout.fill(seq, ns, columns, self.buffer[self.count : self.count + n])
        self.times.append(ns)
        self.count += n
        if self.count * self.layout.width >= BULK_CHUNK:
            self.flush()

    def flush(self) -> None:
        """Write the pending records as chunks of up to ``BULK_CHUNK`` bytes, with the statistics of their messages."""
        if not self.count:
            return
        n, width, channels = self.count, self.layout.width, self.layout.channels
        data, ns = self.buffer[:n], np.concatenate(self.times)
        self.state.flush()
        for a in range(0, n, self.per_chunk):
            b = min(n, a + self.per_chunk)
            offsets = np.arange(b - a)[:, None] * width + np.asarray(self.layout.starts)[None, :]
            self._chunk(channels, ns[a:b], memoryview(data[a:b].reshape(-1)), offsets)
        self.times, self.count = [], 0
        stats = self.state.statistics
        if stats.message_count == 0:
            stats.message_start_time = int(ns[0])
        stats.message_start_time = min(stats.message_start_time, int(ns.min()))
        stats.message_end_time = max(stats.message_end_time, int(ns.max()))
        stats.message_count += n * len(channels)
        for ch in channels:
            stats.channel_message_counts[ch] += n

    def _chunk(self, channels: Sequence[int], ns: np.ndarray, data: memoryview, offsets: np.ndarray) -> None:
        """One Chunk record of the messages ``data``, then its MessageIndex records, and its ChunkIndex."""
        s = self.state
        packed = self.compressor.compress(data) if s.zstd else data
        start, end = int(ns.min()), int(ns.max())
        chunk = Chunk(
            compression="zstd" if s.zstd else "",
            data=packed,
            message_start_time=start,
            message_end_time=end,
            uncompressed_crc=zlib.crc32(data) if s.crcs else 0,
            uncompressed_size=len(data),
        )
        offset = s.tell()
        chunk.write(s.records)
        length = s.records.count
        s.emit(b"")
        index_start = s.tell()
        indices = index_records(channels, ns, offsets) if s.indexed else b""
        sizes = [INDEX_HEAD.itemsize + 16 * len(ns)] * len(channels) if s.indexed else []
        s.emit(indices)
        s.chunk_indices.append(
            ChunkIndex(
                message_start_time=start,
                message_end_time=end,
                chunk_start_offset=offset,
                chunk_length=length,
                message_index_offsets={ch: index_start + sum(sizes[:i]) for i, ch in enumerate(channels) if s.indexed},
                message_index_length=len(indices),
                compression=chunk.compression,
                compressed_size=len(packed),
                uncompressed_size=len(data),
            )
        )
        s.statistics.chunk_count += 1
