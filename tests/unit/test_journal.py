"""The sweep's journal keeps every finished point across a kill or a full disk (part 15)."""

from __future__ import annotations

from types import SimpleNamespace

from crosswind_cli.sweep.execution import Journal


def _point(i: int):
    return SimpleNamespace(id=f"p{i}", seed=100 + i)


def test_a_cut_last_line_is_removed_before_appending(tmp_path):
    path = tmp_path / "g.h5.journal"
    j = Journal(path, "sha", resume=False)
    for i in (1, 2):
        j.record(_point(i), {"x": float(i)})
    j.close()
    with path.open("a") as fh:
        fh.write('{"id": "p3", "seed": 103, "metr')  # the write a kill or a full disk cut short
    j = Journal(path, "sha", resume=True)
    assert sorted(j.done) == ["p1", "p2"]
    j.record(_point(3), {"x": 3.0})
    j.close()
    j = Journal(path, "sha", resume=True)  # a second resume reads every line
    assert sorted(j.done) == ["p1", "p2", "p3"] and j.done["p3"] == (103, {"x": 3.0})
    j.close()
