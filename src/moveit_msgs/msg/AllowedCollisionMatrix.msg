# Square table of body pairs for which contact is acceptable.
# entry_names labels both the rows and the columns (links or world objects).
string[] entry_names
# One row per name, in the same order as entry_names.
AllowedCollisionEntry[] entry_values

# Fallback for bodies that have no explicit pair entry: the named body may
# (true) or may not (false) touch anything.
string[] default_entry_names
bool[] default_entry_values
