"""Figures of the pipeline (PNG, matplotlib without a display).

Every function takes datasets that the stages wrote and a path; axes carry units. The
figure numbers follow the paper. The checks' figures (measured vibration, Sobol indices, BEM,
grade effect, dynamic factor, robustness) are in :mod:`roughgear.plotting_validation`, the
micro-geometry's in :mod:`roughgear.plotting_microgeometry`.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from roughgear.io import atomic_path

if TYPE_CHECKING:  # the datasets come in read; the grade-effect figure reads CSV only
    import xarray as xr

__all__ = [
    "asperity_scales_figure",
    "contact_stiffness_figure",
    "grade_contact_figure",
    "max_mesh_stiffness_maps_figure",
    "mesh_cycle_figure",
    "mesh_stiffness_factors_figure",
    "relative_error_figure",
    "vibration_maps_figure",
]

COLOURS = {"proposed": "tab:red", "traditional": "tab:blue"}


def _save(fig: plt.Figure, path: str | Path, w_pad: float | None = None) -> None:
    """Lay ``fig`` out tightly (``w_pad``: extra width between panels, in font sizes: room
    for the labels of secondary axes, which the layout does not count) and write it."""
    fig.tight_layout(w_pad=w_pad)
    # tight_layout leaves a placeholder layout engine on the figure, and savefig renders a
    # figure with any engine once more before the real draw (a whole PNG into memory, 15 %
    # of a Fig. 14 save); the layout is done, so the figure keeps none: the same pixels.
    # (None means no engine unless the rc asks for one: here it does not.)
    with matplotlib.rc_context({"figure.autolayout": False, "figure.constrained_layout.use": False}):
        fig.set_layout_engine(None)
    atomic_path(path, lambda tmp: fig.savefig(tmp, format="png", dpi=120))
    plt.close(fig)


def _model_title(fig: plt.Figure, ds: xr.Dataset) -> None:
    """A model's figure says which model it is and what the model is."""
    model = str(ds.attrs.get("model", "paper"))
    what = [f"{int(ds.attrs.get('flanks', 1))} rough flanks",
            f"H = {float(ds.attrs['hardness']) / 1e9:.3g} GPa" if "hardness" in ds.attrs else "",
            f"contact law {ds.attrs['contact_law']}" if "contact_law" in ds.attrs else "",
            (f"ISO 1328-1 grade {int(ds.attrs['accuracy_grade'])} deviations"
             if int(ds.attrs.get("deviations", 0)) else "no deviations")]
    fig.suptitle(f"model {model}: " + ", ".join(w for w in what if w), fontsize=11)


def _window(summary: xr.Dataset, pressure_range: Sequence[float]) -> np.ndarray:
    area = float(summary.attrs["nominal_area"])
    load = summary["load"].values
    return (load >= pressure_range[0] * area) & (load <= pressure_range[1] * area)


def contact_stiffness_figure(summaries: Mapping[str, xr.Dataset],
                             measured: Mapping[str, pd.DataFrame | None],
                             pressure_range: Sequence[float], path: str | Path) -> None:
    """Paper Fig. 9 analogue: contact stiffness against load, both models, per specimen."""
    fig, axes = plt.subplots(1, len(summaries), figsize=(5.5 * len(summaries), 4.2), squeeze=False)
    for ax, (name, summary) in zip(axes[0], summaries.items()):
        window = _window(summary, pressure_range)
        load = summary["load"].values[window]
        for model in summary["model"].values:
            mean = summary["stiffness_mean"].sel(model=model).values[window]
            sd = summary["stiffness_sd"].sel(model=model).values[window]
            label = model if model == "proposed" else f"traditional ({summary.attrs['traditional_form']})"
            ax.loglog(load, mean, color=COLOURS[str(model)], label=label)
            if np.any(sd > 0):
                ax.fill_between(load, np.maximum(mean - sd, mean * 1e-3), mean + sd,
                                color=COLOURS[str(model)], alpha=0.2, linewidth=0)
        points = measured.get(name)
        if points is not None:
            ax.loglog(points["load_N"], points["stiffness_N_per_m"], "ko", label="measured")
        ax.set_xlabel("normal load P (N)")
        ax.set_ylabel("normal contact stiffness K (N/m)")
        area_mm2 = float(summary.attrs["nominal_area"]) * 1e6
        ax.set_title(f"{name}: D3 = {summary.attrs['fractal_dimension']:.4f}, nominal area {area_mm2:.0f} mm$^2$")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    _save(fig, path)


def asperity_scales_figure(catalogues: Mapping[str, xr.Dataset], level_fraction: float,
                           path: str | Path) -> None:
    """Paper Fig. 10 analogue: frequency index n_i and fractal roughness G_i of each asperity."""
    fig, axes = plt.subplots(2, len(catalogues), figsize=(5.5 * len(catalogues), 6.5), squeeze=False)
    for column, (name, cat) in enumerate(catalogues.items()):
        level = int(np.argmin(np.abs(cat["level_fraction"].values - level_fraction)))
        fraction = float(cat["level_fraction"].values[level])
        n_i = cat["frequency_index"].isel(level=level).values
        g_i = cat["asperity_fractal_roughness"].isel(level=level).values
        hit = np.isfinite(n_i)
        index = np.flatnonzero(hit) + 1
        axes[0, column].plot(index, n_i[hit], ".", color="tab:purple", markersize=4)
        axes[0, column].set_ylabel("frequency index $n_i$ (-)")
        axes[0, column].set_title(f"{name}: {hit.sum()} asperities cut by the flat at d = {fraction:g} A$_1$")
        axes[1, column].semilogy(index, g_i[hit], ".", color="tab:green", markersize=4)
        axes[1, column].set_ylabel("fractal roughness $G_i$ (m)")
        for ax in axes[:, column]:
            ax.set_xlabel("asperity (by peak height, highest first)")
            ax.grid(True, alpha=0.3)
    _save(fig, path)


def relative_error_figure(summaries: Mapping[str, xr.Dataset],
                          measured: Mapping[str, pd.DataFrame | None],
                          pressure_range: Sequence[float], path: str | Path) -> None:
    """Paper Fig. 11 analogue: relative error of each model against the measured stiffness.

    Where no measured file is configured (the paper's data are not public) the panel says
    so and shows instead the relative difference of the traditional model from the
    proposed one, so the panel is never empty and never invented.
    """
    from roughgear.interpolate import interpolate_loglog

    fig, axes = plt.subplots(1, len(summaries), figsize=(5.5 * len(summaries), 4.2), squeeze=False)
    for ax, (name, summary) in zip(axes[0], summaries.items()):
        points = measured.get(name)
        load = summary["load"].values
        if points is not None:
            for model in summary["model"].values:
                predicted = interpolate_loglog(load, summary["stiffness_mean"].sel(model=model).values,
                                               points["load_N"].to_numpy())
                error = 100 * np.abs(predicted - points["stiffness_N_per_m"]) / points["stiffness_N_per_m"]
                ax.semilogx(points["load_N"], error, "o-", color=COLOURS[str(model)],
                            label=f"{model}: mean {np.nanmean(error):.1f} %")
            ax.set_ylabel("relative error to measured (%)")
            ax.set_title(f"{name}")
        else:
            window = _window(summary, pressure_range)
            proposed = summary["stiffness_mean"].sel(model="proposed").values[window]
            traditional = summary["stiffness_mean"].sel(model="traditional").values[window]
            ax.semilogx(load[window], 100 * (traditional - proposed) / proposed, color="tab:gray",
                        label="(traditional - proposed) / proposed")
            ax.axhline(0.0, color="k", linewidth=0.8)
            ax.set_ylabel("relative difference (%)")
            ax.set_title(f"{name}: no measured data configured\n(the paper's data are not public)")
        ax.set_xlabel("normal load P (N)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    _save(fig, path)


def grade_contact_figure(summaries: Mapping[str, xr.Dataset], path: str | Path) -> None:
    """Contact stiffness against load of every precision grade, both models, mean and spread."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, max(len(summaries), 1)))
    for ax, model in zip(axes, ("proposed", "traditional")):
        for colour, (name, summary) in zip(colours, summaries.items()):
            load = summary["load"].values
            mean = summary["stiffness_mean"].sel(model=model).values
            sd = summary["stiffness_sd"].sel(model=model).values
            ax.loglog(load, mean, color=colour, label=f"{name} (D3 = {summary.attrs['fractal_dimension']:.4f})")
            ax.fill_between(load, np.maximum(mean - sd, mean * 1e-3), mean + sd, color=colour, alpha=0.2, linewidth=0)
        form = next(iter(summaries.values())).attrs["traditional_form"] if summaries else ""
        ax.set_title("proposed (Eq. 10)" if model == "proposed" else f"traditional ({form})")
        ax.set_xlabel("normal load on the patch P (N)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    axes[0].set_ylabel("normal contact stiffness K (N/m)")
    _save(fig, path)


def mesh_cycle_figure(quasi_static: Mapping[str, xr.Dataset], path: str | Path,
                      others: Mapping[str, Mapping[str, xr.Dataset]] | None = None,
                      first: str = "paper") -> None:
    """Paper Fig. 14 analogue: contact and mesh stiffness over a mesh cycle per grade.

    Parameters
    ----------
    quasi_static : mapping
        Grade -> its quasi-static tables in the study's reference model ``first``.
    path : path-like
        PNG to write.
    others : mapping, optional
        Another model -> grade -> its quasi-static tables. When given, a third row draws
        each model's mesh stiffness (its rough contact, dash-dot) against the reference model's
        (solid) and the smooth Hertz contact (dotted) at every torque, in the columns of
        the grades the model runs.
    first : str
        The name of the reference model.
    """
    others = {name: tables for name, tables in (others or {}).items() if tables}
    rows = 3 if others else 2
    fig, axes = plt.subplots(rows, len(quasi_static), figsize=(5.0 * len(quasi_static), 3.5 * rows),
                             squeeze=False, sharex=True)
    styles = ("-.", (0, (5, 1, 1, 1, 1, 1)), (0, (3, 1)))
    for column, (name, ds) in enumerate(quasi_static.items()):
        roll = np.degrees(ds["cycle_roll_angle"].values)
        torques = ds["torque"].values
        colours = plt.cm.plasma(np.linspace(0.0, 0.8, torques.size))
        single = ds["pairs_in_contact"].values == 1
        for row, (name_var, label) in enumerate((("mesh_contact_stiffness_mean", "contact stiffness (N/m)"),
                                                 ("mesh_stiffness_mean", "mesh stiffness (N/m)"))):
            ax = axes[row, column]
            for colour, torque in zip(colours, torques):
                for model, style in (("proposed", "-"), ("traditional", "--")):
                    values = ds[name_var].sel(contact_model=model, torque=torque).values
                    ax.plot(roll, values, style, color=colour,
                            label=f"{model}, {torque:g} N m" if row == 0 else None)
            _shade_single_contact(ax, roll, single)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
            if name_var == "mesh_stiffness_mean":
                _per_face_width(ax, ds)
                ax.legend(fontsize=7)  # the ISO line's (the torques are named above)
        if others:
            ax = axes[2, column]
            for colour, torque in zip(colours, torques):
                mesh = ds["mesh_stiffness_mean"]
                ax.plot(roll, mesh.sel(contact_model="proposed", torque=torque).values, "-", color=colour,
                        label=f"{first}, {torque:g} N m")
                ax.plot(roll, mesh.sel(contact_model="hertz", torque=torque).values, ":", color=colour,
                        label="smooth Hertz" if torque == torques[-1] else None)
                for style, (other_name, tables) in zip(itertools.cycle(styles), others.items()):
                    if name in tables:
                        other = tables[name]["mesh_stiffness_mean"].sel(contact_model="proposed", torque=torque)
                        ax.plot(roll, other.values, linestyle=style, color=colour,
                                label=f"{other_name}" if torque == torques[-1] else None)
            _shade_single_contact(ax, roll, single)
            ax.set_ylabel("mesh stiffness (N/m)")
            ax.grid(True, alpha=0.3)
            _per_face_width(ax, ds)
            ax.legend(fontsize=7, ncol=2)
            axes[2, column].set_title(f"{name}: the models, smooth Hertz", fontsize=9)
        axes[0, column].set_title(f"{name} (grey: single-pair zone)")
        axes[-1, column].set_xlabel("driving-gear roll angle in the mesh cycle (deg)")
    axes[0, 0].legend(fontsize=7, ncol=2)
    _save(fig, path)


def _per_face_width_axis(ax: Any, face_width: float, scale: float = 1.0, location: str = "right") -> Any:
    """A secondary y axis of a mesh stiffness drawn in ``scale`` N/m, in N/(mm um) per unit
    face width, the unit of ISO 6336-1's c' and c_gamma: k / b with k in N/um and b in mm
    (``face_width`` in m). Returns the axis."""
    width_mm = 1e3 * float(face_width)
    factor = scale * 1e-6 / width_mm
    right = ax.secondary_yaxis(location, functions=(lambda k: k * factor, lambda c: c / factor))
    right.set_ylabel("per face width (N/(mm $\\mu$m))")
    return right


def _per_face_width(ax: Any, ds: xr.Dataset) -> Any:
    """:func:`_per_face_width_axis` on a mesh stiffness panel in N/m, and ISO's mean mesh
    stiffness c_gamma b as a grey line (the quasi-static tables' ``face_width`` and
    ``iso_mesh_stiffness``). Returns the right-hand axis."""
    ax.axhline(float(ds.attrs["iso_mesh_stiffness"]), color="0.45", linewidth=0.9, linestyle=(0, (6, 3)),
               label="ISO 6336-1 c$_\\gamma$ b")
    return _per_face_width_axis(ax, float(ds.attrs["face_width"]))


def static_te_cycle_figure(models: Mapping[str, Mapping[str, xr.Dataset]], path: str | Path,
                           first: str = "paper") -> None:
    """The loaded static transmission error over a mesh cycle, every model, per grade.

    The quasi-static mesh deflection delta along the line of action (``mesh_deflection_mean``,
    the seed mean, rough contact of the model) at each torque of the tables, in um: the
    loaded static TE of the model's perfect or modified involute (with tip relief and the
    face lead where the model has them; the per-tooth ISO 1328-1 deviations are in each
    relief model's ``loaded_transmission_error.png``). One column per grade, the reference
    model ``first`` solid with smooth Hertz dotted, the other models in the line styles of
    Figs. 16-17 but the dotted one (:data:`_MODEL_STYLES`); each line's label gives its
    peak-to-peak over the cycle.

    Parameters
    ----------
    models : mapping
        Model -> grade -> its quasi-static tables (the reference model first).
    path : path-like
        PNG to write.
    first : str
        The reference model.
    """
    grades = list(dict.fromkeys(grade for tables in models.values() for grade in tables))
    fig, axes = plt.subplots(1, len(grades), figsize=(5.2 * len(grades), 4.4), squeeze=False, sharey=True)
    # the reference model solid, the others in the styles of Figs. 16-17 but the dotted one,
    # which is smooth Hertz's here
    styles = ("-", *(style for style in _MODEL_STYLES if style != ":"))
    for column, grade in enumerate(grades):
        ax = axes[0, column]
        reference = models.get(first, {}).get(grade)
        shown = next(tables[grade] for tables in models.values() if grade in tables)
        roll = np.degrees(shown["cycle_roll_angle"].values)
        torques = shown["torque"].values
        colours = plt.cm.plasma(np.linspace(0.0, 0.8, torques.size))
        for style, (model, tables) in zip(styles, models.items()):
            if grade not in tables:
                continue
            delta = tables[grade]["mesh_deflection_mean"]
            for colour, torque in zip(colours, torques):
                um = 1e6 * delta.sel(contact_model="proposed", torque=torque).values
                ax.plot(roll, um, linestyle=style, color=colour,
                        label=f"{model}, {torque:g} N m (p-p {np.ptp(um):.2f} um)")
        if reference is not None:
            for colour, torque in zip(colours, torques):
                um = 1e6 * reference["mesh_deflection_mean"].sel(contact_model="hertz", torque=torque).values
                ax.plot(roll, um, ":", color=colour, label=f"smooth Hertz, {torque:g} N m (p-p {np.ptp(um):.2f} um)")
        ax.set_ylim(bottom=0.0)
        _shade_single_contact(ax, roll, shown["pairs_in_contact"].values == 1)
        ax.set_title(f"{grade} (grey: single-pair zone)", fontsize=10)
        ax.set_xlabel("driving-gear roll angle in the mesh cycle (deg)")
        ax.grid(True, alpha=0.3)
        if column == len(grades) - 1:  # one legend, beside the last grade
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[0, 0].set_ylabel("loaded static TE, mesh deflection (um)")
    fig.suptitle("loaded static transmission error over a mesh cycle (seed mean, each model's rough contact)",
                 fontsize=10)
    _save(fig, path)


def _shade_single_contact(ax: Any, roll: np.ndarray, single: np.ndarray) -> None:
    ymin, ymax = ax.get_ylim()
    ax.fill_between(roll, ymin, ymax, where=single, color="0.85", zorder=0, label=None)
    ax.set_ylim(ymin, ymax)


def operating_point_groups(summary: xr.Dataset) -> tuple[list[str], list[str]]:
    """Operating points at the most common speed (a load sweep) and at the most common torque
    (a speed sweep), each sorted along its sweep (the paper's Table 3 groups)."""
    points = [str(p) for p in summary["operating_point"].values]
    torque = dict(zip(points, summary["torque"].values))
    speed = dict(zip(points, summary["speed"].values))

    def most_common(values: dict) -> float:
        counts = pd.Series(list(values.values())).value_counts()
        return float(counts.index[0])

    at_speed = sorted((p for p in points if speed[p] == most_common(speed)), key=lambda p: torque[p])
    at_torque = sorted((p for p in points if torque[p] == most_common(torque)), key=lambda p: speed[p])
    return at_speed, at_torque


def acceleration_figure(runs: Mapping[str, xr.Dataset], mesh_periods: int, path: str | Path) -> None:
    """Paper Fig. 15 analogue: vertical acceleration of the driving gear per grade."""
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 2.3 * len(runs)), squeeze=False, sharex=True)
    for ax, (name, ds) in zip(axes[:, 0], runs.items()):
        axis = ds.attrs["vertical_axis"]
        signal = ds[f"acceleration_{axis}_driving"]
        end = mesh_periods / float(ds["mesh_frequency"])
        window = ds["time"].values <= end
        ax.plot(1e3 * ds["time"].values[window], signal.values[window], color="tab:red", linewidth=0.8)
        ax.set_ylabel(f"{name}\nacceleration (m/s$^2$)")
        ax.set_title(f"{name}: T = {ds.attrs['torque']:g} N m, S = {ds.attrs['speed_rpm']:g} rpm, "
                     f"RMS {float(ds['rms_acceleration']):.3g} m/s$^2$", fontsize=9)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time (ms)")
    _save(fig, path)


#: line styles of the models beside the reference one (solid), one each for the default
#: study's four (three had complete and complete_relief in one style)
_MODEL_STYLES = ("--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (8, 2)), (0, (1, 3)))


def rms_figure(summary: xr.Dataset, points: Sequence[str], along: str, path: str | Path,
               others: Mapping[str, xr.Dataset] | None = None, first: str = "paper") -> None:
    """Paper Figs. 16-17 analogue: RMS acceleration against load or speed, mean and spread over seeds.

    The study's reference model (``first``) as solid lines, one colour per grade; each other
    model of ``others`` (name -> its dynamics summary) in the same colours with its own line
    style.
    """
    fig, ax = plt.subplots(figsize=(9.6 if others else 7.4, 4.6))
    x = summary[along].sel(operating_point=list(points)).values
    colours = {}
    for name in summary["surface"].values:
        values = summary["rms_acceleration"].sel(surface=name, operating_point=list(points))
        mean, sd = values.mean("seed").values, values.std("seed").values
        line = ax.errorbar(x, mean, yerr=sd, marker="o", capsize=3, label=f"{name} ({first})")
        colours[str(name)] = line[0].get_color()
    for style, (other_name, other) in zip(itertools.cycle(_MODEL_STYLES), (others or {}).items()):
        for name in other["surface"].values:
            values = other["rms_acceleration"].sel(surface=name, operating_point=list(points))
            mean, sd = values.mean("seed").values, values.std("seed").values
            ax.errorbar(x, mean, yerr=sd, marker="s", markersize=4, capsize=2, linestyle=style,
                        color=colours.get(str(name)), label=f"{name} ({other_name})")
    ax.set_xlabel("input torque (N m)" if along == "torque" else "input speed (rpm)")
    ax.set_ylabel("RMS vertical acceleration of the driving gear (m/s$^2$)")
    fixed = "speed" if along == "torque" else "torque"
    value = float(summary[fixed].sel(operating_point=points[0])) if len(points) else float("nan")
    ax.set_title(f"at {fixed} {value:.0f} {'rpm' if fixed == 'speed' else 'N m'} (bars: SD over seeds)")
    ax.grid(True, alpha=0.3)
    # beside the axes: inside, the legend of five models and three grades hid a point
    ax.legend(fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    _save(fig, path)


def spectrum_cascade_figure(summary: xr.Dataset, points: Sequence[str], along: str, harmonics: int,
                            path: str | Path) -> None:
    """Paper Figs. 18-19 analogue: spectra over speed or load, mesh harmonics marked."""
    surfaces = list(summary["surface"].values)
    fig, axes = plt.subplots(1, len(surfaces), figsize=(4.8 * len(surfaces), 4.5), squeeze=False, sharey=True)
    order = summary["order"].values
    for ax, name in zip(axes[0], surfaces):
        peak = float(summary["amplitude"].sel(surface=name, operating_point=list(points)).mean("seed").max())
        for level, point in enumerate(points):
            spectrum = summary["amplitude"].sel(surface=name, operating_point=point).mean("seed").values
            f_m = float(summary["mesh_frequency"].sel(surface=name, operating_point=point).mean("seed"))
            offset = level * peak
            ax.plot(order * f_m / 1e3, offset + spectrum, linewidth=0.8)
            label = f"{float(summary[along].sel(operating_point=point)):g} {'N m' if along == 'torque' else 'rpm'}"
            ax.text(order[-1] * f_m / 1e3, offset, label, ha="right", va="bottom", fontsize=8)
            for k in range(1, harmonics + 1):
                ax.plot([k * f_m / 1e3] * 2, [offset, offset + 0.9 * peak], ":", color="0.5", linewidth=0.7)
        ax.set_xlabel("frequency (kHz)")
        ax.set_xlim(0, None)
        ax.set_title(f"{name} (dotted: k f$_m$, k = 1..{harmonics})")
        ax.grid(True, alpha=0.2)
    axes[0, 0].set_ylabel("amplitude (m/s$^2$), offset per operating point")
    _save(fig, path)


def mesh_stiffness_factors_figure(fig20: xr.Dataset, path: str | Path) -> None:
    """Paper Fig. 20 analogue: dynamic mesh stiffness traces for each varied factor.

    The traces are drawn over the driving gear's rotation, 6 n t degrees at n rpm: the
    paper draws them over time, where the traces of two speeds run out of phase after the
    first mesh period and panel (b) cannot be read; in rotation every speed's mesh cycles
    line up (360 / z_p degrees each), and panel (b) shows the common range of its speeds.
    The other panels are at the maps' base speed.
    """
    panels = (("mesh_stiffness_torque", "torque", "{:.0f} N m", "(a) input torque"),
              ("mesh_stiffness_speed", "speed", "{:.0f} rpm", "(b) speed"),
              ("mesh_stiffness_dimension", "fractal_dimension", "D = {:.3g}", "(c) fractal dimension D"),
              ("mesh_stiffness_roughness", "fractal_roughness", "G = {:.3g} m", "(d) fractal roughness G"))
    fig, axes = plt.subplots(2, 2, figsize=(12.5, 7))
    time = fig20["trace_time"].values
    base_speed = float(fig20.attrs["base_speed_rpm"])
    for ax, (name, dim, label, title) in zip(axes.ravel(), panels):
        da = fig20[name]
        values = da[dim].values
        colours = plt.cm.viridis(np.linspace(0.0, 0.9, values.size))
        ends = []
        for colour, value in zip(colours, values):
            speed = float(value) if dim == "speed" else base_speed
            rotation = 6.0 * speed * time  # degrees
            ends.append(rotation[-1])
            ax.plot(rotation, da.sel({dim: value}).values / 1e9, color=colour, linewidth=0.9,
                    label=label.format(value))
        ax.set_xlim(0.0, min(ends))
        ax.set_title(title if dim != "speed" else f"{title}: the common rotation of the speeds")
        ax.set_ylabel("mesh stiffness (10$^9$ N/m)")
        _per_face_width_axis(ax, float(fig20.attrs["face_width"]), scale=1e9)
        ax.set_xlabel("driving-gear rotation (deg)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    _model_title(fig, fig20)
    _save(fig, path, w_pad=4.0)  # room for the right-hand axes' labels


def _cell_edges(values: np.ndarray, log: bool) -> np.ndarray:
    """Edges of the cells centred on ``values`` (sorted), midway between neighbours, in
    log10 for a log axis (linear midpoints put a cell's edge below zero on a log axis and
    draw the first cell as a sliver)."""
    v = np.log10(values) if log else np.asarray(values, dtype=float)
    if v.size == 1:
        half = 0.5 if log else max(abs(float(v[0])) * 0.05, 1e-12)
        edges = np.array([v[0] - half, v[0] + half])
    else:
        mid = 0.5 * (v[1:] + v[:-1])
        edges = np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])
    return 10.0 ** edges if log else edges


def _map(ax: plt.Axes, da: xr.DataArray, x: str, y: str, label: str, log_x: bool = False,
         log_y: bool = False, pad: float = 0.05) -> Any:
    """A (y, x) colour map of ``da`` with its colour bar (returned; ``pad`` between them, a
    fraction of the panel's width)."""
    grid = da.sortby(x).sortby(y).transpose(y, x)
    mesh = ax.pcolormesh(_cell_edges(grid[x].values, log_x), _cell_edges(grid[y].values, log_y), grid.values,
                         shading="flat", cmap="viridis")
    bar = plt.colorbar(mesh, ax=ax, label=label, pad=pad)
    if log_x:
        ax.set_xscale("log")
    if log_y:
        ax.set_yscale("log")
    return bar


_AXIS_LABELS = {"torque": "input torque (N m)", "speed": "speed (rpm)",
                "fractal_dimension": "fractal dimension D", "fractal_roughness": "fractal roughness G (m)"}


def _mark_surfaces(ax: plt.Axes, marks: Mapping[str, Any] | None) -> None:
    """On a G x D map: contours of the expected Ra of the Eq. 1 surface (closed form on the
    map surface), the study's surfaces at their (D3, G3) and the recommended point."""
    if not marks:
        return
    from roughgear.surface import frequency_index_max_of, ra_closed_form

    (g_low, g_high), (d_low, d_high) = ax.get_xlim(), ax.get_ylim()
    shape = marks.get("surface")
    if shape:
        n_max = int(shape["n_max"]) if "n_max" in shape else frequency_index_max_of(shape)
        g = np.geomspace(g_low, g_high, 60)
        d = np.linspace(d_low, d_high, 60)
        ra = np.array([[ra_closed_form(di, gi, float(shape["sample_length"]), float(shape["gamma"]), n_max)
                        for gi in g] for di in d]) * 1e6
        lines = ax.contour(g, d, ra, levels=6, colors="white", linewidths=0.7, alpha=0.8)
        ax.clabel(lines, fmt="Ra %.2g um", fontsize=6)
    for name, (dimension, roughness) in (marks.get("grades") or {}).items():
        ax.plot(roughness, dimension, "o", mfc="white", mec="black", ms=6)
        ax.annotate(name, (roughness, dimension), textcoords="offset points", xytext=(5, 4), fontsize=7,
                    color="white")
    if marks.get("recommended"):
        dimension, roughness = marks["recommended"]
        ax.plot(roughness, dimension, "*", color="red", mec="black", ms=12, label="recommended")
        ax.legend(fontsize=7, loc="lower right")
    # the map's own extent, widened to hold every mark (a surface off the grid shows so)
    points = [(float(d), float(g)) for d, g in (marks.get("grades") or {}).values()]
    if marks.get("recommended"):
        points.append(tuple(float(v) for v in marks["recommended"]))
    if points:
        gs, ds = [g for _, g in points], [d for d, _ in points]
        ax.set_xlim(min(g_low, min(gs) / 1.3), max(g_high, max(gs) * 1.3))
        ax.set_ylim(min(d_low, min(ds) - 0.01), max(d_high, max(ds) + 0.01))
    else:
        ax.set_xlim(g_low, g_high)
        ax.set_ylim(d_low, d_high)


def max_mesh_stiffness_maps_figure(fig21: xr.Dataset, path: str | Path,
                                   marks: Mapping[str, Any] | None = None) -> None:
    """Paper Fig. 21 analogue: maximum mesh stiffness over five parameter pairs; on the G x D
    panel the Ra contours, the study's surfaces and the recommended point (``marks``:
    ``grades`` {name: (D3, G3)}, ``surface`` the map surface, ``recommended`` (D3, G3))."""
    panels = (("max_mesh_stiffness_torque_D", "torque", "fractal_dimension", "(a)"),
              ("max_mesh_stiffness_torque_G", "torque", "fractal_roughness", "(b)"),
              ("max_mesh_stiffness_speed_D", "speed", "fractal_dimension", "(c)"),
              ("max_mesh_stiffness_speed_G", "speed", "fractal_roughness", "(d)"),
              ("max_mesh_stiffness_G_D", "fractal_roughness", "fractal_dimension", "(e)"))
    fig, axes = plt.subplots(2, 3, figsize=(17, 8.5))
    for ax, (name, x, y, tag) in zip(axes.ravel(), panels):
        # the colour bar's N/(mm um) axis on its left, in the gap the pad leaves
        bar = _map(ax, fig21[name] / 1e9, x, y, "max mesh stiffness (10$^9$ N/m)",
                   log_x=x == "fractal_roughness", log_y=y == "fractal_roughness", pad=0.22)
        _per_face_width_axis(bar.ax, float(fig21.attrs["face_width"]), scale=1e9, location="left")
        ax.set_xlabel(_AXIS_LABELS[x])
        ax.set_ylabel(_AXIS_LABELS[y])
        ax.set_title(tag)
        if (x, y) == ("fractal_roughness", "fractal_dimension"):
            _mark_surfaces(ax, marks)
    axes.ravel()[-1].axis("off")
    _model_title(fig, fig21)
    _save(fig, path)


def vibration_maps_figure(fig22: xr.Dataset, path: str | Path, marks: Mapping[str, Any] | None = None) -> None:
    """Paper Fig. 22 analogue: RMS and peak-to-peak acceleration over G x D, with the marks
    of :func:`max_mesh_stiffness_maps_figure`."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, (name, label) in zip(axes, (("rms_acceleration", "(a) RMS acceleration (m/s$^2$)"),
                                        ("peak_to_peak_acceleration", "(b) peak-to-peak acceleration (m/s$^2$)"))):
        _map(ax, fig22[name], "fractal_roughness", "fractal_dimension", label, log_x=True)
        ax.set_xlabel(_AXIS_LABELS["fractal_roughness"])
        ax.set_ylabel(_AXIS_LABELS["fractal_dimension"])
        ax.set_title(label)
        _mark_surfaces(ax, marks)
    _model_title(fig, fig22)
    _save(fig, path)
