"""The GIL is released during solves: trials from a thread pool run at the same time and give
the solutions of serial runs."""

import threading
from concurrent.futures import ThreadPoolExecutor

import musco
from conftest import rajagopal18_setup

WINDOWS = [(0.45, 0.65), (0.55, 0.75), (0.65, 0.85), (0.75, 0.95)]


def trial(window, events=None):
    setup = rajagopal18_setup()
    setup["t0"], setup["t1"] = window
    progress = None
    if events is not None:
        progress = lambda info: events.append((window, info["iteration"]))  # noqa: E731
    return musco.inverse(**setup, progress=progress)


def test_four_trials_in_a_thread_pool_equal_serial_runs():
    serial = [trial(w) for w in WINDOWS]
    events = []
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda w: trial(w, events), WINDOWS))
    for s, p in zip(serial, parallel):
        assert s.success and p.success
        assert p.table.equals(s.table)
        assert p.outputs.equals(s.outputs)
        assert (p.objective, p.iterations) == (s.objective, s.iterations)
    # Held during a solve, the GIL would let one solve's iterations through at a time: every
    # trial's iterations would come in one block. Released, they interleave.
    order = [w for w, _ in events]
    blocks = sum(1 for a, b in zip(order, order[1:]) if a != b) + 1
    print(f"{len(events)} iterations of 4 concurrent trials in {blocks} runs of one trial")
    assert blocks > len(WINDOWS)


def test_progress_reports_every_iteration_from_the_solving_thread():
    seen, threads = [], set()

    def progress(info):
        seen.append(info["iteration"])
        threads.add(threading.get_ident())

    solution = trial(WINDOWS[0], None)
    setup = rajagopal18_setup()
    setup["t0"], setup["t1"] = WINDOWS[0]
    again = musco.inverse(**setup, progress=progress)
    assert seen == list(range(solution.iterations + 1))
    assert again.table.equals(solution.table)
    assert threads == {threading.get_ident()}
