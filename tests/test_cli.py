"""kitchen-planner analyze: tree and JSON output, --output-dir, and bad input as coded errors."""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PANCAKE = ROOT / "examples" / "pancake.txt"


def test_tree_prints_the_papers_motion_codes(invoke):
    out = invoke(["analyze", PANCAKE]).stdout
    assert "[Motion Codes]" in out
    assert "U[0] ボウル (ボール)" in out
    assert "-> add" in out and "└ A[" in out and "ホットケーキミックス (HM)" in out
    assert "C[3] heated (熱した)" in out


def test_json_document_schema(invoke):
    document = json.loads(invoke(["analyze", "--format", "json", PANCAKE]).stdout)
    assert document["schema"] == "kitchen_planner.analysis/1"
    assert [i["name"] for i in document["recipe"]["ingredients"]] == ["ホットケーキミックス", "水"]
    assert document["recipe"]["ingredients"][0]["quantity"] == {
        "text": "100g", "value": 100.0, "upper": None, "unit": "g", "vague": None, "note": None}
    steps = document["steps"]
    assert [s["n"] for s in steps] == [1, 2, 3, 4]
    first = steps[0]["tasks"][0]
    assert first["operation"] == "add" and first["complemented"] is False
    assert {(c["type"], c["word"]) for c in first["codes"]} == {("U", "ボウル"), ("A", "水"), ("F", "ホットケーキミックス")}
    heat = [c for c in steps[1]["tasks"][0]["codes"] if c["type"] == "C"][0]
    assert heat["word"] == "heated" and heat["surface"] == "熱した"
    flat = document["motion_codes"]
    assert flat[0]["type"] == "U" and flat[0]["parent"] is None
    verb = flat[1]
    assert verb["type"] == "V"
    assert all(code["parent"] == 1 for code in flat[2:4])


def test_reference_words_in_json(invoke, tmp_path):
    recipe = tmp_path / "ref.txt"
    recipe.write_text("テスト\n[ingredients]\nキャベツ 1/4個\n[steps]\n1. キャベツを切る\n2. 1を炒める\n", encoding="utf-8")
    document = json.loads(invoke(["analyze", "--format", "json", recipe]).stdout)
    codes = document["steps"][1]["tasks"][0]["codes"]
    assert {"type": "F", "id": -1, "word": "@1", "surface": "1を", "role": "object", "ref": 1}.items() <= \
        codes[0].items() or codes[0]["word"] == "@1"


def test_output_dir_writes_one_file_per_input(invoke, tmp_path):
    second = tmp_path / "second.txt"
    second.write_text(PANCAKE.read_text(encoding="utf-8"), encoding="utf-8")
    out_dir = tmp_path / "out"
    invoke(["analyze", "--output-dir", out_dir, PANCAKE, second])
    assert sorted(p.name for p in out_dir.iterdir()) == ["pancake.json", "second.json"]
    assert json.loads((out_dir / "second.json").read_text(encoding="utf-8"))["recipe"]["name"] == "ホットケーキ"


def test_bad_inputs_exit_1_with_a_coded_message_and_no_traceback(invoke, tmp_path):
    cases = {"empty.txt": b"", "nosteps.txt": "名前\n[ingredients]\n水 1\n".encode(), "binary.txt": bytes(range(256)),
             "latin1.txt": "crème\n[steps]\nmélange\n".encode("latin-1") + b"\xff\x80"}
    for name, data in cases.items():
        (tmp_path / name).write_bytes(data)
    out_dir = tmp_path / "out"
    for name in cases:
        result = invoke(["analyze", "--output-dir", out_dir, tmp_path / name], exit_code=1)
        assert result.stderr.startswith("[E1"), result.stderr
        assert name in result.stderr and "Traceback" not in result.stderr
    assert not out_dir.exists() or not any(out_dir.iterdir())  # nothing half-written


def test_one_bad_file_does_not_stop_the_others(invoke, tmp_path):
    (tmp_path / "bad.txt").write_bytes(b"")
    result = invoke(["analyze", tmp_path / "bad.txt", PANCAKE], exit_code=1)
    assert "[E101]" in result.stderr and "[Motion Codes]" in result.stdout


def test_help_documents_exit_codes(invoke):
    assert "Exit codes" in invoke(["analyze", "--help"]).stdout
    assert "130" in invoke(["analyze", "--help"]).stdout


def test_output_dir_replaces_previous_files_as_one_set(invoke, tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    (out_dir / "pancake.json").write_text("previous\n", encoding="utf-8")
    listing = invoke(["analyze", "--output-dir", out_dir, PANCAKE]).stdout.splitlines()
    assert listing == [str(out_dir / "pancake.json")]
    assert json.loads((out_dir / "pancake.json").read_text(encoding="utf-8"))["schema"] == "kitchen_planner.analysis/1"
    assert [p.name for p in out_dir.iterdir()] == ["pancake.json"]  # no temporaries left


def test_ctrl_c_is_exit_130_with_one_coded_line(invoke, monkeypatch):
    from kitchen_planner.analysis import batch

    def interrupted(*arguments, **options):
        raise KeyboardInterrupt

    monkeypatch.setattr(batch, "iter_analyses", interrupted)
    result = invoke(["analyze", PANCAKE], exit_code=130)
    assert result.stderr == "[E903] interrupted (Ctrl-C); no output file was changed\n"
