"""vamir.Problem from arrays and files: shapes, geometry, and the validation messages the CLI
prints for bad fractions."""
import numpy as np
import pytest

import vamir


def two_materials(shape=(4, 5, 6)):
    """Material a below the plane x = 0.45 (of the unit grid scaled to shape), b above."""
    nz, ny, nx = shape
    a = np.zeros(shape)
    a[..., : nx // 2] = 1.0
    a[..., nx // 2] = 0.3
    return np.stack([a, 1.0 - a])


def test_array_in_and_out_3d():
    f = two_materials()
    p = vamir.Problem(f, spacing=(0.5, 1.0, 2.0), origin=1.0, names=["a", "b"])
    assert p.dimension == 3
    assert p.shape == (4, 5, 6)
    assert p.material_names == ["a", "b"]
    assert np.array_equal(p.fractions, f)
    x, y, z = p.nodes
    assert np.allclose(x, 1.0 + 0.5 * np.arange(7))
    assert np.allclose(z, 1.0 + 2.0 * np.arange(5))
    assert np.allclose(p.cell_volumes(), 1.0)


def test_dict_and_2d_and_fortran_order():
    a = np.zeros((3, 4))
    a[:, :2] = 1
    p = vamir.Problem({"water": a, "air": 1 - a})
    assert p.dimension == 2 and p.shape == (3, 4)
    assert p.material_names == ["water", "air"]
    assert np.array_equal(p.fractions[0], a)
    f = np.asfortranarray(two_materials())
    assert np.array_equal(vamir.Problem(f).fractions, f)
    assert vamir.Problem(f).material_names == ["material_0", "material_1"]


def test_rectilinear_nodes():
    f = two_materials((2, 3, 4))
    x = np.array([0.0, 0.1, 0.3, 0.6, 1.0])
    p = vamir.Problem(f, nodes=(x, np.arange(4.0), np.arange(3.0)))
    assert np.array_equal(p.nodes[0], x)
    assert np.allclose(p.cell_volumes()[0, 0], np.diff(x))


def expect_rule(fractions, *fragments, **kwargs):
    with pytest.raises(ValueError) as error:
        vamir.Problem(fractions, **kwargs)
    message = str(error.value)
    for fragment in fragments:
        assert fragment in message, message
    assert "\n" not in message
    return message


def test_nan_names_cell_and_rule():
    f = two_materials()
    f[0, 1, 2, 3] = np.nan
    expect_rule(f, "fractions: cell ", "(i=3, j=2, k=1)", "the rule is finite fractions")


def test_negative_names_cell_and_rule():
    f = two_materials()
    f[:, 0, 0, 0] = [-0.5, 1.5]
    expect_rule(f, "(i=0, j=0, k=0)", "the rule is fractions >= 0")


def test_sum_off_by_1e3_names_cell_and_rule():
    f = two_materials()
    k, j, i = np.argwhere(f[1] > 0.5)[0]  # off by 1e-3 but inside [0, 1]
    f[1, k, j, i] -= 1e-3
    expect_rule(f, f"(i={i}, j={j}, k={k})", "the rule is fractions summing to 1")


def test_wrong_shapes():
    expect_rule(np.ones((4, 4)), "shape (4, 4)", "(materials, ny, nx)")
    expect_rule(np.ones((1, 2, 3, 4, 5)), "(materials, nz, ny, nx)")
    expect_rule({"a": np.ones((2, 2)), "b": np.ones((2, 3))}, "material 'b' has shape (2, 3)")
    expect_rule(two_materials(), "3 names for 2 materials", names=["a", "b", "c"])
    expect_rule(two_materials((2, 3, 4)), "coordinates along x",
                nodes=(np.arange(4.0), np.arange(4.0), np.arange(3.0)))


def test_non_increasing_coordinates():
    x = np.array([0.0, 1.0, 1.0, 2.0, 3.0])
    expect_rule(two_materials((2, 3, 4)), "nodes: x coordinate 2 is 1 after 1",
                "strictly increasing", nodes=(x, np.arange(4.0), np.arange(3.0)))
    expect_rule(two_materials(), "spacing", spacing=(1.0, -1.0, 1.0))


def test_round_trip_through_files(tmp_path):
    p = vamir.Problem(two_materials(), spacing=0.25, names=["a", "b"])
    for name in ["p.vti", "p.vtk", "p.npy"]:
        path = str(tmp_path / name)
        p.write(path)
        q = vamir.read(path, spacing=0.25) if name.endswith(".npy") else vamir.read(path)
        assert np.array_equal(q.fractions, p.fractions)
        assert np.array_equal(q.nodes[0], p.nodes[0])


def test_truncated_file_names_the_file(tmp_path):
    path = tmp_path / "cut.vti"
    vamir.generate("spheres", res=8).write(str(path))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match="cut.vti"):
        vamir.read(str(path))


def test_generate_and_unknown_case():
    p = vamir.generate("spheres", res=8)
    assert p.shape == (8, 8, 8)
    assert np.allclose(p.fractions.sum(axis=0), 1.0)
    assert "spheres" in vamir.cases()
    with pytest.raises(ValueError, match="spheres"):
        vamir.generate("no-such-case")
