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

import numpy as np

from recording_util import stop_viewer, verify, viewer_binary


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


def orange_in(img):
    """Orange (WARN) pixels in the session log: the left half below the plots. The viewer
    sizes its panels itself (the log's last row measured at 0.73 and at 0.81 of the height in
    two runs alike), so the whole lower half is searched; no plot there is orange."""
    h, w, _ = img.shape
    log = img[int(0.5 * h):int(0.95 * h), : w // 2]
    return int(((log[:, :, 0] > 0.8) & (log[:, :, 1] > 0.4) & (log[:, :, 1] < 0.75) & (log[:, :, 2] < 0.3)).sum())


def headless_viewer(port, *extra):
    """A headless Rerun viewer listening on 127.0.0.1:port (returned once it listens)."""
    import socket

    from recording_util import start_viewer

    viewer = start_viewer(["--headless", *extra, "--bind", "127.0.0.1", "--port", str(port)])
    deadline = time.monotonic() + 60
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
            return viewer
        except OSError:
            if time.monotonic() > deadline:
                stop_viewer(viewer)
                raise AssertionError("the headless viewer did not start")
            time.sleep(0.2)


def assert_four_whole_recordings(d):
    """The session's three FMU recordings and its own, each closed properly."""
    files = sorted(d.glob("debug-*.rrd"))
    assert len(files) == 4, files
    for f in files:
        code, text = verify(f)
        assert code == 0, (f, text)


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
    assert_four_whole_recordings(tmp_path)


def test_a_live_viewer_that_goes_away_leaves_the_session_and_its_files_whole(tmp_path):
    """--connect streams to a viewer beside the files; killing the viewer
    mid-session does not stop or slow the session, and every file closes."""
    from recording_util import free_port

    port = free_port()
    viewer = headless_viewer(port)
    try:
        url = f"rerun+http://127.0.0.1:{port}/proxy"
        script = tmp_path / "s.hsdbg"
        script.write_text("continue\nprint axis.x_table\n")
        t0 = time.monotonic()
        # paced at 4x: the 8 s run takes about 2 s; the viewer dies after 0.8 s
        p = subprocess.Popen([str(viewer_binary()), "debug", "--connect", url, "--realtime", "4",
                              "--script", str(script), "--out", str(tmp_path)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(0.8)
        stop_viewer(viewer)
        out, err = p.communicate(timeout=120)
        wall = time.monotonic() - t0
    finally:
        if viewer.poll() is None:
            stop_viewer(viewer)
    assert p.returncode == 0, out + err
    assert f"streaming to the viewer at {url}" in out
    assert "reached the stop time" in out and "axis.x_table = " in out
    assert wall < 2.0 + 12.0, wall  # the pace, plus at most the flush timeouts
    assert_four_whole_recordings(tmp_path)


def test_a_viewer_that_never_listened_is_named_once(tmp_path):
    from recording_util import free_port

    script = tmp_path / "s.hsdbg"
    script.write_text("step 100\n")
    url = f"rerun+http://127.0.0.1:{free_port()}/proxy"
    r = subprocess.run([str(viewer_binary()), "debug", "--connect", url, "--script", str(script),
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stderr.count(f"no viewer answers at {url}: recording to files only") == 1, r.stderr
    assert_four_whole_recordings(tmp_path)


def test_a_live_viewer_receives_the_session(tmp_path):
    """A headless viewer on a free local port receives a session streamed
    with --connect: its screenshot (asked for through the viewer client)
    shows the plots and the breakpoint hit in the session log."""
    import matplotlib.image as mpimg
    from rerun.experimental import ViewerClient

    from recording_util import free_port

    port = free_port()
    url = f"rerun+http://127.0.0.1:{port}/proxy"
    viewer = headless_viewer(port, "--hide-welcome-screen", "--window-size", "1400x900")
    try:
        client = ViewerClient(url)
        before = tmp_path / "before.png"
        client.save_screenshot(str(before))
        script = tmp_path / "s.hsdbg"
        script.write_text("break when guide.straightness_error < -5 um\ncontinue\n")
        r = subprocess.run([str(viewer_binary()), "debug", "--connect", url, "--script", str(script),
                            "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "Breakpoint 1: guide.straightness_error < -5 um" in r.stdout
        after = tmp_path / "after.png"
        # the viewer takes a moment to ingest and draw, on a loaded machine (software Vulkan,
        # the rest of the suite beside it) once more than a minute: up to 3 minutes
        deadline = time.monotonic() + 180
        while True:
            time.sleep(2)
            client.save_screenshot(str(after))
            time.sleep(1)
            if after.exists() and after.stat().st_size > 0:
                img = mpimg.imread(str(after))[:, :, :3]
                h, w, _ = img.shape
                plots = img[int(0.05 * h):int(0.55 * h), :]
                # drawn: the plots and the log's orange WARN entry (ingested in turn)
                if ((plots.max(axis=2) > 0.3).mean() > 0.02 and orange_in(img) > 20) \
                        or time.monotonic() > deadline:
                    break
    finally:
        stop_viewer(viewer)
    # plots drawn where the empty viewer had none: bright pixels in the plot
    # area, and at least 2 % of it changed from the empty viewer's screenshot
    # (the empty viewer draws its own panels, more or less lit by version)
    empty = mpimg.imread(str(before))[:, :, :3]
    band = lambda im: im[int(0.05 * im.shape[0]):int(0.55 * im.shape[0])]  # noqa: E731
    lit = (band(img).max(axis=2) > 0.3).mean()
    changed = (np.abs(band(img) - band(empty)).max(axis=2) > 0.2).mean() \
        if empty.shape == img.shape else 1.0
    assert lit > 0.02 and changed > 0.02, (lit, changed)
    # the session log (the lower panel) holds the hit as a WARN entry: orange text
    assert orange_in(img) > 20, orange_in(img)
