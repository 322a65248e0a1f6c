"""The max_memory keyword: reading, generating and reconstructing refused before allocating, with
a Python exception carrying the CLI's message, when the estimated peak exceeds the limit."""
import resource
import struct
import subprocess
import zlib

import pytest

import vamir


def zlib_points_vtp(points, block=1 << 20):
    """A .vtp of `points` zero points in VTK's zlib block layout and no cells: about 6 MB for
    2^28 points, which decompress to 6 GiB."""
    total = 24 * points
    blocks = (total + block - 1) // block
    last = total - (blocks - 1) * block
    full, end = zlib.compress(b"\0" * block, 9), zlib.compress(b"\0" * last, 9)
    data = struct.pack("<QQQ", blocks, block, 0 if last == block else last)
    data += struct.pack("<Q", len(full)) * (blocks - 1) + struct.pack("<Q", len(end))
    data += full * (blocks - 1) + end
    return (b'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
            b'byte_order="LittleEndian" header_type="UInt64" '
            b'compressor="vtkZLibDataCompressor">\n<PolyData>\n<Piece NumberOfPoints="%d">\n'
            b'<Points><DataArray type="Float64" NumberOfComponents="3" format="appended" '
            b'offset="0"/></Points>\n</Piece>\n</PolyData>\n<AppendedData encoding="raw">\n_'
            % points + data + b"\n</AppendedData>\n</VTKFile>\n")


def cli_error(cli, *args):
    """The CLI's one-line message for a refused run, without its `vamir: error: ` prefix."""
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    line = r.stderr.strip()
    assert "\n" not in line
    return line.removeprefix("vamir: error: ")


@pytest.fixture(scope="module")
def big_vtp(tmp_path_factory):
    path = tmp_path_factory.mktemp("budget") / "big.vtp"
    path.write_bytes(zlib_points_vtp(1 << 28))
    return str(path)


def test_mesh_decompressing_to_gigabytes_raises_the_cli_message(cli, big_vtp):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(vamir.InputError) as error:
        vamir.read_reconstruction(big_vtp, max_memory=1 << 30)
    grown_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before
    assert grown_kb < 200 * 1024
    message = str(error.value)
    assert "declaring 268435456 points" in message and "1.0 GiB (--max-memory)" in message
    assert message == cli_error(cli, "stats", big_vtp, "--max-memory", 1 << 30)
    assert isinstance(error.value, ValueError)


def test_truth_surface_within_the_limit_only(cli, big_vtp, tmp_path):
    problem = vamir.generate("spheres", res=6)
    mesh = vamir.reconstruct(problem, strategy="plic")
    with pytest.raises(ValueError, match="estimated peak memory"):
        vamir.truth_distance(problem, mesh, ["shell1=" + big_vtp], max_memory=1 << 30)


def test_fraction_file_over_the_limit(cli, tmp_path):
    path = str(tmp_path / "s.vti")
    vamir.generate("spheres", res=32).write(path)
    with pytest.raises(vamir.InputError) as error:
        vamir.read(path, max_memory=100_000)
    assert str(error.value) == cli_error(cli, "info", path, "--max-memory", 100_000)
    assert vamir.read(path, max_memory=64 << 20).shape == (32, 32, 32)


def test_generate_seed_reconstruct_and_compare_over_the_limit(cli, tmp_path):
    with pytest.raises(ValueError, match="100 MiB"):
        vamir.generate("spheres", res=256, max_memory=100 << 20)
    problem = vamir.generate("spheres", res=6)
    path = str(tmp_path / "s.vti")
    problem.write(path)
    expected = cli_error(cli, "reconstruct", path, "-o", tmp_path / "o.vtp", "--D", 16,
                         "--max-memory", "8M")
    with pytest.raises(vamir.InputError) as error:
        vamir.reconstruct(problem, D=16, max_memory=8 << 20)
    assert str(error.value) == expected
    with pytest.raises(vamir.InputError, match="estimated peak memory"):
        vamir.seed(problem, D=16, max_memory=8 << 20)
    with pytest.raises(vamir.InputError, match="estimated peak memory"):
        vamir.compare(problem, ["plic"], D=16, max_memory=8 << 20)


def test_small_inputs_within_a_small_limit(tmp_path):
    problem = vamir.generate("junction", max_memory=16 << 20)
    mesh = vamir.reconstruct(problem, strategy="plic", max_memory=16 << 20)
    path = str(tmp_path / "j.vtp")
    mesh.write(path)
    again = vamir.read_reconstruction(path, max_memory=16 << 20)
    assert len(again.faces) == len(mesh.faces)
    with pytest.raises(vamir.InputError, match="above the limit of 4.0 KiB"):
        vamir.read_reconstruction(path, max_memory=4096)


def test_max_memory_must_be_a_positive_size():
    for bad in (0, -1, 1 << 62):
        with pytest.raises(vamir.UsageError, match="max_memory"):
            vamir.generate("junction", max_memory=bad)
