"""A small scene tree and writers for cena's two XML dialects.

The demo generators build one tree and write it twice: as the course's
`<world>` dialect and as the 2021 `<scene>` dialect. Writing both from the
same tree is what lets a test check that the two loaders agree. Every
material and light value is written explicitly, because the two dialects
default differently (200/50 of 255 against OpenGL's 0.8/0.2). The 2021
dialect cannot say everything the course's can: its `<color>` is
`glColor` under `GL_COLOR_MATERIAL`, one colour for both ambient and
diffuse, so a 2021 file carries the diffuse there and the specular,
emission and shininess as model attributes.
"""


def num(x, places=4):
    """A short decimal: no trailing zeros, no "-0"."""
    s = f"{x:.{places}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


class Material:
    """Fixed-function colours, each component 0–255, as the course writes them."""

    def __init__(self, diffuse=(200, 200, 200), ambient=(50, 50, 50), specular=(0, 0, 0),
                 emissive=(0, 0, 0), shininess=0):
        self.diffuse, self.ambient, self.specular = diffuse, ambient, specular
        self.emissive, self.shininess = emissive, shininess


class Model:
    def __init__(self, file, texture=None, material=None):
        # None writes no colours at all: the dialect's defaults apply.
        self.file, self.texture = file, texture
        self.material = material


class Group:
    """A node: transforms in document order, then models, then children.

    Transforms are tuples:
      ("translate", (x, y, z))            ("rotate", angle_deg, (x, y, z))
      ("spin", period_s, (x, y, z))       ("scale", (x, y, z))
      ("curve", period_s, [(x, y, z), ...], align)
    """

    def __init__(self, name=None, transforms=(), models=(), children=(), compact=False):
        self.name = name
        # Children written one per line: keeps scenes of thousands small.
        self.compact = compact
        self.transforms = list(transforms)
        self.models = list(models)
        self.children = list(children)


class Light:
    """kind: "point" (pos), "directional" (dir towards the light) or
    "spot" (pos, dir, cutoff, exponent). Colours 0–255."""

    def __init__(self, kind, pos=(0, 0, 0), dir=(0, 0, -1), cutoff=180.0, exponent=0.0,
                 diffuse=(255, 255, 255), ambient=(0, 0, 0), specular=(255, 255, 255),
                 attenuation=(1.0, 0.0, 0.0)):
        self.kind, self.pos, self.dir = kind, pos, dir
        self.cutoff, self.exponent = cutoff, exponent
        self.diffuse, self.ambient, self.specular = diffuse, ambient, specular
        self.attenuation = attenuation


class Scene:
    def __init__(self, camera, lights, groups, window=(1280, 720), skybox_equirect=None,
                 skybox_faces=None, comment="", fragment=False):
        # camera: (position, look_at, up, fov, near, far)
        self.camera, self.lights, self.groups = camera, lights, groups
        self.window = window
        self.skybox_equirect = skybox_equirect  # texture path
        self.skybox_faces = skybox_faces  # (model, {face: texture})
        self.comment = comment
        self.fragment = fragment


def _xyz(v, names=("x", "y", "z")):
    return " ".join(f'{n}="{num(c)}"' for n, c in zip(names, v))


def _rgb(tag, c):
    return f'<{tag} R="{c[0]}" G="{c[1]}" B="{c[2]}"/>'


def _f01(prefix, c):
    # Eight places: the value read back as f32 equals c / 255 computed in f32.
    return " ".join(f'{prefix}{ch}="{num(v / 255.0, 8)}"' for ch, v in zip("RGB", c))


def _camera(cam):
    pos, look, up, fov, near, far = cam
    return ("  <camera>\n"
            f"    <position {_xyz(pos)}/>\n"
            f"    <lookAt {_xyz(look)}/>\n"
            f"    <up {_xyz(up)}/>\n"
            f'    <projection fov="{num(fov)}" near="{num(near)}" far="{num(far)}"/>\n'
            "  </camera>\n")


def _skybox_faces(skybox):
    """The 2021 six-texture skybox element (which `<world>` reads too)."""
    model, faces = skybox
    names = " ".join(f'{k}="{faces[k]}"' for k in ("top", "bottom", "left", "right", "front", "back"))
    return f'  <skybox model="{model}" culling="inverted" {names}/>\n'


def _comment(text):
    if not text:
        return ""
    body = text.replace("--", "- -")
    return "<!--\n" + body.rstrip() + "\n-->\n"


class _Writer:
    """Shared walking; the dialect classes say how each piece is spelled."""

    # How each dialect spells a rotation's axis and a curve's "face along
    # the path" flag; everything else about a transform is the same.
    AXIS = ("x", "y", "z")
    ALIGN = "align"

    def group_colour(self, g, ind, nl, out):
        """What the dialect writes before a group's models (nothing here)."""

    @classmethod
    def transform(cls, t):
        kind = t[0]
        if kind == "translate":
            return f"<translate {_xyz(t[1])}/>"
        if kind == "rotate":
            return f'<rotate angle="{num(t[1])}" {_xyz(t[2], cls.AXIS)}/>'
        if kind == "spin":
            return f'<rotate time="{num(t[1])}" {_xyz(t[2], cls.AXIS)}/>'
        if kind == "scale":
            return f"<scale {_xyz(t[1])}/>"
        if kind == "curve":
            pts = "".join(f"<point {_xyz(p)}/>" for p in t[2])
            align = f' {cls.ALIGN}="true"' if t[3] else ""
            return f'<translate time="{num(t[1])}"{align}>{pts}</translate>'
        raise ValueError(kind)

    def lights_and_groups(self, s, root, out):
        """Ends a whole scene: its lights, its groups, the closing root tag."""
        out.append("  <lights>\n")
        out.extend(f"    {self.light(li)}\n" for li in s.lights)
        out.append("  </lights>\n")
        for g in s.groups:
            self.group(g, 1, out)
        out.append(f"</{root}>\n")
        return "".join(out)

    def group(self, g, depth, out, compact=False, line_start=True):
        """Writes `g`; a compact group goes on one line with its descendants."""
        ind = "  " * depth if line_start else ""
        inner = "" if compact else "  " * (depth + 1)
        nl = "" if compact else "\n"
        name = f' name="{g.name}"' if g.name else ""
        out.append(f"{ind}<group{name}>{nl}")
        self.transforms(g.transforms, inner, nl, out)
        self.group_colour(g, inner, nl, out)
        if g.models:
            out.append(f"{inner}<models>{nl}")
            for m in g.models:
                out.append(f"{inner}  {self.model(m)}{nl}" if not compact else self.model(m))
            out.append(f"{inner}</models>{nl}")
        for c in g.children:
            child_compact = compact or g.compact
            self.group(c, depth + 1, out, child_compact, line_start=not compact)
        closing_indent = "" if compact else ind
        out.append(f"{closing_indent}</group>" + ("\n" if line_start else ""))


class WorldWriter(_Writer):
    """The course dialect: `<world>`, transforms inside `<transform>`."""

    def transforms(self, ts, ind, nl, out):
        if not ts:
            return
        parts = [self.transform(t) for t in ts]
        out.append(f"{ind}<transform>{''.join(parts)}</transform>{nl}")

    @staticmethod
    def model(m):
        mat = m.material
        tex = f'<texture file="{m.texture}"/>' if m.texture else ""
        if mat is None:
            return f'<model file="{m.file}">{tex}</model>' if tex else f'<model file="{m.file}"/>'
        return (f'<model file="{m.file}">{tex}<color>{_rgb("diffuse", mat.diffuse)}'
                f'{_rgb("ambient", mat.ambient)}{_rgb("specular", mat.specular)}'
                f'{_rgb("emissive", mat.emissive)}<shininess value="{num(mat.shininess)}"/>'
                "</color></model>")

    @staticmethod
    def light(li):
        if li.kind == "point":
            head = f'<light type="point" {_xyz(li.pos, ("posx", "posy", "posz"))}>'
        elif li.kind == "directional":
            head = f'<light type="directional" {_xyz(li.dir, ("dirx", "diry", "dirz"))}>'
        else:
            head = (f'<light type="spot" {_xyz(li.pos, ("posx", "posy", "posz"))} '
                    f'{_xyz(li.dir, ("dirx", "diry", "dirz"))} cutoff="{num(li.cutoff)}" '
                    f'exponent="{num(li.exponent)}">')
        c, l, q = li.attenuation
        return (f"{head}{_rgb('diffuse', li.diffuse)}{_rgb('ambient', li.ambient)}"
                f"{_rgb('specular', li.specular)}"
                f'<attenuation constant="{num(c)}" linear="{num(l, 6)}" quadratic="{num(q, 8)}"/>'
                "</light>")

    def scene(self, s):
        out = ['<?xml version="1.0" encoding="UTF-8"?>\n', _comment(s.comment), "<world>\n",
               f'  <window width="{s.window[0]}" height="{s.window[1]}"/>\n', _camera(s.camera)]
        if s.skybox_equirect:
            out.append(f'  <skybox file="{s.skybox_equirect}"/>\n')
        elif s.skybox_faces:
            out.append(_skybox_faces(s.skybox_faces))
        return self.lights_and_groups(s, "world", out)


class Scene2021Writer(_Writer):
    """The 2021 dialect: `<scene>`, transforms directly in `<group>`,
    materials as 0–1 attributes, lights as attributes."""

    AXIS = ("axisX", "axisY", "axisZ")
    ALIGN = "fwd"

    def transforms(self, ts, ind, nl, out):
        for t in ts:
            out.append(f"{ind}{self.transform(t)}{nl}")

    def group_colour(self, g, ind, nl, out):
        """The group's diffuse as a `<color>` before its models: it is state,
        so every group with a material sets its own."""
        colours = {m.material.diffuse for m in g.models if m.material is not None}
        if not colours:
            return
        if len(colours) > 1:
            raise ValueError(f"group {g.name}: the 2021 dialect has one colour per group")
        (r, gr, b), = colours
        out.append(f'{ind}<color r="{num(r / 255)}" g="{num(gr / 255)}" b="{num(b / 255)}"/>{nl}')

    @staticmethod
    def model(m):
        mat = m.material
        tex = f' texture="{m.texture}"' if m.texture else ""
        if mat is None:
            return f'<model file="{m.file}"{tex}/>'
        return (f'<model file="{m.file}"{tex} {_f01("spec", mat.specular)} '
                f'{_f01("emiss", mat.emissive)} shine="{num(mat.shininess)}"/>')

    @staticmethod
    def light(li):
        kind = {"point": "POINT", "directional": "DIRECTIONAL", "spot": "SPOT"}[li.kind]
        where = li.dir if li.kind == "directional" else li.pos
        extra = ""
        if li.kind == "spot":
            extra = (f' {_xyz(li.dir, ("spotDX", "spotDY", "spotDZ"))} '
                     f'spotCutOff="{num(li.cutoff)}" spotExp="{num(li.exponent)}"')
        c, l, q = li.attenuation
        att = ""
        if (c, l, q) != (1.0, 0.0, 0.0):
            att = f' attFX="{num(c)}" attFY="{num(l, 6)}" attFZ="{num(q, 8)}"'
        return (f'<light type="{kind}" {_xyz(where)}{extra} {_f01("diff", li.diffuse)} '
                f'{_f01("amb", li.ambient)} {_f01("spec", li.specular)}{att}/>')

    def scene(self, s):
        out = ['<?xml version="1.0" encoding="UTF-8"?>\n', _comment(s.comment), "<scene>\n"]
        if s.fragment:
            # Only groups: a file another scene includes with <input>.
            for g in s.groups:
                self.group(g, 1, out)
            out.append("</scene>\n")
            return "".join(out)
        out.append(f'  <window width="{s.window[0]}" height="{s.window[1]}"/>\n')
        if s.camera is not None:
            # None: the 2021 engine's orbit camera, as its own files had.
            out.append(_camera(s.camera))
        if s.skybox_faces:
            out.append(_skybox_faces(s.skybox_faces))
        return self.lights_and_groups(s, "scene", out)


def write(path, text):
    """Writes via a temporary file and a rename, so a failed run leaves the
    committed scene as it was."""
    import os
    import tempfile
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    print(f"wrote {path} ({len(text.encode()) / 1024:.0f} KiB)")
