"""Ctrl-C (SIGINT) stops a solve at the next Ipopt iteration and raises KeyboardInterrupt."""

import subprocess
import sys
import textwrap


SCRIPT = textwrap.dedent("""
    import os, signal, sys, threading, time
    import musco
    sys.path.insert(0, {tests!r})
    from conftest import rajagopal18_setup
    started = threading.Event()
    seen = []
    def progress(info):
        seen.append(info["iteration"])
        if info["iteration"] == 2:
            started.set()
    def interrupt():
        started.wait()
        os.kill(os.getpid(), signal.SIGINT)  # handled by the main thread, inside the solve
    setup = rajagopal18_setup()
    setup.update(tolerance=1e-12, constraint_tolerance=1e-12, max_iterations=10000)
    full = musco.inverse(**setup).iterations  # uninterrupted, for comparison
    threading.Thread(target=interrupt, daemon=True).start()
    try:
        musco.inverse(**setup, progress=progress)
        print("finished")
    except KeyboardInterrupt:
        print(f"interrupted after iteration {{seen[-1]}} of {{full}}")
""")


def test_sigint_stops_the_solve(source):
    script = SCRIPT.format(tests=str(source / "python" / "tests"))
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("interrupted after iteration"), run.stdout + run.stderr
    words = run.stdout.split()
    last, full = int(words[3]), int(words[5])
    assert 2 <= last < full, run.stdout
