#!/usr/bin/env python3
"""fdphong-render as a user scripts it: every flag's effect on the image and the --stats JSON, exit codes,
bad input.
Usage: render_cli_test.py PATH/TO/fdphong-render BACKEND OUTDIR

Each check asserts what a flag does, not only that the command exits 0: the pixels of the PNG (read here
with zlib + struct) or a count in the JSON that follows from the flag. Every threshold says what it was
measured at (96x72, builtin:spheres unless named, llvmpipe 22.3.6 / LLVM 15, the same on egl and osmesa)
and why the margin is what it is. Every output file is deleted before the command that writes it, so a
stale file can never pass, and every command's exit code is checked."""
import base64, json, math, os, struct, subprocess, sys, time, zlib

render, backend, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
W, H = 96, 72
failures = []
checks = 0
started = time.monotonic()


def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print("FAILED:", what)
    return condition


class Broken(Exception):
    """A section cannot go on (a command failed, an image is missing or of another size)."""


def section(fn):
    """Runs one group of checks; an exception ends that group as one failure, never the script."""
    try:
        fn()
    except Exception as ex:  # a missing key, a None image, a Broken: the group failed
        check(False, f"{fn.__name__}: {type(ex).__name__}: {ex}")
    return fn


def remove(path):
    if os.path.lexists(path):
        os.remove(path)
    if os.path.lexists(path):
        raise Broken(f"cannot remove the old {path}")


def run(*args, clear=()):
    """fdphong-render with --backend, --size 96x72 and --frames 1 added unless args give their own (the
    tool rejects an option given twice, so a bad --size must not be hidden behind the default one).
    Deletes the files in `clear` first."""
    for path in clear:
        remove(path)
    cmd = [render]
    if "--backend" not in args:
        cmd += ["--backend", backend]
    if "--size" not in args:
        cmd += ["--size", f"{W}x{H}"]
    if "--frames" not in args:
        cmd += ["--frames", "1"]
    p = subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


# ---- PNG reading (what fdphong writes: 8-bit RGBA or RGB, zlib, filter method 0, no interlace) ----
class Image:
    def __init__(self, width, height, pixels):
        self.width, self.height, self.pixels = width, height, pixels  # pixels: (r, g, b, a) row by row

    def at(self, x, y):
        return self.pixels[y * self.width + x]

    def corners(self):
        return [self.at(0, 0), self.at(self.width - 1, 0), self.at(0, self.height - 1),
                self.at(self.width - 1, self.height - 1)]


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Broken(f"{path}: not a PNG signature")
    pos, header, idat, ended = 8, None, b"", False
    while pos + 12 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            raise Broken(f"{path}: CRC mismatch in {kind!r}")
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            ended = True
            break
    if header is None or not ended:
        raise Broken(f"{path}: no IHDR or no IEND")
    width, height, depth, colour, compression, filtering, interlace = header
    if depth != 8 or colour not in (2, 6) or compression != 0 or filtering != 0 or interlace != 0:
        raise Broken(f"{path}: unsupported PNG header {header} (want 8-bit RGB/RGBA, not interlaced)")
    bpp = 4 if colour == 6 else 3
    stride = width * bpp
    raw = zlib.decompress(idat)
    if len(raw) != height * (stride + 1):
        raise Broken(f"{path}: {len(raw)} bytes of image data for {width}x{height}")
    pixels, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        if kind > 4:
            raise Broken(f"{path}: row {y} has filter type {kind}")
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up = previous[i]
            up_left = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                pa, pb, pc = abs(up - up_left), abs(left - up_left), abs(left + up - 2 * up_left)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else up_left)) & 255
        for x in range(width):
            px = tuple(line[x * bpp:(x + 1) * bpp])
            pixels.append(px if bpp == 4 else px + (255,))
        previous = line
    return Image(width, height, pixels)


def render_image(name, *args, size=None):
    """Renders NAME.png and NAME.json (both deleted first); checks the exit code, that both were written,
    and that the PNG is the size asked for. Returns (Image, stats); raises Broken when it cannot."""
    png, path = os.path.join(out, name + ".png"), os.path.join(out, name + ".json")
    extra = ["--size", f"{size[0]}x{size[1]}"] if size else []
    rc, o, e = run("--stats", path, "--out", png, *extra, *args, clear=(png, path))
    if not check(rc == 0, f"{name}: exit {rc}: {e.strip()}"):
        raise Broken(f"{name}: exit {rc}")
    if not check(os.path.exists(png) and os.path.exists(path), f"{name}: PNG or JSON not written"):
        raise Broken(f"{name}: no output")
    image, stats = read_png(png), json.load(open(path))
    want = size or (W, H)
    check((image.width, image.height) == want, f"{name}: PNG is {image.width}x{image.height}, asked for {want}")
    check((stats["width"], stats["height"]) == want, f"{name}: JSON size {stats['width']}x{stats['height']}")
    return image, stats


def same_size(a, b, what):
    if not check((a.width, a.height) == (b.width, b.height),
                 f"{what}: images of different sizes {a.width}x{a.height} and {b.width}x{b.height}"):
        raise Broken(f"{what}: sizes differ")


def differing(a, b, what, tolerance=0):
    """Pixels where some channel differs by more than `tolerance`; two sizes are a failure, never 0."""
    same_size(a, b, what)
    return sum(1 for p, q in zip(a.pixels, b.pixels) if max(abs(u - v) for u, v in zip(p, q)) > tolerance)


def max_difference(a, b, what):
    same_size(a, b, what)
    return max(max(abs(u - v) for u, v in zip(p, q)) for p, q in zip(a.pixels, b.pixels))


def covered(image, background):
    """Per pixel: does geometry cover it (its colour is not the background's)? Alpha is 255 everywhere."""
    return [p[:3] != background for p in image.pixels]


def mean_covered(image, mask):
    """Mean of (R+G+B)/3 over the pixels in mask."""
    values = [sum(p[:3]) / 3 for p, m in zip(image.pixels, mask) if m]
    if not values:
        raise Broken("no covered pixels")
    return sum(values) / len(values)


def highlight_area(image, baseline, what):
    """Pixels brighter than `baseline` (the same view at shininess 1024, whose lobe is almost a point) by
    more than 8 in some channel: where a specular highlight shows."""
    same_size(image, baseline, what)
    return sum(1 for p, q in zip(image.pixels, baseline.pixels) if max(u - v for u, v in zip(p[:3], q[:3])) > 8)


def expected_colour(rgb):
    return tuple(round(255 * c) for c in rgb)


def near(colour, want, tolerance=1):
    return all(abs(u - v) <= tolerance for u, v in zip(colour[:3], want))


DEFAULT_BG = expected_colour((0.1, 0.1, 0.12))  # the tool's default --background: 26, 26, 31


def lattice_per_patch(level):
    return 2 * level * level  # an L x L quad lattice, two triangles per cell


def native_per_patch(level):
    # GL's triangle domain at equal inner/outer level L (equal_spacing): rings of 6L-6 triangles, L
    # dropping by 2 per ring, down to one triangle (odd L) or a point (even L): 3L^2/2, (3L^2-1)/2 for odd L.
    return 3 * level * level // 2 if level % 2 == 0 else (3 * level * level - 1) // 2


# A scene of two coincident squares in z = 0 with different normals (so different colours) and the two
# other diagonals: every covered pixel is a depth tie, and the winner is decided by the last bits of the
# depth of the generated vertices. Whatever changes how a generated vertex's clip position is computed
# (dual space, edge recovery) changes the winners; a level-1 patch has no generated vertices.
ZFIGHT_OBJ = os.path.join(out, "zfight.obj")
with open(ZFIGHT_OBJ, "w") as f:
    f.write("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nvn 0.6 0 0.8\n"
            "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\nf 2//2 3//2 4//2\nf 2//2 4//2 1//2\n")

required = ["renderer", "backend", "mode", "level", "width", "height", "patches", "patches_culled",
            "patches_whole", "patches_subdivided", "primitives_generated", "frame_ms"]
compared = ["psnr", "rmse", "max_error", "pixels_over_2", "pixels_over_8", "covered_pixels", "crack_pixels"]
images = {}


@section
def modes_and_keys():
    phong_img, phong = render_image("phong", "--mode", "phong", "--compare-to", "phong")
    images["default-phong"] = phong_img
    check(all(k in phong for k in required + compared), "phong: missing keys " + str([k for k in required + compared if k not in phong]))
    check(phong["psnr"] == 999, "identical images give psnr 999, got %s" % phong["psnr"])
    check(phong["backend"] == backend, "backend recorded")  # llvmpipe on both: nothing else tells them apart
    check(phong["width"] == W and phong["height"] == H, "--size applied")
    # --size: the PNG has the size asked for (render_image checks the header), not only the JSON.
    render_image("size64x48", "--mode", "phong", size=(64, 48))
    # Metrics appear only when a comparison was asked for.
    plain_img, plain = render_image("plain")
    images["default"] = plain_img
    check(not any(k in plain for k in compared), "no --compare-to: no error metrics " + str([k for k in compared if k in plain]))
    gouraud_img, gouraud = render_image("gouraud", "--mode", "gouraud", "--compare-to", "phong")
    # --no-clusters: the patch counts below are the control stage's, every triangle a patch (the
    # cluster tier's own counts are checked in cluster_tier()).
    sub_img, sub = render_image("subdiv8", "--mode", "subdiv", "--level", "8", "--compare-to", "phong", "--no-clusters")
    check(sub["level"] == 8 and sub["mode"] == "subdiv", "level and mode recorded")
    # --mode: phong and gouraud draw the input triangles, no tessellation at all: zero evaluation
    # invocations and exactly the model's triangles (488), no patch counts; subdiv evaluates vertices.
    for name, s in (("phong", phong), ("gouraud", gouraud)):
        check(s["evaluation_invocations"] == 0, f"{name}: evaluation invocations {s['evaluation_invocations']}, want 0")
        check(s["primitives_generated"] == s["triangles"] > 0,
              f"{name}: primitives {s['primitives_generated']} != triangles {s['triangles']}")
        check(s["patch_counts_measured"] is False and s["patches_culled"] == 0, f"{name}: no patch counts")
    check(sub["evaluation_invocations"] > 0 and sub["primitives_generated"] > sub["triangles"],
          f"subdiv: {sub['evaluation_invocations']} evaluations, {sub['primitives_generated']} primitives "
          f"from {sub['triangles']} triangles")
    # Gouraud vs Phong: measured 1307 pixels differ (250 by more than 8); 600 is under half of that.
    n = differing(phong_img, gouraud_img, "phong vs gouraud")
    check(n >= 600, f"--mode gouraud vs phong: {n} pixels differ, want >= 600 (measured 1307)")
    check(gouraud["psnr"] < 999, "gouraud is not per-pixel Phong")
    check(sub["psnr"] > gouraud["psnr"], "subdivision at level 8 beats Gouraud on the default scene")
    check(sub["crack_pixels"] == 0, "no cracks at level 8")
    check(sub["patches_culled"] > 0, "back faces culled by default")
    check(sub["patches"] == sub["patches_culled"] + sub["patches_whole"] + sub["patches_subdivided"], "patch kinds add up")
    check(sub["patches"] == sub["triangles"], "one patch per input triangle")


@section
def rivals():
    # --mode mixed / quadratic: the paper's rivals on the default scene (builtin:spheres, coarse,
    # sharp highlights). Both must beat Gouraud by 3 dB; mixed reports what it shaded per pixel
    # (its clusters of small triangles whole, the rest tested per triangle), quadratic generates
    # nothing (one output triangle per visible input triangle).
    _, gouraud = render_image("rival-gouraud", "--mode", "gouraud", "--compare-to", "phong")
    mixed_img, mixed = render_image("mixed", "--mode", "mixed", "--compare-to", "phong")
    _, per_triangle = render_image("mixed-no-clusters", "--mode", "mixed", "--no-clusters", "--compare-to", "phong")
    quad_img, quad = render_image("quadratic", "--mode", "quadratic", "--compare-to", "phong")
    check(mixed["mode"] == "mixed" and quad["mode"] == "quadratic", "mode recorded")
    for name, s in (("mixed", mixed), ("mixed --no-clusters", per_triangle), ("quadratic", quad)):
        check(s["psnr"] >= gouraud["psnr"] + 3, f"{name}: {s['psnr']:.2f} dB, Gouraud {gouraud['psnr']:.2f}: want +3 dB")
        check(s["evaluation_invocations"] == 0, f"{name}: no tessellation")
    check(per_triangle["triangles_per_pixel"] > 0 and per_triangle["triangles_per_vertex"] > 0,
          f"mixed per triangle: {per_triangle['triangles_per_pixel']} per pixel, "
          f"{per_triangle['triangles_per_vertex']} per vertex (want both)")
    check(per_triangle["triangles_per_pixel"] + per_triangle["triangles_per_vertex"] <= per_triangle["triangles"],
          "mixed: no triangle counted twice")
    check(mixed["triangles_per_pixel"] + mixed["triangles_per_vertex"] > 0, "mixed with clusters counts its triangles")
    check(quad["triangles_per_pixel"] == 0 and quad["primitives_generated"] <= quad["triangles"],
          f"quadratic: {quad['primitives_generated']} primitives from {quad['triangles']} triangles")
    check(differing(mixed_img, quad_img, "mixed vs quadratic") > 0, "mixed and quadratic render different images")


@section
def pattern_counts():
    # --pattern and --level through the primitive counts: with nothing culled (--no-cull, --no-clip; the
    # default camera frames the whole scene, checked below) and no H-test, every patch is tessellated at
    # the level, so primitives = patches * per-patch count exactly (measured equal for L = 1..16).
    for pattern, per_patch, levels in (("lattice", lattice_per_patch, (1, 2, 3, 5)),
                                       ("native", native_per_patch, (1, 2, 3, 4, 6))):
        for level in levels:
            _, s = render_image(f"{pattern}{level}", "--mode", "subdiv", "--pattern", pattern, "--level", str(level),
                                "--no-cull", "--no-clip", "--no-htest", "--no-clusters")
            check(s["pattern"] == pattern and s["level"] == level, f"{pattern} {level} recorded")
            check(s["patches_culled"] == 0, f"{pattern} {level}: {s['patches_culled']} culled with --no-cull --no-clip")
            want = s["patches"] * per_patch(s["level"])
            check(s["primitives_generated"] == want,
                  f"{pattern} level {level}: {s['primitives_generated']} primitives, want {s['patches']} patches * {per_patch(level)}")
    # Culled patches generate nothing: with default culling, the lattice (which never leaves a patch
    # whole; measured 0 whole) makes 2L^2 per patch that is not culled (measured 243 kept * 32 = 7776).
    _, s = render_image("lattice4", "--mode", "subdiv", "--pattern", "lattice", "--level", "4", "--no-clusters")
    check(s["pattern"] == "lattice", "--pattern lattice recorded")
    check(s["patches_culled"] > 0 and s["primitives_generated"] == (s["patches"] - s["patches_culled"]) * lattice_per_patch(4),
          f"lattice 4 culled: {s['primitives_generated']} primitives, {s['patches'] - s['patches_culled']} patches kept")
    _, s = render_image("native4-nohtest", "--mode", "subdiv", "--level", "4", "--no-htest", "--no-clusters")
    check(s["patches_culled"] > 0 and s["primitives_generated"] == (s["patches"] - s["patches_culled"]) * native_per_patch(4),
          f"native 4 culled: {s['primitives_generated']} primitives, {s['patches'] - s['patches_culled']} patches kept")


@section
def cluster_tier():
    # The cluster tier is on by default: the default scene's clusters are culled, plain or patches
    # (the three add up to the clusters meshoptimizer made: the same for every run of one scene),
    # only patch clusters' triangles reach the patch path, and the image equals --no-clusters' within
    # what the tier promises (the same covered pixels; PSNR against Phong within 0.1 dB).
    on_img, on = render_image("clusters-on", "--mode", "subdiv", "--level", "8", "--compare-to", "phong")
    off_img, off = render_image("clusters-off", "--mode", "subdiv", "--level", "8", "--compare-to", "phong",
                                "--no-clusters")
    check(on["clusters"] is True and off["clusters"] is False, "clusters recorded")
    total = on["clusters_culled"] + on["clusters_plain"] + on["clusters_patch"]
    check(total > 0 and off["clusters_culled"] + off["clusters_plain"] + off["clusters_patch"] == 0,
          f"cluster counts {on['clusters_culled']}/{on['clusters_plain']}/{on['clusters_patch']} (off: all 0)")
    check(on["patches"] <= off["patches"] == off["triangles"], f"patches {on['patches']} with the tier, {off['patches']} without")
    check(on["patches"] == on["patches_culled"] + on["patches_whole"] + on["patches_subdivided"], "patch kinds add up")
    check(on["covered_pixels"] == off["covered_pixels"], "the tier covers the same pixels")
    check(on["psnr"] >= off["psnr"] - 0.1, f"PSNR {on['psnr']:.2f} dB with the tier, {off['psnr']:.2f} without")
    _, level1 = render_image("clusters-level1", "--mode", "subdiv", "--level", "1")
    check(level1["clusters_patch"] == 0 and level1["patches"] == 0 and level1["evaluation_invocations"] == 0,
          "uniform level 1: every cluster plain or culled, nothing tessellated")


@section
def background():
    # --background: the four corners (no geometry there at the default camera) are round(255*c) +- 1.
    default = images["default"]
    check(all(near(c, DEFAULT_BG) for c in default.corners()), f"default background {default.corners()}, want {DEFAULT_BG}")
    red, _ = render_image("background-red", "--background", "1,0,0")
    check(all(near(c, (255, 0, 0)) for c in red.corners()), f"--background 1,0,0: corners {red.corners()}")
    mix, _ = render_image("background-mix", "--background", "0.25,0.5,0.75")
    want = expected_colour((0.25, 0.5, 0.75))
    check(all(near(c, want) for c in mix.corners()), f"--background 0.25,0.5,0.75: corners {mix.corners()}, want {want}")
    # The background colour changes the background and nothing else: the pixels that differ between the
    # two are exactly the ones geometry does not cover (measured 4826 = 6912 - 2086 covered).
    uncovered = covered(default, DEFAULT_BG).count(False)
    n = differing(red, mix, "background red vs mix")
    check(n == uncovered and uncovered > W * H // 2, f"--background changes {n} pixels, want the {uncovered} uncovered ones")


@section
def camera():
    # --camera moves the silhouette. Coverage = pixels not of the background colour.
    a, _ = render_image("camera-0-20-6", "--camera", "0,20,6")
    a2, _ = render_image("camera-0-20-6-again", "--camera", "0,20,6")
    b, _ = render_image("camera-90-10-6", "--camera", "90,10,6")
    far, _ = render_image("camera-0-20-12", "--camera", "0,20,12")
    n = differing(a, a2, "same camera twice")
    check(n == 0, f"the same camera twice: {n} pixels differ, want 0")
    ca, cb, cfar = covered(a, DEFAULT_BG), covered(b, DEFAULT_BG), covered(far, DEFAULT_BG)
    moved = sum(p != q for p, q in zip(ca, cb))
    # Azimuth 0 -> 90: measured 807 pixels change coverage (4148 vs 3591 covered); 400 is half of that.
    check(moved >= 400, f"--camera azimuth 0 vs 90: coverage differs in {moved} pixels, want >= 400 (measured 807)")
    # Twice the distance: the projected area falls about 4x (measured 4148 -> 1021, ratio 0.246);
    # perspective and pixel edges keep it near, not at, 1/4, hence 0.15..0.35.
    ratio = sum(cfar) / max(1, sum(ca))
    check(0.15 <= ratio <= 0.35, f"--camera distance 6 -> 12: coverage ratio {ratio:.3f}, want ~1/4 (measured 0.246)")


@section
def shininess():
    shots = {s: render_image(f"shininess{s}", "--shininess", str(s)) for s in (4, 64, 256, 1024)}
    base = shots[1024][0]
    area = {s: highlight_area(shots[s][0], base, f"shininess {s}") for s in (4, 64, 256)}
    # A larger exponent narrows the lobe: highlight area measured 819 (4), 115 (64), 26 (256) pixels.
    # Each step is a factor of 4 or more; asking only for a strict decrease and 400 at shininess 4
    # (half the measured) leaves room for any lighting change that keeps the physics.
    check(area[4] >= 400 and area[4] > area[64] > area[256],
          f"--shininess: highlight areas {area}, want decreasing, >= 400 at 4 (measured 819, 115, 26)")
    n = differing(shots[4][0], shots[256][0], "shininess 4 vs 256")
    check(n >= 800, f"--shininess 4 vs 256: {n} pixels differ, want >= 800 (measured 1758)")
    # The H-test uses the exponent: a narrower highlight fits in fewer patches (measured 205 -> 60).
    sub4, sub256 = shots[4][1]["patches_subdivided"], shots[256][1]["patches_subdivided"]
    check(sub4 > sub256, f"--shininess: {sub4} patches subdivided at 4, {sub256} at 256, want fewer at 256")
    images["shininess1024"] = base


@section
def blinn_and_srgb():
    default = images["default"]
    mask = covered(default, DEFAULT_BG)
    blinn, _ = render_image("blinn", "--blinn")
    n = differing(default, blinn, "blinn vs phong")
    # Measured 374 pixels differ (113 by more than 8), all in and around highlights; 180 is under half.
    check(n >= 180, f"--blinn vs Phong: {n} pixels differ, want >= 180 (measured 374)")
    # The half vector's angle to the normal is half the reflection vector's angle to the eye, so at one
    # exponent Blinn's highlight is wider: measured 151 vs 70 pixels; 1.5x leaves a third of that margin.
    a_phong = highlight_area(default, images["shininess1024"], "phong highlight")
    a_blinn = highlight_area(blinn, images["shininess1024"], "blinn highlight")
    check(a_blinn >= 1.5 * a_phong > 0, f"--blinn highlight {a_blinn} pixels vs Phong {a_phong}, want >= 1.5x (measured 151 vs 70)")

    srgb, _ = render_image("srgb", "--srgb")
    n = differing(default, srgb, "srgb vs linear")
    # Measured: every covered pixel (2086 of 2086) differs; 90% of them leaves room for dark pixels.
    check(n >= 0.9 * mask.count(True), f"--srgb: {n} pixels differ of {mask.count(True)} covered, want >= 90%")
    m_lin, m_srgb = mean_covered(default, mask), mean_covered(srgb, mask)
    # Mid-tones rise: mean over covered pixels measured 98.0 -> 160.0; +30 is half of the rise.
    check(m_srgb >= m_lin + 30, f"--srgb: mean over covered {m_lin:.1f} -> {m_srgb:.1f}, want +30 (measured +62)")
    worst, rise = 0.0, []
    for p, q, m in zip(default.pixels, srgb.pixels, mask):
        if not m:
            continue
        for lin, enc in zip(p[:3], q[:3]):
            x = lin / 255
            model = 255 * (12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055)
            if lin >= 32:
                worst = max(worst, abs(enc - model))
            if 64 <= lin <= 192:
                rise.append(enc - lin)
    # Each channel is the sRGB encoding of the linear one: for linear >= 32 the error is at most the output's
    # rounding (0.5) plus the linear value's rounding times the curve's slope (<= 1.47 there): 1.24;
    # measured 1.03. Below 32 the slope (up to 12.92) magnifies the linear image's rounding too much.
    check(worst <= 1.5, f"--srgb: covered channels off the sRGB curve by up to {worst:.2f}, want <= 1.5 (measured 1.03)")
    # Every mid-tone channel (64..192) rises: measured at least +33 (mean +67) over 4405 channels.
    check(len(rise) > 1000 and min(rise) >= 20, f"--srgb: mid-tone rise min {min(rise) if rise else None} over {len(rise)}, want >= 20")
    both, _ = render_image("blinn-srgb", "--blinn", "--srgb")
    n = differing(both, srgb, "blinn+srgb vs srgb")
    check(n >= 180, f"--blinn --srgb vs --srgb: {n} pixels differ, want >= 180 (measured 356)")


@section
def dual_space():
    # Dual space forward-differences the clip position instead of projecting each generated vertex: the
    # same positions up to float rounding. On the default scene that rounding decides no pixel (measured
    # 0 differing pixels at levels 2..64 here; at most 4 pixels, by 1/255, at 800x600), so the image must
    # stay within 1/255 and at most 4 pixels may differ at all.
    for level in ("4", "8"):
        a, sa = render_image(f"dual{level}", "--level", level)
        b, sb = render_image(f"nodual{level}", "--level", level, "--no-dual-space")
        check(sa["dual_space"] is True and sb["dual_space"] is False, "--no-dual-space recorded")
        n, worst = differing(a, b, "dual vs single space"), max_difference(a, b, "dual vs single space")
        check(n <= 4 and worst <= 1, f"--no-dual-space level {level}: {n} pixels differ, by up to {worst}; want <= 4 by <= 1")
    # The flag's own effect shows where depth is a tie: on the z-fight scene the winners follow the last
    # bits of each generated vertex's depth. The same command twice is identical (measured 0), so a
    # difference is the flag's; single space changes 1410 of the 3108 covered pixels at level 4 (700 is
    # half of that); at level 1 there are no generated vertices and both must agree (measured 0).
    a, _ = render_image("zfight-dual", "--level", "4", ZFIGHT_OBJ)
    a2, _ = render_image("zfight-dual-again", "--level", "4", ZFIGHT_OBJ)
    b, _ = render_image("zfight-single", "--level", "4", "--no-dual-space", ZFIGHT_OBJ)
    check(differing(a, a2, "z-fight twice") == 0, "z-fight scene: the same command twice gives the same image")
    n = differing(a, b, "z-fight dual vs single")
    check(n >= 700, f"--no-dual-space on the z-fight scene: {n} pixels differ, want >= 700 (measured 1410)")
    one, _ = render_image("zfight-dual-1", "--level", "1", ZFIGHT_OBJ)
    one_single, _ = render_image("zfight-single-1", "--level", "1", "--no-dual-space", ZFIGHT_OBJ)
    n = differing(one, one_single, "z-fight level 1")
    check(n == 0, f"--no-dual-space at level 1 (corners only): {n} pixels differ, want 0")


@section
def recovery():
    _, s = render_image("norecovery", "--mode", "subdiv", "--level", "5", "--no-recovery")
    check(s["recovery"] is False, "--no-recovery recorded")
    # Without recovery, edge vertices are forward-differenced from the patch's first corner instead of
    # from the edge's endpoints: other last bits, so other depth-tie winners on the z-fight scene.
    # Measured 757 of 3108 covered pixels at level 5; 350 is under half.
    a, _ = render_image("zfight-recovery-5", "--level", "5", ZFIGHT_OBJ)
    b, _ = render_image("zfight-norecovery-5", "--level", "5", "--no-recovery", ZFIGHT_OBJ)
    n = differing(a, b, "recovery vs none")
    check(n >= 350, f"--no-recovery on the z-fight scene: {n} pixels differ, want >= 350 (measured 757)")


@section
def clip_and_cull():
    # At the default camera the whole scene is in view: nothing is culled by the frustum.
    _, s = render_image("inview", "--no-cull")
    check(s["patches_culled_frustum"] == 0, f"default camera: {s['patches_culled_frustum']} patches outside the frustum")
    _, nocull2 = render_image("nocull", "--mode", "subdiv", "--level", "2", "--no-cull")
    check(nocull2["patches_culled_backface"] == 0 and nocull2["cull"] is False, "--no-cull")
    # Close up (azimuth 30, elevation 10, distance 2.5) part of the scene is off-screen: measured 261 of
    # the 332 border pixels covered, 42 patches culled by the frustum, 277 as back faces.
    near_args = ("--camera", "30,10,2.5", "--level", "4")
    a, sa = render_image("close", *near_args)
    border = [(x, y) for y in range(H) for x in range(W) if x in (0, W - 1) or y in (0, H - 1)]
    on_border = sum(a.at(x, y)[:3] != DEFAULT_BG for x, y in border)
    check(on_border > 0, "close camera: the scene reaches the image border")
    check(sa["patches_culled_frustum"] > 0 and sa["clip"] is True,
          f"close camera: {sa['patches_culled_frustum']} patches culled by the frustum, want > 0 (measured 42)")
    b, sb = render_image("close-noclip", *near_args, "--no-clip")
    check(sb["patches_culled_frustum"] == 0 and sb["clip"] is False,
          f"--no-clip: {sb['patches_culled_frustum']} patches culled by the frustum, want 0")
    # The patches no longer culled are drawn (measured 1177 -> 1519 primitives) and clipped by GL, so the
    # image is unchanged (measured 0 differing pixels): pre-clipping only saves work.
    check(sb["primitives_generated"] > sa["primitives_generated"],
          f"--no-clip: {sb['primitives_generated']} primitives vs {sa['primitives_generated']}, want more")
    n = differing(a, b, "clip vs no clip")
    check(n == 0, f"--no-clip changes {n} pixels, want 0")
    c, sc = render_image("close-nocull", *near_args, "--no-cull")
    check(sa["patches_culled_backface"] > 0 and sc["patches_culled_backface"] == 0 and sc["cull"] is False,
          f"--no-cull: back faces culled {sa['patches_culled_backface']} -> {sc['patches_culled_backface']}, want > 0 -> 0")
    # Back faces are drawn (measured 1177 -> 2916 primitives) and hidden by depth: image unchanged
    # (measured 0 differing pixels).
    check(sc["primitives_generated"] > sa["primitives_generated"],
          f"--no-cull: {sc['primitives_generated']} primitives vs {sa['primitives_generated']}, want more")
    n = differing(a, c, "cull vs no cull")
    check(n == 0, f"--no-cull changes {n} pixels, want 0")


@section
def batch_budget():
    # --batch-budget caps the triangles one draw range may generate (a range is one sub-draw of a
    # patch step's glMultiDrawElements, so draw_calls stays one per step): at level 8 measured 4 ranges
    # at 100000, 36 at 1000 and 370 at 64, the same primitives and the same image in every case.
    # Necessarily draw_ranges >= primitives / budget, which alone forces more ranges at 1000 (>= 7)
    # than the 4 of 100000.
    runs = {b: render_image(f"budget{b}", "--level", "8", "--batch-budget", str(b)) for b in (100000, 1000, 64)}
    calls = {b: runs[b][1]["draw_ranges"] for b in runs}
    prims = {b: runs[b][1]["primitives_generated"] for b in runs}
    check(calls[100000] < calls[1000] < calls[64], f"--batch-budget: draw ranges {calls}, want growing as the budget shrinks")
    for b in (100000, 1000):
        check(calls[b] >= math.ceil(prims[b] / b), f"--batch-budget {b}: {calls[b]} ranges for {prims[b]} primitives")
    check(len(set(prims.values())) == 1 and prims[64] > 0, f"--batch-budget: primitives {prims}, want identical")
    for b in (1000, 64):
        n = differing(runs[100000][0], runs[b][0], f"budget {b}")
        check(n == 0, f"--batch-budget {b} changes {n} pixels, want 0")
    check(len(set(runs[b][1]["draw_calls"] for b in runs)) == 1, "--batch-budget: the draw calls do not change")
    # At level 6 too (the case tested before): a budget of 64 takes more ranges than the automatic one.
    _, auto6 = render_image("budget-auto6", "--level", "6")
    _, small6 = render_image("budget64-6", "--level", "6", "--batch-budget", "64")
    check(small6["draw_ranges"] > auto6["draw_ranges"] and small6["primitives_generated"] == auto6["primitives_generated"],
          f"--batch-budget 64 at level 6: {small6['draw_ranges']} vs {auto6['draw_ranges']} ranges")


@section
def lights():
    default = images["default"]
    mask = covered(default, DEFAULT_BG)
    dark, s0 = render_image("lights0", "--lights", "0")
    many, s7 = render_image("lights7", "--lights", "7")
    check(s7["lights"] == 7 and s0["lights"] == 0, "--lights recorded")
    # Lights add: mean over covered pixels measured 7.1 (0 lights), 98.0 (3), 134.1 (7). A gap of 10 is
    # far below either measured gap (91, 36).
    m0, m3, m7 = mean_covered(dark, mask), mean_covered(default, mask), mean_covered(many, mask)
    check(m0 + 10 < m3 < m7 - 10, f"--lights 0/3/7: mean over covered {m0:.1f}, {m3:.1f}, {m7:.1f}, want increasing by > 10")


@section
def models():
    # The model positional: the JSON counts the file's triangles (the z-fight OBJ has 4), and a builtin
    # other than the default gives another mesh and another image.
    _, s = render_image("zfight-count", ZFIGHT_OBJ)
    check(s["triangles"] == 4 and s["patches"] == 4 and s["model"].endswith("zfight.obj"),
          f"OBJ with 4 faces: triangles {s['triangles']}, patches {s['patches']}, model {s['model']}")
    torus, st = render_image("builtin-torus", "builtin:torus")
    check(st["model"] == "builtin:torus" and st["triangles"] != 488, f"builtin:torus: {st['triangles']} triangles")
    n = differing(torus, images["default"], "torus vs spheres")
    check(n >= 1000, f"builtin:torus vs spheres: {n} pixels differ, want >= 1000")


@section
def conventional_and_adaptive():
    img, s = render_image("conventional", "--mode", "subdiv", "--level", "3", "--conventional", "--compare-to", "phong")
    check(s["conventional"] is True and s["psnr"] > 30, "--conventional renders")
    # The conventional shader evaluates every vertex barycentrically: no pre-culling, no H-test, so
    # every patch at the full level (measured 488 * 13 = 6344) ...
    check(s["primitives_generated"] == (s["patches"] - s["patches_culled"]) * native_per_patch(3),
          f"--conventional: {s['primitives_generated']} primitives for {s['patches']} patches at level 3")
    # ... and the same vertices as forward differences up to rounding: the image equals the forward-
    # difference one without the H-test (measured 0 differing pixels at level 3, 1 at level 4).
    fd, _ = render_image("conventional-fd", "--mode", "subdiv", "--level", "3", "--no-htest")
    n = differing(img, fd, "conventional vs forward differences", tolerance=1)
    check(n <= 4, f"--conventional vs forward differences: {n} pixels differ by more than 1, want <= 4")

    _, a = render_image("adaptive", "--mode", "subdiv", "--adaptive", "--error-target", "2", "--compare-to", "phong")
    check(a["adaptive"] is True and a["level"] == -1 and a["error_target"] == 2, "--adaptive recorded")
    check(a["rmse"] <= 2.0, "adaptive RMSE %s stays under its error target 2" % a["rmse"])
    check(a["crack_pixels"] == 0, "adaptive: no cracks")
    # --error-target: a looser target needs fewer triangles (measured 5513 at 2, 3283 at 8) and still
    # meets itself (measured RMSE 1.98 at 8).
    _, loose = render_image("adaptive-8", "--mode", "subdiv", "--adaptive", "--error-target", "8", "--compare-to", "phong")
    check(loose["primitives_generated"] < a["primitives_generated"] and loose["rmse"] <= 8,
          f"--error-target 8: {loose['primitives_generated']} primitives (vs {a['primitives_generated']}), RMSE {loose['rmse']}")
    # --max-level 1: every edge at level 1, one triangle per patch kept (measured 243 = 488 - 245 culled).
    _, one = render_image("adaptive-max1", "--mode", "subdiv", "--adaptive", "--max-level", "1", "--no-clusters")
    check(one["primitives_generated"] == one["patches"] - one["patches_culled"],
          f"--max-level 1: {one['primitives_generated']} primitives for {one['patches'] - one['patches_culled']} kept patches")
    # --pixels-per-edge 4: longer edges are enough, fewer triangles (measured 1030 vs 5513 at 1).
    _, coarse = render_image("adaptive-ppe4", "--mode", "subdiv", "--adaptive", "--pixels-per-edge", "4")
    check(coarse["primitives_generated"] < a["primitives_generated"],
          f"--pixels-per-edge 4: {coarse['primitives_generated']} primitives, want fewer than {a['primitives_generated']}")


@section
def htest():
    _, withh = render_image("htest", "--mode", "subdiv", "--level", "6")
    _, noh = render_image("nohtest", "--mode", "subdiv", "--level", "6", "--no-htest")
    # A patch the H-test clears keeps the level its diffuse term needs (docs/paper-mapping.md), so on
    # this scene some patches stay below the level rather than whole.
    kept = (withh["patches"] - withh["patches_culled"]) * native_per_patch(6)
    check(withh["htest"] is True and withh["primitives_generated"] < kept,
          f"the H-test keeps some patches below level 6: {withh['primitives_generated']} primitives of {kept}")
    check(noh["patches_whole"] == 0 and noh["htest"] is False, "--no-htest subdivides every patch")
    check(noh["primitives_generated"] == (noh["patches"] - noh["patches_culled"]) * native_per_patch(6),
          f"--no-htest: {noh['primitives_generated']} primitives, every kept patch at level 6")
    check(noh["primitives_generated"] > withh["primitives_generated"], "--no-htest generates more triangles")


@section
def frame_budget():
    # --budget-ms steers the error target (FrameBudget); no timing is asserted (shared machines),
    # only what a budget no frame can miss or meet must do: a generous one ends at the finest target,
    # an impossible one at the coarsest, and both report the keys.
    _, loose = render_image("budget-loose", "--budget-ms", "60000", "--frames", "12", "--compare-to", "phong")
    _, tight = render_image("budget-tight", "--budget-ms", "0.001", "--frames", "12", "--compare-to", "phong")
    for name, s in (("loose", loose), ("tight", tight)):
        check(s["adaptive"] is True and s["level"] == -1, f"budget {name}: runs adaptive subdivision")
        for key in ("budget_ms", "error_target", "frame_ms", "budget_settled_frames"):
            check(key in s, f"budget {name}: stats JSON has {key}")
    check(loose.get("error_target") == 0.5, f"a budget every frame meets ends at the finest target 0.5: {loose.get('error_target')}")
    check(tight.get("error_target") == 64, f"a budget no frame meets ends at the coarsest target 64: {tight.get('error_target')}")
    check(loose.get("budget_settled_frames", 0) > 0 and tight.get("budget_settled_frames", 0) > 0,
          "both settle at their clamp within the 12 frames")
    check(loose["psnr"] > tight["psnr"], f"the finer target is the better picture: {loose['psnr']:.2f} vs {tight['psnr']:.2f} dB")
    check(loose["primitives_generated"] > tight["primitives_generated"], "and generates more triangles")


@section
def determinism():
    # The same command gives the same file, byte for byte (deterministic lights, camera, material).
    a, b = os.path.join(out, "det-a.png"), os.path.join(out, "det-b.png")
    ra = run("--out", a, clear=(a,))[0]
    rb = run("--out", b, clear=(b,))[0]
    check(ra == 0 and rb == 0 and os.path.exists(a) and os.path.exists(b), f"determinism runs: exit {ra}, {rb}")
    check(open(a, "rb").read() == open(b, "rb").read(), "same command, same image")


@section
def png_reader_cross_check():
    # The reader above against the project's own (fdphong::readPng, through the viewer tests' pngcheck):
    # `nonblank A N` holds iff at least N pixels differ from the top-left one by more than 8, so it must
    # hold at this reader's count and fail at one more.
    tool = os.path.join(os.path.dirname(render), "fdphong_viewer_pngcheck")
    if not os.path.exists(tool):
        print("note: fdphong_viewer_pngcheck not built; PNG reader cross-check not run")
        return
    png = os.path.join(out, "plain.png")
    img = read_png(png)
    n = sum(1 for p in img.pixels if max(abs(u - v) for u, v in zip(p, img.at(0, 0))) > 8)
    ok = subprocess.run([tool, "nonblank", png, str(n)], capture_output=True).returncode
    over = subprocess.run([tool, "nonblank", png, str(n + 1)], capture_output=True).returncode
    check(n > 0 and ok == 0 and over == 1, f"PNG reader: {n} non-background pixels, pngcheck says {ok}/{over}")


@section
def usage_errors():
    # Usage errors: exit 2, a message naming the option or value, and no image written (never clamped
    # silently). Each case is the only occurrence of its option (run() adds no second --size/--backend).
    bad_png = os.path.join(out, "usage-error.png")
    for bad, names in ((["--level", "0"], "--level 0"), (["--level", "65"], "--level 65"), (["--level", "-3"], "--level -3"),
                       (["--level", "1000"], "--level 1000"), (["--mode", "flat"], "flat"), (["--size", "0x10"], "0x10"),
                       (["--size", "big"], "--size big"), (["--pattern", "hex"], "hex"), (["--lights", "17"], "--lights 17"),
                       (["--shininess", "0"], "--shininess"), (["--shininess", "2000"], "--shininess"),
                       (["--camera", "1,2"], "--camera 1,2"), (["--background", "red"], "--background red"),
                       (["--background", "2,0,0"], "--background 2,0,0"), (["--background", "0,-0.5,0"], "--background 0,-0.5,0"),
                       (["--compare-to", "gouraud"], "gouraud"), (["--backend", "vulkan"], "vulkan"),
                       (["--no-such-flag"], "--no-such-flag"), (["--adaptive", "--level", "4"], "--level"),
                       (["--error-target", "2"], "--error-target"), (["--adaptive", "--error-target", "0"], "--error-target"),
                       (["--adaptive", "--pattern", "lattice"], "--pattern"), (["--adaptive", "--max-level", "65"], "--max-level 65"),
                       (["--adaptive", "--pixels-per-edge", "0"], "--pixels-per-edge"), (["--batch-budget", "-1"], "--batch-budget"),
                       (["--budget-ms", "0"], "--budget-ms"), (["--budget-ms", "5", "--mode", "phong"], "--budget-ms"),
                       (["--budget-ms", "5", "--level", "4"], "--budget-ms")):
        rc, o, e = run("--out", bad_png, *bad, clear=(bad_png,))
        check(rc == 2, f"{bad}: expected usage error 2, got {rc}: {e.strip()}")
        check(names in e, f"{bad}: stderr names {names!r}: {e.strip()}")
        check(not os.path.exists(bad_png), f"{bad}: wrote an image anyway")
    rc, o, e = run("--level", "65")
    check("65" in e and "1..64" in e, "level message names the value and range: " + e.strip())


@section
def input_errors():
    # Input errors: exit 1 naming the file, and no image.
    bad_png = os.path.join(out, "input-error.png")
    missing = os.path.join(out, "no-such-model.gltf")
    remove(missing)
    for model, names in ((missing, "no-such-model.gltf"), ("builtin:nothing", "builtin:nothing"), ("model.xyz", "model.xyz")):
        rc, o, e = run("--out", bad_png, model, clear=(bad_png,))
        check(rc == 1 and names in e, f"{model}: exit {rc}, {e.strip()}")
        check(not os.path.exists(bad_png), f"{model}: wrote an image anyway")
    # A number the loader cannot read is an error naming file, line and token, never a silent 0.
    nan_obj = os.path.join(out, "nan-vertex.obj")
    with open(nan_obj, "w") as f:
        f.write("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
    rc, o, e = run("--out", bad_png, nan_obj, clear=(bad_png,))
    check(rc == 1 and 'nan-vertex.obj:2: "nan"' in e, f"OBJ with v nan: exit {rc}, {e.strip()}")
    check(not os.path.exists(bad_png), "OBJ with v nan: wrote an image anyway")
    # A glTF field of the wrong value loads with a warning naming the field.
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
    png = os.path.join(out, "texture-minus-one.png")
    rc, o, e = run("--out", png, bad_gltf, clear=(png,))
    check(rc == 0 and "fdphong-render: warning: materials[0].pbrMetallicRoughness.baseColorTexture.index: -1" in e,
          f"glTF with texture index -1: exit {rc}, {e.strip()}")
    check(os.path.exists(png) and read_png(png).width == W, "glTF with texture index -1: image written")
    p = subprocess.run([render, "--help"], capture_output=True, text=True, timeout=60)
    check(p.returncode == 0 and "--batch-budget" in p.stdout, "--help exits 0 and lists the options")


@section
def large_faces_hold_the_error_target():
    # A few faces of tens of thousands of pixels each (Debian's OBJ box, with averaged normals, and a
    # broken OBJ of ten triangles) under the corpus's 8 lights (fdphong-bench --corpus): with the
    # sampled deviation's weight by edge length capped at 1 they were over target 2 (shading RMSE 2.04
    # and 2.07 here; 1.33 and 1.29 now). The weight is relative to the viewport, so 384x216 gives
    # 1080p's levels at a 25th of the pixels.
    models = ["/usr/share/assimp/models/OBJ/box.obj", "/usr/share/assimp/models/invalid/malformed2.obj"]
    for model in models:
        if not check(os.path.exists(model), f"{model} is missing: install Debian's assimp-testmodels"):
            continue
        for target in (2, 4, 8):
            name = f"large-faces-{os.path.basename(model)}-e{target}"
            _, stats = render_image(name, model, "--lights", "8", "--adaptive", "--error-target", str(target),
                                    "--compare-to", "phong", size=(384, 216))
            check(stats["shading_rmse"] <= target,
                  f"{name}: shading RMSE {stats['shading_rmse']:.2f} over the error target {target}")


@section
def flips_told_by_the_frames_triangles():
    # Debian's regr01.obj (a flat house) at 1080p with 8 lights, uniform L8: a red wall stands on the
    # edge of a ledge, and where its silhouette edge, moved by rounding, leaves a pixel centre, a
    # strip of the ledge's top narrower than a pixel shows (255), as do dots of a thin face seen
    # through one sample. Told by colour rules those were shading errors of 166-255 where Gouraud's
    # is 15; the frame's own triangles lit per pixel show the same strip and dots, so they are flips.
    model = "/usr/share/assimp/models/OBJ/regr01.obj"
    if not check(os.path.exists(model), f"{model} is missing: install Debian's assimp-testmodels"):
        return
    runs = {}
    for name, args in (("gouraud", ["--mode", "gouraud"]), ("L8", ["--level", "8"]), ("e2", ["--adaptive"])):
        path = os.path.join(out, f"regr01-{name}.json")
        rc, _, e = run(model, "--size", "1920x1080", "--lights", "8", "--compare-to", "phong", "--stats", path,
                       *args, clear=(path,))
        if not check(rc == 0, f"regr01 {name}: exit {rc}: {e.strip()}"):
            return
        runs[name] = json.load(open(path))
        check(runs[name]["flips_told_by"] == "triangles", f"regr01 {name}: flips told by {runs[name]['flips_told_by']}")
    gouraud = runs["gouraud"]["max_shading_error"]
    check(runs["gouraud"]["silhouette_flips"] == 0, "regr01 Gouraud: its triangles are Phong's, no flip")
    for name in ("L8", "e2"):
        check(runs[name]["max_shading_error"] <= gouraud,
              f"regr01 {name}: max shading error {runs[name]['max_shading_error']} over Gouraud's {gouraud}")
        check(runs[name]["max_error"] > gouraud, f"regr01 {name}: its flips still count in max_error")


@section
def narrow_highlights_keep_the_largest_error():
    # builtin:spheres' gold torus (shininess 96, normals turning 45 degrees across a triangle) holds
    # highlights narrower than the segments the RMS-spread levels give a 34-pixel patch: adaptive e2
    # left a largest shading error of 49 (inner level 7) where the issue allows 48 at 1080p with 8
    # lights. The lobe guard (sampled_needs.glsl, fdphongLobeSegments) takes it to 47 (e1.5 47, e1.8 42).
    for target in (1.5, 2):
        path = os.path.join(out, f"spheres-e{target}.json")
        rc, _, e = run("builtin:spheres", "--size", "1920x1080", "--lights", "8", "--adaptive", "--error-target",
                       str(target), "--compare-to", "phong", "--stats", path, clear=(path,))
        if not check(rc == 0, f"spheres e{target}: exit {rc}: {e.strip()}"):
            return
        stats = json.load(open(path))
        check(stats["max_shading_error"] <= 48,
              f"spheres e{target}: max shading error {stats['max_shading_error']} over 48")
        check(stats["shading_rmse"] <= target, f"spheres e{target}: shading RMSE {stats['shading_rmse']:.2f}")


print(f"{checks - len(failures)} passed, {len(failures)} failed ({time.monotonic() - started:.1f} s)")
sys.exit(1 if failures else 0)
