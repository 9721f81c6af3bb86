"""The world bus's framing and messages: round trips, and bad input named clearly."""

from __future__ import annotations

import json

import pytest

from sim.cosim.protocol import (
    PROTOCOL_VERSION,
    FrameReader,
    Hello,
    MoveLinear,
    ProtocolError,
    Sensors,
    Tick,
    Ticked,
    check_version,
    decode,
    encode,
)

LIMIT = 4096


def frame(payload: bytes) -> bytes:
    return len(payload).to_bytes(4, "big") + payload


def tick() -> Tick:
    sensors = Sensors(
        positions=[0.1 + 0.2, -1e-300, 12345.678901234567, 2.0**-1074],
        forward=[False, True, False, False],
        reverse=[True, False, False, True],
        inputs=[1, 0, 1, 1, 1, 1, 1, 1],
    )
    return Tick(step=60, dt=1.0 / 240.0, sensors=sensors)


def test_a_frame_round_trips_every_double_exactly() -> None:
    message = tick()
    (back,) = FrameReader(LIMIT).messages(encode(message, LIMIT))
    assert back == message
    assert isinstance(back, Tick)
    assert back.sensors.positions == message.sensors.positions  # bit for bit, not close
    assert back.dt == 1.0 / 240.0


def test_frames_split_anywhere_and_batched_come_out_whole_in_order() -> None:
    messages = [tick(), Ticked(step=60, orders=[(1.5, True)], outputs=[(1, 0)], busy=True)]
    stream = b"".join(encode(m, LIMIT) for m in messages) * 3
    reader = FrameReader(LIMIT)
    out = []
    for i in range(0, len(stream), 7):
        out += reader.messages(stream[i : i + 7])
    assert out == messages * 3
    assert reader.pending_bytes == 0


def test_an_incomplete_frame_waits_for_its_bytes() -> None:
    data = encode(tick(), LIMIT)
    reader = FrameReader(LIMIT)
    assert reader.messages(data[:-1]) == []
    assert reader.pending_bytes == len(data) - 1
    assert reader.messages(data[-1:]) == [tick()]


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (b"\x00\x00\x00\x00", "length 0"),
        ((LIMIT + 1).to_bytes(4, "big") + b"{", f"exceeds the limit of {LIMIT}"),
        (frame(b"{not json"), "bad frame"),
        (frame(b"[1, 2]"), "bad frame"),
        (frame(b'{"op": "teleport", "id": 1}'), "teleport"),
        (frame(b'{"op": "tick", "step": 1, "dt": 0.1}'), "sensors"),
        (frame(b'{"op": "tick", "step": -1, "dt": 0.1, "sensors": {}}'), "step"),
        (frame(b'{"op": "hello", "version": 1, "role": "printer"}'), "role"),
        (frame(b'{"op": "engage", "extra": 1}'), "extra"),
    ],
)
def test_a_bad_frame_is_a_protocol_error_naming_the_problem(data: bytes, words: str) -> None:
    with pytest.raises(ProtocolError, match=words):
        FrameReader(LIMIT).messages(data)


def test_the_frames_before_a_bad_one_are_served_first() -> None:
    reader = FrameReader(LIMIT)
    reader.feed(encode(tick(), LIMIT) + frame(b'{"op": "nope"}'))
    assert reader.take() == tick()
    with pytest.raises(ProtocolError, match="nope"):
        reader.take()


def test_a_message_over_the_limit_is_refused_by_its_sender() -> None:
    message = MoveLinear(
        id=1,
        position=(1.0, 2.0, 3.0),
        quaternion=(1, 0, 0, 0),
        config=(0,) * 4,
        speed=("v500", 500.0, 500.0),
    )
    with pytest.raises(ProtocolError, match="exceeds the frame limit of 10 bytes"):
        encode(message, 10)


def test_the_wire_form_is_json_with_an_op() -> None:
    data = encode(Hello(version=PROTOCOL_VERSION, role="gripper", inputs=8), LIMIT)
    body = json.loads(data[4:])
    assert body == {"op": "hello", "version": PROTOCOL_VERSION, "role": "gripper", "inputs": 8}
    assert decode(data[4:]) == Hello(version=PROTOCOL_VERSION, role="gripper", inputs=8)


def test_another_protocol_version_is_refused_with_both_versions_named() -> None:
    check_version(PROTOCOL_VERSION)
    with pytest.raises(ProtocolError, match=f"version {PROTOCOL_VERSION + 1} is not supported"):
        check_version(PROTOCOL_VERSION + 1)
