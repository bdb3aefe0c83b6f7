"""The episode record a producer hands over: per-frame state, action and camera frames, plus what it came from."""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: The action of every episode: the OSC_POSE delta-pose command at the control rate (robosuite semantics:
#: translation and rotation deltas in [-1, 1], scaled by the controller; gripper -1 open, +1 closed).
ACTION_NAMES = ("dx", "dy", "dz", "dax", "day", "daz", "grip")


@dataclass
class Episode:
    """One demonstration, as a producer returns it.

    Attributes:
        instruction: The language task (LeRobot's ``task`` string), e.g. ``"build the target structure"``.
        state: ``observation.state`` per frame, float32 (T, S).
        state_names: The S names of the state vector.
        action: The action per frame, float32 (T, 7) named :data:`ACTION_NAMES`.
        images: Camera name -> uint8 frames (T, H, W, 3); empty for a state-only episode.
        success: Whether the episode built the target (only successful ones are written).
        task_key: ``tierN/task_NNN`` of the task it ran.
        tier: The task's tier, or None.
        task_sha256: sha256 of the task file's bytes.
        plan: The plan it executed, as plain data (:meth:`wbm_gen.model.plan.Plan.to_dict`), or None.
        detail: Why it failed, or a note (empty when there is nothing to say).
        task_episode: Which episode of its task this is (0, 1, ...); set by :func:`.produce.make_dataset`.
        seed: The episode's seed (:func:`wbm_gen.runtime.seeds.episode_seed`); set by :func:`.produce.make_dataset`.
        final_state: Where the episode left the bricks, a final-state document without timing
            (:meth:`wbm_gen.model.final_state.FinalState.to_dict`), or None (a producer without a simulator).
    """

    instruction: str
    state: np.ndarray
    state_names: tuple[str, ...]
    action: np.ndarray
    images: dict[str, np.ndarray] = field(default_factory=dict)
    success: bool = True
    task_key: str = ""
    tier: int | None = None
    task_sha256: str = ""
    plan: dict[str, Any] | None = None
    detail: str = ""
    task_episode: int = 0
    seed: int | None = None
    final_state: dict[str, Any] | None = None

    @classmethod
    def failure(cls, detail: str, *, task_key: str = "", tier: int | None = None, **meta: Any) -> "Episode":
        """A failed episode with no frames: only why (``detail``) and what it was of."""
        return cls("", np.zeros((0, 0), np.float32), (), np.zeros((0, len(ACTION_NAMES)), np.float32), success=False,
                   task_key=task_key, tier=tier, detail=detail, **meta)

    @property
    def length(self) -> int:
        """Number of frames."""
        return int(np.shape(self.state)[0]) if np.ndim(self.state) else 0

    def problems(self, cameras: tuple[str, ...] = (), size: int | None = None) -> list[str]:
        """What makes this episode unwritable (empty when it is fine): dtypes, shapes, lengths, NaN, cameras.

        Args:
            cameras: The cameras the dataset records; each must be present, and no other.
            size: The image height and width the dataset records, if any.
        """
        out = []
        s, a = np.asarray(self.state), np.asarray(self.action)
        if s.dtype != np.float32 or s.ndim != 2 or s.shape[0] < 1:
            out.append(f"state must be float32 (T, S) with T >= 1, got {s.dtype} {s.shape}")
        elif s.shape[1] != len(self.state_names):
            out.append(f"state has {s.shape[1]} columns but {len(self.state_names)} names")
        if a.dtype != np.float32 or a.shape != (self.length, len(ACTION_NAMES)):
            out.append(f"action must be float32 ({self.length}, {len(ACTION_NAMES)}), got {a.dtype} {a.shape}")
        for name, arr in (("state", s), ("action", a)):
            if arr.dtype.kind == "f" and not np.isfinite(arr).all():
                out.append(f"{name} holds NaN or infinite values")
        if set(self.images) != set(cameras):
            out.append(f"cameras {sorted(self.images)} but the dataset records {sorted(cameras)}")
        for cam, frames in self.images.items():
            f = np.asarray(frames)
            want = (self.length, size, size, 3) if size else (self.length,) + f.shape[1:3] + (3,)
            if f.dtype != np.uint8 or f.ndim != 4 or f.shape != want:
                out.append(f"camera {cam}: frames must be uint8 {want}, got {f.dtype} {f.shape}")
        if not self.instruction:
            out.append("the instruction is empty")
        return out

    def meta(self) -> dict[str, Any]:
        """Everything but the arrays, as plain JSON-able data (the journal and ``meta/wbm_gen`` keep it);
        ``final_state`` only when there is one."""
        out = {"task_key": self.task_key, "tier": self.tier, "task_sha256": self.task_sha256,
               "instruction": self.instruction, "success": bool(self.success), "length": self.length,
               "state_names": list(self.state_names), "cameras": sorted(self.images), "plan": self.plan,
               "detail": self.detail, "task_episode": self.task_episode, "seed": self.seed}
        if self.final_state is not None:
            out["final_state"] = self.final_state
        return out

    def to_bytes(self) -> bytes:
        """The episode as one ``.npz`` (arrays, and the metadata as JSON); :meth:`from_bytes` reads it back."""
        buf = io.BytesIO()
        arrays = {"state": np.asarray(self.state), "action": np.asarray(self.action)}
        arrays.update({f"image.{cam}": np.asarray(v) for cam, v in self.images.items()})
        meta = np.frombuffer(json.dumps(self.meta(), sort_keys=True).encode("utf-8"), dtype=np.uint8)
        np.savez(buf, meta=meta, **arrays)
        return buf.getvalue()

    @classmethod
    def from_bytes(cls, data: bytes) -> "Episode":
        """The episode :meth:`to_bytes` wrote.

        Raises:
            ValueError, KeyError, OSError: ``data`` is not such a file (a corrupt journal entry).
        """
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            meta = json.loads(bytes(z["meta"]).decode("utf-8"))
            images = {cam: z[f"image.{cam}"] for cam in meta["cameras"]}
            return cls(meta["instruction"], z["state"], tuple(meta["state_names"]), z["action"], images,
                       meta["success"], meta["task_key"], meta["tier"], meta["task_sha256"], meta["plan"],
                       meta["detail"], meta["task_episode"], meta["seed"], meta.get("final_state"))
