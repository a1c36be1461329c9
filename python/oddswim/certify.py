"""A computer-assisted proof that the swimmer's distribution is bracket-generating, of step at
most 4 (at most 5 with ``degree=5``, as near nu* = 1.19845), at every shape of the torus
[-pi, pi]^2.

The torus is covered by dyadic boxes. On each box a rigorous enclosure excludes 0 either from
det L (the degree-3 family has rank 5 on the whole box) or from a named 5 x 5 minor of the
degree-4 family. The enclosures are the engine's own generic jets, fields and brackets evaluated
on Taylor models, so there is no second implementation of the model. The search uses float
coefficients with a rigorous bound of their rounding; a check uses outward-rounded interval
coefficients (inari). :func:`certify_range` does the same for a whole range of nu, with nu a
third variable of the Taylor models. By the K-scaling lemma, (f1 f2) = (-R)^{-1} B K with K constant and
invertible: the span, hence the whole bracket filtration, does not depend on k or ko. A
certificate at one nu therefore holds for every chi at that nu.

The method is described in ``docs/certificate.md``.
"""

from __future__ import annotations

import dataclasses
import os
import time
from fractions import Fraction
from typing import List, Optional

import numpy as np

from . import _core, _slabs
from ._args import RationalLike, as_fraction, fraction_strings

__all__ = ["FRAMES", "PROOFS", "SYMMETRIES", "Certificate", "Proof", "RangeCertificate", "SigmaStructure", "certify",
           "certify_range", "check", "check_all", "check_range", "sigma_structure"]

#: Verdict labels, as used by :meth:`Certificate.verdicts`.
VERDICTS = ("det L > 0", "det L < 0", "degree-4 minor", "undecided", "degree-5 minor")

#: The symmetries a certificate may use: the boxes then cover a fundamental domain, and their
#: images under alpha -> -alpha (and the swap of alpha_m1 and alpha_p1) cover the rest.
SYMMETRIES = ("none", "reflection", "reflection-and-swap")


#: The coordinates of the fields: Appendix A's ("body"), or the links' centroid divided by
#: nu - 1 ("centroid-scaled"), whose minors are the body frame's over (nu - 1)^2 and have a
#: limit at nu = 1 (docs/certificate.md, "Near nu = 1").
FRAMES = ("body", "centroid-scaled")


def _frame(value) -> str:
    if value not in FRAMES:
        raise ValueError(f"frame must be one of {', '.join(FRAMES)}, got {value!r}")
    return value


def _symmetry(value) -> str:
    if value not in SYMMETRIES:
        raise ValueError(f"symmetry must be one of {', '.join(SYMMETRIES)}, got {value!r}")
    return value


@dataclasses.dataclass
class Certificate:
    """Boxes of the torus with their verdicts.

    Box ``n`` is ``[-pi + 2 pi i/2^L, -pi + 2 pi (i + 1)/2^L] x [same with j]`` in
    ``(alpha_m1, alpha_p1)``, with ``L = level[n]``. ``columns[n]`` names the minor (columns
    0-4 are det L's, 5-8 the degree-4 brackets of :data:`oddswim.BRACKET_COLUMNS`),
    ``enclosure[n]`` its enclosure over the box and ``sign[n]`` its sign (0: undecided).
    With a ``symmetry`` other than ``"none"`` the boxes cover a fundamental domain, and
    ``certified_area`` is that of the boxes together with their images (:meth:`images`).
    """

    nu: Fraction
    k: Fraction
    ko: Fraction
    level: np.ndarray
    i: np.ndarray
    j: np.ndarray
    columns: np.ndarray
    sign: np.ndarray
    enclosure: np.ndarray
    certified: bool
    certified_area: Fraction
    overlaps: list
    seconds: float
    failed: list = dataclasses.field(default_factory=list)
    path: Optional[str] = None
    symmetry: str = "none"
    #: The highest bracket degree a decided box uses: the certificate proves step <= this
    #: (0 when no box is decided).
    step: int = 0
    #: Why the search stopped before its depth limit, not certified (None: it did not).
    stopped: Optional[str] = None
    #: The coordinates of the minors (:data:`FRAMES`).
    frame: str = "body"

    @property
    def n_boxes(self) -> int:
        return int(self.level.size)

    @property
    def undecided(self) -> np.ndarray:
        """Indices of the boxes no enclosure decided."""
        return np.flatnonzero(self.sign == 0)

    @property
    def deepest_level(self) -> int:
        return int(self.level.max()) if self.level.size else 0

    @property
    def smallest_box(self) -> float:
        """The side of the smallest box, 2 pi / 2^deepest_level."""
        return 2 * np.pi / 2.0**self.deepest_level

    def bounds(self) -> np.ndarray:
        """The boxes' sides. It raises nothing.

        Returns
        -------
        numpy.ndarray, shape (n, 2, 2)
            ``[n, 0] = (lo, hi)`` in alpha_m1, ``[n, 1]`` in alpha_p1.

        Examples
        --------
        >>> c = certify(2, start_level=1, max_level=1, minors=0, progress=False)
        >>> c.bounds().shape
        (4, 2, 2)
        """
        side = 2 * np.pi / 2.0**self.level
        lo = np.stack([self.i, self.j], axis=1) * side[:, None] - np.pi
        return np.stack([lo, lo + side[:, None]], axis=2)

    def images(self) -> np.ndarray:
        """The boxes' images under the symmetry (not the boxes themselves), as (level, i, j) rows: the
        mirror (n-1-i, n-1-j), and with the swap also (j, i) and (n-1-j, n-1-i). It raises nothing.

        Returns
        -------
        numpy.ndarray of int, shape (m, 3)

        Examples
        --------
        >>> c = certify(2, start_level=1, max_level=1, minors=0, symmetry="reflection", progress=False)
        >>> c.n_boxes, c.images().shape      # two boxes cover the half alpha_m1 >= 0
        (2, (2, 3))
        """
        last = 2**self.level - 1
        maps = {"none": [], "reflection": [(last - self.i, last - self.j)],
                "reflection-and-swap": [(last - self.i, last - self.j), (self.j, self.i),
                                        (last - self.j, last - self.i)]}[self.symmetry]
        rows = [np.stack([self.level, i, j], axis=1) for i, j in maps]
        return np.concatenate(rows) if rows else np.zeros((0, 3), dtype=np.int64)

    def verdicts(self) -> np.ndarray:
        """Per box, the index in ``VERDICTS``: det L > 0, det L < 0, a degree-4 minor, undecided, or a
        degree-5 minor. It raises nothing.

        Returns
        -------
        numpy.ndarray of int, shape (n,)

        Examples
        --------
        >>> from oddswim.certify import VERDICTS
        >>> c = certify(2, start_level=1, max_level=1, minors=0, progress=False)
        >>> [VERDICTS[v] for v in c.verdicts()] == ["undecided"] * 4   # boxes of side pi decide nothing
        True
        """
        det_l = (self.columns == np.arange(5)).all(axis=1)
        five = (self.columns >= 9).any(axis=1)
        out = np.full(self.n_boxes, 3)
        out[det_l & (self.sign > 0)] = 0
        out[det_l & (self.sign < 0)] = 1
        out[~det_l & ~five & (self.sign != 0)] = 2
        out[five & (self.sign != 0)] = 4
        return out

    def summary(self) -> str:
        """One line: the boxes by verdict, the smallest side, the area certified and the verdict. It
        raises nothing.

        Returns
        -------
        str

        Examples
        --------
        >>> certify(1, progress=False).summary().startswith("nu = 1: ")
        True
        """
        counts = np.bincount(self.verdicts(), minlength=len(VERDICTS))
        parts = ", ".join(f"{c} {v}" for c, v in zip(counts, VERDICTS) if c)
        verdict = (f"bracket-generating of step <= {self.step} on the whole torus (any k, ko)"
                   if self.certified else "not certified" + (f": {self.stopped}" if self.stopped else ""))
        return (f"nu = {self.nu}: {self.n_boxes} boxes ({parts}), smallest side "
                f"{self.smallest_box:.3g}, certified area {self.certified_area} of 4 pi^2, "
                f"{self.seconds:.1f} s: {verdict}")

    def plot(self, ax=None, grid: int = 256):
        """The boxes over the det L map (at k = 1, ko = 0), coloured by verdict.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Where to draw (default: a new figure).
        grid : int
            The det L map's size per axis.

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        ValueError
            If grid is not a positive integer.

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> fig = certify(2, start_level=1, max_level=1, minors=0, progress=False).plot(grid=16)
        >>> type(fig).__name__
        'Figure'
        """
        import matplotlib.pyplot as plt
        from matplotlib.collections import PatchCollection
        from matplotlib.patches import Patch, Rectangle

        from . import Swimmer

        if ax is None:
            _, ax = plt.subplots(figsize=(6.4, 5.6))
        axis = np.linspace(-np.pi, np.pi, grid)
        d = Swimmer(float(self.nu), 1.0, 0.0).det_l_grid(axis, axis)
        scale = np.abs(d).max()
        ax.imshow(np.arcsinh(d / (1e-3 * scale)), origin="lower", cmap="RdBu_r",
                  extent=(-np.pi, np.pi, -np.pi, np.pi), alpha=0.55)
        colours = ("#d62728", "#1f77b4", "#2ca02c", "#000000", "#9467bd")
        im = self.images()
        if im.size:
            side = 2 * np.pi / 2.0 ** im[:, 0]
            ax.add_collection(PatchCollection(
                [Rectangle((i * h - np.pi, j * h - np.pi), h, h) for (_, i, j), h in zip(im, side)],
                facecolor="none", edgecolor="#999999", linewidth=0.2))
        b, v = self.bounds(), self.verdicts()
        for n, colour in enumerate(colours):
            rects = [Rectangle((lo[0, 0], lo[1, 0]), lo[0, 1] - lo[0, 0], lo[1, 1] - lo[1, 0])
                     for lo in b[v == n]]
            ax.add_collection(PatchCollection(rects, facecolor="none", edgecolor=colour,
                                              linewidth=1.0 if n == 3 else 0.25))
        ax.set_xlim(-np.pi, np.pi)
        ax.set_ylim(-np.pi, np.pi)
        ax.set_xlabel(r"$\alpha_{-1}$")
        ax.set_ylabel(r"$\alpha_{+1}$")
        ax.set_title(f"certificate, nu = {self.nu}: {self.n_boxes} boxes"
                     + ("" if self.symmetry == "none" else f" (grey: their images, {self.symmetry})")
                     + ("" if self.certified else " (not certified)"))
        ax.legend(handles=[Patch(facecolor="none", edgecolor=c, label=l)
                           for c, l in zip(colours, VERDICTS)], loc="upper right", fontsize=7)
        return ax.figure


def _from_dict(d: dict, nu: Fraction, k: Fraction, ko: Fraction, path: Optional[str]) -> Certificate:
    num, den = d["certified_area"]
    return Certificate(
        nu=nu, k=k, ko=ko, level=np.asarray(d["level"]), i=np.asarray(d["i"]),
        j=np.asarray(d["j"]), columns=np.asarray(d["columns"]), sign=np.asarray(d["sign"]),
        enclosure=np.asarray(d["enclosure"]), certified=bool(d["certified"]),
        certified_area=Fraction(int(num), int(den)), overlaps=list(d["overlaps"]),
        seconds=float(d["seconds"]), failed=list(d.get("failed", [])), path=path,
        symmetry=str(d["symmetry"]), step=int(d["step"]),
        stopped=None if d.get("stopped") is None else str(d["stopped"]),
        frame=str(d.get("frame", "body")))


def _level(name: str, value, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
        raise ValueError(f"{name} must be an integer from {lo} to {hi}, got {value!r}")
    return int(value)


def _search_options(start_level, max_level, minors, degree, max_boxes, exhaustive) -> tuple:
    """The box search's options, checked (certify and certify_range share them)."""
    if max_boxes is not None:
        max_boxes = _level("max_boxes", max_boxes, 1, 2**62)
    if not isinstance(exhaustive, bool):
        raise ValueError(f"exhaustive must be True or False, got {exhaustive!r}")
    start_level = _level("start_level", start_level, 0, 12)
    max_level = _level("max_level", max_level, start_level, 30)
    return (start_level, max_level, _level("minors", minors, 0, 125),
            _level("degree", degree, 4, 5), max_boxes, exhaustive)


def certify(nu: RationalLike, k: RationalLike = 1, ko: RationalLike = 0, *, start_level: int = 6,
            max_level: int = 12, minors: int = 3, symmetry: str = "none", degree: int = 4,
            max_boxes: Optional[int] = None, exhaustive: bool = False, frame: str = "body",
            out: Optional[str] = None, progress: Optional[bool] = None) -> Certificate:
    """Search for a certificate of bracket generation on the whole shape torus, at exact parameters.

    The search starts from the uniform grid of ``4**start_level`` boxes and splits every
    undecided box, down to ``max_level``; ``minors`` degree-4 minors are tried where det L
    changes sign in a box. A progress bar shows the area settled. The result does not depend on
    the thread count.

    ``symmetry`` lets the boxes cover only a fundamental domain: ``"reflection"`` the half
    alpha_m1 >= 0, ``"reflection-and-swap"`` the quarter |alpha_p1| <= alpha_m1, about 4 times
    less work. The rank of the bracket family is the same at a shape and at its images (the
    model's reflection and front-back symmetries, with the K-scaling lemma), so the images of
    the boxes carry the proof to the whole torus.

    ``degree=5`` lets the minors of the family with the eight degree-5 brackets decide a box
    where the degree-4 ones fail; the certificate then proves step <= 5 (``step`` says which).
    This is needed near nu* = 1.19845, where Sigma meets the shapes fixed by alpha -> -alpha.

    ``frame="centroid-scaled"`` writes the fields in the coordinates (Xc / (nu - 1), theta,
    alpha), Xc the links' centroid: every minor is the body frame's divided by (nu - 1)^2, so
    the rank is the same at every nu != 1, and at nu = 1 it is the limit's (the swimmer itself
    cannot move its centroid there).

    The search stops early, not certified, with the reason in ``stopped``: at once at nu = 1 in
    the body frame, where det L and every minor vanish identically; once a whole level of boxes has decided
    nothing (near nu = 1 it would otherwise split every box to ``max_level``;
    ``exhaustive=True`` goes on); and after ``max_boxes`` boxes, if given. The boxes not reached
    are undecided.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Exact parameters, such as ``2``, ``Fraction(3, 2)`` or ``"3/2"``.
    start_level : int
        The first grid, 0-12.
    max_level : int
        The deepest level, from start_level to 30.
    minors : int
        Degree-4 minors tried on a box, 0-125.
    symmetry : {"none", "reflection", "reflection-and-swap"}
        The fundamental domain the boxes cover.
    degree : int
        4, or 5 to allow degree-5 minors.
    max_boxes : int, optional
        Stop, not certified, after this many boxes.
    exhaustive : bool
        Search to max_level even when a level decides nothing.
    frame : {"body", "centroid-scaled"}
        The coordinates of the fields and brackets.
    out : str, optional
        Write the certificate as JSON (the format of ``oddswim certify --out``), which
        :func:`check` re-verifies.
    progress : bool, optional
        Show the progress bar (default: yes).

    Returns
    -------
    Certificate

    Raises
    ------
    ValueError
        For a float or malformed rational, nu <= 0 or k <= 0, levels, minors, degree or
        max_boxes out of range, or an unknown symmetry or frame.

    Examples
    --------
    >>> c = certify("1", "1", progress=False)
    >>> c.certified, c.stopped.startswith("at nu = 1 (isotropic drag)")
    (False, True)
    >>> c = certify("1", start_level=3, max_level=3, minors=0, frame="centroid-scaled",
    ...             progress=False)
    >>> c.stopped is None, c.frame
    (True, 'centroid-scaled')
    """
    fr = [as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    start_level, max_level, minors, degree, max_boxes, exhaustive = _search_options(
        start_level, max_level, minors, degree, max_boxes, exhaustive)
    nu_s, k_s, ko_s = fraction_strings(*fr)
    search = _core.CertifySearch(nu_s, k_s, ko_s, start_level, max_level, minors, _symmetry(symmetry),
                                 degree, max_boxes, exhaustive, _frame(frame))
    from tqdm import tqdm

    with tqdm(total=1000, desc="certify (per mille settled)", disable=progress is False) as bar:
        done = False
        while not done:
            _, settled, _, done = search.step(1024)
            bar.update(round(settled * 1000) - bar.n)
    return _from_dict(search.finish(out), fr[0], fr[1], fr[2], out)


def check(path: str) -> Certificate:
    """Re-verify a certificate file, independently of the search that wrote it.

    Every box's minor is enclosed afresh (in interval arithmetic) and must keep the claimed
    sign, and the boxes, with their images under the symmetry, must cover the torus without
    overlap. ``certified`` is the verdict; ``failed`` lists the boxes that fail.

    Parameters
    ----------
    path : str or path-like
        A file written by :func:`certify` or ``oddswim certify --out``.

    Returns
    -------
    Certificate

    Raises
    ------
    ValueError
        If the file is missing, is not a certificate, or holds no box (an empty list proves
        nothing).

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "c.json")
    >>> c = certify(2, start_level=2, max_level=3, progress=False, out=path)
    >>> check(path).certified == c.certified
    True
    """
    d = _core.check_certificate(str(path))
    fr = [as_fraction(n, d[n]) for n in ("nu", "k", "ko")]
    return _from_dict(d, fr[0], fr[1], fr[2], str(path))


@dataclasses.dataclass
class RangeCertificate:
    """A certificate over a range of drag ratios: slabs ``[lo, hi]`` of nu that tile
    ``[nu, nu_max]``, each with the torus covered by boxes on which det L or a named minor keeps
    one sign for every nu of the slab. ``slabs[n] = (lo, hi, certified, boxes, undecided)``."""

    nu: Fraction
    nu_max: Fraction
    slabs: list
    certified: bool
    seconds: float
    path: Optional[str] = None
    symmetry: str = "none"
    #: The highest bracket degree any slab's boxes use: the range proves step <= this
    #: (0 when no box is decided).
    step: int = 0
    #: After a check: the file's claims, and how many were enclosed again (fewer with a sample).
    claims: int = 0
    enclosed: int = 0
    #: After a sample check: the sample found no fault, and the tiling and covering hold. That
    #: is not a proof, so ``certified`` stays False unless every claim was enclosed.
    sample_holds: Optional[bool] = None
    #: The coordinates of the minors (:data:`FRAMES`): in "centroid-scaled" an end at nu = 1
    #: is open, the claim there being the limit's.
    frame: str = "body"

    def interval(self) -> str:
        """The range the certificate is about, as text: ``[lo, hi]``, or ``(1, hi]`` in the
        scaled centroid frame from nu = 1. It raises nothing.

        Returns
        -------
        str

        Examples
        --------
        >>> RangeCertificate(Fraction(1), Fraction(11, 10), [], False, 0.0,
        ...                  frame="centroid-scaled").interval()
        '(1, 11/10]'
        """
        scaled = self.frame == "centroid-scaled"
        return (("(" if scaled and self.nu == 1 else "[") + f"{self.nu}, {self.nu_max}"
                + (")" if scaled and self.nu_max == 1 else "]"))

    def failed(self) -> list:
        """The slabs not certified, as (lo, hi) fractions. It raises nothing.

        Returns
        -------
        list of tuple of Fraction

        Examples
        --------
        >>> r = certify_range("9/8", "5/4", start_level=2, max_level=3, minors=2, halvings=0,
        ...                   workers=0, progress=False)
        >>> r.failed()[0][0]      # boxes of side pi/4 decide nothing over a slab
        Fraction(9, 8)
        """
        return [(lo, hi) for lo, hi, ok, _, _ in self.slabs if not ok]


def _range_from_dict(d, nu: Fraction, nu_max: Fraction, path) -> RangeCertificate:
    slabs = [(Fraction(lo), Fraction(hi), bool(ok), int(n), int(u)) for lo, hi, ok, n, u in d["slabs"]]
    return RangeCertificate(nu, nu_max, slabs, bool(d["certified"]), float(d["seconds"]),
                            None if path is None else str(path), str(d["symmetry"]), int(d["step"]),
                            frame=str(d.get("frame", "body")))


def certify_range(nu: RationalLike, nu_max: RationalLike, k: RationalLike = 1, ko: RationalLike = 0,
                  *, start_level: int = 6, max_level: int = 10, minors: int = 3, halvings: int = 4,
                  symmetry: str = "none", degree: int = 4, max_boxes: Optional[int] = None,
                  exhaustive: bool = False, frame: str = "body", out: Optional[str] = None,
                  resume: bool = False, workers: Optional[int] = None,
                  scheduler: Optional[str] = None,
                  progress: Optional[bool] = None) -> RangeCertificate:
    """Certify bracket generation at every nu in ``[nu, nu_max]`` (exact ends), for all shapes.

    The range is cut into slabs of width min(nu/32, |nu - 1|/16, 1/8) (in the body frame;
    min(nu/32, 1/8) with ``frame="centroid-scaled"``, which certifies ranges from nu = 1, open
    there: see :func:`certify`); on each slab nu is a
    third variable of the Taylor models, and the torus is searched as by :func:`certify`. A slab
    that fails is halved, at most ``halvings`` times; one that still fails stays in the result,
    uncertified. Long: about 7 s per slab near nu = 2 on two cores with
    ``symmetry="reflection-and-swap"``, about four times that without. With ``degree=5`` a slab that still fails at degree 4
    after its halvings is searched again with degree-5 minors, so step <= 4 is proved wherever
    it holds and step <= 5 where it does not (``step``).

    Each initial slab, with its halvings, is one task on dask.distributed: by default on a
    LocalCluster of one worker process per core, or ``workers`` of them, or on the running
    cluster at ``scheduler`` (its workers need oddswim installed). ``workers=0`` searches the
    slabs here, one after another, without dask. The file is the same whichever runs it, down
    to the last bit except its ``"seconds"``: the core joins the slabs in order of nu. A
    progress bar counts the initial slabs done. ``out`` is rewritten each time the slabs done
    reach further from ``nu`` without a gap, so a run stopped by Ctrl-C (or killed) leaves a
    certificate of ``[nu, reached]``, and ``resume=True`` then goes on from that file.

    Parameters
    ----------
    nu, nu_max : int, Fraction or str
        The range's exact ends; in the body frame it must not hold 1.
    k, ko : int, Fraction or str
        Stiffness and odd modulus (the answer does not depend on them).
    start_level, max_level, minors, symmetry, degree, max_boxes, exhaustive, frame
        As for :func:`certify` (max_boxes counts per slab).
    halvings : int
        How often a failing slab may be halved, 0-30.
    out : str, optional
        Write the range certificate as JSON, which :func:`check_range` re-verifies.
    resume : bool
        Go on from ``out``, a file a run of this range (same nu, nu_max, k, ko, symmetry, frame)
        left part-way; its slabs are kept as they are (:func:`check_range` re-verifies them
        with the rest). Without the file the run starts from nu.
    workers : int, optional
        Worker processes of the LocalCluster (default: one per core), or 0 for no dask.
    scheduler : str, optional
        The address of a running dask scheduler, such as ``"tcp://10.0.0.1:8786"``.
    progress : bool, optional
        Show the progress bar (default: yes).

    Returns
    -------
    RangeCertificate

    Raises
    ------
    ValueError
        If nu_max <= nu, the range holds nu = 1 in the body frame, for bad
        options, both workers and scheduler, a scheduler that cannot be reached, or a file
        to resume from that is not one of this range.

    Examples
    --------
    >>> r = certify_range("9/8", "5/4", start_level=2, max_level=3, minors=2, halvings=0,
    ...                   workers=0, progress=False)
    >>> r.certified, r.slabs[0][0], r.slabs[-1][1]
    (False, Fraction(9, 8), Fraction(5, 4))
    """
    lo, hi = as_fraction("nu", nu), as_fraction("nu_max", nu_max)
    if hi <= lo:
        raise ValueError(f"nu_max must be above nu = {lo}, got {hi}")
    fr = [as_fraction(n, v) for n, v in (("k", k), ("ko", ko))]
    start_level, max_level, minors, degree, max_boxes, exhaustive = _search_options(
        start_level, max_level, minors, degree, max_boxes, exhaustive)
    halvings = _level("halvings", halvings, 0, 30)
    if not isinstance(resume, bool):
        raise ValueError(f"resume must be True or False, got {resume!r}")
    if workers is not None:
        workers = _level("workers", workers, 0, 4096)
        if scheduler is not None:
            raise ValueError(f"give workers (a LocalCluster) or scheduler (a running cluster), "
                             f"not both: workers={workers}, scheduler={scheduler!r}")
    if scheduler is not None and not (isinstance(scheduler, str) and scheduler.strip()):
        raise ValueError(f"scheduler must be an address such as 'tcp://host:8786', got {scheduler!r}")
    if resume and out is None:
        raise ValueError("resume=True needs out, the file to go on from")
    # Canonical strings ("2", "5/4"), as the core writes the ends of its slabs.
    head = dict(nu=str(lo), requested_nu_max=str(hi), k=str(fr[0]), ko=str(fr[1]),
                symmetry=_symmetry(symmetry), frame=_frame(frame))
    cuts = _core.range_cuts(head["nu"], head["requested_nu_max"], head["frame"])
    options = (head["k"], head["ko"], start_level, max_level, minors, halvings, head["symmetry"],
               degree, max_boxes, exhaustive, head["frame"])
    done: List[str] = []
    skip, before = 0, 0.0
    if resume and out is not None and os.path.exists(out):
        done, skip, before = _slabs.resume_point(str(out), head, cuts)
    start = time.perf_counter()

    def write(parts, reached: str, path):
        return _core.write_range(done + parts, head["nu"], reached, head["requested_nu_max"],
                                 head["k"], head["ko"], head["symmetry"],
                                 before + time.perf_counter() - start, path, head["frame"])

    def on_prefix(parts, n):
        if out is not None and skip + n < len(cuts):
            write(parts, cuts[skip + n - 1][1], str(out))

    parts = _slabs.run(cuts[skip:], options, workers=workers, scheduler=scheduler,
                       progress=progress is not False, on_prefix=on_prefix)
    d = write(parts, head["requested_nu_max"], None if out is None else str(out))
    return _range_from_dict(d, lo, hi, out)


def check_range(path: str, *, reference: bool = True, sample: Optional[float] = None,
                seed: int = 0) -> RangeCertificate:
    """Re-verify a range certificate file: every slab's boxes are enclosed afresh with nu over the
    slab, and the slabs must tile the range.

    With ``sample=F`` only a random fraction F of the claims is enclosed again (picked by a hash
    of ``seed``, the slab and the box, so the same on any machine), while the tiling and every
    slab's covering are still checked in full. That fits a file of hundreds of thousands of
    boxes into minutes, but it is not the proof: ``certified`` is then False, and
    ``sample_holds`` says whether the sample found no fault.

    Parameters
    ----------
    path : str or path-like
        A file written by :func:`certify_range` or ``oddswim certify --nu-max``.
    reference : bool
        Enclose with interval coefficients (the default, and the proof); False uses the
        search's fast arithmetic, about 5 times faster over slabs, whose rounding bound is then
        part of what is trusted.
    sample : float, optional
        The fraction of the claims to enclose again, in (0, 1].
    seed : int
        Picks the sample, 0 to 2**64 - 1.

    Returns
    -------
    RangeCertificate

    Raises
    ------
    ValueError
        If the file is missing or malformed, holds no slab, reference is not a bool, the
        sample fraction is outside (0, 1], or the sample picks no claim.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "r.json")
    >>> r = certify_range("9/8", "5/4", start_level=2, max_level=3, minors=2, halvings=0,
    ...                   workers=0, progress=False, out=path)
    >>> check_range(path).certified
    False
    """
    reference, sample, seed = _check_options(reference, sample, seed)
    d = _core.check_certificate_range(str(path), reference, sample, seed)
    r = _range_from_dict(d, as_fraction("nu", d["nu"]), as_fraction("nu_max", d["nu_max"]), path)
    r.claims, r.enclosed = int(d["claims"]), int(d["enclosed"])
    if r.enclosed < r.claims:
        r.sample_holds = bool(d["sample_holds"])
    return r


def _check_options(reference, sample, seed) -> tuple:
    """A check's arithmetic, sample fraction and seed, validated."""
    if not isinstance(reference, bool):
        raise ValueError(f"reference must be True or False, got {reference!r}")
    if sample is not None:
        if isinstance(sample, bool) or not isinstance(sample, (int, float)) or not 0 < sample <= 1:
            raise ValueError(f"sample must be a fraction in (0, 1], got {sample!r}")
        sample = float(sample)
    return reference, sample, _level("seed", seed, 0, 2**64 - 1)


#: The folder of the committed range proofs, installed with the package: (1, 1.1] in the scaled
#: centroid frame and [1.1, 10] in the body frame (docs/certificate.md says how they were made).
PROOFS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "certificates")


@dataclasses.dataclass
class Proof:
    """What the range files of a folder prove together (:func:`check_all`).

    ``parts`` holds a dict per file (``file``, ``range``, ``holds``, ``boxes``, ``claims``,
    ``enclosed``, ``steps``, ``symmetry``, ``frame``); ``covered`` the union of their ranges as
    disjoint intervals, and ``uncovered`` what it leaves of nu > 1; ``steps`` pairs each run of
    nu with the step that holds on it. ``holds`` says every file re-verifies (under a sample:
    that the sample found no fault, which is not the proof; ``sampled`` is then True), and
    ``theorem`` states the result in one line; ``bounds`` gives ``covered`` as exact fractions."""

    parts: list
    covered: List[str]
    uncovered: List[str]
    steps: list
    holds: bool
    sampled: bool
    theorem: str
    seconds: float
    #: ``covered`` as numbers: (lo, hi, lo open, hi open) per interval, exact fractions.
    bounds: List[tuple] = dataclasses.field(default_factory=list)

    @property
    def certified(self) -> bool:
        """Every claim of every file enclosed again and re-verified: the proof of the theorem.
        It raises nothing.

        Returns
        -------
        bool

        Examples
        --------
        >>> check_all(sample=0.001, reference=False, progress=False).certified   # a sample is not the proof
        False
        """
        return self.holds and not self.sampled


def check_all(directory: Optional[str] = None, *, reference: bool = True, sample: Optional[float] = None,
              seed: int = 0, progress: Optional[bool] = None) -> Proof:
    """Re-verify every range certificate of a folder (``*.json`` or ``*.json.xz``), as
    :func:`check_range` does each, and state what they prove together: the union of their
    ranges of nu, with the step on each part. The command line's ``oddswim certify --check-all``.

    Every claim of every file is enclosed again (hours for the committed proofs in the
    reference arithmetic, about 20 minutes in the fast one), or with ``sample=F`` a random
    fraction F of them, the tiling and covering still checked in full.

    Parameters
    ----------
    directory : str or path-like, optional
        The folder; by default :data:`PROOFS`, the proofs installed with the package.
    reference : bool
        Enclose with interval coefficients (the default, and the proof), or the fast arithmetic.
    sample : float, optional
        The fraction of each file's claims to enclose again, in (0, 1].
    seed : int
        Picks the sample, 0 to 2**64 - 1.
    progress : bool, optional
        Show a progress bar of the slabs re-verified, file by file (default: yes).

    Returns
    -------
    Proof

    Raises
    ------
    ValueError
        If the folder holds no certificate file, a file is not a range certificate or cannot be
        read, or an option is out of range.

    Examples
    --------
    >>> p = check_all(sample=0.001, reference=False, progress=False)
    >>> p.covered, p.uncovered
    (['(1, 10]'], ['(10, infinity)'])
    >>> p.steps[1]                      # the slab through nu* = 1.19845
    ('[1227/1024, 307/256]', 5)
    """
    reference, sample, seed = _check_options(reference, sample, seed)
    from tqdm import tqdm

    with tqdm(desc="check_all (slabs)", disable=progress is False) as bar:
        def advance(file: str, done: int, slabs: int) -> None:
            bar.set_postfix_str(os.path.basename(file), refresh=False)
            bar.total = slabs
            bar.n = done
            bar.refresh()

        d = _core.check_folder(str(PROOFS if directory is None else directory), reference, sample, seed, advance)
    bounds = [(Fraction(lo), Fraction(hi), bool(a), bool(b)) for lo, hi, a, b in d["bounds"]]
    return Proof(list(d["parts"]), list(d["covered"]), list(d["uncovered"]), [tuple(x) for x in d["steps"]],
                 bool(d["holds"]), bool(d["sampled"]), str(d["theorem"]), float(d["seconds"]), bounds)


@dataclasses.dataclass
class SigmaStructure:
    """What is proved about Sigma = {det L = 0} at one nu (:func:`sigma_structure`).

    ``smooth``: det L and its gradient never vanish together, so Sigma is a smooth embedded
    curve. ``growth``: (2, 3, 4, 5) when the growth vector is proved to be exactly that at every
    point of Sigma, else None. ``components``: the number of Sigma's components when proved
    (else None), with ``windings``, each component's turns (p, q) along (alpha_-1, alpha_+1) up
    to sign. ``certified`` is all three; ``failure`` says what stopped the component count."""

    nu: Fraction
    smooth: bool
    growth: Optional[tuple]
    components: Optional[int]
    windings: List[tuple]
    boxes: int
    sigma_boxes: int
    arcs: int
    failure: Optional[str]
    symmetry: str
    seconds: float
    #: The boxes Sigma may meet, as dyadic cells (level, i, j): side 2 pi / 2^level, from
    #: (-pi, -pi); with their images under ``symmetry`` they hold all of Sigma.
    sigma_cells: List[tuple] = dataclasses.field(default_factory=list)

    def may_meet(self, points) -> np.ndarray:
        """Whether each shape lies in a box that Sigma may meet (or in such a box's image under
        the cover's symmetry): every point of Sigma does. It raises nothing for finite input.

        Parameters
        ----------
        points : array_like, shape (n, 2)
            Shapes (alpha_-1, alpha_+1), any real values (read on the torus).

        Returns
        -------
        numpy.ndarray of bool, shape (n,)

        Examples
        --------
        >>> s = SigmaStructure(Fraction(2), True, None, None, [], 1, 1, 0, None, "none", 0.0,
        ...                    [(1, 1, 1)])     # the cell [0, pi]^2
        >>> s.may_meet([[1.0, 2.0], [-1.0, 2.0]]).tolist()
        [True, False]
        """
        p = (np.asarray(points, dtype=float).reshape(-1, 2) + np.pi) % (2 * np.pi) - np.pi
        images = [p]
        if self.symmetry in ("reflection", "reflection-and-swap"):
            images.append(-p)
        if self.symmetry == "reflection-and-swap":
            images += [p[:, ::-1], -p[:, ::-1]]
        cells = np.asarray(self.sigma_cells, dtype=float).reshape(-1, 3)
        side = 2 * np.pi / 2 ** cells[:, 0]
        lo = -np.pi + cells[:, 1:] * side[:, None]
        hit = np.zeros(len(p), dtype=bool)
        tol = 1e-9  # the cells' float edges; the boxes are closed
        for q in images:
            q = (q + np.pi) % (2 * np.pi) - np.pi
            inside: np.ndarray = ((q[:, None, :] >= lo[None] - tol)
                                  & (q[:, None, :] <= lo[None] + side[None, :, None] + tol))
            hit |= np.any(np.all(inside, axis=2), axis=1)
        return hit

    @property
    def certified(self) -> bool:
        """Smoothness, the growth vector and the component count are all proved. It raises
        nothing.

        Returns
        -------
        bool

        Examples
        --------
        >>> sigma_structure(2, start_level=3, max_level=4).certified   # boxes too coarse to decide
        False
        """
        return self.smooth and self.growth is not None and self.components is not None


def sigma_structure(nu: RationalLike, k: RationalLike = 1, ko: RationalLike = 0, *, start_level: int = 5,
                    max_level: int = 12, reference: bool = False) -> SigmaStructure:
    """Prove the structure of Sigma at an exact nu, on a dyadic cover of the torus (a quarter,
    by the reflection and the swap): on each box det L keeps one sign, or a partial derivative
    of det L keeps one sign (Sigma is there a smooth graph) with minors of each order that
    exclude 0 (growth (2, 3, 4, 5)); then the arcs of Sigma in the boxes, found from det L's
    exact signs at the boxes' corners and its monotony along their edges, are joined into its
    components. By the K-scaling lemma Sigma and its structure do not depend on k or ko.
    About 20 s at nu = 2 on two cores; ``docs/certificate.md`` describes the method.

    Parameters
    ----------
    nu, k, ko : int, str or Fraction
        Exact parameters (nu > 0, k > 0), as for :func:`certify`.
    start_level, max_level : int
        The cover starts with boxes of side 2 pi / 2^start_level and splits a box that decides
        nothing down to side 2 pi / 2^max_level (3 <= start_level <= max_level <= 30).
    reference : bool
        Enclose with interval coefficients rather than the fast arithmetic (both rigorous).

    Returns
    -------
    SigmaStructure

    Raises
    ------
    ValueError
        If a parameter is not an exact rational in range, or a level is out of range.

    Examples
    --------
    >>> s = sigma_structure(2)
    >>> s.certified, s.smooth, s.growth, s.components, s.windings
    (True, True, (2, 3, 4, 5), 3, [(0, 0), (0, 0), (0, 0)])
    """
    fr = [as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    start_level = _level("start_level", start_level, 3, 30)
    max_level = _level("max_level", max_level, start_level, 30)
    if not isinstance(reference, bool):
        raise ValueError(f"reference must be True or False, got {reference!r}")
    nu_s, k_s, ko_s = fraction_strings(*fr)
    d = _core.sigma_structure(nu_s, k_s, ko_s, start_level, max_level, reference)
    return SigmaStructure(fr[0], bool(d["smooth"]), (2, 3, 4, 5) if d["growth"] and d["covered"] else None,
                          d["components"], [tuple(w) for w in d["windings"]], int(d["boxes"]),
                          int(d["sigma_boxes"]), int(d["arcs"]), d["failure"], str(d["symmetry"]),
                          float(d["seconds"]), [tuple(c) for c in d["sigma_cells"]])


def main(argv=None) -> int:
    """``oddswim certify --nu A --nu-max B [--workers N | --scheduler ADDRESS] [--resume]``: a
    range certificate, its slabs run on dask.distributed. Exit status 0 when certified, 1 when
    not, 2 for bad input, 130 when interrupted. The other ``certify`` forms are the Rust CLI's."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="oddswim certify", description=(
        "Certify bracket generation at every nu in [--nu, --nu-max] (exactly), in slabs of nu, "
        "each slab a task on dask.distributed."))
    ap.add_argument("--nu", default="2", help="the range's low end, exactly (default: %(default)s)")
    ap.add_argument("--nu-max", required=True, help="the range's high end, exactly")
    ap.add_argument("--k", default="1", help="joint stiffness, exactly (default: %(default)s)")
    ap.add_argument("--ko", default="0", help="odd modulus, exactly (default: %(default)s)")
    ap.add_argument("--start-level", type=int, default=6)
    ap.add_argument("--max-level", type=int, default=12)
    ap.add_argument("--minors", type=int, default=3)
    ap.add_argument("--halvings", type=int, default=4)
    ap.add_argument("--symmetry", default="none", choices=SYMMETRIES)
    ap.add_argument("--frame", default="body", choices=FRAMES)
    ap.add_argument("--degree", type=int, default=4)
    ap.add_argument("--max-boxes", type=int, default=None)
    ap.add_argument("--exhaustive", action="store_true")
    ap.add_argument("--out", default=None, help="write the range certificate here (JSON)")
    ap.add_argument("--resume", action="store_true", help="go on from --out, a run's partial file")
    ap.add_argument("--workers", type=int, default=None,
                    help="worker processes of the LocalCluster (default: one per core; 0: no dask)")
    ap.add_argument("--scheduler", default=None, help="address of a running dask scheduler")
    args = ap.parse_args(argv)
    try:
        r = certify_range(args.nu, args.nu_max, args.k, args.ko, start_level=args.start_level,
                          max_level=args.max_level, minors=args.minors, halvings=args.halvings,
                          symmetry=args.symmetry, degree=args.degree, max_boxes=args.max_boxes,
                          exhaustive=args.exhaustive, frame=args.frame, out=args.out,
                          resume=args.resume,
                          workers=args.workers, scheduler=args.scheduler)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        where = f"; {args.out} holds the slabs finished from nu, and --resume goes on from it" \
            if args.out else ""
        print(f"interrupted{where}", file=sys.stderr)
        return 130
    print(range_summary(r))
    return 0 if r.certified else 1


def range_summary(r: RangeCertificate) -> str:
    """The CLI's report of a range certificate (the Rust CLI's words)."""
    boxes = sum(n for _, _, _, n, _ in r.slabs)
    verdict = (f"bracket-generating of step <= {r.step} on the whole torus at every nu of the "
               "range (any k, ko)") if r.certified else "not certified"
    failed = [f"[{a}, {b}] ({u} undecided boxes)" for a, b, ok, _, u in r.slabs if not ok]
    frame = "" if r.frame == "body" else f", frame {r.frame}"
    lines = [f"nu in {r.interval()}: {len(r.slabs)} slabs, {boxes} boxes (symmetry "
             f"{r.symmetry}{frame}), {r.seconds:.1f} s: {verdict}"]
    if failed:
        lines.append("slabs not certified: " + "; ".join(failed))
    return "\n".join(lines)
