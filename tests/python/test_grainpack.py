# SPDX-License-Identifier: BSD-3-Clause
"""The grainpack Python package against the library's own answers: vectorised lookups equal the
scalar ones, derivatives match finite differences, inverses invert, errors carry the library's
message, and the example script runs."""
import math
import os
import subprocess
import sys
import threading
import warnings

import numpy as np
import pytest

import grainpack

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def write_table(path):
    """A 3 x 4 table in (chi, log10 St) with replica statistics, g rising with both."""
    chis, lsts = [0.5, 0.75, 1.0], [-3.0, -1.0, 1.0, 3.0]
    lines = ["# grainpack-table v1", "# source: python test", "# rows: 12", "chi,log10_st,g,g_std,n_runs"]
    for c in chis:
        for s in lsts:
            lines.append(f"{c},{s},{0.3 + 0.3 * (c - 0.5) + 0.01 * s},{0.01 + 0.001 * s},5")
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_eq11_table_equals_the_correlation():
    # The built-in default where this build has no DEM table, and the shipped correlation file
    # always: Eq. (11) at every node, flat in St.
    tables = [grainpack.Table(os.path.join(ROOT, "tables", "eq11_correlation.v1.csv"))]
    if grainpack.Table.builtin().family == "any":
        tables.append(grainpack.Table.builtin())
    chi = np.linspace(0.5, 1.0, 11)
    for t in tables:
        g = t.packing_fraction(chi, 1e-2)
        assert g.shape == chi.shape
        for c, gg in zip(chi, g):
            assert gg == pytest.approx(grainpack.correlation_eq11(c)[0], abs=1e-12)
        assert "Eq. (11)" in t.provenance
        assert t.size == (51, 1)


def test_vectorised_equals_scalar_and_broadcasts(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"))
    chi = np.linspace(0.55, 0.95, 7)[:, None]
    st = np.logspace(-2.5, 2.5, 5)[None, :]
    g = t.packing_fraction(chi, st)
    assert g.shape == (7, 5)
    for i in range(7):
        for j in range(5):
            assert g[i, j] == t.packing_fraction(float(chi[i, 0]), float(st[0, j]))
    assert isinstance(t.packing_fraction(0.7, 1.0), float)


def test_derivatives_match_finite_differences(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"), scheme="bilinear")
    c, s = 0.62, 0.37
    g, dchi, dst = t.packing_fraction(c, s, derivatives=True)
    h = 1e-6
    assert dchi == pytest.approx((t.packing_fraction(c + h, s) - t.packing_fraction(c - h, s)) / (2 * h), rel=1e-5)
    assert dst == pytest.approx((t.packing_fraction(c, s * (1 + h)) - t.packing_fraction(c, s * (1 - h))) / (2 * h * s), rel=1e-5)
    assert dchi == pytest.approx(0.3, rel=1e-9)  # the table's own slope


def test_replica_std_is_interpolated(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"))
    sd, runs = t.std([0.6, 0.9], [1e-1, 1e1])
    assert sd[0] == pytest.approx(0.01 + 0.001 * (-1.0), abs=1e-12)
    assert sd[1] == pytest.approx(0.01 + 0.001 * 1.0, abs=1e-12)
    assert list(runs) == [5, 5]


def test_clamped_inputs_warn_and_errors_raise(tmp_path):
    path = write_table(tmp_path / "t.csv")
    t = grainpack.Table(path, range="clamp")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        t.packing_fraction([0.7, 0.3], 1.0)
    assert any(issubclass(x.category, grainpack.ClampedWarning) and "point 1: chi = 0.3 is below the table's range (chi 0.5 to 1, St 0.001 to 1000)"
               in str(x.message) for x in w)
    strict = grainpack.Table(path, range="error")
    with pytest.raises(grainpack.Error) as e:
        strict.packing_fraction([0.7, 0.3], 1.0)
    assert e.value.status == -2 and "point 1: chi = 0.3 is below the table's range (chi 0.5 to 1, St 0.001 to 1000)" in str(e.value)
    with pytest.raises(grainpack.Error):
        t.packing_fraction(float("nan"), 1.0)
    with pytest.raises(ValueError):
        grainpack.Table(path, scheme="spline")


def test_reader_messages_name_file_and_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("# grainpack-table v1\n# rows: 1\nchi,log10_st,g,g_std,n_runs\n0.5,0,1.5,0,0\n")
    with pytest.raises(grainpack.Error) as e:
        grainpack.Table(str(bad))
    assert f"{bad}:4:" in str(e.value) and e.value.status == -4
    with pytest.raises(grainpack.Error) as e:
        grainpack.Table(str(tmp_path / "missing.csv"))
    assert e.value.status == -3


def test_shape_functions_and_inverses():
    psi, chi, eta = grainpack.dendrite_shape(math.pi / 4)
    assert chi == pytest.approx(0.5472, abs=1e-4)  # paper Table I: theta = 45 deg, chi = 0.547
    assert grainpack.dendrite_theta_from_chi(chi) == pytest.approx(math.pi / 4, rel=1e-9)
    _, chi_g, _ = grainpack.globular_shape(0.6)
    assert grainpack.globular_xi_from_chi(chi_g) == pytest.approx(0.6, rel=1e-9)
    assert grainpack.globular_xi_from_chi(1.0) == 0.0  # a sphere (the end of the interval)
    with pytest.raises(grainpack.Error) as e:
        grainpack.globular_xi_from_chi(0.3)
    assert e.value.status == -7


def test_stokes_numbers_of_the_experiments():
    # Glycerol spheres of Sec. IV B and Table III: St = 1.6e-3 by Eq. 9 (docs/validation.md §2).
    st, v = grainpack.stokes_number_settling(1391, 1262, 1.18, 5.92e-3)
    assert st == pytest.approx(1.6e-3, rel=0.05)
    v2, re = grainpack.settling_velocity(1391, 1262, 1.18, 5.92e-3)
    assert v2 == v and re > 0
    assert grainpack.stokes_number(1391, 5.92e-3, v, 1.18) == pytest.approx(st, rel=1e-12)
    assert grainpack.free_fall_velocity(9.81, 0.5) == pytest.approx(math.sqrt(2 * 9.81 * 0.5))


def test_threads_share_a_table(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"))
    chi = np.random.default_rng(1).uniform(0.5, 1.0, 100000)
    want = t.packing_fraction(chi, 0.5)
    got = [None] * 4

    def work(k):
        got[k] = t.packing_fraction(chi, 0.5)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for g in got:
        assert np.array_equal(g, want)


def test_example_script_plots(tmp_path):
    out = tmp_path / "g_vs_chi.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    subprocess.run([sys.executable, os.path.join(ROOT, "python", "examples", "plot_g_vs_chi.py"), "--out", str(out)],
                   check=True, env=env)
    assert out.stat().st_size > 10000


def test_family_is_read_and_checked(tmp_path):
    path = tmp_path / "glob.csv"
    write_table(path)
    path.write_text(path.read_text().replace("# grainpack-table v1\n", "# grainpack-table v2\n# family: globular\n"))
    t = grainpack.Table(str(path), family="globular")
    assert t.family == "globular"
    assert grainpack.Table(str(path)).family == "globular"
    with pytest.raises(grainpack.Error) as e:
        grainpack.Table(str(path), family="dendritic")
    assert e.value.status == -9 and "family globular, not dendritic" in str(e.value)
    with pytest.raises(ValueError):
        grainpack.Table(str(path), family="hexapod")
    # The default: Eq. (11) (family "any") until the dendritic DEM table is built in, then that table.
    assert grainpack.Table.builtin().family in ("any", "dendritic")
    # A family's built-in DEM table is there, or its absence is an error that says so.
    for fam in ("dendritic", "globular"):
        try:
            assert grainpack.Table.builtin(family=fam).family == fam
        except grainpack.Error as err:
            assert err.status == -8


def test_inputs_that_are_not_real_numbers_are_refused(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"))
    for bad, what in [("0.6", "strings"), (True, "booleans"), (0.6 + 1j, "complex values"), ([0.6, "x"], "strings"),
                      (np.array([0.6, None], dtype=object), "objects")]:
        with pytest.raises(TypeError, match="chi: expected real numbers, got " + what):
            t.packing_fraction(bad, 1.0)
        with pytest.raises(TypeError, match="st: expected real numbers, got " + what):
            t.std(0.6, bad)
    assert t.packing_fraction(np.int64(1), 1) == t.packing_fraction(1.0, 1.0)  # integers are numbers


def test_every_lookup_returns_the_same_types(tmp_path):
    t = grainpack.Table(write_table(tmp_path / "t.csv"))
    g = t.packing_fraction(0.7, 1.0)
    sd, runs = t.std(0.7, 1.0)
    assert type(g) is float and type(sd) is float and type(runs) is int
    gs = t.packing_fraction([0.7, 0.8], 1.0)
    sds, runss = t.std([0.7, 0.8], 1.0)
    assert gs.shape == sds.shape == runss.shape == (2,)
