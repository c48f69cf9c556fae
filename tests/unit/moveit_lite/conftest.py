import pytest

from test_common.table_scene import make_pipeline


@pytest.fixture(scope="module")
def pipeline():
    p = make_pipeline()
    yield p
    p.collision.close()
