"""Shared by the workspace\x27s nodes: typed settings from the parameter server and checks of incoming messages."""
