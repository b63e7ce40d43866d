"""The strict YAML reader of config files and the JSON-schema engine of the config.

What this module holds, and nothing of the physics:

- the YAML loaders: :func:`read_config_file` reads a config file with YAML 1.2 numbers and
  refuses, with the line, a key that is not text, a key given twice in one mapping, a plain
  scalar that YAML 1.1 and 1.2 read differently (0100, 1:30, 1_000, yes/no/on/off) and an
  alias bomb (:data:`MAX_CONFIG_VALUES`), and, before parsing, a path that is not a regular
  file, a file above :data:`MAX_CONFIG_BYTES` and nesting beyond :data:`MAX_CONFIG_DEPTH`;
- :func:`merge_overrides`, the recursive merge of ``--config`` overrides and model overlays;
- the schema (``workflow/schemas/config.schema.yaml``, :data:`DEFAULT_SCHEMA`), the single
  source of every key, its unit, range and default: :func:`load_schema` and
  :class:`SchemaCache`;
- :func:`check_schema`, the schema half of :func:`roughgear.config.validate_config`: numeric
  strings converted where the schema wants numbers, every number finite, the JSON-schema
  check with one-line messages (key path, value, what is allowed, at most
  :data:`MAX_MESSAGE` characters), and the schema's defaults filled in. The other half, the
  cross-key and physical checks, is :mod:`roughgear.config.feasibility`.

YAML 1.1, which Snakemake's loader follows, reads ``1e-9`` (no decimal point) as a string,
and ``snakemake --config`` passes some values as strings; a string that parses as a
number where the schema wants a number (an integer where it wants an integer) is
converted, so users may write exponents either way. Every number must be finite: ``.nan``
passes ``minimum`` in JSON Schema, because NaN compares false.

Why not ``snakemake.utils.validate(config, schema, set_default=True)``: it does less than
this engine, and differently. It takes the schema as a path and reads it again with
Snakemake's YAML 1.1 reader at every call; it converts no numeric string (``1e-9`` from a
YAML 1.1 file or ``--config``), no ``true``/``false`` text and no integral float where an
integer is meant, so such values fail ``type``; it does not refuse ``.nan`` or ``.inf``;
its defaults are set with ``setdefault`` while the ``properties`` keyword is evaluated,
without copying them (one mutable default shared between configs) and without
:func:`_branch`'s choice of the measured or the W-M surface branch before the defaults of
a surface are filled; and a failure is a ``WorkflowError("Error validating config
file.", e)`` carrying jsonschema's multi-line message, not one line naming the key path,
the value and what is allowed (the refusals ``tests/test_config.py`` pins). It is also
skipped for a workflow used as a module with ``skip_validation``. So the engine stays.

One cache is left at module level, :data:`_PROCESS_SCHEMAS`, behind :func:`load_schema`:
the parsed schema per file state (path, mtime, size), so that an edited schema is read
again. It cannot go without a large API change: :func:`roughgear.config.validate_config`
and :func:`roughgear.config.load_config` take the schema as optional, and without the
cache each such call would parse the schema again (about 11 ms with libyaml against
about 4 ms for the whole validation of ``config/test``; the tests validate about a
thousand configs). It is a :class:`SchemaCache` object, never rebound, and holds only what
a fresh read of the file gives (:func:`load_schema` hands out copies; :func:`shared_schema`
the parse itself, to code that only reads it, as :func:`check_schema` does). The workflow
entrance does not use it: it reads the schema into its own
:class:`roughgear.config.cache.ConfigCache`.
"""

from __future__ import annotations

import copy
import math
import os
import re
import reprlib
import stat
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from roughgear.errors import MAX_MESSAGE as _MAX_MESSAGE
from roughgear.errors import ConfigError, cut_message

__all__ = [
    "DEFAULT_SCHEMA",
    "MAX_CONFIG_BYTES",
    "MAX_CONFIG_DEPTH",
    "MAX_CONFIG_VALUES",
    "MAX_MESSAGE",
    "SchemaCache",
    "check_schema",
    "load_schema",
    "shared_schema",
    "merge_overrides",
    "read_config_file",
]

#: The schema shipped with the workflow, found relative to this package in a checkout.
DEFAULT_SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"

class _Yaml12FloatLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """SafeLoader that also reads ``1e-9`` and ``1.0e4`` as floats (YAML 1.2 numbers).

    Built on libyaml's parser when PyYAML has it (the schema then parses in about 0.02 s
    instead of 0.3 s at every Snakefile parse); resolution and construction are the
    pure-Python SafeLoader's either way, so both read a file the same.
    """


_Yaml12FloatLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.VERBOSE),
    list("-+0123456789."),
)


def _load_yaml(handle: Any) -> Any:
    """``handle``'s YAML document with YAML 1.2 numbers (the schema's reader)."""
    return yaml.load(handle, Loader=_Yaml12FloatLoader)  # noqa: S506 (a SafeLoader subclass)


class _ConfigFormError(ConfigError):
    """A config file's key or plain scalar that roughgear refuses, with its line."""

    def __init__(self, node: yaml.Node, message: str):
        super().__init__(message)
        self.line = node.start_mark.line + 1


# Plain scalars that YAML 1.1 (PyYAML) and YAML 1.2 read differently: octal 0100 (64 vs
# 100), binary 0b101, sexagesimal 1:30 (90 vs text), digit groups 1_000, and the booleans
# yes/no/on/off (text in YAML 1.2). A config file must not depend on which one reads it.
_YAML11_NUMBER = re.compile(r"""^(?:[-+]?0[0-7_]+
                                 |[-+]?0b[01_]+
                                 |[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?
                                 |[-+]?[0-9]*_[0-9_]*(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?
                                 |[-+]?[0-9][0-9_]*\.[0-9_]*_[0-9_]*(?:[eE][-+]?[0-9]+)?)$""", re.VERBOSE)
_YAML11_BOOLEAN = frozenset(["yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF"])


class _ConfigLoader(_Yaml12FloatLoader):
    """The loader of config files (:func:`read_config_file`): YAML 1.2 numbers, and one
    refusal, with the line, for a key that is not text, a key given twice in one mapping,
    and a plain scalar that YAML 1.1 and 1.2 read differently."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        """The mapping of ``node``; a key that is not text or appears twice is refused."""
        seen: dict[str, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            try:
                key = self.construct_object(key_node, deep=True)
            except _ConfigFormError as exc:  # on:, no: as keys
                raise _ConfigFormError(key_node, f"key {exc}") from exc
            if not isinstance(key, str):
                raise _ConfigFormError(key_node, f"key {key_node.value!r} reads as "
                                       f"{type(key).__name__} {key!r}; allowed: text keys (quote it)")
            if key in seen:
                raise _ConfigFormError(key_node, f"key {key!r} appears twice in one mapping (first "
                                       f"on line {seen[key]}); allowed: each key once")
            seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)

    def _refuse_yaml11(self, node: yaml.ScalarNode, reading: str) -> None:
        """Refuse a plain scalar that YAML 1.1 reads as ``reading`` and YAML 1.2 otherwise."""
        text = node.value.lstrip("+-")
        if text[:1] == "0" and text[1:2].isdigit() and text.replace("_", "").isdigit():
            other, allowed = f"the integer {int(node.value.replace('_', ''), 10)}", "the digits without the leading zero"
        elif text in _YAML11_BOOLEAN:
            other, allowed = "text", "true or false for a boolean"
        else:
            other, allowed = "text", "the number without ':' or '_' (1:30 as 90, 1_000 as 1000)"
        raise _ConfigFormError(node, f"{node.value!r} reads as {reading} in YAML 1.1 and as {other} in "
                               f"YAML 1.2; allowed: {allowed}, or quotes for text")

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        """An integer, unless YAML 1.2 reads its plain form differently."""
        value = super().construct_yaml_int(node)
        digits = node.value.lstrip("+-")
        same = digits.isdigit() and int(digits, 10) == abs(value)  # 05: five either way
        if not node.style and _YAML11_NUMBER.match(node.value) and not same:
            self._refuse_yaml11(node, f"the integer {value}")
        return value

    def construct_yaml_float(self, node: yaml.ScalarNode) -> float:
        """A float, unless YAML 1.2 reads its plain form differently."""
        value = super().construct_yaml_float(node)
        if not node.style and _YAML11_NUMBER.match(node.value):
            self._refuse_yaml11(node, f"the number {value!r}")
        return value

    def construct_yaml_bool(self, node: yaml.ScalarNode) -> bool:
        """A boolean, unless it is a plain yes/no/on/off (text in YAML 1.2)."""
        value = super().construct_yaml_bool(node)
        if not node.style and node.value in _YAML11_BOOLEAN:  # plain: None (Python parser) or "" (libyaml)
            self._refuse_yaml11(node, f"the boolean {value}")
        return value


_ConfigLoader.add_constructor("tag:yaml.org,2002:int", _ConfigLoader.construct_yaml_int)
_ConfigLoader.add_constructor("tag:yaml.org,2002:float", _ConfigLoader.construct_yaml_float)
_ConfigLoader.add_constructor("tag:yaml.org,2002:bool", _ConfigLoader.construct_yaml_bool)



class SchemaCache:
    """Parsed JSON schemas (YAML files), each read once per file state.

    A schema is parsed again when its file's mtime or size changes; only the latest state
    of each path is kept.
    """

    def __init__(self) -> None:
        self._parsed: dict[str, tuple[tuple[int, int], dict[str, Any]]] = {}

    def get(self, path: str | Path = DEFAULT_SCHEMA) -> dict[str, Any]:
        """The parsed schema at ``path``.

        Parameters
        ----------
        path : str or Path
            The schema file; default :data:`DEFAULT_SCHEMA`.

        Returns
        -------
        dict
            The parsed schema, shared by every call: read it, do not change it
            (:func:`load_schema` gives a copy).
        """
        resolved = Path(path).resolve()
        stat = resolved.stat()
        state = (stat.st_mtime_ns, stat.st_size)
        known = self._parsed.get(str(resolved))
        if known is None or known[0] != state:
            # the pure-Python YAML parser takes about 0.1-0.4 s for the schema, libyaml's
            # about 0.01 s, which every validation would repeat
            with open(resolved, encoding="utf-8") as handle:
                known = (state, _load_yaml(handle))
            self._parsed[str(resolved)] = known
        return known[1]


#: Parsed schemas of :func:`load_schema`, per file state (the module docstring says why
#: this one cache is kept for the process).
_PROCESS_SCHEMAS = SchemaCache()


def load_schema(path: str | Path = DEFAULT_SCHEMA) -> dict[str, Any]:
    """Read the JSON schema (YAML) from ``path`` (a fresh copy; parsed once per file state)."""
    return copy.deepcopy(_PROCESS_SCHEMAS.get(path))


def shared_schema(path: str | Path = DEFAULT_SCHEMA) -> dict[str, Any]:
    """The parsed schema at ``path`` itself, shared by every caller: for code that only
    reads it (:func:`check_schema` copies every default it fills in). A copy of it costs
    about twice the schema pass of a small config (``load_schema``), and a study validates
    each of its models' configs (tests/test_config.py checks the schema is left unchanged)."""
    return _PROCESS_SCHEMAS.get(path)


def _key_path(parts: Iterator[Any] | list[Any]) -> str:
    """``config.a.b[2]``; a key that is not a plain name is shown as its cut repr
    (:func:`_shown`), so that the message stays one readable line."""
    text = "config"
    for part in parts:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += "." + (str(part) if re.fullmatch(r"[A-Za-z0-9_]{1,64}", str(part)) else _shown(part))
    return text


# values in messages: a long list, mapping or string is shown cut (an alias bomb in an allowed
# key made a 226 MB "one-line" message)
_SHORT = reprlib.Repr()
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxlist, _SHORT.maxdict, _SHORT.maxlevel = 60, 60, 8, 4, 2
#: Longest config error message, characters (roughgear.errors: the data errors' too).
MAX_MESSAGE = _MAX_MESSAGE


def _shown(value: Any) -> str:
    """``value``'s repr, cut to a few dozen characters (:data:`_SHORT`)."""
    return _SHORT.repr(value)


def _cut(message: str) -> str:
    """``message`` cut to :data:`MAX_MESSAGE` characters."""
    return cut_message(message)


def _allowed(error: jsonschema.ValidationError) -> str:
    """Human wording of what the failing schema keyword allows."""
    kind, limit = error.validator, error.validator_value
    description = error.schema.get("description") if isinstance(error.schema, dict) else None
    wording = {
        "minimum": f"must be >= {limit}",
        "maximum": f"must be <= {limit}",
        "exclusiveMinimum": f"must be > {limit}",
        "exclusiveMaximum": f"must be < {limit}",
        "enum": f"must be one of {limit}",
        "minItems": f"must have at least {limit} item(s)",
        "minProperties": f"must have at least {limit} entry(ies)",
    }.get(kind)
    if kind == "type":
        wording = f"must be of type {limit}"
        if isinstance(error.instance, bool) and limit in ("number", "integer"):
            wording += " (true/false is not a number)"
    elif kind == "pattern":
        wording = f"must match {limit!r}"
    if wording is None:
        wording = _cut(error.message)
    return f"{wording} ({description})" if description else wording


def _format_error(error: jsonschema.ValidationError, root: Mapping[str, Any]) -> str:
    """The one-line message of a schema error: key path, value and what is allowed."""
    path = list(error.absolute_path)
    if error.validator in ("additionalProperties", "unevaluatedProperties"):
        allowed = sorted(error.schema.get("properties", {}))
        known = set(allowed)
        if error.validator == "unevaluatedProperties":
            for sub in error.schema.get("allOf", []):
                ref = sub.get("$ref", "")
                if ref.startswith("#/$defs/"):
                    known |= set(root.get("$defs", {}).get(ref[8:], {}).get("properties", {}))
        unknown = sorted(set(error.instance) - known) if isinstance(error.instance, dict) else []
        name = unknown[0] if unknown else "?"
        return (f"{_key_path(path + [name])}: unknown key {name!r}; allowed keys here: "
                f"{', '.join(sorted(known))}")
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return f"{_key_path(path + [missing])}: required key is missing"
    if "propertyNames" in error.schema_path:
        return (f"{_key_path(path + [error.instance])}: the name {_shown(error.instance)} ({len(str(error.instance))} "
                f"characters) {_allowed(error)}")
    return f"{_key_path(path)} = {_shown(error.instance)}: {_allowed(error)}"


def _branch(value: Any, schema: Mapping[str, Any], root: Mapping[str, Any]) -> Mapping[str, Any]:
    """``schema`` with its ``$ref`` and its ``if``/``then``/``else`` resolved for ``value``.

    Only the form the schema uses is understood: ``if: {required: [...]}`` picks ``then``
    when ``value`` has every listed key, else ``else`` (a measured or a W-M surface).
    """
    if "$ref" in schema:
        schema = root["$defs"][schema["$ref"].split("/")[-1]]
    if "if" not in schema:
        return schema
    chosen = schema["then"] if isinstance(value, dict) and all(
        key in value for key in schema["if"].get("required", ())) else schema.get("else", {})
    chosen = _branch(value, chosen, root)
    rest = {key: item for key, item in schema.items() if key not in ("if", "then", "else")}
    return {**rest, **chosen, "properties": {**rest.get("properties", {}), **chosen.get("properties", {})},
            "allOf": [*rest.get("allOf", []), *chosen.get("allOf", [])]}


def _coerce_numbers(value: Any, schema: Mapping[str, Any], root: Mapping[str, Any]) -> Any:
    """Convert numeric strings where the schema expects numbers (YAML 1.1 '1e-9'), and
    'true'/'false' where it expects a boolean."""
    schema = _branch(value, schema, root)
    merged: dict[str, Any] = dict(schema)
    for sub in schema.get("allOf", []):
        sub = root["$defs"][sub["$ref"].split("/")[-1]] if "$ref" in sub else sub
        merged.setdefault("properties", {})
        merged["properties"] = {**sub.get("properties", {}), **merged["properties"]}
        merged.setdefault("type", sub.get("type"))
    if isinstance(value, str) and value.lower() in ("true", "false") and (
            merged.get("type") == "boolean" or any(item is True for item in merged.get("enum", []))):
        return value.lower() == "true"  # `snakemake --config` passes true/false as text
    types = merged.get("type") if isinstance(merged.get("type"), list) else [merged.get("type")]
    if "integer" in types and isinstance(value, float) and value.is_integer() and abs(value) < 2.0**53:
        return int(value)  # 1000.0 or 1e3 (YAML 1.2) where an integer is meant: the same number
    if merged.get("type") in ("number", "integer") and isinstance(value, str):
        try:
            return int(value) if merged["type"] == "integer" else float(value)
        except ValueError:
            return value
    if isinstance(value, dict):
        props = merged.get("properties", {})
        extra = merged.get("additionalProperties")
        out = {}
        for key, item in value.items():
            sub = props.get(key, extra if isinstance(extra, dict) else None)
            out[key] = _coerce_numbers(item, sub, root) if isinstance(sub, dict) else item
        return out
    if isinstance(value, list) and isinstance(merged.get("items"), dict):
        return [_coerce_numbers(item, merged["items"], root) for item in value]
    return value


def _non_finite(value: Any, path: list[Any]) -> Iterator[tuple[list[Any], float]]:
    """(key path, value) of every NaN or infinite float in ``value``, depth first."""
    if isinstance(value, float) and not math.isfinite(value):
        yield path, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _non_finite(item, path + [key])
    elif isinstance(value, list):
        for index, item in enumerate(value):
            yield from _non_finite(item, path + [index])


def _fill_defaults(value: Any, schema: Mapping[str, Any], root: Mapping[str, Any]) -> Any:
    """Insert the schema's ``default`` of every missing object key (recursively)."""
    if not isinstance(value, dict):
        return value
    schema = _branch(value, schema, root)
    props = dict(schema.get("properties", {}))
    for sub in schema.get("allOf", []):
        if "$ref" in sub:
            props = {**root["$defs"][sub["$ref"].split("/")[-1]].get("properties", {}), **props}
    for key, sub in props.items():
        if key not in value and "default" in sub:
            value[key] = copy.deepcopy(sub["default"])
        if key in value:
            value[key] = _fill_defaults(value[key], sub, root)
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict):
        for key in value:
            if key not in props:
                value[key] = _fill_defaults(value[key], extra, root)
    return value


def check_schema(config: Mapping[str, Any], schema: Mapping[str, Any]) -> dict[str, Any]:
    """The schema half of :func:`roughgear.config.validate_config`.

    Parameters
    ----------
    config : mapping
        The loaded configuration.
    schema : mapping
        The JSON schema.

    Returns
    -------
    dict
        A copy of ``config``, numeric strings converted and the schema's defaults filled
        (``surface_defaults`` keeps only what the user wrote plus schema defaults; the
        sensitivity bounds not given are the extent of the maps grid).

    Raises
    ------
    ConfigError
        On the first problem, with one line: key path, value, what is allowed.
    """
    if not isinstance(config, Mapping):
        raise ConfigError(f"config = {config!r}: must be a mapping of keys to values")
    data = _coerce_numbers(copy.deepcopy(dict(config)), schema, schema)
    for path, value in _non_finite(data, []):
        raise ConfigError(f"{_key_path(path)} = {value!r}: must be a finite number")
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    # an entry that fails a subschema also fails unevaluatedProperties: report the cause
    specific = [e for e in errors if e.validator != "unevaluatedProperties"]
    if errors:
        best = jsonschema.exceptions.best_match(specific or errors)
        raise ConfigError(_cut(_format_error(best, schema)))
    user_surface_defaults = data.get("surface_defaults", {})
    data = _coerce_numbers(_fill_defaults(data, schema, schema), schema, schema)
    data["surface_defaults"] = {
        **copy.deepcopy(schema["properties"]["surface_defaults"]["default"]), **user_surface_defaults
    }
    bounds = data["sensitivity"]["bounds"]
    for key in ("torque", "speed_rpm", "fractal_dimension", "fractal_roughness"):
        if bounds.get(key) is None:  # default: the extent of the maps grid, so the two rankings compare
            bounds[key] = [min(data["maps"][key]), max(data["maps"][key])]
    return data


#: Values (scalars, lists and mappings, each counted once per place it appears after
#: aliases are expanded) a config file may hold: a study has a few hundred; a file whose
#: aliases expand beyond this (a "billion laughs" of a few hundred bytes) is refused before
#: roughgear walks it. (Snakemake's own reader has by then merged a ``--configfile`` into
#: its config, which walks nested mappings: a deep mapping bomb costs it seconds first.)
MAX_CONFIG_VALUES = 100_000
_SATURATED_SIZE = 2**62


def _expanded_size(root: yaml.Node) -> int:
    """Values of a composed YAML graph with its aliases expanded (shared nodes counted at
    every place they appear), computed once per distinct node and saturated."""
    sizes: dict[int, int] = {}

    def size(node: yaml.Node) -> int:
        """Expanded values of ``node`` (memoised in ``sizes``)."""
        known = sizes.get(id(node))
        if known is not None:
            return known
        sizes[id(node)] = _SATURATED_SIZE  # a node that contains itself expands without end
        if isinstance(node, yaml.ScalarNode):
            total = 1
        elif isinstance(node, yaml.SequenceNode):
            total = 1 + sum(size(child) for child in node.value)
        else:
            total = 1 + sum(size(key) + size(value) for key, value in node.value)
        sizes[id(node)] = min(total, _SATURATED_SIZE)
        return sizes[id(node)]

    return size(root)


#: Largest config file read, bytes (4 MiB). A study is about 10 kB (config/config.yaml);
#: a file is checked against this before a byte of it is read, as a data file is against
#: ``data_files.max_megabytes`` (:func:`roughgear.io.check_data_file`): a config file cannot
#: take its bound from its own contents, so this one is fixed. Without it a 196 MB YAML was
#: composed for 74 s, to a MemoryError.
MAX_CONFIG_BYTES = 4 * 2**20

#: Deepest nesting of mappings and lists in a config file (a study nests 6 levels). Checked
#: on the parser's events before the document is composed: libyaml's composer recurses in C,
#: once per level, and a file of 100 000 "[" (200 kB) crashed the interpreter (a
#: segmentation fault) where 20 000 still gave a RecursionError.
MAX_CONFIG_DEPTH = 64


def _refused(message: str) -> ConfigError:
    """A ConfigError of ``message`` on one line, cut to :data:`MAX_MESSAGE` characters."""
    return ConfigError(_cut(message.replace("\r", " ").replace("\n", " ")))


def _file_kind(mode: int) -> str:
    """What a file that is not a regular file is, for a message."""
    return ("a directory" if stat.S_ISDIR(mode) else "a FIFO" if stat.S_ISFIFO(mode)
            else "a character device" if stat.S_ISCHR(mode) else "a block device" if stat.S_ISBLK(mode)
            else "a socket" if stat.S_ISSOCK(mode) else "not a regular file")


def _config_text(path: str | Path) -> str:
    """The text of config file ``path``, refused before a byte is read when it is not a
    regular file (a directory; a FIFO, whose read would block; a device such as /dev/zero,
    which never ends) or is larger than :data:`MAX_CONFIG_BYTES`."""
    shown = repr(str(path))
    try:
        info = os.stat(path)  # follows a symbolic link to what it names
    except FileNotFoundError as exc:
        raise _refused(f"config file {shown} does not exist") from exc
    except (OSError, ValueError) as exc:  # no permission, a name too long, a NUL in it
        raise _refused(f"config file {shown}: cannot be read ({getattr(exc, 'strerror', None) or exc})") from exc
    if not stat.S_ISREG(info.st_mode):
        raise _refused(f"config file {shown}: is {_file_kind(info.st_mode)}; allowed: a regular file")
    too_large = (f"allowed: at most {MAX_CONFIG_BYTES} bytes ({MAX_CONFIG_BYTES / 2**20:g} MiB; a study's "
                 "config is about 10 kB, data belong in data files)")
    if info.st_size > MAX_CONFIG_BYTES:
        raise _refused(f"config file {shown}: {info.st_size} bytes ({info.st_size / 2**20:.4g} MiB); {too_large}")
    try:
        # non-blocking: a FIFO put in the file's place after the check must not hang the open
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(descriptor, "rb") as handle:
            mode = os.fstat(handle.fileno()).st_mode
            if not stat.S_ISREG(mode):
                raise _refused(f"config file {shown}: is {_file_kind(mode)}; allowed: a regular file")
            data = handle.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise _refused(f"config file {shown}: cannot be read ({exc.strerror or exc})") from exc
    if len(data) > MAX_CONFIG_BYTES:  # it grew after the check
        raise _refused(f"config file {shown}: more than {MAX_CONFIG_BYTES} bytes; {too_large}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _refused(f"config file {shown}: the byte {data[exc.start]:#04x} at offset {exc.start} is not UTF-8; "
                       "allowed: UTF-8 text") from exc


_OPENING_EVENTS = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
_CLOSING_EVENTS = (yaml.MappingEndEvent, yaml.SequenceEndEvent)
_VALUE_EVENTS = (yaml.ScalarEvent, yaml.AliasEvent, *_OPENING_EVENTS)


def _check_events(text: str, shown: str) -> None:
    """Refuse, from the parser's events alone (nothing composed yet), a document nested
    deeper than :data:`MAX_CONFIG_DEPTH` or holding more than :data:`MAX_CONFIG_VALUES`
    values as written (an alias counted once; :func:`_expanded_size` counts what aliases
    expand to, after composing)."""
    loader = _ConfigLoader(text)
    depth = values = 0
    try:
        while loader.check_event():
            event = loader.get_event()
            if isinstance(event, _CLOSING_EVENTS):
                depth -= 1
                continue
            if not isinstance(event, _VALUE_EVENTS):
                continue
            values += 1
            if values > MAX_CONFIG_VALUES:
                raise _refused(f"config file {shown}, line {event.start_mark.line + 1}: more than "
                               f"{MAX_CONFIG_VALUES} values; allowed: at most {MAX_CONFIG_VALUES} (a study "
                               "needs a few hundred; data belong in data files)")
            if isinstance(event, _OPENING_EVENTS):
                depth += 1
                if depth > MAX_CONFIG_DEPTH:
                    raise _refused(f"config file {shown}, line {event.start_mark.line + 1}: mappings and "
                                   f"lists nested more than {MAX_CONFIG_DEPTH} levels deep; allowed: at most "
                                   f"{MAX_CONFIG_DEPTH} (a study nests 6)")
    finally:
        loader.dispose()


def read_config_file(path: str | Path) -> dict[str, Any]:
    """Read a YAML config file without validating it.

    Keys must be text and appear once per mapping, and a plain scalar that YAML 1.1 and
    YAML 1.2 read differently (0100, 1:30, 1_000, yes/no/on/off) is refused: Snakemake's
    reader and this one would otherwise disagree, or a typo pass as a number.

    Raises
    ------
    ConfigError
        One line of at most :data:`MAX_MESSAGE` characters naming the file: if it is
        missing, not a regular file (a directory, a FIFO, a device), larger than
        :data:`MAX_CONFIG_BYTES`, not UTF-8, not YAML, nested deeper than
        :data:`MAX_CONFIG_DEPTH`, not a mapping at its top level, holds such a key or
        scalar (naming the line), or holds more than :data:`MAX_CONFIG_VALUES` values,
        as written or once its aliases are expanded. The file kind and size are checked
        before a byte is read, the nesting and the values as written before the document
        is composed, the expanded values before it is constructed.
    """
    shown = repr(str(path))
    text = _config_text(path)
    try:
        _check_events(text, shown)
        loader = _ConfigLoader(text)
        try:
            node = loader.get_single_node()
            if node is not None:
                size = _expanded_size(node)
                if size > MAX_CONFIG_VALUES:
                    raise _refused(
                        f"config file {shown}: its aliases expand to "
                        f"{'more than ' if size >= _SATURATED_SIZE else ''}{size} values; allowed: "
                        f"at most {MAX_CONFIG_VALUES} (a study needs a few hundred)")
            raw = None if node is None else loader.construct_document(node)
        finally:
            loader.dispose()
    except RecursionError as exc:
        raise _refused(f"config file {shown}: nested too deeply; allowed: a few levels "
                       "of mappings and lists") from exc
    except _ConfigFormError as exc:
        raise _refused(f"config file {shown}, line {exc.line}: {exc}") from exc
    except yaml.YAMLError as exc:
        raise _refused(f"config file {shown} is not valid YAML: {exc}") from exc
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise _refused(f"config file {shown}: top level must be a mapping of keys, got {type(raw).__name__}")
    return raw


def merge_overrides(base: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with ``overrides`` merged in recursively (mappings merge, other values replace)."""
    merged = copy.deepcopy(dict(base))
    for key, value in overrides.items():
        if isinstance(value, Mapping) and isinstance(merged.get(key), Mapping):
            merged[key] = merge_overrides(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged
