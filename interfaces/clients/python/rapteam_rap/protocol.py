"""The RAP protocol's shapes (interfaces/rap-protocol.md) as typed Python values."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Union

PROTOCOL = 1
MAX_LINE_BYTES = 65536
"""The longest line either side may send, not counting its newline."""

FieldValue = Union[bool, int, float, str]
Fields = Dict[str, FieldValue]
Message = Dict[str, Any]


@dataclass(frozen=True, order=True)
class RoleRef:
    """A role of a plan instance: {"plan": ..., "label": ...}."""

    plan: str
    label: str

    def to_json(self) -> Dict[str, str]:
        return {"plan": self.plan, "label": self.label}

    @staticmethod
    def from_json(data: Dict[str, Any]) -> "RoleRef":
        return RoleRef(str(data["plan"]), str(data["label"]))

    def __str__(self) -> str:
        return f"{self.plan}/{self.label}"


@dataclass(frozen=True)
class Role:
    """A role as the RAP sees it (RoleInfo). For an allocation role, `ref` is the domain role to
    find a RAP for."""

    kind: str  # "domain", "allocation" or "meta-reasoning"
    ref: RoleRef
    name: str = ""
    capability: str = ""
    priority: float = 0.5
    template: str = ""
    binding: Fields = field(default_factory=dict)
    level: int = 0

    @staticmethod
    def from_json(data: Dict[str, Any]) -> "Role":
        return Role(kind=str(data.get("kind", "domain")), ref=RoleRef.from_json(data),
                    name=str(data.get("name", "")), capability=str(data.get("capability", "")),
                    priority=float(data.get("priority", 0.5)),
                    template=str(data.get("template", "")),
                    binding=dict(data.get("binding", {})), level=int(data.get("level", 0)))


@dataclass(frozen=True)
class Offer:
    """"Ask RAP": does the RAP take `role`? Answer with RapClient.answer(offer, ...)."""

    offer: int
    role: Role


@dataclass(frozen=True)
class Withdraw:
    offer: int


@dataclass(frozen=True)
class Assigned:
    role: Role


@dataclass(frozen=True)
class Revoked:
    role: Role
    reason: str  # plan-ended, reassigned, withdrawn, filled, partner-lost


@dataclass(frozen=True)
class TeammateFree:
    teammate: str
    roles: List[RoleRef]


@dataclass(frozen=True)
class Teammate:
    id: str
    kind: str
    capability: float
    load: int
    capacity: int
    available: bool
    roles: List[RoleRef]
    state: Fields

    @staticmethod
    def from_json(data: Dict[str, Any]) -> "Teammate":
        return Teammate(id=str(data["id"]), kind=str(data.get("kind", "")),
                        capability=float(data.get("capability", 0.0)),
                        load=int(data.get("load", 0)), capacity=int(data.get("capacity", 0)),
                        available=bool(data.get("available", True)),
                        roles=[RoleRef.from_json(r) for r in data.get("roles", [])],
                        state=dict(data.get("state", {})))


Event = Union[Offer, Withdraw, Assigned, Revoked, TeammateFree]


def event_from_json(message: Message) -> Optional[Event]:
    """The event a message from the proxy carries, or None for a type this client does not know
    (a later protocol's; ignored)."""
    kind = message.get("type")
    if kind == "offer":
        return Offer(int(message["offer"]), Role.from_json(message["role"]))
    if kind == "withdraw":
        return Withdraw(int(message["offer"]))
    if kind == "assigned":
        return Assigned(Role.from_json(message["role"]))
    if kind == "revoked":
        return Revoked(Role.from_json(message["role"]), str(message["reason"]))
    if kind == "teammate_free":
        return TeammateFree(str(message["teammate"]),
                            [RoleRef.from_json(r) for r in message.get("roles", [])])
    return None


def encode(message: Message) -> bytes:
    """One line: compact JSON and a newline. Raises ValueError if it is over the limit."""
    line = json.dumps(message, separators=(",", ":"), ensure_ascii=False,
                      allow_nan=False).encode("utf-8")
    if len(line) > MAX_LINE_BYTES:
        raise ValueError(f"a message of {len(line)} bytes is over the line limit of "
                         f"{MAX_LINE_BYTES}")
    return line + b"\n"


def decode(line: bytes) -> Message:
    """A line (with or without its newline) as a message object; ValueError if it is not one."""
    value = json.loads(line.decode("utf-8"))
    if not isinstance(value, dict):
        raise ValueError("not a JSON object")
    return value


def read_key(path: str) -> str:
    """The key in a key file: its first line, without the line end."""
    with open(path, encoding="utf-8") as f:
        return f.readline().rstrip("\r\n")
