"""Analysis speed against bare fugashi in CPU instructions (valgrind's callgrind), which the machine's load
cannot disturb.

    cd /work/main && python3 benchmarks/bench_instructions.py        # about 4 CPU minutes (valgrind)
    cd /work/main && python3 benchmarks/bench_instructions.py --every 12   # every 12th recipe: a few minutes

Runs itself under ``valgrind --tool=callgrind``: loads the corpus of ``bench_analysis.py`` (recipes of 200 to
2,000 step characters), warms the analysis and the tagger with one pass, then counts the instructions of one
pass of ``analyze_file`` over the corpus and of one pass of bare fugashi over the same step texts (the
reference of ``bench_analysis.py``), each between two ``callgrind_control --dump`` calls.  Prints both counts
and their ratio, the instruction counterpart of ``bench_analysis.py``'s speed ratio (target >= 0.5); the exit
status is 1 below the target, 2 when valgrind is missing.  ``--every N`` measures every Nth recipe of the corpus
only (on a loaded machine a whole pass takes an hour of wall time); a subset's ratio is comparable only with the
same subset's.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

TARGET = 0.5
_CHILD = "--under-callgrind"


def _child(every: int) -> None:
    """The measured process: warm-up, then one analysis pass and one fugashi pass between dumps, over every
    ``every``-th recipe of the corpus."""
    import bench_analysis
    from kitchen_planner.analysis.batch import worker_vocabulary
    from kitchen_planner.analysis.pipeline import analyze_file

    corpus, _ = bench_analysis.load_corpus()
    corpus = corpus[::every]
    worker_vocabulary()
    tokenise = bench_analysis.make_bare_tokeniser()
    for item in corpus:
        analyze_file(item.path)
        tokenise(item.step_texts)

    def dump(label: str) -> None:
        subprocess.run(["callgrind_control", f"--dump={label}", str(os.getpid())], check=True,
                       stdout=subprocess.DEVNULL)

    dump("warm-up")
    for item in corpus:
        analyze_file(item.path)
    dump("analysis")
    for item in corpus:
        tokenise(item.step_texts)
    dump("fugashi")
    print(len(corpus))


def _counts(folder: Path) -> dict[str, int]:
    """Instructions of each dump, by its label."""
    found = {}
    for path in folder.glob("callgrind.out.*"):
        text = path.read_text(errors="replace")
        label = re.search(r"^desc: Trigger: Client Request: (\S+)|^desc: Trigger: dump (\S+)", text, re.M)
        total = re.search(r"^(?:summary|totals): (\d+)", text, re.M)
        if label and total:
            found[label.group(1) or label.group(2)] = int(total.group(1))
    return found


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == _CHILD:
        _child(int(sys.argv[2]))
        return 0
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=1, help="measure every Nth recipe of the corpus (default 1: all)")
    every = parser.parse_args().every
    if every < 1:
        parser.error("--every takes a whole number of 1 or more")
    if not shutil.which("valgrind") or not shutil.which("callgrind_control"):
        print("valgrind (callgrind) is not installed")
        return 2
    with tempfile.TemporaryDirectory() as folder:
        run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={folder}/callgrind.out.%p",
                              sys.executable, __file__, _CHILD, str(every)], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr)
            return 1
        counts = _counts(Path(folder))
    recipes = run.stdout.strip().splitlines()[-1]
    analysis, fugashi = counts.get("analysis"), counts.get("fugashi")
    if not analysis or not fugashi:
        print(f"the dumps were not found: {sorted(counts)}")
        return 1
    ratio = fugashi / analysis
    verdict = "PASS" if ratio >= TARGET else "FAIL"
    print(f"instructions for one pass over {recipes} recipes: analysis {analysis / 1e9:.3f} G, bare fugashi "
          f"{fugashi / 1e9:.3f} G: ratio {ratio:.3f} (target >= {TARGET}); verdict {verdict}")
    return 0 if verdict == "PASS" else 1


if __name__ == "__main__":
    sys.exit(main())
