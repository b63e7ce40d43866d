"""One point of a study through the chain, and how far the study's loads reach on its
contact curves.

:func:`point_settings` gives the chain settings of one model, surface and (D3, G3) of a
study, as the model's stages would see them; :func:`check_point` makes the workflow's
checks of one operating point. The ``roughgear`` command (:mod:`roughgear.cli`) runs a
point with them.

:func:`contact_reach` answers, before any job, whether an operating point of the study
loads a tooth pair beyond the rough contact curve its contact law is built from (the
proposed curve ends where the flat reaches the mean plane; beyond it the law is an
extrapolation, and a dynamics record reports the share of its time there as
``fraction_beyond_contact_curve``). For every model with a rough contact law and every W-M
surface whose mesh tables it computes, it builds the tables of seed 0 through the chain
(:func:`roughgear.chain.point_tables`) and reads the pair force where the law leaves its
curve (``contact_law_limit`` of the mesh files, the same number); an operating point whose
static mesh force T / r_bp, all carried by one pair in single contact, lies beyond it is
reported with the torque that would stay within it, limit x r_bp. The dynamic overshoot
comes on top (the dynamic factor of the record), so a point that passes can still leave
the curve at its peaks; the check is of the static load.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roughgear.errors import ConfigError

__all__ = ["ContactReach", "check_point", "contact_reach", "point_settings", "reach_warnings"]


def _surface_of_grade(config: Mapping[str, Any], grade: int) -> str:
    names = [name for name, own in config["surfaces"].items() if own.get("accuracy_grade") == grade]
    if not names:
        have = sorted({own["accuracy_grade"] for own in config["surfaces"].values()
                       if own.get("accuracy_grade") is not None})
        raise ConfigError(f"--grade = {grade}: no surface of the study has that accuracy grade; "
                          f"allowed: {have} (or give --fractal-dimension and --fractal-roughness)")
    return names[0]


def point_settings(study: Any, model: str, *, surface: str | None = None, grade: int | None = None,
                   fractal_dimension: float | None = None, fractal_roughness: float | None = None,
                   ) -> tuple[Any, float, float, int | None]:
    """The chain settings of one point of a study, and its surface's (D3, G3) and grade.

    Parameters
    ----------
    study : roughgear.study.Study
    model : str
        A model of the study.
    surface : str, optional
        A graded W-M surface of the study (config ``surfaces``): its own grid, sample length
        and (D3, G3), and for a model with deviations its accuracy grade and tolerance share.
    grade : int, optional
        Without ``surface``: the first surface of that accuracy grade; with
        ``fractal_dimension`` and ``fractal_roughness``: the grade of the deviations (and of a
        face lead's misalignment) on a surface of the study's default grid.
    fractal_dimension, fractal_roughness : float, optional
        D3 and G3 (m) of a W-M surface not among the study's.

    Returns
    -------
    settings : roughgear.chain.ChainSettings
    fractal_dimension, fractal_roughness : float
    accuracy_grade : int or None

    Raises
    ------
    ConfigError
        For a model or surface the study does not have, a measured surface, or a missing
        grade where the model needs one.
    """
    from roughgear.chain import ChainSettings
    from roughgear.slices import chain_slice

    config, fractal_dimension, fractal_roughness, grade = _point_config(
        study, model, surface=surface, grade=grade, fractal_dimension=fractal_dimension,
        fractal_roughness=fractal_roughness)
    settings = ChainSettings.from_slice(chain_slice(config, model))
    return settings, float(fractal_dimension), float(fractal_roughness), grade


def _point_config(study: Any, model: str, *, surface: str | None = None, grade: int | None = None,
                  fractal_dimension: float | None = None, fractal_roughness: float | None = None,
                  ) -> tuple[dict[str, Any], float, float, int | None]:
    """The model's config with the maps' surface and deviations set to the point's (the
    chain reads them there), its (D3, G3) and grade; refusals as :func:`point_settings`."""
    from roughgear.config import is_measured, surface_accuracy, surface_parameters
    from roughgear.config.resolve import _SURFACE_KEYS

    if model not in study.names:
        raise ConfigError(f"--model = {model!r} is not a model of the study; allowed: {study.names}")
    config = copy.deepcopy(dict(study.model_config(model)))
    given = fractal_dimension is not None or fractal_roughness is not None
    if given and (fractal_dimension is None or fractal_roughness is None):
        raise ConfigError("--fractal-dimension and --fractal-roughness go together; allowed: both or neither")
    if given and surface is not None:
        raise ConfigError("--surface and --fractal-dimension/--fractal-roughness exclude each other")
    fraction = 0.5
    if not given:
        if surface is None:
            if grade is None:
                raise ConfigError("no surface given; allowed: --surface NAME, --grade N, or "
                                  "--fractal-dimension D --fractal-roughness G")
            surface = _surface_of_grade(config, grade)
        if surface not in config["surfaces"]:
            raise ConfigError(f"--surface = {surface!r} is not a graded surface of the study; "
                              f"allowed: {list(config['surfaces'])}")
        if is_measured(config, surface):
            raise ConfigError(f"--surface = {surface!r} is a measured topography; allowed: a W-M "
                              "surface (run the workflow for measured surfaces)")
        own = surface_parameters(config, surface)
        config["maps"]["surface"] = {key: own[key] for key in _SURFACE_KEYS}
        fractal_dimension, fractal_roughness = own["fractal_dimension"], own["fractal_roughness"]
        if config["surfaces"][surface].get("accuracy_grade") is not None:
            grade, fraction = surface_accuracy(config, surface)
        else:
            grade = None
    else:
        config["maps"]["surface"] = {key: config["surface_defaults"][key] for key in _SURFACE_KEYS}
    needs_grade = config["deviations"]["enabled"] or (
        (config["mesh"].get("face_lead") or {}).get("misalignment", 0.0) is None)
    if needs_grade and grade is None:
        raise ConfigError(f"model {model!r} draws the accuracy grade's deviations; allowed: give --grade N")
    if grade is not None:
        config["maps"]["deviations"] = {"accuracy_grade": int(grade), "deviation_fraction": float(fraction)}
    return config, float(fractal_dimension), float(fractal_roughness), grade


def check_point(config: Mapping[str, Any], torque: float, speed_rpm: float) -> None:
    """Every check the workflow makes of an operating point (its dynamics runs' Nyquist,
    samples and steps, the hunting record's sidebands), before the chain runs: the model's
    config with this one point, named ``command_line``, as its only operating point.

    Raises
    ------
    ConfigError
        Naming ``config.operating_points.command_line.<key>``, the value and what is allowed.
    """
    from roughgear.config import validate_config

    for name, value in (("--torque", torque), ("--speed", speed_rpm)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ConfigError(f"{name} = {value!r}; allowed: a finite number > 0")
    probe = copy.deepcopy(dict(config))
    probe["operating_points"] = {"command_line": {"torque": float(torque), "speed_rpm": float(speed_rpm)}}
    probe["dynamics"]["figure_operating_point"] = None   # it names one of the study's points
    probe["maps"]["enabled"] = False
    probe["sensitivity"]["enabled"] = False
    validate_config(probe)


@dataclass(frozen=True)
class ContactReach:
    """How far one operating point loads one model's pairs on one surface's contact curve.

    Attributes
    ----------
    model, surface, operating_point : str
    torque : float
        T of the operating point, N m.
    static_force : float
        T / r_bp, N: what a pair in single contact carries statically.
    limit : float
        Pair force where the model's contact law leaves the surface's curve (seed 0), N.
    fitting_torque : float
        The torque whose static force is ``limit``: limit r_bp, N m.
    """

    model: str
    surface: str
    operating_point: str
    torque: float
    static_force: float
    limit: float
    fitting_torque: float

    @property
    def beyond(self) -> bool:
        """Whether the static single-contact load lies beyond the curve."""
        return self.static_force > self.limit


def _science_digest() -> str:
    """A digest of the package's sources: a cached limit is one of the code that made it
    (each file's SHA-256 as the code stamps read it, :mod:`roughgear.sources`)."""
    from roughgear.sources import file_digest

    package = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        info = path.stat()
        digest.update(f"{path.relative_to(package)} {file_digest(str(path), info.st_mtime_ns, info.st_size)}\n".encode())
    return digest.hexdigest()[:16]


def _limit(config: Mapping[str, Any], model: str, d: float, g: float, contact_model: str) -> float:
    """The pair force where ``contact_model``'s law leaves the curve of seed 0 of the W-M
    surface (D3 = ``d``, G3 = ``g``) of ``config`` (:func:`_point_config`)."""
    from roughgear import chain
    from roughgear.slices import chain_slice

    settings = chain.ChainSettings.from_slice(chain_slice(config, model))
    spec = settings.spec(d, g)
    tables = chain.point_tables(chain.catalogue_of(spec, settings.base_seed, 0, settings.flanks), spec,
                                settings, contact_model)
    return float(tables.contact_law_limits[contact_model])


def contact_reach(study: Any, store: Any = None) -> list[ContactReach]:
    """Every (model, surface, operating point) of ``study`` against its contact curve.

    Parameters
    ----------
    study : roughgear.study.Study
    store : roughgear.io.DataCheckCache, optional
        Where the limits are kept across calls (keyed by the chain's settings of the
        surface and a digest of the package's code); without it they are computed again.

    Returns
    -------
    list of ContactReach
        One per model with a rough dynamics contact model (not ``hertz``), W-M surface of
        its scope whose mesh tables it computes itself (a model sharing another's tables
        shares its limit), and operating point; a measured surface is skipped (its curve
        comes from the file, at the contact stage).
    """
    from roughgear.config import is_measured
    from roughgear.loadsharing import static_mesh_force
    from roughgear.slices import chain_slice

    code = _science_digest() if store is not None else ""
    found: dict[tuple[str, str], float] = {}
    out = []
    for model in study.precedence:
        config = study.model_config(model)
        contact_model = config["dynamics"]["contact_model"]
        if contact_model == "hertz":
            continue
        base_radius = _base_radius(config)
        for surface in study.surfaces(model):
            if is_measured(config, surface) or not study.seeds(model, surface):
                continue
            home = study.home("mesh", model, surface, study.seeds(model, surface)[0])
            key = (home, surface)
            if key not in found:
                config_of, d, g, _ = _point_config(study, home, surface=surface)
                if store is None:
                    found[key] = _limit(config_of, home, d, g, contact_model)
                else:
                    # the chain's settings, the surface's (D3, G3) and the seed: all that the limit depends on
                    settings_key = json.dumps({"settings": chain_slice(config_of, home), "D3": d, "G3": g, "seed": 0},
                                              sort_keys=True, default=str)
                    name = f"contact-reach:{contact_model}:{code}:{hashlib.sha256(settings_key.encode()).hexdigest()}"
                    found[key] = float(store.value(name, lambda: _limit(config_of, home, d, g, contact_model)))
            limit = found[key]
            for point, op in config["operating_points"].items():
                force = static_mesh_force(float(op["torque"]), base_radius)
                out.append(ContactReach(model=model, surface=surface, operating_point=point,
                                        torque=float(op["torque"]), static_force=float(force), limit=limit,
                                        fitting_torque=limit * base_radius))
    return out


def _base_radius(config: Mapping[str, Any]) -> float:
    from roughgear.gear.geometry import GearPair, gear_geometry

    return gear_geometry(GearPair.from_section(config["gear"])).driving.base_radius


def reach_warnings(reach: list[ContactReach]) -> list[str]:
    """One line per operating point and model whose static load lies beyond a contact curve:
    the surfaces, the static force against the limit, and the torque that fits."""
    lines = []
    keys = sorted({(r.model, r.operating_point) for r in reach if r.beyond})
    for model, point in keys:
        over = [r for r in reach if r.model == model and r.operating_point == point and r.beyond]
        worst = min(over, key=lambda r: r.limit)
        names = ", ".join(r.surface for r in over)
        lines.append(
            f"operating point {point} (T = {worst.torque:g} N m) loads a pair of model {model} in single "
            f"contact with {worst.static_force:.0f} N, beyond the rough contact curve of {names} "
            f"(it ends at {worst.limit:.0f} N on {worst.surface}, seed 0): that part of each record uses "
            f"the law's power-law tail (fraction_beyond_contact_curve); T <= {math.floor(worst.fitting_torque):d} "
            "N m stays within the curve statically")
    return lines
