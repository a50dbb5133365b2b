"""Mutation fuzzing of the readers, the analysis, the gold loader and the layout loader.

Takes the project's own files as seeds (examples/, tests/data/devset/ recipes and gold files, the golden
cases' recipes, models/sdf/layouts/), mutates them (bytes flipped, inserted, deleted and repeated; pieces
of recipe syntax inserted; files spliced; nesting, aliases and long numbers grown), and feeds each result
to its loader.  A KitchenPlannerError is an answer; any other exception, or a single input that takes
longer than --slow seconds, is a finding: its input is saved under --crashes with the case number, and
the run is repeatable from --seed.  tests/test_fuzz.py runs the same targets briefly in the suite.

    python3 tools/fuzz.py --seconds 600                 # every target, ten minutes
    python3 tools/fuzz.py --target gold --seed 7 --seconds 60
"""

from __future__ import annotations

import argparse
import random
import sys
import time
import traceback
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kitchen_planner.errors import KitchenPlannerError  # noqa: E402

PIECES = [b"[\xe6\x9d\x90\xe6\x96\x99]\n", b"[\xe4\xbd\x9c\xe3\x82\x8a\xe6\x96\xb9]\n", b"[steps]\n", b"1. ", b"\n",
          "【A】".encode(), "├".encode(), "└".encode(), "各".encode(), "…".encode(), "・・・".encode(), "：".encode(),
          "大さじ1/2".encode(), "0/0".encode(), "〜".encode(), b"{", b"}", b"[", b"]", b'"', b"\\ud800", b"&a ",
          b"*a ", b": ", b"- ", b"\x00", b"\xff", b"\xef\xbb\xbf", "\u0301".encode() * 50, b"9" * 60,
          b'<script type="application/ld+json">', b"</script>"]


def _seeds() -> dict[str, list[tuple[str, bytes]]]:
    def files(*patterns: str) -> list[tuple[str, bytes]]:
        found = []
        for pattern in patterns:
            found += [(str(p.relative_to(ROOT)), p.read_bytes()) for p in sorted(ROOT.glob(pattern)) if p.is_file()]
        return found

    recipes = files("examples/*.txt", "tests/data/devset/*.txt", "tests/data/devset/*.json",
                    "tests/data/devset/*.html")
    golden = []
    import yaml

    for name, data in files("tests/data/golden/*.yaml"):
        recipe = (yaml.safe_load(data) or {}).get("recipe")
        if isinstance(recipe, str):
            golden.append((name, recipe.encode("utf-8")))
    return {"recipe": recipes + golden, "analysis": recipes + golden,
            "gold": files("tests/data/devset/gold/*.yaml", "tests/data/fixtures/*.yaml"),
            "layout": files("models/sdf/layouts/*.yaml")}


def mutate(data: bytes, other: bytes, rng: random.Random) -> bytes:
    """One to eight random edits of ``data`` (``other`` is a second seed to splice from).

    Edits are made on the text (so most cases stay valid UTF-8 and reach the parsers); one case in twenty
    also gets a raw byte changed, for the decoders.
    """
    text = data.decode("utf-8", errors="replace")
    second = other.decode("utf-8", errors="replace")
    pieces = [piece.decode("utf-8", errors="replace") for piece in PIECES]
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3, 5, 8])):  # mostly light edits: most cases still parse
        position = rng.randint(0, len(text))
        choice = rng.random()
        if choice < 0.10 and text:
            text = text[:position] + chr(rng.choice([rng.randrange(32, 0x3000), rng.randrange(0x3000, 0x9fff)])) \
                + text[position + 1:]
        elif choice < 0.25:
            text = text[:position] + text[position + rng.randint(1, 40):]
        elif choice < 0.50:
            text = text[:position] + rng.choice(pieces) + text[position:]
        elif choice < 0.60:
            start = rng.randint(0, len(text))
            text = text[:position] + text[start:start + rng.randint(1, 200)] * rng.randint(1, 30) + text[position:]
        elif choice < 0.70:
            start = rng.randint(0, len(second))
            text = text[:position] + second[start:start + rng.randint(1, 2000)]
        elif choice < 0.74:
            depth = rng.choice([10, 70, 1000, 5000])
            text = text[:position] + "[" * depth + "]" * depth + text[position:]
        elif choice < 0.77:
            text = text[:position] + "9" * rng.choice([40, 41, 400, 5000]) + text[position:]
        elif choice < 0.80:
            levels = rng.randint(2, 10)
            bomb = ["x0: &x0 [a, a, a, a, a, a, a, a, a]"]
            bomb += [f"x{n}: &x{n} [{', '.join([f'*x{n - 1}'] * 9)}]" for n in range(1, levels)]
            text = text[:position] + "\n" + "\n".join(bomb) + "\n" + text[position:]
        else:
            line_start = text.rfind("\n", 0, position) + 1
            text = text[:line_start] + rng.choice(["  ", "\t", "\u3000", "- ", "☆", "├", "・"]) + text[line_start:]
    result = bytearray(text.encode("utf-8", errors="surrogatepass"))
    if result and rng.random() < 0.05:
        result[rng.randrange(len(result))] = rng.randrange(256)
    return bytes(result)


def _targets():
    from kitchen_planner.analysis.pipeline import analyze_recipe, load_default_vocabulary
    from kitchen_planner.analysis.reader import decode_recipe_bytes, parse_recipe_text
    from kitchen_planner.analysis.document import analysis_json_text, motion_code_tree
    from kitchen_planner.evaluation.gold import parse_gold_text
    from kitchen_planner.planning.layout import parse_layout

    vocabulary = load_default_vocabulary()

    def read(data: bytes):
        return parse_recipe_text(decode_recipe_bytes(data, "fuzz"), "fuzz")

    def analyse(data: bytes):
        analysis = analyze_recipe(read(data), vocabulary)
        analysis_json_text(analysis)
        motion_code_tree(analysis)

    def text(data: bytes) -> str:
        return data.decode("utf-8", errors="replace")

    return {"recipe": read, "analysis": analyse,
            "gold": lambda data: parse_gold_text(text(data), "fuzz.yaml"),
            "layout": lambda data: parse_layout(text(data), "fuzz.dmd.yaml")}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=60.0, help="how long to run (all targets share it)")
    parser.add_argument("--seed", type=int, default=0, help="random seed: the same seed gives the same cases")
    parser.add_argument("--target", choices=["recipe", "analysis", "gold", "layout", "all"], default="all")
    parser.add_argument("--crashes", type=Path, default=Path("fuzz-crashes"), help="where findings are saved")
    parser.add_argument("--slow", type=float, default=5.0, help="seconds after which one input is a finding")
    arguments = parser.parse_args()

    seeds = _seeds()
    targets = _targets()
    names = list(targets) if arguments.target == "all" else [arguments.target]
    rng = random.Random(arguments.seed)
    deadline = time.monotonic() + arguments.seconds
    counts = {name: [0, 0, 0] for name in names}  # cases, coded errors, findings
    codes: dict[str, int] = {}
    case = 0
    while time.monotonic() < deadline:
        name = names[case % len(names)]
        pool = seeds[name]
        _, data = rng.choice(pool)
        _, other = rng.choice(pool)
        mutated = mutate(data, other, rng)
        case += 1
        counts[name][0] += 1
        started = time.monotonic()
        finding = None
        try:
            targets[name](mutated)
        except KitchenPlannerError as error:
            counts[name][1] += 1
            codes[error.code] = codes.get(error.code, 0) + 1
            if "\n" in str(error) or not str(error).startswith("[E"):
                finding = f"not one coded line: {str(error)[:200]!r}"
        except Exception as error:  # noqa: BLE001 - every other exception is what we look for
            finding = "".join(traceback.format_exception_only(type(error), error)).strip()[:300]
        elapsed = time.monotonic() - started
        if finding is None and elapsed > arguments.slow:
            finding = f"slow: {elapsed:.1f} s"
        if finding is not None:
            counts[name][2] += 1
            arguments.crashes.mkdir(parents=True, exist_ok=True)
            path = arguments.crashes / f"{name}-seed{arguments.seed}-case{case}.bin"
            path.write_bytes(mutated)
            print(f"[{name}] case {case}: {finding}  -> {path}", flush=True)
    for name, (cases, coded, findings) in counts.items():
        print(f"{name}: {cases} cases, {coded} coded errors, {findings} findings")
    print("codes: " + ", ".join(f"{code} {count}" for code, count in sorted(codes.items())))
    return 1 if any(c[2] for c in counts.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
