"""The per-step work of :func:`rbtools.dynamics.simulate` in C, beside ``mj_step``.

:func:`rbtools.dynamics.simulate` runs MuJoCo at 0.5 ms; what it does between two
``mj_step`` calls (the DC motor law and speed loop of :mod:`rbtools.dynamics.motors`,
the slip speed of every wheel contact and the Stribeck coefficient, the constant spring
moment, the wheel contact forces summed for the record, the check of the state: MuJoCo's
bad-state warnings, finite qpos and qvel, the chassis' tilt against the tip-over angle)
is a few hundred arithmetic operations, which cost Python and numpy several times what
the step itself costs.
:data:`SOURCE` does the same operations, in the same order, on ``mjModel``/``mjData``
directly: ``rb_advance`` runs ``n`` steps, then writes one record row.  The numpy loop
in :mod:`rbtools.dynamics.simulate` is the reference (and the fallback); the tests
compare the two.

The library is compiled on first use against the headers and the ``libmujoco`` of the
installed ``mujoco`` package (they ship in its wheel) into the rbtools cache
(:func:`rbtools.kernels.compile.cache_dir`), named by the SHA-256 of the source, the MuJoCo
version and headers, the flags and the platform, published by an atomic rename with its
hash recorded beside it, and loaded only when it hashes as recorded.
``RBTOOLS_SIM_LOOP`` (or ``simulate(loop=...)``) selects ``auto`` (default: C when it
can be built), ``c`` (an error otherwise) or ``numpy``.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import logging
import os
import platform
import subprocess
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

from rbtools.kernels.compile import cache_dir, find_compiler, hash_record, library_problem

log = logging.getLogger("rbtools")

LOOPS = ("auto", "c", "numpy")
CFLAGS = ("-O2", "-fPIC", "-shared", "-ffp-contract=off")

#: record row layout (one row per sample; per-wheel blocks of ``nw`` columns)
#: t, chassis xpos (3), chassis xmat[2,0], [0,0] and [2,2], wheel qvel, mean normal
#: force, mean vertical force, motor torque, motor current, wheel centre z, wheel centre
#: x, bogie joint angles (nb)

#: what ``rb_advance`` (and the numpy loop's ``advance``) returns: the steps ran; the
#: chassis tilted past the tip-over angle (the run stops at that step, its row
#: recorded); the state went bad (MuJoCo's NaN/Inf/huge-value warnings, or a
#: non-finite qpos or qvel)
RUNNING, TIPPED, BAD_STATE = 0, 1, 2


def record_columns(nw: int, nb: int) -> dict[str, slice]:
    """Column slices of a record row (see :data:`SOURCE`, ``rb_advance``)."""
    out, at = {}, 0
    for name, size in (
        ("t", 1),
        ("xpos", 3),
        ("r20", 1),
        ("r00", 1),
        ("r22", 1),
        ("qvel", nw),
        ("fn", nw),
        ("fz", nw),
        ("tau", nw),
        ("cur", nw),
        ("wz", nw),
        ("wx", nw),
        ("q", nb),
    ):
        out[name] = slice(at, at + size)
        at += size
    out["width"] = slice(0, at)
    return out


SOURCE = r"""
/* rbtools: the per-step work of rbtools.dynamics.simulate (see cloop.py). */
#include <math.h>
#include <mujoco/mujoco.h>

/* iv: nw, nb, root_body, stribeck, const_spring, then wheel_dof[nw], wheel_body[nw],
       wheel_geom[nw], bogie_dof[nb], bogie_qpos[nb], lut[ngeom] (geom -> wheel, -1)
   pv: s, omega_max, alpha_max, drive_delay, dt, kN, Ri0, R, V, i_lim, etaNk, tau_lim,
       i0, omega_eps, gain, gain_i, mu_s, mu_d, v_s, spring_torque, cos_tip
   st: integral[nw], tau[nw], cur[nw], acc_n[nw], acc_z[nw], n_acc, t_step (the time
       at the start of the last step) */

#define MAXW 16

static double clip(double x, double lo, double hi) {
  /* np.clip: minimum(maximum(x, lo), hi) */
  x = x > lo ? x : lo;
  return x < hi ? x : hi;
}

static void accumulate(const mjModel* m, const mjData* d, const int* iv, double* st) {
  int nw = iv[0];
  const int* lut = iv + 5 + 3 * nw + 2 * iv[1];
  double fn[MAXW] = {0}, fz[MAXW] = {0};
  for (int c = 0; c < d->ncon; c++) {
    const mjContact* con = d->contact + c;
    int w1 = lut[con->geom[0]], w2 = lut[con->geom[1]];
    int w = w2 >= 0 ? w2 : w1;
    if (w < 0 || con->efc_address < 0) continue;
    const mjtNum* f = d->efc_force + con->efc_address;
    const mjtNum* fr = con->frame;
    double fw = fr[2] * f[0] + fr[5] * f[1] + fr[8] * f[2]; /* world z, on geom[1] */
    fn[w] += f[0];
    fz[w] += (w2 >= 0 ? 1.0 : -1.0) * fw;
  }
  double* acc_n = st + 3 * nw;
  double* acc_z = st + 4 * nw;
  for (int i = 0; i < nw; i++) {
    acc_n[i] += fn[i];
    acc_z[i] += fz[i];
  }
  st[5 * nw] += 1.0;
}

static void control(const mjModel* m, mjData* d, const int* iv, const double* pv,
                    double* st) {
  int nw = iv[0], nb = iv[1];
  const int* wdof = iv + 5;
  const int* wbody = wdof + nw;
  const int* wgeom = wbody + nw;
  const int* bdof = wgeom + nw;
  const int* lut = bdof + 2 * nb;
  double s = pv[0], omax = pv[1], amax = pv[2], delay = pv[3], dt = pv[4];
  double kN = pv[5], Ri0 = pv[6], R = pv[7], V = pv[8], ilim = pv[9], etaNk = pv[10];
  double taulim = pv[11], i0 = pv[12], eps = pv[13], gain = pv[14], gain_i = pv[15];
  double* integral = st;
  double* tau = st + nw;
  double* cur = st + 2 * nw;

  /* the drive law: reference_speed(t - delay) */
  double t = d->time - delay;
  double tt = 0.0 > t ? 0.0 : t;
  double ramp = amax * tt;
  double ref = ramp < omax ? ramp : omax;
  double sg = ref > 0 ? 1.0 : (ref < 0 ? -1.0 : 0.0);
  /* motor_step and SpeedLoop.update, wheel by wheel */
  for (int i = 0; i < nw; i++) {
    double om = s * d->qvel[wdof[i]];
    double err = ref - om;
    double v = kN * ref + Ri0 * sg + gain * err + integral[i];
    v = clip(v, -V, V);
    double cu = clip((v - kN * om) / R, -ilim, ilim);
    double fr = i0 * tanh(om / eps);
    double tq = clip(etaNk * (cu - fr), -taulim, taulim);
    int free_ = fabs(v) < V && fabs(cu) < ilim;
    integral[i] = integral[i] + (free_ ? gain_i * err * dt : 0.0);
    tau[i] = tq;
    cur[i] = cu;
    d->ctrl[i] = s * tq;
  }
  /* mu(v): the largest slip speed of each wheel's contact points */
  if (iv[3]) {
    double mu_s = pv[16], mu_d = pv[17], vs = pv[18];
    double vmax[MAXW] = {0}, vel[MAXW][6];
    int have[MAXW] = {0};
    for (int c = 0; c < d->ncon; c++) {
      const mjContact* con = d->contact + c;
      int w1 = lut[con->geom[0]], w2 = lut[con->geom[1]];
      int w = w2 >= 0 ? w2 : w1;
      if (w < 0 || con->efc_address < 0) continue;
      if (!have[w]) {
        mj_objectVelocity(m, d, mjOBJ_BODY, wbody[w], vel[w], 0);
        have[w] = 1;
      }
      const mjtNum* xp = d->xpos + 3 * wbody[w];
      const double* a = vel[w]; /* rot */
      const double* l = vel[w] + 3; /* lin */
      double r0 = con->pos[0] - xp[0], r1 = con->pos[1] - xp[1], r2 = con->pos[2] - xp[2];
      double v0 = l[0] + (a[1] * r2 - a[2] * r1);
      double v1 = l[1] + (a[2] * r0 - a[0] * r2);
      double v2 = l[2] + (a[0] * r1 - a[1] * r0);
      const mjtNum* n = con->frame;
      double dn = v0 * n[0] + v1 * n[1] + v2 * n[2];
      double t0 = v0 - dn * n[0], t1 = v1 - dn * n[1], t2 = v2 - dn * n[2];
      double sp = sqrt(t0 * t0 + t1 * t1 + t2 * t2);
      if (sp > vmax[w]) vmax[w] = sp;
    }
    for (int i = 0; i < nw; i++) {
      double x = vmax[i] / vs;
      m->geom_friction[3 * wgeom[i]] = mu_d + (mu_s - mu_d) * exp(-(x * x));
    }
  }
  if (iv[4])
    for (int j = 0; j < nb; j++) d->qfrc_applied[bdof[j]] = pv[19];
}

/* 2: MuJoCo counted a NaN/Inf/huge-value warning or qpos/qvel is not finite; 1: the
   chassis' up axis is tilted past the tip-over angle (xmat[2,2] < cos_tip); 0: sound */
static int check(const mjModel* m, const mjData* d, const int* iv, const double* pv) {
  if (d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
      d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADCTRL].number > 0)
    return 2;
  for (int i = 0; i < m->nq; i++)
    if (!isfinite(d->qpos[i])) return 2;
  for (int i = 0; i < m->nv; i++)
    if (!isfinite(d->qvel[i])) return 2;
  if (d->xmat[9 * iv[2] + 8] < pv[20]) return 1;
  return 0;
}

/* n steps (motor law, friction, spring, mj_step, contact forces summed, the state
   checked), then, if row is not NULL, one record row (the forces averaged over the
   steps since the last row).  n = 0 only sums the current forces and checks the state
   (the first sample).  A step whose check fails ends the call there: its row is
   written and the check's code returned (1 tipped over, 2 bad state). */
int rb_advance(const mjModel* m, mjData* d, const int* iv, const double* pv, double* st,
               int n, double* row) {
  int nw = iv[0], nb = iv[1];
  if (nw > MAXW) return -1;
  int rc = 0;
  if (n == 0) {
    accumulate(m, d, iv, st);
    rc = check(m, d, iv, pv);
  }
  for (int k = 0; k < n && rc == 0; k++) {
    control(m, d, iv, pv, st);
    st[5 * nw + 1] = d->time;
    mj_step(m, d);
    accumulate(m, d, iv, st);
    rc = check(m, d, iv, pv);
  }
  if (row) {
    const int* wdof = iv + 5;
    const int* wbody = wdof + nw;
    const int* bqpos = wdof + 3 * nw + nb;
    int rb = iv[2];
    double na = st[5 * nw];
    double* o = row;
    *o++ = d->time;
    for (int j = 0; j < 3; j++) *o++ = d->xpos[3 * rb + j];
    *o++ = d->xmat[9 * rb + 6];
    *o++ = d->xmat[9 * rb + 0];
    *o++ = d->xmat[9 * rb + 8];
    for (int i = 0; i < nw; i++) *o++ = d->qvel[wdof[i]];
    for (int i = 0; i < nw; i++) *o++ = st[3 * nw + i] / na;
    for (int i = 0; i < nw; i++) *o++ = st[4 * nw + i] / na;
    for (int i = 0; i < nw; i++) *o++ = st[nw + i];
    for (int i = 0; i < nw; i++) *o++ = st[2 * nw + i];
    for (int i = 0; i < nw; i++) *o++ = d->xpos[3 * wbody[i] + 2];
    for (int i = 0; i < nw; i++) *o++ = d->xpos[3 * wbody[i]];
    for (int j = 0; j < nb; j++) *o++ = d->qpos[bqpos[j]];
    for (int i = 0; i < 2 * nw; i++) st[3 * nw + i] = 0.0;
    st[5 * nw] = 0.0;
  }
  return rc;
}
"""


@dataclass(frozen=True)
class LoopInfo:
    """Which loop ``simulate`` uses and why; ``path`` is the compiled library's."""

    name: str  # "c" or "numpy"
    reason: str
    path: str | None = None
    requested: str = "auto"


def requested(loop: str | None = None) -> str:
    """``loop`` if given, else ``$RBTOOLS_SIM_LOOP``, else "auto"."""
    req = loop or os.environ.get("RBTOOLS_SIM_LOOP", "auto") or "auto"
    if req not in LOOPS:
        raise ValueError(f"the simulation loop must be one of {LOOPS}, got {req!r}")
    return req


def _mujoco_files():
    import mujoco

    root = Path(mujoco.__file__).resolve().parent
    inc = root / "include"
    libs = sorted(root.glob("libmujoco.so*")) + sorted(root.glob("libmujoco*.dylib"))
    if not (inc / "mujoco" / "mujoco.h").is_file():
        raise RuntimeError(f"the mujoco package ships no headers ({inc})")
    if not libs:
        raise RuntimeError(f"the mujoco package ships no libmujoco ({root})")
    return mujoco.__version__, inc, libs[0]


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def library_path(cache: Path | None = None) -> Path:
    """Where the compiled loop for this source, MuJoCo and platform lives."""
    version, inc, lib = _mujoco_files()
    headers = b"".join(
        (inc / "mujoco" / h).read_bytes() for h in ("mujoco.h", "mjdata.h", "mjmodel.h")
    )
    key = _sha256(
        "\n".join(
            [
                _sha256(SOURCE.encode()),
                version,
                _sha256(headers),
                str(lib),
                " ".join(CFLAGS),
                platform.machine(),
                platform.system(),
            ]
        ).encode()
    )[:20]
    return (cache or cache_dir()) / f"simloop-{key}.so"


_lock = threading.Lock()


def compile_loop(cache: Path | None = None, cc: str | None = None) -> Path:
    """Compile :data:`SOURCE` into the cache unless a library that hashes as recorded is
    there; returns its path.  Raises RuntimeError without a compiler or on a failed
    compile (with the compiler's output)."""
    out = library_path(cache)
    with _lock:
        if library_problem(out) is None:
            return out
        cc = cc or find_compiler()
        if cc is None:
            raise RuntimeError("no C compiler found (set CC)")
        _, inc, lib = _mujoco_files()
        out.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=out.parent) as tmpdir:
            src = Path(tmpdir) / "simloop.c"
            src.write_text(SOURCE)
            tmp = Path(tmpdir) / "simloop.so"
            cmd = [
                cc,
                *CFLAGS,
                "-I",
                str(inc),
                str(src),
                "-o",
                str(tmp),
                str(lib),
                f"-Wl,-rpath,{lib.parent}",
                "-lm",
            ]
            log.info("compiling the simulation loop -> %s (%s)", out, " ".join(cmd))
            res = subprocess.run(cmd, capture_output=True, text=True)
            if res.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr.strip()}")
            digest = _sha256(tmp.read_bytes())
            os.chmod(tmp, 0o755)
            os.replace(tmp, out)
            rec = Path(tmpdir) / "record"
            rec.write_text(f"{digest}  {out.name}\n", encoding="ascii")
            os.chmod(rec, 0o644)
            os.replace(rec, hash_record(out))
    return out


@functools.cache
def _load(path: str):
    lib = ctypes.CDLL(path)
    fn = lib.rb_advance
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_void_p] * 5 + [ctypes.c_int, ctypes.c_void_p]
    return fn


def resolve(req: str):
    """(:class:`LoopInfo`, ``rb_advance`` or None) for a request, without the cache of
    :func:`loop`."""
    if req == "numpy":
        return LoopInfo("numpy", "requested", None, req), None
    try:
        path = compile_loop()
        why = library_problem(path)
        if why is not None:
            raise RuntimeError(f"the compiled loop {path} {why}")
        return LoopInfo("c", "compiled against the installed MuJoCo", str(path), req), _load(
            str(path)
        )
    except (RuntimeError, OSError) as exc:
        if req == "c":
            raise RuntimeError(
                f"RBTOOLS_SIM_LOOP=c but the C loop is not available: {exc}"
            ) from None
        log.warning("simulation loop: numpy (the C loop is not available: %s)", exc)
        return LoopInfo("numpy", f"the C loop is not available: {exc}", None, req), None


_resolved: dict[str, tuple] = {}


def loop(loop: str | None = None):
    """(:class:`LoopInfo`, the C function ``rb_advance`` or None) for ``loop`` (see
    :func:`requested`); resolved once per process and request."""
    req = requested(loop)
    if req not in _resolved:
        _resolved[req] = resolve(req)
    return _resolved[req]


def loop_info(loop_name: str | None = None) -> LoopInfo:
    """Which loop :func:`rbtools.dynamics.simulate` uses (see :func:`loop`)."""
    return loop(loop_name)[0]
