"""The idealised mocap hand's model (a Franka-Hand-like gripper welded softly to a mocap target), attached to a task's world."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ...model.profile import WorkspaceProfile
from ..world.common import add_class, g6, g6v, import_mujoco, pad_geom
from ..world.params import SimParams
from ..world.scene import Scene

#: Bodies of the idealised hand a brick can touch (the mocap-welded palm and its two fingers).
HAND_BODIES = ("hand", "finger_left", "finger_right")
#: Where the hand starts, from the assembly plate's centre (m; z absolute).
HOME_OFFSET = (0.25, -0.2, 0.35)


def attach_hand(spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
    """Add the hand to a world's spec: mocap target ``hand_target``, weld ``hand_weld``, flange, hand, fingers.

    Also its finger position servos (actuators ``finger_left`` / ``finger_right``, a spring grip of
    ``gripper.finger_kp`` up to twice ``gripper.grip_force``), the wrist sensors ``wrist_force`` /
    ``wrist_torque`` at site ``wrist``, the ``wrist`` camera and the fingers' mutual contact exclude.

    The hand origin is midway between the fingertips, at their lower end. The mocap weld drags a light
    flange; the hand hangs from it through the wrist force/torque sensor (a child body without a joint),
    so the sensor reads what the flange transmits: the hand's weight, a held brick, and every contact on
    the hand or fingers. :class:`.mocap_hand.MocapHand` drives it.
    """
    mj = import_mujoco()
    gp, pg = params.gripper, profile.gripper
    fl, ft, fw = float(gp["finger_length"]), pg.finger_thickness, pg.finger_width
    half = pg.max_opening / 2
    palm = float(gp["palm_height"])
    ap = profile.assembly_plate
    home = g6v(((ap.xmin + ap.xmax) / 2 + HOME_OFFSET[0], (ap.ymin + ap.ymax) / 2 + HOME_OFFSET[1], HOME_OFFSET[2]))
    pad = add_class(spec, "pad", pad_geom(params))
    world = spec.worldbody
    world.add_body(name="hand_target", mocap=True, pos=home)
    flange = world.add_body(name="flange", pos=home, gravcomp=1.0, explicitinertial=True, ipos=[0.0, 0.0, g6(fl + palm)],
                            mass=float(gp["flange_mass"]), inertia=[1e-5] * 3)
    flange.add_freejoint(name="hand")
    hand = flange.add_body(name="hand", gravcomp=1.0, explicitinertial=True, ipos=[0.0, 0.0, g6(fl + palm / 2)],
                           mass=float(gp["hand_mass"]), inertia=[0.003, 0.003, 0.002])
    hand.add_site(name="wrist", pos=[0.0, 0.0, g6(fl + palm)], size=[0.005] * 3)
    hand.add_geom(name="palm", type=mj.mjtGeom.mjGEOM_BOX, pos=[0.0, 0.0, g6(fl + palm / 2)],
                  size=g6v((half + ft, fw, palm / 2)), rgba=[0.92, 0.92, 0.92, 1.0], mass=0.0)
    hand.add_camera(name="wrist", pos=[0.0, g6(-fw - 0.01), g6(fl + palm)], xyaxes=[1.0, 0, 0, 0, 1.0, 0], fovy=70.0)
    for side, sign in (("left", -1), ("right", 1)):
        finger = hand.add_body(name=f"finger_{side}", gravcomp=1.0)
        finger.add_joint(name=f"finger_{side}", type=mj.mjtJoint.mjJNT_SLIDE, axis=[sign, 0.0, 0.0], range=[0.0, g6(half)],
                         damping=float(gp["finger_damping"]), armature=float(gp["finger_armature"]))
        finger.add_geom(pad, name=f"pad_{side}", type=mj.mjtGeom.mjGEOM_BOX, pos=[g6(sign * ft / 2), 0.0, g6(fl / 2)],
                        size=g6v((ft / 2, fw / 2, fl / 2)), mass=float(gp["finger_mass"]))
    spec.add_exclude(bodyname1="finger_left", bodyname2="finger_right")
    # weld data: anchor 0, relative pose all zeros (keep the bodies' pose in the model), torque scale 1
    spec.add_equality(name="hand_weld", type=mj.mjtEq.mjEQ_WELD, objtype=mj.mjtObj.mjOBJ_BODY, name1="hand_target",
                      name2="flange", solref=g6v(gp["weld_solref"]), data=[0.0] * 10 + [1.0, 0.0])
    site = mj.mjtObj.mjOBJ_SITE
    spec.add_sensor(name="wrist_force", type=mj.mjtSensor.mjSENS_FORCE, objtype=site, objname="wrist")
    spec.add_sensor(name="wrist_torque", type=mj.mjtSensor.mjSENS_TORQUE, objtype=site, objname="wrist")
    force = 2 * float(gp["grip_force"])
    for side in ("left", "right"):
        act = spec.add_actuator(name=f"finger_{side}", target=f"finger_{side}", trntype=mj.mjtTrn.mjTRN_JOINT,
                                ctrlrange=[0.0, g6(half)], forcerange=[g6(-force), g6(force)])
        act.set_to_position(kp=float(gp["finger_kp"]))


@dataclass
class HandScene(Scene):
    """A :class:`..world.scene.Scene` whose robot is the idealised mocap hand (:func:`attach_hand`)."""

    @classmethod
    def attach_robot(cls, spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
        """Attach the hand (:func:`attach_hand`)."""
        attach_hand(spec, profile, params)

    def robot_body_ids(self) -> list[int]:
        """Body ids of the hand and its fingers (:data:`HAND_BODIES`)."""
        return [self.model.body(n).id for n in HAND_BODIES]
