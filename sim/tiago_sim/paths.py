"""Locations of the package's data files (the URDF and the world description)."""
from pathlib import Path

DATA_DIR = Path(__file__).resolve().parent / "data"
URDF_PATH = DATA_DIR / "tiago.urdf"
WORLD_PATH = DATA_DIR / "world.yaml"
