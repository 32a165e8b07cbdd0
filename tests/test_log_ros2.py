"""ROS 2 logs (vafts_cosim.log.ros2) read back by independent readers: rosbags and mcap-ros2-support.

The run is a real ``vafts-sim`` run (console script, another working directory), once in each
encoding: both must give the same numbers to our reader, and the ROS 2 one the same numbers to
readers that share no code with ours.
"""

from __future__ import annotations

import itertools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from cli_support import script
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from vafts_cosim.config.compose import load_config
from vafts_cosim.log import read_log
from vafts_cosim.log.ros2 import FRAMES, Robot, urdf

STEP, EVERY = 2e-5, 50
STANDARD = {
    "/joint_states": "sensor_msgs/msg/JointState",
    "/wrench": "geometry_msgs/msg/WrenchStamped",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/robot_description": "std_msgs/msg/String",
}


@pytest.fixture(scope="module")
def logs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """run.mcap of the collision scenario (contact: a non-zero wrench) in each encoding."""
    tmp = tmp_path_factory.mktemp("ros2")
    out = {}
    for encoding in ("ros2", "json"):
        args = ["scenario=collision", "outer_loop=vac", "sim.duration=0.7", f"log.encoding={encoding}"]
        proc = script("vafts-sim", *args, f"hydra.run.dir={tmp / encoding}", cwd=tmp)
        assert proc.returncode == 0, proc.stderr
        out[encoding] = tmp / encoding / "run.mcap"
    return out


def test_both_encodings_read_back_equal(logs):
    ros, js = read_log(logs["ros2"]), read_log(logs["json"])
    assert set(ros) == set(js) | {"/tf", "/robot_description"}
    for topic, frame in js.items():
        assert (ros[topic].index == frame.index).all()
        np.testing.assert_array_equal(ros[topic][list(frame.columns)].to_numpy(), frame.to_numpy())
    assert np.abs(ros["/wrench"]["force[1]"]).max() > 0.1  # the wall (normal x) was touched


def test_rosbags_reads_standard_and_custom_messages(logs):
    ours = read_log(logs["ros2"])
    with AnyReader([logs["ros2"]], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        assert {t: types[t] for t in STANDARD} == STANDARD
        assert types["/controller"] == "vafts_msgs/msg/Controller"
        got: dict[str, list] = {t: [] for t in types}
        for conn, stamp, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            got[conn.topic].append((stamp, msg))
    joints = got["/joint_states"]
    assert len(joints) == round(0.7 / STEP / EVERY) + 1 == len(ours["/joint_states"])
    for k, (stamp, msg) in enumerate(joints):
        assert stamp == round(k * EVERY * STEP * 1e9) == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    assert list(joints[0][1].name) == ["joint1", "joint2", "joint3"]
    np.testing.assert_array_equal(
        np.array([m.position for _, m in joints]), ours["/joint_states"][[f"position[{i}]" for i in (1, 2, 3)]]
    )
    force = np.array([[m.wrench.force.x, m.wrench.force.y, m.wrench.force.z] for _, m in got["/wrench"]])
    np.testing.assert_array_equal(force, ours["/wrench"][["force[1]", "force[2]", "force[3]"]])
    np.testing.assert_array_equal(
        np.array([m.error for _, m in got["/controller"]]), ours["/controller"].filter(like="error[")
    )
    ((_, description),) = got["/robot_description"]
    assert ET.fromstring(description.data).get("name") == "phantom_omni"


def _rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    u, w = q[:3], q[3]
    return v + 2 * np.cross(u, np.cross(u, v) + w * v)


def test_tf_frames_compose_to_the_logged_end_effector(logs):
    with AnyReader([logs["ros2"]], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        tf = [
            reader.deserialize(raw, c.msgtype)
            for c, _, raw in reader.messages([x for x in reader.connections if x.topic == "/tf"])
        ]
    ee = read_log(logs["ros2"], topics=["/end_effector"])["/end_effector"].filter(like="position[").to_numpy()
    assert len(tf) == len(ee)
    for msg, expected in zip(tf, ee, strict=True):
        chain = [(t.header.frame_id, t.child_frame_id) for t in msg.transforms]
        assert chain == list(itertools.pairwise(FRAMES))
        pos, rot = np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
        for t in msg.transforms:  # parent <- child: p = p + R t, R = R r
            tr, r = t.transform.translation, t.transform.rotation
            pos = pos + _rotate(rot, np.array([tr.x, tr.y, tr.z]))
            x1, y1, z1, w1 = rot
            x2, y2, z2, w2 = r.x, r.y, r.z, r.w
            rot = np.array(
                [
                    w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                    w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                    w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
                    w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                ]
            )
        np.testing.assert_allclose(pos, expected, atol=1e-12)


def test_mcap_ros2_decodes_every_message(logs):
    counts: dict[str, int] = {}
    with open(logs["ros2"], "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        for _, channel, _, msg in reader.iter_decoded_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/joint_states":
                assert len(msg.position) == len(msg.effort) == 3
    assert counts["/robot_description"] == 1 and counts["/tf"] == counts["/joint_states"] == 701  # t = 0 .. 0.7 s


def test_read_log_reads_only_the_topics_asked_for(logs):
    frames = read_log(logs["ros2"], topics=["/wrench", "/tf"])
    assert set(frames) == {"/wrench", "/tf"} and len(frames["/tf"].columns) == 4 * 7


def test_urdf_link_lengths_and_limits_are_the_configs():
    cfg = load_config(["plant.link_lengths=[0.135,0.14]", "device.torque_limit=[0.4,0.5,0.6]"])
    robot = ET.fromstring(urdf(Robot.of(cfg)))
    joints = {j.get("name"): j for j in robot.iter("joint")}
    assert joints["joint3"].find("origin").get("xyz") == "0 0 0.135"
    assert float(joints["joint3"].find("origin").get("rpy").split()[0]) == math.pi / 2  # exact, not 1.570796
    assert joints["ee_fixed"].find("origin").get("xyz") == "0 0 0.14"
    assert [link.get("name") for link in robot.iter("link")] == list(FRAMES)
    stops = cfg.plant.end_stops  # docs/model.md D20, in the URDF's joint angles q1, q2, q3 - q2
    for i, name in enumerate(("joint1", "joint2", "joint3")):
        limit = joints[name].find("limit")
        got = [float(limit.get(a)) for a in ("lower", "upper", "effort")]
        assert got == [stops.lower[i], stops.upper[i], cfg.device.torque_limit[i]]
        assert float(limit.get("velocity")) > 0  # required by URDF for a revolute joint


def _rpy_axis(rpy: list[float], axis: list[float], angle: float) -> np.ndarray:
    """The rotation matrix of a URDF joint: its origin's fixed roll-pitch-yaw, then ``angle`` about its axis."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    k = np.array(axis)
    skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    turn = np.eye(3) + math.sin(angle) * skew + (1 - math.cos(angle)) * skew @ skew
    return rz @ ry @ rx @ turn


def test_urdf_kinematics_give_the_logged_end_effector(logs):
    """The URDF read as a ROS tool reads it (joint angles q1, q2, q3 - q2) poses the logged end effector to 1e-12 m."""
    frames = read_log(logs["ros2"], topics=["/joint_states", "/end_effector"])
    with AnyReader([logs["ros2"]], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        conn = [c for c in reader.connections if c.topic == "/robot_description"]
        ((_, _, raw),) = list(reader.messages(conn))
        robot = ET.fromstring(reader.deserialize(raw, conn[0].msgtype).data)
    chain = [
        (
            [float(v) for v in j.find("origin").get("xyz").split()],
            [float(v) for v in (j.find("origin").get("rpy") or "0 0 0").split()],
            [float(v) for v in (j.find("axis").get("xyz") if j.find("axis") is not None else "1 0 0").split()],
        )
        for j in robot.iter("joint")
    ]
    q = frames["/joint_states"].filter(like="position[").to_numpy()
    ee = frames["/end_effector"].filter(like="position[").to_numpy()
    worst = 0.0
    for qk, expected in zip(q, ee, strict=True):
        angles = [qk[0], qk[1], qk[2] - qk[1], 0.0]
        pos, rot = np.zeros(3), np.eye(3)
        for (xyz, rpy, axis), angle in zip(chain, angles, strict=True):
            pos = pos + rot @ np.array(xyz)
            rot = rot @ _rpy_axis(rpy, axis, angle)
        worst = max(worst, float(np.abs(pos - expected).max()))
    assert worst < 1e-12


def test_run_directory_is_a_rosbag2_bag(logs):
    """rosbags opens the run directory by its metadata.yaml (storage mcap), with every topic and message count."""
    run_dir = logs["ros2"].parent
    assert (run_dir / "metadata.yaml").is_file() and not (logs["json"].parent / "metadata.yaml").exists()
    ours = read_log(logs["ros2"])
    with AnyReader([run_dir], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        assert reader.is2
        counts = {c.topic: c.msgcount for c in reader.connections}
        types = {c.topic: c.msgtype for c in reader.connections}
        got = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages() if c.topic == "/joint_states"]
    assert {t: types[t] for t in STANDARD} == STANDARD
    assert counts["/robot_description"] == 1
    assert counts["/joint_states"] == counts["/tf"] == len(ours["/joint_states"]) == len(got)
    np.testing.assert_array_equal(
        np.array([m.position for m in got]), ours["/joint_states"][[f"position[{i}]" for i in (1, 2, 3)]]
    )


def _message(store, typename: str, leaves) -> object:
    """A message of ``typename`` with every string leaf of ``leaves``, distinct floats and a non-zero stamp."""
    from vafts_cosim.log import ros2

    floats = itertools.count(1)

    def value(path: str, kind: str) -> object:
        if kind == ros2.TIME:
            return store.types[ros2.TIME](sec=7, nanosec=9)
        if kind in ("string", "string[]"):
            return leaves.get(path, [] if kind == "string[]" else "")
        return next(floats) / 8

    return ros2.build(store, typename, value, lambda path: ros2._count(leaves, path))


@pytest.mark.parametrize(
    "signals",
    [
        None,  # the collision run's own channels (below)
        ("a.y[1]", "a.y[2]", "a.flag", "b.y"),  # a foreign graph's /signals/<component> channels
    ],
    ids=["paper", "foreign"],
)
def test_the_templates_cdr_is_rosbags_own(signals):
    """vafts_cosim.log.ros2.cdr (the message templates' serializer) writes the bytes of rosbags' serialize_cdr, for
    every channel a log has: the standard types, our generated ones, /tf, /robot_description."""
    from vafts_cosim.engines.select import make_engine
    from vafts_cosim.log import ros2
    from vafts_cosim.log.channels import bind_channels

    if signals is None:
        signals = make_engine(load_config(["scenario=collision", "outer_loop=vac"])).signals
    kinds = [ros2.standard_type(ch) or ros2.custom_type(ch) for ch in bind_channels(signals)]
    kinds.append(("tf2_msgs/msg/TFMessage", ros2.tf_leaves(len(signals)), ros2.typestore()))
    kinds.append(("std_msgs/msg/String", {"data": urdf(Robot.of(load_config([])))}, ros2.typestore()))  # the URDF
    for typename, leaves, store in kinds:
        msg = _message(store, typename, leaves)
        assert ros2.cdr(store, typename, msg) == bytes(store.serialize_cdr(msg, typename)), typename


def test_the_standard_types_are_those_of_rosbags_humble_store():
    """The log's own store of the standard types (vafts_cosim.log.ros2.STANDARD_DEFINITIONS) defines each as rosbags'
    ROS 2 Humble store does, and writes the same schema texts into the MCAP."""
    from vafts_cosim.log import ros2

    humble, ours = get_typestore(ros2.STORE), ros2.typestore()
    for name in ros2.STANDARD_DEFINITIONS:
        assert ours.fielddefs[name] == humble.fielddefs[name], name
        assert ros2.msgdef(name, ours) == ros2.msgdef(name, humble), name
    assert set(STANDARD.values()) <= set(ros2.STANDARD_DEFINITIONS)
