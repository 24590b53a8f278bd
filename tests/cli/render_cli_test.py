#!/usr/bin/env python3
"""fdphong-render as a user scripts it: flags, exit codes, the --stats JSON keys, bad input.
Usage: render_cli_test.py PATH/TO/fdphong-render BACKEND OUTDIR"""
import json, os, subprocess, sys

render, backend, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
failures = []
checks = 0

def run(*args):
    p = subprocess.run([render, "--backend", backend, "--size", "96x72", "--frames", "1", *args],
                       capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr

def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print("FAILED:", what)

def stats(name, *args):
    path = os.path.join(out, name + ".json")
    png = os.path.join(out, name + ".png")
    rc, o, e = run("--stats", path, "--out", png, *args)
    check(rc == 0, f"{name}: exit {rc}: {e}")
    check(os.path.getsize(png) > 0 if os.path.exists(png) else False, f"{name}: no PNG written")
    return json.load(open(path)) if rc == 0 else {}

required = ["renderer", "backend", "mode", "level", "width", "height", "patches", "patches_culled",
            "patches_whole", "patches_subdivided", "primitives_generated", "frame_ms"]
compared = ["psnr", "rmse", "max_error", "pixels_over_2", "pixels_over_8", "covered_pixels", "crack_pixels"]

# Every mode, with the reference comparison.
phong = stats("phong", "--mode", "phong", "--compare-to", "phong")
check(all(k in phong for k in required + compared), "phong: missing keys " + str([k for k in required + compared if k not in phong]))
check(phong.get("psnr") == 999, "identical images give psnr 999, got %s" % phong.get("psnr"))
check(phong.get("backend") == backend, "backend recorded")
check(phong.get("width") == 96 and phong.get("height") == 72, "--size applied")
gouraud = stats("gouraud", "--mode", "gouraud", "--compare-to", "phong")
sub = stats("subdiv8", "--mode", "subdiv", "--level", "8", "--compare-to", "phong")
check(sub.get("level") == 8 and sub.get("mode") == "subdiv", "level and mode recorded")
check(sub.get("psnr", 0) > gouraud.get("psnr", 999), "subdivision at level 8 beats Gouraud on the default scene")
check(sub.get("crack_pixels", 1) == 0, "no cracks at level 8")
check(sub.get("patches_culled", 0) > 0, "back faces culled by default")
check(sub.get("patches") == sub.get("patches_culled", 0) + sub.get("patches_whole", 0) + sub.get("patches_subdivided", 0),
      "patch kinds add up")
nocull = stats("nocull", "--mode", "subdiv", "--level", "2", "--no-cull")
check(nocull.get("patches_culled_backface", 1) == 0 and nocull.get("cull") is False, "--no-cull")
lattice = stats("lattice", "--mode", "subdiv", "--level", "3", "--pattern", "lattice")
check(lattice.get("pattern") == "lattice", "--pattern lattice recorded")
conventional = stats("conventional", "--mode", "subdiv", "--level", "3", "--conventional", "--compare-to", "phong")
check(conventional.get("conventional") is True and conventional.get("psnr", 0) > 30, "--conventional renders")
adaptive = stats("adaptive", "--mode", "subdiv", "--adaptive", "--error-target", "2", "--compare-to", "phong")
check(adaptive.get("adaptive") is True and adaptive.get("level") == -1 and adaptive.get("error_target") == 2, "--adaptive recorded")
check(adaptive.get("rmse", 99) <= 2.0, "adaptive RMSE %s stays under its error target 2" % adaptive.get("rmse"))
check(adaptive.get("crack_pixels", 1) == 0, "adaptive: no cracks")
withh = stats("htest", "--mode", "subdiv", "--level", "6")
noh = stats("nohtest", "--mode", "subdiv", "--level", "6", "--no-htest")
check(withh.get("patches_whole", 0) > 0 and withh.get("htest") is True, "the H-test leaves some patches whole")
check(noh.get("patches_whole", 1) == 0 and noh.get("htest") is False, "--no-htest subdivides every patch")
check(noh.get("primitives_generated", 0) > withh.get("primitives_generated", 0), "--no-htest generates more triangles")
norec = stats("norecovery", "--mode", "subdiv", "--level", "5", "--no-recovery")
check(norec.get("recovery") is False, "--no-recovery recorded")
for name, args in [("lights", ["--lights", "7"]), ("shininess", ["--shininess", "512"]),
                   ("background", ["--background", "1,0,0"]), ("camera", ["--camera", "90,10,6"]),
                   ("builtin", ["builtin:torus"]), ("nodual", ["--no-dual-space"]), ("noclip", ["--no-clip"]),
                   ("blinn", ["--blinn", "--srgb"]), ("budget", ["--batch-budget", "64", "--level", "6"])]:
    s = stats(name, *args)
    check(bool(s), f"{name} renders")
check(stats("lights0", "--lights", "7").get("lights") == 7, "--lights recorded")
# The same command gives the same image (deterministic lights, camera, material).
a, b = os.path.join(out, "det-a.png"), os.path.join(out, "det-b.png")
run("--out", a); run("--out", b)
check(open(a, "rb").read() == open(b, "rb").read(), "same command, same image")

# Usage errors: exit 2 with a message; never clamped silently.
for bad in (["--level", "0"], ["--level", "65"], ["--level", "-3"], ["--level", "1000"], ["--mode", "flat"],
            ["--size", "0x10"], ["--size", "big"], ["--pattern", "hex"], ["--lights", "17"], ["--shininess", "0"],
            ["--camera", "1,2"], ["--background", "red"], ["--compare-to", "gouraud"], ["--backend", "vulkan"],
            ["--no-such-flag"], ["--adaptive", "--level", "4"], ["--error-target", "2"], ["--adaptive", "--error-target", "0"],
            ["--adaptive", "--pattern", "lattice"], ["--adaptive", "--max-level", "65"], ["--adaptive", "--pixels-per-edge", "0"]):
    rc, o, e = run(*bad)
    check(rc == 2, f"{bad}: expected usage error 2, got {rc}")
    check(len(e.strip()) > 0, f"{bad}: a message on stderr")
rc, o, e = run("--level", "65")
check("65" in e and "1..64" in e, "level message names the value and range: " + e.strip())
# Input errors: exit 1 naming the file.
missing = os.path.join(out, "no-such-model.gltf")
rc, o, e = run(missing)
check(rc == 1 and "no-such-model.gltf" in e, f"missing model: exit {rc}, {e.strip()}")
rc, o, e = run("builtin:nothing")
check(rc == 1 and "builtin:nothing" in e, f"unknown builtin: exit {rc}, {e.strip()}")
rc, o, e = run("model.xyz")
check(rc == 1 and "model.xyz" in e, f"unknown format: exit {rc}")
# A number the loader cannot read is an error naming file, line and token, never a silent 0.
nan_obj = os.path.join(out, "nan-vertex.obj")
with open(nan_obj, "w") as f:
    f.write("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
rc, o, e = run(nan_obj)
check(rc == 1 and 'nan-vertex.obj:2: "nan"' in e, f"OBJ with v nan: exit {rc}, {e.strip()}")
# A glTF field of the wrong value loads with a warning naming the field.
import base64, struct
tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<6f", 0, 0, 1, 0, 0, 1)
gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "buffers": [{"byteLength": len(tri), "uri": "data:application/octet-stream;base64," + base64.b64encode(tri).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": -1}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}]}
bad_gltf = os.path.join(out, "texture-minus-one.gltf")
with open(bad_gltf, "w") as f:
    json.dump(gltf, f)
rc, o, e = run("--out", os.path.join(out, "texture-minus-one.png"), bad_gltf)
check(rc == 0 and "fdphong-render: warning: materials[0].pbrMetallicRoughness.baseColorTexture.index: -1" in e,
      f"glTF with texture index -1: exit {rc}, {e.strip()}")
rc, o, e = subprocess.run([render, "--help"], capture_output=True, text=True).returncode, None, None
check(rc == 0, "--help exits 0")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
