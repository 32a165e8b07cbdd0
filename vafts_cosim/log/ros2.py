"""ROS 2 messages (CDR, ``ros2msg`` schemas) for the log channels, written and read without a ROS install.

Standard types where one fits: ``sensor_msgs/msg/JointState`` on /joint_states,
``geometry_msgs/msg/WrenchStamped`` on /wrench (force; torque 0) and ``tf2_msgs/msg/TFMessage`` on /tf
(the Omni's link frames from the kinematics, :func:`omni_transforms`), ``std_msgs/msg/String`` on
/robot_description (the URDF, once). The other channels are custom messages ``vafts_msgs/msg/<Name>``
generated from their channel spec: a ``std_msgs/Header`` and one ``float64[n]`` (or ``float64``) per
field, the unit and signal in a comment; the definition travels in the file's schema record, so
Foxglove, rosbags or ``ros2 bag`` decode them with no package installed. Field names of
/signals/<component> channels are lower-cased, other characters than ``[a-z0-9_]`` become ``_``.

The messages of one channel all have the same size (fixed strings and array lengths), so their
bytes are a template serialized once (by :func:`cdr`, which writes rosbags' CDR bytes, with sentinel
values), in which a block of records is written at the float64 and time offsets by numpy. The
standard types are those of :data:`STANDARD_DEFINITIONS` (ROS 2 Humble's, as rosbags has them).
Reading inverts it: the first message is decoded by rosbags and re-serialized with sentinels to
find the offsets; a channel whose messages differ in size is decoded message by message.
"""

from __future__ import annotations

import itertools
import math
import re
import struct
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from mcap.reader import make_reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from vafts_cosim.log.channels import JOINT_NAMES, BoundChannel

#: the ROS 2 distribution whose standard types a log writes (rosbags' store of it: tests/test_log_ros2.py)
STORE = Stores.ROS2_HUMBLE
#: the standard types a log writes and their dependencies, each as ROS 2 Humble defines it (its ``ros2msg`` text as
#: rosbags' :data:`STORE` generates it; tests/test_log_ros2.py checks them against that store): a store of these
#: alone is built in a few ms, where rosbags' whole Humble store takes ~0.035 s of a run's start-up
STANDARD_DEFINITIONS = {
    "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
    "std_msgs/msg/String": "string data\n",
    "sensor_msgs/msg/JointState": (
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
    ),
    "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/msg/Wrench": "geometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n",
    "geometry_msgs/msg/WrenchStamped": "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n",
    "geometry_msgs/msg/Quaternion": "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n",
    "geometry_msgs/msg/Transform": "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
    "geometry_msgs/msg/TransformStamped": (
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n"
    ),
    "tf2_msgs/msg/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
}
TIME = "builtin_interfaces/msg/Time"
#: frames of /tf and the URDF: base (joint-1 axis) -> link1 (turret) -> link2 (upper arm) -> link3 (forearm) -> ee
FRAMES = ("base", "link1", "link2", "link3", "ee")
SEPARATOR = "=" * 80 + "\n"
#: the package of our generated message types
CUSTOM = "vafts_msgs/msg/"
#: a leaf of a message: a record column (int), a constant (float, str or list of str)
Leaf = int | float | str | list[str]


@cache
def standard_types() -> dict[str, Any]:
    """The parse trees of :data:`STANDARD_DEFINITIONS`, parsed once per process (every store registers them)."""
    types: dict[str, Any] = {}
    for name, text in STANDARD_DEFINITIONS.items():
        types |= get_types_from_msg(text, name)
    return types


def standard_store() -> Typestore:
    """A new store of the standard types of :data:`STANDARD_DEFINITIONS` (and builtin_interfaces' own)."""
    store = get_typestore(Stores.EMPTY)
    store.register(dict(standard_types()))
    return store


@cache
def typestore() -> Typestore:
    """The standard ROS 2 (Humble) types a log writes; custom types live in stores of their own
    (:func:`store_with`), any other type a log holds is read from its own definition in the file."""
    return standard_store()


@cache
def store_with(typename: str, text: str) -> Typestore:
    """The standard types plus ``typename`` as a ``ros2msg`` text defines it (with MCAP's appended dependencies).

    One store per definition: two graphs' /signals channels may define one type name differently.
    """
    store = standard_store()
    parts = text.split(SEPARATOR)
    types = get_types_from_msg(parts[0], typename)
    for part in parts[1:]:
        head, _, body = part.partition("\n")
        name = head.removeprefix("MSG: ").strip()
        full = name if "/msg/" in name else name.replace("/", "/msg/", 1)
        if full not in store.fielddefs:
            types |= get_types_from_msg(body, full)
    store.register({k: v for k, v in types.items() if k not in store.fielddefs or k == typename})
    return store


def msgdef(typename: str, store: Typestore | None = None) -> str:
    """The ``ros2msg`` schema text of ``typename`` with its dependencies (MCAP's concatenated form)."""
    return (store or typestore()).generate_msgdef(typename, ros_version=2)[0]


def field_name(name: str) -> str:
    """A ROS 2 field name for a signal name: lower case, ``[a-z0-9_]``, starting with a letter."""
    out = re.sub(r"[^a-z0-9_]", "_", name.lower()).strip("_")
    return out if out[:1].isalpha() else f"f_{out}"


def _vectors(columns: Mapping[str, list[int] | int]) -> dict[str, list[int] | int]:
    """Scalar fields ``name[1] .. name[n]`` (a /signals channel's) as one vector ``name``, read back alike."""
    out: dict[str, list[int] | int] = {}
    for key, cols in columns.items():
        m = re.fullmatch(r"(.+)\[(\d+)\]", key)
        if m and isinstance(cols, int):
            base, i, group = m.group(1), int(m.group(2)), out.get(m.group(1))
            if group is None and i == 1:
                out[base] = [cols]
                continue
            if isinstance(group, list) and i == len(group) + 1:
                group.append(cols)
                continue
        out[key] = cols
    return out


def custom_type(channel: BoundChannel) -> tuple[str, dict[str, Leaf], Typestore]:
    """The generated ``vafts_msgs/msg/<Name>`` of a channel, its leaves and the store that defines it."""
    name = CUSTOM + re.sub(r"[^A-Za-z0-9]", "", channel.schema_name.removeprefix("vafts."))
    lines = [f"# {channel.schema['description']}", "std_msgs/Header header"]
    leaves: dict[str, Leaf] = {"header.frame_id": ""}
    for key, cols in _vectors(channel.columns).items():
        field = field_name(key)
        meaning = channel.schema["properties"].get(key, channel.schema["properties"].get(f"{key}[1]", {}))
        meaning = meaning.get("description", key)
        if isinstance(cols, list):
            lines.append(f"float64[{len(cols)}] {field}  # {meaning}")
            leaves |= {f"{field}[{i + 1}]": c for i, c in enumerate(cols)}
        else:
            lines.append(f"float64 {field}  # {meaning}")
            leaves[field] = cols
    return name, leaves, store_with(name, "\n".join(lines) + "\n")


def standard_type(channel: BoundChannel) -> tuple[str, dict[str, Leaf], Typestore] | None:
    """The standard ROS 2 type and leaves of /joint_states and /wrench, None for the other channels."""
    cols = channel.columns
    if channel.topic == "/joint_states":
        leaves: dict[str, Leaf] = {"header.frame_id": "", "name": list(JOINT_NAMES)[: len(cols["position"])]}
        for key in ("position", "velocity", "effort"):
            leaves |= {f"{key}[{i + 1}]": c for i, c in enumerate(cols[key])}  # type: ignore[arg-type]
        return "sensor_msgs/msg/JointState", leaves, typestore()
    if channel.topic == "/wrench" and isinstance(cols["force"], list) and len(cols["force"]) == 3:
        leaves = {"header.frame_id": FRAMES[0]}  # the force is in base axes
        for axis, c in zip("xyz", cols["force"], strict=True):
            leaves |= {f"wrench.force.{axis}": c, f"wrench.torque.{axis}": 0.0}
        return "geometry_msgs/msg/WrenchStamped", leaves, typestore()
    return None


def _count(leaves: Mapping[str, Leaf], path: str) -> int:
    """Number of elements of the sequence ``path`` among the leaf paths (``path[i]...``)."""
    found = {int(m.group(1)) for k in leaves if (m := re.match(re.escape(path) + r"\[(\d+)\]", k))}
    return max(found, default=0)


def build(
    store: Typestore, typename: str, value: Callable[[str, str], Any], count: Callable[[str], int], prefix: str = ""
) -> Any:
    """A message of ``typename`` whose leaves are ``value(path, type)``; sequence lengths from ``count(path)``."""
    fields: dict[str, Any] = {}
    for name, (node, detail) in store.fielddefs[typename][1]:
        path = prefix + name
        if node == 2:  # a nested message
            fields[name] = value(path, TIME) if detail == TIME else build(store, detail, value, count, path + ".")
        elif node == 1:  # a primitive
            fields[name] = value(path, detail[0])
        else:  # a fixed array (3) or sequence (4)
            (sub, sub_detail), size = detail
            n = size if node == 3 and size else count(path)
            if sub == 2:
                fields[name] = [build(store, sub_detail, value, count, f"{path}[{i}].") for i in range(1, n + 1)]
            elif sub_detail[0] == "string":
                fields[name] = value(path, "string[]")
            else:
                fields[name] = np.array([value(f"{path}[{i}]", sub_detail[0]) for i in range(1, n + 1)], float)
    return store.types[typename](**fields)


#: the struct codes of the primitive types of a template, in CDR each aligned to its size
CDR_PRIMITIVES = {
    "bool": "?",
    "byte": "B",
    "char": "B",
    "int8": "b",
    "uint8": "B",
    "int16": "h",
    "uint16": "H",
    "int32": "i",
    "uint32": "I",
    "int64": "q",
    "uint64": "Q",
    "float32": "f",
    "float64": "d",
}


def cdr(store: Typestore, typename: str, msg: Any) -> bytes:
    """``msg`` in little-endian CDR, the bytes of rosbags' ``serialize_cdr`` (tests/test_log_ros2.py checks them)
    without the serializer that rosbags generates and compiles per type and store on first use."""
    out = bytearray(b"\x00\x01\x00\x00")  # the encapsulation header: CDR, little endian
    _cdr_fields(store, typename, msg, out)
    return bytes(out)


def _cdr_fields(store: Typestore, typename: str, msg: Any, out: bytearray) -> None:
    for name, (node, detail) in store.fielddefs[typename][1]:
        _cdr_value(store, node, detail, getattr(msg, name), out)


def _cdr_value(store: Typestore, node: int, detail: Any, value: Any, out: bytearray) -> None:
    """One field: a nested message (2), a primitive or string (1), a fixed array (3) or a sequence (4)."""
    if node == 2:
        _cdr_fields(store, detail, value, out)
    elif node == 1 and detail[0] == "string":
        data = value.encode()
        out += bytes(-(len(out) - 4) % 4) + struct.pack("<I", len(data) + 1) + data + b"\x00"
    elif node == 1:
        code = CDR_PRIMITIVES[detail[0]]
        out += bytes(-(len(out) - 4) % struct.calcsize(code)) + struct.pack("<" + code, value)
    else:
        (sub, sub_detail), _ = detail
        if node == 4:
            out += bytes(-(len(out) - 4) % 4) + struct.pack("<I", len(value))
        for item in value:
            _cdr_value(store, sub, sub_detail, item, out)


def _sentinel(j: int) -> float:
    """A float64 whose 8 bytes are unlikely anywhere else in a message (distinct for each j)."""
    return struct.unpack("<d", struct.pack("<HHI", 0x5A5A, j, 0x7E3A_C4B1))[0]


@dataclass(frozen=True)
class Template:
    """The bytes of one message and where its float64 leaves and time stamps are."""

    data: bytes
    #: leaf path -> byte offset of its float64
    floats: dict[str, int]
    #: byte offsets of each builtin_interfaces/Time (int32 sec, uint32 nanosec)
    stamps: tuple[int, ...]


def template(
    store: Typestore, typename: str, strings: Callable[[str, str], Any], count: Callable[[str], int]
) -> Template:
    """Serialize a message whose float leaves and stamps are sentinels, and find them in the bytes."""
    floats: dict[str, float] = {}
    stamps: list[int] = []

    def value(path: str, kind: str) -> Any:
        if kind == TIME:
            stamps.append(0x3C5A_0000 + len(stamps))
            return store.types[TIME](sec=stamps[-1], nanosec=0x2E5A_0000 + len(stamps))
        if kind in ("string", "string[]"):
            return strings(path, kind)
        floats[path] = _sentinel(len(floats))
        return floats[path]

    data = cdr(store, typename, build(store, typename, value, count))

    def where(pattern: bytes, what: str) -> int:
        at = data.find(pattern)
        if at < 0 or data.find(pattern, at + 1) >= 0:
            raise RuntimeError(f"{typename}: cannot locate {what} in its serialized form")
        return at

    offsets = {p: where(struct.pack("<d", v), p) for p, v in floats.items()}
    times = tuple(where(struct.pack("<iI", s, 0x2E5A_0001 + i), "a stamp") for i, s in enumerate(stamps))
    return Template(data, offsets, times)


class Encoder:
    """Serializes a block of records of one channel as ROS 2 messages of one fixed-size template."""

    def __init__(self, typename: str, leaves: Mapping[str, Leaf], store: Typestore | None = None) -> None:
        self.typename = typename
        store = store or typestore()
        self.schema = msgdef(typename, store)

        def strings(path: str, kind: str) -> Any:
            return leaves.get(path, [] if kind == "string[]" else "")

        self.template = template(store, typename, strings, lambda path: _count(leaves, path))
        self.columns = [(off, leaves[p]) for p, off in self.template.floats.items()]

    def encode(self, ns: np.ndarray, rows: np.ndarray) -> list[bytes]:
        """The messages of records ``rows`` (columns as the leaves name them) at times ``ns`` [ns]."""
        return [row.tobytes() for row in self.encode_array(ns, rows)]

    def encode_array(self, ns: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """The messages of :meth:`encode` as the rows of one ``(n, size)`` byte array (vafts_cosim.log.bulk)."""
        n = len(ns)
        buf = np.tile(np.frombuffer(self.template.data, np.uint8), (n, 1))
        for off, src in self.columns:
            col = rows[:, src] if isinstance(src, int) else np.full(n, float(src))
            buf[:, off : off + 8] = np.ascontiguousarray(col, "<f8").view(np.uint8).reshape(n, 8)
        sec, nsec = np.divmod(ns.astype(np.int64), 1_000_000_000)
        for off in self.template.stamps:
            buf[:, off : off + 4] = sec.astype("<i4").view(np.uint8).reshape(n, 4)
            buf[:, off + 4 : off + 8] = nsec.astype("<u4").view(np.uint8).reshape(n, 4)
        return buf


#: the base axis each joint of FRAMES' chain turns about (0 x, 1 y), in the order of omni_transforms
TF_AXES = (1, 0, 0, 0)


def omni_transforms(q: np.ndarray, lengths: Sequence[float]) -> list[tuple[np.ndarray, np.ndarray]]:
    """(translation, rotation) of each frame of FRAMES in its parent, for joint positions ``q`` (n x 3).

    The kinematics phi(q) of docs/model.md (Jarillo-Silva et al. 2009, as vafts_cosim.models.omni):
    y is up; joint 1 turns the turret about -y by q1, joint 2 lifts the upper arm (l1) about -x by q2,
    q3 is the forearm's (l2) angle from the vertical, so the forearm turns by pi/2 - q3 + q2 relative
    to the upper arm. Composing the four gives the logged end-effector position exactly.
    """
    cols = tf_columns(q, lengths)
    return [(cols[:, 7 * i : 7 * i + 3], cols[:, 7 * i + 3 : 7 * i + 7]) for i in range(len(TF_AXES))]


def tf_columns(q: np.ndarray, lengths: Sequence[float]) -> np.ndarray:
    """The /tf values of ``tf_leaves`` (n x 28): per frame translation xyz then rotation xyzw (omni_transforms)."""
    n = len(q)
    angle = np.column_stack([-q[:, 0], -q[:, 1], math.pi / 2 - q[:, 2] + q[:, 1], np.zeros(n)])
    out = np.zeros((n, len(TF_AXES), 7))
    out[:, :, 2] = (0.0, 0.0, float(lengths[0]), float(lengths[1]))  # along z of the parent: l1, l2
    out[:, np.arange(len(TF_AXES)), 3 + np.asarray(TF_AXES)] = np.sin(angle / 2)
    out[:, :, 6] = np.cos(angle / 2)
    return out.reshape(n, 7 * len(TF_AXES))


def tf_leaves(first: int) -> dict[str, Leaf]:
    """Leaves of the /tf TFMessage whose translations and rotations are columns ``first``, ``first + 1``, ..."""
    leaves: dict[str, Leaf] = {}
    col = first
    for i, (parent, child) in enumerate(itertools.pairwise(FRAMES), start=1):
        base = f"transforms[{i}]."
        leaves |= {base + "header.frame_id": parent, base + "child_frame_id": child}
        for part, axes in (("translation", "xyz"), ("rotation", "xyzw")):
            for a in axes:
                leaves[f"{base}transform.{part}.{a}"] = col
                col += 1
    return leaves


#: [rad/s] the joint speed a URDF revolute joint must declare: no value is published for the Omni (docs/master.md),
#: this bound is not enforced by any run; the 10 rad/s are well above the speeds of every scenario
URDF_VELOCITY = 10.0


@dataclass(frozen=True)
class Robot:
    """What the URDF says of the Omni: link lengths l1, l2, the joint ranges in URDF joint angles (q1, q2, q3 - q2;
    the end stops of docs/model.md D20) and the peak joint torques (the device's saturation)."""

    lengths: tuple[float, float]
    lower: tuple[float, float, float]
    upper: tuple[float, float, float]
    effort: tuple[float, float, float]

    @classmethod
    def of(cls, cfg: Any) -> Robot:
        """From a run config: ``plant.link_lengths``, ``plant.end_stops.lower/upper``, ``device.torque_limit``."""
        stops = cfg.plant.end_stops

        def floats(values: Sequence[float]) -> tuple[float, ...]:
            return tuple(float(v) for v in values)

        return cls(
            floats(cfg.plant.link_lengths), floats(stops.lower), floats(stops.upper), floats(cfg.device.torque_limit)
        )  # type: ignore[arg-type]


def urdf(robot: Robot) -> str:
    """A URDF of the Omni's first three joints with the frames of /tf, exact to the double (pi/2 as ``repr``).

    URDF joints carry one angle each: ``joint3`` here is the forearm relative to the upper arm,
    q3 - q2 (the logged q3 is absolute, from the vertical), so tools that pose the model from
    /joint_states alone (robot_state_publisher) bend the forearm wrongly; /tf has the right frames.
    The joint limits are the end-stop ranges, which are in these same coordinates (q1, q2, q3 - q2).
    """
    l1, l2 = robot.lengths

    def link(name: str, length: float, colour: str) -> str:
        if not length:
            return f'  <link name="{name}"/>'
        return (
            f'  <link name="{name}"><visual><origin xyz="0 0 {length / 2!r}"/>'
            f'<geometry><cylinder radius="0.008" length="{length!r}"/></geometry>'
            f'<material name="{colour}"><color rgba="{colour}"/></material></visual></link>'
        )

    joints = (
        ("joint1", "base", "link1", "0 0 0", "0 0 0", "0 -1 0"),
        ("joint2", "link1", "link2", "0 0 0", "0 0 0", "-1 0 0"),
        ("joint3", "link2", "link3", f"0 0 {l1!r}", f"{math.pi / 2!r} 0 0", "-1 0 0"),
    )
    body = [
        '<?xml version="1.0"?>',
        '<robot name="phantom_omni">',
        link("base", 0.0, ""),
        link("link1", 0.0, ""),
        link("link2", l1, "0.2 0.4 0.8 1"),
        link("link3", l2, "0.8 0.4 0.2 1"),
        link("ee", 0.0, ""),
    ]
    for i, (name, parent, child, xyz, rpy, axis) in enumerate(joints):
        body.append(
            f'  <joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>'
            f'<limit lower="{robot.lower[i]!r}" upper="{robot.upper[i]!r}" effort="{robot.effort[i]!r}"'
            f' velocity="{URDF_VELOCITY!r}"/></joint>'
        )
    body.append(
        '  <joint name="ee_fixed" type="fixed"><parent link="link3"/><child link="ee"/>'
        f'<origin xyz="0 0 {l2!r}"/></joint>'
    )
    return "\n".join([*body, "</robot>", ""])


#: the rosbag2 metadata version written: that of ROS 2 Humble (later distributions read it too)
BAG_VERSION = 5


def bag_metadata(mcap: Path) -> dict[str, Any]:
    """rosbag2's ``metadata.yaml`` content (storage ``mcap``) of a finished ROS 2 log, from its summary section,
    so that ``ros2 bag info`` and rosbags' ``AnyReader`` open the run directory as a bag."""
    with open(mcap, "rb") as f:
        summary = make_reader(f).get_summary()
    if summary is None or summary.statistics is None:
        raise ValueError(f"{mcap.name} has no summary section (not finished)")
    stats = summary.statistics
    counts = stats.channel_message_counts
    start, end = (stats.message_start_time, stats.message_end_time) if stats.message_count else (0, 0)
    span = {"starting_time": {"nanoseconds_since_epoch": start}, "duration": {"nanoseconds": end - start}}
    topics = [
        {
            "topic_metadata": {
                "name": ch.topic,
                "type": summary.schemas[ch.schema_id].name,
                "serialization_format": ch.message_encoding,
                "offered_qos_profiles": "",
            },
            "message_count": counts.get(ch.id, 0),
        }
        for ch in sorted(summary.channels.values(), key=lambda ch: ch.id)
    ]
    return {
        "rosbag2_bagfile_information": {
            "version": BAG_VERSION,
            "storage_identifier": "mcap",
            "relative_file_paths": [mcap.name],
            **span,
            "message_count": stats.message_count,
            "topics_with_message_count": topics,
            "compression_format": "",
            "compression_mode": "",
            "files": [{"path": mcap.name, **span, "message_count": stats.message_count}],
        }
    }


def write_bag_metadata(mcap: Path) -> Path:
    """``metadata.yaml`` beside ``mcap`` (:func:`bag_metadata`); its path."""
    path = mcap.with_name("metadata.yaml")
    path.write_text(yaml.safe_dump(bag_metadata(mcap), sort_keys=False))
    return path


def _flatten(msg: Any, prefix: str = "") -> dict[str, float]:
    """Numeric leaves of a decoded message: ``a.b`` for nested fields, ``a[1]`` for elements; stamps dropped."""
    out: dict[str, float] = {}
    for name in msg.__dataclass_fields__:
        if name == "__msgtype__":
            continue
        value, path = getattr(msg, name), prefix + name
        if hasattr(value, "__msgtype__"):
            if value.__msgtype__ != TIME:
                out |= _flatten(value, path + ".")
        elif isinstance(value, np.ndarray | list):
            for i, v in enumerate(value, start=1):
                if hasattr(v, "__msgtype__"):
                    out |= _flatten(v, f"{path}[{i}].")
                elif isinstance(v, int | float | np.floating | np.integer) and not isinstance(v, bool):
                    out[f"{path}[{i}]"] = float(v)
        elif isinstance(value, int | float) and not isinstance(value, bool):
            out[path] = float(value)
    return out


#: column names of the JSON-encoded logs for the fields of standard types (the analysis reads those)
RENAMES = {
    "geometry_msgs/msg/WrenchStamped": {
        **{f"wrench.force.{a}": f"force[{i}]" for i, a in enumerate("xyz", 1)},
        **{f"wrench.torque.{a}": f"torque[{i}]" for i, a in enumerate("xyz", 1)},
    },
}


def decode(typename: str, schema: str, messages: Sequence[bytes]) -> tuple[list[str], np.ndarray]:
    """Column names and values (one row per message) of a channel's CDR messages."""
    standard = not typename.startswith(CUSTOM) and typename in typestore().fielddefs
    store = typestore() if standard else store_with(typename, schema)
    first = store.deserialize_cdr(messages[0], typename) if messages else None
    names = list(_flatten(first)) if first is not None else []
    if not names:
        return [], np.zeros((len(messages), 0))
    renames = RENAMES.get(typename, {})
    columns = [renames.get(n, n) for n in names]
    size = len(messages[0])
    if all(len(m) == size for m in messages):
        tmpl = template(
            store, typename, lambda path, kind: _path_value(first, path), lambda path: len(_path_value(first, path))
        )
        if len(tmpl.data) == size and set(tmpl.floats) == set(names):
            raw = np.frombuffer(b"".join(messages), np.uint8).reshape(len(messages), size)
            at = [tmpl.floats[n] for n in names]
            return columns, np.column_stack([raw[:, o : o + 8].copy().view("<f8")[:, 0] for o in at])
    rows = [list(_flatten(store.deserialize_cdr(m, typename)).values()) for m in messages]
    return columns, np.asarray(rows, float)


def _path_value(msg: Any, path: str) -> Any:
    """The value at a leaf path (``a.b[2].c``) of a decoded message."""
    node = msg
    for part in path.split("."):
        name, _, index = part.partition("[")
        node = getattr(node, name)
        if index:
            node = node[int(index.rstrip("]")) - 1]
    return node
