"""A client for the RAP protocol (interfaces/rap-protocol.md): a robot, agent or person written in
Python, talking to its rapteam proxy over TCP. Standard library only; Python 3.9 or later.

    from rapteam_rap import RapClient, Offer, Assigned, read_key

    with RapClient.connect("127.0.0.1", 7601, "brigade-1", read_key("brigade-1.key")) as rap:
        event = rap.next_event(timeout=30)
        if isinstance(event, Offer):
            rap.answer(event.offer, True)
"""
from .client import ConnectionClosed, ProtocolError, RapClient, Refused
from .protocol import (PROTOCOL, Assigned, Event, Fields, Offer, Revoked, Role, RoleRef,
                       Teammate, TeammateFree, Withdraw, decode, encode, read_key)

__all__ = [
    "PROTOCOL", "Assigned", "ConnectionClosed", "Event", "Fields", "Offer", "ProtocolError",
    "RapClient", "Refused", "Revoked", "Role", "RoleRef", "Teammate", "TeammateFree", "Withdraw",
    "decode", "encode", "read_key",
]
