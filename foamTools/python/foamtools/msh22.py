"""gmsh ASCII mesh format 2.2: reading, writing, and extruding a 2D mesh one layer thick.

OpenFOAM meshes are always 3D; a 2D rock becomes one layer of prisms/hexahedra between a `back` (z = 0)
and a `front` (z = thickness) patch, which OpenFOAM then treats as `empty`. Doing the extrusion on the
mesh (not on the geometry) keeps any .geo usable as it is: its mesh sizes, periodicity and Physical
groups carry over unchanged, whoever wrote it.
"""

from dataclasses import dataclass, field

# gmsh element type -> (dimension, number of nodes), first-order types only.
ELEMENT_TYPES = {15: (0, 1), 1: (1, 2), 2: (2, 3), 3: (2, 4), 4: (3, 4), 5: (3, 8), 6: (3, 6), 7: (3, 5)}
EXTRUDED_TYPE = {1: 3, 2: 6, 3: 5}  # line -> quad, triangle -> prism, quad -> hexahedron


class MshError(Exception):
    """A .msh file that this reader does not accept; the message names the file."""


@dataclass
class Mesh:
    names: dict = field(default_factory=dict)  # (dim, physical tag) -> name
    nodes: dict = field(default_factory=dict)  # node tag -> (x, y, z)
    elements: list = field(default_factory=list)  # (type, physical tag, elementary tag, [node tags])

    def dimension(self):
        """Highest dimension among the Physical groups (the dimension of the domain)."""
        return max((d for d, _ in self.names), default=0)


def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    mesh = Mesh()
    i = 0

    def fail(why):
        raise MshError(f"{path}: {why}")

    def section_end(start, name):
        for j in range(start, len(lines)):
            if lines[j].strip() == f"$End{name}":
                return j
        fail(f"section ${name} has no $End{name}")

    while i < len(lines):
        tag = lines[i].strip()
        if tag == "$MeshFormat":
            version = lines[i + 1].split()
            if not version or not version[0].startswith("2.") or version[1] != "0":
                fail(f"expected ASCII msh format 2.2, found '{lines[i + 1].strip()}' (run gmsh with -format msh22)")
            i = section_end(i, "MeshFormat")
        elif tag == "$PhysicalNames":
            end = section_end(i, "PhysicalNames")
            for ln in lines[i + 2 : end]:
                dim, ptag, name = ln.split(maxsplit=2)
                mesh.names[(int(dim), int(ptag))] = name.strip().strip('"')
            i = end
        elif tag == "$Nodes":
            end = section_end(i, "Nodes")
            for ln in lines[i + 2 : end]:
                t, x, y, z = ln.split()
                mesh.nodes[int(t)] = (float(x), float(y), float(z))
            i = end
        elif tag == "$Elements":
            end = section_end(i, "Elements")
            for ln in lines[i + 2 : end]:
                v = [int(s) for s in ln.split()]
                etype, ntags = v[1], v[2]
                if etype not in ELEMENT_TYPES:
                    fail(f"element type {etype} is not a first-order line/triangle/quad/tet/hex/prism/pyramid")
                tags = v[3 : 3 + ntags]
                conn = v[3 + ntags :]
                if len(conn) != ELEMENT_TYPES[etype][1]:
                    fail(f"element {v[0]} has {len(conn)} nodes, type {etype} needs {ELEMENT_TYPES[etype][1]}")
                mesh.elements.append((etype, tags[0] if tags else 0, tags[1] if len(tags) > 1 else 0, conn))
            i = end
        elif tag.startswith("$") and not tag.startswith("$End"):
            i = section_end(i, tag[1:])  # $Periodic, $NodeData, ...: not needed here
        i += 1
    if not mesh.nodes or not mesh.elements:
        fail("no nodes or no elements")
    return mesh


def write(path, mesh):
    out = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$PhysicalNames", str(len(mesh.names))]
    out += [f'{d} {t} "{n}"' for (d, t), n in sorted(mesh.names.items())]
    out += ["$EndPhysicalNames", "$Nodes", str(len(mesh.nodes))]
    out += [f"{t} {x!r} {y!r} {z!r}" for t, (x, y, z) in sorted(mesh.nodes.items())]
    out += ["$EndNodes", "$Elements", str(len(mesh.elements))]
    for k, (etype, phys, geom, conn) in enumerate(mesh.elements, start=1):
        out.append(f"{k} {etype} 2 {phys} {geom} " + " ".join(map(str, conn)))
    out.append("$EndElements")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def extrude(mesh, thickness, front="front", back="back"):
    """The 2D mesh (z = 0) extruded to [0, thickness] in one layer.

    Surface elements of a Physical Surface become cells of a Physical Volume of the same name; lines of a
    Physical Curve become boundary quads of a Physical Surface of the same name; the surface elements
    themselves give the `back` (z = 0) and `front` (z = thickness) patches. Elements of no Physical group
    are dropped, as gmsh does when it saves a mesh with Physical groups.
    """
    if mesh.dimension() != 2:
        raise MshError(f"extrude needs a 2D mesh, this one's Physical groups go up to dimension {mesh.dimension()}")
    for t, (_, _, z) in mesh.nodes.items():
        if abs(z) > 1e-12 * max(1.0, thickness):
            raise MshError(f"node {t} has z = {z}: a 2D rock must lie in the plane z = 0")
    used = sorted({n for e in mesh.elements if e[1] and ELEMENT_TYPES[e[0]][0] in (1, 2) for n in e[3]})
    lift = max(used) if used else 0  # node tag offset of the top layer
    out = Mesh()
    for n in used:
        x, y, _ = mesh.nodes[n]
        out.nodes[n] = (x, y, 0.0)
        out.nodes[n + lift] = (x, y, float(thickness))
    taken = set()
    for (dim, tag), name in mesh.names.items():
        if dim in (1, 2):
            out.names[(dim + 1, tag)] = name
            taken.add(tag)
        if name in (front, back):
            raise MshError(f"Physical group name '{name}' is reserved for the extruded front/back patches")
    tag_back = max(taken, default=0) + 1
    tag_front = tag_back + 1
    out.names[(2, tag_back)] = back
    out.names[(2, tag_front)] = front
    for etype, phys, geom, conn in mesh.elements:
        dim = ELEMENT_TYPES[etype][0]
        if not phys or dim not in (1, 2):
            continue
        if dim == 2:
            conn = _counter_clockwise(conn, mesh.nodes)
            top = [n + lift for n in conn]
            out.elements.append((EXTRUDED_TYPE[etype], phys, geom, conn + top))
            out.elements.append((etype, tag_back, geom, conn))
            out.elements.append((etype, tag_front, geom, top))
        else:
            a, b = conn
            out.elements.append((EXTRUDED_TYPE[etype], phys, geom, [a, b, b + lift, a + lift]))
    return out


def _counter_clockwise(conn, nodes):
    """Node order with positive area seen from +z, so that the extruded cell is not inside out."""
    area2 = 0.0
    for k in range(len(conn)):
        x0, y0, _ = nodes[conn[k]]
        x1, y1, _ = nodes[conn[(k + 1) % len(conn)]]
        area2 += x0 * y1 - x1 * y0
    return list(conn) if area2 > 0 else list(reversed(conn))
