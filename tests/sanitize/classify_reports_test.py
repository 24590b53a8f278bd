#!/usr/bin/env python3
"""Positive and negative controls of classify_reports.py on synthetic LeakSanitizer reports: a leak
allocated inside libLLVM is the GL stack's; a leak allocated by fdphong's code whose stack passes
through libLLVM and Mesa is fdphong's and must fail; an ASan error must fail."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
GL_LEAK = """==1==ERROR: LeakSanitizer: detected memory leaks

Direct leak of 64 byte(s) in 1 object(s) allocated from:
    #0 0x7f00 in __interceptor_malloc ../../../../src/libsanitizer/asan/asan_malloc_linux.cpp:69
    #1 0x7f01  (/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1+0x1234)
    #2 0x7f02 in fdphong::gl::buildProgram(...) /work/src/gl/program.cpp:120

"""
OWN_LEAK = """==2==ERROR: LeakSanitizer: detected memory leaks

Direct leak of 32 byte(s) in 1 object(s) allocated from:
    #0 0x7f00 in operator new(unsigned long) ../../../../src/libsanitizer/asan/asan_new_delete.cpp:95
    #1 0x7f01 in fdphong::Renderer::Impl::program() /work/src/shading/renderer.cpp:200
    #2 0x7f02  (/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1+0x1234)
    #3 0x7f03  (/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so+0x99)

"""
ASAN_ERROR = "==3==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x602\n"


def run(reports):
    with tempfile.TemporaryDirectory() as d:
        for i, text in enumerate(reports):
            open(os.path.join(d, "report.%d" % i), "w").write(text)
        return subprocess.run([sys.executable, os.path.join(HERE, "classify_reports.py"), d],
                              capture_output=True, text=True).returncode


failures = 0
for name, reports, expected in (("leak allocated in libLLVM", [GL_LEAK], 0),
                                ("fdphong's leak passing through libLLVM and Mesa", [GL_LEAK, OWN_LEAK], 1),
                                ("an AddressSanitizer error", [ASAN_ERROR], 1), ("no reports", [], 0)):
    rc = run(reports)
    ok = rc == expected
    failures += not ok
    print("%s: %s (exit %d, expected %d)" % ("ok" if ok else "FAILED", name, rc, expected))
print("%d passed, %d failed" % (4 - failures, failures))
sys.exit(1 if failures else 0)
