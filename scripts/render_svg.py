#!/usr/bin/env python3
"""Render a polygon mesh to a shaded SVG picture, to look at auxmesh results without Blender.

    python3 scripts/render_svg.py IN OUT.svg [--azimuth DEG] [--elevation DEG] [--width PX] [--edges]
                                  [--up x|y|z] [--two-sided] [--background COLOUR]

IN is a PLY (ASCII as `auxmesh extract` writes it, or binary), an OBJ (v / f lines; v/vt/vn corners
allowed) or an STL (binary or ASCII). Faces with per-face colours (PLY red/green/blue, e.g. the bow
tie kinds of `auxmesh extract`) keep them; all other faces are light grey.

The view is orthographic. The viewer sits at --azimuth degrees (default 30) around the --up axis
(default z; use --up y for meshes modelled y-up, such as models/wingnut.obj) and --elevation
degrees (default 20) above the horizontal plane; azimuth 0 looks from -y with x to the right (from
+z with --up y), and a positive azimuth moves the viewer counter-clockwise seen from above. Faces
turned away from the viewer are culled (faces are counter-clockwise seen from outside; --two-sided
draws them too, for open surfaces); the rest are painted far to near by mean depth (painter's
algorithm) and Lambert shaded: the face colour lit from the viewer's upper left, plus ambient.
--edges outlines each polygon with a thin dark stroke; without it each polygon gets a stroke of its
own fill colour to hide anti-aliasing seams. The picture is --width pixels wide (default 800), the
mesh fitted in with a small margin; its height follows the mesh (at most three widths). The SVG has
one <polygon> per visible face, coordinates rounded to 0.1 px, colours as #rrggbb. A non-planar
face (bow ties can be) seen partly from the front and partly from behind is filled with a <path>
of its front-facing fan triangles instead, so that silhouettes get no notches; with --edges its
outline is still one <polygon>. 50,000 faces take a second or two.

Examples:
    ./build/auxmesh extract quads.obj -o bowties.ply
    python3 scripts/render_svg.py bowties.ply bowties.svg --edges
    python3 scripts/render_svg.py lattice.stl lattice.svg --azimuth 45 --elevation 30 --width 1200
"""

import argparse
import math
import os
import struct
import sys

GREY = (200, 200, 200)
EDGE_COLOUR = "#1f1f1f"
AMBIENT = 0.35
MARGIN = 0.04  # of the picture width, on each side


class MeshError(Exception):
    pass


# ----------------------------------------------------------------------------------------- readers

PLY_TYPES = {
    "char": "b", "int8": "b", "uchar": "B", "uint8": "B",
    "short": "h", "int16": "h", "ushort": "H", "uint16": "H",
    "int": "i", "int32": "i", "uint": "I", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise MeshError(f"{path}: not a PLY file (no 'ply' / 'end_header')")
    body = data.index(b"\n", end) + 1
    fmt = None
    elements = []  # [name, count, [(name, type, list_count_type or None)]]
    for line in data[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append([w[1], int(w[2]), []])
        elif w[0] == "property":
            if not elements:
                raise MeshError(f"{path}: property before any element")
            if w[1] == "list":
                elements[-1][2].append((w[4], w[3], w[2]))
            else:
                elements[-1][2].append((w[2], w[1], None))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise MeshError(f"{path}: unknown PLY format {fmt!r}")
    for _, _, props in elements:
        for _, t, ct in props:
            if t not in PLY_TYPES or (ct is not None and ct not in PLY_TYPES):
                raise MeshError(f"{path}: unknown PLY property type {t!r}")

    verts, faces, colours = [], [], []
    any_colour = False

    def handle(name, props, rows):
        # rows: list of per-entry value lists, one value (or list) per property
        nonlocal any_colour
        names = [p[0] for p in props]
        if name == "vertex":
            try:
                ix, iy, iz = names.index("x"), names.index("y"), names.index("z")
            except ValueError:
                raise MeshError(f"{path}: vertex element without x, y, z")
            verts.extend((float(r[ix]), float(r[iy]), float(r[iz])) for r in rows)
        elif name == "face":
            il = next((k for k, p in enumerate(props) if p[2] is not None and p[0] in ("vertex_indices", "vertex_index")),
                      next((k for k, p in enumerate(props) if p[2] is not None), None))
            if il is None:
                raise MeshError(f"{path}: face element without a vertex index list")
            rgb = [names.index(c) if c in names else None for c in ("red", "green", "blue")]
            if None in rgb:
                rgb = [names.index(c) if c in names else None for c in ("r", "g", "b")]
            scale = [255.0 if c is not None and props[c][1] in ("float", "float32", "double", "float64") else 1.0
                     for c in rgb]
            has = None not in rgb
            any_colour = any_colour or has
            for r in rows:
                faces.append([int(v) for v in r[il]])
                colours.append(tuple(max(0, min(255, int(round(float(r[c]) * s)))) for c, s in zip(rgb, scale))
                               if has else None)

    if fmt == "ascii":
        tokens = data[body:].split()
        pos = 0
        for name, count, props in elements:
            rows = []
            simple = all(p[2] is None for p in props)
            n = len(props)
            for _ in range(count):
                if simple:
                    rows.append(tokens[pos:pos + n])
                    pos += n
                else:
                    row = []
                    for _, _, ct in props:
                        if ct is None:
                            row.append(tokens[pos])
                            pos += 1
                        else:
                            k = int(tokens[pos])
                            row.append(tokens[pos + 1:pos + 1 + k])
                            pos += 1 + k
                    rows.append(row)
            if pos > len(tokens):
                raise MeshError(f"{path}: file ends inside element {name!r}")
            if name in ("vertex", "face"):
                handle(name, props, rows)
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        pos = body
        for name, count, props in elements:
            rows = []
            try:
                if all(p[2] is None for p in props):
                    st = struct.Struct(order + "".join(PLY_TYPES[p[1]] for p in props))
                    size = st.size * count
                    rows = list(st.iter_unpack(data[pos:pos + size])) if count else []
                    if len(rows) != count:
                        raise struct.error("short")
                    pos += size
                else:
                    parts = [(struct.Struct(order + PLY_TYPES[ct]) if ct else None, struct.Struct(order + PLY_TYPES[t]),
                              PLY_TYPES[t]) for _, t, ct in props]
                    for _ in range(count):
                        row = []
                        for cs, vs, code in parts:
                            if cs is None:
                                row.append(vs.unpack_from(data, pos)[0])
                                pos += vs.size
                            else:
                                k = cs.unpack_from(data, pos)[0]
                                pos += cs.size
                                row.append(struct.unpack_from(order + code * k, data, pos))
                                pos += vs.size * k
                        rows.append(row)
            except struct.error:
                raise MeshError(f"{path}: file ends inside element {name!r}")
            if name in ("vertex", "face"):
                handle(name, props, rows)
    if not any_colour:
        colours = [None] * len(faces)
    return verts, faces, colours


def read_obj(path):
    verts, faces = [], []
    with open(path, "r", errors="replace") as f:
        for line in f:
            if line.startswith("v "):
                w = line.split()
                verts.append((float(w[1]), float(w[2]), float(w[3])))
            elif line.startswith("f "):
                face = []
                for c in line.split()[1:]:
                    i = int(c.split("/", 1)[0])
                    face.append(i - 1 if i > 0 else len(verts) + i)
                faces.append(face)
    return verts, faces, [None] * len(faces)


def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    verts, faces = [], []
    binary = len(data) >= 84 and 84 + 50 * struct.unpack_from("<I", data, 80)[0] == len(data)
    if not binary and data.lstrip()[:5].lower() != b"solid" and len(data) >= 84:
        binary = True  # not text; trust the triangle count as far as the data goes
    if binary:
        count = min(struct.unpack_from("<I", data, 80)[0], (len(data) - 84) // 50)
        st = struct.Struct("<12x9f2x")
        for k, t in enumerate(st.iter_unpack(data[84:84 + 50 * count])):
            verts.extend(((t[0], t[1], t[2]), (t[3], t[4], t[5]), (t[6], t[7], t[8])))
            faces.append([3 * k, 3 * k + 1, 3 * k + 2])
    else:
        tokens = data.split()
        face = []
        i = 0
        n = len(tokens)
        while i < n:
            t = tokens[i].lower()
            if t == b"vertex":
                face.append(len(verts))
                verts.append((float(tokens[i + 1]), float(tokens[i + 2]), float(tokens[i + 3])))
                i += 4
                continue
            if t == b"endloop":
                if len(face) >= 3:
                    faces.append(face)
                face = []
            i += 1
    return verts, faces, [None] * len(faces)


def read_mesh(path):
    ext = os.path.splitext(path)[1].lower()
    readers = {".ply": read_ply, ".obj": read_obj, ".stl": read_stl}
    if ext not in readers:
        raise MeshError(f"{path}: unknown mesh format {ext!r} (PLY, OBJ or STL)")
    verts, faces, colours = readers[ext](path)
    n = len(verts)
    for face in faces:
        for v in face:
            if not 0 <= v < n:
                raise MeshError(f"{path}: face refers to vertex {v + 1} of {n}")
    return verts, faces, colours


# ---------------------------------------------------------------------------------------- renderer

def camera_basis(azimuth, elevation, up):
    """Right, screen-up and towards-viewer unit vectors, in world coordinates."""
    a, e = math.radians(azimuth), math.radians(elevation)
    # In a z-up frame: viewer direction, right = forward x up, screen up = right x forward.
    c = (math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e))
    r = (math.cos(a), math.sin(a), 0.0)
    u = (-math.sin(a) * math.sin(e), math.cos(a) * math.sin(e), math.cos(e))
    # Rotate the z-up frame onto the chosen up axis: for up y, (x, y, z) -> world (x, z, -y), so
    # azimuth 0 looks from +z with x to the right; for up x, -> world (z, x, y).
    if up == "y":
        perm = lambda v: (v[0], v[2], -v[1])
    elif up == "x":
        perm = lambda v: (v[2], v[0], v[1])
    else:
        perm = lambda v: v
    return perm(r), perm(u), perm(c)


def folds(face, X, Y, mx, my):
    """Whether the face's fan of triangles around (mx, my) has a real part (over 2% of the
    on-screen area) on each side: some facing the viewer and some away."""
    front = back = 0.0
    j = face[-1]
    for i in face:
        a = (X[j] - mx) * (Y[i] - my) - (X[i] - mx) * (Y[j] - my)
        if a > 0.0:
            front += a
        else:
            back -= a
        j = i
    return min(front, back) > 0.02 * (front + back)


def star_centre(face, X, Y, Z, nx, ny, nz):
    """A point from which the face's fan of triangles all turn the face's way (normal n), in 3D:
    the vertex mean, else the midpoint of a diagonal between opposite corners (a bow tie's waist).
    None if there is none of those."""
    n = len(face)
    candidates = [(sum(X[i] for i in face) / n, sum(Y[i] for i in face) / n, sum(Z[i] for i in face) / n)]
    for k in range((n + 1) // 2):
        a, b = face[k], face[(k + n // 2) % n]
        candidates.append(((X[a] + X[b]) / 2, (Y[a] + Y[b]) / 2, (Z[a] + Z[b]) / 2))
    for mx, my, mz in candidates:
        j = face[-1]
        for i in face:
            ax, ay, az = X[j] - mx, Y[j] - my, Z[j] - mz
            bx, by, bz = X[i] - mx, Y[i] - my, Z[i] - mz
            if (ay * bz - az * by) * nx + (az * bx - ax * bz) * ny + (ax * by - ay * bx) * nz <= 0.0:
                break
            j = i
        else:
            return mx, my, mz
    return None


def front_normal(face, X, Y, Z, m):
    """Sum of the normals of the fan triangles around m that face the viewer (+Z)."""
    mx, my, mz = m
    sx = sy = sz = 0.0
    j = face[-1]
    for i in face:
        ax, ay, az = X[j] - mx, Y[j] - my, Z[j] - mz
        bx, by, bz = X[i] - mx, Y[i] - my, Z[i] - mz
        tz = ax * by - ay * bx
        if tz > 0.0:
            sx += ay * bz - az * by
            sy += az * bx - ax * bz
            sz += tz
        j = i
    return sx, sy, sz


def render(verts, faces, colours, azimuth=30.0, elevation=20.0, width=800, edges=False, up="z",
           two_sided=False, background="white"):
    (rx, ry, rz), (ux, uy, uz), (cx, cy, cz) = camera_basis(azimuth, elevation, up)
    used = sorted({v for f in faces for v in f}) if faces else []
    X = [0.0] * len(verts)
    Y = [0.0] * len(verts)
    Z = [0.0] * len(verts)
    for i, (x, y, z) in enumerate(verts):
        X[i] = x * rx + y * ry + z * rz
        Y[i] = x * ux + y * uy + z * uz
        Z[i] = x * cx + y * cy + z * cz

    # Light from the viewer's upper left, in camera coordinates (right, up, towards viewer).
    lx, ly, lz = -0.45, 0.55, 0.70
    ln = math.sqrt(lx * lx + ly * ly + lz * lz)
    lx, ly, lz = lx / ln, ly / ln, lz / ln

    visible = []  # (depth, face index, intensity, centre of a folded face or None)
    for k, face in enumerate(faces):
        n = len(face)
        if n < 3:
            continue
        nx = ny = nz = 0.0
        depth = 0.0
        j = face[-1]
        xj, yj, zj = X[j], Y[j], Z[j]
        for i in face:
            xi, yi, zi = X[i], Y[i], Z[i]
            # Newell's normal, in camera coordinates; nz is twice the signed screen area.
            nx += (yj - yi) * (zj + zi)
            ny += (zj - zi) * (xj + xi)
            nz += (xj - xi) * (yj + yi)
            depth += zi
            xj, yj, zj = xi, yi, zi
        # A face with more than three corners need not be flat: bow ties fold across the surface.
        # Seen near a silhouette such a face can turn partly towards the viewer and partly away;
        # its outline then crosses itself, and filling it would leave notches in the picture. So
        # a face whose fan of triangles around a centre that sees all of it in 3D (star_centre)
        # has triangles on both sides on screen is "folded": it is filled with the fan triangles
        # that face the viewer. (Faces without such a centre are taken as they are.)
        centre = None
        if n > 3 and folds(face, X, Y, sum(X[i] for i in face) / n, sum(Y[i] for i in face) / n):
            centre = star_centre(face, X, Y, Z, nx, ny, nz)
            if centre is not None and not folds(face, X, Y, centre[0], centre[1]):
                centre = None
        if centre is None:
            if nz < 0.0:
                if not two_sided:
                    continue
            elif nz == 0.0:
                continue  # edge-on or degenerate
        if two_sided and nz < 0.0:
            nx, ny, nz = -nx, -ny, -nz
        elif centre is not None:
            nx, ny, nz = front_normal(face, X, Y, Z, centre)  # shade the part that is seen
        length = math.sqrt(nx * nx + ny * ny + nz * nz)
        if length == 0.0:
            continue
        lambert = (nx * lx + ny * ly + nz * lz) / length
        visible.append((depth / n, k, AMBIENT + (1.0 - AMBIENT) * max(0.0, lambert), centre))
    visible.sort()

    # Fit the used vertices' projection into the picture.
    if used:
        xs = [X[i] for i in used]
        ys = [Y[i] for i in used]
        x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    else:
        x0 = x1 = y0 = y1 = 0.0
    margin = MARGIN * width
    scale = min((width - 2 * margin) / max(x1 - x0, 1e-300), (3 * width - 2 * margin) / max(y1 - y0, 1e-300))
    if not math.isfinite(scale) or scale <= 0.0:
        scale = 1.0  # a single point
    height = max(1, int(math.ceil((y1 - y0) * scale + 2 * margin)))
    ox = margin + 0.5 * ((width - 2 * margin) - (x1 - x0) * scale) - x0 * scale
    oy = margin + y1 * scale
    # Screen coordinates in tenths of a pixel, as integers, for compact text.
    PX = {}
    PY = {}
    for i in used:
        PX[i] = int(round((ox + X[i] * scale) * 10))
        PY[i] = int(round((oy - Y[i] * scale) * 10))

    def coord(t):
        return str(t // 10) if t % 10 == 0 else ("-" if t < 0 else "") + f"{abs(t) // 10}.{abs(t) % 10}"

    cx_ = {}
    cy_ = {}
    for i in used:
        cx_[i] = coord(PX[i])
        cy_[i] = coord(PY[i])

    if edges:
        # Thin: a tenth of the mean on-screen edge length, within 0.15 .. 0.8 px.
        total = count = 0
        for _, k, _, _ in visible[:: max(1, len(visible) // 2000)]:
            f = faces[k]
            for a, b in zip(f, f[1:] + f[:1]):
                total += math.hypot(PX[a] - PX[b], PY[a] - PY[b]) / 10
                count += 1
        stroke_width = min(0.8, max(0.15, 0.1 * total / count)) if count else 0.5
        group = f'<g stroke="{EDGE_COLOUR}" stroke-width="{stroke_width:.2g}" stroke-linejoin="round">'
    else:
        group = '<g stroke-width="0.6" stroke-linejoin="round">'

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}">\n']
    if background and background != "none":
        out.append(f'<rect width="100%" height="100%" fill="{background}"/>\n')
    out.append(group + "\n")
    cache = {}
    for _, k, shade, centre in visible:
        base = colours[k] or GREY
        key = (base, int(shade * 255))
        fill = cache.get(key)
        if fill is None:
            s = key[1] / 255
            fill = "#%02x%02x%02x" % tuple(min(255, int(round(c * s))) for c in base)
            cache[key] = fill
        face = faces[k]
        pts = " ".join(cx_[i] + "," + cy_[i] for i in face)
        if centre is not None:
            # Fill the fan triangles that face the viewer (all of them, turned alike, if two-sided),
            # then draw the outline over them.
            mx, my = centre[0], centre[1]
            m = coord(int(round((ox + mx * scale) * 10))) + "," + coord(int(round((oy - my * scale) * 10)))
            parts = []
            j = face[-1]
            for i in face:
                a = (X[j] - mx) * (Y[i] - my) - (X[i] - mx) * (Y[j] - my)
                if a > 0.0:
                    parts.append(f"M{m} {cx_[j]},{cy_[j]} {cx_[i]},{cy_[i]}Z")
                elif a < 0.0 and two_sided:
                    parts.append(f"M{m} {cx_[i]},{cy_[i]} {cx_[j]},{cy_[j]}Z")
                j = i
            out.append(f'<path d="{"".join(parts)}" fill="{fill}" stroke="{fill}"/>\n')
            if edges:
                out.append(f'<polygon points="{pts}" fill="none"/>\n')
        elif edges:
            out.append(f'<polygon points="{pts}" fill="{fill}"/>\n')
        else:
            out.append(f'<polygon points="{pts}" fill="{fill}" stroke="{fill}"/>\n')
    out.append("</g>\n</svg>\n")
    return "".join(out), len(visible), height, sum(1 for v in visible if v[3] is not None)


def main(argv=None):
    p = argparse.ArgumentParser(description="Render a PLY, OBJ or STL mesh to a shaded SVG picture.")
    p.add_argument("input", help="mesh file: .ply, .obj or .stl")
    p.add_argument("output", help="SVG file to write")
    p.add_argument("--azimuth", type=float, default=30.0, help="degrees around the up axis (default 30)")
    p.add_argument("--elevation", type=float, default=20.0, help="degrees above the horizontal (default 20)")
    p.add_argument("--width", type=int, default=800, help="picture width in pixels (default 800)")
    p.add_argument("--edges", action="store_true", help="outline each polygon with a thin dark stroke")
    p.add_argument("--up", choices=("x", "y", "z"), default="z", help="the mesh's up axis (default z)")
    p.add_argument("--two-sided", action="store_true", help="draw back faces too (open surfaces)")
    p.add_argument("--background", default="white", help="SVG colour behind the mesh, or none (default white)")
    a = p.parse_args(argv)
    if a.width < 16:
        p.error("--width must be at least 16")
    try:
        verts, faces, colours = read_mesh(a.input)
    except (OSError, ValueError, IndexError, MeshError) as e:
        print(f"render_svg: {e}", file=sys.stderr)
        return 1
    if not faces:
        print(f"render_svg: {a.input}: no faces", file=sys.stderr)
        return 1
    svg, drawn, height, folded = render(verts, faces, colours, a.azimuth, a.elevation, a.width, a.edges, a.up,
                                a.two_sided, a.background)
    try:
        with open(a.output, "w") as f:
            f.write(svg)
    except OSError as e:
        print(f"render_svg: {e}", file=sys.stderr)
        return 1
    print(f"wrote {a.output}: {drawn} of {len(faces)} faces drawn ({folded} folded), {a.width}x{height} px, "
          f"{len(svg) / 1024:.0f} KiB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
