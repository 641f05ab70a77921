"""The MuJoCo model of a run, built from its MJCF (:mod:`rbtools.dynamics.mjcf`), put in
a pose, and what is read from its data: the wheel contacts, their forces and the
contact points' slip speeds (vectorised reads of ``d.contact`` and ``d.efc_force``).
Used by the runs (:mod:`rbtools.dynamics.simulate`) and the rests
(:mod:`rbtools.dynamics.rest`).
"""

from __future__ import annotations

import contextlib
import logging
import math
import threading
from dataclasses import dataclass

import numpy as np

from rbtools.dynamics.mjcf import mjcf, wheel_names
from rbtools.pose import Pose, flat_pose
from rbtools.rover import Rover

log = logging.getLogger("rbtools")


def import_mujoco():
    """The ``mujoco`` module, or ImportError naming the ``dynamics`` extra."""
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - the dynamics extra is missing
        raise ImportError("rbtools.simulate needs MuJoCo: pip install 'rbtools[dynamics]'") from exc
    return mujoco


# -- MuJoCo's warnings: collected, never written to MUJOCO_LOG.TXT ------------------
#: the mjData warnings of a state gone bad (NaN, Inf or huge values): a run that meets
#: one stops with an error (:func:`bad_state_warnings`)
BAD_STATE_WARNINGS = ("mjWARN_BADQPOS", "mjWARN_BADQVEL", "mjWARN_BADQACC", "mjWARN_BADCTRL")
_messages_lock = threading.Lock()
_messages_depth = 0
_messages_saved = None
_messages_local = threading.local()


def _on_warning(msg: str) -> None:
    sink = getattr(_messages_local, "messages", None)
    if sink is None:  # another thread's MuJoCo while a run of ours holds the handler
        log.warning("MuJoCo: %s", msg)
    else:
        sink.append(str(msg))
    outer = _messages_saved
    if outer is not None:  # a handler installed before ours (e.g. the command line's)
        outer(msg)


@contextlib.contextmanager
def mujoco_messages():
    """Collect MuJoCo's warnings of this thread into the list it yields.

    MuJoCo's default warning handler prints each warning and appends it to
    ``MUJOCO_LOG.TXT`` in the working directory; inside this context a handler of ours
    (``mujoco.set_mju_user_warning``, process-wide, restored when the last context
    ends) takes them instead, so a run never writes into the working directory.  A
    handler installed before (e.g. by the command line) still gets each warning;
    warnings of other threads meanwhile go to the ``rbtools`` logger."""
    global _messages_depth, _messages_saved
    mj = import_mujoco()
    with _messages_lock:
        if _messages_depth == 0:
            _messages_saved = mj.get_mju_user_warning()
            mj.set_mju_user_warning(_on_warning)
        _messages_depth += 1
    outer = getattr(_messages_local, "messages", None)
    msgs: list[str] = []
    _messages_local.messages = msgs
    try:
        yield msgs
    finally:
        _messages_local.messages = outer
        if outer is not None:
            outer.extend(msgs)
        with _messages_lock:
            _messages_depth -= 1
            if _messages_depth == 0:
                mj.set_mju_user_warning(_messages_saved)
                _messages_saved = None


def warning_ids() -> tuple[int, ...]:
    """The indices in ``mjData.warning`` of :data:`BAD_STATE_WARNINGS`."""
    w = import_mujoco().mjtWarning
    return tuple(int(getattr(w, n)) for n in BAD_STATE_WARNINGS)


def bad_state_warnings(d) -> dict[str, int]:
    """The :data:`BAD_STATE_WARNINGS` MuJoCo counted in ``d`` (name -> count), empty
    when the state is sound."""
    return {
        n: int(d.warning[i].number)
        for n, i in zip(BAD_STATE_WARNINGS, warning_ids(), strict=True)
        if d.warning[i].number > 0
    }


@dataclass
class Handles:
    """A built MuJoCo model and data with the ids and addresses a run reads."""

    model: object
    data: object
    wheels: tuple[str, ...]
    wheel_geoms: np.ndarray
    wheel_bodies: np.ndarray
    wheel_dofs: np.ndarray
    bogie_dofs: np.ndarray
    bogie_qpos: np.ndarray
    root_body: int
    wheel_lut: np.ndarray  # geom id -> wheel index, -1 for other geoms
    root_of: np.ndarray  # body id -> the root body of its kinematic tree (body_rootid)


def _lut(ngeom: int, gid: np.ndarray) -> np.ndarray:
    lut = np.full(ngeom, -1, dtype=int)
    lut[gid] = np.arange(len(gid))
    return lut


def build_model(rover, params, terrain, variant, friction, lock_wheels=False) -> Handles:
    """The MuJoCo model of :func:`rbtools.dynamics.mjcf.mjcf` built, with its handles."""
    mj = import_mujoco()
    xml = mjcf(rover, params, terrain, variant, friction, lock_wheels)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    names = wheel_names(variant)
    gid = np.array([mj.mj_name2id(m, mj.mjtObj.mjOBJ_GEOM, f"g_{w}") for w in names])
    bid = np.array([mj.mj_name2id(m, mj.mjtObj.mjOBJ_BODY, f"wheel_{w}") for w in names])
    jw = [mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"w_{w}") for w in names]
    sides = ("bogie_L", "bogie_R") if variant == "full" else ("bogie",)
    jb = [mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, s) for s in sides]
    return Handles(
        m,
        d,
        names,
        gid,
        bid,
        np.array([m.jnt_dofadr[j] for j in jw]),
        np.array([m.jnt_dofadr[j] for j in jb]),
        np.array([m.jnt_qposadr[j] for j in jb]),
        mj.mj_name2id(m, mj.mjtObj.mjOBJ_BODY, "chassis"),
        _lut(m.ngeom, gid),
        np.asarray(m.body_rootid),
    )


def set_pose(h: Handles, rover: Rover, pose: Pose, variant: str) -> None:
    """Initial state: the rover in ``pose`` (both sides alike), at rest."""
    mj = import_mujoco()
    m, d = h.model, h.data
    fp = flat_pose(rover)
    dth = pose.theta4 - fp.theta4
    dpsi = pose.psi - fp.psi
    mj.mj_resetData(m, d)
    if variant == "full":
        adr = m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, "root")]
        d.qpos[adr : adr + 3] = (pose.D[0], 0.0, pose.D[1])
        d.qpos[adr + 3 : adr + 7] = (math.cos(dth / 2), 0.0, -math.sin(dth / 2), 0.0)
    else:
        for name, v in (
            ("root_x", pose.D[0] - fp.D[0]),
            ("root_z", pose.D[1] - fp.D[1]),
            ("root_pitch", dth),
        ):
            d.qpos[m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, name)]] = v
    d.qpos[h.bogie_qpos] = dpsi
    mj.mj_forward(m, d)


def active_contacts(h: Handles):
    """Active wheel contacts: (wheel index, contact index, +1 if the wheel is geom2 else
    -1) as arrays, from one vectorised read of ``d.contact``."""
    d = h.data
    if d.ncon == 0:
        e = np.zeros(0, int)
        return e, e, np.zeros(0)
    c = d.contact
    wl = h.wheel_lut[c.geom]  # (ncon, 2): wheel index of geom1, geom2, or -1
    w = np.where(wl[:, 1] >= 0, wl[:, 1], wl[:, 0])
    idx = np.flatnonzero((w >= 0) & (c.efc_address >= 0))
    return w[idx], idx, np.where(wl[idx, 1] >= 0, 1.0, -1.0)


def wheel_contacts(h: Handles, contacts=None):
    """Per wheel: summed contact normal force (N) and summed vertical component of the
    contact force on the wheel (N).  Reads the elliptic-cone constraint forces directly
    (what ``mj_contactForce`` returns for condim 3).  ``contacts``: :func:`active_contacts`
    of the current data, if already at hand."""
    d = h.data
    nw = len(h.wheels)
    w, idx, sign = active_contacts(h) if contacts is None else contacts
    if len(idx) == 0:
        return np.zeros(nw), np.zeros(nw)
    c = d.contact
    f = d.efc_force[c.efc_address[idx][:, None] + _XYZ]  # contact frame
    frame = c.frame[idx]  # rows: normal, tangent1, tangent2 (world)
    fw_z = frame[:, 2] * f[:, 0] + frame[:, 5] * f[:, 1] + frame[:, 8] * f[:, 2]
    fn = np.bincount(w, weights=f[:, 0], minlength=nw)
    fz = np.bincount(w, weights=sign * fw_z, minlength=nw)
    return fn, fz


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product, MuJoCo's ``mju_cross`` term by term."""
    return np.stack(
        (
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ),
        axis=1,
    )


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def slip_speeds(h: Handles, contacts=None) -> np.ndarray:
    """Largest contact-point slip speed of each wheel (m/s); 0 without contact.

    One pass over the wheel contacts: the wheel body's velocity (``mj_objectVelocity``'s
    arithmetic, vectorised: ``d.cvel`` shifted from the subtree centre of mass of the
    body's tree to the body origin) at each contact point, minus its normal component."""
    d = h.data
    out = np.zeros(len(h.wheels))
    w, idx, _ = active_contacts(h) if contacts is None else contacts
    if len(idx) == 0:
        return out
    b = h.wheel_bodies[w]
    cv = d.cvel[b]
    rot = cv[:, :3]
    xp = d.xpos[b]
    lin = cv[:, 3:] - _cross(xp - d.subtree_com[h.root_of[b]], rot)  # at the body origin
    c = d.contact
    v = lin + _cross(rot, c.pos[idx] - xp)
    n = c.frame[idx][:, :3]
    vt = v - _dot(v, n)[:, None] * n
    np.maximum.at(out, w, np.sqrt(_dot(vt, vt)))
    return out


_XYZ = np.arange(3)


def contact_force_vectors(hd) -> np.ndarray:
    """Whole contact force on each wheel (6, 3), model frame."""
    d = hd.data
    out = np.zeros((len(hd.wheels), 3))
    w, idx, sign = active_contacts(hd)
    if len(idx) == 0:
        return out
    c = d.contact
    f = d.efc_force[c.efc_address[idx][:, None] + _XYZ]
    frame = c.frame[idx].reshape(-1, 3, 3)  # rows: normal, tangent1, tangent2
    Fw = np.einsum("ni,nij->nj", f, frame) * sign[:, None]
    np.add.at(out, w, Fw)
    return out
