"""Node A's unit tests: the fakes of its adapters (node_a_fakes) are importable from every test here."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
