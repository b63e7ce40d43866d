"""ISO 1328-1 flank tolerances and the seeded per-tooth deviations drawn inside them."""

import numpy as np
import pytest

from roughgear.errors import ConfigError
from roughgear.gear.iso1328 import draw_deviations, flank_tolerances

# Table 1 pinion: d = z m = 35 x 4 mm, b = 35 mm; reference sheet (grade deviations) Section 2
PINION = dict(reference_diameter=0.140, normal_module=0.004, face_width=0.035)
SHEET_UM = {  # grade: f_pT, F_pT, F_alphaT, f_falphaT, f_HalphaT
    5: (6.74, 21.59, 9.70, 7.51, 6.16),
    6: (9.53, 30.53, 13.72, 10.62, 8.71),
    7: (13.48, 43.18, 19.41, 15.02, 12.31),
}


@pytest.mark.parametrize("grade", sorted(SHEET_UM))
def test_tolerances_of_the_table1_pinion_are_the_sheets(grade):
    t = flank_tolerances(**PINION, grade=grade)
    got = np.array([t.single_pitch, t.total_cumulative_pitch, t.total_profile, t.profile_form,
                    t.profile_slope]) * 1e6
    np.testing.assert_allclose(got, SHEET_UM[grade], atol=0.005 + 1e-12)


def test_each_class_is_sqrt2_times_the_one_before_and_the_1995_pitch_formula():
    five, six = flank_tolerances(**PINION, grade=5), flank_tolerances(**PINION, grade=6)
    assert six.total_helix / five.total_helix == pytest.approx(np.sqrt(2.0), rel=1e-12)
    # 1995: f_pt = 0.3 (m + 0.4 sqrt(d)) + 4 um at class 5 (sheet: 6.62 um for this gear)
    old = flank_tolerances(**PINION, grade=5, edition="1995")
    assert old.single_pitch * 1e6 == pytest.approx(0.3 * (4 + 0.4 * np.sqrt(140)) + 4, rel=1e-12)
    assert round(old.single_pitch * 1e6, 2) == 6.62
    assert old.total_profile == five.total_profile


@pytest.mark.parametrize("kwargs, field", [
    (dict(PINION, grade=0), "grade"), (dict(PINION, grade=5.0), "grade"),
    (dict(PINION, reference_diameter=-0.1, grade=5), "reference_diameter"),
    (dict(PINION, grade=5, edition="2020"), "edition"),
])
def test_bad_tolerance_arguments_name_the_field(kwargs, field):
    with pytest.raises(ConfigError, match=field):
        flank_tolerances(**kwargs)


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("fraction", [0.3, 1.0])
def test_pitch_deviations_close_over_a_revolution_and_use_the_binding_tolerance(seed, fraction):
    t = flank_tolerances(**PINION, grade=6)
    d = draw_deviations(np.random.default_rng(seed), 35, t, fraction=fraction)
    assert d.single_pitch.sum() == pytest.approx(0.0, abs=1e-18)
    assert d.cumulative_pitch[-1] == 0.0
    np.testing.assert_allclose(np.cumsum(d.single_pitch) - d.single_pitch[0],
                               d.cumulative_pitch - d.cumulative_pitch[0], atol=1e-18)
    single_use = np.abs(d.single_pitch).max() / (fraction * t.single_pitch)
    cumulative_use = np.ptp(d.cumulative_pitch) / (fraction * t.total_cumulative_pitch)
    assert max(single_use, cumulative_use) == pytest.approx(1.0, rel=1e-12)
    assert single_use <= 1 + 1e-12 and cumulative_use <= 1 + 1e-12
    assert np.all(np.abs(d.profile_slope) <= fraction * t.profile_slope)
    assert np.all((d.profile_form >= 0) & (d.profile_form <= fraction * t.profile_form))


def test_deviations_are_seeded_and_vanish_at_fraction_zero():
    t = flank_tolerances(**PINION, grade=7)
    a = draw_deviations(np.random.default_rng(3), 34, t, fraction=0.5)
    b = draw_deviations(np.random.default_rng(3), 34, t, fraction=0.5)
    np.testing.assert_array_equal(a.cumulative_pitch, b.cumulative_pitch)
    np.testing.assert_array_equal(a.profile_form, b.profile_form)
    zero = draw_deviations(np.random.default_rng(3), 34, t, fraction=0.0)
    assert not np.any(zero.single_pitch) and not np.any(zero.profile_slope)
    assert not np.any(zero.profile_deviation(np.arange(34), np.full(34, 0.3)))


def test_pure_eccentricity_is_a_once_per_revolution_cosine():
    t = flank_tolerances(**PINION, grade=6)
    d = draw_deviations(np.random.default_rng(8), 35, t, fraction=0.5, eccentricity_share=1.0)
    spectrum = np.abs(np.fft.rfft(d.cumulative_pitch - d.cumulative_pitch.mean()))
    assert np.argmax(spectrum) == 1 and spectrum[2:].max() < 1e-9 * spectrum[1]


def test_profile_deviation_runs_its_slope_over_the_evaluation_range():
    t = flank_tolerances(**PINION, grade=6)
    d = draw_deviations(np.random.default_rng(2), 35, t, fraction=1.0)
    tooth = np.array([4, 4])
    ends = d.profile_deviation(tooth, np.array([0.0, 1.0]))
    form = 0.5 * d.profile_form[4] * np.sin(d.form_phase[4])  # the same at both ends (whole waves)
    np.testing.assert_allclose(ends - form, [-0.5 * d.profile_slope[4], 0.5 * d.profile_slope[4]],
                               atol=1e-18)
