"""kin: the kinematics of particle trajectories from sheared granular flows, from Python.

kin's C++ library (the one the kin-* tools are made of) as a module: frames of every format kin
reads as numpy views without copies, the analyses of Shekari, Marks & Rognon (Phys. Rev. Fluids 8,
124301, 2023) with the tools' names and defaults, the mergeable statistics as classes whose
tables are the tools' tables byte for byte (and pandas DataFrames), and kin-shear's DEM.

    import kin
    pdf = kin.Pdf(["eps_s"], fits=True)
    for frame in kin.read("run.dump"):
        kin.gradient(kin.nonaffine(frame))
        pdf.add(frame)
    pdf.table()                 # a DataFrame; its header in .attrs
    pdf.write("pdf.tsv")        # what kin-pdf writes

Errors are kin.Error (a ValueError) with the tool's one-line message (file, line, frame);
kin.UsageError for a request that is wrong; kin.FileError (also an OSError) for a file the system
would not open. Nothing is printed: what a tool says on stderr is in reader.notes,
frame.resolved, statistic.warnings, and kin.KinWarning warnings.
"""
import functools as _functools
import glob as _glob
import os as _os

# kin's OpenMP threads sleep when they have no work instead of spinning for it, unless the user
# said otherwise: between kin's calls the cores are Python's and kin's reading thread's. libgomp
# reads this once, when it is loaded (with _kin, unless something loaded it before). Measured,
# kin.read + kin.gradient + kin.Pdf on 10^4 grains x 20 frames, 2 threads: 0.061 s spinning,
# 0.045 s sleeping (bench/README.md, "Python").
_os.environ.setdefault("OMP_WAIT_POLICY", "passive")

from . import _kin  # noqa: E402
from ._kin import (Box, Error, FileError, Frame, FrameReader, ShearRun, Strain, UsageError, autocorrelation_time,
                   blocks, fit_power_law, gradient, grid, nonaffine, pairs, shear, writable_formats)

__all__ = ["Box", "Frame", "FrameReader", "Error", "UsageError", "FileError", "KinWarning", "read", "write",
           "nonaffine", "gradient", "pairs", "grid", "Strain", "blocks", "autocorrelation_time", "fit_power_law", "shear",
           "Statistic", "Pdf", "Rev", "Correlation", "Zones", "Msd", "Vacf", "read_statistic", "read_table",
           "writable_formats"]


class KinWarning(UserWarning):
    """What may make the numbers less than they should be (positions in single precision, ...)."""


def _is_glob(path):
    return any(c in path for c in "*?[")


def _expanded(paths):
    if isinstance(paths, (str, bytes)) or hasattr(paths, "__fspath__"):
        paths = [paths]
    out = []
    for p in map(str, paths):
        out.extend(sorted(_glob.glob(p)) if _is_glob(p) else [p])
    return out


def _inputs_text(paths):
    # As the tools say their inputs in "# inputs=": the one path, or how many there were.
    return paths[0] if len(paths) == 1 else f"{len(paths)} files"


def read(paths, frames=None, shard=None, shard_by="stride", dim=None, columns=None, box=None, box_from=None,
         periodic=None, prefetch=True):
    """read(paths, frames=None, shard=None, shard_by="stride", dim=None, columns=None, box=None,
    box_from=None, periodic=None, prefetch=True) -> iterator of kin.Frame

    The frames of every format kin reads (LAMMPS dumps, plain, gzip or zstd; extended XYZ; H5MD;
    VTK files, .pvd collections, LIGGGHTS's box files and YADE's cell beside them; MercuryDPM .data;
    kin's frame stream .kinf), exactly as the tools read them. paths: a path, a glob ("dump.*.txt":
    a numbered series is read in the order of its numbers) or a list of them.
    frames: an index or a slice (first:last:step over all the inputs as one stream, from 0).
    shard: (K, N), the K-th of N parts of the frames, by stride or shard_by="block" (runs of
    consecutive frames). dim: 2 or 3 when the input does not say it. columns: the columns to read
    (others are passed over unparsed; positions always come). box: a kin.Box or the tools' --box
    text ("LX,LY[,LZ]", "XLO:XHI,YLO:YHI[,...]"), for files that hold none; box_from: a file or glob
    of the same run whose boxes the frames take, by step; periodic: "x,y", "none" (--periodic).
    The reader's notes say how the input was read (the tools say them on stderr). prefetch: the
    next frame is read on a thread of its own while this one is worked on (two frames in memory;
    False: one). H5MD is read in kin's reader process (kin-h5md-reader, beside the module), as the
    tools read it: a file libhdf5 crashes on is a kin.Error naming the file and the frame, and
    one it loops on is refused past the time limit (10 s plus 1 s per 100 MB of the file; the
    environment's KIN_H5MD_TIME_LIMIT, in seconds, when set).
    """
    expanded = _expanded(paths)
    first, last, step = 0, None, 1
    if isinstance(frames, int):
        first, last = frames, frames + 1
    elif isinstance(frames, slice):
        first = frames.start or 0
        last = frames.stop
        step = frames.step or 1
    elif frames is not None:
        raise UsageError("frames: give an index or a slice")
    k, n = shard if shard is not None else (1, 1)
    if shard_by not in ("stride", "block"):
        raise UsageError("shard_by: stride or block")
    box_text = ""
    if isinstance(box, str):
        box_text, box = box, None
    if periodic is not None and not isinstance(periodic, str):
        periodic = ",".join(periodic) if periodic else "none"
    return _kin._read(expanded, first, last, step, k, n, shard_by == "block", dim or 0, list(columns or []), box,
                      box_text, box_from or "", periodic or "", _inputs_text(expanded), prefetch)


def write(path, frames, format=None):
    """write(path, frames, format=None) -> number of frames written

    Writes a frame or an iterable of frames in the format the extension names (.dump, .xyz, .h5,
    .vtp/.pvd, .kinf; .gz compresses text), or `format` (kin.writable_formats()): whole or not
    at all, as the tools write.
    """
    if isinstance(frames, Frame):
        frames = [frames]
    return _kin._write(str(path), frames, format or "")


def _meta_value(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _dataframe(converted):
    import numpy as np
    import pandas as pd
    meta, columns = converted
    frame = pd.DataFrame({name: (np.asarray(values, dtype=object) if kind == "text" else values)
                          for name, kind, values in columns})
    frame.attrs = {key: _meta_value(value) for key, value in meta}
    return frame


def read_table(path):
    """read_table(path) -> pandas.DataFrame

    Any kin table (TSV with '#' header lines), with the column types of its '# types=' line
    (integer as int64, real as float64, text as str) and its header in .attrs (numbers as int or
    float). gzip and zstd by their magic.
    """
    return _dataframe(_kin._read_table(str(path)))


class Statistic(_kin._Statistic):
    """A statistic over frames, with one lifecycle: add(frame), merge(other) (another part of the
    same run with the same settings: tables of shards add up exactly), reset(), table() (a
    DataFrame, the header in .attrs), table_text() and write(path) (the tool's table, byte for
    byte). Pickles as its table, so parts go to Dask workers and come back.
    """

    def table(self):
        """The statistic's table as a pandas DataFrame; its header (settings, sums, results) in .attrs."""
        return _dataframe(self._table())

    def write(self, path, inputs=None):
        """Writes the tool's table to path, whole or not at all. inputs: its "# inputs=" (default: the
        paths of the reads its frames came from, as the tool names them)."""
        _kin._write_text(str(path), self.table_text(inputs))

    def __add__(self, other):
        out = _from_state(self._state())
        out.merge(other)
        return out

    def __init_subclass__(cls, **kwargs):
        # Each class remembers the settings it was made with: the table of a statistic that has
        # seen no frame does not hold them all (a REV table's widths are its rows), so such a
        # statistic, sent to a worker, is made again from them.
        super().__init_subclass__(**kwargs)
        init = cls.__init__

        @_functools.wraps(init)
        def remembering(self, *args, **settings):
            init(self, *args, **settings)
            self._made_with = (args, settings)

        cls.__init__ = remembering

    def __reduce__(self):
        if self._empty and hasattr(self, "_made_with"):
            return (_made_again, (type(self), *self._made_with))
        return (_from_state, (self._state(),))

    def __repr__(self):
        return f"<kin.{type(self).__name__} ({self.tool})>"


def _made_again(cls, args, settings):
    return cls(*args, **settings)


def _from_state(text):
    s = Statistic.__new__(_kinds().get(_statistic_name(text), Statistic))
    _kin._Statistic.__init__(s)
    s._load(text)
    return s


def _statistic_name(text):
    for line in text.splitlines():
        if line.startswith("# statistic="):
            return line[len("# statistic="):]
    return None


def _kinds():
    # Each class names the kind of the registry it makes ("# statistic=" of its table); a kind
    # without a class of its own comes back as a Statistic, which does all the same but __init__.
    return {cls.kind: cls for cls in Statistic.__subclasses__()}


def read_statistic(path):
    """read_statistic(path) -> Statistic: the statistic a kin table holds (any tool's, any kind the
    registry knows), to merge more into or to read its results."""
    return _from_state(_kin._table_text_of(str(path)))


def _names(columns):
    # "a,b" as the tools take it, or a list; kin checks the names (none empty, none twice).
    return columns.split(",") if isinstance(columns, str) else list(columns)


def _number_text(values):
    if values is None or isinstance(values, str):
        return values
    if isinstance(values, (int, float)):
        values = [values]
    return ",".join(repr(float(v)) if not float(v).is_integer() else str(int(v)) for v in values)


class Pdf(Statistic):
    """kin-pdf: histogram PDFs of columns, with their count, NaN count, mean, standard deviation
    (ddof 0), skewness and Pearson kurtosis (normal = 3) in the header as <column>.<stat>. Rows:
    column, x (bin centre), pdf, count, and with fits the normal and Laplace densities of the same
    mean and standard deviation (the paper's Fig. 2). Without range (lo, hi) each column's bins
    span its own min:max and its values are held until table() (such a statistic does not merge);
    with one, parts merge exactly. units="inertial": velocities in d/t_i, rates in 1/t_i,
    t_i = d sqrt(rho/P), d, rho, P given or from the frames (radius column or mean_diameter,
    density and pressure metadata). NaN values are counted apart and take no part.
    """

    kind = "pdf"

    def __init__(self, columns, bins=100, range=None, fits=False, units="raw", diameter=None, density=None,
                 pressure=None):
        super().__init__()
        self._pdf(_names(columns), bins, tuple(range) if range is not None else None, fits, units, diameter,
                  density, pressure)


class Rev(Statistic):
    """kin-rev: REV curves <sigma>(W) of columns (the paper's section V): the frames cut into cells
    of width W (in d), the standard deviation of each column in each cell, averaged over the cells
    and frames; W0 where the curve reaches each threshold of its value at the largest width.
    widths: a list, or the tools' text with FIRST:LAST:STEP ranges (default "2:40:1"; with exact
    cells a width past the box's shortest edge is refused, the default is cut to it, said in the
    table's widths_cut=). cells="exact" (side W) or "tiled" (round(L/W) per edge); partial keeps the
    strips at the upper edges. d: diameter, else the first frame's. split_run: the frames are a
    part of a run split over shards (the default widths are then not cut to this part's box).
    The table's sigma is in the column's units. NaN values take no part in a cell's standard
    deviation.
    """

    kind = "rev"

    def __init__(self, columns, widths=None, threshold="0.95", ddof=0, cells="exact", partial=False, diameter=None,
                 split_run=False):
        super().__init__()
        self._rev(_names(columns), _number_text(widths), _number_text(threshold), ddof, cells, partial, diameter,
                  split_run)


class Correlation(Statistic):
    """kin-corr: the spatial correlation of a column (the paper's appendix B): C(D) along y, the
    column coarse-grained over `width` d, at separations D = 0, step, ..., max (in d; default 20,
    cut to half the box height), with its length ell in the header; or with map=True the map
    C(dx, dy(, dz)) by FFT on a grid of `grid` d (or grid_cells along the edges) with the lengths
    along each axis. d: diameter, else the first frame's. Parts of a run merge exactly.
    """

    kind = "correlation"

    def __init__(self, column, width=1.0, max=None, step=0.5, map=False, grid=0.5, grid_cells=(), diameter=None,
                 split_run=False):
        super().__init__()
        self._correlation(column, width, max, step, map, grid, list(grid_cells), diameter, split_run)


class Zones(Statistic):
    """kin-zones' report: hot and cold zones (the paper's Fig. 6 j-l) of several columns: the
    outliers of each (beyond k standard deviations of the frame's mean) and, per pair of columns,
    the grains that are outliers of both, against what chance gives. NaN values are no outliers.
    """

    kind = "zones"

    def __init__(self, columns, k=2.0):
        super().__init__()
        self._zones(_names(columns), k)


class Msd(Statistic):
    """kin-msd: the mean-square nonaffine displacement per component and lag (frames 1..max_lag,
    default half the run's run_frames frames), grains followed by id through periodic and
    Lees-Edwards images, the affine flow taken off each step (gdot: the rate, "auto" (fitted
    in each frame), else the frames'),
    with the non-Gaussian alpha2 and the diffusion coefficients D (half the slope of msd over the
    lags from fit_from max_lag on, errors from `blocks` blocks of origins: 0, 5 or one an origin
    in a shorter run). origin="first":
    LAMMPS's compute msd. drift="keep": the flow's drift is not taken off (LAMMPS, MDAnalysis).
    Frames evenly spaced in time (their time, else dt). shard (K, N): the K-th of N parts of the
    origins; give it every frame of the run. Pairs a frame lacks the grain of take no part.
    """

    kind = "msd"

    def __init__(self, run_frames, max_lag=0, blocks=0, origin="all", fit_from=0.5, drift="remove", dt=None,
                 shard=(1, 1), gdot=None):
        super().__init__()
        self._msd(max_lag, run_frames, blocks, origin, fit_from, drift, dt, tuple(shard), gdot)


class Vacf(Statistic):
    """kin-vacf: the Lagrangian autocorrelation <v(t0) v(t0 + tau)> of columns of grains followed by
    id, per lag 0..max_lag (default half the run's run_frames frames) over every origin,
    normalised C(tau), and its integrals (Green-Kubo: the diffusion coefficient to compare with
    Msd's D; and the integral time) with errors from blocks of origins. shard as Msd's.
    """

    kind = "vacf"

    def __init__(self, run_frames, columns=("dvx", "dvy"), max_lag=0, blocks=0, dt=None, shard=(1, 1)):
        super().__init__()
        self._vacf(_names(columns), max_lag, run_frames, blocks, dt, tuple(shard))
