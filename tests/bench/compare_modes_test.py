#!/usr/bin/env python3
"""bench.compare_modes: bench/compare-modes on one builtin mesh, one round, with --baseline the same build.

Checks what its users script against: a JSON entry per mesh with every configuration (PSNR, triangles,
draws, kinds, one frame time per round, their median), the baseline's auto as "auto-baseline" with
exactly auto's PSNR, triangles and kinds (the same build renders the same image), and a line per mesh
plus the baseline's line on stdout. No timing is asserted.
"""
import json
import os
import subprocess
import sys
import tempfile

script, render = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "modes.json")
    done = subprocess.run([sys.executable, script, "--render", render, "--baseline", render, "--rounds", "1",
                           "--json", out, "builtin:sphere"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("compare-modes failed (%d): %s" % (done.returncode, done.stderr))
    lines = done.stdout.strip().splitlines()
    assert len(lines) == 2, lines
    assert lines[0].startswith("builtin:sphere") and "auto/Phong" in lines[0], lines[0]
    assert "baseline auto" in lines[1] and "auto / baseline" in lines[1], lines[1]
    with open(out) as f:
        result = json.load(f)
    r = result["builtin:sphere"]
    expected = {"auto", "phong", "gouraud", "quadratic", "mixed", "adaptive-e1", "adaptive-e2", "L2", "L4", "L8",
                "auto-baseline"}
    assert set(r) == expected, sorted(r)
    for name, v in r.items():
        assert len(v["frame_ms"]) == 1 and v["median_ms"] == v["frame_ms"][0] > 0, (name, v)
        assert v["triangles"] > 0 and v["draws"] > 0, (name, v)
    assert r["phong"]["psnr"] == 999.0, r["phong"]
    for key in ("psnr", "triangles", "kinds", "draws"):
        assert r["auto-baseline"][key] == r["auto"][key], (key, r["auto"][key], r["auto-baseline"][key])
    assert r["L8"]["triangles"] > r["L4"]["triangles"] > r["L2"]["triangles"], r
print("compare-modes: every configuration and the baseline, as expected")
