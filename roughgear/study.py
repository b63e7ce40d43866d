"""A study: its run name, its models resolved from their overlays, and which file serves what.

A study is one config file. Its ``models`` section names the models it runs, each an
*overlay* of config sections on the study (the paper's model is the empty overlay), in the
way PyPSA-Eur resolves a scenario: the model's config is the study's config with the
overlay merged in (mappings merge key by key, other values replace), validated by the same
schema and cross-key checks as the study itself. ``extends`` starts a model from another
model's overlay. Every stage, slice and script then works on one model's config; there is
no second code path for any model.

Each model writes under ``results/{run}/{model}/`` (:mod:`roughgear.layout`). A stage of
one realisation whose parameters, and those of every stage before it, equal an earlier
model's reads that model's file instead of computing it again (:meth:`Study.home`): the
models ``complete`` and ``complete_deviations`` differ only in their dynamics, so the
second reads the first's surfaces, asperities, contact curves and mesh tables, and every
model reads the paper model's one-flank W-M surfaces.

Which model computes a shared file, and which is the study's reference model (the one the
figures of several models are drawn against, the BEM check and the measured vibration
are of), does not depend on the order of the ``models`` section: it is the model of the
smallest overlay (the fewest config values it sets; the paper's empty one), ties broken by
name (:attr:`Study.precedence`). Reordering the models of a study file changes no path and
reruns nothing.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from roughgear.errors import ConfigError

__all__ = ["Study", "resolve_study", "model_overlay", "variation_name", "CONTACT_STAGES",
           "OVERLAY_SECTIONS", "ROBUSTNESS_KEYS"]

#: Config sections a model may overlay (the others belong to the whole study).
OVERLAY_SECTIONS = ("surface_defaults", "surfaces", "materials", "contact", "asperities", "specimens",
                    "gear", "mesh", "dynamics", "deviations", "maps", "sensitivity")

#: The per-realisation stages a model may share with an earlier one, in chain order.
CONTACT_STAGES = ("surface", "two_flank", "asperities", "contact", "mesh")

#: Model-level keys that are not config sections.
_MODEL_KEYS = ("description", "extends", "scope")


def model_overlay(models: Mapping[str, Mapping[str, Any]], name: str) -> dict[str, Any]:
    """The config overlay of model ``name``: its ``extends`` chain merged, then its own sections.

    Raises
    ------
    ConfigError
        For an ``extends`` naming no model of the study, or a cycle of them.
    """
    from roughgear.config import merge_overrides

    chain, current = [], name
    while current is not None:
        if current in chain:
            raise ConfigError(f"config.models.{name}.extends: the chain {' -> '.join([*chain, current])} "
                              "is a cycle; allowed: a chain that ends at a model without extends")
        if current not in models:
            raise ConfigError(f"config.models.{chain[-1]}.extends = {current!r}: no such model; "
                              f"known: {', '.join(m for m in models if m != chain[-1])}")
        chain.append(current)
        current = models[current].get("extends")
    overlay: dict[str, Any] = {}
    for model in reversed(chain):
        own = {key: value for key, value in models[model].items() if key not in _MODEL_KEYS}
        overlay = merge_overrides(overlay, own)
    return overlay


def _leaves(value: Any) -> int:
    """The number of values a nested mapping sets (an empty mapping sets none)."""
    if isinstance(value, Mapping):
        return sum(_leaves(item) for item in value.values())
    return 1


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, default=str)


@dataclass(frozen=True)
class Study:
    """A validated study: the run, its models' configs, their scopes and shared files.

    Attributes
    ----------
    config : dict
        The study's own validated config (the paper model's, when its overlay is empty).
    run : str
        The run name: results go under ``results/{run}/``.
    models : dict of str to dict
        Each model's resolved and validated config, in the study's order.
    descriptions : dict of str to str
        Each model's one-line description ("" if none).
    scopes : dict of str to dict
        Each model's ``scope`` (``surfaces``, ``seeds``; None = all).
    overlay_sizes : dict of str to int
        The number of config values each model's overlay sets (its ``extends`` chain
        merged), which orders :attr:`precedence`.
    variations : dict of str to dict
        The robustness variations (config ``robustness``): a model of :attr:`models` that
        is its ``base`` model with one assumed value changed (``key``, ``value``). They are
        not among :attr:`precedence` (the study's own models, run by default) and are run
        only by the ``robustness`` target.
    """

    config: dict[str, Any]
    run: str
    models: dict[str, dict[str, Any]]
    descriptions: dict[str, str]
    scopes: dict[str, dict[str, Any]]
    overlay_sizes: dict[str, int] = field(default_factory=dict)
    variations: dict[str, dict[str, Any]] = field(default_factory=dict)
    #: answers of :meth:`home`, :meth:`stage_signature` and :meth:`realisations`, which the
    #: workflow asks for every job (a study's configs are not changed once resolved)
    _memo: dict[tuple[Any, ...], Any] = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def names(self) -> list[str]:
        """The study's model names, in the study's order (not the robustness variations)."""
        return [name for name in self.models if name not in self.variations]

    @property
    def precedence(self) -> list[str]:
        """The study's models (not the robustness variations) by the size of their overlay
        (config values set), then by name: independent of the order of the ``models``
        section."""
        return sorted(self.names, key=lambda name: (self.overlay_sizes[name], name))

    @property
    def search_order(self) -> list[str]:
        """The order in which a shared file is looked for (:meth:`home`): :attr:`precedence`,
        then the robustness variations by name (a variation reads its base's files, never the
        other way round)."""
        return self.precedence + sorted(self.variations)

    @property
    def reference(self) -> str:
        """The study's reference model, the first of :attr:`precedence` (the paper's, with
        its empty overlay, in the default study)."""
        return self.precedence[0]

    def model_config(self, model: str) -> dict[str, Any]:
        """The resolved config of ``model``."""
        return self.models[model]

    # -- scope -------------------------------------------------------------------------
    def surfaces(self, model: str, *, specimens: bool = False) -> list[str]:
        """The graded (config ``surfaces``) surfaces ``model`` runs, in config order, and with
        ``specimens`` its specimens after them."""
        from roughgear.config import specimen_names

        cfg = self.models[model]
        names = list(cfg["surfaces"]) + (specimen_names(cfg) if specimens else [])
        chosen = self.scopes[model].get("surfaces")
        return [name for name in names if chosen is None or name in chosen]

    def specimens(self, model: str) -> list[str]:
        """The specimens ``model`` runs (all of them, or none: Figs. 9-11 need every one)."""
        from roughgear.config import specimen_names

        names = specimen_names(self.models[model])
        chosen = self.scopes[model].get("surfaces")
        return names if chosen is None or all(name in chosen for name in names) else []

    def seeds(self, model: str, surface: str) -> list[int]:
        """The realisations of ``surface`` that ``model`` runs."""
        from roughgear.config import surface_seeds

        chosen = self.scopes[model].get("seeds")
        return [seed for seed in surface_seeds(self.models[model], surface)
                if chosen is None or seed in chosen]

    def realisations(self, model: str, *, specimens: bool = False) -> list[tuple[str, int]]:
        """The (surface, seed) pairs ``model`` runs, in config order (a dynamics job's order)."""
        key = ("realisations", model, bool(specimens))
        if key not in self._memo:
            names = self.surfaces(model) + (self.specimens(model) if specimens else [])
            self._memo[key] = tuple((name, seed) for name in names for seed in self.seeds(model, name))
        return list(self._memo[key])

    # -- sharing -----------------------------------------------------------------------
    def stage_signature(self, stage: str, model: str, surface: str) -> str:
        """The parameters of ``stage`` and of every stage before it, for ``surface`` in ``model``.

        Two models with the same signature compute the same file, so the later one reads the
        earlier one's (:meth:`home`).
        """
        key = ("signature", stage, model, surface)
        if key in self._memo:
            return self._memo[key]
        from roughgear import slices

        cfg = self.models[model]
        flanks = int(cfg["contact"]["flanks"])
        parts: list[Any] = []
        for step in CONTACT_STAGES[:CONTACT_STAGES.index(stage) + 1]:
            if step == "two_flank":
                parts.append({"flanks": flanks})
                if flanks == 2:
                    parts.append(slices.rule_slice("two_flank", cfg, surface=surface))
            elif step != "mesh" or surface in cfg["surfaces"]:
                parts.append(slices.rule_slice(step, cfg, surface=surface))
        self._memo[key] = _canonical(parts)
        return self._memo[key]

    def home(self, stage: str, model: str, surface: str, seed: int) -> str:
        """The model whose file of ``stage`` serves (``model``, ``surface``, ``seed``).

        The first model of :attr:`precedence` that runs the realisation and has the same
        :meth:`stage_signature` (``model`` itself at the latest).
        """
        key = ("home", stage, model, surface, int(seed))
        if key not in self._memo:
            wanted = self.stage_signature(stage, model, surface)
            found = model
            order = self.search_order
            for other in order[:order.index(model)]:
                runs = (surface, int(seed)) in self.realisations(other, specimens=True)
                if runs and self.stage_signature(stage, other, surface) == wanted:
                    found = other
                    break
            self._memo[key] = found
        return self._memo[key]

    def aggregate_home(self, stage: str, model: str, surface: str) -> str:
        """The model whose per-surface gather of ``stage`` (a seed ensemble) serves ``model``:
        the home of every seed when they share one and it runs the same seeds, else ``model``."""
        seeds = self.seeds(model, surface)
        homes = {self.home(stage, model, surface, seed) for seed in seeds}
        if len(homes) == 1:
            home = homes.pop()
            if self.seeds(home, surface) == seeds:
                return home
        return model

    def owns(self, stage: str, model: str) -> list[tuple[str, int]]:
        """The realisations whose ``stage`` file ``model`` writes itself."""
        pairs = self.realisations(model, specimens=stage != "mesh")
        if stage == "two_flank" and int(self.models[model]["contact"]["flanks"]) != 2:
            return []
        return [(surface, seed) for surface, seed in pairs
                if self.home(stage, model, surface, seed) == model]

    def own_contact(self, model: str) -> bool:
        """Whether ``model`` computes contact curves of its own (else its contact figures and
        checks would be another model's again)."""
        return bool(self.owns("contact", model))

    def flank_stage(self, model: str) -> str:
        """The stage whose file the asperity search of ``model`` reads: ``two_flank`` on two
        rough flanks, else the W-M ``surface`` itself."""
        return "two_flank" if int(self.models[model]["contact"]["flanks"]) == 2 else "surface"

    def with_deviations(self, model: str) -> bool:
        """Whether ``model``'s dynamics sees the grade's ISO 1328-1 deviations."""
        return bool(self.models[model]["deviations"]["enabled"])

    def with_modification(self, model: str) -> bool:
        """Whether ``model``'s teeth carry a profile modification (a relief amount that is
        ``"design"`` or above 0)."""
        section = self.models[model]["mesh"]["profile_modification"]
        return any(section[gear][f"{end}_relief"] == "design" or float(section[gear][f"{end}_relief"]) > 0.0
                   for gear in ("driving", "driven") for end in ("tip", "root"))

    def with_maps(self, model: str) -> bool:
        return bool(self.models[model]["maps"]["enabled"])

    def with_sensitivity(self, model: str) -> bool:
        return self.with_maps(model) and bool(self.models[model]["sensitivity"]["enabled"])


def resolve_study(raw: Mapping[str, Any], checked: Mapping[str, Any],
                  validate: Callable[[Mapping[str, Any]], dict[str, Any]],
                  recheck: Callable[[Mapping[str, Any]], dict[str, Any]] | None = None) -> Study:
    """The :class:`Study` of a validated config.

    Parameters
    ----------
    raw : mapping
        The study as written (before defaults), which each model's overlay merges into.
    checked : mapping
        The same study validated (:func:`roughgear.config.validate_config`).
    validate : callable
        The validation applied to each model's merged config.
    recheck : callable, optional
        The validation of a robustness variation, a validated model config with one value
        changed inside the bounds the schema gives it (default ``validate``):
        :func:`roughgear.config.recheck_config` runs the physical checks again without the
        schema pass, whose result the base model's config already is.

    Raises
    ------
    ConfigError
        For a model whose merged config fails validation (the message names the model), an
        ``extends`` chain that does not resolve, or a scope naming no surface.
    """
    from roughgear.config import merge_overrides, specimen_names, surface_seeds

    models = checked["models"]
    base = {key: value for key, value in raw.items() if key != "models"}
    resolved: dict[str, dict[str, Any]] = {}
    for name in models:
        overlay = model_overlay(models, name)
        merged = merge_overrides(base, overlay) if overlay else base
        try:
            config = validate(merged)
        except ConfigError as error:
            raise ConfigError(f"config.models.{name} (the study with its overlay): {error}") from None
        config.pop("models", None)
        resolved[name] = config
    def scope_of(name: str) -> dict[str, Any]:
        """The model's own scope, else that of the model it extends (the chain resolves:
        :func:`model_overlay` checked it)."""
        current: str | None = name
        while current is not None:
            if "scope" in models[current]:
                return {"surfaces": None, "seeds": None, **models[current]["scope"]}
            current = models[current].get("extends")
        return {"surfaces": None, "seeds": None}

    scopes = {name: scope_of(name) for name in models}
    variations = _robustness_variations(checked, resolved, validate if recheck is None else recheck)
    for name, variation in variations.items():
        resolved[name] = variation.pop("config")
        scopes[name] = dict(scopes[variation["base"]])
    for name, scope in scopes.items():
        cfg = resolved[name]
        known = list(cfg["surfaces"]) + specimen_names(cfg)
        for surface in scope.get("surfaces") or ():
            if surface not in known:
                raise ConfigError(f"config.models.{name}.scope.surfaces: {surface!r} is not a surface; "
                                  f"known: {', '.join(known)}")
        chosen = [s for s in known if scope.get("surfaces") is None or s in scope["surfaces"]]
        for seed in scope.get("seeds") or ():
            if not any(seed in surface_seeds(cfg, surface) for surface in chosen):
                raise ConfigError(f"config.models.{name}.scope.seeds: {seed} is not a realisation of any "
                                  f"surface of the model; allowed: 0 to "
                                  f"{max(len(surface_seeds(cfg, s)) for s in chosen) - 1}")
        if cfg["deviations"]["enabled"]:
            for surface in cfg["surfaces"]:
                if scope.get("surfaces") is not None and surface not in scope["surfaces"]:
                    continue
                if cfg["surfaces"][surface].get("accuracy_grade") is None:
                    raise ConfigError(
                        f"config.models.{name}: deviations.enabled = true, but "
                        f"config.surfaces.{surface}.accuracy_grade is not set; allowed: an ISO 1328-1 "
                        f"class 1 to 11 for every surface of the model (or list the graded ones in "
                        f"config.models.{name}.scope.surfaces)")
        if cfg["sensitivity"]["enabled"] and not cfg["maps"]["enabled"]:
            raise ConfigError(f"config.models.{name}: sensitivity.enabled = true needs maps.enabled = true "
                              "(the global ranking is compared with the maps' one-at-a-time ranking); "
                              "allowed: set both, or sensitivity.enabled = false")
    descriptions = {name: str(models[name].get("description", "")) for name in models}
    sizes = {name: _leaves(model_overlay(models, name)) for name in models}
    for name, variation in variations.items():
        descriptions[name] = (f"{variation['base']} with {variation['key']} = {variation['value']:g} "
                              "(robustness)")
        sizes[name] = sizes[variation["base"]] + 1
    return Study(config=dict(checked), run=str(checked["run"]), models=resolved,
                 descriptions=descriptions, scopes=scopes, overlay_sizes=sizes,
                 variations=variations)


#: The assumed values the robustness target varies: config key -> (its place in a model's
#: config, the short name in a variation's model name).
ROBUSTNESS_KEYS = {"mesh_damping_ratio": (("dynamics", "mesh_damping_ratio"), "damping"),
                   "deviation_fraction": (("surfaces", "*", "deviation_fraction"), "share")}


def variation_name(base: str, key: str, value: float) -> str:
    """The model name of ``base`` with ``key`` set to ``value``: ``{base}_{short}{100 value:03d}``
    (``complete_deviations_damping003`` for a mesh damping ratio of 0.03)."""
    return f"{base}_{ROBUSTNESS_KEYS[key][1]}{round(100 * value):03d}"


def _robustness_variations(checked: Mapping[str, Any], resolved: Mapping[str, dict[str, Any]],
                           validate: Callable[[Mapping[str, Any]], dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """The robustness variations of a study: for each base model (``robustness.models``, None:
    every model with deviations) and each value of each varied key other than the base's
    own, the base's config with that one value changed, validated."""
    import copy

    section = checked.get("robustness") or {}
    bases = section.get("models")
    if bases is None:
        bases = [name for name, cfg in resolved.items() if cfg["deviations"]["enabled"]]
    out: dict[str, dict[str, Any]] = {}
    for base in bases:
        if base not in resolved:
            raise ConfigError(f"config.robustness.models: {base!r} is not a model of the study; "
                              f"known: {', '.join(resolved)}")
        cfg = resolved[base]
        for key, (place, _) in ROBUSTNESS_KEYS.items():
            for value in section.get(key) or ():
                config = copy.deepcopy(cfg)
                if place[0] == "surfaces":  # every graded surface
                    from roughgear.config import surface_accuracy

                    graded = [s for s in config["surfaces"].values() if s.get("accuracy_grade") is not None]
                    current = {surface_accuracy(config, name)[1] for name, s in config["surfaces"].items()
                               if s.get("accuracy_grade") is not None}
                    for surface in graded:
                        surface[place[2]] = float(value)
                else:
                    current = {float(config[place[0]][place[1]])}
                    config[place[0]][place[1]] = float(value)
                if current == {float(value)}:
                    continue  # the base model itself
                name = variation_name(base, key, float(value))
                if name in out or name in resolved:
                    raise ConfigError(
                        f"config.robustness.{key}: {value!r} gives the model name {name!r}, which "
                        + ("another value of the list gives too" if name in out else
                           "a model of the study has") + "; allowed: values that differ by at least "
                        "0.01, and model names that do not end like a variation's")
                try:
                    config = validate(config)
                except ConfigError as error:
                    raise ConfigError(f"config.robustness: {base} with {key} = {value!r}: {error}") from None
                config.pop("models", None)
                config["maps"]["enabled"] = False  # a variation reruns the dynamics only
                config["sensitivity"]["enabled"] = False
                out[name] = {"base": base, "key": key, "value": float(value), "config": config}
    return out
