"""The client against a real proxy (`rapteam proxy`, named by RAPTEAM_CLI) on loopback: a brigade
through offer, accept, progress and done; refusals; a malformed line; reconnecting within and
after the grace period; and interfaces/rap-protocol.md's example exchange replayed verbatim."""
from __future__ import annotations

import json
import os
import socket
import statistics
import subprocess
import sys
import time
import unittest
from typing import Any, Dict, List

from rapteam_rap import (Assigned, ConnectionClosed, Offer, ProtocolError, RapClient, Refused,
                         RoleRef)

from .proxy_fixture import (DEADLINE, PLAN, RAPTEAM, ROLE, SOURCE, Proxy, holds, local_rap,
                            plan_state, remote_rap, temp_folder, write_key)
from .ws_client import WebSocket

KEY = "k3y-for-tests-only-9d1f"
FIRE = {"location": "b3", "extinguished": False}
OUT = {"location": "b3", "extinguished": True}
ROLE_REF = RoleRef(PLAN, "Primary")


def next_of(client: RapClient, kind: type) -> Any:
    """The next event of `kind`, skipping none: anything else first is a failure."""
    event = client.next_event(timeout=DEADLINE)
    if not isinstance(event, kind):
        raise AssertionError(f"expected {kind.__name__}, got {event!r}")
    return event


def nth(n: int, text: str) -> Any:
    """A log predicate that holds at the n-th line that says `text`."""
    seen = [0]

    def predicate(entry: Dict[str, Any]) -> bool:
        if text in entry.get("message", ""):
            seen[0] += 1
        return seen[0] == n

    return predicate


class Recording(RapClient):
    """Keeps every line the proxy sent."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.all: List[Dict[str, Any]] = []
        super().__init__(*args, **kwargs)

    def received(self, message: Dict[str, Any]) -> None:
        self.all.append(message)
        super().received(message)


@unittest.skipUnless(RAPTEAM, "RAPTEAM_CLI names no rapteam program")
class AgainstAProxy(unittest.TestCase):
    def setUp(self) -> None:
        self.tmp = temp_folder()
        self.folder = self.tmp.name
        self.proxies: List[Proxy] = []
        self.clients: List[RapClient] = []

    def tearDown(self) -> None:
        for c in self.clients:
            c.close()
        for p in self.proxies:
            p.stop()
        self.tmp.cleanup()

    def start(self, raps: List[str], rap_xml: str) -> Proxy:
        p = Proxy(self.folder, raps, rap_xml)
        self.proxies.append(p)
        return p

    def connect(self, port: int, rap: str = "brigade-1", key: str = KEY,
                cls: type = RapClient) -> Any:
        c = cls.connect("127.0.0.1", port, rap, key, timeout=DEADLINE)
        self.clients.append(c)
        return c

    def one_brigade(self, grace: float = 30.0) -> Proxy:
        key_file = write_key(self.folder, "brigade-1.key", KEY)
        return self.start(["brigade-1"], remote_rap("brigade-1", 0.9, key_file, grace))

    def take_the_role(self, brigade: RapClient) -> None:
        brigade.observe("Fire", "b3", FIRE)
        offer = next_of(brigade, Offer)
        self.assertEqual(offer.role.ref, ROLE_REF)
        self.assertEqual(offer.role.kind, "domain")
        self.assertEqual(offer.role.capability, "FightFire")
        brigade.answer(offer.offer, True)
        assigned = next_of(brigade, Assigned)
        self.assertEqual(assigned.role.ref, ROLE_REF)

    def test_a_brigade_goes_through_offer_accept_progress_and_done(self) -> None:
        proxy = self.one_brigade()
        brigade = self.connect(proxy.port("brigade-1"))
        self.assertFalse(brigade.resumed)
        self.take_the_role(brigade)
        self.assertIsNotNone(proxy.wait_status(lambda s: holds(s, "brigade-1")))
        brigade.progress(ROLE_REF, 0.5)
        brigade.done(ROLE_REF)
        with self.assertRaises(ProtocolError) as no_more:
            brigade.progress(ROLE_REF, 0.9)  # done: the role is not its any more
        self.assertIn("does not hold the role", no_more.exception.reason)
        brigade.observe("Fire", "b3", OUT)
        self.assertIsNotNone(proxy.wait_status(
            lambda s: plan_state(s, "brigade-1") == "achieved" and not holds(s, "brigade-1")))
        self.assertEqual(proxy.stop(), 0)

    def test_a_rap_with_a_wrong_key_is_refused_and_logged_without_the_key(self) -> None:
        proxy = self.one_brigade()
        port = proxy.port("brigade-1")
        wrong = "not-the-key-at-all"
        with self.assertRaises(Refused) as refused:
            self.connect(port, key=wrong)
        self.assertIn("wrong key", refused.exception.reason)
        entry = proxy.wait_log(lambda e: "refused" in e.get("message", ""))
        self.assertIsNotNone(entry)
        with self.assertRaises(Refused):
            self.connect(port, rap="brigade-2")
        # The right key still gets in, and no key was ever logged.
        self.connect(port).ping()
        proxy.stop()
        log = "".join(proxy.log)
        self.assertNotIn(wrong, log)
        self.assertNotIn(KEY, log)

    def test_a_second_connection_for_one_rap_is_refused_and_the_first_goes_on(self) -> None:
        proxy = self.one_brigade()
        port = proxy.port("brigade-1")
        first = self.connect(port)
        with self.assertRaises(Refused) as refused:
            self.connect(port)
        self.assertIn("connected already", refused.exception.reason)
        first.ping()

    def test_a_malformed_line_is_answered_by_a_disconnect_and_nothing_else(self) -> None:
        proxy = self.one_brigade()
        port = proxy.port("brigade-1")
        too_deep = b'{"type":"ping","id":2,"x":' + b"[" * 8 + b"1" + b"]" * 8 + b"}\n"
        too_long = b'{"type":"ping","id":2,"x":"' + b"s" * 4097 + b'"}\n'
        too_many = b'{"type":"ping","id":2,"x":[' + b",".join([b"1"] * 4097) + b"]}\n"
        for n, bad in enumerate([b"{\"type\":\"ping\",\"id\":2\n", b"[1,2]\n", b"\xff\xfe\n",
                                 b"x" * 70000 + b"\n", too_deep, too_long, too_many,
                                 b'{"id":1,"id":2,"type":"ping"}\n']):
            client = self.connect(port, cls=Recording)
            before = len(client.all)
            client.send_line(bad)
            self.assertTrue(client.wait_closed(DEADLINE), f"still connected after {bad[:20]!r}")
            self.assertEqual(client.all[before:], [], f"the proxy answered {bad[:20]!r}")
            client.close()
            # The RAP may connect again at once: the closed connection is not its any more.
            self.assertIsNotNone(proxy.wait_log(nth(n + 1, "disconnected")), "".join(proxy.log))
        self.connect(port).ping()

    def test_a_mistake_that_is_json_is_an_error_reply_and_the_connection_stays(self) -> None:
        proxy = self.one_brigade()
        brigade = self.connect(proxy.port("brigade-1"))
        for kind, fields, reason in [
                ("dance", {}, "unknown message type 'dance'"),
                ("don", {}, "did you mean 'done'?"),
                ("answer", {"offer": 99, "accept": True}, "no offer 99 is open"),
                ("answer", {"offer": "one", "accept": True}, "'offer' must be"),
                ("progress", {"role": {"plan": "X", "label": "Y"}, "fraction": 0.1},
                 "does not hold"),
                ("assign", {"role": {"plan": "X", "label": "Y"}, "rap": "brigade-2"},
                 "no allocation role"),
                ("hello", {"protocol": 1, "rap": "brigade-1", "key": KEY}, "said hello")]:
            with self.assertRaises(ProtocolError) as error:
                brigade.request(kind, **fields)
            self.assertIn(reason, error.exception.reason)
        brigade.ping()

    def test_a_rap_that_reconnects_within_the_grace_period_keeps_its_role(self) -> None:
        proxy = self.one_brigade(grace=30.0)
        port = proxy.port("brigade-1")
        brigade = self.connect(port)
        self.take_the_role(brigade)
        brigade.close()
        self.assertIsNotNone(proxy.wait_log(lambda e: "disconnected" in e.get("message", "")))
        again = self.connect(port)
        self.assertTrue(again.resumed)
        self.assertEqual(again.held_roles(), [ROLE_REF])
        again.progress(ROLE_REF, 0.7)
        self.assertIsNotNone(proxy.wait_status(lambda s: holds(s, "brigade-1")))
        again.done(ROLE_REF)

    def test_a_rap_that_does_not_come_back_within_the_grace_period_is_replaced(self) -> None:
        key_file = write_key(self.folder, "brigade-1.key", KEY)
        proxy = self.start(["brigade-1", "brigade-2"],
                           remote_rap("brigade-1", 0.9, key_file, grace=1.0) +
                           local_rap("brigade-2", 0.5))
        port = proxy.port("brigade-1")
        brigade = self.connect(port)
        self.take_the_role(brigade)
        self.assertIsNotNone(proxy.wait_status(lambda s: holds(s, "brigade-1")))
        brigade.close()
        self.assertIsNotNone(proxy.wait_status(
            lambda s: holds(s, "brigade-2") and not holds(s, "brigade-1")))
        self.assertIsNotNone(proxy.wait_log(
            lambda e: "not connected after the grace period" in e.get("message", "")))
        late = self.connect(port)
        self.assertFalse(late.resumed)
        self.assertEqual(late.held_roles(), [])

    def test_a_brigade_over_websocket_goes_through_offer_accept_progress_and_done(self) -> None:
        key_file = write_key(self.folder, "brigade-1.key", KEY)
        proxy = self.start(["brigade-1"],
                           remote_rap("brigade-1", 0.9, key_file, websocket=True))
        ws = WebSocket("127.0.0.1", proxy.ws_port("brigade-1"), DEADLINE)
        self.addCleanup(ws.close)
        received: List[Dict[str, Any]] = []

        def until(kind: str) -> Dict[str, Any]:
            while True:
                m = ws.receive()
                self.assertIsNotNone(m, f"closed before a {kind}: {received}")
                assert m is not None
                received.append(m)
                if m["type"] == kind:
                    return m
                self.assertNotEqual(m["type"], "error", m)

        def request(message: Dict[str, Any]) -> Dict[str, Any]:
            ws.send(message)
            reply = until("ok")
            self.assertEqual(reply["re"], message["id"])
            return reply

        wrong = WebSocket("127.0.0.1", proxy.ws_port("brigade-1"), DEADLINE)
        wrong.send({"type": "hello", "id": 1, "protocol": 1, "rap": "brigade-1", "key": "nope"})
        refused = wrong.receive()
        self.assertIsNotNone(refused)
        assert refused is not None
        self.assertIn("wrong key", refused["reason"])
        self.assertIsNone(wrong.receive())  # then closed
        wrong.close()

        ws.send({"type": "hello", "id": 1, "protocol": 1, "rap": "brigade-1", "key": KEY})
        self.assertFalse(until("welcome")["resumed"])
        request({"type": "observe", "id": 2,
                 "belief": {"class": "Fire", "id": "b3", "fields": FIRE}})
        offer = until("offer")
        self.assertEqual(offer["role"]["label"], "Primary")
        request({"type": "answer", "id": 3, "offer": offer["offer"], "accept": True})
        until("assigned")
        self.assertIsNotNone(proxy.wait_status(lambda s: holds(s, "brigade-1")))
        ref = {"plan": PLAN, "label": "Primary"}
        request({"type": "progress", "id": 4, "role": ref, "fraction": 0.5})
        request({"type": "done", "id": 5, "role": ref})
        request({"type": "observe", "id": 6,
                 "belief": {"class": "Fire", "id": "b3", "fields": OUT}})
        self.assertIsNotNone(proxy.wait_status(
            lambda s: plan_state(s, "brigade-1") == "achieved" and not holds(s, "brigade-1")))
        # A malformed message: closed with 1008 and nothing else.
        ws.send_text('{"type":"ping","id":7')
        self.assertIsNone(ws.receive())
        self.assertEqual(ws.close_code, 1008)
        self.assertEqual(proxy.stop(), 0)

    def test_round_trip_of_an_offer_and_its_answer(self) -> None:
        """Not a check: prints the figures of the closing note (observe to offer, answer to its
        reply, ping) so that they are measured the same way each time."""
        proxy = self.one_brigade()
        brigade = self.connect(proxy.port("brigade-1"))
        start = time.perf_counter()
        brigade.observe("Fire", "b3", FIRE)
        offer = next_of(brigade, Offer)
        offered = time.perf_counter()
        brigade.answer(offer.offer, True)
        answered = time.perf_counter()
        next_of(brigade, Assigned)
        assigned = time.perf_counter()
        pings = []
        for _ in range(200):
            t = time.perf_counter()
            brigade.ping()
            pings.append(time.perf_counter() - t)
        print(json.dumps({
            "observe_to_offer_ms": round((offered - start) * 1e3, 3),
            "answer_to_reply_ms": round((answered - offered) * 1e3, 3),
            "offer_and_answer_round_trip_ms": round((assigned - start) * 1e3, 3),
            "ping_median_ms": round(statistics.median(pings) * 1e3, 3),
        }), file=sys.stderr)


CPP_BRIGADE = os.environ.get("RAP_CPP_BRIGADE", "")


@unittest.skipUnless(RAPTEAM and CPP_BRIGADE, "RAPTEAM_CLI or RAP_CPP_BRIGADE not set")
class TheCppClientExample(unittest.TestCase):
    def test_the_cpp_brigade_fights_the_fire_to_the_end(self) -> None:
        with temp_folder() as folder:
            key_file = write_key(folder, "brigade-1.key", KEY)
            # The fire is sensed by the proxy at 0.2 s: its offer reaches the brigade as an
            # event, or in its welcome if it connects later; the brigade takes it either way.
            proxy = Proxy(folder, ["brigade-1"], remote_rap("brigade-1", 0.9, key_file),
                          ["--sense", "0.2:brigade-1:Fire:b3:location=b3,extinguished=false"])
            brigade = None
            try:
                brigade = subprocess.Popen(
                    [CPP_BRIGADE, "127.0.0.1", str(proxy.port("brigade-1")), "brigade-1",
                     key_file], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                self.assertIsNotNone(proxy.wait_status(
                    lambda s: plan_state(s, "brigade-1") == "achieved"), "".join(proxy.log))
            finally:
                if brigade is not None:
                    brigade.kill()
                    brigade.communicate(timeout=DEADLINE)
                proxy.stop()


@unittest.skipUnless(RAPTEAM, "RAPTEAM_CLI names no rapteam program")
class TheDocumentsExampleExchange(unittest.TestCase):
    def test_the_example_exchange_replays_verbatim(self) -> None:
        with open(os.path.join(SOURCE, "interfaces", "rap-protocol.md"), encoding="utf-8") as f:
            text = f.read()
        start = text.index("```rap-exchange\n") + len("```rap-exchange\n")
        block = text[start:text.index("```", start)]
        lines = [line for line in block.splitlines() if line.strip()]
        self.assertTrue(all(line[:2] in ("> ", "< ") for line in lines), block)
        with temp_folder() as folder:
            key_file = write_key(folder, "brigade-1.key", "example-key-not-secret")
            proxy = Proxy(folder, ["brigade-1"], remote_rap("brigade-1", 0.9, key_file))
            try:
                sock = socket.create_connection(("127.0.0.1", proxy.port("brigade-1")),
                                                timeout=DEADLINE)
                reader = sock.makefile("rb")
                for line in lines:
                    if line.startswith("> "):
                        sock.sendall(line[2:].encode("utf-8") + b"\n")
                    else:
                        got = reader.readline()
                        self.assertTrue(got.endswith(b"\n"), f"no line where {line} was due")
                        self.assertEqual(json.loads(got), json.loads(line[2:]))
                reader.close()
                sock.close()
            finally:
                proxy.stop()


if __name__ == "__main__":
    unittest.main()
