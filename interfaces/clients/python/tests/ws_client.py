"""A minimal WebSocket client (RFC 6455) on the standard library, for the tests of the RAP
protocol over WebSocket: what a browser does, without a browser. Text messages only, client frames
masked as the RFC requires; every read bounded by the socket's timeout."""
from __future__ import annotations

import base64
import hashlib
import json
import os
import socket
import struct
from typing import Any, Dict, Optional, Tuple

GUID = b"258EAFA5-E914-47DA-95CA-C5AB0DC85B11"


class WebSocket:
    def __init__(self, host: str, port: int, timeout: float) -> None:
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16))
        self.sock.sendall(b"GET /rap HTTP/1.1\r\nHost: " + f"{host}:{port}".encode() +
                          b"\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                          b"Sec-WebSocket-Key: " + key + b"\r\nSec-WebSocket-Version: 13\r\n\r\n")
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                raise ConnectionError("closed during the handshake")
            head += chunk
        status = head.split(b"\r\n", 1)[0]
        if b" 101 " not in status + b" ":
            raise ConnectionError(f"no upgrade: {status!r}")
        accept = base64.b64encode(hashlib.sha1(key + GUID).digest())
        if b"sec-websocket-accept: " + accept.lower() not in head.lower():
            raise ConnectionError("a wrong Sec-WebSocket-Accept")
        self.close_code: Optional[int] = None

    def send_text(self, text: str) -> None:
        self._send_frame(0x1, text.encode("utf-8"))

    def send(self, message: Dict[str, Any]) -> None:
        self.send_text(json.dumps(message))

    def _send_frame(self, opcode: int, payload: bytes) -> None:
        mask = os.urandom(4)
        n = len(payload)
        if n < 126:
            header = struct.pack("!BB", 0x80 | opcode, 0x80 | n)
        elif n < 65536:
            header = struct.pack("!BBH", 0x80 | opcode, 0x80 | 126, n)
        else:
            header = struct.pack("!BBQ", 0x80 | opcode, 0x80 | 127, n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def _exactly(self, n: int) -> bytes:
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                raise ConnectionError("closed")
            data += chunk
        return data

    def _frame(self) -> Tuple[int, bytes]:
        first, second = self._exactly(2)
        n = second & 0x7F
        if n == 126:
            n = struct.unpack("!H", self._exactly(2))[0]
        elif n == 127:
            n = struct.unpack("!Q", self._exactly(8))[0]
        if second & 0x80:
            raise ConnectionError("a server frame must not be masked")
        return first & 0x0F, self._exactly(n)

    def receive(self) -> Optional[Dict[str, Any]]:
        """The next JSON message from the server, or None once it closed (close_code then says
        how, if it sent a close frame)."""
        while True:
            try:
                opcode, payload = self._frame()
            except (ConnectionError, OSError):
                return None
            if opcode == 0x8:  # close: answer it, as the RFC asks
                self.close_code = struct.unpack("!H", payload[:2])[0] if len(payload) >= 2 else None
                try:
                    self._send_frame(0x8, payload[:2])
                except OSError:
                    pass
                return None
            if opcode == 0x9:  # ping
                self._send_frame(0xA, payload)
                continue
            if opcode == 0x1:
                parsed: Dict[str, Any] = json.loads(payload.decode("utf-8"))
                return parsed

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass
