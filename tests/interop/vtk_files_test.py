"""VTK particle files as other codes write them, made with VTK's own writers (python3-vtk9) and
with meshio, in every encoding: kin reads each back equal, column by column (bit for bit for
Float64 data), to the arrays written; the files kin writes read back through VTK's readers equal
to what kin wrote; malformed files get one line and exit 1.
Usage: vtk_files_test.py TOOLS_DIR"""
import os
import re
import sys
import tempfile

try:
    import numpy as np
    import vtk
    from vtk.util import numpy_support
except ImportError as e:
    print(f"SKIP: {e}; 'make deps' installs python3-vtk9")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from kin_checks import check, finish, run  # noqa: E402


def read_kin(path, extra=()):
    """kin's frames of path as a list of {column: numpy array}, through the extxyz stream."""
    result = run("kin-convert", *extra, path, "-")
    if result.returncode != 0:
        raise RuntimeError(result.stderr)
    frames = []
    lines = result.stdout.split("\n")
    k = 0
    while k < len(lines) and lines[k]:
        n = int(lines[k])
        header = lines[k + 1]
        props = header.split("Properties=")[1].split()[0].split(":")
        names = []
        for i in range(0, len(props), 3):
            name, count = props[i], int(props[i + 2])
            if name == "pos":
                names += ["x", "y", "z"]
            elif name == "velo":
                names += ["vx", "vy", "vz"]
            elif count == 1:
                names.append(name)
            else:
                names += [name + c for c in "xyz"[:count]]
        rows = [lines[k + 2 + i].split() for i in range(n)]
        frames.append({c: np.array([float(r[j]) for r in rows]) for j, c in enumerate(names)})
        frames[-1]["_header"] = header
        k += 2 + n
    return frames


rng = np.random.default_rng(7)
n = 300
positions = rng.uniform(0.0, 10.0, (n, 3))
velocities = rng.normal(size=(n, 3))
omegas = rng.normal(size=(n, 3))
radii = rng.uniform(0.4, 0.6, n)
ids = np.arange(100, 100 + n, dtype=np.int64)
types = rng.integers(1, 3, n).astype(np.int32)


def polydata(names, float_type=np.float64, int_type=np.int64):
    """A point set with the arrays under the given names (kin column -> file name)."""
    pd = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(positions.astype(float_type), deep=True))
    pd.SetPoints(pts)
    verts = vtk.vtkCellArray()
    for i in range(n):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    pd.SetVerts(verts)
    arrays = {"v": velocities, "omega": omegas, "radius": radii, "diameter": 2 * radii, "id": ids, "type": types}
    for kin_name, file_name in names.items():
        data = arrays[kin_name]
        if data.dtype.kind == "f":
            data = data.astype(float_type)
        else:
            data = data.astype(int_type)
        a = numpy_support.numpy_to_vtk(data, deep=True)
        a.SetName(file_name)
        pd.GetPointData().AddArray(a)
    return pd


def to_unstructured(pd):
    f = vtk.vtkAppendFilter()
    f.AddInputData(pd)
    f.Update()
    return f.GetOutput()


def write(data, path, mode, compress, header64=False):
    writer = vtk.vtkXMLPolyDataWriter() if path.endswith(".vtp") else vtk.vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
     "appended": writer.SetDataModeToAppended}[mode]()
    if mode == "appended_base64" or mode == "appended":
        writer.SetEncodeAppendedData(False)
    if compress:
        writer.SetCompressorTypeToZLib()
    else:
        writer.SetCompressorTypeToNone()
    if header64:
        writer.SetHeaderTypeToUInt64()
    if not writer.Write():
        raise RuntimeError("vtk could not write " + path)


LIGGGHTS = {"v": "v", "omega": "omega", "radius": "radius", "id": "id", "type": "type"}
MERCURY = {"v": "Velocity", "radius": "Radius", "id": "Id", "type": "Species"}
YADE = {"v": "linVelVec", "omega": "angVelVec", "radius": "radii", "id": "id"}
MFIX = {"v": "Velocity", "diameter": "Diameter"}


def expect_equal(path, names, precision="float64", points=None, extra=()):
    """precision: float64 (bit for bit), float32 (bit for bit to the arrays rounded to Float32), or
    a relative tolerance for text written with fewer digits than a double needs; points: the same
    for the positions alone, if they differ."""
    try:
        frame = read_kin(path, extra)[0]
    except RuntimeError as e:
        check(False, f"{path}: kin could not read it: {e}")
        return
    order = np.argsort(frame["id"]) if "id" in names else np.arange(n)
    want = {"x": positions[:, 0], "y": positions[:, 1], "z": positions[:, 2]}
    if "v" in names:
        want.update(vx=velocities[:, 0], vy=velocities[:, 1], vz=velocities[:, 2])
    if "omega" in names:
        want.update(omegax=omegas[:, 0], omegay=omegas[:, 1], omegaz=omegas[:, 2])
    if "radius" in names or "diameter" in names:
        want["radius"] = radii
    if "id" in names:
        want["id"] = ids
    if "type" in names:
        want["type"] = types
    for column, values in want.items():
        if column not in frame:
            check(False, f"{path}: no column {column} (has {sorted(frame)})")
            continue
        got = frame[column][order]
        want_precision = points if points and column in "xyz" else precision
        if want_precision == "float64" or values.dtype.kind != "f":
            ok = np.array_equal(got, values)
        elif want_precision == "float32":
            ok = np.array_equal(got, values.astype(np.float32).astype(np.float64))
        else:
            ok = np.allclose(got, values, rtol=want_precision, atol=0)
        check(ok, f"{path}: column {column} differs (max {np.max(np.abs(got - values))})")


with tempfile.TemporaryDirectory() as tmp:
    os.chdir(tmp)
    # Every encoding VTK writes, for PolyData and UnstructuredGrid, Float64 and Int64 or Int32.
    k = 0
    for grid in ("vtp", "vtu"):
        for mode in ("ascii", "binary", "appended"):
            for compress in (False, True):
                if mode == "ascii" and compress:
                    continue
                for header64 in (False, True):
                    for int_type in (np.int64, np.int32):
                        k += 1
                        path = f"f{k}.{grid}"
                        data = polydata(LIGGGHTS, np.float64, int_type)
                        write(data if grid == "vtp" else to_unstructured(data), path, mode, compress, header64)
                        expect_equal(path, LIGGGHTS)
    # Appended data encoded in base64.
    data = polydata(LIGGGHTS)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName("b64.vtp")
    w.SetInputData(data)
    w.SetDataModeToAppended()
    w.SetEncodeAppendedData(True)
    w.Write()
    expect_equal("b64.vtp", LIGGGHTS)
    # Big-endian files (VTK writes them on request), Float64, Int64 and Int32, raw and zlib.
    for k, (int_type, compress) in enumerate(((np.int64, False), (np.int32, True))):
        w = vtk.vtkXMLPolyDataWriter()
        w.SetFileName(f"big{k}.vtp")
        w.SetInputData(polydata(LIGGGHTS, np.float64, int_type))
        w.SetByteOrderToBigEndian()
        w.SetDataModeToAppended()
        w.SetEncodeAppendedData(False)
        w.SetCompressorTypeToZLib() if compress else w.SetCompressorTypeToNone()
        w.Write()
        check('byte_order="BigEndian"' in open(f"big{k}.vtp", "rb").read(400).decode("latin-1"), "VTK wrote no big-endian file")
        expect_equal(f"big{k}.vtp", LIGGGHTS)
    # Float32 (what most DEM codes write): read, and a warning about precision.
    write(polydata(LIGGGHTS, np.float32, np.int32), "f32.vtp", "binary", True)
    expect_equal("f32.vtp", LIGGGHTS, "float32")
    r = run("kin-pdf", "-c", "vx", "f32.vtp")
    check(r.returncode == 0 and "warning: f32.vtp: positions are Float32" in r.stderr, f"no Float32 warning: {r.stderr}")
    # Other codes' names.
    for label, names in (("mercury", MERCURY), ("yade", YADE), ("mfix", MFIX)):
        write(polydata(names), f"{label}.vtp", "binary", True)
        expect_equal(f"{label}.vtp", names)
    info = run("kin-info", "mfix.vtp").stdout
    check("note: no ids in the file" in info and "periodic: no no no" in info, f"mfix: {info}")
    # Parallel pieces (pvtp, pvtu) and a pvd collection of them.
    # A static data set is written whole into every piece; a piece filter upstream splits it as a
    # parallel run's ranks would (100 points in each of the three files).
    for grid, writer_class in (("pvtp", vtk.vtkXMLPPolyDataWriter), ("pvtu", vtk.vtkXMLPUnstructuredGridWriter)):
        pieces = vtk.vtkExtractPolyDataPiece()
        pieces.SetInputData(polydata(LIGGGHTS))
        last = pieces
        if grid == "pvtu":
            last = vtk.vtkAppendFilter()
            last.SetOutputPointsPrecision(vtk.vtkAlgorithm.DOUBLE_PRECISION)
            last.SetInputConnection(pieces.GetOutputPort())
        w = writer_class()
        w.SetFileName(f"par.{grid}")
        w.SetInputConnection(last.GetOutputPort())
        w.SetNumberOfPieces(3)
        w.SetStartPiece(0)
        w.SetEndPiece(2)
        w.Write()
        sizes = [open(f"par_{k}.{grid[1:]}").read().count(f'NumberOfPoints="{n // 3}"') for k in range(3)]
        check(sizes == [1, 1, 1], f"par.{grid}: VTK did not write three pieces of {n // 3} points")
        # vtkExtractPolyDataPiece rounds the points to Float32, as many DEM codes write them.
        expect_equal(f"par.{grid}", LIGGGHTS, points="float32")
    with open("series.pvd", "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n'
                '<DataSet timestep="2.5" part="0" file="f2.vtp"/>\n<DataSet timestep="0.5" part="0" file="par.pvtp"/>\n'
                '</Collection>\n</VTKFile>\n')
    frames = read_kin("series.pvd")
    check(len(frames) == 2 and "Time=0.5" in frames[0]["_header"] and "Time=2.5" in frames[1]["_header"],
          "pvd: not two frames in timestep order")
    # A LIGGGHTS box beside the data: <stem>_boundingBox.vtr (orthogonal) and .vtu (triclinic).
    rg = vtk.vtkRectilinearGrid()
    rg.SetDimensions(2, 2, 2)
    for axis, (lo, hi) in enumerate(((-1.0, 11.0), (-2.0, 12.0), (-0.5, 10.5))):
        c = numpy_support.numpy_to_vtk(np.array([lo, hi]), deep=True)
        (rg.SetXCoordinates, rg.SetYCoordinates, rg.SetZCoordinates)[axis](c)
    w = vtk.vtkXMLRectilinearGridWriter()
    w.SetFileName("f1_boundingBox.vtr")
    w.SetInputData(rg)
    w.Write()
    info = run("kin-info", "f1.vtp").stdout
    # Extents only: no axis is periodic unless the user says (LIGGGHTS's box files hold no
    # boundary flags), and the note says so.
    check("box lo: -1 -2 -0.5" in info and "box hi: 11 12 10.5" in info and "periodic: no no no" in info
          and "holds extents only: no axis is taken as periodic" in info, f"vtr box: {info}")
    r = run("kin-convert", "--periodic", "x,y", "f1.vtp", "-")
    check('pbc="T T F"' in r.stdout and "holds extents only" not in r.stderr,
          f"vtr box, --periodic x,y: {r.stdout[:300]} {r.stderr}")
    # Numbered series given as many inputs: read in the order of their numbers.
    for step in (500, 1500, 1000):
        write(polydata(LIGGGHTS), f"dump_{step}.vtp", "binary", True)
    r = run("kin-convert", "dump_1500.vtp", "dump_500.vtp", "dump_1000.vtp", "-")
    steps = [line.split("Timestep=")[1].split()[0] for line in r.stdout.split("\n") if "Timestep=" in line]
    check(steps == ["500", "1000", "1500"], f"series order: {steps}")

    # meshio's writer (ascii, and binary with zlib).
    try:
        import meshio
        for binary in (False, True):
            mesh = meshio.Mesh(positions, [("vertex", np.arange(n).reshape(-1, 1))],
                               point_data={"Velocity": velocities, "Radius": radii, "Id": ids})
            meshio.write(f"meshio{int(binary)}.vtu", mesh, binary=binary)
            # meshio's ascii writer keeps 11 digits after the point.
            expect_equal(f"meshio{int(binary)}.vtu", {"v": "Velocity", "radius": "Radius", "id": "Id"},
                         "float64" if binary else 1e-11)
    except ImportError:
        print("note: meshio not installed; its files not tested")

    # kin's own files through VTK's readers: every column, every bit.
    # (The positions inside the tilted cell: kin wraps positions into it.)
    inside = positions.copy()
    inside[:, 0] = 0.75 * positions[:, 0] + 0.25 * positions[:, 1]
    source = "kin_source.xyz"
    with open(source, "w") as f:
        f.write(f"{n}\nLattice=\"10 0 0 2.5 10 0 0 0 10\" Properties=id:I:1:pos:R:3:velo:R:3:radius:R:1:eps_s:R:1 "
                f"pbc=\"T T T\" Time=1.5 Timestep=300 shear_rate=0.25\n")
        eps = rng.normal(size=n)
        for i in range(n):
            f.write(f"{ids[i]} {inside[i,0]!r} {inside[i,1]!r} {inside[i,2]!r} {velocities[i,0]!r} "
                    f"{velocities[i,1]!r} {velocities[i,2]!r} {radii[i]!r} {eps[i]!r}\n")
    for ext in ("vtp", "vtu"):
        r = run("kin-convert", source, f"kin.{ext}")
        check(r.returncode == 0, f"kin-convert to {ext}: {r.stderr}")
        reader = vtk.vtkXMLPolyDataReader() if ext == "vtp" else vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(f"kin.{ext}")
        reader.Update()
        out = reader.GetOutput()
        pts = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
        check(np.array_equal(pts, inside), f"kin.{ext}: points differ through VTK")
        pd = out.GetPointData()
        for name, want in (("v", velocities), ("radius", radii), ("eps_s", eps), ("id", ids)):
            a = pd.GetArray(name)
            check(a is not None and np.array_equal(numpy_support.vtk_to_numpy(a), want), f"kin.{ext}: {name} through VTK")
        back = read_kin(f"kin.{ext}")[0]
        check("shear_rate=0.25" in back["_header"] and 'Lattice="10 0 0 2.5 10 0 0 0 10"' in back["_header"],
              f"kin.{ext} read back by kin: {back['_header']}")

    # A glob over a LIGGGHTS folder names the box files too: beside their data files they are
    # boxes, not frames; alone, an error.
    check(os.path.exists("kin_boundingBox.vtu"), "kin wrote no box file beside kin.vtu")
    r = run("kin-convert", "kin.vtu", "kin_boundingBox.vtu", "-")
    check(r.returncode == 0 and r.stdout.count("Properties=") == 1 and "are the box files of the VTK files" in r.stderr,
          f"box file among the inputs: exit {r.returncode}, {r.stdout.count('Properties=')} frames, {r.stderr!r}")
    r = run("kin-info", "kin_boundingBox.vtu")
    check(r.returncode == 1 and "a box file" in r.stderr, f"box file read alone: {r.returncode} {r.stderr!r}")

    # Malformed files: one line, exit 1.
    good = open("f5.vtp", "rb").read()  # binary, uncompressed
    text = good.decode("latin-1")
    cases = {
        "cut.vtp": good[: len(good) // 2],
        "count.vtp": text.replace(f'NumberOfPoints="{n}"', f'NumberOfPoints="{n + 5}"').encode("latin-1"),
        "base64.vtp": re.sub(r'(<DataArray[^>]*format="binary"[^>]*>)', r"\1!!", text, count=1).encode("latin-1"),
        "nopoints.vtp": text.replace("<Points>", "<Pointz>").replace("</Points>", "</Pointz>").encode("latin-1"),
    }
    zgood = open("f9.vtp", "rb").read().decode("latin-1")  # binary, zlib
    i = re.search(r'<DataArray[^>]*format="binary"[^>]*>', zgood).end() + 40  # past the block header
    cases["zlib.vtp"] = (zgood[:i] + ("A" * 8) + zgood[i + 8:]).encode("latin-1")
    with open("missing.pvtp", "w") as f:
        f.write(open("par.pvtp").read().replace("par_2.vtp", "nosuch_2.vtp"))
    with open("mismatched.pvtp", "w") as f:  # a piece with other arrays than the first
        f.write(open("par.pvtp").read().replace("par_2.vtp", "mfix.vtp"))
    # Issue 22, item 19: raw appended data with UInt64 headers, the file's header_type edited to
    # UInt32: the low half of each size is right, the data is read from 4 bytes too early.
    write(polydata(LIGGGHTS), "h64.vtp", "appended", False, header64=True)
    raw = open("h64.vtp", "rb").read()
    check(b'header_type="UInt64"' in raw, "VTK did not write UInt64 headers")
    cases["h32.vtp"] = raw.replace(b'header_type="UInt64"', b'header_type="UInt32"')
    check(run("kin-convert", "h64.vtp", "-").returncode == 0, "the UInt64 file itself is refused")
    for name, data in cases.items():
        with open(name, "wb") as f:
            f.write(data)
    for name in list(cases) + ["missing.pvtp", "mismatched.pvtp"]:
        r = run("kin-convert", name, "-")
        check(r.returncode == 1 and r.stderr.count("\n") == 1 and r.stderr.startswith("kin-convert: error: "),
              f"{name}: exit {r.returncode}, stderr {r.stderr!r}")

finish()
