"""A `rapteam proxy` child process serving remote RAPs on loopback, for the tests against a real
proxy. The program is named by the environment variable RAPTEAM_CLI (CTest sets it); without it
those tests are skipped. Every wait is bounded; the child dies with the test (PR_SET_PDEATHSIG)
and is stopped at the end whatever happened."""
from __future__ import annotations

import ctypes
import json
import os
import queue
import re
import signal
import subprocess
import tempfile
import threading
import time
from typing import Any, Callable, Dict, List, Optional

DEADLINE = 15.0  # seconds any one wait may take
RAPTEAM = os.environ.get("RAPTEAM_CLI", "")
SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                       "..", ".."))
PLAN_FILE = os.path.join(SOURCE, "examples", "remote-rap", "fight-fire.xml")
PLAN = "Fight Fire[location=b3]"
ROLE = PLAN + "/Primary"
LISTENING = re.compile(r"remote RAP server listening on ([0-9.]+):([0-9]+)")
WS_LISTENING = re.compile(r"remote RAP WebSocket server listening on ([0-9.]+):([0-9]+)")


def _die_with_parent() -> None:
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def remote_rap(rap: str, capability: float, key_file: str, grace: float = 30.0,
               policy: str = "ask", websocket: bool = False) -> str:
    ws = ' WebSocketPort="0"' if websocket else ""
    return f"""  <Rap Id="{rap}" Kind="agent" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="{capability}"/>
    <Autonomy Policy="{policy}"/>
    <RemoteRap Host="127.0.0.1" Port="0" KeyFile="{key_file}" Grace="{grace}"{ws}/>
  </Rap>
"""


def local_rap(rap: str, capability: float) -> str:
    return f"""  <Rap Id="{rap}" Kind="agent" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="{capability}"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
"""


class Proxy:
    """`rapteam proxy --transport memory --json` for every RAP of a roster made of `raps` (XML of
    <Rap> elements); ports(rap) is where a remote RAP's proxy listens (read from its log)."""

    def __init__(self, folder: str, raps: List[str], rap_xml: str,
                 extra: Optional[List[str]] = None) -> None:
        self.roster = os.path.join(folder, "team.xml")
        with open(self.roster, "w", encoding="utf-8") as f:
            f.write('<Roster>\n  <Team Name="Response Team"/>\n' + rap_xml + "</Roster>\n")
        argv = [RAPTEAM, "proxy", "--roster", self.roster, "--plans", PLAN_FILE,
                "--transport", "memory", "--json", "--grace", "0.2"]
        for rap in raps:
            argv += ["--proxy", rap]
        argv += extra or []
        self.p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  preexec_fn=_die_with_parent)
        self.lines: "queue.Queue[Optional[Dict[str, Any]]]" = queue.Queue()
        self.log: List[str] = []
        self._log_changed = threading.Condition()
        self._readers = [threading.Thread(target=self._read_stdout, daemon=True),
                         threading.Thread(target=self._read_stderr, daemon=True)]
        for t in self._readers:
            t.start()

    def _read_stdout(self) -> None:
        assert self.p.stdout is not None
        for raw in self.p.stdout:
            line = raw.decode("utf-8", "replace")
            if line.startswith("{"):
                self.lines.put(json.loads(line))
        self.lines.put(None)

    def _read_stderr(self) -> None:
        assert self.p.stderr is not None
        for raw in self.p.stderr:
            with self._log_changed:
                self.log.append(raw.decode("utf-8", "replace"))
                self._log_changed.notify_all()
        with self._log_changed:
            self.log.append("")  # the end
            self._log_changed.notify_all()

    def wait_log(self, predicate: Callable[[Dict[str, Any]], bool],
                 timeout: float = DEADLINE) -> Optional[Dict[str, Any]]:
        """The first JSON log line for which predicate holds, or None within timeout."""
        end = time.monotonic() + timeout
        seen = 0
        with self._log_changed:
            while True:
                while seen < len(self.log):
                    text = self.log[seen]
                    seen += 1
                    if text == "":
                        return None
                    try:
                        entry = json.loads(text)
                    except ValueError:
                        continue
                    if predicate(entry):
                        return entry
                left = end - time.monotonic()
                if left <= 0:
                    return None
                self._log_changed.wait(left)

    def port(self, rap: str, pattern: "re.Pattern[str]" = LISTENING) -> int:
        entry = self.wait_log(lambda e: e.get("proxy") == rap and
                              pattern.search(e.get("message", "")) is not None)
        if entry is None:
            raise AssertionError(f"{rap}'s proxy never said where it listens:\n" +
                                 "".join(self.log))
        match = pattern.search(entry["message"])
        assert match is not None
        return int(match.group(2))

    def ws_port(self, rap: str) -> int:
        """Where a remote RAP's proxy serves the protocol over WebSocket."""
        return self.port(rap, WS_LISTENING)

    def wait_status(self, predicate: Callable[[Dict[str, Any]], bool],
                    timeout: float = DEADLINE) -> Optional[Dict[str, Any]]:
        end = time.monotonic() + timeout
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return None
            try:
                line = self.lines.get(timeout=left)
            except queue.Empty:
                return None
            if line is None:
                self.lines.put(None)
                return None
            if predicate(line):
                return line

    def stop(self) -> Optional[int]:
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGTERM)
            try:
                self.p.wait(timeout=DEADLINE)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait(timeout=DEADLINE)
        for t in self._readers:
            t.join(timeout=2)
        for pipe in (self.p.stdout, self.p.stderr):
            if pipe is not None:
                pipe.close()
        return self.p.returncode


def holds(status: Dict[str, Any], rap: str, role: str = ROLE) -> bool:
    for p in status["proxies"]:
        if p["id"] == rap:
            return role in p["roles_held"]
    return False


def plan_state(status: Dict[str, Any], rap: str, plan: str = PLAN) -> Optional[str]:
    for p in status["proxies"]:
        if p["id"] == rap:
            for entry in p["plans"]:
                if entry["plan"] == plan:
                    return str(entry["state"])
    return None


def temp_folder() -> tempfile.TemporaryDirectory:  # type: ignore[type-arg]
    return tempfile.TemporaryDirectory(prefix="rap-protocol-")


def write_key(folder: str, name: str, key: str) -> str:
    path = os.path.join(folder, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(key + "\n")
    os.chmod(path, 0o600)
    return path
