#!/bin/bash
# usage: tools/measure_variants.sh TREE OUTFILE TRANSFORM...
# Rewrites the 10 development corpora together with tools/perturb_corpus.py (one transformation at a time, into
# /tmp) and appends "TRANSFORM: recipes-correct task-F1 exclusion-P exclusion-R" to OUTFILE for each; "none"
# copies the corpora unchanged (the baseline). docs/analysis-variants-session11.md and -session13.md have the tables.
T=$1; OUT=$2; shift 2; cd "$T" || exit 1
C="tests/data/devset tests/data/webstyle/dev tests/data/webstyle3/dev tests/data/webstyle4/dev tests/data/webstyle5/dev tests/data/webstyle6/dev tests/data/webstyle7/dev tests/data/webstyle8/dev tests/data/webstyle9/dev tests/data/webstyle10/dev"
for t in "$@"; do
  D=$(mktemp -d /tmp/variants-$t-XXXX)
  PYTHONPATH=$T python3 tools/perturb_corpus.py "$D/corpus" $C --transform "$t" >/dev/null || exit 1
  r=$(PYTHONPATH=$T nice -n 5 python3 -m kitchen_planner.cli evaluate "$D/corpus" "$D/corpus/gold" -j 1 2>&1 | grep -E "^(task F1|recipes correct|exclusion precision|exclusion recall)" | awk "{print \$(NF-1)}" | tr "\n" " ")
  echo "$t: $r" >> "$OUT"
  rm -rf "$D"
done
