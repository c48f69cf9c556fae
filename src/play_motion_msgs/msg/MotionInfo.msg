# One motion the server can play: its name, the joints it moves and how long its points take.
string name
string[] joints
duration duration
