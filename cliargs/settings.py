"""Configurations as data: frozen dataclasses whose fields declare their command-line options.

A field made with :func:`setting` is an option: its flag is the field's name (``rex_alpha`` is
``--rex-alpha``), its default the field's, its help and value type beside it. A field whose
value is itself such a dataclass is a section (:func:`section`): its options join the parser
as a group, under the same names, or under ``prefix`` when the section is another package's
settings (``prefix="rex"``: ``RexSettings.horizon`` is ``--rex-horizon``). So a setting has one
spelling from its flag to the code that reads it, and one place for its default.

:func:`add_options` puts a configuration's options on a parser, :func:`from_args` builds the
configuration from what argparse parsed, and :func:`to_dict` / :func:`from_dict` give the JSON
that identifies an experiment's runs (:func:`identity`: without the fields marked
``identity=False``, which never change a result).
"""

from __future__ import annotations

import argparse
import dataclasses
import types
import typing
from collections.abc import Callable, Sequence
from typing import Any

from .errors import ConfigError

_OPTION = "cliargs.option"  # the metadata key of a field that is an option
_PREFIX = "cliargs.prefix"  # ... of a section
_IDENTITY = "cliargs.identity"  # False: the field never changes a result
_ALIASES = "cliargs.aliases"  # ... of an option's other flags


def setting(default: Any = dataclasses.MISSING, *, help: str,
            type: Callable[[str], Any] | None = None, choices: Sequence[str] | None = None,
            metavar: str | None = None, identity: bool = True,
            default_factory: Any = dataclasses.MISSING, aliases: tuple[str, ...] = ()) -> Any:
    """A dataclass field that is a command-line option (``aliases``: other flags of it). A
    tuple default makes a list option (its ``type`` parses the comma-separated text); a
    ``bool`` default of ``False`` a switch."""
    option = {"help": help, "type": type, "choices": choices, "metavar": metavar}
    return dataclasses.field(default=default, default_factory=default_factory,
                             metadata={_OPTION: option, _IDENTITY: identity,
                                       _ALIASES: tuple(aliases)})


def section(factory: Callable[[], Any], *, prefix: str = "") -> Any:
    """A dataclass field holding a settings dataclass (made by ``factory``, its default)."""
    return dataclasses.field(default_factory=factory, metadata={_PREFIX: prefix})


def fixed(default: Any, *, identity: bool = True) -> Any:
    """A dataclass field that is no option (set in code; still part of the JSON)."""
    return dataclasses.field(default=default, metadata={_IDENTITY: identity})


def _flag(prefix: str, name: str) -> str:
    return "--" + "-".join(p for p in (prefix, name) if p).replace("_", "-")


def _is_section(f: dataclasses.Field) -> bool:
    return _PREFIX in f.metadata


def _show(value: Any) -> Any:
    """A default as argparse should see it: a list option's as its comma-separated text."""
    if isinstance(value, tuple) and value:  # an empty one stays (), argparse parses no text
        return ",".join(str(v) for v in value)
    return value


def add_options(parser: argparse.ArgumentParser, defaults: Any, prefix: str = "",
                dest: str = "", group: Any = None) -> None:
    """The options of the configuration ``defaults`` (an instance, whose values are the
    defaults shown, or the class when a field has no default: that option is required), each
    section's in an argument group named after it. A ``bool`` field is a switch (``--x``, or
    ``--x``/``--no-x`` when it defaults to true); any other field that is no ``str`` must name
    its ``type``."""
    hints = typing.get_type_hints(type(defaults) if not isinstance(defaults, type) else defaults)
    for f in dataclasses.fields(defaults):
        value = _default(defaults, f)
        if _is_section(f):
            add_options(parser, value, f.metadata[_PREFIX] or prefix, f"{dest}{f.name}.",
                        parser.add_argument_group(f"{f.name.replace('_', ' ')} settings"))
        elif _OPTION in f.metadata:
            flag = _flag(prefix, f.name)
            option = _argument(f, hints[f.name], value, flag)
            (group or parser).add_argument(flag, *f.metadata.get(_ALIASES, ()),
                                           dest=f"{dest}{f.name}", **option)


def _argument(f: dataclasses.Field, kind: Any, value: Any, flag: str) -> dict:
    """argparse's keywords for the option of field ``f`` (annotated ``kind``)."""
    option = {k: v for k, v in f.metadata[_OPTION].items() if v is not None}
    option["help"] = option["help"].replace("%", "%%")
    if kind is bool:
        option["action"] = "store_true" if value is False else argparse.BooleanOptionalAction
        if value is not False:
            option["default"] = value
        return option
    if "type" not in option and str not in _alternatives(kind):
        raise TypeError(f"{f.name}: a {kind} setting needs a type= to parse its text")
    if "choices" not in option:
        option.setdefault("metavar", flag.removeprefix("--").replace("-", "_").upper())
    if value is dataclasses.MISSING:
        option["required"] = True
    else:
        option["default"] = _show(value)
    return option


def _default(defaults: Any, f: dataclasses.Field) -> Any:
    """The field's value in the instance ``defaults``, or the class's default (MISSING)."""
    if not isinstance(defaults, type):
        return getattr(defaults, f.name)
    return f.default_factory() if f.default_factory is not dataclasses.MISSING else f.default


def from_args(cls: type, args: argparse.Namespace, dest: str = "", base: Any = None,
              **given: Any) -> Any:
    """The configuration ``cls`` of the parsed options, starting from ``base`` (a section's
    default instance: what no option sets stays as it made it). ``given``: values of fields
    that are no options or that the command line resolved itself, by dotted path
    (``**{"symbol.taught_symbol": ...}``)."""
    hints = typing.get_type_hints(cls)
    values = {}
    for f in dataclasses.fields(cls):
        inner = {k.partition(".")[2]: v for k, v in given.items()
                 if k.partition(".")[0] == f.name and "." in k}
        if f.name in given:
            values[f.name] = given[f.name]
        elif _is_section(f):
            values[f.name] = from_args(hints[f.name], args, f"{dest}{f.name}.",
                                       f.default_factory(), **inner)
        elif _OPTION in f.metadata:
            value = getattr(args, f"{dest}{f.name}")
            values[f.name] = tuple(value) if isinstance(value, list) else value
    return dataclasses.replace(base, **values) if base is not None else cls(**values)


def to_dict(config: Any, identity_only: bool = False) -> dict:
    """The configuration as JSON-ready data (tuples as lists, sections as nested dicts);
    ``identity_only``: without the fields marked ``identity=False``."""
    out = {}
    for f in dataclasses.fields(config):
        if identity_only and not f.metadata.get(_IDENTITY, True):
            continue
        value = getattr(config, f.name)
        if dataclasses.is_dataclass(value):
            value = to_dict(value, identity_only)
        elif isinstance(value, tuple):
            value = list(value)
        out[f.name] = value
    return out


def identity(config: Any) -> dict:
    """What decides an experiment's results: :func:`to_dict` without the fields that never
    change one (``identity=False``)."""
    return to_dict(config, identity_only=True)


def from_dict(cls: type, data: dict, where: str = "the configuration") -> Any:
    """The configuration ``cls`` that :func:`to_dict` wrote; a key ``cls`` does not know, or
    a missing one without a default, is a :class:`ConfigError` naming it."""
    hints = typing.get_type_hints(cls)
    known = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise ConfigError(f"{where}: unknown settings {', '.join(unknown)} for "
                          f"{cls.__name__}; expected {', '.join(known)}")
    values = {}
    for name, value in data.items():
        kind = hints[name]
        section_type = next((t for t in _alternatives(kind) if dataclasses.is_dataclass(t)),
                            None)
        if section_type is not None and isinstance(value, dict):
            value = from_dict(section_type, value, f"{where}: {name}")
        elif isinstance(value, list) and any(typing.get_origin(t) is tuple
                                             for t in _alternatives(kind)):
            value = tuple(value)
        values[name] = value
    missing = [f.name for f in dataclasses.fields(cls) if f.name not in values
               and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if missing:
        raise ConfigError(f"{where}: no {', '.join(missing)} for {cls.__name__}")
    return cls(**values)


def _alternatives(kind: Any) -> tuple:
    """The types of a union (``int | None``: int and None), or the type itself."""
    if typing.get_origin(kind) in (typing.Union, types.UnionType):
        return typing.get_args(kind)
    return (kind,)


def replaced(config: Any, changes: dict[str, Any]) -> Any:
    """``config`` with the settings at the dotted paths of ``changes`` replaced
    (``{"symbol.grounding": ("passive",), "steps": 3}``); an unknown path is a
    :class:`ConfigError`."""
    here: dict[str, Any] = {}
    inner: dict[str, dict[str, Any]] = {}
    names = {f.name for f in dataclasses.fields(config)}
    for path, value in changes.items():
        head, _, rest = path.partition(".")
        if head not in names:
            raise ConfigError(f"{type(config).__name__} has no setting {head!r} ({path})")
        if rest:
            inner.setdefault(head, {})[rest] = value
        else:
            here[head] = value
    for head, nested in inner.items():
        here[head] = replaced(getattr(config, head), nested)
    return dataclasses.replace(config, **here)
