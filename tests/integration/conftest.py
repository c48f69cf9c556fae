"""The rostest scripts in the feature folders (``<feature>/test_*.py``) are test nodes that rostest starts with a
master; pytest collects only this folder's own files, which run them (test_rostests.py) or check the workspace."""
collect_ignore_glob = ["*/*.py"]
