"""A brick's known model fitted to the world points of its top: footprint, heading, height, tilt, occlusion checks."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping

import numpy as np

#: Quantiles of the top points along each footprint axis taken as its edges: robust to a stray pixel, and symmetric,
#: so the centre stays unbiased while the extent shrinks by 1 % per side.
EDGE_Q = (1.0, 99.0)
#: A top with more of its outline than this against something higher may be part of a bigger brick of its colour.
HIDDEN_RIM = 0.1
#: The most (rad) an outline fit may turn from its start: the seen part's own box gives the heading to a degree.
MAX_TURN = math.radians(3.0)
#: The least share of a top's points the fitted brick model (face, stud tops) must place within 3 sigma + 0.5 mm.
MIN_MODEL_FIT = 0.7
#: The least share of a partly hidden brick's top that must be seen to fit it (less is a sliver: not seen).
MIN_SEEN = 0.25


@dataclass(frozen=True)
class Detection:
    """One brick found in an image, in the world frame the camera believes in.

    Attributes:
        type: Brick type (a catalog name), from the footprint's size.
        color: Colour name, from the pixels' hue.
        pos: Footprint centre on the bottom face (m).
        yaw: Heading of the brick's x axis (deg), in [-45, period - 45) for its symmetry period.
        tilt: Angle of the top face's normal from vertical (deg).
        size: Measured footprint (long, short) (m).
        pixels: Top pixels it was fitted to.
        confidence: 0..1: the share of its expected top pixels seen, times how well the size fits.
        spread: The error (m) one of its points carries: the sensor's depth RMS and the pixel's size at its range.
    """

    type: str
    color: str
    pos: np.ndarray
    yaw: float
    tilt: float
    size: tuple[float, float]
    pixels: int
    confidence: float
    spread: float = 0.0


def _extent(uv: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
    c, s = math.cos(yaw), math.sin(yaw)
    a = uv @ np.array([[c, -s], [s, c]])
    lo, hi = np.percentile(a, EDGE_Q, axis=0)
    return lo, hi


def _best_yaw(xy: np.ndarray) -> float:
    """The heading (rad) of the footprint's first axis, in [0, pi/2): the one whose robust bounding box is smallest.

    A filled rectangle's box grows as |error| times the other side, so the smallest box is the true heading;
    a coarse search over the quarter turn, then a finer one around the best.
    """
    xy = xy - xy.mean(0)
    # every k-th point of a large top: the search only starts the outline fit, a few hundred points place it
    xy = xy[:: max(1, len(xy) // 300)]

    def area(t: float) -> float:
        lo, hi = _extent(xy, t)
        return float(np.prod(hi - lo))

    best, span = 0.0, math.pi / 2
    for step in (math.radians(5.0), math.radians(0.5)):  # then the outline fit refines it
        cands = np.arange(best - span / 2, best + span / 2 + 1e-12, step)
        best = float(min(cands, key=area))
        span = 2 * step
    return best % (math.pi / 2)


def fit_top(points: np.ndarray, types: Mapping[str, tuple[float, float]], color: str, layer_height: float,
            stud_height: float, pixel_area: float, outline: np.ndarray | None = None, depth_sigma: float = 0.002,
            free: np.ndarray | None = None, explains: Callable[..., bool] | None = None,
            studs: tuple[float, float] | None = None, size_tol: float = 0.006) -> Detection | None:
    """Fit a brick's known footprint to the world points of its top (face and studs).

    The points' robust bounding box at the heading that makes it smallest gives the yaw, the centre (the middle of
    its edges) and the size; the catalog type whose (long, short) footprint is nearest names it; the top face
    (its densest height) gives the height (one layer below it) and, by a plane fit, the tilt. A top smaller than
    every type, with part of its outline against something higher (``free`` False there), is a partly hidden
    brick: see :func:`_fit_partial`.

    Args:
        points: (N, 3) world points of one top.
        types: Candidate brick types -> footprint (along x, along y) (m).
        color: The colour the pixels were segmented as.
        layer_height, stud_height: The catalog's (m).
        pixel_area: The area (m^2) one pixel covers at this depth: the expected pixel count of a top is its area
            over it.
        outline: (M, 2) world x, y of the top's outline pixels: the type's rectangle is then fitted to them
            (:func:`fit_outline`), which refines the centre and yaw beyond the bounding box's pixel steps.
        depth_sigma: The sensor's depth RMS (m) at this range: how wide the top face's band of heights is.
        free: (M,) bool: the outline pixels that are the brick's own edge (not against an occluder).
        explains: ``explains(centre, heading, lx, ly, top_z)``: whether the images agree with a whole brick there
            (its hidden part under something higher); needed for a partly hidden brick.
        studs: (stud pitch, stud radius) (m): the fitted brick's face and stud tops must then hold the points'
            heights (:func:`model_fit`), else the points were not one brick's top.
        size_tol: How far (m) a measured side may be off the type's and still be that type.

    Returns:
        The detection, or None if no candidate type's footprint fits (a hidden part that cannot be told, two merged).
    """
    xy = points[:, :2]
    t = _best_yaw(xy)
    lo, hi = _extent(xy, t)
    # the points' quantiles sit inside the edges by 1 % of the side each way: undo it for the size
    ext = (hi - lo) / (1.0 - 2 * EDGE_Q[0] / 100.0)
    mid = (lo + hi) / 2
    c, s = math.cos(t), math.sin(t)
    centre = np.array([c * mid[0] - s * mid[1], s * mid[0] + c * mid[1]])
    size = (float(max(ext)), float(min(ext)))
    face = _face(points, stud_height, depth_sigma)
    # the mean, not the median: depth comes in 1 mm steps, which the noise dithers for a mean only
    top_z = float(np.mean(face[:, 2]))
    tilt = _tilt(face)
    errs = {name: abs(size[0] - max(lx, ly)) + abs(size[1] - min(lx, ly)) for name, (lx, ly) in types.items()}
    best = min(errs, key=errs.get) if errs else None
    # a tenth of the outline against something higher: the top may be part of a bigger brick of this colour
    hidden = free is not None and len(free) > 0 and float(np.mean(~free)) > HIDDEN_RIM
    fit = None
    # a type whose footprint holds the best one's and more: the top could be the seen part of such a brick
    bigger = best is not None and any(_holds(types[o], types[best], size_tol) for o in types if o != best)
    if (best is not None and all(abs(m - n) <= size_tol for m, n in zip(size, sorted(types[best], reverse=True)))
            and not (hidden and bigger)):
        fit = _fit_whole(types[best], t, ext, centre, outline, free, top_z, explains)
        if fit is not None:
            lx, ly = types[best]
            centre, heading = fit
            conf = min(1.0, len(points) / (lx * ly / pixel_area)) * max(0.0, 1.0 - errs[best] / (2 * size_tol))
    if fit is None and free is not None and explains is not None and outline is not None and not free.all():
        # partly hidden (by a brick or the robot): the type's rectangle on the brick's own edges
        fit = _fit_partial(xy, outline[free], t, ext, centre, types, top_z, explains, size_tol, pixel_area)
        if fit is None:
            return None
        best, centre, heading = fit
        lx, ly = types[best]
        # a partly hidden brick: the share seen, halved (its hidden part is inferred)
        conf = 0.5 * min(1.0, len(points) / (lx * ly / pixel_area))
    if fit is None:
        return None
    if studs is not None and model_fit(points, centre, heading, lx, ly, top_z, stud_height, *studs,
                                       depth_sigma) < MIN_MODEL_FIT:
        return None
    period = 90.0 if abs(lx - ly) < 1e-9 else 180.0
    yaw = (math.degrees(heading) + 45.0) % period - 45.0
    pos = np.array([centre[0], centre[1], top_z - layer_height])
    spread = math.hypot(depth_sigma, math.sqrt(pixel_area))
    return Detection(best, color, pos, float(yaw), tilt, size, len(points), float(conf), spread)


def _fit_whole(size: tuple[float, float], t: float, ext: np.ndarray, centre: np.ndarray, outline: np.ndarray | None,
               free: np.ndarray | None, top_z: float, explains: Callable[..., bool] | None
               ) -> tuple[np.ndarray, float] | None:
    """A top of a whole brick's size: its (centre, heading) refined on the outline (the brick's own edges only when
    part of it is against something higher), or None if the fit turns away from the box or the images disagree."""
    lx, ly = size
    # the brick's own x: its longer side when it has one (the catalog's nx >= ny), else either
    heading = t if (ext[0] >= ext[1]) == (lx >= ly) else t + math.pi / 2
    if outline is not None:
        own = outline if free is None or free.sum() < 12 else outline[free]
        if len(own) >= 12:
            box = heading
            centre, heading = fit_outline(own, centre, heading, lx, ly)
            if _turn(heading, box) > MAX_TURN:
                return None  # the outline is not the box's rectangle: something stands on or beside it
    if explains is not None and not explains(centre, heading, lx, ly, top_z):
        return None  # where the brick would be, the camera sees past it
    return centre, heading


def _fit_partial(xy: np.ndarray, free: np.ndarray, t: float, ext: np.ndarray, start: np.ndarray,
                 types: Mapping[str, tuple[float, float]], top_z: float, explains: Callable[..., bool],
                 size_tol: float, pixel_area: float) -> tuple[str, np.ndarray, float] | None:
    """A partly hidden top: the one type and placement whose rectangle, fitted to the free outline (the brick's own
    edges), has own edges seen across both of its axes, holds every seen point and is explained by the images
    where it is hidden, a quarter of it seen at least. Two types (or two placements) that pass are ambiguous: None,
    not a guess."""
    found: dict[str, tuple[np.ndarray, float]] = {}
    enough: dict[str, bool] = {}
    starts = []
    # how near its edge an outline pixel lies: its centre is up to a pixel inside (the edge pixel behind a step is
    # dropped), plus half a millimetre of noise
    near = math.sqrt(pixel_area) + 0.0005
    # a ragged seen part's smallest box can lie at any heading: its own straight edges give the heading
    t = _edge_heading(free, t)
    lo, hi = _extent(xy, t)
    ext = (hi - lo) / (1.0 - 2 * EDGE_Q[0] / 100.0)
    mid = (lo + hi) / 2
    start = np.array([math.cos(t) * mid[0] - math.sin(t) * mid[1], math.sin(t) * mid[0] + math.cos(t) * mid[1]])
    for name, (lx, ly) in types.items():
        for heading, (ex, ey) in ((t, ext), (t + math.pi / 2, ext[::-1])):
            if ex > lx + size_tol or ey > ly + size_tol or len(free) < 12:
                continue
            # the hidden part lies to one side along each axis: start from each of the four, the seen part in a corner
            du, dv = max(0.0, lx - ex) / 2, max(0.0, ly - ey) / 2
            c, s = math.cos(heading), math.sin(heading)
            for su, sv in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                starts.append((name, lx, ly, heading, start + (c * su * du - s * sv * dv, s * su * du + c * sv * dv)))
    for name, lx, ly, heading, c0 in starts:
        centre, h = fit_outline(free, c0, heading, lx, ly, max_move=0.004)
        # the seen part's own box gives the heading to a degree: a fit turned farther went astray
        if _turn(h, heading) > MAX_TURN:
            continue
        c, s = math.cos(h), math.sin(h)
        d = free - centre
        u, v = np.abs(d[:, 0] * c + d[:, 1] * s), np.abs(-d[:, 0] * s + d[:, 1] * c)
        if np.median(np.abs(_signed_distance(u, v, lx / 2, ly / 2))) > near:
            continue  # its own edges are not where the rectangle's are
        # its own edges seen on both axes, else the fit slides along the one not seen
        on_x = (np.abs(u - lx / 2) < near) & (v < ly / 2 - 0.002)
        on_y = (np.abs(v - ly / 2) < near) & (u < lx / 2 - 0.002)
        if on_x.sum() < 5 or on_y.sum() < 5:
            continue
        dp = xy - centre
        pu, pv = np.abs(dp[:, 0] * c + dp[:, 1] * s), np.abs(-dp[:, 0] * s + dp[:, 1] * c)
        inside = (pu <= lx / 2 + 0.002) & (pv <= ly / 2 + 0.002)
        if inside.mean() < 0.98 or not explains(centre, h, lx, ly, top_z):
            continue
        if name in found and np.hypot(*(found[name][0] - centre)) > 0.002:
            return None  # two placements of one type
        found[name] = (centre, h)
        enough[name] = len(xy) * pixel_area >= MIN_SEEN * lx * ly
    # every type the images allow counts, enough of it seen or not: two are ambiguous
    if len(found) != 1 or not all(enough.values()):
        return None
    name, (centre, h) = next(iter(found.items()))
    return name, centre, h


def fit_outline(outline: np.ndarray, centre: np.ndarray, heading: float, lx: float, ly: float,
                pixel: float | None = None, max_move: float | None = None) -> tuple[np.ndarray, float]:
    """The centre and heading (rad) of an ``lx`` x ``ly`` rectangle whose edges best pass through ``outline`` points.

    A robust least-squares fit (soft-L1 loss, so a stretch of outline cut by an occluder or a stray pixel pulls
    little) of the signed distance of each point to the rectangle's edges, from ``centre`` / ``heading``; the size
    is the catalog's, so a side whose outline is missing does not shift the centre. Outline pixels' centres lie
    half a pixel inside the true edge on average, alike on every side, so the centre is unbiased.

    Returns:
        (centre (2,), heading) refined; the start if the fit does not converge or moves farther than ``max_move``
        (m; default half the short side).
    """
    from scipy.optimize import least_squares

    hx, hy = lx / 2, ly / 2

    def residual(q: np.ndarray) -> np.ndarray:
        c, s = math.cos(q[2]), math.sin(q[2])
        d = outline - q[:2]
        return _signed_distance(np.abs(d[:, 0] * c + d[:, 1] * s), np.abs(-d[:, 0] * s + d[:, 1] * c), hx, hy)

    q0 = np.array([centre[0], centre[1], heading])
    scale = 0.001 if pixel is None else pixel
    try:
        res = least_squares(residual, q0, loss="soft_l1", f_scale=scale, x_scale=[0.001, 0.001, 0.01])
    except (ValueError, np.linalg.LinAlgError):
        return centre, heading
    if not res.success or np.hypot(*(res.x[:2] - q0[:2])) > (min(hx, hy) if max_move is None else max_move):
        return centre, heading
    return res.x[:2], float(res.x[2])


def _face(points: np.ndarray, stud_height: float, sigma: float) -> np.ndarray:
    """The points of a top's face, its height fitted as a mixture: the face at f, the stud tops at f + the stud
    height, both blurred by the depth noise ``sigma``, and a uniform part (stud and side walls, which spread over
    many heights). Started at the densest level near the top; the face points are those more likely on it.

    A mixture, not a mean of a band: the studs' tops are a quarter of a top and sit 4.5 mm up, which at the
    overhead's 1.8 mm noise overlap the face; stud tops nearer than a sensor's minimum range may be missing.
    """
    z = points[:, 2]
    sig = max(sigma, 0.0003)  # the stud mesh's chamfer and the face's own unevenness: not sharper than 0.3 mm
    near = points[z >= float(np.percentile(z, 95.0)) - stud_height - 4 * sig]
    zb = near[:, 2]
    if len(near) < 10:
        return points
    bins = np.arange(zb.min(), zb.max() + sig, sig)
    if len(bins) < 2:
        return near
    hist, edges = np.histogram(zb, bins=bins)
    f = float(edges[int(np.argmax(hist))] + sig / 2)
    span = max(float(zb.max() - zb.min()), 4 * sig)
    w = np.array([0.6, 0.25, 0.15])
    for _ in range(20):
        dens = np.column_stack([w[0] * np.exp(-0.5 * ((zb - f) / sig) ** 2) / sig,
                                w[1] * np.exp(-0.5 * ((zb - f - stud_height) / sig) ** 2) / sig,
                                np.full(len(zb), w[2] * math.sqrt(2 * math.pi) / span)])
        r = dens / np.maximum(dens.sum(1, keepdims=True), 1e-300)
        tot = r[:, 0].sum() + r[:, 1].sum()
        if tot < 1e-9:
            return near
        f = float((r[:, 0] @ zb + r[:, 1] @ (zb - stud_height)) / tot)
        w = r.mean(0)
    face = near[r[:, 0] > 0.5]
    if len(face) < 10:
        return near
    # the face's own points, re-centred on the fitted height (the mean of the points on it is f)
    return face - np.array([0.0, 0.0, float(face[:, 2].mean()) - f])


def model_fit(points: np.ndarray, centre: np.ndarray, heading: float, lx: float, ly: float, top_z: float,
              stud_height: float, pitch: float, stud_radius: float, sigma: float) -> float:
    """The share of a top's points whose height the brick's model explains: a point over a stud (the fitted
    rectangle's stud grid) at the stud top, one clear of every stud at the face, within 3 sigma + 0.5 mm (points on
    a stud's side, or where a stud top is missing, are not judged)."""
    c, s = math.cos(heading), math.sin(heading)
    d = points[:, :2] - centre
    u, v = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
    nx, ny = max(1, round(lx / pitch)), max(1, round(ly / pitch))
    # distance to the nearest stud centre, the grid's (i + 1/2 - n/2) * pitch, clamped to the grid
    iu = np.clip(np.floor(u / pitch + nx / 2), 0, nx - 1)
    iv = np.clip(np.floor(v / pitch + ny / 2), 0, ny - 1)
    ds = np.hypot(u - (iu + 0.5 - nx / 2) * pitch, v - (iv + 0.5 - ny / 2) * pitch)
    z = points[:, 2]
    tol = 3 * sigma + 0.0005
    on_stud = ds < stud_radius - 0.001
    on_face = ds > stud_radius + 0.0015
    ok = (on_stud & (np.abs(z - top_z - stud_height) < tol)) | (on_face & (np.abs(z - top_z) < tol))
    # a stud point at the face height is a stud top out of the sensor's range or hidden: not judged either way
    judged = on_face | (on_stud & (z > top_z + stud_height / 2))
    return float(ok[judged].mean()) if judged.any() else 0.0


def _edge_heading(points: np.ndarray, fallback: float) -> float:
    """The heading (rad, modulo a quarter turn) of the straight edges ``points`` lie on: the mean of four times the
    direction between point pairs 4-10 mm apart (edges of a rectangle are a quarter turn apart, so they agree)."""
    if len(points) < 6:
        return fallback
    d = points[None, :, :] - points[:, None, :]
    dist = np.hypot(d[..., 0], d[..., 1])
    pick = (dist >= 0.004) & (dist <= 0.010)
    if pick.sum() < 10:
        return fallback
    a = 4 * np.arctan2(d[..., 1][pick], d[..., 0][pick])
    return float(np.arctan2(np.sin(a).sum(), np.cos(a).sum()) / 4) % (math.pi / 2)


def _holds(big: tuple[float, float], small: tuple[float, float], tol: float) -> bool:
    """Whether a ``big`` footprint holds a ``small`` one (each side, within ``tol``) and is larger."""
    (bl, bs), (sl, ss) = sorted(big, reverse=True), sorted(small, reverse=True)
    return bl >= sl - tol and bs >= ss - tol and bl * bs > sl * ss + tol * tol


def _turn(a: float, b: float) -> float:
    """The angle (rad) between two headings, modulo a quarter turn."""
    return abs((a - b + math.pi / 4) % (math.pi / 2) - math.pi / 4)


def _signed_distance(u: np.ndarray, v: np.ndarray, hx: float, hy: float) -> np.ndarray:
    """Signed distance (m; < 0 inside) of points at |u|, |v| in a rectangle's frame to its edges (half sizes hx, hy)."""
    ox, oy = u - hx, v - hy
    outside = np.hypot(np.maximum(ox, 0.0), np.maximum(oy, 0.0))
    return np.where((ox > 0) | (oy > 0), outside, np.maximum(ox, oy))


def _tilt(points: np.ndarray) -> float:
    """Angle (deg) of a plane fitted to ``points`` (least squares, by SVD) from horizontal."""
    if len(points) < 3:
        return 0.0
    q = points - points.mean(0)
    normal = np.linalg.svd(q, full_matrices=False)[2][-1]
    return float(math.degrees(math.acos(min(1.0, abs(normal[2])))))
