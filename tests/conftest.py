"""The test suite's shared fixtures live in tests/common (the ``test_common`` package, on the path once the
workspace is built and sourced, as run_tests.sh does)."""
pytest_plugins = ["test_common.fixtures"]
