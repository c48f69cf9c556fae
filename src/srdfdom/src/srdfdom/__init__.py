"""SRDF (Semantic Robot Description Format) parsing: ``from srdfdom.srdf import SRDF``."""
