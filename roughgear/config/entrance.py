"""The ways in: a config or a study validated with every check made before any job.

- :func:`validate_config` (and :func:`load_config`, from a file): the schema
  (:func:`roughgear.config.schema.check_schema`), then the cross-key and physical checks
  (:func:`roughgear.config.feasibility.check_cross_keys`); the result is a
  :class:`~roughgear.config.cache.ValidatedConfig` carrying the
  :class:`~roughgear.config.cache.ConfigCache` it was validated with;
- :func:`load_study`: a study file with its models resolved
  (:func:`roughgear.study.resolve_study`);
- :func:`workflow_config` and :func:`workflow_study`: what ``workflow/rules/common.smk``
  runs at every Snakefile parse: the ``--configfile``/``--config`` rules, the config files
  read again by the strict reader, the data files named in the config checked, then each
  model's config validated. :func:`workflow_study` makes one
  :class:`~roughgear.config.cache.ConfigCache` for the parse (the schema read once, the
  data files once per content through ``.snakemake/roughgear``) and every config of the
  study it returns carries it; nothing is kept at module level.

:func:`validate_config` lives here and not with the schema engine because it runs the
feasibility checks too, which need the science; :mod:`roughgear.config.schema` needs none.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

# io through its module, so that a test's monkeypatch of read_measured_stiffness is seen here
from roughgear import io as rio
from roughgear.config.cache import ConfigCache, ValidatedConfig
from roughgear.config.feasibility import check_cross_keys
from roughgear.config.resolve import fill_gear_blanks
from roughgear.config.schema import check_schema, merge_overrides, read_config_file, shared_schema
from roughgear.study import Study, resolve_study
from roughgear.vibration import check_measured_vibration

__all__ = ["load_config", "load_study", "recheck_config", "validate_config", "workflow_config", "workflow_study"]


def validate_config(config: Mapping[str, Any], schema: Mapping[str, Any] | None = None, *,
                    cache: ConfigCache | None = None) -> ValidatedConfig:
    """Validate ``config`` and return a copy with defaults filled in.

    Parameters
    ----------
    config : mapping
        The loaded configuration.
    schema : mapping, optional
        The JSON schema; default :data:`~roughgear.config.schema.DEFAULT_SCHEMA`.
    cache : ConfigCache, optional
        Where the fits of measured surfaces are kept (and looked up); default a new one.

    Returns
    -------
    ValidatedConfig
        The validated configuration (a dict), numeric strings converted and defaults
        filled (``surface_defaults`` keeps only what the user wrote plus schema defaults),
        carrying ``cache``.

    Raises
    ------
    ConfigError
        On the first problem, with one line: key path, value, what is allowed.
    DataError
        For a measured surface's file that cannot be used.
    """
    schema = shared_schema() if schema is None else schema
    checked = ValidatedConfig(fill_gear_blanks(check_schema(config, schema)), cache)
    check_cross_keys(checked)
    return checked


def recheck_config(config: Mapping[str, Any], cache: ConfigCache | None = None) -> ValidatedConfig:
    """Validate again a validated config whose values were changed inside the schema's bounds.

    A robustness variation (:func:`roughgear.study.resolve_study`) is a model's validated
    config with one number set to a value its own schema entry also bounds (a damping
    ratio, a tolerance share, 0 to 1): its schema pass would fill the same defaults and
    convert nothing, so only the cross-key and physical checks run again
    (:func:`roughgear.config.feasibility.check_cross_keys`), a third of
    :func:`validate_config`'s time (tests/test_models.py checks both give the same config).

    Parameters
    ----------
    config : mapping
        The changed config (a copy of a :class:`ValidatedConfig`).
    cache : ConfigCache, optional
        Default the cache ``config`` carries.

    Raises
    ------
    ConfigError
        As :func:`validate_config`'s physical checks.
    """
    checked = ValidatedConfig(config, cache if cache is not None else getattr(config, "cache", None))
    check_cross_keys(checked)
    return checked


def load_config(path: str | Path, schema: Mapping[str, Any] | None = None) -> ValidatedConfig:
    """Read a YAML config file and validate it (:func:`validate_config`)."""
    return validate_config(read_config_file(path), schema)


def _study(raw: Mapping[str, Any], checked: ValidatedConfig,
           validate: Callable[[Mapping[str, Any]], dict[str, Any]],
           recheck: Callable[[Mapping[str, Any]], dict[str, Any]] | None = None) -> Study:
    """:func:`~roughgear.study.resolve_study`, its ``config`` the validated study itself
    (which carries the cache; ``resolve_study`` keeps a plain copy)."""
    return dataclasses.replace(resolve_study(raw, checked, validate, recheck), config=checked)


def load_study(path: str | Path, schema: Mapping[str, Any] | None = None) -> Study:
    """Read a study file and resolve its models (:func:`roughgear.study.resolve_study`).

    The study and its models share one :class:`~roughgear.config.cache.ConfigCache`.
    """
    raw = read_config_file(path)
    schema = shared_schema() if schema is None else schema
    cache = ConfigCache()
    return _study(raw, validate_config(raw, schema, cache=cache),
                  lambda merged: validate_config(merged, schema, cache=cache),
                  lambda changed: recheck_config(changed, cache))


def workflow_config(config: Mapping[str, Any], *, configfile_given: bool,
                    default_configfile: str | Path, schema_path: str | Path,
                    configfiles: Sequence[str | Path] = (),
                    cache_dir: str | Path | None = None,
                    cache: ConfigCache | None = None) -> ValidatedConfig:
    """The config a workflow run uses, validated with every check made before any job.

    What ``workflow/rules/common.smk`` runs at the top of every ``snakemake`` call
    (through :func:`workflow_study`; the refusal tests call it): a config file given with
    ``--configfile`` replaces the default config whole, ``--config`` overrides merge into
    it; then the schema and cross-key checks (:func:`validate_config`), then the data files
    named in the config (measured stiffness of the specimens, measured vibration records).
    ``configfiles`` are the files given with ``--configfile``: Snakemake has read them into
    ``config`` with its own YAML reader, and each is read again by
    :func:`~roughgear.config.schema.read_config_file` for the refusals that reader does
    not make (keys that are not text, duplicate keys, YAML 1.1 forms). With ``cache_dir``
    (the Snakefile gives ``.snakemake/roughgear``), a data file is parsed once per content
    (:class:`roughgear.io.DataCheckCache`): a dry run or ``--unlock`` after the first call
    only stats it; its type and size are checked every time.

    Parameters
    ----------
    config : mapping
        Snakemake's ``config`` (the ``--configfile`` files and ``--config`` overrides).
    configfile_given : bool
        Whether ``--configfile`` was given (else ``config`` holds overrides only).
    default_configfile, schema_path : str or Path
        ``config/config.yaml`` and the schema.
    configfiles : sequence of path, optional
        The ``--configfile`` files.
    cache_dir : str or Path, optional
        Where the data-file cache lives; ignored when ``cache`` is given.
    cache : ConfigCache, optional
        The cache of the parse (:func:`workflow_study` passes its own); default a new one,
        backed by ``cache_dir`` when that is given.

    Returns
    -------
    ValidatedConfig
        The validated study config, carrying the cache.

    Raises
    ------
    ConfigError
        For a config value out of range, naming the key, the value and what is allowed.
    DataError
        For a data file that cannot be used.
    """
    for path in configfiles if configfile_given else ():
        read_config_file(path)
    raw = dict(config) if configfile_given else merge_overrides(read_config_file(default_configfile),
                                                                config)
    if cache is None:
        cache = ConfigCache(None if cache_dir is None else rio.DataCheckCache(cache_dir))
    checked = validate_config(raw, cache.schema(schema_path), cache=cache)
    limit = rio.data_file_limit(checked)
    for case in checked["specimens"]["cases"].values():
        path = case.get("measured_stiffness")
        if not path:
            continue
        rio.check_data_file(path, "measured stiffness file", limit)  # before any read or hash
        if cache.data is None:
            rio.read_measured_stiffness(path, max_bytes=limit)
        else:
            cache.data.result(path, f"measured_stiffness:{limit}",
                              lambda path=path: rio.read_measured_stiffness(path, max_bytes=limit) is not None)
    check_measured_vibration(checked, cache.data)
    return checked


def workflow_study(config: Mapping[str, Any], *, configfile_given: bool,
                   default_configfile: str | Path, schema_path: str | Path,
                   configfiles: Sequence[str | Path] = (),
                   cache_dir: str | Path | None = None) -> Study:
    """The :class:`~roughgear.study.Study` a workflow run uses: :func:`workflow_config`, then
    each model's config (the study with the model's overlay) validated the same way.

    The parameters are :func:`workflow_config`'s. One
    :class:`~roughgear.config.cache.ConfigCache` serves the whole parse: the schema is
    read once, and the study's config and every model's carry the cache, so that the
    rules' params and resources find a measured surface's fit there.

    Raises
    ------
    ConfigError
        For a config value out of range, in the study or in a model's overlay.
    DataError
        For a data file that cannot be used.
    """
    cache = ConfigCache(None if cache_dir is None else rio.DataCheckCache(cache_dir))
    checked = workflow_config(config, configfile_given=configfile_given,
                              default_configfile=default_configfile, schema_path=schema_path,
                              configfiles=configfiles, cache=cache)
    raw = dict(config) if configfile_given else merge_overrides(read_config_file(default_configfile),
                                                                config)
    schema = cache.schema(schema_path)
    return _study(raw, checked, lambda merged: validate_config(merged, schema, cache=cache),
                  lambda changed: recheck_config(changed, cache))
