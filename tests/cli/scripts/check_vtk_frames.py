#!/usr/bin/python3
"""Opens a run folder's VTK files with the VTK library (Debian python3-vtk9) and checks them
against the LAMMPS dumps beside them. Exit 0 and a summary line when all holds; otherwise a
message and exit 1. A missing VTK module is a failure (ImportError), never a skip.

usage: check_vtk_frames.py RUN_DIR [WALLS]
  RUN_DIR/frames/particles.pvd (ParaView's collection: VTK 9.1 has no reader of its own, so it
  is parsed as XML) lists the frames; each is read with vtkXMLPolyDataReader and must have a
  vertex per point, the dump frame's ids, positions, radii and forces to the last bit, and the
  .pvd's time as its TimeValue. contacts.pvd likewise: a line per row of contacts.dump and
  wall_contacts.dump. WALLS: the number of polygons walls.vtp must hold."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtkmodules.all as vtk


def to_list(a):
    """A VTK array as a list of values (one component) or tuples (numpy is not needed)."""
    n, c = a.GetNumberOfTuples(), a.GetNumberOfComponents()
    return [a.GetValue(k) for k in range(n)] if c == 1 else [a.GetTuple(k) for k in range(n)]


def fail(msg):
    print("check_vtk_frames: " + msg)
    sys.exit(1)


def read_vtp(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(path))
    r.Update()
    if r.GetErrorCode() != 0:
        fail(f"{path}: vtkXMLPolyDataReader error {r.GetErrorCode()}")
    d = r.GetOutput()
    return d


def arr(data, name):
    a = data.GetArray(name)
    if a is None:
        fail(f"no array {name}")
    return to_list(a)


def dump_frames(path):
    """{step: (columns, rows)} of a LAMMPS text dump (atoms or local entries)."""
    lines = Path(path).read_text().split("\n")
    out, i = {}, 0
    while i < len(lines) and lines[i]:
        assert lines[i] == "ITEM: TIMESTEP", lines[i]
        step, n = int(lines[i + 1]), int(lines[i + 3])
        cols = lines[i + 8].split()[2:]
        rows = [[float(v) for v in lines[i + 9 + k].split()] for k in range(n)]
        out[step] = (cols, rows)
        i += 9 + n
    return out


def collection(path):
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        fail(f"{path}: not a Collection")
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def time_value(d, where):
    t = d.GetFieldData().GetArray("TimeValue")
    if t is None:
        fail(f"{where}: no TimeValue")
    return t.GetValue(0)


def step_of(name):
    return int(name.rsplit("_", 1)[1].split(".")[0])


def check_particles(frames):
    entries = collection(frames / "particles.pvd")
    dumps = dump_frames(frames / "particles.dump")
    if len(entries) != len(dumps):
        fail(f"particles.pvd lists {len(entries)} frames, particles.dump holds {len(dumps)}")
    for t, name in entries:
        d = read_vtp(frames / name)
        n = d.GetNumberOfPoints()
        if d.GetNumberOfVerts() != n:
            fail(f"{name}: {d.GetNumberOfVerts()} vertices for {n} points")
        if time_value(d, name) != t:
            fail(f"{name}: TimeValue {time_value(d, name)} but the .pvd says {t}")
        cols, rows = dumps[step_of(name)]
        if len(rows) != n:
            fail(f"{name}: {n} points, the dump frame {len(rows)} atoms")
        c = {k: j for j, k in enumerate(cols)}
        pts = to_list(d.GetPoints().GetData()) if n else []
        pd = d.GetPointData()
        ids, radius, force, fixed = arr(pd, "id"), arr(pd, "radius"), arr(pd, "force"), arr(pd, "fixed")
        for k, row in enumerate(rows):
            if ids[k] != row[c["id"]] or radius[k] != row[c["radius"]] or fixed[k] != row[c["fixed"]]:
                fail(f"{name}: point {k} id/radius/fixed differ from the dump")
            for a, b in zip(pts[k], (row[c["x"]], row[c["y"]], row[c["z"]])):
                if a != b:
                    fail(f"{name}: point {k} position {pts[k]} differs from the dump")
            for a, b in zip(force[k], (row[c["fx"]], row[c["fy"]], row[c["fz"]])):
                if a != b:
                    fail(f"{name}: point {k} force differs from the dump")
    return len(entries)


def check_contacts(frames):
    entries = collection(frames / "contacts.pvd")
    pairs = dump_frames(frames / "contacts.dump")
    walls = dump_frames(frames / "wall_contacts.dump")
    lines = 0
    for t, name in entries:
        d = read_vtp(frames / name)
        step = step_of(name)
        want = len(pairs[step][1]) + len(walls[step][1])
        if d.GetNumberOfLines() != want:
            fail(f"{name}: {d.GetNumberOfLines()} lines, the dumps {want} contacts")
        if time_value(d, name) != t:
            fail(f"{name}: TimeValue differs from the .pvd")
        cd = d.GetCellData()
        fn = arr(cd, "fn") if want else []
        for k, row in enumerate(pairs[step][1] + walls[step][1]):
            if fn[k] != row[5]:
                fail(f"{name}: contact {k} fn {fn[k]} differs from the dump's {row[5]}")
        lines += want
    return len(entries), lines


def main():
    run = Path(sys.argv[1])
    frames = run / "frames"
    said = []
    if (frames / "particles.pvd").exists():
        said.append(f"{check_particles(frames)} particle frames")
    if (frames / "contacts.pvd").exists():
        n, lines = check_contacts(frames)
        said.append(f"{n} contact frames ({lines} lines)")
    if len(sys.argv) > 2:
        w = read_vtp(run / "walls.vtp")
        if w.GetNumberOfPolys() != int(sys.argv[2]):
            fail(f"walls.vtp: {w.GetNumberOfPolys()} polygons, want {sys.argv[2]}")
        area = 0.0
        for k in range(w.GetNumberOfCells()):
            cell = w.GetCell(k)
            p = [cell.GetPoints().GetPoint(j) for j in range(cell.GetNumberOfPoints())]
            # Half the length of the sum of the cross products of the edges' ends: the area.
            s = [0.0, 0.0, 0.0]
            for a, b in zip(p, p[1:] + p[:1]):
                s = [s[0] + a[1] * b[2] - a[2] * b[1], s[1] + a[2] * b[0] - a[0] * b[2], s[2] + a[0] * b[1] - a[1] * b[0]]
            cell_area = 0.5 * (s[0] ** 2 + s[1] ** 2 + s[2] ** 2) ** 0.5
            if not cell_area > 0:
                fail(f"walls.vtp: wall {k + 1} has no area")
            area += cell_area
        said.append(f"{w.GetNumberOfPolys()} walls, area {area:.6g}")
    print("VTK " + vtk.vtkVersion.GetVTKVersion() + ": " + ", ".join(said))


main()
