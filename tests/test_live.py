"""The live view (log.live=true) seen by an independent client: the ``websockets`` package speaking the Foxglove
WebSocket protocol by hand, decoding with mcap-ros2-support; what it receives is checked against run.mcap."""

from __future__ import annotations

import json
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from websockets.sync.client import connect

#: the protocol the foxglove-sdk server speaks (the Foxglove WebSocket protocol)
SUBPROTOCOL = "foxglove.sdk.v1"
#: a message-data frame: opcode 1, subscription id, log time [ns], then the CDR payload
FRAME = struct.Struct("<BIQ")


def _started(args: list[str], cwd: Path) -> tuple[subprocess.Popen[str], str]:
    """vafts-sim ARGS started, and the URL its live view announced (read from its stdout, bounded)."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    cmd = [sys.executable, "-m", "vafts_cosim", *args]
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    assert proc.stdout is not None
    for _ in range(200):  # the lines before the announcement: Hydra's and the server's
        line = proc.stdout.readline()
        if "live view on " in line:
            return proc, line.split("live view on ")[1].split()[0]
        if not line:
            break
    proc.kill()
    raise AssertionError(f"no live view announced: {proc.communicate()}")


def _receive(url: str) -> tuple[dict[int, dict], dict[int, list[tuple[int, bytes]]]]:
    """Subscribe to every advertised channel; the channels and, per channel id, (log time, payload) received."""
    with connect(url, subprotocols=[SUBPROTOCOL], max_size=None, open_timeout=30) as ws:
        channels: dict[int, dict] = {}
        while not channels:  # serverInfo, then advertise
            msg = json.loads(ws.recv(timeout=30))
            if msg["op"] == "advertise":
                channels = {c["id"]: c for c in msg["channels"]}
        ids = list(channels)
        ws.send(
            json.dumps({"op": "subscribe", "subscriptions": [{"id": i, "channelId": c} for i, c in enumerate(ids)]})
        )
        got: dict[int, list[tuple[int, bytes]]] = {c: [] for c in ids}
        try:
            while True:  # until the server closes at the end of the run
                frame = ws.recv(timeout=60)
                if isinstance(frame, bytes) and frame[0] == 1:
                    _, sub, t = FRAME.unpack_from(frame)
                    got[ids[sub]].append((t, frame[FRAME.size :]))
        except Exception as exc:  # ConnectionClosed when the run ends
            if "ConnectionClosed" not in type(exc).__name__:
                raise
    return channels, got


@pytest.mark.slow
def test_a_client_receives_every_logged_record_as_the_mcap_has_it(tmp_path):
    run = tmp_path / "run"
    args = ["scenario=collision", "outer_loop=vac", "sim.duration=0.3", "log.live=true", "log.live_port=0"]
    args += ["log.live_every=1", "log.live_wait=60", f"hydra.run.dir={run}"]
    proc, url = _started(args, tmp_path)
    assert url.startswith("ws://127.0.0.1:")  # loopback unless configured
    channels, got = _receive(url)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    logged: dict[str, list[tuple[int, bytes]]] = {}
    with open(run / "run.mcap", "rb") as f:
        for _, channel, message in make_reader(f).iter_messages():
            logged.setdefault(channel.topic, []).append((message.log_time, message.data))
    received = {channels[c]["topic"]: v for c, v in got.items()}
    assert set(received) == set(logged) and len(logged["/joint_states"]) == 301  # t = 0 .. 0.3 s at 1 kHz
    for topic, messages in logged.items():
        assert received[topic] == messages, topic  # the same count, times and CDR bytes
    # decoded from the advertised schema alone, the values are the log's
    decoders = {c["topic"]: DecoderFactory().decoder_for("cdr", _schema(c)) for c in channels.values()}
    q = [list(decoders["/joint_states"](data).position) for _, data in received["/joint_states"]]
    with open(run / "run.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        expected = [list(m.position) for _, _, _, m in reader.iter_decoded_messages(topics=["/joint_states"])]
    assert q == expected and q[0] != q[-1]
    urdf = decoders["/robot_description"](received["/robot_description"][0][1]).data
    assert urdf.startswith("<?xml") and "<robot" in urdf


def _schema(channel: dict) -> object:
    """An mcap Schema record of an advertised channel (for mcap-ros2-support's decoder)."""
    from mcap.records import Schema

    return Schema(
        id=channel["id"],
        name=channel["schemaName"],
        encoding=channel["schemaEncoding"],
        data=channel["schema"].encode(),
    )


def test_the_shipped_layout_shows_channels_and_fields_the_live_view_serves(tmp_path):
    """docs/foxglove-layout.json: every plotted path names a served topic and a field of its message definition."""
    from vafts_cosim.config.compose import load_config
    from vafts_cosim.engines.select import make_engine
    from vafts_cosim.log import McapLog
    from vafts_cosim.paths import DOCS_DIR

    layout = json.loads((DOCS_DIR / "foxglove-layout.json").read_text())
    from vafts_cosim.log.ros2 import Robot

    cfg = load_config([])
    log = McapLog(tmp_path / "x.mcap", make_engine(cfg).signals, 2e-5, "ros2", Robot.of(cfg))
    served = {topic: definition for topic, _, definition in log.ros2_channels()}
    log.close()
    panels = layout["configById"]
    paths = [p["value"] for panel in panels.values() for p in panel.get("paths", [])]
    assert len(paths) == 5
    for path in paths:  # /topic.field[index] or /topic.a.b.c
        topic, _, fields = path.partition(".")
        first = fields.split(".")[0].split("[")[0]
        assert topic in served and f" {first}\n" in served[topic] + "\n", path
    urdf = panels["3D!omni"]["layers"]["urdf"]
    assert urdf["sourceType"] == "topic" and urdf["topic"] == "/robot_description" and log.robot_description
    assert panels["3D!omni"]["followTf"] == "base" and "base" in log.robot_description
    assert set(_leaves(layout["layout"])) == set(panels)


def _leaves(node: object) -> list[str]:
    """The panel ids of a layout tree."""
    if isinstance(node, str):
        return [node]
    assert isinstance(node, dict)
    return _leaves(node["first"]) + _leaves(node["second"])


@pytest.mark.slow
def test_a_hil_run_with_the_view_on_is_paced_by_its_device_and_loses_no_record(tmp_path):
    """The 1 kHz link with every record sent live (a client subscribed): the view neither paces nor stalls it."""
    from hil_support import EmulatorProcess

    with EmulatorProcess(tmp_path / "device", "device.watchdog=0.25") as device:
        args = ["scenario=hardware_1khz", "engine=master", "graph=hil", f"link.port={device.port}", "sim.duration=2"]
        args += ["link.timeout=0.3", "link.max_miss_fraction=1", "log.live=true", "log.live_port=0"]
        args += ["log.live_every=1", "log.live_rate=0.25", "log.live_wait=60", f"hydra.run.dir={tmp_path / 'run'}"]
        proc, url = _started(args, tmp_path)
        channels, got = _receive(url)
        _, err = proc.communicate(timeout=120)
        device.stop()
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert proc.returncode == 0 and summary["status"] == "ok", err
    assert "records_dropped" not in summary  # the logger, which also feeds the view, kept up with the ring
    # live_rate=0.25 would take 8 s: a run through a link is paced by its device alone
    assert summary["wall_time_s"] < 6.0
    joint = next(c for c, ch in channels.items() if ch["topic"] == "/joint_states")
    assert len(got[joint]) == summary["steps"] + 1  # every record, t = 0 .. 2 s
    records = sum(len(v) for c, v in got.items() if channels[c]["topic"] != "/robot_description")
    assert summary["live"] == {"messages": records, "records_dropped": 0}  # what the view says it sent, and no drop


def test_a_hil_runs_view_queues_and_drops_and_never_waits_on_a_stalled_sender(tmp_path):
    """paced_elsewhere (a run through a hardware link): write() only queues; a stalled sender costs the loop
    nothing, the oldest blocks are dropped beyond the queue, and the newest are sent in order once it resumes."""
    import threading

    import numpy as np

    from vafts_cosim.config.compose import load_config
    from vafts_cosim.engines.select import make_engine
    from vafts_cosim.log import McapLog
    from vafts_cosim.log import live as live_mod

    signals = make_engine(load_config([])).signals
    log = McapLog(tmp_path / "x.mcap", signals, 1e-3, "ros2", None)
    view = live_mod.LiveView(log, host="127.0.0.1", port=0, rate=1.0, paced_elsewhere=True)
    entered, resume, sent = threading.Event(), threading.Event(), []

    def stalled(ks: np.ndarray, rows: np.ndarray) -> None:  # the view's thread, held until the loop is done
        entered.set()
        assert resume.wait(30), "never resumed"
        sent.extend(ks.tolist())

    view.sender.send = stalled
    extra = 10
    rows = np.zeros((1, len(signals)))
    with view:
        view.write(np.array([0]), rows)
        assert entered.wait(30)  # the view's thread holds record 0
        for k in range(1, live_mod.QUEUE + extra + 1):
            view.write(np.array([k]), rows)
        resume.set()  # reached only because every write returned while the sender was stalled
    log.close()
    assert view.counts()["records_dropped"] == extra
    assert sent == [0, *range(extra + 1, live_mod.QUEUE + extra + 1)]  # the oldest queued were dropped, in order


@pytest.mark.slow
def test_log_live_wait_takes_an_app_that_subscribes_to_some_channels_only(tmp_path):
    """An app subscribes to its panels' topics, not to every channel: the wait ends SETTLE s after its last
    subscription, not at log.live_wait; without any client it ends at log.live_wait, saying so."""
    import threading

    from vafts_cosim.config.compose import load_config
    from vafts_cosim.engines.select import make_engine
    from vafts_cosim.log import McapLog
    from vafts_cosim.log import live as live_mod

    log = McapLog(tmp_path / "x.mcap", make_engine(load_config([])).signals, 1e-3, "ros2", None)
    with live_mod.LiveView(log, host="127.0.0.1", port=0, rate=1.0) as view:
        assert not view.wait_for_client(0.2)  # nobody there
        done = threading.Event()

        def app() -> None:  # subscribes to /joint_states only, then stays connected until the wait has ended
            with connect(f"ws://127.0.0.1:{view.port}", subprotocols=[SUBPROTOCOL], open_timeout=30) as ws:
                channels: list[dict] = []
                while not channels:
                    msg = json.loads(ws.recv(timeout=30))
                    channels = msg.get("channels", []) if msg["op"] == "advertise" else []
                joint = next(c["id"] for c in channels if c["topic"] == "/joint_states")
                ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": 0, "channelId": joint}]}))
                done.wait(60)

        client = threading.Thread(target=app)
        client.start()
        try:
            ready = view.wait_for_client(60)
            assert ready and view.subscriptions.first.is_set() and not view.subscriptions.complete.is_set()
            assert live_mod.time.monotonic() - view.subscriptions.last >= live_mod.SETTLE
        finally:
            done.set()
            client.join()
    log.close()
