"""The debugger at a terminal (a pseudo-terminal): the prompt, tab completion
of a variable name, Ctrl-C during a long `continue`, and `quit`, which ends
the session with its recordings closed."""

import fcntl
import os
import pty
import select
import subprocess
import termios
import time

from recording_util import verify, viewer_binary


class Terminal:
    def __init__(self, args, cwd):
        self.master, slave = pty.openpty()
        def controlling_terminal():
            # as a shell would: a session of its own whose terminal is the
            # pty, so Ctrl-C there is a SIGINT to the debugger
            os.setsid()
            fcntl.ioctl(0, termios.TIOCSCTTY, 0)

        self.p = subprocess.Popen(args, stdin=slave, stdout=slave, stderr=slave, cwd=cwd, close_fds=True,
                                  preexec_fn=controlling_terminal)
        os.close(slave)
        self.seen = b""

    def expect(self, text, timeout=60):
        """Read until `text` appears; returns what came before it."""
        end = time.monotonic() + timeout
        want = text.encode()
        while want not in self.seen:
            left = end - time.monotonic()
            if left <= 0:
                raise AssertionError(f"timed out waiting for {text!r}; the terminal shows:\n"
                                     f"{self.seen.decode(errors='replace')}")
            r, _, _ = select.select([self.master], [], [], left)
            if r:
                try:
                    self.seen += os.read(self.master, 65536)
                except OSError:
                    break
        head, _, self.seen = self.seen.partition(want)
        return head.decode(errors="replace")

    def send(self, text):
        os.write(self.master, text.encode())

    def close(self):
        if self.p.poll() is None:
            self.p.kill()
        os.close(self.master)


def test_prompt_completion_interrupt_and_quit(tmp_path):
    t = Terminal([str(viewer_binary()), "debug", "--out", str(tmp_path), "--realtime", "1"], cwd=tmp_path)
    try:
        t.expect("(hsdbg) ")
        # tab completes the only variable starting with axis.x_ta
        t.send("print axis.x_ta\t\r")
        t.expect("axis.x_table = 250.000000 mm")
        t.expect("(hsdbg) ")
        # paced at real time the move takes 8 s; Ctrl-C stops it where it is
        t.send("continue\r")
        time.sleep(1.5)
        t.send("\x03")
        t.expect("interrupted (Ctrl-C) at t = ", timeout=30)
        stopped = float(t.expect(" s"))
        assert 0.5 < stopped < 6.0, stopped
        t.expect("(hsdbg) ")
        # the session goes on from there
        t.send("step 3\r")
        t.expect(f"(step {round(stopped * 1000) + 3})")
        t.send("quit\r")
        assert t.p.wait(timeout=60) == 0
    finally:
        t.close()
    files = sorted(tmp_path.glob("debug-*.rrd"))
    assert len(files) == 4
    for f in files:
        code, text = verify(f)
        assert code == 0, (f, text)
