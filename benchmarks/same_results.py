"""Compare two cw results files (or two folders of them) dataset by dataset, bit for bit.

Used to show that a refactoring changed no result: every dataset's dtype, shape and bytes and
every attribute must match, except the attributes that say when and how long (``created``,
``cw_version``, wall times). Prints the first differences and exits 1 when there are any.

    python benchmarks/same_results.py before/ after/
    python benchmarks/same_results.py before.h5 after.h5
"""

from __future__ import annotations

import sys
from pathlib import Path

import h5py
import numpy as np

# attributes of when and how long a run took, not of what it computed
VOLATILE = {"created", "cw_version", "wall_time_s", "run_time_s", "elapsed_s", "duration_s"}


def _attrs(obj) -> dict:
    return {k: v for k, v in obj.attrs.items() if k not in VOLATILE}


def _same(a, b) -> bool:
    """Equal values: numbers bit for bit (dtype, shape and bytes), strings and objects by value
    (an object array's bytes are pointers)."""
    if isinstance(a, np.ndarray | np.generic) or isinstance(b, np.ndarray | np.generic):
        a, b = np.asarray(a), np.asarray(b)
        if a.dtype.kind == "O" or b.dtype.kind == "O":
            return a.shape == b.shape and a.tolist() == b.tolist()
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    return a == b


def differences(path_a: Path, path_b: Path) -> list[str]:
    """List what differs between two HDF5 files (empty when they hold the same results)."""
    out: list[str] = []
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        for name in sorted(set(names_a) ^ set(names_b)):
            out.append(f"{name}: only in {'first' if name in names_a else 'second'}")
        for name in [""] + sorted(set(names_a) & set(names_b)):
            oa, ob = (fa, fb) if name == "" else (fa[name], fb[name])
            ka, kb = _attrs(oa), _attrs(ob)
            for key in sorted(set(ka) | set(kb)):
                if key not in ka or key not in kb or not _same(ka[key], kb[key]):
                    out.append(f"{name or '/'}: attribute {key} differs")
            if isinstance(oa, h5py.Dataset):
                if not isinstance(ob, h5py.Dataset) or not _same(oa[()], ob[()]):
                    out.append(f"{name}: data differ")
    return out


def main(argv: list[str]) -> int:
    a, b = Path(argv[0]), Path(argv[1])
    pairs = ([(a / p.name, p) for p in sorted(b.glob("*.h5"))] if b.is_dir() else [(a, b)])
    bad = 0
    for pa, pb in pairs:
        diff = differences(pa, pb) if pa.exists() else [f"{pa} missing"]
        print(f"{pb.name}: {'identical' if not diff else f'{len(diff)} differences'}")
        for line in diff[:10]:
            print("   ", line)
        bad += bool(diff)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
