"""The Stretch 3 as a MuJoCo model, built from the URDF in ``hello-robot-stretch-urdf``.

The URDF (SE3, DW3 wrist, SG3 gripper) is read from the installed package (located with
``importlib.util.find_spec``, nothing of it is imported: its helpers need ``stretch_body``), given
a ``<mujoco><compiler>`` block so the meshes resolve, and compiled through
:class:`mujoco.MjSpec`, which then adds what the URDF lacks:

- the base pose in the world (= trajectory) frame, and a slide joint ``base_translation`` along
  the base's drive axis (a differential drive can move only forward and back in place);
- position actuators on that slide, the lift, the four telescoping arm joints and the wrist
  yaw, pitch and roll (wheels, head and fingers are welded: nothing here moves them);
- gravity compensation on every body, so a position actuator holds its joint without droop;
- no collisions between robot parts (every robot geom has contype = conaffinity = 0), except the
  gripper's geoms, which may touch other bodies added to the world.

The end effector is the URDF's ``link_grasp_center``: the point between the fingertips, 0.23 m
past the gripper body along the gripper's axis. Everything here is I/O-free except
:func:`urdf_path` / :func:`load_spec`, which read the package's files.
"""

from __future__ import annotations

import importlib.util
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bridge_hri.errors import BackendError

URDF_PACKAGE = "stretch_urdf"  # the import name of hello-robot-stretch-urdf
URDF_NAME = "stretch_description_SE3_eoa_wrist_dw3_tool_sg3.urdf"  # standard gripper
EE_BODY = "link_grasp_center"
BASE_BODY = "base_link"
BASE_JOINT = "base_translation"
ARM_JOINTS = ("joint_arm_l3", "joint_arm_l2", "joint_arm_l1", "joint_arm_l0")  # 0.13 m each
WRIST_JOINTS = ("joint_wrist_yaw", "joint_wrist_pitch", "joint_wrist_roll")
WELDED = ("joint_right_wheel", "joint_left_wheel", "joint_head_pan", "joint_head_tilt",
          "joint_gripper_finger_right", "joint_gripper_finger_left")
GRIPPER_BODIES = ("link_gripper_s3_body", "link_gripper_finger_right",
                  "link_gripper_finger_left", "link_gripper_fingertip_right",
                  "link_gripper_fingertip_left")
BASE_TRAVEL = 0.5  # [m] base_translation range is [-BASE_TRAVEL, BASE_TRAVEL]
TIMESTEP = 0.002  # [s] physics step


@dataclass(frozen=True)
class BasePose:
    """Where the Stretch base stands in the trajectory frame (x forward, y left, z up).

    The arm extends toward the base's -y (its right side), so ``yaw = +pi/2`` (base forward
    along +y) points the arm along +x, toward the person. The default puts the retracted
    gripper's tool point at x = 0.285 m (y = base y - 0.021 m + the base slide) and lets the
    0.52 m telescoping arm reach x = 0.805 m; the lift covers z = 0.11-1.21 m (1.25 m with the
    wrist pitched up) and the base slides +-0.5 m along y (its drive axis) across the body. The
    built-in scenarios (x 0.30-0.74, y -0.30-0.26, z 0.72-1.24) are all inside that box.
    """

    x: float = -0.13  # [m] base_link origin
    y: float = -0.07  # [m]
    yaw: float = math.pi / 2  # [rad] about +z; 0 = base forward along +x

    def __post_init__(self) -> None:
        for name in ("x", "y", "yaw"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"BasePose.{name} must be finite, got {getattr(self, name)}")


@dataclass(frozen=True)
class Gains:
    """Position-servo tuning: every joint gets the same bandwidth, its stiffness scaled by its
    own inertia (kp = M_jj omega^2, kv = 2 zeta M_jj omega), so all joints lag a moving target
    alike and the tool point follows a smoothed copy of the target's path; with zeta >= 1 that
    copy is never faster than the target (no overshoot)."""

    omega: float = 80.0  # [rad/s] servo bandwidth; lag behind a target at speed v: 2 zeta v/omega
    zeta: float = 1.3  # damping ratio (> 1: overdamped, covers the joints' inertial coupling)
    armature_slide: float = 2.0  # [kg] reflected drive inertia of base, lift and arm
    armature_wrist: float = 0.02  # [kg m^2] of the wrist joints

    def __post_init__(self) -> None:
        if not (math.isfinite(self.omega) and 0 < self.omega * TIMESTEP < 0.5):
            raise ValueError(f"Gains.omega must be in (0, {0.5 / TIMESTEP}) rad/s, "
                             f"got {self.omega}")
        if not (math.isfinite(self.zeta) and self.zeta > 0):
            raise ValueError(f"Gains.zeta must be > 0, got {self.zeta}")


def urdf_path() -> Path:
    """The Stretch 3 URDF inside the installed package; BackendError when it is not there."""
    spec = importlib.util.find_spec(URDF_PACKAGE)
    if spec is None or not spec.submodule_search_locations:
        raise BackendError("the mujoco robot needs hello-robot-stretch-urdf: "
                           "pip install 'bridge-hri[sim]'")
    path = Path(next(iter(spec.submodule_search_locations))) / "SE3" / URDF_NAME
    if not path.is_file():
        raise BackendError(f"{path} is missing from hello-robot-stretch-urdf")
    return path


def mujoco_urdf_text(path: Path) -> str:
    """The URDF text with a compiler block (meshes relative to the URDF) and welded joints."""
    text = path.read_text(encoding="utf-8")
    block = (f'<mujoco><compiler meshdir="{path.parent}" strippath="false" fusestatic="false" '
             'discardvisual="true"/></mujoco>')
    text, n = re.subn(r"(<robot\b[^>]*>)", lambda m: m.group(1) + block, text, count=1)
    if n != 1:
        raise BackendError(f"{path}: no <robot> element")
    for joint in WELDED:
        text = re.sub(rf'(<joint\s+name="{joint}"\s+type=")\w+(")', r"\1fixed\2", text)
    return text


def load_spec(base: BasePose, gains: Gains) -> Any:
    """The full MjSpec (reads the URDF and its meshes); compile it with ``spec.compile()``."""
    import mujoco

    spec = mujoco.MjSpec.from_string(mujoco_urdf_text(urdf_path()))
    spec.option.timestep = TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    root = spec.body(BASE_BODY)
    root.pos = [base.x, base.y, 0.0]
    root.quat = [math.cos(base.yaw / 2), 0.0, 0.0, math.sin(base.yaw / 2)]
    root.add_joint(name=BASE_JOINT, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1.0, 0.0, 0.0],
                   range=[-BASE_TRAVEL, BASE_TRAVEL])
    gripper = set(GRIPPER_BODIES)
    for body in spec.bodies:
        body.gravcomp = 1.0
        for geom in body.geoms:
            if body.name not in gripper:
                geom.contype = 0
                geom.conaffinity = 0
            else:  # touches the world's bodies (type 2), never the robot's own parts
                geom.contype = 1
                geom.conaffinity = 0
    for joint in spec.joints:
        if joint.type == mujoco.mjtJoint.mjJNT_SLIDE:
            joint.armature = gains.armature_slide
        else:
            joint.armature = gains.armature_wrist
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        act = spec.add_actuator(name=f"act_{joint.name}", target=joint.name,
                                trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=1.0, kv=0.0)  # tuned per joint by tune_gains()
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = joint.range
    return spec


def tune_gains(model: Any, data: Any, gains: Gains) -> None:
    """Set each position actuator's kp and kv from its joint's inertia at ``data``'s posture."""
    import mujoco
    import numpy as np

    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    try:  # mujoco >= 4: (m, d, dst)
        mujoco.mj_fullM(model, data, full)
    except TypeError:  # mujoco 3: (m, dst, qM)
        mujoco.mj_fullM(model, full, data.qM)
    for a in range(model.nu):
        dof = int(model.jnt_dofadr[model.actuator_trnid[a, 0]])
        inertia = float(full[dof, dof])
        kp = inertia * gains.omega**2
        kv = 2.0 * gains.zeta * inertia * gains.omega
        model.actuator_gainprm[a, 0] = kp
        model.actuator_biasprm[a, 1] = -kp
        model.actuator_biasprm[a, 2] = -kv


SKIN_SOLREF = (0.02, 1.0)  # [s], damping ratio: a soft contact (the skin gives a few mm)


def add_body(spec: Any, segments: list[tuple[Any, Any]], points: Any, radius: float) -> int:
    """Add the person as static capsules (one per limb segment) and spheres (one per landmark)
    of ``radius`` [m] that only the gripper touches; returns how many geoms were added."""
    import mujoco

    if not radius > 0:
        raise ValueError(f"body radius must be > 0, got {radius}")
    world = spec.worldbody
    n = 0
    for a, b in segments:
        g = world.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[radius, 0.0, 0.0])
        g.fromto = [*map(float, a), *map(float, b)]
        n += 1
    for p in points:
        world.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[radius, 0.0, 0.0],
                       pos=[float(v) for v in p])
        n += 1
    for g in world.geoms:
        g.contype, g.conaffinity = 0, 1
        g.solref = list(SKIN_SOLREF)
        g.rgba = [0.9, 0.7, 0.6, 1.0]
    return n
