"""The client alone, against a scripted server on a loopback socket (no proxy): encoding, the
hello, replies matched to their requests by `re`, events, errors, a closed connection."""
from __future__ import annotations

import json
import socket
import threading
import unittest
from typing import Any, Callable, Dict, List

from rapteam_rap import (Assigned, ConnectionClosed, Offer, ProtocolError, RapClient, Refused,
                         Revoked, RoleRef, decode, encode)
from rapteam_rap.protocol import MAX_LINE_BYTES

ROLE = {"kind": "domain", "plan": "Fight Fire[location=b3]", "label": "Primary",
        "name": "FightFire", "capability": "FightFire", "priority": 0.5,
        "template": "Fight Fire", "binding": {"location": "b3"}, "level": 0}


class ScriptedServer:
    """Accepts one connection and answers each line with what `respond` returns (lines to send)."""

    def __init__(self, respond: Callable[[Dict[str, Any]], List[Dict[str, Any]]]) -> None:
        self.listener = socket.socket()
        self.listener.bind(("127.0.0.1", 0))
        self.listener.listen(1)
        self.port = self.listener.getsockname()[1]
        self.respond = respond
        self.received: List[Dict[str, Any]] = []
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self) -> None:
        self.listener.settimeout(10)
        conn, _ = self.listener.accept()
        with conn, conn.makefile("rb") as reader:
            for line in reader:
                message = json.loads(line)
                self.received.append(message)
                for out in self.respond(message):
                    if out.get("type") == "close":
                        return
                    conn.sendall(encode(out))

    def stop(self) -> None:
        self.listener.close()
        self.thread.join(timeout=10)


def welcome(m: Dict[str, Any]) -> Dict[str, Any]:
    return {"type": "welcome", "id": 1, "re": m["id"], "protocol": 1, "rap": m["rap"],
            "resumed": False, "roles": [], "offers": []}


class ClientTest(unittest.TestCase):
    def test_encode_writes_one_compact_line_and_keeps_integers_apart_from_reals(self) -> None:
        line = encode({"type": "state", "id": 3, "fields": {"water": 3, "x": 3.0}})
        self.assertTrue(line.endswith(b"\n"))
        self.assertEqual(line.count(b"\n"), 1)
        self.assertIn(b'"water":3,', line)
        self.assertIn(b'"x":3.0', line)
        self.assertEqual(decode(line)["fields"], {"water": 3, "x": 3.0})

    def test_encode_refuses_a_line_over_the_limit(self) -> None:
        with self.assertRaises(ValueError):
            encode({"type": "observe", "id": 1, "text": "x" * MAX_LINE_BYTES})

    def test_hello_then_requests_are_matched_to_their_replies_and_events_queue(self) -> None:
        def respond(m: Dict[str, Any]) -> List[Dict[str, Any]]:
            if m["type"] == "hello":
                return [welcome(m), {"type": "offer", "id": 2, "offer": 7, "role": ROLE}]
            if m["type"] == "answer":
                return [{"type": "assigned", "id": 3, "role": ROLE},
                        {"type": "ok", "id": 4, "re": m["id"]}]
            if m["type"] == "done":
                return [{"type": "error", "id": 5, "re": m["id"], "reason": "not held"}]
            return [{"type": "ok", "id": 9, "re": m["id"]}]

        server = ScriptedServer(respond)
        with RapClient.connect("127.0.0.1", server.port, "brigade-1", "k", timeout=10) as c:
            self.assertEqual(server.received[0],
                             {"type": "hello", "id": 1, "protocol": 1, "rap": "brigade-1",
                              "key": "k"})
            offer = c.next_event(timeout=10)
            assert isinstance(offer, Offer)
            self.assertEqual(offer.offer, 7)
            self.assertEqual(offer.role.ref, RoleRef("Fight Fire[location=b3]", "Primary"))
            self.assertEqual(offer.role.binding, {"location": "b3"})
            c.answer(7, True)
            self.assertIsInstance(c.next_event(timeout=10), Assigned)
            with self.assertRaises(ProtocolError) as e:
                c.done(offer.role.ref)
            self.assertEqual(e.exception.reason, "not held")
            c.observe("Fire", "b3", {"extinguished": True})
            self.assertEqual(server.received[-1]["belief"],
                             {"class": "Fire", "id": "b3", "fields": {"extinguished": True}})
            ids = [m["id"] for m in server.received]
            self.assertEqual(len(ids), len(set(ids)))
        server.stop()

    def test_a_refused_hello_raises_refused(self) -> None:
        server = ScriptedServer(lambda m: [
            {"type": "error", "id": 1, "re": m["id"], "reason": "refused: wrong key"},
            {"type": "close"}])
        with self.assertRaises(Refused) as e:
            RapClient.connect("127.0.0.1", server.port, "brigade-1", "bad", timeout=10)
        self.assertIn("wrong key", e.exception.reason)
        server.stop()

    def test_a_closed_connection_ends_waiting_requests_and_the_events(self) -> None:
        def respond(m: Dict[str, Any]) -> List[Dict[str, Any]]:
            if m["type"] == "hello":
                return [welcome(m)]
            return [{"type": "revoked", "id": 2, "role": ROLE, "reason": "plan-ended"},
                    {"type": "close"}]

        server = ScriptedServer(respond)
        c = RapClient.connect("127.0.0.1", server.port, "brigade-1", "k", timeout=10)
        with self.assertRaises(ConnectionClosed):
            c.ping()
        revoked = c.next_event(timeout=10)
        assert isinstance(revoked, Revoked)
        self.assertEqual(revoked.reason, "plan-ended")
        self.assertIsNone(c.next_event(timeout=10))
        self.assertTrue(c.wait_closed(10))
        c.close()
        server.stop()


if __name__ == "__main__":
    unittest.main()
