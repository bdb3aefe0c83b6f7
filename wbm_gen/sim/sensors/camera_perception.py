"""Camera perception: brick poses estimated from rendered RGB-D images of an overhead and a wrist camera."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.optimize import linear_sum_assignment

from ...model.errors import UsageError
from ...scoring.pose import symmetry, wrap
from ..world.bricks import COLORS, GREY
from ..world.compose import spawned_bricks
from .brick_fit import Detection, fit_top
from .cameras import RGBD_OVERHEAD, CameraRenderer
from .perception import CAMERA, Observed, Perception, PerceptionSpec
from .rgbd import (CalibrationError, DepthSensor, back_project, overhead_sensor, project, sensor_depth, to_world,
                   wrist_sensor)
from .segment import colour_hues, colour_masks, top_segments

COLOUR, IDEAL = "colour", "ideal"
#: The wrist cameras a scene may have, in the order looked for: the Panda's policy camera, the hand robot's.
WRIST_CAMERAS = ("eye_in_hand", "wrist")
#: Two detections of one type and colour closer than this (m, in the plane) from two cameras are one brick.
SAME_BRICK = 0.02


@dataclass(frozen=True)
class CameraSettings:
    """How the camera perception sees.

    Attributes:
        sensor: The overhead sensor; None: the D415 of ``sim.yaml``'s ``perception`` section.
        calibration_mm, calibration_deg: Size of each camera's pose calibration error, drawn once per episode
            (None: ``perception.calibration_mm`` / ``calibration_deg``; 0 for a perfectly calibrated camera).
        segmentation: ``colour`` (hue, saturation and height above the support from the images) or ``ideal``
            (MuJoCo's segmentation buffer names each pixel's brick: an upper bound, said so by :meth:`describe`).
        wrist: Also look through the scene's wrist camera (``eye_in_hand`` or ``wrist``) when it has one.
        noise: Apply the sensor's depth noise, edge dropout and quantisation (False: the rendered depth as it is).
        diagnostics: Record each observation's errors against the simulator's truth in ``diagnostics``.
    """

    sensor: DepthSensor | None = None
    calibration_mm: float | None = None
    calibration_deg: float | None = None
    segmentation: str = COLOUR
    wrist: bool = True
    noise: bool = True
    diagnostics: bool = True


class CameraPerception(Perception):
    """Brick poses estimated from the overhead RGB-D camera :data:`~.cameras.RGBD_OVERHEAD` (and the wrist camera).

    Each observation renders the cameras through MuJoCo (the sensor), turns the true depth into the sensor's
    (:func:`.rgbd.sensor_depth`), back-projects it through the camera pose it believes in (the true one moved by a
    calibration error drawn once), segments bricks by colour and height, fits each brick's footprint to its top
    (:func:`.brick_fit.fit_top`; tops from :mod:`.segment`) and names the fits by type and colour, identical bricks by nearest match to the last
    estimate of each name. A brick not found (hidden, too few pixels, no footprint fits) is left out of the result.
    The estimate reads no brick pose from the simulator; :meth:`_diagnostic_truth` does, for ``diagnostics`` only.

    Args:
        scene: A scene built with the overhead camera (``edit=`` :func:`.cameras.add_perception_camera`).
        rng: The numpy Generator of every draw (calibration errors, then depth noise per observation).
        settings: :class:`CameraSettings`.

    Raises:
        UsageError: the scene has no overhead camera, or an unknown segmentation.
    """

    name = CAMERA

    def __init__(self, scene, rng: np.random.Generator, settings: CameraSettings = CameraSettings()):
        super().__init__(scene)
        if settings.segmentation not in (COLOUR, IDEAL):
            raise UsageError(f"segmentation must be {COLOUR!r} or {IDEAL!r}, not {settings.segmentation!r}")
        model = scene.model
        if _camera_id(model, RGBD_OVERHEAD) < 0:
            raise UsageError(f"the scene has no {RGBD_OVERHEAD!r} camera",
                             hint="build it with edit=lambda spec: add_perception_camera(spec, profile)")
        self.rng, self.settings = rng, settings
        pp = self._pp = scene.params.perception_params
        mm = pp.calibration_mm if settings.calibration_mm is None else settings.calibration_mm
        deg = pp.calibration_deg if settings.calibration_deg is None else settings.calibration_deg
        self.calibration_mm, self.calibration_deg = float(mm), float(deg)
        self.sensors: dict[str, DepthSensor] = {RGBD_OVERHEAD: settings.sensor or overhead_sensor(pp)}
        wrist = next((c for c in WRIST_CAMERAS if _camera_id(model, c) >= 0), None) if settings.wrist else None
        if wrist is not None:
            self.sensors[wrist] = wrist_sensor(pp, float(model.cam_fovy[_camera_id(model, wrist)]))
        self.calibration = {c: CalibrationError.draw(rng, mm, deg) for c in self.sensors}
        prof = scene.profile
        self._bricks = {b.name: b for b in spawned_bricks(scene.task, scene.spawn)}
        self._types = {t: (bt.studs[0] * prof.stud_pitch - prof.body_gap, bt.studs[1] * prof.stud_pitch - prof.body_gap)
                       for t, bt in prof.brick_types.items()}
        self._hues = colour_hues({c: COLORS.get(c, GREY) for c in sorted({b.color for b in self._bricks.values()})})
        # one renderer (GL context, uploaded meshes) per picture size, shared by the cameras of that size
        sizes = {(s.width, s.height): CameraRenderer(s.width, s.height) for s in self.sensors.values()}
        self._renderers = {c: sizes[(s.width, s.height)] for c, s in self.sensors.items()}
        self._last: dict[str, Observed] = {}
        #: Each name's confidence (0..1) at its latest estimate.
        self.confidence: dict[str, float] = {}
        #: Diagnostics only (never used to decide): per observation and brick, the error against the simulator.
        self.diagnostics: list[dict] = []
        #: Wall time (s) of each observation's estimate (rendering included), diagnostics excluded.
        self.seconds: list[float] = []

    def _estimate(self, names: list[str]) -> dict[str, Observed]:
        """Every brick found in new images, named; ``names``' ones returned (an unseen one is absent).

        :class:`.perception.Perception`'s ``observe`` checks the names, counts the look, calls this, then
        :meth:`_diagnose`.
        """
        t0 = time.perf_counter()
        found = self._assign(self._merge([d for cam in self.sensors for d in self._detect(cam)]))
        self._last.update(found)
        self.seconds.append(time.perf_counter() - t0)
        self._look = (found, list(names))
        return {n: found[n] for n in names if n in found}

    # ---- the estimate: images in, detections out (no simulator pose read) ----

    def _detect(self, cam: str) -> list[Detection]:
        """The bricks one camera sees, in the world frame it believes in."""
        sensor, scene = self.sensors[cam], self._scene
        ideal = self.settings.segmentation == IDEAL
        img = self._renderers[cam].images(scene.model, scene.data, (cam,), depth=True, segmentation=ideal)
        true = img[f"{cam}_depth"][..., 0]
        depth = sensor_depth(true, sensor, self.rng) if self.settings.noise else true.astype(np.float32)
        k = sensor.intrinsics
        pos, mat = self.calibration[cam].believed(*self._camera_pose(cam))
        cam_pts, rc = back_project(depth, k)
        seen = np.where(depth > 0, depth, np.nan)  # the depth image, NaN where invalid
        world = np.full((k.height, k.width, 3), np.nan)
        world[rc[:, 0], rc[:, 1]] = to_world(cam_pts, pos, mat)
        prof = scene.profile
        above = world[..., 2] - self._support(world[..., 0], world[..., 1]) >= self._pp.above_support
        if ideal:
            masks = self._ideal_masks(img[f"{cam}_segmentation"][..., 0])
        else:
            masks = colour_masks(img[f"{cam}_image"], self._hues, self._pp.min_saturation, self._pp.hue_tolerance,
                                 where=above)
        out = []
        overhead = cam == RGBD_OVERHEAD
        for colour, mask in masks.items():
            # the types a brick of this colour can be: the task's bricks of it
            cands = {b.type: self._types[b.type] for b in self._bricks.values() if b.color == colour}
            for top in top_segments(world, mask & above, self._pp.min_pixels, prof.stud_height, prof.layer_height):
                pts = world[top]
                dist = float(np.linalg.norm(pos - pts.mean(0)))
                rim, free, cut = _rim(top, seen)
                # a brick partly hidden behind another is inferred from the overhead only (straight down, nearer is
                # higher; the wrist camera, close and at a slant, sees side walls that pass for tops); one cut by the
                # frame or a blind patch (the held brick under the palm) from either
                partial = overhead or not cut
                d = fit_top(pts, cands, colour, prof.layer_height, prof.stud_height, (dist / k.fx) ** 2,
                            outline=world[rim][:, :2], free=free, studs=(prof.stud_pitch, prof.stud_radius),
                            explains=(lambda *rect, top=top, mask=mask: _explains(rect, top, mask, seen, pos, mat, k))
                            if partial else None,
                            depth_sigma=math.hypot(float(sensor.depth_sigma(dist)), sensor.depth_unit / math.sqrt(12)))
                if d is not None:
                    out.append(d)
        return out

    def _camera_pose(self, cam: str) -> tuple[np.ndarray, np.ndarray]:
        """A camera's true pose: the overhead's fixed mount; the wrist's stands for the arm's forward kinematics."""
        i = _camera_id(self._scene.model, cam)
        return self._scene.data.cam_xpos[i].copy(), self._scene.data.cam_xmat[i].reshape(3, 3).copy()

    def _support(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Height (m) of the fixed surface under each (x, y): a pick plate, the assembly plate or the table."""
        prof = self._scene.profile
        z = np.full(np.shape(x), prof.assembly_z - float(self._scene.params.plate["thickness"]))
        ap = prof.assembly_plate
        with np.errstate(invalid="ignore"):
            z[(x >= ap.xmin) & (x <= ap.xmax) & (y >= ap.ymin) & (y <= ap.ymax)] = prof.assembly_z
            for pl in prof.pick_plates:
                z[(x >= pl.xmin) & (x <= pl.xmax) & (y >= pl.ymin) & (y <= pl.ymax)] = prof.pick_z
        return z

    def _ideal_masks(self, seg: np.ndarray) -> dict[str, np.ndarray]:
        """``ideal`` segmentation: per colour, the pixels MuJoCo's segmentation buffer puts on a brick of that colour."""
        m = self._scene.model
        owner = np.full(m.ngeom, "", dtype=object)
        ids = {int(m.body(f"brick:{n}").id): b.color for n, b in self._bricks.items()}
        for g in range(m.ngeom):
            owner[g] = ids.get(int(m.geom_bodyid[g]), "")
        lab = np.where(seg >= 0, owner[np.clip(seg, 0, m.ngeom - 1)], "")
        return {c: lab == c for c in self._hues}

    def _merge(self, dets: list[Detection]) -> list[Detection]:
        """One detection per brick: of two of one type and colour within :data:`SAME_BRICK`, the one of the most
        confidence per spread (a camera near the brick sees it sharper: the wrist's a held brick, the overhead's a
        brick on the plates beyond the wrist camera's best range)."""
        out: list[Detection] = []
        for d in sorted(dets, key=lambda d: -d.confidence / max(d.spread, 1e-6)):
            if not any(o.type == d.type and o.color == d.color and np.hypot(*(o.pos[:2] - d.pos[:2])) < SAME_BRICK
                       for o in out):
                out.append(d)
        return out

    def _assign(self, dets: list[Detection]) -> dict[str, Observed]:
        """Name detections: by type and colour, identical bricks by least total distance to each name's last estimate
        (a name never estimated yet costs more than any distance, and takes detections in x, y order)."""
        out: dict[str, Observed] = {}
        groups: dict[tuple[str, str], list[str]] = {}
        for n, b in self._bricks.items():
            groups.setdefault((b.type, b.color), []).append(n)
        for (typ, colour), names in groups.items():
            mine = sorted((d for d in dets if d.type == typ and d.color == colour),
                          key=lambda d: (round(float(d.pos[0]), 3), round(float(d.pos[1]), 3)))
            if not mine:
                continue
            cost = np.empty((len(names), len(mine)))
            for i, n in enumerate(names):
                last = self._last.get(n)
                for j, d in enumerate(mine):
                    cost[i, j] = (float(np.linalg.norm(last.pos - d.pos)) if last is not None
                                  else 100.0 + 1e-3 * abs(i - j))
            sym = symmetry(typ, self._scene.profile)
            for i, j in zip(*linear_sum_assignment(cost)):
                d, n = mine[j], names[i]
                yaw = d.yaw
                if n in self._last:  # the symmetric equivalent nearest the last estimate: no jump by a period
                    yaw = self._last[n].yaw + wrap(d.yaw - self._last[n].yaw, sym)
                out[n] = Observed(d.pos, float(yaw), d.tilt, d.confidence)
                self.confidence[n] = d.confidence
        return out

    # ---- diagnostics only ----

    def _diagnostic_truth(self) -> dict[str, tuple[np.ndarray, float]]:
        """DIAGNOSTICS ONLY: the simulator's (position, yaw) of every brick; never used by the estimate."""
        from ...model.rotation import yaw_of_quat

        out = {}
        for n in self._bricks:
            p, q = self._scene.brick_pose(n)
            out[n] = (np.asarray(p, float), float(yaw_of_quat(q)))
        return out

    def _diagnose(self, seen: dict[str, Observed]) -> None:
        """DIAGNOSTICS ONLY (with ``settings.diagnostics``): each asked-for brick's error against the truth, in
        ``diagnostics`` and (planar m, yaw deg) in ``errors``; identical bricks matched as the scorer matches them
        (least total distance), a brick not found recorded as not seen."""
        if not self.settings.diagnostics:
            return
        found, want = self._look
        asked = set(want)
        for r in self._record(found):
            if r["brick"] in asked:
                self.diagnostics.append(r)
                if r["seen"]:
                    self.errors.append((r["planar_mm"] / 1000.0, r["yaw_deg"]))

    def _record(self, found: dict[str, Observed]) -> list[dict]:
        """Per brick, the error of this observation against the truth (see :meth:`_diagnose`)."""
        out: list[dict] = []
        truth = self._diagnostic_truth()
        groups: dict[tuple[str, str], list[str]] = {}
        for n, b in self._bricks.items():
            groups.setdefault((b.type, b.color), []).append(n)
        for (typ, _), names in groups.items():
            seen = [n for n in names if n in found]
            sym = symmetry(typ, self._scene.profile)
            for n in names:
                if n not in found:
                    out.append({"observation": self.count, "brick": n, "seen": False})
            if not seen:
                continue
            # in 3-D: the bricks of a stack share their x, y
            cost = np.array([[float(np.linalg.norm(found[a].pos - truth[t][0])) for t in names] for a in seen])
            for i, j in zip(*linear_sum_assignment(cost)):
                a, t = seen[i], names[j]
                e = found[a].pos - truth[t][0]
                out.append({
                    "observation": self.count, "brick": a, "seen": True, "matched": t,
                    "planar_mm": float(math.hypot(e[0], e[1]) * 1000), "z_mm": float(e[2] * 1000),
                    "yaw_deg": abs(float(wrap(found[a].yaw - truth[t][1], sym))),
                    "confidence": self.confidence.get(a, 0.0)})
        return out

    def describe(self) -> dict:
        s = self.settings
        cams = ", ".join(f"{c} ({v.name})" for c, v in self.sensors.items())
        seg = ("ideal: MuJoCo's segmentation buffer names the brick pixels (an upper bound, not a real sensor)"
               if s.segmentation == IDEAL else "colour: hue, saturation and height above the support")
        return {**PerceptionSpec(CAMERA).to_dict(), "cameras": list(self.sensors), "segmentation": s.segmentation,
                "calibration_mm": self.calibration_mm, "calibration_deg": self.calibration_deg,
                "depth_noise": s.noise,
                "note": f"camera: brick poses fitted to rendered RGB-D images of {cams}; segmentation {seg}; "
                        f"camera poses off by {self.calibration_mm:g} mm / {self.calibration_deg:g} deg"}

    def close(self) -> None:
        """Free the renderers."""
        for r in {id(r): r for r in self._renderers.values()}.values():
            r.close()


def _camera_id(model, name: str) -> int:
    """A camera's id in ``model``, -1 if it has none of that name."""
    from ..world.common import import_mujoco

    return int(import_mujoco().mj_name2id(model, import_mujoco().mjtObj.mjOBJ_CAMERA, name))


def _rim(top: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """The outer edge pixels of a top's (H, W) mask (holes filled first: the studs' shadows are not its edge), and
    per edge pixel whether it is the brick's own edge: nothing nearer the camera than its studs within 3 pixels, no
    wide patch without depth within 4, not the image's border (an occluder on it, beside it or over it, or the
    frame's edge, cuts it there: that edge is not the brick's).

    Args:
        top: (H, W) bool pixels of the top.
        depth: (H, W) depth along the optical axis (m), NaN where invalid.

    Returns:
        The rim mask, its pixels' own-edge flags, and whether a seen surface nearer the camera (a brick, not the
        frame's edge or a blind patch) cuts it.
    """
    out = np.zeros_like(top)
    sl = ndimage.find_objects(top.astype(np.int8))[0]
    # a margin around the top: the erosion sees the background, the occluder search 3 pixels out
    sl = tuple(slice(max(0, s.start - 4), s.stop + 4) for s in sl)
    t, dd = top[sl], depth[sl]
    filled = ndimage.binary_fill_holes(t)
    rim = t & filled & ~ndimage.binary_erosion(filled, border_value=0)
    out[sl] = rim
    level = float(np.median(dd[t]))
    other = np.where(np.isfinite(dd) & ~t, dd, np.inf)
    nearer = ndimage.minimum_filter(other, size=7, mode="constant", cval=np.inf) < level - 0.006
    by_surface = bool(nearer[rim].any())
    # no depth over a wide patch is an occluder too (nearer than the sensor's range: the robot close to the camera);
    # the one-pixel dropout along every depth step is not
    blind = ndimage.binary_erosion(~np.isfinite(dd) & ~t, np.ones((3, 3)), border_value=0)
    nearer |= ndimage.binary_dilation(blind, np.ones((9, 9)))
    edge = np.zeros(top.shape, bool)
    edge[:2, :] = edge[-2:, :] = edge[:, :2] = edge[:, -2:] = True
    nearer |= edge[sl]
    return out, ~nearer[rim], by_surface


def _explains(rect: tuple, top: np.ndarray, colour: np.ndarray, depth: np.ndarray, pos: np.ndarray, mat: np.ndarray,
              k) -> bool:
    """Whether a whole brick footprint ``rect`` = (centre, heading, lx, ly, top_z) agrees with the image: each point
    of its top (a 2 mm grid, 2 mm inside its edges) is seen on this top, or on its colour at its depth (another
    seen part of it), or hidden behind something nearer the camera, or in invalid depth or out of the frame; at most
    5 % show anything else (where the brick would be, the camera sees past it, or another brick at its depth)."""
    centre, heading, lx, ly, top_z = rect
    u, v = np.meshgrid(np.arange(-lx / 2 + 0.002, lx / 2 - 0.0019, 0.002),
                       np.arange(-ly / 2 + 0.002, ly / 2 - 0.0019, 0.002))
    c, s = math.cos(heading), math.sin(heading)
    world = np.column_stack([centre[0] + c * u.ravel() - s * v.ravel(), centre[1] + s * u.ravel() + c * v.ravel(),
                             np.full(u.size, top_z)])
    uv, want = project((world - pos) @ np.asarray(mat).reshape(3, 3), k)
    cols, rows = np.floor(uv[:, 0]).astype(int), np.floor(uv[:, 1]).astype(int)
    inside = (want > 0) & (cols >= 0) & (cols < k.width) & (rows >= 0) & (rows < k.height)
    rows, cols, want = rows[inside], cols[inside], want[inside]
    seen = depth[rows, cols]
    with np.errstate(invalid="ignore"):
        ok = (top[rows, cols] | ~np.isfinite(seen) | (seen < want - 0.005)
              | (colour[rows, cols] & (np.abs(seen - want) <= 0.005)))
    return bool(ok.mean() >= 0.95) if len(ok) else False


def make_camera_perception(scene, rng: np.random.Generator, spec: PerceptionSpec | None = None,
                           settings: CameraSettings | None = None) -> CameraPerception:
    """The ``camera`` perception of :func:`.perception.make_perception`: :class:`CameraPerception` with
    ``settings`` (default :class:`CameraSettings`'s: ``sim.yaml``'s sensors and calibration error).

    Args:
        scene: A scene built with the overhead camera (:func:`.cameras.add_perception_camera` as its ``edit``).
        rng: The episode's perception stream.
        spec: The perception spec (kind ``camera``; it carries no error model: the camera's errors are its own).

    Raises:
        UsageError: the spec is not a camera one, or as :class:`CameraPerception`.
    """
    if spec is not None and spec.kind != CAMERA:
        raise UsageError(f"a {spec.kind} spec does not make the camera perception")
    return CameraPerception(scene, rng, settings or CameraSettings())
