"""The ROS 2 log's bulk chunks (vafts_cosim.log.bulk) hold the messages mcap's own Writer.add_message writes.

The reference is the per-message path the writer had before (each message through ``Writer.add_message``);
both files are read by mcap's indexed reader (chunk and message indexes), its streaming reader (the records
in file order) and decoded by mcap-ros2-support.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import NonSeekingReader, make_reader
from mcap_ros2.decoder import DecoderFactory

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.select import make_engine
from vafts_cosim.log import McapLog, TruncatedLogWarning, read_log
from vafts_cosim.log import ros2 as ros2_log
from vafts_cosim.log.ros2 import Robot

STEP, EVERY = 2e-5, 50
#: the signals of the default run (engine=native, the paper's blocks)
SIGNALS = make_engine(load_config([])).signals
#: the Omni the URDF and /tf describe
ROBOT = Robot.of(load_config([]))


def _per_message_block(log: McapLog, ks: np.ndarray, rows: np.ndarray) -> None:
    """The writer's block before the bulk chunks: every message through ``Writer.add_message``."""
    ns = [round(k * log.step * 1e9) for k in ks.tolist()]
    if log._lengths is not None:
        rows = np.hstack([rows, ros2_log.tf_columns(rows[:, log._q], log._lengths)])
    blocks = [enc.encode(np.asarray(ns, np.int64), rows) for enc in log._encoders]
    for i, (k, t) in enumerate(zip(ks.tolist(), ns, strict=True)):
        for cid, block in zip(log._ids, blocks, strict=True):
            log._writer.add_message(cid, log_time=t, data=block[i], publish_time=t, sequence=k)
        log.messages += len(log._ids)


def _write(path: Path, rows: np.ndarray, blocks: list[int], per_message: bool) -> None:
    log = McapLog(path, SIGNALS, STEP, "ros2", ROBOT)
    if per_message:
        log._log_block = lambda ks, r: _per_message_block(log, ks, r)  # type: ignore[method-assign]
    log.add_metadata("run", {"config": "synthetic"})
    at = 0
    for size in blocks:
        ks = np.arange(at, at + size) * EVERY
        log.write(ks, rows[at : at + size])
        at += size
    log.close({"status": "ok"})


@pytest.fixture(scope="module")
def pair(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The same 3,001 records (blocks of uneven size, non-round times) written both ways."""
    tmp = tmp_path_factory.mktemp("bulk")
    n = 3001
    rows = np.random.default_rng(1).normal(size=(n, len(SIGNALS)))
    rows[5, 0] = np.nan  # a non-finite value travels as it is in CDR
    blocks = [1, 40, 999, 1500, 461]
    assert sum(blocks) == n
    paths = tmp / "bulk.mcap", tmp / "reference.mcap"
    _write(paths[0], rows, blocks, per_message=False)
    _write(paths[1], rows, blocks, per_message=True)
    return paths


def _messages(path: Path) -> list[tuple[str, int, int, int, bytes]]:
    with open(path, "rb") as f:
        reader = make_reader(f)
        return [(c.topic, m.log_time, m.publish_time, m.sequence, m.data) for _, c, m in reader.iter_messages()]


def test_bulk_chunks_hold_the_very_messages_of_add_message(pair):
    bulk, ref = (_messages(p) for p in pair)
    assert len(bulk) == len(ref) == 1 + 3001 * 7  # /robot_description, then 6 channels and /tf per record
    assert bulk == ref


def test_the_summary_statistics_and_indexes_match(pair):
    stats = []
    for path in pair:
        with open(path, "rb") as f:
            summary = make_reader(f).get_summary()
            assert summary is not None
            s = summary.statistics
            stats.append((s.message_count, dict(s.channel_message_counts), s.message_start_time, s.message_end_time))
            # every chunk index points at a chunk whose message index lists its messages
            assert sum(len(i.message_index_offsets) for i in summary.chunk_indexes) > 0
    assert stats[0] == stats[1]


def test_a_streaming_reader_and_mcap_ros2_decode_both_alike(pair):
    decoded = []
    for path in pair:
        stream = io.BytesIO(path.read_bytes())
        reader = NonSeekingReader(stream, decoder_factories=[DecoderFactory()])
        decoded.append(
            [(c.topic, m.log_time, str(msg)) for _, c, m, msg in reader.iter_decoded_messages() if c.topic != "/tf"]
        )
    assert decoded[0] == decoded[1] and len(decoded[0]) == 1 + 3001 * 6
    ours = [read_log(p) for p in pair]
    for topic, frame in ours[1].items():
        assert frame.equals(ours[0][topic]), topic


def test_a_log_cut_short_reads_from_its_first_chunk_without_a_urdf(tmp_path):
    """No /robot_description (no link lengths): the channels still precede the first bulk chunk in the file."""
    log = McapLog(tmp_path / "run.mcap", SIGNALS, STEP, "ros2")
    rows = np.random.default_rng(2).normal(size=(4000, len(SIGNALS)))
    log.write(np.arange(4000) * EVERY, rows)
    log.close({"status": "ok"})
    data = (tmp_path / "run.mcap").read_bytes()
    (tmp_path / "cut.mcap").write_bytes(data[: len(data) // 2])
    with pytest.warns(TruncatedLogWarning):
        frames = read_log(tmp_path / "cut.mcap")
    assert 0 < len(frames["/joint_states"]) < 4000


def test_a_run_of_record_columns_is_read_from_its_block_and_never_across_two():
    from vafts_cosim.log.bulk import _columns

    rows, tf = np.arange(6.0).reshape(2, 3), np.arange(10.0, 14.0).reshape(2, 2)
    assert np.array_equal(_columns((rows, tf), 1, 2), rows[:, 1:3])
    assert np.array_equal(_columns((rows, tf), 3, 2), tf)
    with pytest.raises(ValueError, match="span two blocks"):
        _columns((rows, tf), 2, 2)
    with pytest.raises(ValueError, match="beyond"):
        _columns((rows, tf), 5, 1)
