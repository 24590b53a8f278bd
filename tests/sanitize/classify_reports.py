#!/usr/bin/env python3
"""Reads the sanitizer report files of a test run (ASan/LSan/UBSan log_path output) and fails on
anything that is fdphong's: any AddressSanitizer or UndefinedBehaviorSanitizer error, and any leak
whose *allocating* frame is outside the GL stack. A leak is the GL stack's only when the first
frame that is not an allocator (the sanitizer runtime, libc, libstdc++, the dynamic loader) lies
in Mesa, LLVM or the EGL/OSMesa/GLX loaders; a stack that merely passes through them on its way
from fdphong's code does not count. Usage: classify_reports.py LOG_DIR
"""
import os
import re
import sys

GL_STACK = ("libLLVM", "libgallium", "swrast_dri", "libEGL_mesa", "libEGL.so", "libOSMesa", "libglapi", "libGLX",
            "libGLdispatch", "libdrm", "libexpat", "libgbm", "libxcb", "libX11", "libwayland")
ALLOCATORS = ("libsanitizer", "libasan", "asan_malloc", "asan_new_delete", "libc.so", "libc-", "libstdc++",
              "ld-linux", "/sysdeps/", "/libio/", "/elf/dl-", "/string/", "/stdlib/", "/misc/", "/posix/")
FRAME = re.compile(r"^\s*#(\d+) 0x[0-9a-f]+ (.*)$")


def leak_blocks(text):
    """Yields (header, frames) for every 'Direct/Indirect leak' block of a report."""
    header, frames = None, []
    for line in text.splitlines():
        if re.match(r"^(Direct|Indirect) leak of ", line):
            if header:
                yield header, frames
            header, frames = line, []
        elif header is not None:
            m = FRAME.match(line)
            if m:
                frames.append(m.group(2))
            elif line.strip() == "" and frames:
                yield header, frames
                header, frames = None, []
    if header:
        yield header, frames


def allocating_frame(frames):
    for f in frames:
        if not any(a in f for a in ALLOCATORS):
            return f
    return frames[-1] if frames else "<no frames>"


def main():
    log_dir = sys.argv[1]
    problems, gl_leaks, files = [], 0, 0
    for name in sorted(os.listdir(log_dir)):
        path = os.path.join(log_dir, name)
        text = open(path, errors="replace").read()
        files += 1
        for marker in ("ERROR: AddressSanitizer", "runtime error:", "ERROR: UndefinedBehaviorSanitizer"):
            if marker in text:
                problems.append("%s: %s report\n%s" % (name, marker, text[:4000]))
        for header, frames in leak_blocks(text):
            frame = allocating_frame(frames)
            if any(g in frame for g in GL_STACK):
                gl_leaks += 1
            else:
                problems.append("%s: %s\n  allocated in: %s\n  %s" % (name, header, frame, "\n  ".join(frames[:12])))
    print("sanitizer reports: %d files, %d leaks allocated inside the GL stack (Mesa/LLVM/loaders: not fdphong's), "
          "%d problems" % (files, gl_leaks, len(problems)))
    for p in problems:
        print("PROBLEM " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
