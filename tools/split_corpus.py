"""Split a staged, annotated corpus into a development half and a frozen test half, before anyone runs it.

    python3 tools/split_corpus.py tests/data/webstyle/staging tests/data/webstyle --seed 20261217

Each writer's folder under STAGING (A/, B/, ...) holds recipes and gold/<stem>.yaml.  Per writer, the recipes
are shuffled with the seed and halved: the first half goes to DEST/dev/, the rest to DEST/frozen/ (each with its
gold/ beside it).  The split is stratified by writer so both halves have both styles.  Nothing is analysed here:
the split is decided by the seed and the file names alone, and is written to DEST/SPLIT.md.
"""

from __future__ import annotations

import argparse
import random
import shutil
from pathlib import Path

RECIPE_SUFFIXES = (".txt", ".json", ".html")


def split(staging: Path, destination: Path, seed: int) -> dict[str, list[str]]:
    halves: dict[str, list[str]] = {"dev": [], "frozen": []}
    for writer in sorted(p for p in staging.iterdir() if p.is_dir()):
        recipes = sorted(p for p in writer.iterdir() if p.suffix in RECIPE_SUFFIXES)
        missing = [p.name for p in recipes if not (writer / "gold" / f"{p.stem}.yaml").is_file()]
        if missing:
            raise SystemExit(f"{writer}: no gold file for {', '.join(missing)}")
        random.Random(f"{seed}:{writer.name}").shuffle(recipes)
        cut = (len(recipes) + 1) // 2
        for half, chosen in (("dev", recipes[:cut]), ("frozen", recipes[cut:])):
            (destination / half / "gold").mkdir(parents=True, exist_ok=True)
            for recipe in chosen:
                shutil.copy2(recipe, destination / half / recipe.name)
                shutil.copy2(writer / "gold" / f"{recipe.stem}.yaml", destination / half / "gold" / f"{recipe.stem}.yaml")
                halves[half].append(recipe.name)
        for notes in writer.glob("*.md"):
            shutil.copy2(notes, destination / f"NOTES-{writer.name}.md")
    return halves


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("staging", type=Path)
    parser.add_argument("destination", type=Path)
    parser.add_argument("--seed", type=int, required=True)
    arguments = parser.parse_args()
    halves = split(arguments.staging, arguments.destination, arguments.seed)
    lines = [f"# The web-style corpus split (tools/split_corpus.py, seed {arguments.seed})", "",
             "Decided from file names and the seed alone, before any analysis output was seen.", ""]
    for half, names in halves.items():
        lines += [f"## {half} ({len(names)} recipes)", "", *(f"- {name}" for name in sorted(names)), ""]
    (arguments.destination / "SPLIT.md").write_text("\n".join(lines), encoding="utf-8")
    print(f"dev {len(halves['dev'])}, frozen {len(halves['frozen'])}")


if __name__ == "__main__":
    main()
