"""A simulated Stretch 3 in MuJoCo that tracks the executor's Cartesian setpoints.

Frame: a :class:`~bridge_hri.robots.base.Setpoint`'s ``x`` is in the trajectory frame (x forward
from the robot toward the person, y left, z up, metres), which is also MuJoCo's world frame. The
Stretch base stands at a :class:`~bridge_hri.robots.stretch_model.BasePose` in it (default
x = -0.13 m, y = -0.07 m, yaw = +90 deg, so the sideways arm points along +x). The end effector
is ``link_grasp_center``, the point between the SG3 fingertips (0.23 m past the gripper body):
``state().x`` is that point, with no further offset.

Control (what a position-controlled Stretch does with a Cartesian goal): the robot keeps a
reference point that moves toward the latest setpoint at no more than ``v_max``; every
``ik_period`` of simulated time a damped-least-squares step on ``mj_jacBody`` (a few iterations,
joint limits clamped) turns the reference into joint targets for the position actuators, and the
physics runs. The IK variables are the base slide along its drive axis, the lift, the arm
extension (split evenly over the four telescoping joints, as the real single drive does) and wrist
yaw and pitch, which are weighted low and pulled back to zero so the gripper keeps pointing along
+x unless the Cartesian joints hit a limit. Roll stays at zero (it does not move the tool point).

Time is the injected clock, as in :class:`~bridge_hri.robots.sim.SimRobot`: each state() or
command() simulates the time elapsed since the last call (at most ``MAX_CATCHUP_S``; beyond that
the arm is at rest and the rest is skipped), so a fake clock gives a deterministic robot.

Force: with ``body_radius`` set, the scene's body is in the world as soft capsules along the
limbs and spheres at the landmarks (:func:`~bridge_hri.robots.stretch_model.add_body`), and the
force is the summed normal force of MuJoCo's contacts between them and the gripper. Without it
(the default: the trajectories run a few cm above the limb axes, and a position-controlled tool
pushed into a rigid limb would read hundreds of newtons) the force is the commanded force when
the tool is within ``contact_distance`` of the body, using the kinematic sim's body model
(:func:`bridge_hri.robots.sim.distance_to_body`).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from bridge_hri.errors import BackendError
from bridge_hri.landmarks import Landmarks
from bridge_hri.robots import stretch_model as sm
from bridge_hri.robots.base import RobotBase, RobotState, Setpoint
from bridge_hri.robots.sim import CONTACT_DISTANCE, V_MAX, body_segments, distance_to_body
from bridge_hri.trajectory import FloatArray

IK_PERIOD = 0.01  # [s] simulated time between IK updates (100 Hz inner loop)
IK_ITERS = 6  # DLS iterations per update (the reference moves <= 1 mm between updates)
IK_DAMPING = 0.02  # [m] lambda of the damped least squares
IK_TOL = 1e-5  # [m] stop iterating below this residual
WRIST_WEIGHT = 0.15  # relative joint-space weight of wrist yaw/pitch (low: Cartesian joints first)
POSTURE_GAIN = 0.2  # fraction of the wrist's offset from zero removed per iteration (null space)
DEFAULT_PERIOD_S = 0.02  # [s] command period assumed until two commands have arrived (50 Hz)
MAX_PERIOD_S = 0.1  # [s] a longer gap between commands is not a command period
MAX_CATCHUP_S = 2.0  # [s] longest simulated interval per call; older time is skipped at rest
REACH_TOL = 0.01  # [m] connect() fails when home is farther than this from what IK reaches
# Starting posture when there is no home: base centred, lift 0.8 m, arm 0.2 m, wrist straight.
REST = {"base_translation": 0.0, "joint_lift": 0.8, "arm": 0.2}


def _require_mujoco() -> Any:
    try:
        import mujoco
    except ImportError as e:
        raise BackendError("the mujoco robot needs mujoco: pip install 'bridge-hri[sim]'") from e
    return mujoco


class MujocoStretch(RobotBase):
    """Stretch 3 in MuJoCo behind the Robot protocol; see the module docstring."""

    name = "mujoco"

    def __init__(
        self,
        *,
        home: FloatArray | None = None,  # (3,) starting tool position [m]; REST posture if None
        landmarks: Landmarks | None = None,  # body landmarks for the force estimate
        v_max: float = V_MAX,  # tool speed limit [m/s]
        contact_distance: float = CONTACT_DISTANCE,  # [m] on-the-skin distance (as in sim)
        base: sm.BasePose | None = None,  # where the base stands in the trajectory frame
        gains: sm.Gains | None = None,  # actuator gains
        ik_period: float = IK_PERIOD,  # [s] simulated time between IK updates
        body_radius: float | None = None,  # [m] add the body as geoms the gripper touches
        clock: Callable[[], float] = time.perf_counter,  # [s]
    ) -> None:
        if not (np.isfinite(v_max) and v_max > 0):
            raise ValueError(f"v_max must be > 0, got {v_max}")
        if not (np.isfinite(ik_period) and ik_period >= sm.TIMESTEP):
            raise ValueError(f"ik_period must be >= {sm.TIMESTEP} s, got {ik_period}")
        self._home = None if home is None else np.array(home, dtype=np.float64).reshape(3)
        if self._home is not None and not np.isfinite(self._home).all():
            raise ValueError(f"home must be 3 finite numbers, got {home!r}")
        self.landmarks = landmarks or Landmarks.empty()
        self.v_max = float(v_max)
        self.contact_distance = float(contact_distance)
        self.base = base or sm.BasePose()
        self.gains = gains or sm.Gains()
        self.ik_period = float(ik_period)
        if body_radius is not None and not (np.isfinite(body_radius) and body_radius > 0):
            raise ValueError(f"body_radius must be > 0, got {body_radius}")
        self.body_radius = None if body_radius is None else float(body_radius)
        self._clock = clock
        self._segments = body_segments(self.landmarks)
        self._lock = threading.RLock()
        self._target: Setpoint | None = None
        self._stopped = False
        self._t: float | None = None
        self._mj: Any = None
        self.model: Any = None  # mujoco.MjModel once connected
        self.data: Any = None  # mujoco.MjData of the simulation
        self._ik: Any = None  # mujoco.MjData used only for IK (kinematics of the command)
        self._ref_speed = self.v_max  # [m/s] speed of the reference toward the target
        self._period = DEFAULT_PERIOD_S  # [s] estimated time between commands
        self._last_cmd: float | None = None
        self.commands = 0  # setpoints received
        self.steps = 0  # physics steps simulated

    # model -------------------------------------------------------------------------------------
    def connect(self) -> None:
        mj = _require_mujoco()
        spec = sm.load_spec(self.base, self.gains)
        if self.body_radius is not None:
            sm.add_body(spec, self._segments, self.landmarks.positions, self.body_radius)
        model = spec.compile()
        if model.nq != model.nv or model.nq != model.njnt:
            raise BackendError("the Stretch model must have only hinge and slide joints")
        with self._lock:
            self._mj, self.model = mj, model
            self.data, self._ik = mj.MjData(model), mj.MjData(model)
            self._ee = model.body(sm.EE_BODY).id
            self._qadr = {model.joint(j).name: int(model.jnt_qposadr[j]) for j in range(model.njnt)}
            self._act = {model.joint(int(model.actuator_trnid[a, 0])).name: a
                         for a in range(model.nu)}
            self._arm = [self._qadr[j] for j in sm.ARM_JOINTS]
            self._cart = [self._qadr[sm.BASE_JOINT], self._qadr["joint_lift"]]
            self._wrist = [self._qadr["joint_wrist_yaw"], self._qadr["joint_wrist_pitch"]]
            lo, hi = model.jnt_range[:, 0], model.jnt_range[:, 1]
            self._vlo = np.array([*lo[self._cart], lo[self._arm].sum(), *lo[self._wrist]])
            self._vhi = np.array([*hi[self._cart], hi[self._arm].sum(), *hi[self._wrist]])
            self._ik_w = np.array([1.0, 1.0, 1.0, WRIST_WEIGHT, WRIST_WEIGHT])
            q = self._ik.qpos
            q[self._cart] = [REST["base_translation"], REST["joint_lift"]]
            q[self._arm] = REST["arm"] / len(self._arm)
            if self._home is not None:
                for _ in range(200):
                    self._ik_step(self._home)
                reached = self._fk(self._ik)
                if float(np.linalg.norm(reached - self._home)) > REACH_TOL:
                    raise BackendError(f"home {self._home.round(3).tolist()} is out of the "
                                       f"Stretch's reach from {self.base} (closest "
                                       f"{reached.round(3).tolist()})")
            self.data.qpos[:] = self._ik.qpos
            self.data.qvel[:] = 0.0
            sm.tune_gains(model, self.data, self.gains)
            self._hold(self.data.qpos)
            mj.mj_forward(model, self.data)
            self._ref = self._fk(self._ik)
            self._target = None
            self._stopped = False
            self._t = self._clock()
        super().connect()

    def _fk(self, data: Any) -> FloatArray:
        self._mj.mj_kinematics(self.model, data)
        return np.array(data.xpos[self._ee], dtype=np.float64)

    def _hold(self, qpos: FloatArray) -> None:
        """Set every actuator's target to the given joint positions."""
        for name, a in self._act.items():
            self.data.ctrl[a] = qpos[self._qadr[name]]

    def _ik_vars(self) -> FloatArray:
        """The IK variables of the IK data: base, lift, arm (summed), yaw, pitch."""
        q = self._ik.qpos
        return np.array([*q[self._cart], q[self._arm].sum(), *q[self._wrist]])

    def _ik_step(self, goal: FloatArray) -> float:
        """One damped-least-squares iteration on the IK data toward ``goal``; the residual [m].

        A variable at a limit that the step would push further out is dropped and the step
        solved again with the rest (so the wrist takes over when the lift tops out), and the
        wrist is pulled back toward straight in the null space of the position task.
        """
        mj, m, d = self._mj, self.model, self._ik
        x = self._fk(d)
        err = goal - x
        jac = np.zeros((3, m.nv))
        mj.mj_comPos(m, d)
        mj.mj_jacBody(m, d, jac, None, self._ee)
        # one column per IK variable (hinges and slides only: qpos index = dof index)
        j = np.column_stack([jac[:, self._cart], jac[:, self._arm].sum(axis=1),
                             jac[:, self._wrist]])
        v = self._ik_vars()
        free = np.ones(5, dtype=bool)
        post = np.zeros(5)
        post[3:] = -POSTURE_GAIN * v[3:]
        for _ in range(3):
            w = np.where(free, self._ik_w, 0.0)
            jw = j * w
            pinv = w[:, None] * (jw.T @ np.linalg.inv(jw @ jw.T + IK_DAMPING**2 * np.eye(3)))
            dq = pinv @ err + np.where(free, post, 0.0)
            dq -= pinv @ (j @ np.where(free, post, 0.0))
            out = ((v <= self._vlo + 1e-9) & (dq < 0)) | ((v >= self._vhi - 1e-9) & (dq > 0))
            if not np.any(out & free):
                break
            free &= ~out
        v = np.clip(v + dq, self._vlo, self._vhi)
        q = d.qpos
        q[self._cart] = v[:2]
        q[self._arm] = v[2] / len(self._arm)
        q[self._wrist] = v[3:]
        return float(np.linalg.norm(err))

    # simulation --------------------------------------------------------------------------------
    def _advance(self, now: float) -> None:
        """Simulate from the last call to ``now`` (lock held)."""
        if self._t is None:
            return
        elapsed = min(max(now - self._t, 0.0), MAX_CATCHUP_S)
        self._t = now
        mj, m, d = self._mj, self.model, self.data
        n_steps = round(elapsed / m.opt.timestep)
        per_ik = max(round(self.ik_period / m.opt.timestep), 1)
        done = 0
        while done < n_steps:
            k = min(per_ik, n_steps - done)
            if self._target is not None and not self._stopped:
                delta = self._target.x - self._ref
                dist = float(np.linalg.norm(delta))
                cap = self._ref_speed * k * m.opt.timestep
                self._ref = self._ref + (delta if dist <= cap else delta * (cap / dist))
                for _ in range(IK_ITERS):
                    if self._ik_step(self._ref) < IK_TOL:
                        break
                self._hold(self._ik.qpos)
            for _ in range(k):
                mj.mj_step(m, d)
            done += k
        self.steps += n_steps
        if n_steps:
            mj.mj_forward(m, d)

    def _tool(self) -> tuple[FloatArray, FloatArray]:
        """Tool position [m] and velocity [m/s] of the simulation (lock held, forward done)."""
        jac = np.zeros((3, self.model.nv))
        self._mj.mj_jacBody(self.model, self.data, jac, None, self._ee)
        return np.array(self.data.xpos[self._ee]), jac @ self.data.qvel

    def _contact_force(self) -> float | None:
        """Summed normal contact force on the gripper [N]; None when nothing in the world can
        touch it (then the landmark rule applies)."""
        m, d = self.model, self.data
        world = m.geom_bodyid == 0
        if not np.any(world & (m.geom_conaffinity != 0)):
            return None
        total = 0.0
        out = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            if world[c.geom1] or world[c.geom2]:
                self._mj.mj_contactForce(m, d, i, out)
                total += abs(float(out[0]))
        return total

    # the Robot protocol ------------------------------------------------------------------------
    def state(self) -> RobotState:
        self._require_connected()
        with self._lock:
            now = self._clock()
            self._advance(now)
            x, vel = self._tool()
            force = self._contact_force()
            if force is None:
                on = distance_to_body(x, self.landmarks, self._segments) <= self.contact_distance
                force = (self._target.f if (self._target is not None and on
                                            and not self._stopped) else 0.0)
            return RobotState(x, vel, force, now, self._stopped)

    def command(self, setpoint: Setpoint) -> None:
        self._require_connected()
        with self._lock:
            self._advance(self._clock())
            if self._stopped:  # resume from where the arm is held, not from a stale reference
                self._ik.qpos[:] = self.data.qpos
                self._ref = self._fk(self._ik)
            now = self._t if self._t is not None else 0.0
            if self._last_cmd is not None and now > self._last_cmd:
                self._period = min(max(now - self._last_cmd, self.ik_period), MAX_PERIOD_S)
            self._last_cmd = now
            # spread the move to the new setpoint over one command period (a staircase of
            # v_max bursts would shake the arm), never faster than v_max
            dist = float(np.linalg.norm(setpoint.x - self._ref))
            self._ref_speed = min(self.v_max, max(dist / self._period, 1e-3))
            self._target = setpoint
            self._stopped = False
            self.commands += 1

    def stop(self) -> None:
        """Hold the joints where they are now (the actuators' targets become the positions)."""
        with self._lock:
            if self.data is None:
                self._stopped = True
                return
            self._advance(self._clock())
            self._stopped = True
            self._target = None
            self._hold(self.data.qpos)
            self._ik.qpos[:] = self.data.qpos
            self._ref = self._fk(self._ik)

    def close(self) -> None:
        self.stop()
        super().close()

    def joint_positions(self) -> dict[str, float]:
        """Current joint positions [m or rad] by joint name (the arm's four summed as "arm")."""
        self._require_connected()
        with self._lock:
            q = self.data.qpos
            out = {name: float(q[adr]) for name, adr in self._qadr.items()
                   if name not in sm.ARM_JOINTS}
            out["arm"] = float(q[self._arm].sum())
            return out
