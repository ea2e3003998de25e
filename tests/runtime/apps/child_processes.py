"""The child processes of the tests that run `rapteam proxy` as a user runs it
(proxy_processes_test.py, proxy_kill_test.py): a child whose output is read by threads of its own,
so that every wait on it is bounded, and the Mosquitto broker the mqtt cases run. Every child
dies with the test script however the script ends (PR_SET_PDEATHSIG) and is signalled by its PID
only. Standard library only.
"""
import ctypes
import json
import os
import queue
import shutil
import signal
import socket
import subprocess
import tempfile
import threading
import time

DEADLINE = 15.0  # seconds any one wait may take
SKIP = 77  # CTest's SKIP_RETURN_CODE
MOSQUITTO_CONFIG = os.path.normpath(os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "examples", "deployment",
    "mosquitto"))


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
    of their own. Each status line is queued for wait_for(), after `on_status(child, status)` (if
    given) has seen it on the reader's thread."""

    def __init__(self, argv, name, on_status=None):
        self.name = name
        self.on_status = on_status
        self.p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  preexec_fn=die_with_parent)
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
                status = json.loads(line)
                if self.on_status:
                    self.on_status(self, status)
                self.lines.put(status)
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

    def running(self):
        return self.p.poll() is None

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

    def kill(self, timeout=DEADLINE):
        """SIGKILL, and its end waited for: its exit status, or None."""
        self.signal(signal.SIGKILL)
        return self.wait(timeout)

    def stop(self):
        """SIGTERM (a clean shutdown), SIGKILL if it has not ended within DEADLINE."""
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


class Broker:
    """Mosquitto with the shipped mosquitto.conf and acl; only the port, the password file, the
    persistence folder, the log and the user it runs as are replaced (as the C++ test broker,
    rapteam::net::testing::MosquittoBroker, does)."""

    @staticmethod
    def missing():
        """Why the mqtt cases cannot run here, or None when mosquitto and mosquitto_passwd are
        installed."""
        if not (shutil.which("mosquitto") or os.path.exists("/usr/sbin/mosquitto")) \
                or not shutil.which("mosquitto_passwd"):
            return "mosquitto and mosquitto_passwd are not installed"
        return None

    def __init__(self, folder, users, port=None):
        self.dir = tempfile.mkdtemp(prefix="broker-", dir=folder)
        self.passwd = os.path.join(self.dir, "passwd")
        with open(self.passwd, "w"):
            pass
        os.chmod(self.passwd, 0o600)
        for user, password in users.items():
            subprocess.run(["mosquitto_passwd", "-b", self.passwd, user, password], check=True,
                           timeout=DEADLINE, capture_output=True)
        self.port = port or free_port()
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
