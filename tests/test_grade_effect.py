"""The grade-effect tables: means and Student-t intervals over seeds, paired changes, the split."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from scipy import stats

from roughgear.grade_effect import grade_change, grade_change_split, grade_statistics
from roughgear.stages.validation import grade_effect_job

SURFACES = ["grade5", "grade6", "grade7"]
POINTS = ["op1", "op2"]


def summary(rms: np.ndarray) -> xr.Dataset:
    """A dynamics summary with rms (surface, seed, operating_point) and 2 harmonics."""
    harmonic = np.stack([rms * 0.5, rms * 0.25], axis=-1)
    return xr.Dataset(
        {"rms_acceleration": (("surface", "seed", "operating_point"), rms),
         "peak_to_peak_acceleration": (("surface", "seed", "operating_point"), 4 * rms),
         "dynamic_factor": (("surface", "seed", "operating_point"), 1 + rms / 1000),
         "dynamic_factor_p99": (("surface", "seed", "operating_point"), 1 + rms / 2000),
         "harmonic_amplitude": (("surface", "seed", "operating_point", "harmonic"), harmonic)},
        coords={"surface": SURFACES, "seed": [0, 1, 2], "operating_point": POINTS,
                "torque": ("operating_point", [125.0, 250.0]), "speed": ("operating_point", [2000.0, 2000.0]),
                "harmonic": [1, 2]})


@pytest.fixture
def summaries():
    rng = np.random.default_rng(4)
    seed_effect = rng.normal(0, 5, (1, 3, 1))  # shared by the grades of a seed
    paper = 100 + seed_effect + rng.normal(0, 0.1, (3, 3, 2)) + np.array([0, 1, 2])[:, None, None]
    rough = 100 + seed_effect + rng.normal(0, 0.1, (3, 3, 2)) + np.array([0, 0.5, 1.0])[:, None, None]
    deviations = rough + np.array([0, 10, 20])[:, None, None]
    return {"paper": summary(paper), "complete": summary(rough), "complete_deviations": summary(deviations)}


def test_the_statistics_are_the_mean_and_the_student_interval_over_seeds(summaries):
    table = grade_statistics(summaries, SURFACES, harmonics=2, conf_level=0.9)
    assert set(table["metric"]) == {"rms_acceleration", "peak_to_peak_acceleration", "dynamic_factor",
                                    "dynamic_factor_p99", "harmonic_1", "harmonic_2"}
    assert len(table) == 3 * 3 * 2 * 6  # models x grades x points x metrics
    row = table[(table["model"] == "complete") & (table["grade"] == "grade6")
                & (table["operating_point"] == "op2") & (table["metric"] == "rms_acceleration")].iloc[0]
    values = summaries["complete"]["rms_acceleration"].sel(surface="grade6", operating_point="op2").values
    half = stats.t.ppf(0.95, 2) * values.std(ddof=1) / np.sqrt(3)
    assert row["mean"] == pytest.approx(values.mean())
    assert (row["ci_low"], row["ci_high"]) == pytest.approx((values.mean() - half, values.mean() + half))
    assert row["n_seeds"] == 3 and row["torque_Nm"] == 250.0 and row["units"] == "m s-2"


def test_the_change_is_paired_by_seed_and_says_whether_the_seeds_resolve_it(summaries):
    change = grade_change(summaries, "grade5", "grade7", harmonics=2, conf_level=0.95)
    rms = change[change["metric"] == "rms_acceleration"].set_index(["model", "operating_point"])
    # the seed effect (SD 5) cancels in the paired difference: the +2 of the paper's model is
    # resolved although the seeds scatter by 5 around it
    assert rms.loc[("paper", "op1"), "change"] == pytest.approx(2.0, abs=0.3)
    assert bool(rms.loc[("paper", "op1"), "resolved"])
    assert rms.loc[("complete_deviations", "op2"), "change"] == pytest.approx(21.0, abs=0.3)
    assert rms.loc[("paper", "op1"), "relative_change"] == pytest.approx(
        rms.loc[("paper", "op1"), "change"]
        / summaries["paper"]["rms_acceleration"].sel(surface="grade5", operating_point="op1").mean())
    # one seed resolves nothing
    one = {"paper": summaries["paper"].isel(seed=[0])}
    single = grade_change(one, "grade5", "grade7", harmonics=2, conf_level=0.95)
    assert not single["resolved"].any() and single["ci_low"].isna().all()


def test_the_split_gives_the_roughness_and_the_deviations_their_parts(summaries):
    change = grade_change(summaries, "grade5", "grade7", harmonics=2, conf_level=0.95)
    split = grade_change_split(change, roughness="complete", complete="complete_deviations")
    row = split[(split["operating_point"] == "op1") & (split["metric"] == "rms_acceleration")].iloc[0]
    assert row["total"] == pytest.approx(row["roughness_part"] + row["deviation_part"])
    assert row["roughness_part"] == pytest.approx(1.0, abs=0.3)
    assert row["deviation_part"] == pytest.approx(20.0, abs=0.3)
    assert row["deviation_share"] == pytest.approx(row["deviation_part"] / row["total"])
    assert (row["model"], row["roughness_model"]) == ("complete_deviations", "complete")
    effect, table = grade_effect_job(summaries, SURFACES, [["complete", "complete_deviations"]],
                                     harmonics=2, conf_level=0.95)
    assert set(table["from_grade"]) == {"grade5"} and set(table["to_grade"]) == {"grade7"}
    assert table.loc[table["model"] == "paper", "deviation_part"].isna().all()
    assert table.loc[table["model"] == "complete_deviations", "deviation_part"].notna().all()


def test_the_figure_draws_one_seed_without_intervals(summaries, tmp_path):
    from roughgear import plotting_validation

    one = {name: ds.isel(seed=[0]) for name, ds in summaries.items()}
    effect, change = grade_effect_job(one, SURFACES, [["complete", "complete_deviations"]],
                                      harmonics=2, conf_level=0.95)
    assert effect["ci_low"].isna().all() and not change["resolved"].any()
    plotting_validation.grade_effect_figure(effect, change, tmp_path / "grade_effect.png")
    assert (tmp_path / "grade_effect.png").read_bytes()[:4] == b"\x89PNG"


def test_the_split_figure_draws_each_part_as_the_table_gives_it(summaries, tmp_path, monkeypatch):
    """grade_split.png: per operating point the roughness part, the deviations' part and the
    total of grade_change.csv, in that order, the total with its seed interval; a study
    without a split model gets the panel that says so."""
    from roughgear import plotting_validation

    effect, change = grade_effect_job(summaries, SURFACES, [["complete", "complete_deviations"]],
                                      harmonics=2, conf_level=0.95)
    assert set(change.loc[change["roughness_part"].notna(), "roughness_model"]) == {"complete"}
    drawn = []
    real_save = plotting_validation._save
    monkeypatch.setattr(plotting_validation, "_save", lambda fig, path, **kw: drawn.append(fig) or real_save(fig, path, **kw))
    plotting_validation.grade_split_figure(change, tmp_path / "grade_split.png")
    assert (tmp_path / "grade_split.png").read_bytes()[:4] == b"\x89PNG"
    rms = change[(change["model"] == "complete_deviations") & (change["metric"] == "rms_acceleration")]
    ax = drawn[0].axes[0]  # RMS of the one split model
    heights = np.array([bar.get_height() for bar in ax.patches]).reshape(3, -1)
    np.testing.assert_array_equal(heights[0], rms["roughness_part"].to_numpy())
    np.testing.assert_array_equal(heights[1], rms["deviation_part"].to_numpy())
    np.testing.assert_array_equal(heights[2], rms["change"].to_numpy())
    assert len(drawn[0].axes) == 2  # RMS and peak-to-peak of complete_deviations alone
    plotting_validation.grade_split_figure(change.assign(roughness_part=np.nan), tmp_path / "none.png")
    assert "no split" in drawn[-1].axes[0].texts[0].get_text()
