# Identifies an object model in a database; key and db together are unique.

# Identifier of the object within the database (empty = no type).
string key

# Description of the database, as a JSON or YAML string (for example its
# kind and location); the format is left to the database backend.
string db
