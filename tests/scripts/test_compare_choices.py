"""scripts/compare_choices.py: the split of the slots where a trained pointer leaves its prior."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import torch

_PATH = Path(__file__).resolve().parents[2] / "scripts" / "compare_choices.py"
_spec = importlib.util.spec_from_file_location("compare_choices", _PATH)
assert _spec is not None and _spec.loader is not None
compare_choices = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(compare_choices)


def test_choice_classes_by_hand() -> None:
    # slot:            same  stays  leaves  full   elsewhere  same-while-charging
    new = torch.tensor([3,    5,     1,      7,     2,         5])
    old = torch.tensor([3,    0,     5,      4,     6,         5])
    here = torch.tensor([-1,  5,     5,      -1,    -1,        5])  # the node being charged
    near = torch.tensor([False, True, False, True, False,     True])  # new within the radius
    cls = compare_choices.choice_classes(new, old, here, near)
    names = [compare_choices.CLASSES[int(c)] for c in cls]
    assert names == ["same", "stays longer", "leaves earlier", "stays on a full node",
                     "elsewhere", "same"]
