"""The whole model in one process: surface -> catalogue -> contact curve -> tables -> dynamics.

The per-file stages run these steps as separate Snakemake jobs with a netCDF file between
each; the sensitivity maps (paper Sec. 4, Figs. 20-22) and the global sensitivity analysis
need thousands of points and run the same science in one process instead. This module is
that chain, on domain objects only (no datasets, no config file):

1. :func:`catalogue_of`: a W-M realisation (paper Eq. 1) and its asperity catalogue
   (Algorithm 1);
2. :func:`patch_curve`: the contact curve of the dynamics' contact model (Eq. 10, or the
   traditional comparator of Eqs. 3 and 9 at the same loads);
3. :func:`point_tables`: the force-dependent mesh tables (Eqs. 11-12);
4. :func:`roughgear.dynamics.run.operating_point`: the 6-DOF dynamics (Eqs. 13-16) and
   the record's metrics.

The stage codecs call the same science (the dynamics stage
:func:`roughgear.dynamics.run.operating_point`, the mesh stage
:func:`roughgear.mesh.mesh_tables`), so a chain point and the per-file stages give the same
numbers (``tests/test_chain.py``). :func:`map_part` and
:func:`evaluate_rows` are the two studies built on the chain.

:class:`ChainSettings` is what the chain needs of the config, resolved once: a study's
settings come from one config slice (:func:`roughgear.slices.chain_slice`).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roughgear import asperity, mesh, surface
from roughgear.contact.comparator import comparator_curve
from roughgear.contact.laws import Material
from roughgear.contact.proposed import approach_levels, proposed_curve
from roughgear.dynamics import DynamicResult, PairForceTable
from roughgear.dynamics.deviations import PairSeparation, combine_separations
from roughgear.dynamics.run import operating_point
from roughgear.dynamics.signals import RecordMetrics
from roughgear.gear.geometry import GearGeometry, GearPair, gear_geometry

_LOG = logging.getLogger(__name__)

__all__ = [
    "ChainSettings",
    "catalogue_of",
    "separation_of",
    "patch_curve",
    "patch_curves",
    "point_tables",
    "pair_force_table",
    "ChainPoint",
    "point",
    "MapPart",
    "map_part",
    "evaluate_rows",
]


@dataclass(frozen=True)
class ChainSettings:
    """The resolved inputs of the chain (every stage option a chain point uses).

    Attributes
    ----------
    surface_params : mapping
        Surface parameters without D3 and G3 (grid, L, M, gamma, L_s, Nyquist cap).
    base_seed : int
        Config ``base_seed`` (:func:`roughgear.surface.surface_rng`).
    eq5_factor : int
        Factor of Eq. 5.
    material : Material
        Contact material (E*, H, K).
    contact : mapping
        The ``contact`` section: ``levels``, ``first_approach_fraction``,
        ``plastic_stiffness``, ``traditional`` (``form``, ``elastic_stiffness``).
    gear : mapping
        The ``gear`` section (tooth shape, bores, masses, inertias).
    geometry : GearGeometry
        The gear pair's geometry (computed once).
    youngs_modulus, poisson_ratio : float
        Elastic constants of the gears, Pa and - .
    mesh_options : roughgear.mesh.MeshOptions
    dynamics : mapping
        The ``dynamics`` options that change a simulation.
    model : str
        The name of the model these settings are of (``docs/model.md``, "Models").
    flanks : int
        Rough flanks in contact: 1 (the paper) or 2 (the contact of one realisation and its
        mating flank, :func:`catalogue_of`).
    deviations : mapping or None
        The ISO 1328-1 draw of a model with deviations (``grade``, ``fraction``,
        ``edition``, ``eccentricity_share``, ``form_waves``, ``positions``;
        :func:`separation_of`); None: no deviations.
    hunting_periods : int
        Hunting-tooth periods a run records, as the dynamics stage of a model with
        ``dynamics.record = hunting`` records them
        (:func:`roughgear.dynamics.run.hunting_record`); 0: the paper's record
        (``dynamics["record_periods"]`` at the output rate).
    """

    surface_params: Mapping[str, Any]
    base_seed: int
    eq5_factor: int
    material: Material
    contact: Mapping[str, Any]
    gear: Mapping[str, Any]
    geometry: GearGeometry
    youngs_modulus: float
    poisson_ratio: float
    mesh_options: mesh.MeshOptions
    dynamics: Mapping[str, Any]
    model: str = "paper"
    flanks: int = 1
    deviations: Mapping[str, Any] | None = None
    hunting_periods: int = 0

    @classmethod
    def from_slice(cls, params: Mapping[str, Any]) -> ChainSettings:
        """Settings from a chain config slice (:func:`roughgear.slices.chain_slice`).

        Keys ``surface_params``, ``base_seed``, ``eq5_factor``, ``material`` (E, nu, H of
        one material), ``contact``, ``gear``, ``mesh_params``, ``dynamics``, and for a model
        ``model``, ``flanks`` and, where the model has them, ``deviations`` and ``hunting_periods``; other keys (a study's own
        grids) are ignored.
        """
        material = params["material"]
        return cls(
            surface_params=dict(params["surface_params"]), base_seed=int(params["base_seed"]),
            eq5_factor=int(params["eq5_factor"]), material=Material.from_parameters(material),
            contact=params["contact"], gear=params["gear"],
            geometry=gear_geometry(GearPair.from_section(params["gear"])),
            youngs_modulus=float(material["youngs_modulus"]),
            poisson_ratio=float(material["poisson_ratio"]),
            mesh_options=mesh.MeshOptions.from_parameters(params["mesh_params"]),
            dynamics=params["dynamics"], model=str(params.get("model", "paper")),
            flanks=int(params.get("flanks", 1)), deviations=params.get("deviations"),
            hunting_periods=int(params.get("hunting_periods", 0)),
        )

    def spec(self, fractal_dimension: float, fractal_roughness: float) -> surface.SurfaceSpec:
        """The surface spec of (D3, G3 in m) on the chain's grid."""
        return surface.SurfaceSpec.from_parameters(dict(
            self.surface_params, fractal_dimension=float(fractal_dimension),
            fractal_roughness=float(fractal_roughness)))

    def contact_spec(self, spec: surface.SurfaceSpec) -> surface.SurfaceSpec:
        """The spec the contact sees: ``spec`` itself on one rough flank, and on two the
        equivalent roughness G_eq of their sum
        (:func:`roughgear.surface.equivalent_fractal_roughness`), as the contact stage of a
        model with two flanks reads it from its two-flank surface."""
        if self.flanks == 1:
            return spec
        return self.spec(spec.fractal_dimension, surface.equivalent_fractal_roughness(
            spec.fractal_dimension, spec.fractal_roughness))


def catalogue_of(spec: surface.SurfaceSpec, base_seed: int, seed: int,
                 flanks: int = 1) -> asperity.AsperityCatalogue:
    """Asperity catalogue (Algorithm 1) of realisation ``seed`` of ``spec`` (Eq. 1).

    With ``flanks`` = 2 the catalogue of the equivalent surface of two rough flanks, the
    realisation plus its mating flank (:func:`roughgear.surface.two_flank_height`), as
    the two-flank surface stage makes it
    (:func:`roughgear.stages.surfaces.two_flank_surface_job`).
    """
    height = surface.surface_height(spec, base_seed, seed)
    if flanks == 2:
        height = surface.two_flank_height(height, spec, base_seed=base_seed, seed=seed)
    elif flanks != 1:
        raise ValueError(f"flanks = {flanks!r}: allowed: 1 or 2")
    return asperity.build_catalogue(height, spec.spacing)


def separation_of(settings: ChainSettings, seed: int) -> PairSeparation | None:
    """The no-load separation of every pair of a hunting period of realisation ``seed``.

    The ISO 1328-1 deviations of both gears of ``settings.deviations`` (grade, share of
    each tolerance), drawn as the deviations stage draws them
    (:func:`roughgear.stages.deviations.deviations_job`, the same seed streams), so the
    maps of a model with deviations see the deviations of that grade's surface of the
    same seed. None without deviations.
    """
    draw = settings.deviations
    if draw is None:
        return None
    from roughgear.dynamics.deviations import pair_separation
    from roughgear.gear.iso1328 import pair_deviations

    gear, geometry = settings.gear, settings.geometry
    drawn = pair_deviations(int(gear["teeth_driving"]), int(gear["teeth_driven"]), float(gear["module"]),
                            float(gear["face_width"]), int(draw["grade"]), float(draw["fraction"]),
                            settings.base_seed, int(seed), edition=str(draw["edition"]),
                            eccentricity_share=float(draw["eccentricity_share"]),
                            form_waves=int(draw["form_waves"]))
    return pair_separation(geometry, drawn.driving, drawn.driven, positions=int(draw["positions"]))


def patch_curves(catalogue: asperity.AsperityCatalogue, spec: surface.SurfaceSpec, *,
                 models: Sequence[str], material: Material, contact: Mapping[str, Any],
                 eq5_factor: int) -> tuple[dict[str, mesh.PatchCurve], float, float]:
    """Contact curves of the rough ``models`` on the generated patch, as stage 3 computes them.

    The proposed curve (Eq. 10) over the contact stage's approach levels; for
    ``"traditional"`` the configured traditional form at the same loads; ``"hertz"`` (the
    smooth law, no curve) is skipped.

    Returns
    -------
    curves : dict of str to roughgear.mesh.PatchCurve
        Load (N) and tangent stiffness (N/m) of each rough model asked for.
    nominal_area, patch_area : float
        Both the generated patch, m^2.
    """
    flats = approach_levels(float(catalogue.height[0]), int(contact["levels"]),
                            float(contact["first_approach_fraction"]))
    curve = proposed_curve(catalogue, material, flats, eq5_factor=eq5_factor,
                           plastic_stiffness=contact["plastic_stiffness"])
    curves = {}
    if "proposed" in models:
        curves["proposed"] = mesh.PatchCurve(load=curve.load, stiffness=curve.stiffness,
                                             approach=curve.approach)
    if "traditional" in models:
        traditional = contact["traditional"]
        stiffness, _ = comparator_curve(
            traditional["form"], curve.load, nominal_area=curve.nominal_area,
            surface_dimension=spec.fractal_dimension, surface_roughness=spec.fractal_roughness,
            sample_length=spec.sample_length, spacing=spec.spacing, gamma=spec.gamma,
            material=material, plastic_stiffness=contact["plastic_stiffness"],
            elastic_stiffness=traditional["elastic_stiffness"])
        curves["traditional"] = mesh.PatchCurve(load=curve.load, stiffness=stiffness, approach=None)
    return curves, curve.nominal_area, curve.patch_area


def patch_curve(catalogue: asperity.AsperityCatalogue, spec: surface.SurfaceSpec, *, model: str,
                material: Material, contact: Mapping[str, Any],
                eq5_factor: int) -> tuple[mesh.PatchCurve, float, float]:
    """Contact curve of one rough ``model`` (``"proposed"`` or ``"traditional"``): the one
    curve of :func:`patch_curves`."""
    curves, nominal_area, patch_area = patch_curves(catalogue, spec, models=(model,), material=material,
                                                    contact=contact, eq5_factor=eq5_factor)
    return curves[model], nominal_area, patch_area


def point_tables(catalogue: asperity.AsperityCatalogue, spec: surface.SurfaceSpec,
                 settings: ChainSettings, model: str, tabulated: Sequence[str] | None = None,
                 ) -> mesh.MeshTables:
    """Mesh tables of contact model ``model`` for one surface (stages 3 and 4).

    ``spec`` is the flank's; the contact curve sees :meth:`ChainSettings.contact_spec`.
    ``tabulated`` are the contact models tabulated together (default ``model`` alone): the
    tables share one deflection grid that covers every model's law, so only the mesh
    stage's set (:data:`roughgear.mesh.CONTACT_MODELS`) gives the stage's tables bit for
    bit; one model alone is faster and differs by the interpolation (about 1e-4 in the RMS).
    """
    models = (model,) if tabulated is None else tuple(tabulated)
    if model not in models:
        raise ValueError(f"model {model!r} is not among the tabulated {models}")
    curves, nominal_area, patch_area = patch_curves(
        catalogue, settings.contact_spec(spec), models=models, material=settings.material,
        contact=settings.contact, eq5_factor=settings.eq5_factor)
    return mesh.mesh_tables(
        settings.geometry, curves, nominal_area=nominal_area, patch_area=patch_area,
        youngs_modulus=settings.youngs_modulus, poisson_ratio=settings.poisson_ratio,
        bore_radius_driving=float(settings.gear["bore_radius_driving"]),
        bore_radius_driven=float(settings.gear["bore_radius_driven"]),
        options=settings.mesh_options, sample_length=spec.sample_length, models=models)


def pair_force_table(tables: mesh.MeshTables, model: str) -> PairForceTable:
    """The pair force table F(s, delta) of ``model`` that drives the dynamics."""
    index = tables.models.index(model)
    return PairForceTable(position=tables.positions, deflection=tables.deflections,
                          force=tables.pair_force[index])


def _with_helix(separation: PairSeparation, tables: mesh.MeshTables, settings: ChainSettings, model: str,
                seed: int) -> PairSeparation:
    """``separation`` with the helix deviations of realisation ``seed`` across the face
    (:func:`roughgear.face_laws.helix_laws`), on the arrays the dynamics stage reads from the
    mesh tables' file (the uniform-face law of ``model``, the slice centres, the lead)."""
    from roughgear.face_laws import helix_laws
    from roughgear.gear.face_load import slice_centres
    from roughgear.gear.iso1328 import pair_helix
    from roughgear.separation import with_face_laws

    draw, gear = settings.deviations, settings.gear
    helix = pair_helix(int(gear["teeth_driving"]), int(gear["teeth_driven"]), float(gear["module"]),
                       float(gear["face_width"]), int(draw["grade"]), float(draw["fraction"]), settings.base_seed,
                       int(seed), edition=str(draw["edition"]), form_waves=int(draw["form_waves"]))
    index = tables.models.index(model)
    uniform = tables.pair_force[index] if tables.uniform_pair_force is None else tables.uniform_pair_force[index]
    # the tables' lead (None: a uniform face; the stage's file holds zeros then, which add nothing)
    laws = helix_laws(settings.geometry, helix, tables.deflections, uniform,
                      slice_centres(settings.geometry.pair.face_width, tables.n_slices), tables.lead,
                      int(draw["face_classes"]))
    return with_face_laws(separation, laws)


def _point_run(tables: mesh.MeshTables, settings: ChainSettings, model: str, torque: float,
               speed_rpm: float, where: str, separation: PairSeparation | None = None,
               seed: int = 0) -> tuple[DynamicResult, RecordMetrics]:
    """One run: the paper's record at the configured output rate, or for a model with the
    hunting record (``settings.hunting_periods`` > 0) the record of its dynamics stage, whole hunting
    periods at a whole number of samples per mesh period
    (:func:`roughgear.dynamics.run.hunting_record`), with ``separation`` when it has
    deviations."""
    periods = rate = None
    deviations_given = separation is not None
    # the tables' profile modification adds to every pair's separation (one row, every pair)
    separation = combine_separations(separation, tables.modification_separation)
    draw = settings.deviations
    if deviations_given and draw is not None and draw.get("helix"):  # as the dynamics stage
        separation = _with_helix(separation, tables, settings, model, seed)
    if settings.hunting_periods:
        from roughgear.dynamics.run import hunting_record

        periods, n, f_m = hunting_record(settings.geometry, settings.dynamics,
                                         {"hunting_periods": settings.hunting_periods}, speed_rpm)
        rate = n * f_m
    elif deviations_given:
        raise ValueError("a run with deviations records whole hunting periods: "
                         "settings.hunting_periods must be > 0")
    return operating_point(
        pair_force_table(tables, model), tables.forces, settings.geometry, gear=settings.gear,
        dynamics=settings.dynamics, torque=torque, speed_rpm=speed_rpm,
        contact_law_limit=tables.contact_law_limits.get(model, float("nan")), where=where,
        separation=separation, record_periods=periods, output_rate=rate)


@dataclass(frozen=True)
class ChainPoint:
    """One point of the chain: its mesh tables, dynamic run and record metrics."""

    tables: mesh.MeshTables
    result: DynamicResult
    metrics: RecordMetrics


def point(settings: ChainSettings, *, fractal_dimension: float, fractal_roughness: float,
          torque: float, speed_rpm: float, seed: int, model: str | None = None,
          tabulated: Sequence[str] | None = None) -> ChainPoint:
    """The whole chain at (D3, G3 in m) and (``torque`` N m, ``speed_rpm``) on realisation ``seed``.

    ``model`` is the contact model of the tables and the dynamics (default the settings'
    ``dynamics.contact_model``). A model's settings bring its flanks, material,
    contact law and deviations (:func:`separation_of`). ``tabulated`` as
    :func:`point_tables` (:data:`roughgear.mesh.CONTACT_MODELS` for the mesh stage's
    tables, and so the dynamics stage's numbers, bit for bit).
    """
    model = settings.dynamics["contact_model"] if model is None else model
    spec = settings.spec(fractal_dimension, fractal_roughness)
    tables = point_tables(catalogue_of(spec, settings.base_seed, seed, settings.flanks), spec,
                          settings, model, tabulated)
    result, metrics = _point_run(tables, settings, model, float(torque), float(speed_rpm),
                                 f"{_label(settings)}chain point D = {fractal_dimension:g} "
                                 f"G = {fractal_roughness:g} seed {seed} T = {torque:g} "
                                 f"S = {speed_rpm:g}", separation_of(settings, seed), seed=seed)
    return ChainPoint(tables=tables, result=result, metrics=metrics)


#: The scalar metrics of a map point, as :class:`RecordMetrics` names them.
MAP_METRICS = ("rms_acceleration", "peak_to_peak_acceleration", "max_mesh_stiffness",
               "fraction_beyond_contact_curve")


@dataclass(frozen=True)
class MapPart:
    """Every map quantity of one fractal dimension and seed (paper Figs. 20-22).

    Attributes
    ----------
    at_base : dict of str to ndarray, shape (G,)
        :data:`MAP_METRICS` at the base operating point for each G of the grid.
    torque_sweep, speed_sweep : dict of str to ndarray, shape (sweep, G)
        The same over the torque and speed sweeps (NaN where no map needs the point).
    trace_base : ndarray, shape (trace_time,)
        Tangent mesh stiffness of the base run at the base G, N/m (NaN-padded).
    trace_torque, trace_speed : ndarray, shape (sweep, trace_time)
        The same over the sweeps at the base (D, G) (NaN at other D).
    trace_roughness : ndarray, shape (G, trace_time)
        The same for every G at the base D (NaN at other D).
    time : ndarray, shape (trace_time,)
        Time since the start of the record, s.
    """

    at_base: dict[str, NDArray[np.float64]]
    torque_sweep: dict[str, NDArray[np.float64]]
    speed_sweep: dict[str, NDArray[np.float64]]
    trace_base: NDArray[np.float64]
    trace_torque: NDArray[np.float64]
    trace_speed: NDArray[np.float64]
    trace_roughness: NDArray[np.float64]
    time: NDArray[np.float64]


def map_part(settings: ChainSettings, *, dimension: float, roughness: Sequence[float],
             torques: Sequence[float], speeds: Sequence[float], base: Mapping[str, float],
             seed: int, trace_periods: int) -> MapPart:
    """The map runs of one fractal dimension and seed over every G of the grid.

    Parameters
    ----------
    settings : ChainSettings
    dimension : float
        D3 of this part.
    roughness : sequence of float
        The G3 grid, m.
    torques, speeds : sequence of float
        The torque (N m) and speed (rpm) sweeps.
    base : mapping
        The base point: ``torque`` (N m), ``speed_rpm``, ``fractal_dimension``,
        ``fractal_roughness`` (m).
    seed : int
        Realisation.
    trace_periods : int
        Mesh periods of the Fig. 20 traces (at the base speed).

    Returns
    -------
    MapPart

    Notes
    -----
    At fixed D3, seed and grid, Eq. 1 surfaces that differ only in G3 are scaled copies
    (z proportional to G3^(D3-2)), so one catalogue serves every G
    (:meth:`roughgear.asperity.AsperityCatalogue.scaled`); so does the sum of two flanks
    of a model with two rough flanks, whose flanks both scale so. Runs made: the base operating
    point at every G (Figs. 21e, 22); the torque and speed sweeps at the base G (every D)
    and at the base D (every G) (Figs. 21a-d); the traces of Fig. 20 at the base D. A
    sweep value equal to the base point's (the default grids hold 300 N m and 1000 rpm)
    takes the base run's result: a run is a function of its inputs, so running it again
    would give the same numbers (11 % of the default maps' runs).

    A model's part runs its contact (flanks, material, contact law) and, with deviations,
    the deviations of one grade (:func:`separation_of`, the same for every (D, G) of the
    seed: the maps vary the roughness at fixed pitch and profile errors), every run over
    whole hunting periods sampled as its dynamics stage samples them (so the maps
    of two models differ by their model only).
    """
    roughness = np.asarray(roughness, dtype=np.float64)
    torques = np.asarray(torques, dtype=np.float64)
    speeds = np.asarray(speeds, dtype=np.float64)
    is_base_dimension = bool(np.isclose(dimension, base["fractal_dimension"]))
    base_g = int(np.argmin(np.abs(np.log(roughness / base["fractal_roughness"]))))
    catalogue0 = catalogue_of(settings.spec(dimension, roughness[0]), settings.base_seed, seed,
                              settings.flanks)
    separation = separation_of(settings, seed)
    label = _label(settings)
    n_g = roughness.size
    at_base = {m: np.full(n_g, np.nan) for m in MAP_METRICS}
    sweeps = {axis: {m: np.full((len(values), n_g), np.nan) for m in MAP_METRICS}
              for axis, values in (("torque", torques), ("speed", speeds))}
    f_base = float(settings.gear["teeth_driving"]) * float(base["speed_rpm"]) / 60.0
    rate = float(settings.dynamics["output_rate"])
    n_trace = int(round(int(trace_periods) / f_base * rate))
    traces = {"torque": np.full((torques.size, n_trace), np.nan),
              "speed": np.full((speeds.size, n_trace), np.nan)}
    trace_g = np.full((n_g, n_trace), np.nan)
    trace_base = np.full(n_trace, np.nan)
    model = settings.dynamics["contact_model"]
    start = time.perf_counter()
    for j, g in enumerate(roughness):
        if j:
            _progress(f"{label}map D = {dimension:g} seed {seed}, G values", j, n_g, 1, start)
        spec = settings.spec(dimension, g)
        catalogue = catalogue0.scaled((g / roughness[0]) ** (dimension - 2.0))
        tables = point_tables(catalogue, spec, settings, model)
        result, metrics = _point_run(tables, settings, model, base["torque"], base["speed_rpm"],
                                     f"{label}map D = {dimension:g} G = {g:g} seed {seed}",
                                     separation, seed=seed)
        for m in MAP_METRICS:
            at_base[m][j] = getattr(metrics, m)
        if j == base_g:
            trace_base = _trace(result, n_trace, rate)
        if is_base_dimension:
            trace_g[j] = _trace(result, n_trace, rate)
        if not (j == base_g or is_base_dimension):
            continue
        for axis, values in (("torque", torques), ("speed", speeds)):
            for i, value in enumerate(values):
                torque = value if axis == "torque" else base["torque"]
                speed = value if axis == "speed" else base["speed_rpm"]
                if torque == base["torque"] and speed == base["speed_rpm"]:
                    # the base point itself (a sweep that passes through it): the same
                    # inputs as the run above, so the same numbers, not run again
                    out, sweep_metrics = result, metrics
                else:
                    out, sweep_metrics = _point_run(
                        tables, settings, model, torque, speed,
                        f"{label}map D = {dimension:g} G = {g:g} seed {seed} T = {torque:g} "
                        f"S = {speed:g}", separation, seed=seed)
                for m in MAP_METRICS:
                    sweeps[axis][m][i, j] = getattr(sweep_metrics, m)
                if j == base_g and is_base_dimension:
                    traces[axis][i] = _trace(out, n_trace, rate)
    _progress(f"{label}map D = {dimension:g} seed {seed}, G values", n_g, n_g, 1, start)
    return MapPart(at_base=at_base, torque_sweep=sweeps["torque"], speed_sweep=sweeps["speed"],
                   trace_base=trace_base, trace_torque=traces["torque"],
                   trace_speed=traces["speed"], trace_roughness=trace_g,
                   time=np.arange(n_trace) / rate)


def _label(settings: ChainSettings) -> str:
    return f"model {settings.model}: "


def _trace(result: DynamicResult, n: int, rate: float) -> NDArray[np.float64]:
    """The first ``n`` samples at ``rate`` (Hz) of the run's tangent mesh stiffness, NaN past
    its end. A record sampled at another rate (a hunting record, n f_m) is interpolated
    linearly onto that time axis, measured from each record's first sample: the traces of
    Fig. 20 share one time axis."""
    out = np.full(n, np.nan)
    if result.output_rate == rate:
        values = result.mesh_stiffness[:n]
        out[: values.size] = values
        return out
    t = result.time - result.time[0]
    wanted = np.arange(n) / rate
    inside = wanted <= t[-1]
    out[inside] = np.interp(wanted[inside], t, result.mesh_stiffness)
    return out


def evaluate_rows(settings: ChainSettings, *, torque: Sequence[float], speed_rpm: Sequence[float],
                  fractal_dimension: Sequence[float], fractal_roughness: Sequence[float],
                  seed: int) -> dict[str, NDArray[np.float64]]:
    """Maximum mesh stiffness (N/m) and RMS acceleration (m/s^2) of each design row.

    Row i is the chain at (torque[i] N m, speed_rpm[i], fractal_dimension[i],
    fractal_roughness[i] m), every row on realisation ``seed`` (common random numbers).

    Returns
    -------
    dict
        ``max_mesh_stiffness`` and ``rms_acceleration``, arrays over the rows.
    """
    n = len(torque)
    out = {"max_mesh_stiffness": np.empty(n), "rms_acceleration": np.empty(n)}
    start, every = time.perf_counter(), max(1, n // 10)
    for i in range(n):
        metrics = point(settings, fractal_dimension=fractal_dimension[i],
                        fractal_roughness=fractal_roughness[i], torque=torque[i],
                        speed_rpm=speed_rpm[i], seed=seed).metrics
        out["max_mesh_stiffness"][i] = metrics.max_mesh_stiffness
        out["rms_acceleration"][i] = metrics.rms_acceleration
        _progress("model runs", i + 1, n, every, start)
    return out


def _progress(what: str, done: int, total: int, every: int, start: float) -> None:
    """Log ``done`` of ``total`` at every ``every``-th and at the last, with the time left."""
    if done % every and done != total:
        return
    elapsed = time.perf_counter() - start
    _LOG.info("%s: %d of %d done, %d left (%.1f s so far, about %.0f s to go)", what, done, total,
              total - done, elapsed, elapsed / done * (total - done))
