r"""Pair laws of tooth pairs whose face slices start from their own gaps: per-tooth helix deviations.

With a lead across the face (:mod:`roughgear.mesh_face`) slice k of a pair is compressed by
delta - e_k, and the pair force is the mean of the slices' laws, one uniform-face law F(s, d)
shifted by each gap (the thin-slice model; docs/model.md, 'Face width'):

.. math::

    F_c(s, \delta) = \frac{1}{N} \sum_{k=1}^{N} F\bigl(s, \delta - e_{c,k}\bigr).

With helix deviations per tooth the gaps differ from one tooth pair c of the hunting period
to the next: e_{c,k} = e_lead,k + f_beta,p(i_c, z_k) + f_beta,g(j_c, z_k), the common lead
(misalignment, crowning) plus both teeth's helix deviations (slope and form, positive where
material is missing, so they add as the profile deviations do). A table per tooth pair would
hold lcm(z_p, z_g) tables; but the slices are independent springs, so a pair's law depends
only on the *set* of its gaps, not on where across the face each one lies: on its smallest
gap m_c (a separation of the whole pair, which joins its row of the no-load separation, as
a pitch deviation does) and on the sorted rest q_c = sort(e_c - m_c) (the shape of its law).
The tooth pairs are grouped into a few classes by that shape (the farthest-point rule for
the k-centre problem, Gonzalez 1985, in the largest-gap-error distance: deterministic, and
within twice the least largest error any k classes could give), each class has the law of
its centre's shape Q, and each pair reads its class's law shifted by m_c plus the mean of
its residual q_c - Q (so each pair keeps its mean gap: with every slice touching, a linear
slice law gives its force exactly). The largest |residual - its mean| over all pairs and
slices, :attr:`FaceLaws.gap_error`, bounds the error in any slice's gap; with as many
classes as the pairs' distinct shapes it is 0 and the laws are exact.

The laws are stacked along the position axis of one table (class k at rows k n_s .. (k + 1)
n_s - 1), so the dynamics and the statics read a pair's law by adding its class's row offset
to its position cell (:attr:`FaceLaws.row_offset`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roughgear import checks
from roughgear.errors import ConfigError
from roughgear.gear.geometry import GearGeometry, hunting_period, tooth_identity
from roughgear.gear.iso1328 import HelixDeviations

__all__ = ["FaceLaws", "face_laws", "helix_from_dataset", "helix_gaps", "helix_laws", "tables_helix_laws"]


@dataclass(frozen=True)
class FaceLaws:
    """The pair laws of the classes of tooth pairs of a hunting period (module docstring).

    Attributes
    ----------
    force : ndarray, shape (K, n_s, n_d)
        F_k(s, d) of each class on the uniform law's position and deflection grids [N].
    row_class : ndarray of int64, shape (H,)
        The class of the pair that enters at A in mesh period c.
    shift : ndarray, shape (H,)
        The part of each pair's gaps common to its slices, m: its smallest gap plus the mean
        of its residual against its class (added to its no-load separation).
    gap_error : float
        Largest |e_{c,k} - (shift_c + Q_k)| over the pairs and slices (gaps matched in sorted
        order), m: 0 when every class holds pairs of one shape.
    gap_rms : float
        The root mean square of the same over every pair and slice, m.
    shape : ndarray, shape (K, N)
        Q_k, the sorted gaps of each class's law, from 0 [m].
    """

    force: NDArray[np.float64]
    row_class: NDArray[np.int64]
    shift: NDArray[np.float64]
    gap_error: float
    gap_rms: float
    shape: NDArray[np.float64]

    @property
    def classes(self) -> int:
        return int(self.force.shape[0])

    @property
    def stacked_force(self) -> NDArray[np.float64]:
        """The classes' laws one after another along the position axis, (K n_s, n_d)."""
        return self.force.reshape(-1, self.force.shape[-1])

    def stacked_tangent(self, deflection: NDArray[np.float64]) -> NDArray[np.float64]:
        """dF_k/d delta of every class, stacked as :attr:`stacked_force`, as the pair force
        table takes it: :func:`roughgear.dynamics.tables.nodal_tangent` (numpy.gradient), by
        its compiled twin :func:`roughgear._face_compiled.gradient_rows` (the same bits, a
        tenth of the time on K n_s rows)."""
        from roughgear._face_compiled import gradient_coefficients, gradient_rows
        from roughgear.dynamics.tables import nodal_tangent

        d = np.asarray(deflection, dtype=np.float64)
        rows = self.stacked_force
        if d.size < 3:  # numpy.gradient's first-order ends
            return nodal_tangent(rows, d)
        a, b, c, step = gradient_coefficients(d)
        tangent = np.empty_like(rows)
        gradient_rows(np.ascontiguousarray(rows), a, b, c, step, tangent)
        return tangent

    @property
    def row_offset(self) -> NDArray[np.int64]:
        """Position-row offset of each mesh period's pair in :attr:`stacked_force`, (H,)."""
        return self.row_class * np.int64(self.force.shape[1])


def helix_gaps(geometry: GearGeometry, driving: HelixDeviations, driven: HelixDeviations,
               face_position: NDArray[np.float64], lead: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """Gap of every face slice of every tooth pair of a hunting period, m, shape (H, N).

    e_{c,k} = lead_k + f_beta,p(i_c, zeta_k) + f_beta,g(j_c, zeta_k), with zeta = z / b + 1/2
    the relative face position of slice k (``face_position`` z_k from the face middle, m),
    i_c and j_c the teeth of the pair that enters at A in mesh period c
    (:func:`roughgear.gear.geometry.tooth_identity`), and ``lead`` the common lead of the
    mesh tables (their ``lead_separation``; None: 0). Both flanks' face coordinates run the
    same way (a spur pair's mating flanks share the face).
    """
    z_p, z_g = geometry.driving.teeth, geometry.driven.teeth
    for name, helix, teeth in (("driving", driving, z_p), ("driven", driven, z_g)):
        if helix.slope.shape != (teeth,):
            raise ConfigError(f"{name} helix deviations hold {helix.slope.shape[0]} teeth; allowed: the gear's {teeth}")
    zeta = np.asarray(face_position, dtype=np.float64) / geometry.pair.face_width + 0.5
    if zeta.ndim != 1 or zeta.size == 0 or np.any(zeta < 0.0) or np.any(zeta > 1.0):
        raise ConfigError("face_position must be slice centres within the face width, from its middle [m]")
    tooth_p, tooth_g = tooth_identity(np.arange(hunting_period(z_p, z_g)), 0, z_p, z_g)
    gaps = driving.deviation(tooth_p[:, None], zeta[None, :]) + driven.deviation(tooth_g[:, None], zeta[None, :])
    if lead is not None:
        gaps = gaps + np.asarray(lead, dtype=np.float64)[None, :]
    return gaps


def _shifted_means(deflection: NDArray[np.float64], force: NDArray[np.float64],
                   shapes: NDArray[np.float64]) -> NDArray[np.float64]:
    """(1/N) sum_i F(s, d - Q_ki) on the deflection grid for every row Q_k of ``shapes``
    (K, N) at once, (K, n_s, n_d): linear in d between the nodes, 0 at and below 0.

    Formed by the compiled walk of :func:`roughgear._face_compiled.shifted_means` (each
    slice's node cell found by walking down the grid, the slices' weights on a node summed
    before the node's row is added once): 64 classes of the default grids in 0.035 s, where
    the dense matrix product with the interpolation weights took 0.16 s. A class whose gaps
    are all 0 (a uniform face) takes the table itself, bit for bit.
    """
    from roughgear._face_compiled import shifted_means

    q = np.array(shapes, dtype=np.float64)  # copies: writable arrays, one compiled signature
    if q.ndim != 2 or np.any(q < 0.0) or np.any(np.diff(q, axis=1) < 0.0):
        raise ValueError("shapes must be (classes, slices) gaps sorted ascending from 0 [m]")
    f = np.asarray(force, dtype=np.float64)
    laws = np.empty((q.shape[0],) + f.shape)
    shifted_means(np.array(deflection, dtype=np.float64), np.ascontiguousarray(f.T), q,
                  np.zeros(deflection.size), np.empty(2 * q.shape[1], dtype=np.int64), np.empty(f.shape[0]), laws)
    laws[~q.any(axis=1)] = f  # a uniform face (every gap 0) is the law itself, bit for bit
    return laws


def _spread(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Largest |a - b - mean(a - b)| along the last axis: the largest gap error of reading
    the sorted gaps a by the law of b shifted by their mean difference (which keeps the
    pair's mean gap, so the force of a pair whose slices all touch, on a linear slice law,
    is exact)."""
    diff = a - b
    return np.abs(diff - diff.mean(axis=-1, keepdims=True)).max(axis=-1)


def _farthest_point_classes(shape: NDArray[np.float64], k: int) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """k classes of the sorted gap vectors ``shape`` by the farthest-point rule (Gonzalez
    1985, the k-centre problem in the distance :func:`_spread`): start from the pair of the
    widest spread, add the pair farthest from every chosen centre, k times; each pair joins
    its nearest centre. Deterministic, and its largest error is at most twice the least any
    k centres could give."""
    first = int(np.argmax(shape[:, -1]))  # the widest spread of gaps
    centres = [first]
    nearest = _spread(shape, shape[first])
    label = np.zeros(shape.shape[0], dtype=np.intp)
    for c in range(1, k):
        far = int(np.argmax(nearest))
        if nearest[far] == 0.0:
            break
        centres.append(far)
        distance = _spread(shape, shape[far])
        closer = distance < nearest
        label[closer], nearest = c, np.minimum(nearest, distance)
    return shape[centres], label


def face_laws(deflection: NDArray[np.float64], force: NDArray[np.float64], gaps: NDArray[np.float64],
              classes: int) -> FaceLaws:
    """The classes' laws of the pairs with face gaps ``gaps`` (module docstring).

    Parameters
    ----------
    deflection : ndarray, shape (n_d,)
        Increasing deflection grid of the uniform law, from 0 [m].
    force : ndarray, shape (n_s, n_d)
        The uniform-face pair law F(s, d) [N] (the mesh tables' ``uniform_pair_force``).
    gaps : ndarray, shape (H, N)
        e_{c,k} of every tooth pair and slice [m] (:func:`helix_gaps`).
    classes : int
        Most classes K (>= 1); with as many as the pairs' distinct shapes every pair reads
        its own law (exact).

    Returns
    -------
    FaceLaws
    """
    d = checks.increasing_grid("deflection", deflection)
    f = np.asarray(force, dtype=np.float64)
    e = np.asarray(gaps, dtype=np.float64)
    if e.ndim != 2 or e.shape[1] == 0 or not np.all(np.isfinite(e)):
        raise ConfigError("gaps must be a finite (pairs, slices) array [m]")
    if f.ndim != 2 or f.shape[1] != d.size:
        raise ConfigError(f"force has shape {f.shape}; allowed: (positions, {d.size} deflections)")
    k = checks.integer("classes", classes, 1)
    smallest = e.min(axis=1)
    shape = np.sort(e - smallest[:, None], axis=1)
    distinct, label = np.unique(shape, axis=0, return_inverse=True)
    label = label.reshape(-1)
    if distinct.shape[0] <= k:
        centre = distinct
    else:
        centre, label = _farthest_point_classes(shape, k)
    residual = shape - centre[label]
    mid = residual.mean(axis=1)
    error = float(np.abs(residual - mid[:, None]).max())
    laws = _shifted_means(d, f, centre)
    return FaceLaws(force=laws, row_class=label.astype(np.int64), shift=smallest + mid, gap_error=error,
                    gap_rms=float(np.sqrt(np.mean((residual - mid[:, None]) ** 2))), shape=centre)


def helix_laws(geometry: GearGeometry, helix: tuple[HelixDeviations, HelixDeviations],
               deflection: NDArray[np.float64], uniform_force: NDArray[np.float64],
               face_position: NDArray[np.float64], lead: NDArray[np.float64] | None, classes: int) -> FaceLaws:
    """The face laws of the helix deviations ``helix`` of both gears: the gaps of every pair's
    slices (:func:`helix_gaps`, on the mesh tables' slice centres and common lead), grouped
    into their classes' laws from the uniform-face law (:func:`face_laws`). A separation
    reads them through :func:`roughgear.separation.with_face_laws`; the dynamics stage, the
    loaded-TE check (:func:`tables_helix_laws`) and the chain all form them here."""
    gaps = helix_gaps(geometry, helix[0], helix[1], face_position, lead)
    return face_laws(deflection, uniform_force, gaps, classes)


def tables_helix_laws(tables: Any, contact_model: str, geometry: GearGeometry,
                      helix: tuple[HelixDeviations, HelixDeviations], classes: int) -> FaceLaws:
    """:func:`helix_laws` on a mesh tables dataset of the mesh stage (read by name: its
    deflection grid, the uniform-face law of ``contact_model``, the slice centres and the
    common lead)."""
    return helix_laws(geometry, helix, tables["deflection"].values,
                      tables["uniform_pair_force"].sel(contact_model=contact_model).values,
                      tables["face_position"].values, tables["lead_separation"].values, classes)


def helix_from_dataset(ds: Any) -> tuple[HelixDeviations, HelixDeviations] | None:
    """The helix deviations of both gears a deviations dataset holds (driving first), or None
    (a dataset of the deviations stage, read by name: no xarray import here, so every stage
    may read it)."""
    if not int(ds.attrs.get("helix", 0)):
        return None
    return tuple(HelixDeviations(slope=ds[f"helix_slope_{side}"].values, form=ds[f"helix_form_{side}"].values,
                                 form_phase=ds[f"helix_form_phase_{side}"].values,
                                 form_waves=int(ds.attrs["form_waves"]))
                 for side in ("driving", "driven"))
