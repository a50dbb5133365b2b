"""The Meshcat recording (``--html``) of a saved plan: keyframes, HTML size and CPU, this tree's viewer against another.

    python3 benchmarks/profile_stages.py plan-stages --save /tmp/viewer/plan.pkl
    git archive <base> kitchen_planner/planning/viewer.py | tar -x -C /tmp/viewer/old
    nice -n 5 python3 benchmarks/bench_viewer.py /tmp/viewer/plan.pkl /tmp/viewer/old/kitchen_planner/planning/viewer.py

Both viewers record the same plan (with the held-object tracks the CLI passes) in one process, interleaved,
``--repeat`` times each; it prints frames, MB and the least CPU seconds of each and the ratios new/old.
"""

from __future__ import annotations

import argparse
import importlib.util
import logging
import os
import pickle
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)


def _load_module(path: str, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _frames(module, layout, plan, tracks) -> int:
    """Keyframes the module records (the published frames, counted)."""
    count = [0]
    original = module._Animator.publish

    def counted(self):
        count[0] += 1
        original(self)

    module._Animator.publish = counted
    try:
        module.record_html(layout, plan, "/tmp/viewer/_count.html",
                           object_tracks=tracks)
    finally:
        module._Animator.publish = original
    return count[0]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plan", help="the pickle plan-stages --save wrote")
    parser.add_argument("old", help="the viewer.py to compare against")
    parser.add_argument("--repeat", type=int, default=3)
    arguments = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    from kitchen_planner.planning import viewer as new
    from kitchen_planner.planning.verify import held_object_tracks

    old = _load_module(arguments.old, "viewer_old")
    with open(arguments.plan, "rb") as stream:
        plan, layout = pickle.load(stream)
    tracks = held_object_tracks(plan, layout)
    rows = {}
    for label, module in (("old", old), ("new", new)):
        rows[label] = {"frames": _frames(module, layout, plan, tracks), "cpu": []}
    for _ in range(arguments.repeat):
        for label, module in (("old", old), ("new", new)):
            path = f"/tmp/viewer/{label}.html"
            started = time.process_time()
            module.record_html(layout, plan, path, object_tracks=tracks)
            rows[label]["cpu"].append(time.process_time() - started)
            rows[label]["mb"] = os.path.getsize(path) / 1e6
    for label, row in rows.items():
        print(f"{label}: {row['frames']:>6} frames {row['mb']:>6.1f} MB  record_html {min(row['cpu']):.2f} s CPU "
              f"(runs {', '.join(f'{c:.2f}' for c in row['cpu'])})")
    new_row, old_row = rows["new"], rows["old"]
    print(f"new/old: frames {new_row['frames'] / old_row['frames']:.2f}, MB {new_row['mb'] / old_row['mb']:.2f}, "
          f"CPU {min(new_row['cpu']) / min(old_row['cpu']):.2f}")
    print(f"load: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
