"""pytest fixtures shared by all unit tests (registered by tests/conftest.py)."""
import pytest

from test_common import packages


@pytest.fixture(scope="session")
def workspace_root():
    """The workspace's root folder (src/, sim/, tests/)."""
    return packages.workspace_root()


@pytest.fixture(scope="session")
def package_file():
    """``package_file(package, *parts)``: a file of a package, found through rospkg."""
    return packages.package_file
