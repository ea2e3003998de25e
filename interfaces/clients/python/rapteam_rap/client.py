"""RapClient: one connection to a RAP's proxy. A thread of its own reads the proxy's lines: replies
go to the request that waits for them (matched by `re`), everything else to an event queue the RAP
reads with next_event(). Every wait is bounded by a timeout."""
from __future__ import annotations

import itertools
import queue
import socket
import threading
from typing import Any, Dict, List, Optional, Type

from .protocol import (MAX_LINE_BYTES, PROTOCOL, Event, Fields, Message, RoleRef, Teammate,
                       decode, encode, event_from_json)


class ProtocolError(Exception):
    """The proxy answered a request with an `error`; `reason` says why."""

    def __init__(self, reason: str, reply: Optional[Message] = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.reply = reply or {}


class Refused(ProtocolError):
    """The proxy refused the hello (wrong key, wrong RAP, connected already, protocol)."""


class ConnectionClosed(Exception):
    """The connection ended (or a reply did not come within the timeout)."""


class RapClient:
    def __init__(self, sock: socket.socket, timeout: float = 10.0) -> None:
        self.timeout = timeout
        self._sock = sock
        self._reader = sock.makefile("rb")
        self._ids = itertools.count(1)
        self._send_lock = threading.Lock()
        self._lock = threading.Lock()
        self._waiting: Dict[int, "queue.Queue[Optional[Message]]"] = {}
        self._events: "queue.Queue[Optional[Event]]" = queue.Queue()
        self._closed = threading.Event()
        self.welcome: Message = {}
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    # -- connecting --------------------------------------------------------------------------

    @classmethod
    def connect(cls: Type["RapClient"], host: str, port: int, rap: str, key: str,
                timeout: float = 10.0) -> "RapClient":
        """Connects and says hello; returns the client once welcomed (its `welcome` holds the
        roles and offers the proxy kept for it). Raises Refused, or OSError/ConnectionClosed."""
        sock = socket.create_connection((host, port), timeout=timeout)
        sock.settimeout(None)  # the reader blocks; waits are bounded by the queues' timeouts
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        client = cls(sock, timeout)
        try:
            client.welcome = client.request("hello", protocol=PROTOCOL, rap=rap, key=key)
        except ProtocolError as e:
            client.close()
            raise Refused(e.reason, e.reply) from None
        except BaseException:
            client.close()
            raise
        return client

    @property
    def resumed(self) -> bool:
        """Whether the proxy kept this RAP's session (a reconnection within the grace period)."""
        return bool(self.welcome.get("resumed", False))

    def held_roles(self) -> List[RoleRef]:
        return [RoleRef.from_json(r) for r in self.welcome.get("roles", [])]

    # -- the RapContext calls ----------------------------------------------------------------

    def answer(self, offer: int, accept: bool) -> None:
        self.request("answer", offer=offer, accept=accept)

    def observe(self, cls: str, id: str, fields: Optional[Fields] = None) -> None:
        self.request("observe", belief={"class": cls, "id": id, "fields": dict(fields or {})})

    def progress(self, role: RoleRef, fraction: float) -> None:
        self.request("progress", role=role.to_json(), fraction=fraction)

    def done(self, role: RoleRef) -> None:
        self.request("done", role=role.to_json())

    def give_up(self, role: RoleRef, reason: str = "") -> None:
        self.request("give_up", role=role.to_json(), reason=reason)

    def failed(self, reason: str = "") -> None:
        self.request("failed", reason=reason)

    def report_capability(self, capability: str, value: float) -> None:
        self.request("capability", capability=capability, value=value)

    def report_state(self, fields: Fields) -> None:
        self.request("state", fields=dict(fields))

    def teammates(self, role: RoleRef) -> List[Teammate]:
        reply = self.request("teammates", role=role.to_json())
        return [Teammate.from_json(t) for t in reply.get("teammates", [])]

    def assign(self, role: RoleRef, rap: str) -> None:
        self.request("assign", role=role.to_json(), rap=rap)

    def drop(self, role: RoleRef) -> None:
        self.request("drop", role=role.to_json())

    def hold(self, role: RoleRef) -> None:
        self.request("hold", role=role.to_json())

    def decide(self, plan: str, end: Optional[str] = None) -> None:
        """end None goes on with the plan; "achieved", "unachievable" or "irrelevant" ends it."""
        self.request("decide", plan=plan, end=end)

    def ping(self) -> None:
        self.request("ping")

    # -- messages ----------------------------------------------------------------------------

    def request(self, kind: str, **fields: Any) -> Message:
        """Sends a message and waits (at most `timeout`) for its reply; an `error` reply raises
        ProtocolError."""
        message: Message = {"type": kind, "id": next(self._ids)}
        message.update(fields)
        box: "queue.Queue[Optional[Message]]" = queue.Queue(maxsize=1)
        with self._lock:
            if self._closed.is_set():
                raise ConnectionClosed("the connection is closed")
            self._waiting[message["id"]] = box
        try:
            self.send_line(encode(message))
            try:
                reply = box.get(timeout=self.timeout)
            except queue.Empty:
                raise ConnectionClosed(f"no reply to '{kind}' within {self.timeout} s") from None
        finally:
            with self._lock:
                self._waiting.pop(message["id"], None)
        if reply is None:
            raise ConnectionClosed("the connection closed before the reply")
        if reply.get("type") == "error":
            raise ProtocolError(str(reply.get("reason", "")), reply)
        return reply

    def send_line(self, line: bytes) -> None:
        """Writes raw bytes (a line of one's own: tests send malformed ones)."""
        with self._send_lock:
            try:
                self._sock.sendall(line)
            except OSError as e:
                raise ConnectionClosed(str(e)) from None

    def next_event(self, timeout: Optional[float] = None) -> Optional[Event]:
        """The next offer, withdrawal, assignment, revocation or teammate_free, waiting at most
        `timeout` (the client's by default); None when none came or the connection closed."""
        try:
            return self._events.get(timeout=self.timeout if timeout is None else timeout)
        except queue.Empty:
            return None

    def wait_closed(self, timeout: Optional[float] = None) -> bool:
        """Whether the proxy closed the connection within `timeout`."""
        return self._closed.wait(self.timeout if timeout is None else timeout)

    @property
    def closed(self) -> bool:
        return self._closed.is_set()

    def close(self) -> None:
        try:
            self._sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self._sock.close()
        self._thread.join(timeout=self.timeout)
        if not self._thread.is_alive():
            self._reader.close()

    def __enter__(self) -> "RapClient":
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def _read(self) -> None:
        try:
            while True:
                line = self._reader.readline(MAX_LINE_BYTES + 2)
                if not line or not line.endswith(b"\n"):
                    break
                try:
                    message = decode(line)
                except ValueError:
                    break  # the proxy never sends one; stop rather than guess
                self.received(message)
        except (OSError, ValueError):
            pass
        finally:
            with self._lock:
                self._closed.set()
                for box in self._waiting.values():
                    box.put(None)
            self._events.put(None)

    def received(self, message: Message) -> None:
        """Every line the proxy sent, in order (override to watch them; call this one)."""
        if "re" in message:
            with self._lock:
                box = self._waiting.get(message["re"]) if message["re"] is not None else None
            if box is not None:
                box.put(message)
            return
        event = event_from_json(message)
        if event is not None:
            self._events.put(event)
