"""Figures of the checks (PNG, matplotlib without a display): the measured vibration beside
the simulated (Figs. 16-17 with measured points), the Sobol indices, the BEM cross-check of
the contact curves, the grade effect and its split into roughness and deviations, the
dynamic factor against ISO 6336-1's K_v and the grade effect's robustness to the assumed
values. The pipeline's other figures are in :mod:`roughgear.plotting` (whose saving and
operating-point helpers these use) and :mod:`roughgear.plotting_microgeometry`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from roughgear.plotting import COLOURS, _save, operating_point_groups, plt

if TYPE_CHECKING:  # the datasets come in read; the grade-effect figures read CSV only
    import xarray as xr

__all__ = ["bem_contact_figure", "dynamic_factor_figure", "grade_effect_figure", "grade_split_figure",
           "measured_vibration_figure", "robustness_figure", "sobol_indices_figure"]


def measured_vibration_figure(summary: xr.Dataset, comparison: pd.DataFrame, path: str | Path) -> None:
    """Paper Figs. 16-17 with measured points: RMS against torque and against speed.

    Lines: simulated RMS per grade (mean over seeds, bars one standard deviation) over the
    load sweep (the most common speed) and the speed sweep (the most common torque) of
    :func:`operating_point_groups`. Markers: the measured RMS of ``comparison`` (the
    ``results/validation/vibration.csv`` table), in the grade's colour where the file is
    that grade's, black where one file serves every grade of the point.
    """
    at_speed, at_torque = operating_point_groups(summary)
    measured = comparison[comparison["metric"] == "rms"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, points, along in ((axes[0], at_speed, "torque"), (axes[1], at_torque, "speed")):
        column = "torque_N_m" if along == "torque" else "speed_rpm"
        x = summary[along].sel(operating_point=list(points)).values
        colours = {}
        for name in summary["surface"].values:
            values = summary["rms_acceleration"].sel(surface=name, operating_point=list(points))
            line = ax.errorbar(x, values.mean("seed").values, yerr=values.std("seed").values, marker="o",
                               capsize=3, label=f"{name} simulated")
            colours[str(name)] = line.lines[0].get_color()
        shown = measured[measured["operating_point"].isin(list(points))]
        shared_label = True
        labelled: set[str] = set()  # one legend entry per grade, not per point
        for (point, _), group in shown.groupby(["operating_point", "measured_file"], sort=True):
            if group["grade"].nunique() > 1:
                ax.plot(group[column].iloc[:1], group["measured_m_s2"].iloc[:1], "D", color="k", markersize=8,
                        label="measured (all grades)" if shared_label else None)
                shared_label = False
            else:
                grade = str(group["grade"].iloc[0])
                ax.plot(group[column], group["measured_m_s2"], "D", color=colours.get(grade, "k"), markersize=8,
                        markerfacecolor="none", markeredgewidth=1.5,
                        label=None if grade in labelled else f"{grade} measured")
                labelled.add(grade)
        fixed = "speed" if along == "torque" else "torque"
        value = float(summary[fixed].sel(operating_point=points[0])) if len(points) else float("nan")
        ax.set_xlabel("input torque (N m)" if along == "torque" else "input speed (rpm)")
        ax.set_ylabel("RMS vertical acceleration of the driving gear (m/s$^2$)")
        ax.set_title(f"({'a' if along == 'torque' else 'b'}) at {fixed} {value:g} "
                     f"{'rpm' if fixed == 'speed' else 'N m'}", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    _save(fig, path)


def sobol_indices_figure(indices: xr.Dataset, ranking: pd.DataFrame, path: str | Path) -> None:
    """Global sensitivity: S1 and ST with their bootstrap intervals per output, and Morris mu*.

    One panel per output (``max_mesh_stiffness``, ``rms_acceleration``) with the first-
    and total-order Sobol indices of each parameter (error bars: the bootstrap confidence
    half-widths) and, above each pair of bars, the parameter's one-at-a-time rank of
    ``ranking`` (``results/validation/sensitivity_ranking.csv``); a last panel with the
    Morris mu* of both outputs (relative to the output's mean, error bars the bootstrap
    interval of mu*).
    """
    parameters = [str(p) for p in indices["parameter"].values]
    outputs = [str(o) for o in indices["output"].values]
    x = np.arange(len(parameters))
    fig, axes = plt.subplots(1, len(outputs) + 1, figsize=(4.6 * (len(outputs) + 1), 4.2))
    for ax, output in zip(axes, outputs):
        sel = indices.sel(output=output)
        ax.bar(x - 0.2, sel["S1"].values, 0.4, yerr=sel["S1_conf"].values, capsize=3, label="S1 (first order)")
        ax.bar(x + 0.2, sel["ST"].values, 0.4, yerr=sel["ST_conf"].values, capsize=3, label="ST (total)")
        rows = ranking[ranking["output"] == output].set_index("parameter")
        top = np.nanmax(sel["ST"].values + sel["ST_conf"].values)
        for i, p in enumerate(parameters):
            if p in rows.index:
                ax.text(x[i], 1.05 * top, f"OAT #{int(rows.loc[p, 'rank_oat'])}", ha="center", fontsize=8)
        ax.set_xticks(x, [p.replace("_", "\n") for p in parameters], fontsize=8)
        ax.set_ylabel("Sobol index (1)")
        ax.set_ylim(min(0.0, float(np.nanmin(sel["S1"].values - sel["S1_conf"].values))), 1.2 * top)
        ax.set_title(output.replace("_", " "), fontsize=10)
        ax.axhline(0.0, color="k", linewidth=0.5)
        ax.legend(fontsize=7)
    ax = axes[-1]
    width = 0.8 / len(outputs)
    for j, output in enumerate(outputs):
        sel = indices.sel(output=output)
        ax.bar(x - 0.4 + width * (j + 0.5), sel["morris_mu_star"].values, width, yerr=sel["morris_mu_star_conf"].values,
               capsize=3, label=output.replace("_", " "))
    ax.set_xticks(x, [p.replace("_", "\n") for p in parameters], fontsize=8)
    ax.set_ylabel("Morris mu* / output mean (1)")
    ax.set_title("Morris screening", fontsize=10)
    ax.legend(fontsize=7)
    _save(fig, path)


def bem_contact_figure(pairs: Mapping[str, tuple[xr.Dataset, xr.Dataset]], path: str | Path) -> None:
    """BEM stiffness K(P) (points: interfacial filled, total open) beside the proposed and
    traditional curves, one panel per surface.

    ``pairs`` maps a panel label to (BEM dataset, contact-stage dataset) of one surface and seed.
    """
    n = max(len(pairs), 1)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 4.0), squeeze=False)
    for ax, (label, (bem, contact)) in zip(axes[0], pairs.items()):
        for model in ("proposed", "traditional"):
            ax.loglog(contact["load"].sel(model=model).values, contact["stiffness"].sel(model=model).values,
                      color=COLOURS[model], label=model if model == "proposed" else
                      f"traditional ({contact.attrs['traditional_form']})")
        kind = "elastic-plastic" if int(bem.attrs["plasticity"]) else "elastic"
        ax.loglog(bem["load"].values, bem["stiffness_interfacial"].values, "ko", markersize=4,
                  label=f"BEM ({kind}), interfacial -dP/d(mean gap)")
        ax.loglog(bem["load"].values, bem["stiffness"].values, "o", mfc="none", mec="0.4", markersize=4,
                  label="BEM, flat's dP/d(approach) (with the patch's sinking)")
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("normal load P (N)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("normal contact stiffness K (N/m)")
    _save(fig, path)


def _point_labels(points: Sequence[str], torques: Any, speeds: Any) -> list[str]:
    """Tick labels of operating points with their torque and speed (a torque sweep and a speed
    sweep share an axis: the label says which is which)."""
    return [f"{p}\n{t:.0f} N m\n{v:.0f} rpm" for p, t, v in zip(points, torques, speeds)]


def grade_effect_figure(effect: pd.DataFrame, change: pd.DataFrame, path: str | Path) -> None:
    """The grade effect: RMS and peak-to-peak per grade, operating point and model.

    One column per model, rows RMS and peak-to-peak of the driving gear's vertical
    acceleration; per operating point the mean over seeds of each grade with its confidence
    interval (``grade_effect.csv``), and above each group the finest-to-coarsest change in
    per cent, marked "n.r." where the seeds do not resolve it (``grade_change.csv``).
    """
    models = list(dict.fromkeys(effect["model"]))
    grades = list(dict.fromkeys(effect["grade"]))
    metrics = [("rms_acceleration", "RMS (m/s$^2$)"), ("peak_to_peak_acceleration", "peak-to-peak (m/s$^2$)")]
    fig, axes = plt.subplots(len(metrics), len(models), figsize=(4.2 * len(models), 6.4),
                             squeeze=False, sharex=True)
    for col, model in enumerate(models):
        for row, (metric, label) in enumerate(metrics):
            ax = axes[row, col]
            data = effect[(effect["model"] == model) & (effect["metric"] == metric)]
            points = list(dict.fromkeys(data["operating_point"]))
            x = np.arange(len(points))
            width = 0.8 / max(len(grades), 1)
            for i, grade in enumerate(grades):
                one = data[data["grade"] == grade].set_index("operating_point").reindex(points)
                err = np.vstack([one["mean"] - one["ci_low"], one["ci_high"] - one["mean"]])
                ax.errorbar(x + (i - (len(grades) - 1) / 2) * width, one["mean"],
                            yerr=np.nan_to_num(err), fmt="o", capsize=2, label=str(grade))
            moved = change[(change["model"] == model) & (change["metric"] == metric)]
            moved = moved.set_index("operating_point").reindex(points)
            # the interval is NaN for one seed: the means then set the scale
            values = np.concatenate([data["ci_high"].to_numpy(dtype=float), data["mean"].to_numpy(dtype=float)])
            top = float(np.nanmax(values)) if np.isfinite(values).any() else 1.0
            for xi, (_, r) in zip(x, moved.iterrows()):
                text = f"{100 * r['relative_change']:+.0f} %" + ("" if r["resolved"] else " n.r.")
                ax.text(xi, top * 1.04, text, ha="center", fontsize=7)
            first = data.drop_duplicates("operating_point").set_index("operating_point").reindex(points)
            ax.set_xticks(x, _point_labels(points, first["torque_Nm"], first["speed_rpm"]), fontsize=7)
            ax.set_ylim(0, top * 1.15)
            ax.grid(True, axis="y", alpha=0.3)
            if col == 0:
                ax.set_ylabel(label)
            if row == 0:
                ax.set_title(model)
    axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.suptitle("grade effect: mean over seeds and its confidence interval; "
                 "change finest to coarsest grade (n.r.: not resolved by the seeds)", fontsize=9)
    _save(fig, path)


def grade_split_figure(change: pd.DataFrame, path: str | Path) -> None:
    """Where the grade change of a model with deviations comes from: roughness or deviations.

    One column per model whose change is split (``grade_change.csv`` rows with a
    ``roughness_part``), rows RMS and peak-to-peak; per operating point (labelled with its
    torque and speed) three bars, finest to coarsest grade: the roughness part (the change
    of the model without deviations that shares its mesh tables, ``roughness_model``, with
    that model's seed interval), the deviations' part (the rest, without an interval: the
    two models share seeds) and the total (the model's own change with its interval).
    A study without such a model gets one panel that says so.
    """
    metrics = [("rms_acceleration", "RMS change (m/s$^2$)"),
               ("peak_to_peak_acceleration", "peak-to-peak change (m/s$^2$)")]
    split = change[change["roughness_part"].notna()] if "roughness_part" in change else change.iloc[:0]
    models = list(dict.fromkeys(split["model"]))
    if not models:
        fig, ax = plt.subplots(figsize=(6.0, 2.0))
        ax.axis("off")
        ax.text(0.5, 0.5, "no model of the study has deviations and a model without them\n"
                "that shares its mesh tables: no split of the grade change", ha="center", va="center")
        _save(fig, path)
        return
    fig, axes = plt.subplots(len(metrics), len(models), figsize=(4.6 * len(models), 6.4), squeeze=False)
    kinds = [("roughness", "C0"), ("deviations", "C3"), ("total", "0.35")]
    for col, model in enumerate(models):
        for row, (metric, label) in enumerate(metrics):
            ax = axes[row, col]
            rows = split[(split["model"] == model) & (split["metric"] == metric)]
            points = list(dict.fromkeys(rows["operating_point"]))
            rows = rows.set_index("operating_point").reindex(points)
            rough_model = str(rows["roughness_model"].iloc[0]) if "roughness_model" in rows else ""
            base = change[(change["model"] == rough_model) & (change["metric"] == metric)]
            base = base.set_index("operating_point").reindex(points)
            x = np.arange(len(points))
            values = {"roughness": (rows["roughness_part"], base["ci_low"], base["ci_high"]),
                      "deviations": (rows["deviation_part"], None, None),
                      "total": (rows["change"], rows["ci_low"], rows["ci_high"])}
            for i, (kind, colour) in enumerate(kinds):
                mean, low, high = values[kind]
                mean = mean.to_numpy(dtype=float)
                err = None
                if low is not None and np.isfinite(low.to_numpy(dtype=float)).any():  # one seed: none
                    err = np.nan_to_num(np.vstack([mean - low.to_numpy(dtype=float),
                                                   high.to_numpy(dtype=float) - mean]))
                label_of = {"roughness": f"roughness ({rough_model})", "deviations": "deviations",
                            "total": f"total ({model})"}[kind]
                ax.bar(x + (i - 1) * 0.27, mean, 0.25, yerr=err, capsize=2, color=colour, label=label_of)
            ax.axhline(0.0, color="k", linewidth=0.6)
            ax.set_xticks(x, _point_labels(points, rows["torque_Nm"], rows["speed_rpm"]), fontsize=7)
            ax.grid(True, axis="y", alpha=0.3)
            if col == 0:
                ax.set_ylabel(label)
            if row == 0:
                first = rows.iloc[0] if len(rows) else None
                grades = "" if first is None or "from_grade" not in rows else \
                    f": {first['from_grade']} to {first['to_grade']}"
                ax.set_title(f"{model}{grades}", fontsize=10)
                ax.legend(fontsize=7)
    fig.suptitle("grade change split into its roughness and deviation parts\n(mean over seeds; "
                 "the seed interval where there are two seeds or more)", fontsize=9)
    _save(fig, path)


def dynamic_factor_figure(table: pd.DataFrame, path: str | Path) -> None:
    """The simulated dynamic factor of every model beside ISO 6336-1's K_v.

    One panel per grade; per operating point (labelled with its torque and speed) the mean
    over seeds of each model's largest dynamic over static mesh force with its confidence
    interval, and ISO 6336-1:2019 Method B's K_v of the grade as a black bar
    (``dynamic_factor.csv``).
    """
    grades = list(dict.fromkeys(table["grade"]))
    models = list(dict.fromkeys(table["model"]))
    fig, axes = plt.subplots(1, len(grades), figsize=(4.6 * len(grades), 4.2), squeeze=False,
                             sharey=True)
    top = float(np.nanmax(table[["ci_high", "dynamic_factor", "iso_kv"]].to_numpy(dtype=float)))
    for col, grade in enumerate(grades):
        ax = axes[0, col]
        data = table[table["grade"] == grade]
        points = list(dict.fromkeys(data["operating_point"]))
        first = data.drop_duplicates("operating_point").set_index("operating_point").reindex(points)
        x = np.arange(len(points))
        width = 0.8 / max(len(models) + 1, 1)
        ax.errorbar(x - 0.4 + width / 2, first["iso_kv"], fmt="_", color="black", markersize=14,
                    markeredgewidth=2.5, label="ISO 6336-1 K$_v$ (Method B)")
        for i, model in enumerate(models):
            one = data[data["model"] == model].set_index("operating_point").reindex(points)
            err = np.vstack([one["dynamic_factor"] - one["ci_low"], one["ci_high"] - one["dynamic_factor"]])
            ax.errorbar(x - 0.4 + (i + 1.5) * width, one["dynamic_factor"], yerr=np.nan_to_num(err),
                        fmt="o", capsize=2, label=model)
        ax.set_xticks(x, _point_labels(points, first["torque_Nm"], first["speed_rpm"]), fontsize=7)
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_ylim(0.9, top * 1.08)
        ax.grid(True, axis="y", alpha=0.3)
        ax.set_title(f"{grade} (ISO grade {int(first['accuracy_grade'].iloc[0])})", fontsize=9)
        if col == 0:
            ax.set_ylabel("largest dynamic / static mesh force")
    axes[0, -1].legend(fontsize=7, loc="upper right")
    fig.suptitle("dynamic factor: simulation (mean over seeds, confidence interval) and "
                 "ISO 6336-1:2019 Method B", fontsize=9)
    _save(fig, path)


def robustness_figure(settings: pd.DataFrame, verdict: pd.DataFrame, path: str | Path) -> None:
    """The grade effect over the assumed values, one value changed at a time.

    One panel per base model; per operating point (labelled with torque and speed) the
    relative RMS change from the finest to the coarsest grade at every setting (marker per
    varied key and value, with the seed interval), and the verdict above it: whether the
    sign ("sign") and the size ("size", within a factor of 2 of the base's) hold over all.
    """
    bases = list(dict.fromkeys(verdict["base_model"]))
    fig, axes = plt.subplots(1, len(bases), figsize=(9.0 * len(bases), 5.2), squeeze=False)
    for col, base in enumerate(bases):
        ax = axes[0, col]
        data = settings[settings["base_model"] == base]
        points = list(dict.fromkeys(data["operating_point"]))
        own = data[data["model"] == base]
        base_values = ", ".join(f"{k} = {v:g}" for k, v in dict.fromkeys(zip(own["key"], own["value"])))
        cases = [("base", base_values, True)]
        cases += [(k, v, False) for k, v in dict.fromkeys(zip(data.loc[data["model"] != base, "key"],
                                                              data.loc[data["model"] != base, "value"]))]
        x = np.arange(len(points))
        width = 0.8 / max(len(cases), 1)
        for i, (key, value, is_base) in enumerate(cases):
            one = own if is_base else data[(data["key"] == key) & (data["value"] == value)
                                           & (data["model"] != base)]
            one = one.drop_duplicates("operating_point").set_index("operating_point").reindex(points)
            base_mean = one["change_m_s2"] / one["relative_change"]
            low = 100 * (one["change_m_s2"] - one["ci_low_m_s2"]) / base_mean
            high = 100 * (one["ci_high_m_s2"] - one["change_m_s2"]) / base_mean
            label = f"base: {value}" if is_base else f"{key} = {value:g}"
            ax.errorbar(x - 0.4 + (i + 0.5) * width, 100 * one["relative_change"],
                        yerr=np.nan_to_num(np.vstack([low, high])), fmt="o" if is_base else "s",
                        capsize=2, label=label, color="black" if is_base else None)
        marks = verdict[verdict["base_model"] == base].set_index("operating_point").reindex(points)
        top = float(np.nanmax(100 * data["relative_change"].to_numpy(dtype=float)))
        for xi, (_, r) in zip(x, marks.iterrows()):
            text = {"flips": "sign flips", "holds": "sign holds", "unresolved": "sign n.r."}[r["sign"]] + (
                "\nsize holds" if r["size_holds"] else "")
            ax.text(xi, top * 1.08 + 2, text, ha="center", fontsize=7)
        first = data.drop_duplicates("operating_point").set_index("operating_point").reindex(points)
        ax.set_xticks(x, _point_labels(points, first["torque_Nm"], first["speed_rpm"]), fontsize=7)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_ylim(top=top * 1.25 + 8)
        ax.set_ylabel("RMS change, finest to coarsest grade (%)")
        ax.set_title(f"{base}: one assumed value changed at a time (n.r.: a seed interval includes 0)",
                     fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)
    _save(fig, path)
