#!/usr/bin/env python3
"""fdphong-viewer tests. Each case starts its own Xvfb (a free display number, from -displayfd),
runs the viewer against it, and checks the screenshots with pngcheck (fdphong::image).

usage: viewer_test.py CASE VIEWER PNGCHECK OUTDIR
cases: modes views keys bad_model no_display no_gl4 usage
"""
import contextlib
import os
import select
import shutil
import subprocess
import sys
import time

CASE, VIEWER, PNGCHECK, OUT = sys.argv[1:5]
SIZE = (320, 240)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failures.append(what)


def png(*args):
    r = subprocess.run([PNGCHECK, *[str(a) for a in args]], capture_output=True, text=True)
    check(r.returncode == 0, "pngcheck " + " ".join(os.path.basename(str(a)) for a in args) + ": " +
          (r.stdout + r.stderr).strip())


class Xvfb:
    def __init__(self, env_extra=None):
        read_end, write_end = os.pipe()
        self.proc = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-noreset"],
            pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        data = b""
        deadline = time.time() + 20
        while not data.endswith(b"\n") and time.time() < deadline:
            ready, _, _ = select.select([read_end], [], [], 1.0)
            if ready:
                chunk = os.read(read_end, 64)
                if not chunk:
                    break
                data += chunk
        os.close(read_end)
        if not data.strip():
            self.proc.kill()
            raise SystemExit("viewer_test: Xvfb did not start")
        self.display = ":" + data.decode().strip()
        self.env = dict(os.environ, DISPLAY=self.display)
        self.env.pop("WAYLAND_DISPLAY", None)
        self.env.update(env_extra or {})

    def close(self):
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def run_viewer(x, *args, timeout=60):
    r = subprocess.run([VIEWER, *[str(a) for a in args]], env=x.env, capture_output=True, text=True, timeout=timeout)
    sys.stdout.write(r.stdout)
    sys.stdout.write(r.stderr)
    return r


def shot(x, name, *args, frames=3):
    path = os.path.join(OUT, name + ".png")
    r = run_viewer(x, "--frames", frames, "--screenshot", path, "--size", "%dx%d" % SIZE, *args)
    check(r.returncode == 0 and os.path.exists(path), "%s: exit %d, screenshot written" % (name, r.returncode))
    return path


def case_modes():
    with Xvfb() as x:
        phong = shot(x, "phong", "--mode", "phong")
        gouraud = shot(x, "gouraud", "--mode", "gouraud")
        subdiv = shot(x, "subdiv8", "--mode", "subdiv", "--level", 8)
        subdiv16 = shot(x, "subdiv16", "--mode", "subdiv", "--level", 16, "--pattern", "lattice")
        adaptive = shot(x, "adaptive", "--mode", "subdiv", "--adaptive")
        for p in (phong, gouraud, subdiv, subdiv16, adaptive):
            png("size", p, *SIZE)
            png("nonblank", p, 5000)
        png("differ", phong, gouraud, 100)   # coarse meshes: Gouraud loses the highlights
        png("differ", subdiv, gouraud, 50)   # subdivision brings them back...
        png("closer", phong, subdiv, gouraud)  # ...closer to per-pixel Phong
        png("closer", phong, subdiv16, gouraud)
        again = shot(x, "phong-again", "--mode", "phong")
        png("same", phong, again, 0, 0)      # deterministic


def case_views():
    with Xvfb() as x:
        w, h = SIZE
        shaded = shot(x, "gouraud", "--mode", "gouraud")
        phong = shot(x, "phong", "--mode", "phong")
        heat = shot(x, "heatmap-gouraud", "--mode", "gouraud", "--view", "heatmap")
        heat_phong = shot(x, "heatmap-phong", "--mode", "phong", "--view", "heatmap")
        png("differ", heat, shaded, 5000)
        png("differ", heat, heat_phong, 100)  # Phong against itself: no error anywhere
        split = shot(x, "split", "--mode", "gouraud", "--view", "split")
        png("same-region", split, phong, 0, 0, w // 2 - 2, h, 0, 0)      # left of the divider: Phong
        png("same-region", split, shaded, w // 2 + 2, 0, w, h, 0, 0)     # right: the current mode
        png("differ", split, shaded, 50)
        wire = shot(x, "wireframe", "--mode", "subdiv", "--level", 4, "--wireframe")
        plain = shot(x, "subdiv4", "--mode", "subdiv", "--level", 4)
        png("differ", wire, plain, 200)
        ui = shot(x, "with-ui", "--mode", "subdiv", "--level", 4, "--screenshot-ui")
        png("differ", ui, plain, 2000)
        hidpi = shot(x, "ui-scale", "--mode", "subdiv", "--level", 4, "--screenshot-ui", "--ui-scale", 2)
        png("differ", hidpi, ui, 2000)


def wait_for(path, proc, seconds=40):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if os.path.exists(path):
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.1)
    return False


@contextlib.contextmanager
def interactive_viewer(x, *args, stderr=None):
    """The viewer without --frames (it runs until Q), at SIZE with vsync and the panel off; killed
    on the way out if it is still running."""
    proc = subprocess.Popen([VIEWER, "--size", "%dx%d" % SIZE, "--no-vsync", "--no-panel", *args], env=x.env,
                            stderr=stderr)
    try:
        yield proc
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def quit_with_q(x, proc):
    subprocess.run(["xdotool", "key", "q"], env=x.env, timeout=10)
    code = proc.wait(20)
    check(code == 0, "Q quits with exit 0 (got %d)" % code)


def focused_window(x):
    """The viewer's mapped window (--onlyvisible), given the keyboard focus before any key is sent:
    without a window manager a key goes to whatever has the focus."""
    r = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", "^fdphong-viewer"],
                       env=x.env, capture_output=True, text=True, timeout=30)
    window = r.stdout.split()[0] if r.stdout.split() else ""
    check(bool(window), "the viewer window appears (xdotool search)")
    focused = subprocess.run(["xdotool", "windowfocus", "--sync", window], env=x.env, timeout=20)
    check(focused.returncode == 0, "the viewer window takes the keyboard focus")
    return window


def case_keys():
    if not shutil.which("xdotool"):
        raise SystemExit("viewer_test: xdotool is not installed")
    with Xvfb() as x:
        shots = os.path.join(OUT, "keys")
        os.makedirs(shots, exist_ok=True)
        for f in os.listdir(shots):
            os.remove(os.path.join(shots, f))
        with interactive_viewer(x, "--screenshot-dir", shots, "--mode", "subdiv") as proc:
            window = focused_window(x)

            shots_taken = [0]

            def press(keys):
                # Every step waits on the frame it needs, never on wall time: P writes a screenshot
                # at the end of the next frame, so its file proves that a frame has seen the keys
                # (and mouse events) sent before it, however loaded the machine is.
                for k in keys:
                    subprocess.run(["xdotool", "key", k], env=x.env, timeout=10)
                shots_taken[0] += 1
                path = os.path.join(shots, "viewer-%04d.png" % shots_taken[0])
                check(wait_for(path, proc), "keys %s: screenshot %s" % (" ".join(keys), os.path.basename(path)))
                return path

            s1 = press(["p"])          # subdivision (from --mode)
            s2 = press(["1", "p"])     # per-pixel Phong
            s3 = press(["2", "p"])     # Gouraud
            s4 = press(["3", "p"])     # subdivision again
            s5 = press(["e", "p"])     # heatmap
            s6 = press(["e", "w", "p"])  # shaded + wireframe
            # orbit with a left drag across the middle of the window, then R resets the view; a
            # frame (screenshot) after the button goes down and after every move, so the viewer
            # sees the button held across frames whatever the load
            xdo = lambda *a: subprocess.run(["xdotool", *[str(v) for v in a]], env=x.env, timeout=10)
            xdo("mousemove", "--window", window, 100, 120)
            press(["p"])
            xdo("mousedown", 1)
            press(["p"])
            for step in range(1, 6):
                xdo("mousemove", "--window", window, 100 + step * 20, 120 + step * 4)
                press(["p"])
            xdo("mouseup", 1)
            s7 = press(["w", "p"])  # wireframe off: as s4 but orbited
            s8 = press(["r", "p"])
            png("differ", s7, s4, 500)
            png("same", s8, s4, 0, 0)
            png("differ", s1, s2, 20)
            png("differ", s2, s3, 100)
            png("same", s1, s4, 0, 0)
            png("differ", s4, s5, 5000)
            png("differ", s4, s6, 200)
            # resizable: a screenshot after the resize has the new framebuffer size; the resize is
            # an X event the viewer handles in some frame, so wait for the first such screenshot
            xdo("windowsize", window, 400, 260)
            s9 = None
            for attempt in range(40):
                s9 = press(["p"])
                if subprocess.run([PNGCHECK, "size", s9, "400", "260"], capture_output=True).returncode == 0:
                    break
            png("size", s9, 400, 260)
            png("nonblank", s9, 5000)
            quit_with_q(x, proc)


def case_hot_reload():
    # The viewer's shader watcher: an edit of a shader in --shader-dir shows in a later frame, a
    # broken edit is reported with file:line and the viewer keeps running, and restoring the file
    # brings back the original image bit for bit. Every step waits on screenshots (frames), the
    # watcher's own half-second poll included, never on a fixed sleep.
    if not shutil.which("xdotool"):
        raise SystemExit("viewer_test: xdotool is not installed")
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shaders")
    shaders = os.path.join(OUT, "shaders")
    shutil.rmtree(shaders, ignore_errors=True)
    shutil.copytree(source, shaders)
    frag = os.path.join(shaders, "colour.frag")
    original = open(frag).read()
    shots = os.path.join(OUT, "reload")
    shutil.rmtree(shots, ignore_errors=True)
    os.makedirs(shots)
    err_path = os.path.join(OUT, "reload-stderr.txt")
    with Xvfb() as x, open(err_path, "w") as err:
        with interactive_viewer(x, "--screenshot-dir", shots, "--mode", "gouraud", "--shader-dir", shaders,
                                stderr=err) as proc:
            window = focused_window(x)
            taken = [0]

            def screenshot():
                subprocess.run(["xdotool", "key", "p"], env=x.env, timeout=10)
                taken[0] += 1
                path = os.path.join(shots, "viewer-%04d.png" % taken[0])
                check(wait_for(path, proc), "screenshot %s" % os.path.basename(path))
                return path

            def until(predicate, what, attempts=300):
                for _ in range(attempts):
                    path = screenshot()
                    if predicate(path):
                        return path
                check(False, what)
                return path

            def differs(a, b, n):
                return subprocess.run([PNGCHECK, "differ", a, b, str(n)], capture_output=True).returncode == 0

            def same(a, b):
                return subprocess.run([PNGCHECK, "same", a, b, "0", "0"], capture_output=True).returncode == 0

            before = screenshot()
            with open(frag, "w") as f:
                f.write(original.replace("fdphongColour = fdphongCombine(vDiffuse, vSpecular, vTexCoord);",
                                         "fdphongColour = vec4(0.0, 1.0, 0.0, 1.0);"))
            green = until(lambda p: differs(p, before, 5000), "an edit of colour.frag shows up (flat green)")
            with open(frag, "w") as f:
                f.write(original.replace("void main() {", "void main() { this is not GLSL;"))

            def reported():
                err.flush()
                return "colour.frag:" in open(err_path).read()
            until(lambda p: reported(), "a broken colour.frag is reported with file:line")
            check(proc.poll() is None, "the viewer keeps running after a broken shader")
            with open(frag, "w") as f:
                f.write(original)
            restored = until(lambda p: same(p, before), "restoring colour.frag brings back the original image")
            png("same", restored, before, 0, 0)
            png("differ", green, before, 5000)
            quit_with_q(x, proc)
    print(open(err_path).read())


def case_bad_model():
    bad = os.path.join(OUT, "bad.gltf")
    with open(bad, "w") as f:
        f.write("{ this is not glTF")
    with Xvfb() as x:
        base = shot(x, "baseline", frames=4)
        path = os.path.join(OUT, "after-bad.png")
        r = run_viewer(x, "--frames", 4, "--screenshot", path, "--size", "%dx%d" % SIZE, "--model-after", 2, bad)
        check(r.returncode == 0, "a bad model dropped at frame 2 does not end the viewer (exit %d)" % r.returncode)
        check("cannot load" in r.stderr and "bad.gltf" in r.stderr, "the load error names the file")
        check(os.path.exists(path), "the viewer goes on rendering after the failed load")
        png("same", base, path, 0, 0)  # the previous scene is kept
        missing = os.path.join(OUT, "no-such-model.obj")
        path2 = os.path.join(OUT, "missing-on-command-line.png")
        r = run_viewer(x, missing, "--frames", 3, "--screenshot", path2, "--size", "%dx%d" % SIZE)
        check(r.returncode == 0 and "no-such-model.obj" in r.stderr,
              "a missing model on the command line: error shown, default scene (exit %d)" % r.returncode)
        png("same", base, path2, 0, 0)
        good = shot(x, "after-good", "--model-after", 2, "builtin:torus", frames=4)
        png("differ", good, base, 1000)  # --model-after does load a good model


def case_no_display():
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    r = subprocess.run([VIEWER, "--frames", "1"], env=env, capture_output=True, text=True, timeout=30)
    print(r.stderr)
    check(r.returncode == 1, "no display: exit 1 (got %d)" % r.returncode)
    check("display" in r.stderr and "fdphong-render" in r.stderr, "no display: the message points at fdphong-render")


def case_no_gl4():
    with Xvfb({"MESA_GL_VERSION_OVERRIDE": "3.3", "MESA_GLSL_VERSION_OVERRIDE": "330"}) as x:
        r = run_viewer(x, "--frames", 1)
        check(r.returncode == 1, "GL 3.3 only: exit 1 (got %d)" % r.returncode)
        check("OpenGL 4.0" in r.stderr and "fdphong-render" in r.stderr, "GL 3.3 only: the message points at fdphong-render")


def case_usage():
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # none of these may need a display
    for args, code in ((["--help"], 0), (["--mode", "bogus"], 2), (["--level", "0"], 2), (["--size", "10x10"], 2),
                       (["--screenshot", "x.png"], 2), (["--model-after", "x", "y.obj"], 2), (["--view", "nope"], 2)):
        r = subprocess.run([VIEWER, *args], env=env, capture_output=True, text=True, timeout=30)
        check(r.returncode == code, "%s: exit %d (got %d)" % (" ".join(args), code, r.returncode))
        if code == 2:
            check("fdphong-viewer" in r.stderr or "--help" in r.stderr, "%s: message on stderr" % " ".join(args))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    start = time.time()
    globals()["case_" + CASE]()
    print("%s: %.1f s, %d failure(s)" % (CASE, time.time() - start, len(failures)))
    sys.exit(1 if failures else 0)
