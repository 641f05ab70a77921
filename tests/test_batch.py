"""Batch paths (rbtools.batch) against the scalar API, both backends, bad rows."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
import rbtools.kernels.compile as kcompile
from rbtools.kernels import artifacts, backends

CHUNK = artifacts.manifest()["c_code"]["chunks"][0]


@pytest.fixture(params=["c", "serialized"])
def backend(request, tmp_path_factory, monkeypatch):
    """Each backend in turn; the C one compiled afresh into a temporary cache (never a
    library left on this machine), skipped when there is no compiler."""
    if request.param == "c":
        monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(_fresh_cache(tmp_path_factory)))
    info = _set_or_skip(request.param)
    assert info.name == request.param
    yield request.param
    monkeypatch.undo()
    backends.set_backend(None)


_CACHE = {}


def _set_or_skip(name):
    """``set_backend(name)``; skip (not fail) when the C backend cannot be built here."""
    if name == "c" and kcompile.find_compiler() is None:
        pytest.skip("no C compiler: the C backend is unavailable")
    try:
        return backends.set_backend(name)
    except RuntimeError as exc:
        backends.set_backend(None)
        pytest.skip(f"the C backend cannot be built here: {exc}")


def _fresh_cache(factory):
    if "dir" not in _CACHE:
        _CACHE["dir"] = factory.mktemp("rbtools-cache")
    return _CACHE["dir"]


def _contacts(n, seed=0, spread=0.03, slope=0.3):
    rng = np.random.default_rng(seed)
    H = np.zeros((n, 3))
    H[:, 1] = rng.uniform(-spread, spread, n)
    H[:, 2] = rng.uniform(-spread, spread, n)
    A = rng.uniform(-slope, slope, (n, 3))
    return H, A


ROVERS = [
    rb.Rover.paper(),
    rb.Rover.paper(spring_k=0.3, spring_preload=0.02, e=0.01),
    rb.Rover.paper(spring_k=0.5, spring_preload=-0.01, spring_one_sided=True),
]


def _scalar_rows(rover, H, A, mass_model="wheels", line="contact"):
    P, Z = [], []
    for h, a in zip(H, A):
        p = rb.solve_pose(rover, h, a)
        R = rb.static_reactions(rover, p, mass_model, line, on_liftoff="report")
        P.append((p.theta1, p.theta2, p.theta3, p.theta4, p.psi))
        Z.append((*R.vertical, R.spring_moment))
    return np.array(P), np.array(Z)


@pytest.mark.parametrize("rover", ROVERS)
@pytest.mark.parametrize("mass_model", ["wheels", "body"])
@pytest.mark.parametrize("line", ["centre", "contact"])
def test_batch_agrees_with_scalar(backend, rover, mass_model, line):
    n = CHUNK + 128 + 5  # a big chunk, a small chunk and single rows
    H, A = _contacts(n, seed=3)
    P, Z = _scalar_rows(rover, H, A, mass_model, line)
    pb = rb.solve_pose_batch(rover, H, A)
    got = np.column_stack([pb.theta1, pb.theta2, pb.theta3, pb.theta4, pb.psi])
    np.testing.assert_allclose(got, P, rtol=0, atol=1e-12)
    assert pb.valid.all() and len(pb) == n
    rr = rb.reactions_batch(rover, H, A, mass_model, line)
    np.testing.assert_allclose(rr.vertical, Z[:, :3], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(rr.spring_moment, Z[:, 3], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(rr.lifted_off, Z[:, :3] < 0)


@pytest.mark.parametrize("n", [1, 2, 127, 128, 129, CHUNK - 1, CHUNK, 3 * CHUNK + 131])
def test_chunking_and_threads(backend, monkeypatch, n):
    monkeypatch.setenv("RBTOOLS_NUM_THREADS", "2")
    rover = ROVERS[1]
    H, A = _contacts(n, seed=n)
    P, Z = _scalar_rows(rover, H, A)
    pb = rb.solve_pose_batch(rover, H, A)
    np.testing.assert_allclose(pb.theta3, P[:, 2], rtol=0, atol=1e-12)
    np.testing.assert_allclose(pb.psi, P[:, 4], rtol=0, atol=1e-12)
    np.testing.assert_allclose(rb.static_reactions_batch(rover, H, A), Z[:, :3], atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-0.04, 0.04),
            st.floats(-0.04, 0.04),
            st.floats(-1.2, 1.2),
            st.floats(-1.2, 1.2),
            st.floats(-1.2, 1.2),
        ),
        min_size=1,
        max_size=40,
    )
)
def test_batch_equals_scalar_row_by_row(rows):
    """Hypothesis: any rows, reachable or not, on the active backend; the mask is
    exactly the rows where solve_pose raises, and the rest agree to 1e-12."""
    rover = ROVERS[1]
    H = np.array([(0.0, r[0], r[1]) for r in rows])
    A = np.array([r[2:] for r in rows])
    pb = rb.solve_pose_batch(rover, H, A, on_unreachable="mask")
    rr = rb.reactions_batch(rover, H, A, "body", "contact")
    for i, (h, a) in enumerate(zip(H, A)):
        try:
            p = rb.solve_pose(rover, h, a)
        except ValueError:
            assert not pb.valid[i] and not rr.reachable[i]
            assert math.isnan(pb.theta1[i]) or math.isnan(pb.theta4[i])
            continue
        assert pb.valid[i] and rr.reachable[i]
        assert abs(pb.theta1[i] - p.theta1) <= 1e-12 and abs(pb.psi[i] - p.psi) <= 1e-12
        R = rb.static_reactions(rover, p, "body", "contact", on_liftoff="report")
        np.testing.assert_allclose(rr.vertical[i], R.vertical, rtol=1e-12, atol=1e-12)
        assert tuple(w for w, b in zip("ABC", rr.lifted_off[i]) if b) == R.lifted_off
        assert rr.valid[i] == R.valid


def test_c_and_serialized_backends_agree(tmp_path, monkeypatch):
    if kcompile.find_compiler() is None:
        pytest.skip("no C compiler")
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(tmp_path))
    rover = ROVERS[2]
    H, A = _contacts(2 * CHUNK + 77, seed=9, spread=0.1, slope=0.8)
    out = {}
    try:
        for name in ("c", "serialized"):
            assert _set_or_skip(name).name == name
            out[name] = (
                rb.solve_pose_batch(rover, H, A, on_unreachable="mask"),
                rb.reactions_batch(rover, H, A),
            )
    finally:
        backends.set_backend(None)
    (pc, rc), (ps, rs) = out["c"], out["serialized"]
    np.testing.assert_array_equal(pc.valid, ps.valid)
    assert (~pc.valid).any() and pc.valid.any()  # both kinds of row are exercised
    v = pc.valid
    # the vectorised kernels' vector math (libmvec, within a few ulp) is held to 1e-12
    # relative (issue 12); ill-conditioned rows (reactions of hundreds of N) show ~5e-13
    np.testing.assert_allclose(pc.theta3[v], ps.theta3[v], rtol=0, atol=1e-13)
    np.testing.assert_allclose(rc.vertical[v], rs.vertical[v], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(rc.lifted_off, rs.lifted_off)


def test_compiled_library_lands_in_the_cache_keyed_by_hash(tmp_path, monkeypatch):
    if kcompile.find_compiler() is None:
        pytest.skip("no C compiler")
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(tmp_path))
    try:
        assert _set_or_skip("c").reason.startswith("compiled kernels.c")  # into tmp_path
        info = backends.set_backend("auto")
        assert info.name == "c" and info.reason == "compiled library found in the cache"
        lib = kcompile.library_path()
        assert info.library == str(lib) and lib.parent == tmp_path and lib.is_file()
        m = dict(artifacts.manifest())
        m["c_code"] = dict(m["c_code"], sha256="0" * 64)
        with monkeypatch.context() as mp:
            mp.setattr(kcompile, "manifest", lambda: m)
            assert kcompile.library_path() != lib  # another C file, another library
    finally:
        backends.set_backend(None)


def test_failed_compile_is_explicit_not_silent(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(kcompile, "find_compiler", lambda: "/bin/false")
    try:
        with caplog.at_level("WARNING", logger="rbtools"):
            info = backends.set_backend("auto")
        assert info.name == "serialized" and "failed" in info.reason
        assert any("failed" in r.message for r in caplog.records)
        assert rb.backend() == "serialized"
        with pytest.raises(RuntimeError, match="failed"):
            backends.set_backend("c")
        monkeypatch.setattr(kcompile, "find_compiler", lambda: None)
        assert "no C compiler" in backends.set_backend("auto").reason
        with pytest.raises(RuntimeError, match="no C compiler"):
            backends.set_backend("c")
    finally:
        monkeypatch.undo()
        backends.set_backend(None)


def test_backend_names():
    assert rb.backend() in backends.BACKENDS
    assert backends.backend_info().name == rb.backend()
    with pytest.raises(ValueError, match="backend"):
        backends.set_backend("fortran")


# -- bad rows ------------------------------------------------------------------------------
def test_unreachable_row_raises_naming_row_and_wheel():
    rover = ROVERS[0]
    H, A = _contacts(300)
    H[17, 2] = 1.0
    with pytest.raises(ValueError, match=r"row 17: wheel C unreachable"):
        rb.solve_pose_batch(rover, H, A)
    with pytest.raises(ValueError, match=r"row 17: wheel C unreachable"):
        rb.static_reactions_batch(rover, H, A)
    H[5, 1] = 0.5
    with pytest.raises(ValueError, match=r"row 5: wheels A and B unreachable"):
        rb.solve_pose_batch(rover, H, A)
    pb = rb.solve_pose_batch(rover, H, A, on_unreachable="mask")
    assert np.flatnonzero(~pb.valid).tolist() == [5, 17]
    assert np.isnan(pb.theta3[[5, 17]]).all() and np.isfinite(pb.theta3[pb.valid]).all()
    rr = rb.reactions_batch(rover, H, A)
    assert np.flatnonzero(~rr.reachable).tolist() == [5, 17]
    assert not rr.valid[[5, 17]].any()


@pytest.mark.parametrize(
    "where, value, match",
    [
        ("h", math.nan, r"row 4: h for wheel B must be finite"),
        ("h", math.inf, r"row 4: h for wheel B must be finite"),
        ("alpha", math.nan, r"row 4: alpha for wheel B must be finite"),
        ("alpha", 1.6, r"row 4: alpha for wheel B must satisfy \|alpha\| <= pi/2"),
    ],
)
def test_invalid_input_always_raises(where, value, match):
    rover = ROVERS[0]
    H, A = _contacts(10)
    (H if where == "h" else A)[4, 1] = value
    for call in (
        lambda: rb.solve_pose_batch(rover, H, A),
        lambda: rb.solve_pose_batch(rover, H, A, on_unreachable="mask"),
        lambda: rb.reactions_batch(rover, H, A),
        lambda: rb.static_reactions_batch(rover, H, A),
    ):
        with pytest.raises(ValueError, match=match):
            call()


def test_lift_off_rows():
    rover = rb.Rover.paper(e=0.05)  # the body far forward: C unloads in some poses
    n = 400
    H = np.zeros((n, 3))
    H[:, 2] = np.linspace(-0.04, 0.04, n)
    A = np.zeros((n, 3))
    rr = rb.reactions_batch(rover, H, A, "body", "contact")
    lifted = np.flatnonzero(rr.lifted_off.any(axis=1))
    assert lifted.size and rr.valid.any()
    i = int(lifted[0])
    R = rb.static_reactions(
        rover, rb.solve_pose(rover, H[i], A[i]), "body", "contact", on_liftoff="report"
    )
    assert not R.valid and (rr.vertical[i] < 0).any()
    with pytest.raises(rb.LiftOffError, match=rf"row {i}: wheel\(s\) "):
        rb.static_reactions_batch(rover, H, A, "body", "contact")
    ok = rr.valid
    np.testing.assert_array_equal(
        rb.static_reactions_batch(rover, H[ok], A[ok], "body", "contact"), rr.vertical[ok]
    )


def test_shapes_and_choices():
    rover = ROVERS[0]
    H, A = _contacts(6)
    with pytest.raises(ValueError, match=r"h must have shape \(N, 3\)"):
        rb.solve_pose_batch(rover, H[:, :2], A)
    with pytest.raises(ValueError, match="alpha must have 6 rows"):
        rb.solve_pose_batch(rover, H, A[:5])
    with pytest.raises(ValueError, match="on_unreachable"):
        rb.solve_pose_batch(rover, H, A, on_unreachable="nan")
    with pytest.raises(ValueError, match="mass_model"):
        rb.static_reactions_batch(rover, H, A, mass_model="lumped")
    with pytest.raises(ValueError, match="line"):
        rb.static_reactions_batch(rover, H, A, line="axle")
    flat = rb.solve_pose_batch(rover, np.zeros((3, 3)))  # alpha defaults to 0
    assert np.allclose(flat.psi, rb.flat_pose(rover).psi, atol=1e-14)
    assert rb.static_reactions_batch(rover, H.tolist(), A.tolist()).shape == (6, 3)


# -- against_step_batch -----------------------------------------------------------------------
@pytest.mark.parametrize("wheel", ["A", "B", "C"])
@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
def test_against_step_batch_agrees_with_scalar(backend, wheel, direction):
    from rbtools.batch import against_step_batch

    rover = rb.Rover.paper(spring_k=0.2, spring_preload=0.03)
    rng = np.random.default_rng(7)
    n = 150
    H = rng.uniform(0.005, 0.25, n)  # some below r (edge contact), some too high
    f = rng.uniform(0.3, 1.0, n)
    M0 = rng.uniform(-0.02, 0.08, n)
    F = rng.uniform(0, 3, (n, 3))
    sb = against_step_batch(rover, wheel, F, f, "body", H, direction, M0, on_invalid="mask")
    n_bad = 0
    for i in range(n):
        try:
            sc = rb.against_step(
                rover.with_(spring_preload=M0[i]), wheel, F[i], f[i], "body", H[i], direction
            )
        except ValueError:
            n_bad += 1
            assert not sb.valid[i] and not sb.feasible[i] and np.isnan(sb.normal[i]).all()
            continue
        assert sb.valid[i] and sb.feasible[i] == sc.feasible
        for name, got in (
            ("normal", sb.normal[i]),
            ("tangential", sb.tangential[i]),
            ("vertical", sb.vertical[i]),
        ):
            np.testing.assert_allclose(got, getattr(sc, name), rtol=1e-12, atol=1e-12)
        assert abs(sb.push[i] - sc.push) <= 1e-12
        assert abs(sb.spring_moment[i] - sc.spring_moment) <= 1e-12
        for k, m in sc.margins.items():
            assert abs(sb.margins[k][i] - m) <= 1e-12, k
        assert abs(sb.min_margin[i] - sc.min_margin) <= 1e-12
    first = {"bogie_forward": "A", "rocker_forward": "C"}[direction]
    assert n_bad < n and (n_bad > 0 or wheel == first)  # the first wheel has none on top
    assert list(sb.margins) == list(sc.margins)


def test_against_step_batch_errors_and_broadcasting():
    from rbtools.batch import against_step_batch

    rover = rb.Rover.paper()
    H = np.array([0.02, 0.03, 0.5, 0.01])
    with pytest.raises(ValueError, match=r"row 2: step_height = 0.5 m"):
        against_step_batch(rover, "B", (1, 0, 1), 0.6, step_height=H)
    with pytest.raises(ValueError, match=r"row 1: step_height must be finite and > 0"):
        against_step_batch(rover, "A", (0, 1, 1), 0.6, step_height=[0.02, -0.01])
    with pytest.raises(ValueError, match=r"row 0: friction must be finite and >= 0"):
        against_step_batch(rover, "A", (0, 1, 1), [-0.1, 0.5])
    with pytest.raises(ValueError, match=r"row 1: drive force F_C must be finite"):
        against_step_batch(rover, "A", [[0, 1, 1], [0, 1, math.nan]], 0.5)
    with pytest.raises(ValueError, match="one value or N rows"):
        against_step_batch(rover, "A", np.zeros((3, 3)), [0.5, 0.6])
    with pytest.raises(ValueError, match="wheel"):
        against_step_batch(rover, "D", (0, 1, 1), 0.5)
    sb = against_step_batch(rover, "A", (0, 1, 1), rb.Traction(0.6), step_height=[0.02, 0.03])
    sc = rb.against_step(rover, "A", (0, 1, 1), rb.Traction(0.6), step_height=0.03)
    assert len(sb) == 2 and abs(sb.margins["B grip"][1] - sc.margins["B grip"]) <= 1e-12


# -- min_preload_batch ------------------------------------------------------------------------
@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
@pytest.mark.parametrize("mass_model", ["body", "wheels"])
def test_min_preload_batch_agrees_with_scalar(backend, direction, mass_model):
    from rbtools.batch import min_preload_batch

    rover = rb.Rover.paper(e=0.005)
    rng = np.random.default_rng(4)
    n = 60
    f = rng.uniform(0.2, 1.2, n)
    ff = rng.uniform(0.2, 1.2, n)
    H = rng.choice([0.01, 0.02, 0.033, 0.05], n)
    pb = min_preload_batch(
        rover, f, face_friction=ff, step_height=H, direction=direction,
        mass_model=mass_model, on_invalid="mask",
    )  # fmt: skip
    n_bad, first_bad = 0, None
    for i in range(n):
        try:
            m = rb.min_preload(
                rover, float(f[i]), face_friction=float(ff[i]), step_height=float(H[i]),
                direction=direction, mass_model=mass_model,
            )  # fmt: skip
        except ValueError as exc:
            n_bad += 1
            assert not pb.valid[i] and math.isnan(pb.preload[i])
            first_bad = first_bad or (i, str(exc))
            continue
        assert pb.valid[i] and abs(pb.preload[i] - m) <= 1e-12
    assert n_bad < n
    if first_bad:
        i, msg = first_bad
        with pytest.raises(ValueError, match=rf"^row {i}: ") as err:
            min_preload_batch(
                rover, f, face_friction=ff, step_height=H, direction=direction,
                mass_model=mass_model,
            )  # fmt: skip
        assert msg in str(err.value)


def test_min_preload_batch_signed_and_errors():
    from rbtools.batch import min_preload_batch

    rover = rb.Rover.paper()
    f = np.linspace(0.3, 1.0, 8)
    pb = min_preload_batch(rover, f, signed=True, on_invalid="mask")
    for i in np.flatnonzero(pb.valid):
        assert abs(pb.preload[i] - rb.min_preload(rover, float(f[i]), signed=True)) <= 1e-12
    assert pb.valid.any()
    with pytest.raises(ValueError, match="drive_rule must be one of"):
        min_preload_batch(rover, f, drive_rule="fastest")
    with pytest.raises(ValueError, match=r"row 2: friction must be a finite coefficient"):
        min_preload_batch(rover, [0.5, 0.6, -1.0])
    with pytest.raises(ValueError, match=r"row 0: step_height must be finite and > 0"):
        min_preload_batch(rover, 0.5, step_height=[0.0, 0.02])
    with pytest.raises(ValueError, match="one value or N rows"):
        min_preload_batch(rover, [0.5, 0.6], step_height=[0.01, 0.02, 0.03])


def test_scalar_evaluators_are_per_thread():
    """solve_pose/static_reactions write into per-thread buffers: concurrent calls from
    several threads give exactly the sequential results."""
    import concurrent.futures

    rover = ROVERS[1]
    H, A = _contacts(400, seed=11)

    def work(rows):
        out = []
        for i in rows:
            p = rb.solve_pose(rover, H[i], A[i])
            out.append((p.theta1, p.psi, *rb.static_reactions(rover, p).vertical))
        return out

    seq = work(range(400))
    with concurrent.futures.ThreadPoolExecutor(4) as ex:
        parts = list(ex.map(work, [range(k, 400, 4) for k in range(4)]))
    par = [None] * 400
    for k, part in enumerate(parts):
        par[k::4] = part
    assert par == seq


def test_backend_environment_variable(monkeypatch):
    monkeypatch.setenv("RBTOOLS_BACKEND", "serialized")
    try:
        assert backends.set_backend(None).name == "serialized"
        assert backends.backend_info().requested == "serialized"
        monkeypatch.setenv("RBTOOLS_BACKEND", "gpu")
        with pytest.raises(ValueError, match="RBTOOLS_BACKEND"):
            backends.set_backend(None)
    finally:
        monkeypatch.delenv("RBTOOLS_BACKEND")
        backends.set_backend(None)


def test_min_preload_batch_zero_preload_fallback_rows_of_the_benchmark_grid():
    """The benchmark's grid (step height x friction): rows where both drives at their grip
    limit fail but admissible drives need no preload answer exactly 0 through the "best"
    rule, as rbtools.min_preload does, and every row agrees with it; with signed=True
    those rows give the "best" rule's least signed preload, <= 0 (issue 19)."""
    from rbtools.batch import min_preload_batch

    rover = rb.Rover.paper()
    Hh, Ff = np.meshgrid(np.linspace(0.005, 0.06, 12), np.linspace(0.3, 1.0, 12), indexing="ij")
    H, f = Hh.ravel(), Ff.ravel()
    pb = min_preload_batch(rover, f, step_height=H, mass_model="body", on_invalid="mask")
    for i in range(H.size):
        try:
            sol = rb.min_preload_solution(rover, float(f[i]), step_height=float(H[i]),
                                          mass_model="body")  # fmt: skip
        except ValueError as exc:
            assert not pb.valid[i] and pb.error(i) == str(exc)
            continue
        assert pb.valid[i] and abs(pb.preload[i] - sol.preload) <= 1e-12
        assert pb.rule_used[i] == sol.drive_rule
        if sol.drive_rule == "best":
            assert sol.preload == 0.0
            signed = rb.min_preload_solution(rover, float(f[i]), step_height=float(H[i]),
                                             mass_model="body", signed=True)  # fmt: skip
            assert signed.preload <= 0.0 and signed.drive_rule == "best"
    assert (pb.rule_used == "best").any()


def test_reactions_batch_returns_the_pose_of_the_same_pass():
    """One pass for pose and loads (issue 12): reactions_batch's angles are those of
    solve_pose_batch, row by row."""
    rover = ROVERS[1]
    H, A = _contacts(500, seed=12)
    rr = rb.reactions_batch(rover, H, A)
    pb = rb.solve_pose_batch(rover, H, A)
    got = rr.theta
    np.testing.assert_allclose(got, np.column_stack([pb.theta1, pb.theta2, pb.theta3, pb.theta4]),
                               rtol=0, atol=1e-13)  # fmt: skip
    np.testing.assert_allclose(rr.psi, pb.psi, rtol=0, atol=1e-13)


@pytest.mark.parametrize("n_threads", [1, 2, 3])
def test_thread_count_does_not_change_the_answer(monkeypatch, n_threads):
    """threads= and $RBTOOLS_NUM_THREADS pin the workers; the numbers do not depend on
    them."""
    from rbtools.kernels.runtime import threads

    rover = ROVERS[0]
    H, A = _contacts(3 * CHUNK + 7, seed=5)
    ref = rb.reactions_batch(rover, H, A, threads=1).vertical
    assert np.array_equal(rb.reactions_batch(rover, H, A, threads=n_threads).vertical, ref)
    monkeypatch.setenv("RBTOOLS_NUM_THREADS", str(n_threads))
    assert threads() == n_threads
    assert np.array_equal(rb.static_reactions_batch(rover, H, A), ref)
    assert np.array_equal(rb.solve_pose_batch(rover, H, A, threads=n_threads).psi,
                          rb.solve_pose_batch(rover, H, A, threads=1).psi)  # fmt: skip
    monkeypatch.setenv("RBTOOLS_NUM_THREADS", "zero")
    with pytest.raises(ValueError, match="RBTOOLS_NUM_THREADS"):
        threads()
    with pytest.raises(ValueError, match="threads must be a whole number"):
        rb.reactions_batch(rover, H, A, threads=0)
