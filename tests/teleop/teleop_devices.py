"""skate teleop's keyboard mode through a pseudo-terminal, checked on the commands it
publishes (--echo), plus the terminal being restored after a quit key and after SIGTERM.

    teleop_devices.py SKATE DOMAIN WORKDIR
"""
import os
import pty
import re
import select
import signal
import sys
import termios
import time

skate, domain, work = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def read_until_exit(fd, pid, seconds):
    """Reads the pty until the child exits; returns (output, exit status or None)."""
    out = b""
    deadline = time.monotonic() + seconds
    status = None
    while time.monotonic() < deadline:
        r, _, _ = select.select([fd], [], [], 0.1)
        if r:
            try:
                out += os.read(fd, 4096)
            except OSError:
                pass
        done, st = os.waitpid(pid, os.WNOHANG)
        if done == pid:
            status = os.waitstatus_to_exitcode(st)
            # What the child wrote last may still be unread.
            while select.select([fd], [], [], 0.2)[0]:
                try:
                    chunk = os.read(fd, 4096)
                except OSError:
                    break
                if not chunk:
                    break
                out += chunk
            break
    if status is None:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    return out.decode(errors="replace"), status


def start_keyboard():
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(skate, [skate, "teleop", "--keyboard", "--domain", domain, "--echo",
                         "--speed-step", "0.1", "--yaw-step", "0.05"])
    return pid, fd


def raw(fd):
    lflag = termios.tcgetattr(fd)[3]
    return not (lflag & termios.ICANON) and not (lflag & termios.ECHO)


def wait_raw(fd, want, seconds=15):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if raw(fd) == want:
            return True
        time.sleep(0.05)
    return False


# Keyboard: keys in, commands out.
pid, fd = start_keyboard()
check(wait_raw(fd, True), "keyboard: the terminal is in raw mode while teleop runs")
time.sleep(0.5)  # let the first command (stand) go out before the first key
for key in [b"2", b"w", b"\x1b[A", b"a", b" ", b"s", b"q"]:
    os.write(fd, key)
    time.sleep(0.3)
out, status = read_until_exit(fd, pid, 15)
check(status == 0, f"keyboard: exit 0 after q (got {status})")
check(not raw(fd), "keyboard: the terminal is restored after q")
os.close(fd)
# The echo lines share the terminal with the status line, redrawn in place (\r ... ESC[K).
seen = [" ".join(m) for m in re.findall(
    r"t [0-9.]+ forward (\S+) lateral (\S+) yaw_rate (\S+) mode (\w+)", out)]
expected = ["0.0000 0.0000 0.0000 stand", "0.0000 0.0000 0.0000 skate_forward",
            "0.1000 0.0000 0.0000 skate_forward", "0.2000 0.0000 0.0000 skate_forward",
            "0.2000 0.0000 0.0500 skate_forward", "0.0000 0.0000 0.0000 skate_forward",
            "-0.1000 0.0000 0.0000 skate_forward", "0.0000 0.0000 0.0000 skate_forward"]
check(seen == expected, f"keyboard: 2 w up a space s q -> {seen}")

# Keyboard: SIGTERM restores the terminal too.
pid, fd = start_keyboard()
check(wait_raw(fd, True), "keyboard: raw mode before SIGTERM")
os.write(fd, b"w")
time.sleep(0.3)
os.kill(pid, signal.SIGTERM)
out, status = read_until_exit(fd, pid, 15)
check(status == 0, f"keyboard: exit 0 after SIGTERM (got {status})")
check(not raw(fd), "keyboard: the terminal is restored after SIGTERM")
os.close(fd)

if failures:
    sys.exit(1)
