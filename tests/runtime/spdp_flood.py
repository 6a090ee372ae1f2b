#!/usr/bin/env python3
"""Floods participants with forged RTPS participant announcements (tests).

Each announcement is one UDP datagram: an SPDP DATA(p) of a participant
that does not exist, with a GUID prefix of its own, no identity token and
locators that point at this script's own socket (127.0.0.1), so every answer
stays on this host and is read and dropped here. Fast DDS reports each as a
new participant before any handshake, which is what the answer hold of
airspace_sim and the supervisor (idl/wire/peer_log.h) must stay bounded
against: a forged participant costs the sender one datagram.

  spdp_flood.py --port 31162 --port 31160 --count 3000 --seconds 3

Prints how many datagrams it sent and how many answers it received.
"""
import argparse
import os
import select
import socket
import struct
import sys
import time


def parameter(pid: int, value: bytes) -> bytes:
    value += b"\0" * (-len(value) % 4)  # parameters are 4-byte aligned
    return struct.pack("<HH", pid, len(value)) + value


def locator_udp4(port: int) -> bytes:
    return struct.pack("<iI", 1, port) + b"\0" * 12 + bytes([127, 0, 0, 1])


def announcement(prefix: bytes, sink_port: int) -> bytes:
    name = b"flood\0"
    params = b"".join([
        parameter(0x0015, bytes([2, 3])),                                  # PID_PROTOCOL_VERSION
        parameter(0x0016, bytes([0x01, 0x0F])),                            # PID_VENDORID
        parameter(0x0050, prefix + bytes([0, 0, 1, 0xC1])),                # PID_PARTICIPANT_GUID
        parameter(0x0032, locator_udp4(sink_port)),                        # PID_METATRAFFIC_UNICAST_LOCATOR
        parameter(0x0031, locator_udp4(sink_port)),                        # PID_DEFAULT_UNICAST_LOCATOR
        parameter(0x0002, struct.pack("<iI", 2, 0)),                       # PID_PARTICIPANT_LEASE_DURATION: 2 s
        parameter(0x0058, struct.pack("<I", 0x0C3F)),                      # PID_BUILTIN_ENDPOINT_SET
        parameter(0x0062, struct.pack("<I", len(name)) + name),            # PID_ENTITY_NAME
        struct.pack("<HH", 0x0001, 0),                                     # PID_SENTINEL
    ])
    payload = bytes([0x00, 0x03, 0x00, 0x00]) + params                    # PL_CDR_LE
    body = struct.pack("<HH", 0, 16)                                       # extra flags, octets to inline QoS
    body += bytes([0x00, 0x01, 0x00, 0xC7])                                # reader: SPDP participant reader
    body += bytes([0x00, 0x01, 0x00, 0xC2])                                # writer: SPDP participant writer
    body += struct.pack("<iI", 0, 1)                                       # sequence number 1
    body += payload
    data = struct.pack("<BBH", 0x15, 0x05, len(body)) + body               # DATA, little endian, data present
    return b"RTPS" + bytes([2, 3, 0x01, 0x0F]) + prefix + data


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--port", type=int, action="append", required=True,
                    help="metatraffic unicast port on 127.0.0.1 to flood (repeatable)")
    ap.add_argument("--count", type=int, default=3000, help="forged participants (each one datagram per port)")
    ap.add_argument("--seconds", type=float, default=3.0, help="spread over this long")
    a = ap.parse_args()
    if a.count < 1 or a.seconds <= 0 or any(not 0 < p < 65536 for p in a.port):
        ap.error("--count must be >= 1, --seconds > 0 and every --port in 1..65535")
    sink = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sink.bind(("127.0.0.1", 0))
    sink_port = sink.getsockname()[1]
    # Two fixed bytes, this process's pid and a counter: unlike any real
    # participant's prefix (Fast DDS 2.9: vendor 01.0f, host id, pid, random).
    tag = os.getpid().to_bytes(4, "little")
    sent = answers = 0
    start = time.monotonic()
    for i in range(a.count):
        prefix = bytes([0x0F, 0x1D]) + tag + (i + 1).to_bytes(6, "little")
        datagram = announcement(prefix, sink_port)
        for port in a.port:
            sink.sendto(datagram, ("127.0.0.1", port))
            sent += 1
        # Paced, and the answers drained (they are not read otherwise).
        while True:
            due = start + a.seconds * (i + 1) / a.count - time.monotonic()
            ready, _, _ = select.select([sink], [], [], max(0.0, due))
            if not ready:
                break
            sink.recv(65536)
            answers += 1
    print(f"spdp_flood: {sent} forged announcements sent ({a.count} participants), {answers} answers received")
    return 0


if __name__ == "__main__":
    sys.exit(main())
