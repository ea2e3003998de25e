#!/usr/bin/env python3
"""`rapteam proxy` run as a user runs it: child processes on loopback, every wait bounded.

Usage: proxy_processes_test.py RAPTEAM TRANSPORT      (TRANSPORT: memory, tcp or mqtt)

For every transport it checks:
  - two proxies of one process commit to a plan, allocate its role and end it, exiting 0 with a
    final status line;
  - SIGTERM is a clean shutdown: roles handed back, a final status line, exit 0;
  - bad usage exits 2 and a bad roster exits 1, located.
Across processes (tcp and mqtt):
  - two proxies in processes of their own commit to a plan, allocate its role and end it;
  - a proxy killed with SIGKILL is believed failed by its teammate, which takes over its role
    within the failure time (--failure-time), and restarted it rejoins and learns the plan;
  - tcp: a peer whose certificate is not from the team's CA is refused (logged), learns nothing
    and is believed failed; mqtt: a proxy with a wrong password is refused by the broker and
    exits 1 saying so.
tcp makes the team's keys with `rapteam keys` in a temporary folder; mqtt runs a Mosquitto broker
with the configuration shipped in examples/deployment/mosquitto/ on a free loopback port (a fresh
one per case, so that no case sees another's persistent sessions), with a password file made by
mosquitto_passwd, and exits 77 (skipped) when mosquitto is not installed. Every child process is
stopped at the end, failed or not, and dies with this script if it is killed (PR_SET_PDEATHSIG).
"""
import ctypes
import json
import os
import queue
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

RAPTEAM = sys.argv[1]
TRANSPORT = sys.argv[2] if len(sys.argv) > 2 else "memory"
SOURCE = os.path.dirname(os.path.abspath(__file__))
MOSQUITTO_CONFIG = os.path.normpath(
    os.path.join(SOURCE, "..", "..", "..", "examples", "deployment", "mosquitto"))
DEADLINE = 15.0  # seconds any one wait may take
FAILURE_TIME = 2.0  # --failure-time of the kill and restart case
SKIP = 77

PLANS = """<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"></Id></Team>
  <Precondition>
    <Key Name="location" Type="Input"></Key>
    <Key Name="extinguished" Value="False"></Key>
  </Precondition>
  <Postcondition Type="achieved">
    <Key Name="extinguished" Type="True"></Key>
  </Postcondition>
  <Role Name="FightFire" Label="Primary"></Role>
</TeamPlanTemplate>
"""
RAPS = ["brigade-1", "brigade-2"]
PLAN = "Fight Fire[location=b3]"
ROLE = "Fight Fire[location=b3]/Primary"
FIRE = "Fire:b3:location=b3,extinguished=false"
OUT = "Fire:b3:location=b3,extinguished=true"

failures = []
skipped = []
children = []  # every Child started, stopped at the end whatever happened


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {TRANSPORT}: {what}", flush=True)
    return condition


def die_with_parent():
    """In the child, before exec: SIGKILL when this script ends, however it ends."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Child:
    """A process whose stdout (JSON status lines) and stderr (JSON log lines) are read by threads
    of their own, so that every wait on it is bounded."""

    def __init__(self, argv, name):
        self.name = name
        self.p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  preexec_fn=die_with_parent)
        children.append(self)
        self.lines = queue.Queue()
        self.seen = []  # status lines taken from the queue
        self.log = []
        self.readers = [threading.Thread(target=self._read_stdout, daemon=True),
                        threading.Thread(target=self._read_stderr, daemon=True)]
        for t in self.readers:
            t.start()

    def _read_stdout(self):
        for line in self.p.stdout:
            if line.startswith("{"):
                self.lines.put(json.loads(line))
        self.lines.put(None)

    def _read_stderr(self):
        for line in self.p.stderr:
            self.log.append(line)

    def wait_for(self, predicate, timeout=DEADLINE):
        """The first status line (from now on) for which predicate holds, or None when none came
        within timeout or the output ended."""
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
                self.lines.put(None)  # stays ended
                return None
            self.seen.append(line)
            if predicate(line):
                return line

    def signal(self, sig):
        if self.p.poll() is None:
            self.p.send_signal(sig)

    def wait(self, timeout=DEADLINE):
        """Its exit status once it ended (and its output was read to the end), or None."""
        try:
            status = self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None
        for t in self.readers:
            t.join(timeout=2)
        return status

    def stop(self):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGTERM)
            if self.wait(DEADLINE) is None:
                self.p.kill()
                self.wait()

    def log_lines(self):
        out = []
        for line in list(self.log):
            try:
                out.append(json.loads(line))
            except ValueError:
                out.append({"level": "?", "message": line})
        return out


def proxy_status(line, rap):
    return next(p for p in line["proxies"] if p["id"] == rap)


def plan_state(status, plan=PLAN):
    return next((p["state"] for p in status["plans"] if p["plan"] == plan), None)


def statuses(stdout):
    return [json.loads(line) for line in stdout.splitlines() if line.startswith("{")]


class Broker:
    """Mosquitto with the shipped mosquitto.conf and acl; only the port, the password file, the
    persistence folder, the log and the user it runs as are replaced (as the C++ test broker,
    rapteam::net::testing::MosquittoBroker, does)."""

    def __init__(self, folder, users):
        self.dir = tempfile.mkdtemp(prefix="broker-", dir=folder)
        self.passwd = os.path.join(self.dir, "passwd")
        with open(self.passwd, "w"):
            pass
        os.chmod(self.passwd, 0o600)
        for user, password in users.items():
            subprocess.run(["mosquitto_passwd", "-b", self.passwd, user, password], check=True,
                           timeout=DEADLINE, capture_output=True)
        self.port = free_port()
        replace = {
            "listener": f"listener {self.port} 127.0.0.1",
            "password_file": f"password_file {self.passwd}",
            "acl_file": f"acl_file {os.path.join(MOSQUITTO_CONFIG, 'acl')}",
            "persistence_location": f"persistence_location {self.dir}/",
            "log_dest": f"log_dest file {os.path.join(self.dir, 'mosquitto.log')}",
        }
        if os.geteuid() == 0:  # it drops to user mosquitto otherwise, who cannot read our files
            import pwd
            replace["user"] = f"user {pwd.getpwuid(os.geteuid()).pw_name}"
        out, done = [], set()
        with open(os.path.join(MOSQUITTO_CONFIG, "mosquitto.conf")) as f:
            for line in f:
                words = line.split()
                key = words[0] if words and not words[0].startswith("#") else None
                if key in replace:
                    if key not in done:
                        out.append(replace[key] + "\n")
                    done.add(key)
                else:
                    out.append(line)
        out += [replace[k] + "\n" for k in replace if k not in done]
        conf = os.path.join(self.dir, "mosquitto.conf")
        with open(conf, "w") as f:
            f.writelines(out)
        program = shutil.which("mosquitto") or "/usr/sbin/mosquitto"
        self.p = subprocess.Popen([program, "-c", conf], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, preexec_fn=die_with_parent)
        end = time.monotonic() + DEADLINE
        while True:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=1).close()
                return
            except OSError:
                if self.p.poll() is not None or time.monotonic() > end:
                    self.stop()
                    raise RuntimeError(f"mosquitto did not start on port {self.port}:\n"
                                       f"{self.log()[-2000:]}")
                time.sleep(0.02)

    def log(self):
        try:
            with open(os.path.join(self.dir, "mosquitto.log")) as f:
                return f.read()
        except OSError:
            return ""

    def stop(self):
        if self.p.poll() is None:
            self.p.terminate()
            try:
                self.p.wait(timeout=DEADLINE)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()


PASSWORDS = {"brigade-1": "b1-secret-pw", "brigade-2": "b2-secret-pw"}


class Team:
    """One case's files: plans, roster (fresh ports or a fresh broker), and for tcp the keys."""

    def __init__(self, base, name, keys=None, credentials=None, broker=None):
        self.dir = os.path.join(base, name)
        os.makedirs(self.dir)
        self.plans = os.path.join(self.dir, "fight_fire.xml")
        with open(self.plans, "w") as f:
            f.write(PLANS)
        self.keys = keys
        self.broker = broker
        self.own_broker = TRANSPORT == "mqtt" and broker is None
        if self.own_broker:
            self.broker = Broker(self.dir, PASSWORDS)
        credentials = credentials or PASSWORDS
        for rap in RAPS:
            path = os.path.join(self.dir, f"{rap}.mqtt")
            with open(path, "w") as f:
                f.write(f"{rap}\n{credentials[rap]}\n")
            os.chmod(path, 0o600)
        self.ports = {rap: free_port() for rap in RAPS}
        self.roster = os.path.join(self.dir, "team.xml")
        with open(self.roster, "w") as f:
            f.write(self.roster_text())

    def roster_text(self):
        def extra(rap):
            if TRANSPORT == "tcp":
                return f'<Endpoint Host="127.0.0.1" Port="{self.ports[rap]}"/>'
            if TRANSPORT == "mqtt":
                return f'<Credentials File="{rap}.mqtt"/>'
            return ""

        body = "\n".join(
            f'<Rap Id="{rap}" Kind="agent" Adapter="scripted" Capacity="1">'
            f'<Member Team="Response Team"/><Capability Name="FightFire" Value="{value}"/>'
            f"{extra(rap)}</Rap>"
            for rap, value in zip(RAPS, (0.9, 0.6)))
        broker = (f'<Broker Host="127.0.0.1" Port="{self.broker.port}" Prefix="rapteam"/>'
                  if self.broker else "")
        return f"""<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  {broker}
  {body}
</Roster>
"""

    def args(self, *raps, keys=None):
        out = ["--roster", self.roster, "--plans", self.plans, "--transport", TRANSPORT]
        for rap in raps:
            out += ["--proxy", rap]
        if TRANSPORT == "tcp":
            out += ["--keys", keys or self.keys]
        return out

    def run(self, args, timeout=DEADLINE + 10):
        return subprocess.run([RAPTEAM, "proxy"] + args, capture_output=True, text=True,
                              timeout=timeout, preexec_fn=die_with_parent)

    def start(self, rap, *extra, keys=None):
        return Child([RAPTEAM, "proxy"] + self.args(rap, keys=keys) + ["--json", *extra], rap)

    def close(self):
        if self.own_broker:
            self.broker.stop()


def one_process_commits_allocates_and_ends(team):
    r = team.run(team.args(*RAPS) + ["--json", "--until-idle", "1", "--sense",
                                     f"0.2:brigade-1:{FIRE}", "--sense", f"1.5:brigade-1:{OUT}"])
    if not check(r.returncode == 0, f"two proxies exit 0 (got {r.returncode}: "
                                    f"{r.stderr[-800:]})"):
        return
    lines = statuses(r.stdout)
    if not check(lines and lines[-1].get("final"), "a final status line"):
        return
    final = lines[-1]
    for rap in RAPS:
        check(plan_state(proxy_status(final, rap)) == "achieved",
              f"{rap} knows the plan ended achieved")
    # The proxy that sensed the fire offers the role to its own RAP first (Algorithm 3, lines
    # 5-7); the other proxy learns who holds it.
    check(any(ROLE in proxy_status(l, "brigade-1")["roles_held"] for l in lines[:-1]),
          "brigade-1 held the role")
    check(not any(proxy_status(l, "brigade-2")["roles_held"] for l in lines),
          "brigade-2 never held it as well")
    for rap in RAPS:
        check(proxy_status(final, rap)["messages_sent"] > 0, f"{rap} sent messages")
        check(proxy_status(final, rap)["messages_received"] > 0, f"{rap} received messages")
        check(proxy_status(final, rap)["peers_failed"] == [], f"{rap} believes nobody failed")
    check(final.get("transport", {}).get("kind") == TRANSPORT, "the status names the transport")
    if TRANSPORT != "memory":
        check(final["transport"].get("data_frames", 0) > 0, "the status counts data frames")
    for line in r.stderr.splitlines():
        json.loads(line)  # every log line is a JSON object


def sigterm_is_a_clean_shutdown(team):
    p = Child([RAPTEAM, "proxy"] + team.args(*RAPS) + ["--json", "--sense",
                                                        f"0.1:brigade-1:{FIRE}"], "both")
    held = p.wait_for(lambda s: proxy_status(s, "brigade-1")["roles_held"])
    check(held, "brigade-1 took the role before the signal")
    p.signal(signal.SIGTERM)
    status = p.wait()
    if not check(status is not None, "SIGTERM ends the process"):
        p.stop()
        return
    check(status == 0, f"SIGTERM exits 0 (got {status})")
    final = p.wait_for(lambda s: s.get("final"), timeout=2)
    if check(final, "a final status line after SIGTERM"):
        for rap in RAPS:
            check(not proxy_status(final, rap)["roles_held"], f"{rap} handed its roles back")
    check(any("SIGTERM" in l.get("message", "") for l in p.log_lines()),
          "the shutdown is logged")


def bad_input_exit_statuses(team):
    r = team.run(team.args("brigade-l"))
    check(r.returncode == 2 and "did you mean 'brigade-1'" in r.stderr,
          f"an unknown --proxy is bad usage, with a did-you-mean ({r.stderr})")
    args = team.args("brigade-1")
    args[args.index("--roster") + 1] += ".missing"
    r = team.run(args)
    check(r.returncode == 2, "a missing roster file is bad usage")
    bad = os.path.join(team.dir, "bad.xml")
    with open(bad, "w") as f:
        f.write(team.roster_text().replace("<Member", "<Membr", 1))
    args = team.args("brigade-1")
    args[args.index("--roster") + 1] = bad
    r = team.run(args)
    check(r.returncode == 1 and "bad.xml:" in r.stderr,
          f"a roster with a mistake exits 1, located ({r.stderr})")
    if TRANSPORT == "tcp":
        args = team.args("brigade-1")
        del args[args.index("--keys"):args.index("--keys") + 2]
        r = team.run(args)
        check(r.returncode == 2 and "--keys" in r.stderr,
              f"tcp without --keys is bad usage, naming --keys ({r.stderr})")
        r = team.run(team.args("brigade-1") + ["--plain-tcp-for-loopback-benchmarks"])
        check(r.returncode == 2 and "choose one" in r.stderr,
              f"--keys with --plain-tcp-for-loopback-benchmarks is bad usage ({r.stderr})")
    if TRANSPORT == "mqtt":
        nobroker = os.path.join(team.dir, "nobroker.xml")
        with open(nobroker, "w") as f:
            f.write("\n".join(l for l in team.roster_text().splitlines() if "<Broker" not in l))
        args = team.args("brigade-1")
        args[args.index("--roster") + 1] = nobroker
        r = team.run(args)
        check(r.returncode == 1 and "nobroker.xml" in r.stderr and "<Broker" in r.stderr,
              f"mqtt with a roster without <Broker> exits 1, located ({r.stderr})")


def two_processes_commit_allocate_and_end(team):
    b2 = team.start("brigade-2")
    b1 = team.start("brigade-1", "--sense", f"0.5:brigade-1:{FIRE}")
    try:
        check(b1.wait_for(lambda s: ROLE in proxy_status(s, "brigade-1")["roles_held"]),
              "across processes: brigade-1 takes the role")
        check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "active"),
              "across processes: brigade-2 learns the plan")
        b1.stop()
        b2.stop()
        check(b1.p.returncode == 0 and b2.p.returncode == 0,
              f"across processes: both exit 0 on SIGTERM ({b1.p.returncode}, {b2.p.returncode})")
        check(not any(proxy_status(l, "brigade-2")["roles_held"] for l in b2.seen),
              "across processes: brigade-2 never held the role as well")
    finally:
        b1.stop()
        b2.stop()
    # The end of the plan, across processes.
    b2 = team.start("brigade-2")
    b1 = team.start("brigade-1", "--sense", f"0.5:brigade-1:{FIRE}",
                    "--sense", f"2.5:brigade-1:{OUT}")
    try:
        check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "achieved"),
              "across processes: brigade-2 learns that the plan ended achieved")
        check(b1.wait_for(lambda s: plan_state(proxy_status(s, "brigade-1")) == "achieved"),
              "across processes: brigade-1 ends the plan achieved")
    finally:
        b1.stop()
        b2.stop()


def killed_proxy_is_replaced_and_rejoins(team):
    """brigade-1 senses the fire and takes the role; killed (SIGKILL), brigade-2 believes it failed
    and takes the role over within the failure time; brigade-1 restarted learns the plan and that
    brigade-2 holds the role, which it does not take back."""
    ft = ["--failure-time", str(FAILURE_TIME)]
    b2 = team.start("brigade-2", *ft)
    b1 = team.start("brigade-1", *ft, "--sense", f"0.5:brigade-1:{FIRE}")
    try:
        if not check(b1.wait_for(lambda s: ROLE in proxy_status(s, "brigade-1")["roles_held"]),
                     "brigade-1 takes the role"):
            return
        if not check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "active"),
                     "brigade-2 learns the plan"):
            return
        killed = time.monotonic()
        b1.signal(signal.SIGKILL)
        b1.wait()
        # Failure detection takes the failure time at most (MQTT: the will goes at once); a status
        # line comes once a second, and the allocation after it takes a moment more.
        failed = b2.wait_for(lambda s: "brigade-1" in proxy_status(s, "brigade-2")["peers_failed"])
        if check(failed, "brigade-2 believes the killed brigade-1 failed"):
            elapsed = time.monotonic() - killed
            print(f"{TRANSPORT}: brigade-1 believed failed {elapsed:.1f} s after SIGKILL "
                  f"(failure time {FAILURE_TIME} s)", flush=True)
            check(elapsed < FAILURE_TIME + 1.5,
                  f"believed failed within the failure time (+ 1.5 s for the status line): "
                  f"{elapsed:.1f} s")
        took = b2.wait_for(lambda s: ROLE in proxy_status(s, "brigade-2")["roles_held"])
        if check(took, "brigade-2 takes the killed proxy's role"):
            elapsed = time.monotonic() - killed
            print(f"{TRANSPORT}: role reallocated {elapsed:.1f} s after SIGKILL", flush=True)
            check(elapsed < FAILURE_TIME + 3.0,
                  f"reallocated within the failure time (+ 3 s for the status line and the "
                  f"allocation): {elapsed:.1f} s")
        b1 = team.start("brigade-1", *ft)
        rejoined = time.monotonic()
        check(b1.wait_for(lambda s: plan_state(proxy_status(s, "brigade-1")) == "active"),
              "the restarted brigade-1 learns the plan")
        check(b2.wait_for(lambda s: "brigade-1" not in proxy_status(s, "brigade-2")["peers_failed"]),
              "brigade-2 believes brigade-1 back")
        print(f"{TRANSPORT}: restarted brigade-1 rejoined in {time.monotonic() - rejoined:.1f} s",
              flush=True)
        # Two more status lines of each: the role stays with brigade-2, and only there.
        for _ in range(2):
            l1 = b1.wait_for(lambda s: True, timeout=3)
            l2 = b2.wait_for(lambda s: True, timeout=3)
            check(l1 and not proxy_status(l1, "brigade-1")["roles_held"],
                  "the restarted brigade-1 does not take the role back")
            check(l2 and ROLE in proxy_status(l2, "brigade-2")["roles_held"],
                  "brigade-2 keeps the role")
    finally:
        b1.stop()
        b2.stop()


def outsider_is_refused(team, base):
    if TRANSPORT == "tcp":
        # Keys of another team: a CA of its own, certificates for the same names.
        other = os.path.join(base, "other-keys")
        r = subprocess.run([RAPTEAM, "keys", "--out", other, "--roster", team.roster, "--team",
                            "Intruders"], capture_output=True, text=True, timeout=DEADLINE)
        if not check(r.returncode == 0, f"rapteam keys for another team ({r.stderr})"):
            return
        ft = ["--failure-time", str(FAILURE_TIME)]
        b1 = team.start("brigade-1", *ft, "--sense", f"0.5:brigade-1:{FIRE}")
        intruder = team.start("brigade-2", *ft, keys=other)
        try:
            check(b1.wait_for(lambda s: "brigade-2" in proxy_status(s, "brigade-1")["peers_failed"]),
                  "a peer with another CA's certificate is never heard, and believed failed")
            l = intruder.wait_for(lambda s: True)
            check(l and plan_state(proxy_status(l, "brigade-2")) is None,
                  "the peer with another CA's certificate learns nothing of the plan")
            l = b1.wait_for(lambda s: True)
            check(l and l["transport"].get("connections_refused", 0) > 0,
                  "the refused connection is counted")
            check(any(e.get("level") == "warning" and "refused" in e.get("message", "")
                      and "TLS handshake failed" in e.get("message", "")
                      for e in b1.log_lines()),
                  "the refusal is logged with its reason")
        finally:
            b1.stop()
            intruder.stop()
    elif TRANSPORT == "mqtt":
        # The team's broker; brigade-2's credentials file has another password.
        wrong = Team(base, "wrong-password", broker=team.broker,
                     credentials={"brigade-1": PASSWORDS["brigade-1"], "brigade-2": "not-it"})
        try:
            b1 = team.start("brigade-1")
            start = time.monotonic()
            r = wrong.run(wrong.args("brigade-2") + ["--json"])
            check(r.returncode == 1, f"a proxy with a wrong password exits 1 (got {r.returncode})")
            check(time.monotonic() - start < DEADLINE, "and soon")
            check("refused" in r.stderr, f"it says the broker refused it ({r.stderr[-500:]})")
            l = b1.wait_for(lambda s: True)
            check(l and l["transport"]["broker"].get("brigade-1") == "connected",
                  "the team's proxy stays connected")
            b1.stop()
        finally:
            wrong.close()


def main():
    if TRANSPORT == "mqtt" and not (shutil.which("mosquitto") or os.path.exists(
            "/usr/sbin/mosquitto")) or TRANSPORT == "mqtt" and not shutil.which("mosquitto_passwd"):
        print("skipped: mqtt: mosquitto and mosquitto_passwd are not installed "
              "(scripts/install-deps.sh)")
        return SKIP
    started = time.monotonic()
    with tempfile.TemporaryDirectory() as base:
        keys = None
        teams = []
        try:
            if TRANSPORT == "tcp":
                keys = os.path.join(base, "keys")
                probe = Team(base, "keys-roster")
                r = subprocess.run([RAPTEAM, "keys", "--out", keys, "--roster", probe.roster],
                                   capture_output=True, text=True, timeout=DEADLINE)
                if not check(r.returncode == 0, f"rapteam keys makes the team's keys ({r.stderr})"):
                    return 1
            cases = [one_process_commits_allocates_and_ends, sigterm_is_a_clean_shutdown,
                     bad_input_exit_statuses]
            if TRANSPORT != "memory":
                cases += [two_processes_commit_allocate_and_end,
                          killed_proxy_is_replaced_and_rejoins]
            for case in cases:
                t = time.monotonic()
                team = Team(base, case.__name__, keys=keys)
                teams.append(team)
                case(team)
                team.close()
                print(f"{TRANSPORT}: {case.__name__}: {time.monotonic() - t:.1f} s", flush=True)
            if TRANSPORT != "memory":
                t = time.monotonic()
                team = Team(base, "outsider", keys=keys)
                teams.append(team)
                outsider_is_refused(team, base)
                team.close()
                print(f"{TRANSPORT}: outsider_is_refused: {time.monotonic() - t:.1f} s",
                      flush=True)
            else:
                skipped.append("memory: kill, restart and refusal across processes need a network "
                               "transport (the in-process one lives in one process)")
        finally:
            for c in children:
                c.stop()
            for team in teams:
                team.close()
    for s in skipped:
        print(f"skipped: {s}")
    print(f"{TRANSPORT}: {time.monotonic() - started:.1f} s in all")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
