#!/usr/bin/env python3
"""A fire brigade as a program of its own (seed 003's brigades talked to their proxies through "a
simple socket"): it connects to its proxy over the RAP protocol (interfaces/rap-protocol.md),
reports where it is and how much water it has, takes the fires it is offered while it has water,
drives to each and sprays until it is out, and reconnects if the connection drops.

    brigade.py --port 7601 --rap brigade-1 --key-file keys/brigade-1.key [--at 0,0]

A toy world: the brigade moves one block per step towards the fire's block (named like "b3",
at x=3), and one step of spraying puts out a quarter of the fire.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Dict, Optional, Tuple

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "interfaces", "clients", "python"))

from rapteam_rap import (Assigned, ConnectionClosed, Offer, RapClient, Revoked, Role,  # noqa: E402
                         RoleRef, read_key)


def block_x(location: object) -> int:
    text = str(location)
    digits = "".join(ch for ch in text if ch.isdigit())
    return int(digits) if digits else 0


class Brigade:
    def __init__(self, client: RapClient, x: int, water: int, step: float) -> None:
        self.client = client
        self.x = x
        self.water = water
        self.step = step
        self.tasks: Dict[RoleRef, Tuple[int, float]] = {}  # role -> (target x, fraction done)

    def report(self) -> None:
        self.client.report_state({"x": self.x, "y": 0, "water": self.water})

    def handle(self, event: object) -> None:
        if isinstance(event, Offer):
            take = self.water > 0 and event.role.capability == "FightFire"
            print(f"offered {event.role.ref}: {'taking it' if take else 'declining'}", flush=True)
            self.client.answer(event.offer, take)
        elif isinstance(event, Assigned):
            self.start(event.role)
        elif isinstance(event, Revoked):
            print(f"{event.role.ref} revoked ({event.reason})", flush=True)
            if event.reason != "partner-lost":
                self.tasks.pop(event.role.ref, None)

    def start(self, role: Role) -> None:
        target = block_x(role.binding.get("location", ""))
        self.tasks.setdefault(role.ref, (target, 0.0))
        print(f"assigned {role.ref}: driving to x={target}", flush=True)

    def work(self) -> None:
        for ref, (target, done) in list(self.tasks.items()):
            if self.x != target:
                self.x += 1 if target > self.x else -1
                self.report()
                continue
            if self.water <= 0:
                self.client.give_up(ref, "out of water")
                del self.tasks[ref]
                continue
            self.water -= 1
            done = min(1.0, done + 0.25)
            self.client.progress(ref, done)
            if done >= 1.0:
                self.client.done(ref)
                self.client.observe("Fire", str(ref.plan).split("=")[-1].rstrip("]"),
                                    {"location": f"b{target}", "extinguished": True})
                print(f"{ref} done", flush=True)
                del self.tasks[ref]
            else:
                self.tasks[ref] = (target, done)
            self.report()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--rap", required=True)
    parser.add_argument("--key-file", required=True)
    parser.add_argument("--at", type=int, default=0, help="starting block (x)")
    parser.add_argument("--water", type=int, default=20)
    parser.add_argument("--step-seconds", type=float, default=0.5)
    args = parser.parse_args()
    key = read_key(args.key_file)
    brigade: Optional[Brigade] = None
    while True:
        try:
            client = RapClient.connect(args.host, args.port, args.rap, key)
        except (OSError, ConnectionClosed) as e:
            print(f"cannot reach the proxy ({e}); trying again", flush=True)
            time.sleep(1.0)
            continue
        print(f"connected ({'resumed' if client.resumed else 'new session'})", flush=True)
        if brigade is None:
            brigade = Brigade(client, args.at, args.water, args.step_seconds)
        brigade.client = client
        for role in client.welcome.get("roles", []):
            brigade.start(Role.from_json(role))
        try:
            brigade.report()
            while not client.closed:
                event = client.next_event(timeout=args.step_seconds)
                if event is not None:
                    brigade.handle(event)
                brigade.work()
        except ConnectionClosed:
            pass
        print("connection lost; reconnecting", flush=True)
        client.close()


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.exit(0)
