"""A node's settings as a typed, validated dataclass, read from the parameter server once at start.

Each node's launch file loads its package's YAML onto the parameter server (``rosparam load``) under the node's
private namespace, so ``rosparam get /node_a/timeouts/detection`` shows a value and a launch file or
``_name:=value`` overrides it. At start the node turns that namespace into one frozen dataclass with
:func:`load_settings`: every key is checked against the dataclass (a missing key, a key the node does not know, a
value of the wrong type or out of its range is a :class:`SettingsError` whose one-line message names the parameter
and the value), so nothing runs half-configured and the rest of the node reads typed attributes.

A dataclass field's type says what is accepted: ``int``, ``float`` (ints accepted, NaN/inf refused), ``bool``,
``str``, ``typing.Literal[...]`` (one of the listed values), ``Optional[X]``, ``List[X]``, ``Tuple[X, ...]`` or a
fixed ``Tuple[X, Y]``, ``Dict[K, V]`` (keys converted to ``K``: the parameter server keeps dictionary keys as
strings, so ``{"1": ...}`` becomes ``{1: ...}`` for ``Dict[int, ...]``) and nested dataclasses (sub-namespaces).
Ranges come from :func:`setting`'s ``minimum`` / ``above`` / ``maximum`` (applied to every number of a list or of
a dictionary's values).
"""
import copy
import math
import sys
import typing
from dataclasses import MISSING, field, fields, is_dataclass


class SettingsError(ValueError):
    """A node setting is missing, unknown, of the wrong type or out of range; the message is one line."""


def setting(default=MISSING, *, minimum=None, above=None, maximum=None, unit=""):
    """A dataclass field with a range: ``minimum <= value``, ``above < value``, ``value <= maximum`` (for a list of
    numbers or a dictionary's values, every one), ``unit`` for the error message. Mutable defaults are copied per instance."""
    metadata = {"minimum": minimum, "above": above, "maximum": maximum, "unit": unit}
    if isinstance(default, (list, dict, set)):
        return field(default_factory=lambda: copy.deepcopy(default), metadata=metadata)
    return field(default=default, metadata=metadata)


def load_settings(cls, namespace="~", get_param=None):
    """``cls`` filled from the parameter server's ``namespace`` (the node's private one by default);
    raises :class:`SettingsError`."""
    if get_param is None:
        import rospy
        get_param = rospy.get_param
    return parse_settings(cls, get_param(namespace, {}), namespace)


def load_settings_or_exit(cls, node_name, namespace="~"):
    """:func:`load_settings`, or log the one-line reason as fatal and exit with status 2 (bad configuration)."""
    try:
        return load_settings(cls, namespace)
    except SettingsError as err:
        import rospy
        rospy.logfatal("%s: bad setting: %s", node_name, err)
        sys.exit(2)


def parse_settings(cls, data, path="~"):
    """``cls`` from the dict ``data``; ``path`` names the namespace in error messages."""
    if not isinstance(data, dict):
        raise SettingsError("%s must be a dictionary of settings, got %s" % (path, _show(data)))
    hints = typing.get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    unknown = sorted(str(k) for k in data if k not in names)
    if unknown:
        raise SettingsError("%s is not a setting of %s (known: %s)" % (_join(path, unknown[0]), cls.__name__,
                                                                         ", ".join(names)))
    values = {}
    for f in fields(cls):
        name = _join(path, f.name)
        if f.name in data:
            value = _convert(hints[f.name], data[f.name], name)
        elif f.default is not MISSING:
            value = f.default
        elif f.default_factory is not MISSING:
            value = f.default_factory()
        else:
            raise SettingsError("%s is missing" % name)
        _check_range(f.metadata, value, name)
        values[f.name] = value
    return cls(**values)


def _join(path, key):
    return path + str(key) if path.endswith(("~", "/")) else "%s/%s" % (path, key)


def _show(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _convert(kind, value, name):
    origin, args = typing.get_origin(kind), typing.get_args(kind)
    if kind is typing.Any:
        return value
    if is_dataclass(kind):
        return parse_settings(kind, value, name)
    if origin is typing.Union:
        if value is None and type(None) in args:
            return None
        inner = [a for a in args if a is not type(None)]
        return _convert(inner[0], value, name)
    if origin is typing.Literal:
        if value not in args:
            raise SettingsError("%s must be one of %s, got %s" % (name, ", ".join(map(repr, args)), _show(value)))
        return value
    if kind is bool:
        if not isinstance(value, bool):
            raise SettingsError("%s must be true or false, got %s" % (name, _show(value)))
        return value
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise SettingsError("%s must be an integer, got %s" % (name, _show(value)))
        return value
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SettingsError("%s must be a number, got %s" % (name, _show(value)))
        if not math.isfinite(value):
            raise SettingsError("%s must be finite, got %s" % (name, _show(value)))
        return float(value)
    if kind is str:
        if not isinstance(value, str):
            raise SettingsError("%s must be a string, got %s" % (name, _show(value)))
        return value
    if origin in (list, tuple):
        if not isinstance(value, (list, tuple)):
            raise SettingsError("%s must be a list, got %s" % (name, _show(value)))
        if origin is tuple and not (len(args) == 2 and args[1] is Ellipsis):
            if len(value) != len(args):
                raise SettingsError("%s must have %d elements, got %s" % (name, len(args), _show(value)))
            return tuple(_convert(a, v, "%s[%d]" % (name, i)) for i, (a, v) in enumerate(zip(args, value)))
        item = args[0] if args else typing.Any
        items = [_convert(item, v, "%s[%d]" % (name, i)) for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(value, dict):
            raise SettingsError("%s must be a dictionary, got %s" % (name, _show(value)))
        key_kind, value_kind = args if args else (typing.Any, typing.Any)
        return {_key(key_kind, k, name): _convert(value_kind, v, _join(name, k)) for k, v in value.items()}
    raise TypeError("setting %s has a type settings.py does not read: %r" % (name, kind))


def _key(kind, key, name):
    if kind is int:
        try:
            return int(key)
        except (TypeError, ValueError):
            raise SettingsError("%s: key %s must be an integer" % (name, _show(key))) from None
    return _convert(kind, key, "%s key" % name)


def _numbers(value):
    if isinstance(value, bool):
        return []
    if isinstance(value, (int, float)):
        return [value]
    if isinstance(value, dict):
        value = list(value.values())
    if isinstance(value, (list, tuple)):
        return [n for v in value for n in _numbers(v)]
    return []


def _check_range(meta, value, name):
    unit = (" " + meta["unit"]) if meta.get("unit") else ""
    for n in _numbers(value):
        if meta.get("minimum") is not None and n < meta["minimum"]:
            raise SettingsError("%s must be >= %s%s, got %s" % (name, meta["minimum"], unit, _show(value)))
        if meta.get("above") is not None and n <= meta["above"]:
            raise SettingsError("%s must be > %s%s, got %s" % (name, meta["above"], unit, _show(value)))
        if meta.get("maximum") is not None and n > meta["maximum"]:
            raise SettingsError("%s must be <= %s%s, got %s" % (name, meta["maximum"], unit, _show(value)))
