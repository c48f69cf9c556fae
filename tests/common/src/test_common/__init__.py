"""Helpers shared by the workspace's unit tests and rostests."""
