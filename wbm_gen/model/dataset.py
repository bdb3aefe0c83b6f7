"""Where the released WorkBenchMark set is: the one setting ``WBM_DATASET``."""

from __future__ import annotations

import os
from pathlib import Path

ENV = "WBM_DATASET"
_RELATIVE = Path("..") / "shared" / "workbenchmark-dataset"


def default_dataset() -> Path:
    """``$WBM_DATASET`` if set, else ``../shared/workbenchmark-dataset`` beside the project
    checkout (or beside the working folder, for an installed wheel), whichever exists first;
    the checkout's candidate when neither does, so messages name a concrete path."""
    env = os.environ.get(ENV)
    if env:
        return Path(env)
    checkout = Path(__file__).resolve().parents[2] / _RELATIVE
    here = Path.cwd() / _RELATIVE
    for p in (checkout, here):
        if p.exists():
            return p.resolve()
    return checkout.resolve()
