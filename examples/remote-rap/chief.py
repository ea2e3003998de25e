#!/usr/bin/env python3
"""A fire chief at a terminal (seed 003, section 4.2): the team's allocation expert, a person. Its
proxy passes it the role-allocation tasks it takes (roster: AllocationExpert="true", Autonomy
Perform="ask"); for each one it lists the brigades that could take the fire, most capable first,
and asks whom to send: a number assigns that brigade, "h" holds the task (until a brigade is free;
a free brigade is announced), "d" drops it.

    chief.py --port 7603 --rap fire-chief --key-file keys/fire-chief.key
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Dict, List

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "interfaces", "clients", "python"))

from rapteam_rap import (Assigned, Offer, RapClient, Revoked, RoleRef, Teammate,  # noqa: E402
                         TeammateFree, read_key)


def choose(client: RapClient, task: RoleRef) -> None:
    mates: List[Teammate] = client.teammates(task)
    print(f"\nfire to allocate: {task}")
    for i, m in enumerate(mates, 1):
        where = ", ".join(f"{k}={v}" for k, v in sorted(m.state.items()))
        print(f"  {i}. {m.id}: capability {m.capability:.2f}, load {m.load}/{m.capacity}"
              f"{'' if m.available else ' (unavailable)'} {where}")
    while True:
        answer = input("send which (number), h(old) or d(rop)? ").strip().lower()
        if answer == "h":
            client.hold(task)
            return
        if answer == "d":
            client.drop(task)
            return
        if answer.isdigit() and 1 <= int(answer) <= len(mates):
            client.assign(task, mates[int(answer) - 1].id)
            return
        print("  a number from the list, h or d")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--rap", default="fire-chief")
    parser.add_argument("--key-file", required=True)
    args = parser.parse_args()
    with RapClient.connect(args.host, args.port, args.rap, read_key(args.key_file)) as client:
        print("connected; waiting for tasks (Ctrl-C ends)")
        held: Dict[RoleRef, bool] = {}
        while not client.closed:
            event = client.next_event(timeout=1.0)
            if isinstance(event, Offer):
                # The chief takes every allocation task it is asked to; it does no domain role.
                client.answer(event.offer, event.role.kind == "allocation")
            elif isinstance(event, Assigned) and event.role.kind == "allocation":
                held[event.role.ref] = True
                choose(client, event.role.ref)
            elif isinstance(event, Revoked):
                held.pop(event.role.ref, None)
                print(f"{event.role.ref}: {event.reason}")
            elif isinstance(event, TeammateFree):
                for task in event.roles:
                    if task in held:
                        print(f"{event.teammate} is free")
                        choose(client, task)
                        break
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.exit(0)
