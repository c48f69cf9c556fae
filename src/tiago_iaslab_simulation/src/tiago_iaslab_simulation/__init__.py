"""The course package's interface (Objs.srv) and the human node's logic."""
