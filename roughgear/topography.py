"""Measured topographies: read, convert to SI, square, detrend and characterise a scan.

A surface in the config may name a profilometer file instead of (D3, G3). The file is
read with SurfaceTopography's reader (``SurfaceTopography.open_topography``: x3p, sur,
opd, di, datx, plu, plain text with a unit header and the other formats it lists), the
heights converted to m, the map made square on the grid the asperity stage needs, the
plane (or the curvature) removed, and D3 and G3 fitted from its power spectrum
(:func:`roughgear.surface.fit_fractal_parameters`). The result is an
``N x N`` height map with the same contract as a W-M realisation
(:func:`roughgear.stages.surfaces.measured_surface_job`).

Choices, and why
----------------
* **Axes.** SurfaceTopography stores heights as ``h[x, y]``; roughgear stores
  ``height(y, x)``. The reader's array is transposed once, here.
* **Grid.** roughgear's grids are nodes ``0, dx, ..., (N-1) dx`` with ``L = (N-1) dx``
  (:func:`roughgear.surface.grid`); SurfaceTopography's physical size is ``n dx``. The
  pixel size ``dx`` is what both agree on, and it is what is kept.
* ``grid: crop`` (default) takes the centred ``N x N`` window at the scan's own pixel
  size: the measured heights are used as they are, untouched by interpolation. It needs
  at least N pixels each way and square pixels.
* ``grid: resample`` takes the largest centred square of the scan and interpolates it
  onto ``N x N`` nodes with a cubic spline (``scipy.ndimage.map_coordinates``, order 3).
  Coarsening a scan this way aliases wavelengths shorter than two new spacings; crop
  when the scan has the pixels.
* **Detrending** (``plane``, default, or ``curvature``) is done after squaring, on the
  patch the later stages see, so that the patch's mean plane is z = 0 (Algorithm 1
  line 3 measures heights from it). It uses SurfaceTopography's ``detrend`` (modes
  ``height`` and ``curvature``).
* **Missing points** (NaN or masked pixels, common in optical scans) are an error by
  default; ``undefined_data: interpolate`` fills them with SurfaceTopography's harmonic
  interpolation first.
* **D3 and G3** are fitted with roughgear's band-power estimator, which its tests hold
  to 0.05 in D3 on W-M surfaces. SurfaceTopography's radially windowed, radially averaged
  PSD gave D3 = 2.42-2.47 on three D3 = 2.5 realisations at 512 x 512 (roughgear's:
  within 0.05 of 2.5 on average), so it is not used for the fit.
"""

from __future__ import annotations

import hashlib
import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roughgear.errors import DataError
from roughgear.surface import fit_fractal_parameters

__all__ = [
    "MeasuredTopography",
    "DETREND_MODES",
    "GRID_MODES",
    "file_checksum",
    "read_height_map",
    "square_patch",
    "detrend",
    "measured_topography",
]

#: config value -> SurfaceTopography detrend mode
DETREND_MODES = {"plane": "height", "curvature": "curvature"}
GRID_MODES = ("crop", "resample")


@dataclass(frozen=True)
class MeasuredTopography:
    """A measured height map on the asperity stage's grid.

    Attributes
    ----------
    height : ndarray, shape (N, N)
        Heights in m above the mean plane (detrended), indexed ``(y, x)``.
    spacing : float
        Grid spacing in m (equal in x and y).
    sample_length : float
        Side of the patch in m, ``(N - 1) * spacing``.
    fractal_dimension, fractal_roughness : float
        D3 and G3 (m) fitted from the patch's power spectrum.
    fit_wavenumbers : (float, float)
        Wavenumber range of the fit, rad/m.
    source : str
        File name and SHA-256 checksum of its bytes.
    file_format : str
        SurfaceTopography's format identifier of the file.
    scan_shape : (int, int)
        Pixels of the scan as read, ``(ny, nx)``.
    scan_spacing : (float, float)
        Pixel sizes of the scan in m, ``(dy, dx)``.
    """

    height: NDArray[np.float64]
    spacing: float
    sample_length: float
    fractal_dimension: float
    fractal_roughness: float
    fit_wavenumbers: tuple[float, float]
    source: str
    file_format: str
    scan_shape: tuple[int, int]
    scan_spacing: tuple[float, float]


def file_checksum(path: str | Path) -> str:
    """SHA-256 hex digest of the bytes of ``path``."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _reader_error(path: Path, error: Exception) -> DataError:
    if type(error).__name__ == "CannotDetectFileFormat":
        cause = "no reader recognises its format, or it is damaged or truncated"
    else:
        cause = f"{type(error).__name__}: {(str(error).strip().splitlines() or [''])[0]}"
    return DataError(f"topography file {str(path)!r}: cannot be read as a topography ({cause}); "
                     "SurfaceTopography reads x3p, sur, opd, di, datx, plu, plain text with a unit header "
                     "and more (SurfaceTopography.IO.readers)")


def read_height_map(path: str | Path, *, file_format: str | None = None, unit: str | None = None,
                    physical_size: tuple[float, float] | None = None,
                    undefined_data: str = "error") -> tuple[NDArray[np.float64], tuple[float, float], str]:
    """Read a 2D topography file with SurfaceTopography, in m.

    Parameters
    ----------
    path : str or Path
        The file.
    file_format : str, optional
        SurfaceTopography format identifier (``'x3p'``, ``'sur'``, ``'asc'``, ...);
        default: detected from the contents.
    unit : str, optional
        Length unit of a file that stores none (``'m'``, ``'mm'``, ``'um'``, ``'nm'``).
        A file that states its unit must not be given another one.
    physical_size : (float, float), optional
        Scan size ``(x, y)`` in ``unit`` for a file that stores none.
    undefined_data : {'error', 'interpolate'}
        What to do with missing pixels.

    Returns
    -------
    height : ndarray, shape (ny, nx)
        Heights in m, indexed ``(y, x)``.
    spacing : (float, float)
        Pixel sizes ``(dy, dx)`` in m.
    file_format : str
        The reader's format identifier.

    Raises
    ------
    DataError
        If the file is missing, unreadable, one-dimensional, without a length unit or
        physical size, not uniformly sampled, or has missing points while
        ``undefined_data='error'``; the message names the file and what is allowed.
    """
    import SurfaceTopography as st  # lazily: a heavy import that only measured surfaces need
    from SurfaceTopography.Exceptions import MetadataAlreadyFixedByFile

    path = Path(path)
    if not path.is_file():
        raise DataError(f"topography file {str(path)!r}: no such file")
    if path.stat().st_size == 0:
        raise DataError(f"topography file {str(path)!r}: cannot be read as a topography (empty file)")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            reader = st.open_topography(str(path), format=file_format)
    except Exception as error:  # the readers raise many types; each becomes one DataError
        raise _reader_error(path, error) from error
    channel = reader.default_channel
    if channel.dim != 2:
        raise DataError(f"topography file {str(path)!r}: a {channel.dim}D scan (line scan); "
                        "a surface needs a 2D height map")
    if channel.unit is None and unit is None:
        raise DataError(f"topography file {str(path)!r}: no length unit in the file (unit-less heights); "
                        "give topography.unit (m, mm, um or nm)")
    if channel.physical_sizes is None and physical_size is None:
        raise DataError(f"topography file {str(path)!r}: no scan size in the file; give "
                        "topography.physical_size as [x, y] in the length unit")
    kwargs: dict[str, Any] = {}
    if unit is not None:
        kwargs["unit"] = unit
    if physical_size is not None:
        kwargs["physical_sizes"] = tuple(float(v) for v in physical_size)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            topography = reader.topography(**kwargs)
    except MetadataAlreadyFixedByFile as error:
        raise DataError(f"topography file {str(path)!r}: the file states its own unit and scan size "
                        f"({error}); remove topography.unit and topography.physical_size") from error
    except Exception as error:
        raise _reader_error(path, error) from error
    if not topography.is_uniform:
        raise DataError(f"topography file {str(path)!r}: non-uniformly sampled; a uniform grid is needed")
    try:
        topography = topography.to_unit("m")
    except Exception as error:
        raise DataError(f"topography file {str(path)!r}: unit {topography.unit!r} is not a length unit "
                        "SurfaceTopography can convert to m") from error
    if topography.has_undefined_data:
        if undefined_data != "interpolate":
            missing = int(np.count_nonzero(np.ma.getmaskarray(topography.heights())))
            raise DataError(f"topography file {str(path)!r}: {missing} missing (undefined) points; set "
                            "topography.undefined_data: interpolate to fill them, or crop the scan")
        topography = topography.interpolate_undefined_data()
    heights = np.ma.filled(np.asarray(topography.heights(), dtype=np.float64), np.nan).T
    if not np.all(np.isfinite(heights)):
        raise DataError(f"topography file {str(path)!r}: heights contain NaN or Inf")
    nx, ny = topography.nb_grid_pts
    if min(nx, ny) < 2:
        raise DataError(f"topography file {str(path)!r}: {ny} x {nx} pixels; a height map needs at least 2 x 2")
    sx, sy = topography.physical_sizes
    spacing = (float(sy) / ny, float(sx) / nx)
    if not all(math.isfinite(d) and d > 0 for d in spacing):
        raise DataError(f"topography file {str(path)!r}: pixel size {spacing} m must be finite and > 0")
    return np.ascontiguousarray(heights), spacing, str(reader.format())


def square_patch(height: NDArray[np.float64], spacing: tuple[float, float], grid_points: int,
                 mode: str = "crop", where: str = "topography") -> tuple[NDArray[np.float64], float]:
    """The centred ``grid_points x grid_points`` patch the asperity stage needs.

    Parameters
    ----------
    height : ndarray, shape (ny, nx)
        Heights in m, indexed ``(y, x)``.
    spacing : (float, float)
        Pixel sizes ``(dy, dx)`` in m.
    grid_points : int
        N, nodes per side.
    mode : {'crop', 'resample'}
        ``crop``: the centred N x N pixels at the scan's pixel size (needs square pixels and
        at least N pixels each way). ``resample``: the largest centred square, cubic-spline
        interpolated onto N x N nodes.
    where : str
        Name for error messages.

    Returns
    -------
    patch : ndarray, shape (N, N)
    spacing : float
        Node spacing of the patch in m.

    Raises
    ------
    DataError
        If the scan is too small or its pixels are not square (crop).
    """
    from scipy import ndimage

    ny, nx = height.shape
    dy, dx = spacing
    if mode == "crop":
        if not math.isclose(dx, dy, rel_tol=1e-6):
            raise DataError(f"{where}: pixels are {dx:.6g} m x {dy:.6g} m, not square; grid: crop needs "
                            "square pixels, use topography.grid: resample")
        if min(nx, ny) < grid_points:
            raise DataError(f"{where}: {ny} x {nx} pixels, fewer than grid_points = {grid_points} each way; "
                            "lower grid_points or use topography.grid: resample")
        y0, x0 = (ny - grid_points) // 2, (nx - grid_points) // 2
        return np.array(height[y0:y0 + grid_points, x0:x0 + grid_points], dtype=np.float64), float(dx)
    if mode != "resample":
        raise ValueError(f"mode = {mode!r}: must be one of {GRID_MODES}")
    if min(nx, ny) < 4:
        raise DataError(f"{where}: {ny} x {nx} pixels: too few to resample (at least 4 x 4)")
    side = min((nx - 1) * dx, (ny - 1) * dy)
    new_spacing = side / (grid_points - 1)
    offsets = np.arange(grid_points) * new_spacing
    y_index = ((ny - 1) * dy - side) / 2 / dy + offsets / dy
    x_index = ((nx - 1) * dx - side) / 2 / dx + offsets / dx
    yy, xx = np.meshgrid(y_index, x_index, indexing="ij")
    patch = ndimage.map_coordinates(height, [yy, xx], order=3, mode="nearest")
    return np.asarray(patch, dtype=np.float64), float(new_spacing)


def detrend(height: NDArray[np.float64], spacing: float, mode: str = "plane") -> NDArray[np.float64]:
    """Remove the best-fit plane (``plane``) or quadric (``curvature``) of a square patch.

    Uses SurfaceTopography's ``detrend`` (``height`` and ``curvature`` modes); both leave
    a zero-mean map, so heights are measured from the mean plane.
    """
    from SurfaceTopography import Topography

    if mode not in DETREND_MODES:
        raise ValueError(f"mode = {mode!r}: must be one of {tuple(DETREND_MODES)}")
    n_y, n_x = height.shape
    topography = Topography(np.asarray(height, dtype=np.float64).T, (n_x * spacing, n_y * spacing),
                            periodic=False, unit="m")
    flat = np.asarray(topography.detrend(detrend_mode=DETREND_MODES[mode]).heights(), dtype=np.float64).T
    return np.ascontiguousarray(flat - flat.mean())


def measured_topography(spec: Mapping[str, Any], grid_points: int) -> MeasuredTopography:
    """Read, square, detrend and characterise the scan that ``spec`` names.

    Parameters
    ----------
    spec : mapping
        The surface's ``topography`` config: ``file`` and optional ``format``, ``unit``,
        ``physical_size``, ``undefined_data``, ``grid`` (crop | resample), ``detrend``
        (plane | curvature), ``fit_wavelengths`` ([shortest, longest] in m).
    grid_points : int
        N of the asperity stage's grid.

    Returns
    -------
    MeasuredTopography

    Raises
    ------
    DataError
        On any problem with the file (:func:`read_height_map`, :func:`square_patch`) or if
        its spectrum is not self-affine in the fit range.
    """
    path = Path(spec["file"])
    height, scan_spacing, file_format = read_height_map(
        path, file_format=spec.get("format"), unit=spec.get("unit"),
        physical_size=spec.get("physical_size"), undefined_data=spec.get("undefined_data", "error"))
    where = f"topography file {str(path)!r}"
    patch, spacing = square_patch(height, scan_spacing, int(grid_points), spec.get("grid", "crop"), where)
    patch = detrend(patch, spacing, spec.get("detrend", "plane"))
    if not np.ptp(patch) > 0:
        raise DataError(f"{where}: the detrended patch is flat (all heights equal); nothing to contact")
    wavelengths = spec.get("fit_wavelengths")
    wavenumbers = None if wavelengths is None else (2 * np.pi / wavelengths[1], 2 * np.pi / wavelengths[0])
    try:
        dimension, roughness, used = fit_fractal_parameters(patch, spacing, wavenumbers)
    except ValueError as error:
        raise DataError(f"{where}: cannot fit D3 and G3 from the power spectrum: {error}; "
                        "use grid_points >= 128 or set topography.fit_wavelengths to the self-affine range") from error
    return MeasuredTopography(
        height=patch, spacing=spacing, sample_length=spacing * (int(grid_points) - 1),
        fractal_dimension=dimension, fractal_roughness=roughness, fit_wavenumbers=used,
        source=f"{path.name} sha256:{file_checksum(path)}", file_format=file_format,
        scan_shape=(int(height.shape[0]), int(height.shape[1])), scan_spacing=scan_spacing,
    )
