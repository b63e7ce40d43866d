"""Potential-energy (PEM) tooth stiffness of spur gears, and the linear mesh stiffness.

Bending, shear and axial compliance of one tooth come from the general non-uniform
cantilever integrals of reference sheet Section 2.1, evaluated by fixed Gauss-Legendre
quadrature along the involute (vectorised over contact points). The Tian/Chaari closed
forms of Section 2.2 are a separate, independent implementation for checking. The
fillet-foundation compliance is Sainsot's formula (Section 2.4); the contact stiffness
here is only the smooth linear Hertz value (Section 2.5). The per-tooth compliances are
returned separately (:class:`PairCompliance`) so that a later stage can put a rough,
force-dependent contact stiffness in series (paper Eq. 12).

All quantities SI: m, N, Pa, rad; compliances in m/N, stiffnesses in N/m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from roughgear.errors import ConfigError
from roughgear.gear.geometry import GearGeometry, ToothGeometry, contact_positions, contact_radii

__all__ = [
    "PairCompliance",
    "SainsotCoefficients",
    "ToothCompliance",
    "foundation_compliance",
    "hertz_stiffness_linear",
    "load_angle",
    "mesh_stiffness_linear",
    "pair_compliance",
    "pair_stiffness_linear",
    "sainsot_coefficients",
    "tooth_compliance",
    "tooth_compliance_closed_form",
]

#: Timoshenko shear coefficient of a rectangular section used by the PEM (sheet 2.1).
SHEAR_COEFFICIENT = 1.2

# Sainsot, Velex & Duverger (2004) fit: X* = A/theta_f^2 + B h_f^2 + C h_f/theta_f
# + D/theta_f + E h_f + F, rows L*, M*, P*, Q* (sheet Section 2.4).
_SAINSOT_TABLE = np.array(
    [
        [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
        [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
        [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
        [-6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904],
    ]
)


@dataclass(frozen=True)
class ToothCompliance:
    """Bending, shear and axial compliance of one tooth slice [m/N].

    Attributes
    ----------
    bending, shear, axial : numpy.ndarray
        1/k_b, 1/k_s, 1/k_a [m/N], broadcast shape of contact radii and width.
    """

    bending: NDArray[np.float64]
    shear: NDArray[np.float64]
    axial: NDArray[np.float64]


@dataclass(frozen=True)
class PairCompliance:
    """Structural compliances of the two teeth of a pair at mesh positions [m/N].

    Attributes
    ----------
    bending_driving, shear_driving, axial_driving, foundation_driving : numpy.ndarray
        1/k_b, 1/k_s, 1/k_a, 1/k_f of the driving tooth [m/N].
    bending_driven, shear_driven, axial_driven, foundation_driven : numpy.ndarray
        The same for the driven tooth [m/N].
    load_angle_driving, load_angle_driven : numpy.ndarray
        PEM load angle alpha_1 on each tooth [rad].

    Notes
    -----
    The contact (Hertz or rough-surface) compliance is NOT included: paper Eq. (12)
    puts it in series with :meth:`total`.
    """

    bending_driving: NDArray[np.float64]
    shear_driving: NDArray[np.float64]
    axial_driving: NDArray[np.float64]
    foundation_driving: NDArray[np.float64]
    bending_driven: NDArray[np.float64]
    shear_driven: NDArray[np.float64]
    axial_driven: NDArray[np.float64]
    foundation_driven: NDArray[np.float64]
    load_angle_driving: NDArray[np.float64]
    load_angle_driven: NDArray[np.float64]

    def total(self) -> NDArray[np.float64]:
        """Sum of the eight structural compliances [m/N] (paper Eq. 12 without 1/k_h)."""
        return (
            self.bending_driving
            + self.shear_driving
            + self.axial_driving
            + self.foundation_driving
            + self.bending_driven
            + self.shear_driven
            + self.axial_driven
            + self.foundation_driven
        )


@dataclass(frozen=True)
class SainsotCoefficients:
    """Sainsot fillet-foundation coefficients L*, M*, P*, Q* of one gear [-]."""

    l_star: float
    m_star: float
    p_star: float
    q_star: float


def _check_material(youngs_modulus: float, poisson_ratio: float) -> None:
    if not (np.isfinite(youngs_modulus) and youngs_modulus > 0.0):
        raise ConfigError(f"youngs_modulus={youngs_modulus!r} Pa; allowed: a finite value > 0")
    if not (np.isfinite(poisson_ratio) and -1.0 < poisson_ratio < 0.5):
        raise ConfigError(f"poisson_ratio={poisson_ratio!r}; allowed: -1 < value < 0.5")


def _check_width(width: ArrayLike) -> NDArray[np.float64]:
    w = np.asarray(width, dtype=np.float64)
    if not np.all(np.isfinite(w) & (w > 0.0)):
        raise ConfigError(f"width={width!r} m; allowed: finite values > 0")
    return w


def _check_contact_radius(tooth: ToothGeometry, contact_radius: ArrayLike) -> NDArray[np.float64]:
    r_c = np.asarray(contact_radius, dtype=np.float64)
    lo = max(tooth.root_radius, tooth.base_radius)
    hi = tooth.tip_radius * (1.0 + 1e-9)
    bad = ~(np.isfinite(r_c) & (r_c >= lo * (1.0 - 1e-12)) & (r_c <= hi))
    if np.any(bad):
        worst = r_c[bad].flat[0]
        raise ConfigError(
            f"contact_radius={worst!r} m on the {tooth.teeth}-tooth gear; allowed: "
            f"[{lo:.6g}, {tooth.tip_radius:.6g}] m (root/base to tip radius)"
        )
    return np.maximum(r_c, lo)


def load_angle(tooth: ToothGeometry, contact_radius: ArrayLike) -> NDArray[np.float64]:
    """PEM load angle alpha_1 at a contact radius.

    Parameters
    ----------
    tooth : ToothGeometry
        The loaded gear.
    contact_radius : array_like
        Radius of the contact point r_c [m], r_c >= r_b.

    Returns
    -------
    numpy.ndarray
        alpha_1 = tan(arccos(r_b / r_c)) - alpha_2 [rad], the angle between the contact
        force and the normal to the tooth centreline.

    Notes
    -----
    Reference sheet Section 2.1 (tau = alpha_1 at the contact point).
    """
    r_c = np.asarray(contact_radius, dtype=np.float64)
    phi = np.arccos(np.clip(tooth.base_radius / r_c, -1.0, 1.0))
    return np.tan(phi) - tooth.half_tooth_angle_base


def _involute_point(
    tooth: ToothGeometry, tau: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Centreline coordinate u, half thickness h and du/dtau of the involute (sheet 2.1)."""
    r_b, alpha2 = tooth.base_radius, tooth.half_tooth_angle_base
    t = tau + alpha2
    u = r_b * (t * np.sin(tau) + np.cos(tau))
    h = r_b * (t * np.cos(tau) - np.sin(tau))
    du = r_b * t * np.cos(tau)
    return u, h, du


def _straight_section(tooth: ToothGeometry) -> tuple[float, float]:
    """Length and half thickness of the constant section between root and base circle."""
    r_b, alpha2 = tooth.base_radius, tooth.half_tooth_angle_base
    if tooth.root_radius >= r_b:
        return 0.0, r_b * math.sin(alpha2)
    # Tian 2004 / Chaari 2009: constant half thickness r_b sin(alpha_2) from r_f up to
    # the base-circle point of the involute; clipped at 0 if r_f is within the tiny band
    # (r_b cos alpha_2, r_b).
    return max(r_b * math.cos(alpha2) - tooth.root_radius, 0.0), r_b * math.sin(alpha2)


def _root_tau(tooth: ToothGeometry) -> float:
    if tooth.root_radius > tooth.base_radius:
        return math.tan(math.acos(tooth.base_radius / tooth.root_radius)) - (
            tooth.half_tooth_angle_base
        )
    return -tooth.half_tooth_angle_base


def tooth_compliance(
    tooth: ToothGeometry,
    contact_radius: ArrayLike,
    width: ArrayLike,
    youngs_modulus: float,
    poisson_ratio: float,
    *,
    n_quadrature: int = 48,
) -> ToothCompliance:
    """Bending, shear and axial compliance of one tooth by the general PEM beam integrals.

    Parameters
    ----------
    tooth : ToothGeometry
        The loaded gear.
    contact_radius : array_like
        Radius of the contact point r_c [m], between max(r_f, r_b) and r_a. Any shape.
    width : array_like
        Width of the tooth slice L [m], broadcastable against ``contact_radius``.
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-]; G = E / (2 (1 + nu)).
    n_quadrature : int, optional
        Gauss-Legendre nodes along the involute (default 48; the integrands are smooth,
        so this is converged to rounding).

    Returns
    -------
    ToothCompliance
        1/k_b, 1/k_s, 1/k_a [m/N], broadcast shape of ``contact_radius`` and ``width``.

    Raises
    ------
    ConfigError
        If a contact radius, the width or a material constant is out of range.

    Notes
    -----
    Reference sheet Section 2.1: the tooth is a cantilever along its centreline u,
    clamped at the root circle, with A = 2 h L, I = 2 h^3 L / 3 and

    - 1/k_b = int [(u_c - u) cos(alpha_1) - h_c sin(alpha_1)]^2 / (E I) du
    - 1/k_s = int 1.2 cos^2(alpha_1) / (G A) du
    - 1/k_a = int sin^2(alpha_1) / (E A) du

    integrated along the involute in tau = tan(phi) - alpha_2 from the root (tau_f if
    r_f > r_b, else the base circle, tau = -alpha_2) to the contact point tau = alpha_1.
    If r_f < r_b, the constant-thickness section of Tian/Chaari (half thickness
    r_b sin(alpha_2), from u = r_f to u = r_b cos(alpha_2)) is added in closed form.
    The fillet between root and form circle is not modelled separately (sheet 2.1).

    References
    ----------
    .. [1] Tian X. (2004) MSc thesis, University of Alberta.
    .. [2] Wan Z. et al. (2014) Eng. Fail. Anal. 42:157-177.
    """
    _check_material(youngs_modulus, poisson_ratio)
    if isinstance(n_quadrature, bool) or not isinstance(n_quadrature, int) or n_quadrature < 4:
        raise ConfigError(f"n_quadrature={n_quadrature!r}; allowed: an integer >= 4")
    w = _check_width(width)
    r_c = _check_contact_radius(tooth, contact_radius)
    shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio))

    alpha1 = load_angle(tooth, r_c)
    cos1, sin1 = np.cos(alpha1), np.sin(alpha1)
    u_c, h_c, _ = _involute_point(tooth, alpha1)

    nodes, weights = np.polynomial.legendre.leggauss(n_quadrature)
    tau_root = _root_tau(tooth)
    half = 0.5 * (alpha1 - tau_root)
    tau = (tau_root + half)[..., None] + half[..., None] * nodes
    u, h, du = _involute_point(tooth, tau)
    arm = (u_c[..., None] - u) * cos1[..., None] - h_c[..., None] * sin1[..., None]
    # Integrals per unit E and unit width: I/L = 2 h^3 / 3, A/L = 2 h.
    bend = half * np.sum(weights * arm**2 * du / (2.0 * h**3 / 3.0), axis=-1)
    per_area = half * np.sum(weights * du / (2.0 * h), axis=-1)

    length0, h0 = _straight_section(tooth)
    if length0 > 0.0:
        u0 = tooth.base_radius * math.cos(tooth.half_tooth_angle_base)
        arm_root = (u_c - tooth.root_radius) * cos1 - h_c * sin1
        arm_top = (u_c - u0) * cos1 - h_c * sin1
        bend = bend + (arm_root**3 - arm_top**3) / (3.0 * cos1) / (2.0 * h0**3 / 3.0)
        per_area = per_area + length0 / (2.0 * h0)

    bending = bend / (youngs_modulus * w)
    shear = SHEAR_COEFFICIENT * cos1**2 * per_area / (shear_modulus * w)
    axial = sin1**2 * per_area / (youngs_modulus * w)
    return ToothCompliance(bending=bending, shear=shear, axial=axial)


def _tian_depth(a: float, alpha2: float) -> float:
    return math.sin(a) + (alpha2 - a) * math.cos(a)


def _tian_bending(a: float, alpha2: float, c1: float, s1: float) -> float:
    """Sheet 2.2 bending integrand times 2 E L."""
    num = 1.0 + c1 * ((alpha2 - a) * math.sin(a) - math.cos(a))
    return 3.0 * num**2 * (alpha2 - a) * math.cos(a) / _tian_depth(a, alpha2) ** 3


def _tian_shear(a: float, alpha2: float, c1: float, s1: float) -> float:
    """Sheet 2.2 shear integrand divided by 1.2 (1 + nu) / (E L)."""
    return (alpha2 - a) * math.cos(a) * c1**2 / _tian_depth(a, alpha2)


def _tian_axial(a: float, alpha2: float, c1: float, s1: float) -> float:
    """Sheet 2.2 axial integrand times 2 E L."""
    return (alpha2 - a) * math.cos(a) * s1**2 / _tian_depth(a, alpha2)


def tooth_compliance_closed_form(
    tooth: ToothGeometry,
    contact_radius: ArrayLike,
    width: float,
    youngs_modulus: float,
    poisson_ratio: float,
) -> ToothCompliance:
    """Tian/Chaari closed-form integrals of the tooth compliance (independent check).

    Parameters
    ----------
    tooth : ToothGeometry
        The loaded gear.
    contact_radius : array_like
        Radius of the contact point [m], between max(r_f, r_b) and r_a.
    width : float
        Slice width L [m].
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-].

    Returns
    -------
    ToothCompliance
        1/k_b, 1/k_s, 1/k_a [m/N], shape of ``contact_radius``.

    Raises
    ------
    ConfigError
        If a contact radius, the width or a material constant is out of range.

    Notes
    -----
    Reference sheet Section 2.2, in the mirrored variable alpha = -tau (contact at
    alpha = -alpha_1, base circle at alpha_2, root circle at
    alpha_3 = alpha_2 - tan(arccos(r_b / r_f)) if r_f > r_b):

    - 1/k_b = int 3 {1 + cos(alpha_1)[(alpha_2 - alpha) sin(alpha) - cos(alpha)]}^2
      (alpha_2 - alpha) cos(alpha) / (2 E L [sin(alpha) + (alpha_2 - alpha) cos(alpha)]^3)
    - 1/k_s = int 1.2 (1 + nu)(alpha_2 - alpha) cos(alpha) cos^2(alpha_1)
      / (E L [sin(alpha) + (alpha_2 - alpha) cos(alpha)])
    - 1/k_a = int (alpha_2 - alpha) cos(alpha) sin^2(alpha_1)
      / (2 E L [sin(alpha) + (alpha_2 - alpha) cos(alpha)])

    evaluated one contact point at a time with adaptive ``scipy.integrate.quad``. For
    r_f < r_b Chaari's straight-section terms are added, written with the identity
    u_c cos(alpha_1) - h_c sin(alpha_1) = r_b:
    1/k_b += [(1 - (r_f/r_b) cos a_1)^3 - (1 - cos a_2 cos a_1)^3] / (2 E L cos a_1 sin^3 a_2),
    1/k_s += 1.2 (1 + nu) cos^2 a_1 l_0 / (E L r_b sin a_2),
    1/k_a += sin^2 a_1 l_0 / (2 E L r_b sin a_2), with l_0 = r_b cos a_2 - r_f.

    References
    ----------
    .. [1] Tian X. (2004) MSc thesis, University of Alberta.
    .. [2] Chaari F., Fakhfakh T., Haddar M. (2009) Eur. J. Mech. A/Solids 28:461-468.
    """
    _check_material(youngs_modulus, poisson_ratio)
    w = float(_check_width(width))
    r_c = _check_contact_radius(tooth, contact_radius)
    alpha2 = tooth.half_tooth_angle_base
    r_b, r_f = tooth.base_radius, tooth.root_radius
    upper = alpha2 - math.tan(math.acos(r_b / r_f)) if r_f > r_b else alpha2
    e, nu = youngs_modulus, poisson_ratio

    from scipy.integrate import quad  # here, not at the top: geometry-only jobs skip its 0.3 s import

    alpha1_all = load_angle(tooth, r_c)
    out = np.empty((3,) + r_c.shape)
    for index, a1 in np.ndenumerate(alpha1_all):
        c1, s1 = math.cos(a1), math.sin(a1)
        values = [
            quad(f, -a1, upper, args=(alpha2, c1, s1), epsabs=0.0, epsrel=1e-13, limit=200)[0]
            for f in (_tian_bending, _tian_shear, _tian_axial)
        ]
        values[0] /= 2.0 * e * w
        values[1] *= 1.2 * (1.0 + nu) / (e * w)
        values[2] /= 2.0 * e * w
        if r_f < r_b and r_b * math.cos(alpha2) > r_f:
            l0 = r_b * math.cos(alpha2) - r_f
            sa2 = math.sin(alpha2)
            values[0] += ((1.0 - r_f / r_b * c1) ** 3 - (1.0 - math.cos(alpha2) * c1) ** 3) / (
                2.0 * e * w * c1 * sa2**3
            )
            values[1] += 1.2 * (1.0 + nu) * c1**2 * l0 / (e * w * r_b * sa2)
            values[2] += s1**2 * l0 / (2.0 * e * w * r_b * sa2)
        out[(slice(None),) + index] = values
    return ToothCompliance(bending=out[0], shear=out[1], axial=out[2])


def sainsot_coefficients(tooth: ToothGeometry, bore_radius: float) -> SainsotCoefficients:
    """Sainsot fillet-foundation coefficients L*, M*, P*, Q* of one gear.

    Parameters
    ----------
    tooth : ToothGeometry
        The gear (uses r_f and theta_f).
    bore_radius : float
        Bore (or rim inner) radius r_int [m], 0 < r_int < r_f.

    Returns
    -------
    SainsotCoefficients
        X* = A/theta_f^2 + B h_f^2 + C h_f/theta_f + D/theta_f + E h_f + F with
        h_f = r_f / r_int.

    Raises
    ------
    ConfigError
        If ``bore_radius`` is not in (0, r_f).

    Notes
    -----
    Reference sheet Section 2.4 (coefficient table). The polynomial fit's range of
    validity is not enforced (the sheet's range is UNCONFIRMED).

    References
    ----------
    .. [1] Sainsot P., Velex P., Duverger O. (2004) J. Mech. Des. 126(4):748-752.
    """
    if not (np.isfinite(bore_radius) and 0.0 < bore_radius < tooth.root_radius):
        raise ConfigError(
            f"bore_radius={bore_radius!r} m for the {tooth.teeth}-tooth gear; allowed: "
            f"0 < value < root radius {tooth.root_radius:.6g} m"
        )
    theta_f = tooth.root_half_angle
    h_f = tooth.root_radius / bore_radius
    basis = np.array([1.0 / theta_f**2, h_f**2, h_f / theta_f, 1.0 / theta_f, h_f, 1.0])
    l_star, m_star, p_star, q_star = (_SAINSOT_TABLE @ basis).tolist()
    return SainsotCoefficients(l_star=l_star, m_star=m_star, p_star=p_star, q_star=q_star)


def foundation_compliance(
    tooth: ToothGeometry,
    contact_radius: ArrayLike,
    width: ArrayLike,
    youngs_modulus: float,
    bore_radius: float,
) -> NDArray[np.float64]:
    """Fillet-foundation compliance 1/k_f of one tooth (Sainsot et al. 2004).

    Parameters
    ----------
    tooth : ToothGeometry
        The loaded gear.
    contact_radius : array_like
        Radius of the contact point [m], between max(r_f, r_b) and r_a.
    width : array_like
        Slice width L [m], broadcastable against ``contact_radius``.
    youngs_modulus : float
        E [Pa].
    bore_radius : float
        Bore radius r_int [m].

    Returns
    -------
    numpy.ndarray
        1/k_f [m/N].

    Raises
    ------
    ConfigError
        If a contact radius, the width, E or the bore radius is out of range.

    Notes
    -----
    Reference sheet Section 2.4:
    1/k_f = cos^2(alpha_1) / (E L) {L* (u_f/S_f)^2 + M* (u_f/S_f) + P* [1 + Q* tan^2(alpha_1)]}
    with u_f = u_c - h_c tan(alpha_1) - r_f (the full form, including the h_c term) and
    the arc width S_f = 2 r_f theta_f. E is used as is (no plane-strain E/(1 - nu^2)).

    References
    ----------
    .. [1] Sainsot P., Velex P., Duverger O. (2004) J. Mech. Des. 126(4):748-752.
    """
    _check_material(youngs_modulus, 0.0)
    w = _check_width(width)
    r_c = _check_contact_radius(tooth, contact_radius)
    coeff = sainsot_coefficients(tooth, bore_radius)
    alpha1 = load_angle(tooth, r_c)
    u_c, h_c, _ = _involute_point(tooth, alpha1)
    u_f = u_c - h_c * np.tan(alpha1) - tooth.root_radius
    ratio = u_f / (2.0 * tooth.root_radius * tooth.root_half_angle)
    bracket = (
        coeff.l_star * ratio**2
        + coeff.m_star * ratio
        + coeff.p_star * (1.0 + coeff.q_star * np.tan(alpha1) ** 2)
    )
    return np.cos(alpha1) ** 2 / (youngs_modulus * w) * bracket


def hertz_stiffness_linear(
    width: ArrayLike, youngs_modulus: float, poisson_ratio: float
) -> NDArray[np.float64]:
    """Load-independent Hertzian contact stiffness of a smooth line contact.

    Parameters
    ----------
    width : array_like
        Contact (slice) width L [m].
    youngs_modulus : float
        E [Pa], same material on both gears.
    poisson_ratio : float
        nu [-].

    Returns
    -------
    numpy.ndarray
        k_h = pi E L / (4 (1 - nu^2)) [N/m].

    Raises
    ------
    ConfigError
        If the width or a material constant is out of range.

    Notes
    -----
    Reference sheet Section 2.5 (Yang & Sun 1985); 6.3436e9 N/m for Table 1.
    """
    _check_material(youngs_modulus, poisson_ratio)
    w = _check_width(width)
    return math.pi * youngs_modulus * w / (4.0 * (1.0 - poisson_ratio**2))


def pair_compliance(
    geometry: GearGeometry,
    positions: ArrayLike,
    slice_width: ArrayLike,
    *,
    youngs_modulus: float,
    poisson_ratio: float,
    bore_radius_driving: float,
    bore_radius_driven: float,
    include_foundation: bool = True,
    n_quadrature: int = 48,
) -> PairCompliance:
    """Structural compliances of both teeth of a pair at positions on the line of action.

    Parameters
    ----------
    geometry : GearGeometry
        Pair geometry.
    positions : array_like
        Contact positions s from N_p [m], within [s_A, s_E]. Any shape.
    slice_width : array_like
        Slice width Delta L [m], broadcastable against ``positions`` (e.g. shape
        ``(n_slices,)`` against ``positions[..., None]``).
    youngs_modulus : float
        E [Pa], both gears.
    poisson_ratio : float
        nu [-], both gears.
    bore_radius_driving, bore_radius_driven : float
        Bore radii for Sainsot's foundation [m] (ignored if ``include_foundation`` is False).
    include_foundation : bool, optional
        Include 1/k_f (default True); False gives zero foundation compliance.
    n_quadrature : int, optional
        Gauss-Legendre nodes of :func:`tooth_compliance`.

    Returns
    -------
    PairCompliance
        Bending, shear, axial and foundation compliance of each tooth [m/N].

    Raises
    ------
    ConfigError
        If a position lies outside the active profile of either gear, or a width,
        material constant or bore radius is out of range.

    Notes
    -----
    The driving contact radius is sqrt(r_bp^2 + s^2), the driven one
    sqrt(r_bg^2 + (N_pN_g - s)^2) (sheet Section 1.3); each tooth has its own load
    angle (sheet Section 2.1). Terms of paper Eq. (12) other than 1/k_h.
    """
    r_cp, r_cg = contact_radii(geometry, positions)
    out: dict[str, NDArray[np.float64]] = {}
    for gear, tooth, r_c, bore in (
        ("driving", geometry.driving, r_cp, bore_radius_driving),
        ("driven", geometry.driven, r_cg, bore_radius_driven),
    ):
        comp = tooth_compliance(
            tooth, r_c, slice_width, youngs_modulus, poisson_ratio, n_quadrature=n_quadrature
        )
        if include_foundation:
            found = foundation_compliance(tooth, r_c, slice_width, youngs_modulus, bore)
        else:
            found = np.zeros_like(comp.bending)
        out[f"bending_{gear}"] = comp.bending
        out[f"shear_{gear}"] = comp.shear
        out[f"axial_{gear}"] = comp.axial
        out[f"foundation_{gear}"] = found
        out[f"load_angle_{gear}"] = load_angle(tooth, r_c)
    return PairCompliance(**out)


def pair_stiffness_linear(
    geometry: GearGeometry,
    positions: ArrayLike,
    *,
    youngs_modulus: float,
    poisson_ratio: float,
    bore_radius_driving: float,
    bore_radius_driven: float,
    width: ArrayLike | None = None,
    include_foundation: bool = True,
) -> NDArray[np.float64]:
    """Linear stiffness of one tooth pair (structural terms in series with linear Hertz).

    Parameters
    ----------
    geometry : GearGeometry
        Pair geometry.
    positions : array_like
        Contact positions s from N_p [m], within [s_A, s_E].
    youngs_modulus, poisson_ratio : float
        E [Pa] and nu [-] of both gears.
    bore_radius_driving, bore_radius_driven : float
        Bore radii [m] for the foundation term.
    width : array_like or None, optional
        Width carried [m]; default the face width of the pair.
    include_foundation : bool, optional
        Include Sainsot's foundation compliance (default True).

    Returns
    -------
    numpy.ndarray
        k_pair = 1 / (1/k_h + sum over both teeth of 1/k_b + 1/k_s + 1/k_a + 1/k_f) [N/m].

    Raises
    ------
    ConfigError
        As :func:`pair_compliance`.

    Notes
    -----
    Paper Eq. (12) for one pair and one slice with k_h = pi E L / (4 (1 - nu^2))
    (sheet Sections 2.5, 2.6).
    """
    w = geometry.pair.face_width if width is None else width
    comp = pair_compliance(
        geometry,
        positions,
        w,
        youngs_modulus=youngs_modulus,
        poisson_ratio=poisson_ratio,
        bore_radius_driving=bore_radius_driving,
        bore_radius_driven=bore_radius_driven,
        include_foundation=include_foundation,
    )
    return 1.0 / (comp.total() + 1.0 / hertz_stiffness_linear(w, youngs_modulus, poisson_ratio))


def mesh_stiffness_linear(
    geometry: GearGeometry,
    roll_angle: ArrayLike,
    n_slices: int,
    *,
    youngs_modulus: float,
    poisson_ratio: float,
    bore_radius_driving: float,
    bore_radius_driven: float,
    include_foundation: bool = True,
) -> NDArray[np.float64]:
    """Time-varying linear mesh stiffness: pairs in contact and slices in parallel.

    Parameters
    ----------
    geometry : GearGeometry
        Pair geometry.
    roll_angle : array_like
        Driving-gear rotation from the entry of a pair at A [rad]. Any shape.
    n_slices : int
        Number eta_0 of equal slices across the face width (>= 1).
    youngs_modulus, poisson_ratio : float
        E [Pa] and nu [-] of both gears.
    bore_radius_driving, bore_radius_driven : float
        Bore radii [m] for the foundation term.
    include_foundation : bool, optional
        Include Sainsot's foundation compliance (default True).

    Returns
    -------
    numpy.ndarray
        k = sum_q sum_eta k_q^eta [N/m], shape of ``roll_angle``.

    Raises
    ------
    ConfigError
        If ``n_slices`` is not a positive integer, or as :func:`pair_compliance`.

    Notes
    -----
    Paper Eq. (12) with the linear Hertz k_h of each slice of width L / eta_0 (sheet
    Section 2.6); the pairs in contact come from :func:`contact_positions` (sheet
    Section 1.4). Load sharing is implicit: all pairs share one approach (sheet 2.7),
    so stiffnesses add. Slices are independent parallel springs (no coupling).
    """
    if isinstance(n_slices, bool) or not isinstance(n_slices, (int, np.integer)) or n_slices < 1:
        raise ConfigError(f"n_slices={n_slices!r}; allowed: an integer >= 1")
    positions, in_contact = contact_positions(geometry, roll_angle)
    # Candidates out of contact are evaluated at a valid position and then masked out.
    clipped = np.clip(positions, geometry.s_A, geometry.s_E)
    widths = np.full(int(n_slices), geometry.pair.face_width / int(n_slices))
    comp = pair_compliance(
        geometry,
        clipped[..., None],
        widths,
        youngs_modulus=youngs_modulus,
        poisson_ratio=poisson_ratio,
        bore_radius_driving=bore_radius_driving,
        bore_radius_driven=bore_radius_driven,
        include_foundation=include_foundation,
    )
    k_slice = 1.0 / (
        comp.total() + 1.0 / hertz_stiffness_linear(widths, youngs_modulus, poisson_ratio)
    )
    k_pair = np.sum(k_slice, axis=-1)
    return np.sum(np.where(in_contact, k_pair, 0.0), axis=-1)
