import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from table_scene import make_pipeline  # noqa: E402


@pytest.fixture(scope="module")
def pipeline():
    p = make_pipeline()
    yield p
    p.collision.close()
